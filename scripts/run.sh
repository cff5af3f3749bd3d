#!/usr/bin/env bash
# Quick start, command 1: installs what is missing, builds, and runs the main job on the default
# scene. Extra arguments go to `pushgrasp regions` (e.g. a scene file of your own).
set -euo pipefail
cd "$(dirname "$0")/.."
./scripts/install-deps.sh
./scripts/build.sh >/dev/null
if [ $# -eq 0 ]; then set -- data/scenes/tabletop.yaml; fi
./build/bin/pushgrasp regions "$@"
