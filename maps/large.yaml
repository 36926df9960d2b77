name: large
map: large.geojson
origin: {lat: 1.20, lon: 103.80}
own_ship:
  preset: esso-osaka
  start: {lat: 1.2135656, lon: 103.8134776, heading_deg: 45, speed_kn: 10}
  navigator: {skill: -0.2, physical: -0.1, mental: -0.2}
goal: {lat: 1.7968853, lon: 104.2492541, radius_m: 1000}
conditions: {visibility: 0.8, wind: 0.3, wave: 0.3, congestion: auto}
targets:
  - {id: t00, position: {lat: 1.4774023, lon: 104.0400818}, course_deg: 89.1409, speed_kn: 10.5734, length_m: 180.276, beam_m: 25}
  - {id: t01, position: {lat: 1.4786404, lon: 104.1569812}, course_deg: 87.6721, speed_kn: 15.3232, length_m: 67.4099, beam_m: 25}
  - {id: t02, position: {lat: 1.7545081, lon: 104.0214374}, course_deg: 3.45915, speed_kn: 9.31439, length_m: 69.7985, beam_m: 25}
  - {id: t03, position: {lat: 1.2955476, lon: 104.1461520}, course_deg: -15.8296, speed_kn: 12.7278, length_m: 151.395, beam_m: 25}
  - {id: t04, position: {lat: 1.4586969, lon: 104.0247697}, course_deg: 196.813, speed_kn: 8.15627, length_m: 165.314, beam_m: 25}
  - {id: t05, position: {lat: 1.4254610, lon: 104.1693909}, course_deg: 90.6046, speed_kn: 6.81823, length_m: 84.3241, beam_m: 25}
  - {id: t06, position: {lat: 1.5470690, lon: 103.9571840}, course_deg: 195.752, speed_kn: 13.1285, length_m: 153.611, beam_m: 25}
  - {id: t07, position: {lat: 1.2513253, lon: 104.0940908}, course_deg: 274.132, speed_kn: 8.68205, length_m: 72.9059, beam_m: 25}
  - {id: t08, position: {lat: 1.5666943, lon: 104.0492736}, course_deg: -8.28946, speed_kn: 8.19584, length_m: 116.587, beam_m: 25}
  - {id: t09, position: {lat: 1.7673770, lon: 104.1134656}, course_deg: 186.79, speed_kn: 14.0013, length_m: 105.863, beam_m: 25}
  - {id: t10, position: {lat: 1.3419952, lon: 103.9893362}, course_deg: 281.719, speed_kn: 11.6418, length_m: 118.951, beam_m: 25}
  - {id: t11, position: {lat: 1.4866063, lon: 103.8918002}, course_deg: 74.8985, speed_kn: 14.535, length_m: 193.919, beam_m: 25}
  - {id: t12, position: {lat: 1.2671149, lon: 103.9278848}, course_deg: 70.8374, speed_kn: 10.4198, length_m: 146.032, beam_m: 25}
  - {id: t13, position: {lat: 1.6372847, lon: 104.0585918}, course_deg: 105.26, speed_kn: 9.84367, length_m: 113.332, beam_m: 25}
  - {id: t14, position: {lat: 1.2686610, lon: 104.1913261}, course_deg: 95.7608, speed_kn: 8.40282, length_m: 78.3201, beam_m: 25}
  - {id: t15, position: {lat: 1.2916839, lon: 104.1000948}, course_deg: -8.03173, speed_kn: 10.5683, length_m: 149.672, beam_m: 25}
  - {id: t16, position: {lat: 1.3327643, lon: 104.1940585}, course_deg: 86.349, speed_kn: 6.12428, length_m: 181.828, beam_m: 25}
  - {id: t17, position: {lat: 1.4424608, lon: 103.8550203}, course_deg: 278.474, speed_kn: 11.6719, length_m: 166.374, beam_m: 25}
  - {id: t18, position: {lat: 1.2364166, lon: 104.0483384}, course_deg: 106.074, speed_kn: 8.9885, length_m: 106.386, beam_m: 25}
  - {id: t19, position: {lat: 1.7786730, lon: 103.8557675}, course_deg: 259.613, speed_kn: 13.6343, length_m: 64.6833, beam_m: 25}
  - {id: t20, position: {lat: 1.5488920, lon: 103.9764506}, course_deg: 9.97494, speed_kn: 8.03186, length_m: 156.327, beam_m: 25}
  - {id: t21, position: {lat: 1.6485068, lon: 104.0138241}, course_deg: -2.96374, speed_kn: 15.4912, length_m: 184.351, beam_m: 25}
  - {id: t22, position: {lat: 1.7785181, lon: 103.9037852}, course_deg: 0.529162, speed_kn: 12.0226, length_m: 161.815, beam_m: 25}
  - {id: t23, position: {lat: 1.7450332, lon: 103.9212168}, course_deg: -7.90882, speed_kn: 14.7341, length_m: 107.524, beam_m: 25}
planner: {name: sst, time_s: 5, seed: 1}
smoothing: {enabled: true}
