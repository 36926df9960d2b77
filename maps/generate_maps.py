#!/usr/bin/env python3
"""Regenerates the shipped maps and scenarios in maps/ (deterministic: fixed seeds).

The charts are fictional but chart-like: coastlines, islands (non-convex, one with a lagoon as a
hole), shoals, restricted areas and a fog zone, placed near 1.2 N 103.8 E. Run from the repository
root: python3 maps/generate_maps.py
"""
import json
import math
import os
import random

HERE = os.path.dirname(os.path.abspath(__file__))
LAT0, LON0 = 1.20, 103.80
M_PER_DEG_LAT = 110574.0


def to_lonlat(north_m, east_m):
    lat = LAT0 + north_m / M_PER_DEG_LAT
    lon = LON0 + east_m / (111320.0 * math.cos(math.radians(LAT0)))
    return [round(lon, 7), round(lat, 7)]


def ring(points_ne):
    pts = [to_lonlat(n, e) for n, e in points_ne]
    return pts + [pts[0]]


def blob(rng, cn, ce, radius, n=14, rough=0.3):
    """A star-shaped, usually non-convex island about (cn, ce)."""
    pts = []
    for i in range(n):
        a = 2 * math.pi * i / n
        r = radius * (1.0 + rough * (rng.random() - 0.5) * 2)
        pts.append((cn + r * math.cos(a), ce + r * math.sin(a)))
    return pts


def feature(kind, name, rings_ne):
    return {"type": "Feature", "id": name, "properties": {"kind": kind, "name": name},
            "geometry": {"type": "Polygon", "coordinates": [ring(r) for r in rings_ne]}}


def write_map(name, features):
    with open(os.path.join(HERE, name), "w") as f:
        json.dump({"type": "FeatureCollection", "features": features}, f, indent=1)


def ll(north_m, east_m):
    lon, lat = to_lonlat(north_m, east_m)
    return "{lat: %.7f, lon: %.7f}" % (lat, lon)


def target(tid, n, e, course, speed, length, beam, extra=""):
    lon, lat = to_lonlat(n, e)
    return ("  - {id: %s, position: {lat: %.7f, lon: %.7f}, course_deg: %g, speed_kn: %g, "
            "length_m: %g, beam_m: %g%s}\n" % (tid, lat, lon, course, speed, length, beam, extra))


def write_scenario(name, body):
    with open(os.path.join(HERE, name), "w") as f:
        f.write(body)


def own(start_n, start_e, heading, speed, navigator="{skill: -0.2, physical: -0.1, mental: -0.2}"):
    return ("own_ship:\n  preset: esso-osaka\n  start: {%s, heading_deg: %g, speed_kn: %g}\n"
            "  navigator: %s\n" % (ll(start_n, start_e)[1:-1], heading, speed, navigator))


PLANNER = "planner: {name: sst, time_s: 5, seed: 1}\nsmoothing: {enabled: true}\n"


def open_sea():
    # Own ship steams north 8 nm; one encounter each (COLREGs rule 14, 15, 13) and a multi-ship one.
    nm = 1852.0
    goal = "goal: {%s, radius_m: 600}\n" % ll(8 * nm, 0)[1:-1]
    cases = {
        "open-sea-head-on": target("head-on", 7 * nm, 100, 180, 12, 200, 32),
        "open-sea-crossing-starboard": target("from-starboard", 4 * nm, 3.5 * nm, 270, 12, 180, 30),
        "open-sea-crossing-port": target("from-port", 4 * nm, -3.5 * nm, 90, 12, 180, 30),
        "open-sea-overtaking": target("slow-coaster", 1.5 * nm, 50, 0, 4, 90, 15),
        "open-sea-multi-ship": (target("head-on", 7 * nm, 300, 180, 12, 200, 32) +
                                target("from-starboard", 4.5 * nm, 3.5 * nm, 270, 12, 180, 30) +
                                target("slow-coaster", 1.5 * nm, -80, 0, 4, 90, 15) +
                                target("ferry", 5 * nm, -3 * nm, 80, 16, 120, 20, ", preset: esso-osaka")),
    }
    for name, targets in cases.items():
        write_scenario(name + ".yaml",
                       "name: %s\n# Open sea (no map): an encounter set for COLREGs situations.\n" % name +
                       own(0, 0, 0, 12) + goal +
                       "conditions: {visibility: 1.0, wind: 0.2, wave: 0.1, congestion: 0.3}\n" +
                       "targets:\n" + targets + PLANNER)


