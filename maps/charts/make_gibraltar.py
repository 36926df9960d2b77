#!/usr/bin/env python3
"""Writes gibraltar/ne-10m-land.geojson: the Natural Earth 1:10m land of the Strait of Gibraltar.

Natural Earth (naturalearthdata.com) is in the public domain; the npm package world-atlas 2.0.2
ships its 1:10m land as TopoJSON (land-10m.json). GDAL's TopoJSON driver reads it and ogr2ogr clips
it to the box below, so dqsd reads a coastline that neither it nor this project drew.

    python3 maps/charts/make_gibraltar.py [PATH/TO/land-10m.json]

Without an argument the package is fetched with npm into a temporary folder (needs npm and
network). Needs gdal-bin. The output is deterministic for a given world-atlas version.
"""
import os
import subprocess
import sys
import tempfile

WORLD_ATLAS = "world-atlas@2.0.2"
BOX = (-6.40, 35.60, -4.90, 36.40)  # lon/lat: Cape Trafalgar and Cape Spartel to east of Gibraltar

here = os.path.dirname(os.path.abspath(__file__))
out = os.path.join(here, "gibraltar", "ne-10m-land.geojson")


def clip(source):
    os.makedirs(os.path.dirname(out), exist_ok=True)
    if os.path.exists(out):
        os.remove(out)
    subprocess.run(["ogr2ogr", "-f", "GeoJSON", "-s_srs", "EPSG:4326", "-t_srs", "EPSG:4326", "-nln", "land",
                    "-clipsrc", *map(str, BOX), "-explodecollections", "-lco", "COORDINATE_PRECISION=6",
                    "-lco", "RFC7946=YES", out, source, "land"], check=True)


if len(sys.argv) > 1:
    clip(sys.argv[1])
else:
    with tempfile.TemporaryDirectory() as tmp:
        subprocess.run(["npm", "install", "--silent", "--no-audit", "--no-fund", "--prefix", tmp, WORLD_ATLAS],
                       check=True)
        clip(os.path.join(tmp, "node_modules", "world-atlas", "land-10m.json"))
print("wrote", os.path.relpath(out))
