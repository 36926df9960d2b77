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
cmake --build build-fuzz -j"$(nproc)" --target fuzz_scenario fuzz_ship_file fuzz_geojson fuzz_ais
work="$(mktemp -d)"
mkdir -p "$work/scenario" "$work/ship" "$work/geojson" "$work/ais"
cp maps/*.yaml tests/data/closed-bay.yaml "$work/scenario/"
cp tests/data/s175_clarke.yaml tests/data/explicit_ship.yaml "$work/ship/"
cp maps/strait.geojson maps/archipelago.geojson maps/charts/gibraltar/tss.geojson tests/data/closed-bay.geojson tests/data/fuzz/*.json "$work/geojson/"
cp maps/ais/*.nmea "$work/ais/"
export ASAN_OPTIONS=detect_leaks=1 LSAN_OPTIONS="suppressions=$PWD/.ci/lsan.supp:print_suppressions=0"
for t in scenario ship geojson ais; do
  exe=build-fuzz/tests/fuzz/fuzz_${t/ship/ship_file}
  echo "== fuzzing ${t} for ${seconds} s"
  "$exe" -seed=1 -max_total_time="$seconds" -max_len=65536 -rss_limit_mb=4096 -print_final_stats=1 \
    -artifact_prefix="$work/crash-$t-" "$work/$t" 2>&1 | tail -n 12
done
rm -rf "$work"
echo "fuzzing: no crash"
