name: open-sea-crossing-port
# Open sea (no map): an encounter set for COLREGs situations.
own_ship:
  preset: esso-osaka
  start: {lat: 1.2000000, lon: 103.8000000, heading_deg: 0, speed_kn: 12}
  navigator: {skill: -0.2, physical: -0.1, mental: -0.2}
goal: {lat: 1.3339917, lon: 103.8000000, radius_m: 600}
conditions: {visibility: 1.0, wind: 0.2, wave: 0.1, congestion: 0.3}
targets:
  - {id: from-port, position: {lat: 1.2669959, lon: 103.7417587}, course_deg: 90, speed_kn: 12, length_m: 180, beam_m: 30}
planner: {name: sst, time_s: 5, seed: 1}
smoothing: {enabled: true}
