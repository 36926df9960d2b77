name: open-sea-head-on
# Open sea (no map): an encounter set for COLREGs situations.
own_ship:
  preset: esso-osaka
  start: {lat: 1.2000000, lon: 103.8000000, heading_deg: 0, speed_kn: 12}
  navigator: {skill: -0.2, physical: -0.1, mental: -0.2}
goal: {lat: 1.3339917, lon: 103.8000000, radius_m: 600}
conditions: {visibility: 1.0, wind: 0.2, wave: 0.1, congestion: 0.3}
targets:
  - {id: head-on, position: {lat: 1.3172428, lon: 103.8008985}, course_deg: 180, speed_kn: 12, length_m: 200, beam_m: 32}
planner: {name: sst, time_s: 5, seed: 1}
smoothing: {enabled: true}
