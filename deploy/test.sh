#!/usr/bin/env bash
# The README's test command: installs what it needs, builds and runs the whole test suite.
#
#   bash deploy/test.sh            # release + asan-ubsan + tsan presets, then 60 s of fuzzing
#   LANDSLIDE_TEST_PRESETS=release LANDSLIDE_FUZZ_SECONDS=0 bash deploy/test.sh   # quick
set -euo pipefail
cd "$(dirname "$0")/.."

bash deploy/install-deps.sh

presets=${LANDSLIDE_TEST_PRESETS:-"release asan-ubsan tsan"}
for preset in $presets; do
  echo "== preset $preset"
  start=$(date +%s)
  cmake --preset "$preset" > /dev/null
  cmake --build --preset "$preset"
  echo "== build ($preset): $(( $(date +%s) - start )) s"
  ctest --preset "$preset"
done

fuzz_seconds=${LANDSLIDE_FUZZ_SECONDS:-60}
if [ "$fuzz_seconds" -gt 0 ]; then
  echo "== fuzzing scene parsing + validation for $fuzz_seconds s"
  bash tests/fuzz/run.sh "$fuzz_seconds"
fi
echo "== all tests passed"
