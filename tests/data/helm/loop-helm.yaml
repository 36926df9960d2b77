name: helm-loop
# The helm's side of the NMEA loop: loop-ship.yaml without its target (the helm hears it by AIS).
own_ship:
  preset: esso-osaka
  start: {lat: 1.2000000, lon: 103.8000000, heading_deg: 0, speed_kn: 12}
  navigator: {skill: -0.2, physical: -0.1, mental: -0.2}
goal: {lat: 1.3000000, lon: 103.8000000, radius_m: 600}
planner: {name: sst, time_s: 5, seed: 1}
smoothing: {enabled: false}
