#!/usr/bin/env bash
# Builds the libFuzzer target (fuzz preset) and runs it for N seconds (default 60) on a
# corpus seeded with every bundled and invalid scene. Exits non-zero on a crash, a leak,
# undefined behaviour or a 10 s hang; the offending input is left in build/fuzz/artifacts/.
set -euo pipefail
cd "$(dirname "$0")/../.."
seconds=${1:-60}
cmake --preset fuzz > /dev/null
cmake --build --preset fuzz
corpus=build/fuzz/corpus
mkdir -p "$corpus" build/fuzz/artifacts
cp scenes/*.yaml tests/scenes/*.yaml tests/scenes/invalid/*.yaml "$corpus"/
build/fuzz/tests/fuzz/scene_fuzz -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 \
  -artifact_prefix=build/fuzz/artifacts/ -print_final_stats=1 "$corpus" 2>&1 | tail -n 12
