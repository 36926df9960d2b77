#!/usr/bin/env python3
"""Writes the 22 Imazu encounter problems as dqsd scenarios (maps/imazu/imazu-NN.yaml) and as
DNV maritime-schema 0.2.0 traffic situations (maps/imazu/imazu-NN.json, docs/scenarios.md): the
same ships, the targets' straight courses as two waypoints each (the start, and where they are
after twice the own ship's time to the origin).

Geometry (Imazu 1987, as transcribed in Sawada, Sato & Majima, J. Mar. Sci. Technol. 26 (2021)
509-524, and in the TUD-RL environments of Hart et al. that cite it): the own ship sails from
(-6, 0) to (6, 0) nautical miles on course 000; every target passes the origin at the same time
as the own ship would (30 min at 12 kn); targets that the own ship overtakes sail at 0.7 of its
speed. Target courses are relative to the own course (positive to starboard). Where the two
transcriptions differ, the choice is noted below.

Run from the repository root: python3 maps/imazu/generate_imazu.py
"""
import json
import math
import os

# Problem: [(course_deg, speed_fraction), ...]
SLOW = 0.7
PROBLEMS = {
    1: [(180, 1)],
    2: [(-90, 1)],
    3: [(0, SLOW)],
    4: [(45, 1)],
    5: [(180, 1), (-90, 1)],
    6: [(-10, 1), (-45, 1)],
    7: [(0, SLOW), (-45, 1)],
    8: [(180, 1), (-90, 1)],  # both transcriptions give problem 5's courses; kept as given
    9: [(-30, 1), (-90, 1)],
    10: [(-90, 1), (15, 1)],
    11: [(90, 1), (-30, 1)],
    12: [(180, 1), (-45, 1), (-10, 1)],  # three targets, as in the later TUD-RL transcription
    13: [(180, 1), (10, 1), (45, 1)],
    14: [(-10, 1), (-45, 1), (-90, 1)],
    15: [(0, SLOW), (-45, 1), (-90, 1)],
    16: [(45, 1), (90, 1), (-90, 1)],
    17: [(0, SLOW), (10, 1), (-45, 1)],
    18: [(-135, 1), (-15, 1), (-30, 1)],
    19: [(15, 1), (-15, 1), (-135, 1)],
    20: [(0, SLOW), (-15, 1), (-90, 1)],
    21: [(-15, 1), (15, 1), (-90, 1)],
    22: [(0, SLOW), (-90, 1), (-30, 1)],  # TUD-RL repeats problem 15 here; this is the other transcription's
}

NM = 1852.0
ORIGIN = (20.0, 135.0)  # lat, lon: open water in the Philippine Sea
# WGS84 radii of curvature at the origin's latitude (meridian M, prime vertical N): over 12 nm
# they place positions within a metre of dqsd's azimuthal equidistant projection (a sphere would
# be 0.4 % off here, 50 m at 6 nm).
_A, _F = 6378137.0, 1 / 298.257223563
_E2 = _F * (2 - _F)
_S2 = math.sin(math.radians(ORIGIN[0])) ** 2
M_RADIUS = _A * (1 - _E2) / (1 - _E2 * _S2) ** 1.5
N_RADIUS = _A / math.sqrt(1 - _E2 * _S2)
OWN_KN = 12.0
T_S = 6 * NM / (OWN_KN * 1852.0 / 3600.0)


def geo(x_north_m, y_east_m):
    lat = ORIGIN[0] + math.degrees(x_north_m / M_RADIUS)
    lon = ORIGIN[1] + math.degrees(y_east_m / (N_RADIUS * math.cos(math.radians(ORIGIN[0]))))
    return lat, lon


