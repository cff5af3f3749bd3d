#!/usr/bin/env bash
# Runs one libFuzzer target for a bounded time on a fresh corpus seeded with the given files.
# Usage: run_fuzz.sh TARGET SECONDS DICT SEED_FILE... ; PUSHGRASP_FUZZ_SECONDS, when set, overrides
# SECONDS; PUSHGRASP_FUZZ_CORPUS (default: a temporary folder, removed after) keeps what it finds;
# PUSHGRASP_FUZZ_SEED (default 1, so that a test run is repeatable; 0 draws one) seeds the mutations.
# Fails on any crash, sanitizer report, timeout (an input slower than 20 s), out-of-memory or
# oracle finding; libFuzzer then writes the input as crash-*/timeout-*/oom-* in the working folder.
set -euo pipefail
target=$1 seconds=${PUSHGRASP_FUZZ_SECONDS:-$2} dict=$3
shift 3
corpus=${PUSHGRASP_FUZZ_CORPUS:-}
seeds=$(mktemp -d)
temporary_corpus=
cleanup() { rm -rf "$seeds" ${temporary_corpus:+"$temporary_corpus"}; }
trap cleanup EXIT
if [ -z "$corpus" ]; then temporary_corpus=$(mktemp -d); corpus=$temporary_corpus; fi
mkdir -p "$corpus"
for seed in "$@"; do cp "$seed" "$seeds/$(basename "$(dirname "$seed")")_$(basename "$seed")"; done
# detect_leaks=0: urdfdom's and assimp's global state is not a finding. -rss_limit_mb: a loader
# that accepts an input must not need gigabytes for it.
export ASAN_OPTIONS=detect_leaks=0:abort_on_error=1
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
"$target" -max_total_time="$seconds" -seed="${PUSHGRASP_FUZZ_SEED:-1}" -timeout=20 -rss_limit_mb=3072 -max_len=65536 \
  -dict="$dict" -print_final_stats=1 "$corpus" "$seeds"
