#!/usr/bin/env python3
"""Writes narrow-channel.geojson: a made-up channel (rule 9) near 1.2 N 103.8 E, 4 km wide
(1.182-1.218 N) and 17.8 km long (103.82-103.98 E) between two shores, with a two-way fairway 3 km
wide (1.1865-1.2135 N, 103.815-103.985 E) along it and no orientation (two-way about its long axis,
east-west). Deterministic; rerun to regenerate."""
import json
import os

HERE = os.path.dirname(os.path.abspath(__file__))


def box(lon0, lon1, lat0, lat1):
    return [[[lon0, lat0], [lon1, lat0], [lon1, lat1], [lon0, lat1], [lon0, lat0]]]


def main():
    feats = [
        {"type": "Feature", "id": "north-shore", "properties": {"kind": "land", "name": "north-shore"},
         "geometry": {"type": "Polygon", "coordinates": box(103.82, 103.98, 1.218, 1.26)}},
        {"type": "Feature", "id": "south-shore", "properties": {"kind": "land", "name": "south-shore"},
         "geometry": {"type": "Polygon", "coordinates": box(103.82, 103.98, 1.14, 1.182)}},
        {"type": "Feature", "id": "channel-fairway",
         "properties": {"kind": "fairway", "name": "channel-fairway"},
         "geometry": {"type": "Polygon", "coordinates": box(103.815, 103.985, 1.1865, 1.2135)}},
    ]
    with open(os.path.join(HERE, "narrow-channel.geojson"), "w") as f:
        json.dump({"type": "FeatureCollection", "name": "narrow-channel (made up)", "features": feats},
                  f, indent=1)


if __name__ == "__main__":
    main()
