#!/usr/bin/env bash
# Quick start, command 2: installs what is missing, builds, and runs the whole test suite
# (unit, property, sampling-soundness and regression tests, plus a smoke run of the benchmarks).
# Usage: scripts/test.sh [--sanitize]   (--sanitize: the ASan + UBSan build, as CI also runs)
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/install-deps.sh
./scripts/build.sh "$@"
build_dir=build
if [ "${1:-}" = "--sanitize" ]; then build_dir=build-asan; fi
export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1
export LSAN_OPTIONS=suppressions=$PWD/tests/lsan.supp:print_suppressions=0  # third-party leaks only
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
ctest --test-dir "$build_dir" --output-on-failure -j 2
