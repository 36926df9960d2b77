# The goal lies in water enclosed by a ring of land: a valid problem without a route.
name: closed-bay
map: closed-bay.geojson
own_ship:
  preset: esso-osaka
  start: {lat: 1.1914754, lon: 103.9, heading_deg: 0, speed_kn: 10}
goal: {lat: 1.3, lon: 103.9, radius_m: 500}
planner: {name: sst, time_s: 2, seed: 1}
