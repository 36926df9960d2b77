name: gibraltar-strait
# The Strait of Gibraltar on Natural Earth's 1:10m land (public domain; charts/make_gibraltar.py),
# read through GDAL with a layers: mapping. Coarse: coastline points 0.3-10 km apart (median 1.8 km), a chart
# for trying the planner on a real coast, not for navigation.
map: charts/gibraltar/ne-10m-land.geojson
layers: [{layer: land, kind: land}]
# The traffic separation scheme, an approximation of the IMO-adopted one (charts/make_gibraltar_tss.py):
# routeing objects, not obstacles; dqsd inspect --route and the route check read them.
routeing: charts/gibraltar/tss.geojson
time: 2026-12-17T08:00:00Z
# The traffic is an AIS recording (ais/make_gibraltar_sample.py), dead-reckoned to time:.
ais: {file: ais/gibraltar-traffic.nmea, range_nm: 10}
own_ship:
  preset: esso-osaka
  mmsi: 224000100
  start: {lat: 35.93, lon: -5.75, heading_deg: 82, speed_kn: 12}
  navigator: {skill: -0.2, physical: -0.1, mental: -0.2}
goal: {lat: 36.00, lon: -5.15, radius_m: 800}
conditions:
  visibility: 0.8
  wind: 0.4  # a levante
  wave: 0.3
  congestion: auto
planner: {name: sst, time_s: 5, seed: 1}
smoothing: {enabled: true}
