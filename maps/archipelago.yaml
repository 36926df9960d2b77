name: archipelago
map: archipelago.geojson
origin: {lat: 1.20, lon: 103.80}
own_ship:
  preset: esso-osaka
  start: {lat: 1.2090437, lon: 103.8089851, heading_deg: 45, speed_kn: 12}
  navigator: {skill: -0.2, physical: -0.1, mental: -0.2}
goal: {lat: 1.4758334, lon: 104.0740450, radius_m: 800}
conditions: {visibility: 0.9, wind: 0.3, wave: 0.2, congestion: auto}
targets:
  - {id: inter-island-ferry, position: {lat: 1.3446995, lon: 104.0695525}, course_deg: 270, speed_kn: 14, length_m: 120, beam_m: 20}
  - {id: fishing-vessel, position: {lat: 1.4260929, lon: 103.9078210}, course_deg: 135, speed_kn: 6, length_m: 40, beam_m: 9}
planner: {name: sst, time_s: 5, seed: 1}
smoothing: {enabled: true}