def archipelago():
    rng = random.Random(7)
    feats = []
    k = 0
    for i in range(6):
        for j in range(6):
            cn = 4000 + i * 5200 + rng.uniform(-900, 900)
            ce = 4000 + j * 5200 + rng.uniform(-900, 900)
            r = rng.uniform(500, 1300)
            k += 1
            if (i, j) == (2, 3):  # an atoll: a lagoon as a hole
                outer = blob(rng, cn, ce, 1500, n=18, rough=0.1)
                hole = list(reversed(blob(rng, cn, ce, 800, n=12, rough=0.1)))
                feats.append(feature("land", "atoll", [outer, hole]))
            elif (i + j) % 7 == 3:
                feats.append(feature("shoal", "shoal-%d" % k, [blob(rng, cn, ce, r * 0.8, n=10)]))
            else:
                feats.append(feature("land", "island-%d" % k, [blob(rng, cn, ce, r, n=rng.randint(10, 18))]))
    write_map("archipelago.geojson", feats)
    write_scenario("archipelago.yaml",
                   "name: archipelago\nmap: archipelago.geojson\n"
                   "origin: {lat: %.2f, lon: %.2f}\n" % (LAT0, LON0) +
                   own(1000, 1000, 45, 12) +
                   "goal: {%s, radius_m: 800}\n" % ll(30500, 30500)[1:-1] +
                   "conditions: {visibility: 0.9, wind: 0.3, wave: 0.2, congestion: auto}\n"
                   "targets:\n" + target("inter-island-ferry", 16000, 30000, 270, 14, 120, 20) +
                   target("fishing-vessel", 25000, 12000, 135, 6, 40, 9) + PLANNER)


def strait():
    rng = random.Random(11)
    # North and south coasts of a strait about 6 km wide running east-west, 36 km long.
    north = [(4000, -2000)]
    for e in range(0, 36001, 3000):
        north.append((3200 + rng.uniform(-500, 500) + (900 if 15000 < e < 21000 else 0), e))
    north += [(4000, 38000), (12000, 38000), (12000, -2000)]
    south = [(-12000, -2000), (-12000, 38000), (-4000, 38000)]
    for e in range(36000, -1, -3000):
        south.append((-3200 + rng.uniform(-500, 500) - (900 if 15000 < e < 21000 else 0), e))
    south.append((-4000, -2000))
    feats = [feature("land", "north-coast", [list(reversed(north))]),
             feature("land", "south-coast", [south]),
             feature("shoal", "middle-bank", [blob(rng, 900, 11000, 700, n=10, rough=0.2)]),
             feature("restricted", "anchorage", [[(-1200, 25000), (-1200, 28000), (-2600, 28000), (-2600, 25000)]])]
    write_map("strait.geojson", feats)
    fog = [to_lonlat(-3500, 16000), to_lonlat(-3500, 21000), to_lonlat(3500, 21000), to_lonlat(3500, 16000)]
    write_scenario("strait-crossing.yaml",
                   "name: strait-crossing\nmap: strait.geojson\n"
                   "origin: {lat: %.2f, lon: %.2f}\n" % (LAT0, LON0) +
                   own(0, 0, 90, 12) +
                   "goal: {%s, radius_m: 800}\n" % ll(0, 34000)[1:-1] +
                   "conditions:\n  visibility: 1.0\n  wind: 0.2\n  wave: 0.1\n  congestion: 0.3\n"
                   "  schedule: [{t_s: 1800, wind: 0.5}]\n"
                   "  zones: [{name: fog-bank, polygon: %s, visibility: 0.1}]\n" % json.dumps(fog) +
                   "targets:\n" + target("ferry-1", 2600, 12500, 180, 14, 120, 20) +
                   target("ferry-2", -2600, 23000, 0, 12, 120, 20) +
                   target("westbound-tanker", 1700, 33000, 270, 11, 250, 40, ", preset: esso-osaka") +
                   PLANNER)


def large():
    rng = random.Random(23)
    feats = []
    k = 0
    for i in range(21):
        for j in range(16):
            cn = 3000 + i * 3000 + rng.uniform(-500, 500)
            ce = 3000 + j * 3000 + rng.uniform(-500, 500)
            k += 1
            if (i * 16 + j) % 15 == 4:  # leave some open water
                continue
            kind = "shoal" if k % 11 == 0 else "land"
            feats.append(feature(kind, "islet-%d" % k, [blob(rng, cn, ce, rng.uniform(250, 600), n=rng.randint(8, 14))]))
    write_map("large.geojson", feats)
    targets = ""
    for t in range(24):
        n = rng.uniform(2000, 64000)
        e = rng.uniform(2000, 48000)
        targets += target("t%02d" % t, n, e, rng.choice([0, 90, 180, 270]) + rng.uniform(-20, 20),
                          rng.uniform(6, 16), rng.uniform(60, 200), 25)
    write_scenario("large.yaml",
                   "name: large\nmap: large.geojson\n"
                   "origin: {lat: %.2f, lon: %.2f}\n" % (LAT0, LON0) +
                   own(1500, 1500, 45, 10) +
                   "goal: {%s, radius_m: 1000}\n" % ll(66000, 50000)[1:-1] +
                   "conditions: {visibility: 0.8, wind: 0.3, wave: 0.3, congestion: auto}\n"
                   "targets:\n" + targets + PLANNER)


if __name__ == "__main__":
    open_sea()
    archipelago()
    strait()
    large()
