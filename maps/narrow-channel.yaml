name: narrow-channel
# A made-up channel 4 km wide and 17.8 km long between two shores, with a two-way fairway 3 km wide
# along it (no orientation: two-way about its long axis; narrow-channel.geojson). Rule 9: the own
# tanker keeps to the starboard half (south, eastbound), overtakes a slow coaster that keeps near
# the starboard limit, and meets a westbound ship on the other half.
map: narrow-channel.geojson
origin: {lat: 1.20, lon: 103.80}
own_ship:
  preset: esso-osaka
  start: {lat: 1.2000000, lon: 103.8000000, heading_deg: 90, speed_kn: 12}
  navigator: {skill: -0.2, physical: -0.1, mental: -0.2}
goal: {lat: 1.2000000, lon: 104.0000000, radius_m: 600}
conditions: {visibility: 1.0, wind: 0.2, wave: 0.1, congestion: 0.5}
targets:
  - {id: slow-coaster, position: {lat: 1.1900000, lon: 103.8500000}, course_deg: 90, speed_kn: 5, length_m: 90, beam_m: 15}
  - {id: westbound-bulker, position: {lat: 1.2090000, lon: 103.9700000}, course_deg: 270, speed_kn: 12, length_m: 200, beam_m: 32}
planner: {name: sst, time_s: 5, seed: 1}
smoothing: {enabled: true}
