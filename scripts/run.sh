#!/usr/bin/env bash
# Quick start, command 1: installs what is missing, builds, and plans the default scene, the
# paper's Fig. 1 (data/scenes/fig1_table.yaml): the plan is printed, and out/fig1_table/ gets
# plan.json, a picture per step (step_K.svg) and overview.svg. Extra arguments go to
# `pushgrasp plan` instead (e.g. a scene file of your own and --out DIR).
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/install-deps.sh
./scripts/build.sh >/dev/null
if [ $# -eq 0 ]; then set -- data/scenes/fig1_table.yaml --out out/fig1_table; fi
./build/bin/pushgrasp plan "$@"
