name: open-sea-fog
# Open sea (no map) in a fog bank (rule 19): a ship head-on and a ship crossing from the port side,
# neither in sight. In clear weather the own ship would give way to the first and stand on for the
# second; in fog each ship that detects a risk by radar takes avoiding action, and none alters to
# port for a ship forward of the beam (rule 19(d)(i)).
own_ship:
  preset: esso-osaka
  start: {lat: 1.2000000, lon: 103.8000000, heading_deg: 0, speed_kn: 12}
  navigator: {skill: -0.2, physical: -0.1, mental: -0.2}
goal: {lat: 1.3339917, lon: 103.8000000, radius_m: 600}
conditions:
  visibility: 1.0
  wind: 0.2
  wave: 0.1
  congestion: 0.3
  zones: [{name: fog-bank, polygon: [[103.6, 1.15], [104.0, 1.15], [104.0, 1.40], [103.6, 1.40]], visibility: 0.1}]
targets:
  - {id: head-on, position: {lat: 1.3172428, lon: 103.8008985}, course_deg: 180, speed_kn: 12, length_m: 200, beam_m: 32}
  - {id: from-port, position: {lat: 1.2500000, lon: 103.7134000}, course_deg: 60, speed_kn: 12, length_m: 200, beam_m: 32}
planner: {name: sst, time_s: 5, seed: 1}
smoothing: {enabled: true}
