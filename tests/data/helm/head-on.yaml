name: helm-head-on
# The helm's recorded head-on encounter (head-on.nmea, written by make_head_on.py): open sea, no
# targets of its own; the target comes from AIS. The start is where the recording begins (the
# helm plans from the first fix).
own_ship:
  preset: esso-osaka
  start: {lat: 1.2000000, lon: 103.8000000, heading_deg: 0, speed_kn: 12}
  navigator: {skill: -0.2, physical: -0.1, mental: -0.2}
  mmsi: 563000100
goal: {lat: 1.3500000, lon: 103.8000000, radius_m: 600}
conditions: {visibility: 1.0, wind: 0.2, wave: 0.1, congestion: 0.3}
planner: {name: sst, time_s: 5, seed: 1}
smoothing: {enabled: false}
