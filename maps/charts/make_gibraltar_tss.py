#!/usr/bin/env python3
"""Writes gibraltar/tss.geojson: an APPROXIMATION of the traffic separation scheme "In the Strait of
Gibraltar" for maps/gibraltar-strait.yaml (its `routeing:` key), as dqsd's GeoJSON routeing kinds.

Not the adopted positions: the IMO text of the amended scheme (COLREG.2/Circ.58, annex 4, in force
since 1 July 2007) could not be found in a form that gives its positions, so the scheme's layout is
reproduced and its numbers are not. What is kept from the real scheme: a westbound lane on the
Spanish (northern) side, an eastbound lane on the Moroccan side, a separation zone between them,
all along the strait's axis between about 5°46' W and 5°26' W. The centreline runs from 35.944 N
5.76 W to 35.977 N 5.43 W so that the lanes hold the ships of the AIS sample (ais/make_gibraltar_
sample.py); the zone is 1 km wide and each lane 2 km. Not for navigation. Deterministic output.
"""
import json
import math
import os

HERE = os.path.dirname(os.path.abspath(__file__))
WEST = (-5.76, 35.944)   # (lon, lat) of the centreline's ends
EAST = (-5.43, 35.977)
ZONE_HALF_DEG = 0.0045   # of latitude, about 500 m
LANE_OUTER_DEG = 0.0225  # about 2.5 km from the centreline


def bearing_deg(a, b):
    """Initial great-circle bearing from a to b, degrees true in [0, 360)."""
    lon1, lat1, lon2, lat2 = map(math.radians, (a[0], a[1], b[0], b[1]))
    y = math.sin(lon2 - lon1) * math.cos(lat2)
    x = math.cos(lat1) * math.sin(lat2) - math.sin(lat1) * math.cos(lat2) * math.cos(lon2 - lon1)
    return math.degrees(math.atan2(y, x)) % 360.0


def band(lo, hi):
    """The strip between lo and hi degrees of latitude north of the centreline, as a closed ring."""
    ring = [[WEST[0], WEST[1] + lo], [EAST[0], EAST[1] + lo], [EAST[0], EAST[1] + hi], [WEST[0], WEST[1] + hi]]
    ring = [[round(x, 6), round(y, 6)] for x, y in ring]
    return {"type": "Polygon", "coordinates": [ring + [ring[0]]]}


def main():
    east = round(bearing_deg(WEST, EAST), 1)
    west = round((east + 180.0) % 360.0, 1)
    features = [
        {"type": "Feature", "id": "gibraltar-westbound-lane",
         "properties": {"kind": "tss_lane", "orientation_deg": west}, "geometry": band(ZONE_HALF_DEG, LANE_OUTER_DEG)},
        {"type": "Feature", "id": "gibraltar-separation-zone",
         "properties": {"kind": "separation_zone"}, "geometry": band(-ZONE_HALF_DEG, ZONE_HALF_DEG)},
        {"type": "Feature", "id": "gibraltar-eastbound-lane",
         "properties": {"kind": "tss_lane", "orientation_deg": east}, "geometry": band(-LANE_OUTER_DEG, -ZONE_HALF_DEG)},
    ]
    out = os.path.join(HERE, "gibraltar", "tss.geojson")
    with open(out, "w") as f:
        json.dump({"type": "FeatureCollection",
                   "name": "approximate TSS In the Strait of Gibraltar (not the adopted positions)",
                   "features": features}, f, indent=1)
        f.write("\n")
    print("wrote", os.path.relpath(out, HERE), "lanes", east, west)


if __name__ == "__main__":
    main()
