#!/usr/bin/env python3
"""The leg optimiser's table (docs/benchmarks.md): `dqsd plan --json` on every shipped scenario
(maps/*.yaml) and Imazu problem (maps/imazu/*.yaml) with a fixed seed and iteration budget (so the
planner's route and the optimiser's result do not depend on the machine), and per scenario the
planner's cost (cost_before), the optimised cost (cost_after), the reduction, the status and the
optimiser's time (smoothing_time_s). Usage: leg_optimiser_table.py DQSD_BINARY REPO_ROOT [ITERATIONS]
"""
import glob
import json
import os
import statistics
import subprocess
import sys
import tempfile


def main():
    dqsd, root = sys.argv[1], sys.argv[2]
    iterations = sys.argv[3] if len(sys.argv) > 3 else "15000"
    files = sorted(glob.glob(os.path.join(root, "maps", "*.yaml"))) + sorted(
        glob.glob(os.path.join(root, "maps", "imazu", "*.yaml")))
    rows, reductions = [], []
    for f in files:
        name = os.path.relpath(f, os.path.join(root, "maps"))
        with tempfile.TemporaryDirectory() as out:
            p = subprocess.run([dqsd, "plan", f, "--json", "--no-track", "--seed", "1",
                                "--iterations", iterations, "--out", out, "--force"],
                               capture_output=True, text=True, timeout=1800)
        if p.returncode != 0:
            rows.append(f"| {name} | – | – | – | error (exit {p.returncode}) | – | – |")
            continue
        j = json.loads(p.stdout)
        if j.get("status") != "exact":
            rows.append(f"| {name} | – | – | – | no route ({j.get('status')}) | – | – |")
            continue
        before, after = j["cost_before"], j["cost_after"]
        red = 100.0 * (before - after) / before
        reductions.append(red)
        rows.append(f"| {name} | {before:.1f} | {after:.1f} | {red:.2f} % | "
                    f"{j['smoothing_status']} | {j['smoothing_knots']} | "
                    f"{j['smoothing_time_s']:.3f} |")
    print("| scenario | planner's cost | optimised cost | reduction | status | legs | time, s |")
    print("|---|---|---|---|---|---|---|")
    print("\n".join(rows))
    if reductions:
        print(f"\nmedian reduction {statistics.median(reductions):.2f} % over "
              f"{len(reductions)} routes; worst {min(reductions):.2f} %")


if __name__ == "__main__":
    main()
