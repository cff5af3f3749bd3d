#!/usr/bin/env bash
# Runs the fuzz targets (tests/fuzz/README.md) longer than the test suite does, keeping each
# target's corpus between runs. Usage: scripts/fuzz.sh [TARGET|all] [SECONDS]
#   TARGET   scene, hand, simulation, robot_description, urdf, stl or obj (default: all)
#   SECONDS  per target (default 600)
set -euo pipefail
cd "$(dirname "$0")/.."
which=${1:-all}
seconds=${2:-600}
./scripts/install-deps.sh
./scripts/build.sh --sanitize
targets=(scene hand simulation robot_description urdf stl obj)
if [ "$which" != all ]; then targets=("$which"); fi
for target in "${targets[@]}"; do
  if [ ! -x "build-asan/bin/fuzz_$target" ]; then
    echo "fuzz: no target '$target' (scene, hand, simulation, robot_description, urdf, stl, obj)" >&2
    exit 2
  fi
  # The seeds are the ones the ctest entry uses: its command line, from CTestTestfile.cmake.
  echo "fuzz: $target for $seconds s"
  PUSHGRASP_FUZZ_SECONDS=$seconds PUSHGRASP_FUZZ_SEED=${PUSHGRASP_FUZZ_SEED:-0} PUSHGRASP_FUZZ_CORPUS="$PWD/build-asan/fuzz-corpus/$target" \
    ctest --test-dir build-asan -R "^fuzz\.$target\$" --output-on-failure
done
