#!/usr/bin/env bash
# Configures and builds pushgrasp. Usage: scripts/build.sh [--sanitize]
#   default     Release build in build/ (the CLI lands in build/bin/pushgrasp)
#   --sanitize  AddressSanitizer + UBSan build in build-asan/ with Clang, PUSHGRASP_EXPENSIVE_CHECKS
#               and the fuzz targets linked with libFuzzer (tests/fuzz/README.md)
# Warnings are errors in both, as in CI.
set -euo pipefail
cd "$(dirname "$0")/.."

build_dir=build
flags=(-DCMAKE_BUILD_TYPE=Release -DPUSHGRASP_WERROR=ON)
if [ "${1:-}" = "--sanitize" ]; then
  build_dir=build-asan
  # -O1 keeps CGAL usable under the sanitizers; NDEBUG stays off so CGAL's own checks run too,
  # and so do ours: PUSHGRASP_EXPENSIVE_CHECKS (CheckInvariants() after every region operation)
  # is built and run only here. Clang, because libFuzzer comes with it: one sanitizer build serves
  # the tests and the fuzz targets, each fuzzed for 30 s (CI's 45-minute budget). No benchmarks:
  # their smoke runs are Release-only, so building them here would only cost CI minutes.
  flags=(-DCMAKE_CXX_COMPILER=clang++-14 -DPUSHGRASP_FUZZ=ON -DPUSHGRASP_FUZZ_SECONDS=30
         -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g" -DPUSHGRASP_SANITIZE=ON
         -DPUSHGRASP_EXPENSIVE_CHECKS=ON -DPUSHGRASP_WERROR=ON -DPUSHGRASP_BUILD_BENCH=OFF)
fi

cmake -S . -B "$build_dir" -G Ninja "${flags[@]}" >/dev/null
# Two parallel jobs: each CGAL translation unit needs up to 2.5 GB.
cmake --build "$build_dir" -j 2
