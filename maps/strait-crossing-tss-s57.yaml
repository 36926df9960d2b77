name: strait-crossing-tss-s57
map: charts/strait-tss/DQSDTS01.000  # the S-57 cell with a TSS and a fairway (charts/make_strait_tss_s57.py)
origin: {lat: 1.20, lon: 103.80}
own_ship:
  preset: esso-osaka
  start: {lat: 1.2000000, lon: 103.8000000, heading_deg: 90, speed_kn: 12}
  navigator: {skill: -0.2, physical: -0.1, mental: -0.2}
goal: {lat: 1.2000000, lon: 104.1054928, radius_m: 800}
conditions:
  visibility: 1.0
  wind: 0.2
  wave: 0.1
  congestion: 0.3
  schedule: [{t_s: 1800, wind: 0.5}]
  zones: [{name: fog-bank, polygon: [[103.9437613, 1.168347], [103.9886867, 1.168347], [103.9886867, 1.231653], [103.9437613, 1.231653]], visibility: 0.1}]
targets:
  - {id: ferry-1, position: {lat: 1.2235137, lon: 103.9123135}, course_deg: 180, speed_kn: 14, length_m: 120, beam_m: 20}
  - {id: ferry-2, position: {lat: 1.1764863, lon: 104.0066569}, course_deg: 0, speed_kn: 12, length_m: 120, beam_m: 20}
  - {id: westbound-tanker, position: {lat: 1.2153743, lon: 104.0965077}, course_deg: 270, speed_kn: 11, length_m: 250, beam_m: 40, preset: esso-osaka}
planner: {name: sst, time_s: 5, seed: 1}
smoothing: {enabled: true}
