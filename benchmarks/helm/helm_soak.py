#!/usr/bin/env python3
"""The helm soak (issue #31 item 5) through the NMEA loop, as an autopilot would run it.

`dqsd simulate` sails the own ship on the MMG model among 50 AIS targets on the large map and
sends RMC/HDT/ROT and AIS over loopback TCP; `dqsd helm` hears them, replans every 10 simulated
seconds with a 0.25 s deadline and steers the ship by APB/XTE. Both run at 20 times real time for
6 simulated hours (18 minutes of wall time). The traffic is the library soak's (BM_ReplanSoak in
benchmarks/planner/replan_latency_benchmark.cpp): the map's 24 ships, the same ships half an hour
behind and two of them an hour behind, dead-reckoned back along their courses. The own ship sails
at 7 kn so that the passage (about 81 km) lasts the 6 hours.

What it reports (and writes to OUT/soak.json): the helm's replans, failed replans and replan
times (its own counts, written to stderr at exit), its resident memory after the first simulated
hour and at the end (sampled from /proc), and the passage (goal, least distance) from
simulation.json. A benchmark, not a test: nothing here is asserted.

    python3 benchmarks/helm/helm_soak.py --dqsd build/dqsd --out /tmp/helm-soak [--hours 6]
"""
import argparse
import json
import math
import pathlib
import re
import signal
import socket
import subprocess
import sys
import time

import yaml

REPO = pathlib.Path(__file__).resolve().parents[2]
SPEED = 20.0  # simulated seconds per wall-clock second


def free_port():
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def dead_reckoned_back(target, back_s, suffix):
    """The target `back_s` earlier on its course (a flat earth over a few nm: 1852 m per minute of
    latitude, the longitude scaled by the cosine of the latitude)."""
    t = dict(target)
    d_m = back_s * t["speed_kn"] * 1852.0 / 3600.0
    c = math.radians(t["course_deg"])
    lat = t["position"]["lat"] - d_m * math.cos(c) / (1852.0 * 60.0)
    lon = t["position"]["lon"] - d_m * math.sin(c) / (1852.0 * 60.0 * math.cos(math.radians(lat)))
    t["position"] = {"lat": round(lat, 7), "lon": round(lon, 7)}
    t["id"] = t["id"] + suffix
    return t


def scenarios(out):
    """ship.yaml (the simulator's: 50 targets) and helm.yaml (the helm's: none, it hears AIS)."""
    large = yaml.safe_load((REPO / "maps" / "large.yaml").read_text())
    large["map"] = str(REPO / "maps" / large["map"])
    large["own_ship"]["start"]["speed_kn"] = 7
    large["time"] = "2026-12-17T08:00:00Z"
    large.setdefault("planner", {})
    large["planner"].update({"name": "sst", "time_s": 2, "seed": 1})
    large["smoothing"] = {"enabled": False}
    base = [t for t in large["targets"] if "waypoints" not in t]
    targets = list(large["targets"])
    for i, t in enumerate(base * 3):
        if len(targets) >= 50:
            break
        first = i < len(base)
        targets.append(dead_reckoned_back(t, 1800.0 if first else 3600.0,
                                          "-30min" if first else "-60min"))
    ship = dict(large, name="helm-soak", targets=targets)
    helm = {k: v for k, v in ship.items() if k != "targets"}
    (out / "ship.yaml").write_text(yaml.safe_dump(ship, sort_keys=False))
    (out / "helm.yaml").write_text(yaml.safe_dump(helm, sort_keys=False))
    return len(targets)


def resident_mib(pid):
    try:
        for line in pathlib.Path(f"/proc/{pid}/status").read_text().splitlines():
            if line.startswith("VmRSS:"):
                return int(line.split()[1]) / 1024.0
    except OSError:
        pass
    return None


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--dqsd", default=str(REPO / "build" / "dqsd"))
    ap.add_argument("--out", required=True, help="a new or empty directory")
    ap.add_argument("--hours", type=float, default=6.0, help="simulated hours (6)")
    a = ap.parse_args()
    out = pathlib.Path(a.out)
    out.mkdir(parents=True, exist_ok=True)
    if any(out.iterdir()):
        sys.exit(f"helm_soak: {out} is not empty")
    n = scenarios(out)
    to_helm, from_helm = free_port(), free_port()
    helm_err = open(out / "helm.err", "w")
    helm = subprocess.Popen(
        [a.dqsd, "helm", str(out / "helm.yaml"),
         "--nmea-in", f"tcp-listen://127.0.0.1:{to_helm}",
         "--nmea-out", f"tcp-listen://127.0.0.1:{from_helm}",
         "--clock", "stream", "--replan-s", "10", "--deadline-s", "0.25",
         "--first-deadline-s", "2", "--ais-range-nm", "100", "--status-s", "0"],
        stdout=subprocess.DEVNULL, stderr=helm_err)
    ship = subprocess.Popen(
        [a.dqsd, "simulate", str(out / "ship.yaml"),
         "--nmea-in", f"tcp://127.0.0.1:{from_helm}", "--nmea-out", f"tcp://127.0.0.1:{to_helm}",
         "--speed", str(SPEED), "--time-limit-s", str(3600.0 * a.hours), "--json"],
        stdout=open(out / "simulation.json", "w"), stderr=open(out / "ship.err", "w"))
    t0 = time.monotonic()
    samples = []  # (simulated s, resident MiB of the helm)
    while ship.poll() is None:
        samples.append(((time.monotonic() - t0) * SPEED, resident_mib(helm.pid)))
        time.sleep(5.0)
    samples.append(((time.monotonic() - t0) * SPEED, resident_mib(helm.pid)))
    helm.send_signal(signal.SIGTERM)
    helm.wait(timeout=60)
    helm_err.close()
    err = (out / "helm.err").read_text()
    counts = re.search(r"plans (\d+) \(risk (\d+), failed (\d+)\)", err)
    times = re.search(r"replan time \(ms\) p50 (\d+), p99 (\d+), max (\d+)", err)
    sim = json.loads((out / "simulation.json").read_text() or "{}")
    after_1h = next((m for s, m in samples if s >= 3600.0), None)
    end = samples[-1][1]
    result = {
        "targets": n,
        "simulated_h": samples[-1][0] / 3600.0,
        "ship_exit": ship.returncode,
        "helm_exit": helm.returncode,
        "status": sim.get("status"),
        "least_distance_nm": sim.get("least_distance_nm"),
        "plans": int(counts.group(1)) if counts else None,
        "failed_plans": int(counts.group(3)) if counts else None,
        "replan_p50_ms": int(times.group(1)) if times else None,
        "replan_p99_ms": int(times.group(2)) if times else None,
        "replan_max_ms": int(times.group(3)) if times else None,
        "resident_1h_mib": after_1h,
        "resident_end_mib": end,
        "resident_growth_after_1h": end / after_1h - 1.0 if after_1h else None,
        "samples": samples,
    }
    (out / "soak.json").write_text(json.dumps(result, indent=1))
    print(json.dumps({k: v for k, v in result.items() if k != "samples"}, indent=1))


if __name__ == "__main__":
    main()
