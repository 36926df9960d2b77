#!/usr/bin/env python3
"""Writes strait/DQSDST01.000, an IHO S-57 cell of the strait map (../strait.geojson), with GDAL's
own S57 writer (ogr2ogr, Debian gdal-bin): so that `dqsd plan` reads a chart dqsd did not write.

The cell is in S-57's chain-node structure: each area is one closed edge from a connected node
back to itself, and each feature record points at its edge. Object classes: land -> LNDARE,
shoal -> DEPARE with DRVAL1 5 m (shallower than any shipped ship's safety depth), restricted ->
RESARE. The strait's open water gets a DEPARE of 30-50 m, deeper than the default tanker's
safety depth: it is read and left out, as a real cell's deep areas are. Run it to regenerate the
cell; the output is deterministic.
"""
import json
import os
import shutil
import subprocess
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
CLASSES = {"land": ("LNDARE", 71, {}), "shoal": ("DEPARE", 42, {"DRVAL1": 5.0, "DRVAL2": 10.0}),
           "restricted": ("RESARE", 112, {})}


def feature(props, geometry):
    return {"type": "Feature", "properties": props, "geometry": geometry}


def strait_areas():
    """The strait map's areas as S-57 areas, with the deep water around them."""
    with open(os.path.join(HERE, "..", "strait.geojson")) as f:
        source = json.load(f)
    areas = []
    for feat in source["features"]:
        cls, objl, attrs = CLASSES[feat["properties"]["kind"]]
        ring = feat["geometry"]["coordinates"][0]
        areas.append((cls, objl, dict(attrs, OBJNAM=feat["properties"]["name"]), ring[:-1]))
    lons = [p[0] for a in areas for p in a[3]]
    lats = [p[1] for a in areas for p in a[3]]
    deep = [[min(lons), min(lats)], [max(lons), min(lats)], [max(lons), max(lats)], [min(lons), max(lats)]]
    areas.append(("DEPARE", 42, {"DRVAL1": 30.0, "DRVAL2": 50.0}, deep))
    return areas


def write_cell(areas, cell):
    """Writes the areas, (class, OBJL, attributes, open ring of [lon, lat]) each, as the S-57 cell
    `cell` through GDAL's S57 writer: a node and a closed edge per area, a feature record per area."""
    nodes, edges, objects = [], [], {}
    for rcid, (cls, objl, attrs, ring) in enumerate(areas, start=1):
        nodes.append(feature({"RCNM": 120, "RCID": rcid}, {"type": "Point", "coordinates": ring[0]}))
        link = {"NAME_RCNM_0": 120, "NAME_RCID_0": rcid, "ORNT_0": 255, "USAG_0": 255, "TOPI_0": 1, "MASK_0": 255,
                "NAME_RCNM_1": 120, "NAME_RCID_1": rcid, "ORNT_1": 255, "USAG_1": 255, "TOPI_1": 2, "MASK_1": 255}
        edges.append(feature(dict(link, RCNM=130, RCID=rcid), {"type": "LineString", "coordinates": ring[1:]}))
        props = dict(attrs, RCID=rcid, PRIM=3, GRUP=1, OBJL=objl, AGEN=550, FIDN=rcid, FIDS=1,
                     NAME_RCNM=[130], NAME_RCID=[rcid], ORNT=[1], USAG=[1], MASK=[2])
        objects.setdefault(cls, []).append(feature(props, None))

    os.makedirs(os.path.dirname(cell), exist_ok=True)
    if os.path.exists(cell):
        os.remove(cell)
    with tempfile.TemporaryDirectory() as tmp:
        gpkg = os.path.join(tmp, "source.gpkg")
        layers = [("ConnectedNode", nodes), ("Edge", edges)] + sorted(objects.items())
        for i, (name, feats) in enumerate(layers):
            gj = os.path.join(tmp, name + ".geojson")
            with open(gj, "w") as f:
                json.dump({"type": "FeatureCollection", "features": feats}, f)
            subprocess.run(["ogr2ogr"] + (["-update"] if i else []) + ["-f", "GPKG", gpkg, gj, "-nln", name],
                           check=True, stderr=subprocess.DEVNULL)
        subprocess.run(["ogr2ogr", "-f", "S57", "-dsco", "S57_ISDT=20261217", cell, gpkg], check=True,
                       stderr=subprocess.DEVNULL)
    print("wrote", os.path.relpath(cell, HERE), os.path.getsize(cell), "bytes; GDAL", shutil.which("ogr2ogr"))


def main():
    write_cell(strait_areas(), os.path.join(HERE, "strait", "DQSDST01.000"))


if __name__ == "__main__":
    main()
