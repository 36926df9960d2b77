name: helm-loop
# The simulator's side of the NMEA loop (`dqsd simulate --nmea-in --nmea-out`): open sea, a tanker
# head-on 5 nm ahead, 100 m east of the own track, keeping her course and speed. The helm's side
# is loop-helm.yaml: the same ship and goal without the target, which it hears by AIS.
own_ship:
  preset: esso-osaka
  start: {lat: 1.2000000, lon: 103.8000000, heading_deg: 0, speed_kn: 12}
  navigator: {skill: -0.2, physical: -0.1, mental: -0.2}
goal: {lat: 1.3000000, lon: 103.8000000, radius_m: 600}
time: 2026-12-17T08:00:00Z
targets:
  - {id: southbound, position: {lat: 1.2833000, lon: 103.8008985}, course_deg: 180, speed_kn: 12, length_m: 200, beam_m: 32}
planner: {name: sst, time_s: 5, seed: 1}
smoothing: {enabled: false}