def scenario(n, targets):
    lat0, lon0 = geo(-6 * NM, 0.0)
    lat1, lon1 = geo(6 * NM, 0.0)
    lines = [
        f"name: imazu-{n:02d}",
        f"# Imazu problem {n} (maps/imazu/generate_imazu.py): own ship (-6, 0) -> (6, 0) nm, course 000 at {OWN_KN:g} kn;",
        "# every target passes the origin when the own ship would. Written by the generator: edit it, not this file.",
        "own_ship:",
        "  preset: esso-osaka",
        f"  start: {{lat: {lat0:.7f}, lon: {lon0:.7f}, heading_deg: 0, speed_kn: {OWN_KN:g}}}",
        "  navigator: {skill: -0.2, physical: -0.1, mental: -0.2}",
        f"goal: {{lat: {lat1:.7f}, lon: {lon1:.7f}, radius_m: 600}}",
        "conditions: {visibility: 1.0, wind: 0.2, wave: 0.1, congestion: 0.3}",
        "targets:",
    ]
    for i, (course, frac) in enumerate(targets, 1):
        v = OWN_KN * frac * 1852.0 / 3600.0
        c = math.radians(course)
        x, y = -v * T_S * math.cos(c), -v * T_S * math.sin(c)
        lat, lon = geo(x, y)
        lines.append(
            f"  - {{id: ts{i}, position: {{lat: {lat:.7f}, lon: {lon:.7f}}}, course_deg: {course % 360:g}, "
            f"speed_kn: {OWN_KN * frac:.4g}, length_m: 200, beam_m: 32}}")
    lines += ["planner: {name: sst, time_s: 10, seed: 1}", "smoothing: {enabled: true}", ""]
    return "\n".join(lines)


def position(lat, lon):
    return {"lat": round(lat, 7), "lon": round(lon, 7)}


def situation(n, targets):
    """The problem in maritime-schema 0.2.0's TrafficSituation layout (speeds in knots, angles in
    degrees); the own ship names no dimensions, so dqsd takes its default preset (esso-osaka), as
    the YAML does."""
    lat0, lon0 = geo(-6 * NM, 0.0)
    lat1, lon1 = geo(6 * NM, 0.0)
    own = {
        "static": {"id": 1, "name": "own ship"},
        "initial": {"position": position(lat0, lon0), "sog": OWN_KN, "cog": 0.0, "heading": 0.0},
        "waypoints": [{"position": position(lat0, lon0)},
                      {"position": position(lat1, lon1), "leg": {"sog": OWN_KN}}],
    }
    ships = []
    for i, (course, frac) in enumerate(targets, 1):
        v = OWN_KN * frac * 1852.0 / 3600.0
        c = math.radians(course)
        x, y = -v * T_S * math.cos(c), -v * T_S * math.sin(c)
        start = position(*geo(x, y))
        end = position(*geo(-x, -y))  # through the origin, as far beyond it
        kn = float(f"{OWN_KN * frac:.4g}")
        ships.append({
            "static": {"id": i + 1, "name": f"ts{i}", "dimensions": {"length": 200.0, "width": 32.0}},
            "initial": {"position": start, "sog": kn, "cog": float(course % 360),
                        "heading": float(course % 360)},
            "waypoints": [{"position": start}, {"position": end, "leg": {"sog": kn}}],
        })
    doc = {
        "version": "0.2.0",
        "title": f"imazu-{n:02d}",
        "description": f"Imazu problem {n} (maps/imazu/generate_imazu.py): own ship (-6, 0) -> (6, 0) nm, "
                       f"course 000 at {OWN_KN:g} kn; every target passes the origin when the own ship would. "
                       "Written by the generator: edit it, not this file.",
        "ownShip": own,
        "targetShips": ships,
    }
    return json.dumps(doc, indent=4) + "\n"


def main():
    here = os.path.dirname(os.path.abspath(__file__))
    for n, targets in PROBLEMS.items():
        with open(os.path.join(here, f"imazu-{n:02d}.yaml"), "w") as f:
            f.write(scenario(n, targets))
        with open(os.path.join(here, f"imazu-{n:02d}.json"), "w") as f:
            f.write(situation(n, targets))


if __name__ == "__main__":
    main()
