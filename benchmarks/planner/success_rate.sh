#!/usr/bin/env bash
# Planner benchmark (the floor of the planning issue): per shipped scenario, the success rate over
# N seeds within a deadline and the time to the first exact solution. One process per seed (OMPL's
# seed is process-wide). Usage: benchmarks/planner/success_rate.sh [DQSD] [SEEDS] [DEADLINE_S] [PLANNER]
set -euo pipefail
cd "$(dirname "$0")/../.."
dqsd="${1:-./build/dqsd}"; seeds="${2:-20}"; deadline="${3:-10}"; planner="${4:-sst}"
out="$(mktemp -d)"
jobs=()
for scenario in maps/*.yaml; do
  for seed in $(seq 1 "$seeds"); do jobs+=("$scenario $seed"); done
done
printf '%s\n' "${jobs[@]}" | xargs -P "$(nproc)" -L 1 bash -c '
  name=$(basename "$0" .yaml)
  "'"$dqsd"'" plan "$0" --seed "$1" --time "'"$deadline"'" --planner "'"$planner"'" --first-solution --no-smooth \
     --json --out "'"$out"'/$name-$1" > "'"$out"'/$name-$1.json" 2>/dev/null || true'
echo "| scenario | success (${seeds} seeds, ${deadline} s, ${planner}) | median first solution, s | max, s |"
echo "|---|---|---|---|"
for scenario in maps/*.yaml; do
  name=$(basename "$scenario" .yaml)
  python3 - "$out" "$name" "$seeds" <<'PY'
import json, sys, statistics, glob
out, name, seeds = sys.argv[1], sys.argv[2], int(sys.argv[3])
ok, times = 0, []
for s in range(1, seeds + 1):
    try:
        j = json.load(open(f"{out}/{name}-{s}.json"))
    except Exception:
        continue
    if j["status"] == "exact":
        ok += 1
        times.append(j["first_solution_time_s"])
med = f"{statistics.median(times):.2f}" if times else "-"
mx = f"{max(times):.2f}" if times else "-"
print(f"| {name} | {100.0 * ok / seeds:.0f} % | {med} | {mx} |")
PY
done
rm -rf "$out"
