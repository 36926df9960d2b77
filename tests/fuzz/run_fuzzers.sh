#!/usr/bin/env bash
# Builds the fuzz targets with clang and runs each for a bounded time on a corpus seeded from the
# shipped files, with a fixed seed (the inputs come in the same order each run; how many fit in
# the time depends on the machine).
# Usage: tests/fuzz/run_fuzzers.sh [SECONDS_PER_TARGET]
set -euo pipefail
cd "$(dirname "$0")/../.."
seconds="${1:-60}"
CXX=clang++ CC=clang cmake -S . -B build-fuzz -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O2 -g1 -DNDEBUG" -DDQSD_BUILD_FUZZERS=ON \
  -DDQSD_BUILD_TESTS=OFF > /dev/null
cmake --build build-fuzz -j"$(nproc)" --target fuzz_scenario fuzz_ship_file fuzz_geojson fuzz_ais fuzz_route fuzz_situation
work="$(mktemp -d)"
mkdir -p "$work/scenario" "$work/ship" "$work/geojson" "$work/ais" "$work/route" "$work/situation"
cp maps/*.yaml tests/data/closed-bay.yaml "$work/scenario/"
cp tests/data/s175_clarke.yaml tests/data/explicit_ship.yaml "$work/ship/"
cp maps/strait.geojson maps/archipelago.geojson maps/charts/gibraltar/tss.geojson tests/data/closed-bay.geojson tests/data/fuzz/*.json "$work/geojson/"
cp maps/ais/*.nmea "$work/ais/"
cp tests/data/rtz/*.rtz tests/data/s421/*.gml "$work/route/"
cp maps/imazu/imazu-0[1-5].json "$work/situation/"
export ASAN_OPTIONS=detect_leaks=1 LSAN_OPTIONS="suppressions=$PWD/.ci/lsan.supp:print_suppressions=0"
# The targets run side by side, as many at once as there are cores (each fuzzer is one process on
# one core); each one's output is printed when it ends, and any crash fails the script.
fuzz() {
  local t="$1" exe="build-fuzz/tests/fuzz/fuzz_${1/ship/ship_file}"
  "$exe" -seed=1 -max_total_time="$seconds" -max_len=65536 -rss_limit_mb=4096 -print_final_stats=1 \
    -artifact_prefix="$work/crash-$t-" "$work/$t" > "$work/$t.log" 2>&1
}
targets=(scenario ship geojson ais route situation)
jobs="$(nproc)"
failed=0
for ((i = 0; i < ${#targets[@]}; i += jobs)); do
  pids=()
  for t in "${targets[@]:i:jobs}"; do
    echo "== fuzzing ${t} for ${seconds} s"
    fuzz "$t" &
    pids+=("$!:$t")
  done
  for p in "${pids[@]}"; do
    if ! wait "${p%%:*}"; then
      echo "== fuzzing ${p#*:}: FAILED"
      failed=1
    fi
    tail -n 12 "$work/${p#*:}.log" || true
  done
done
if [ "$failed" -ne 0 ]; then
  echo "fuzzing: a target crashed (its input is in the output above)"
  exit 1
fi
rm -rf "$work"
echo "fuzzing: no crash"
