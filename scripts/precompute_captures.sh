#!/usr/bin/env bash
# Regenerates the shipped capture traces, data/captures (data/captures/README.md), with
# `pushgrasp precompute`: traced afresh into a new folder (nothing is read from the old traces),
# which then replaces the old trace folders. Run it after kCaptureModelVersion changes
# (regions/capture_model_version.hpp).
#
#   scripts/precompute_captures.sh          what is shipped today: the juice box of
#                                           data/scenes/tabletop.yaml, push-grasp at 0.16 m and sweep,
#                                           the cereal box's sweep, and the sweeps of the figure
#                                           scenes' boxes (the regression cases plan with them)
#   scripts/precompute_captures.sh --all    every box of every scene in data/scenes, every aperture
#
# PUSHGRASP=path/to/pushgrasp overrides the binary (default: build/bin/pushgrasp).
set -euo pipefail

root=$(cd "$(dirname "$0")/.." && pwd)
bin=${PUSHGRASP:-$root/build/bin/pushgrasp}
out=$root/data/captures
if [ ! -x "$bin" ]; then
  echo "precompute_captures: no $bin; build first (scripts/build.sh) or set PUSHGRASP" >&2
  exit 1
fi

fresh=$(mktemp -d "$root/data/.captures.XXXXXX")
trap 'rm -rf "$fresh"' EXIT

if [ "${1:-}" = "--all" ]; then
  for scene in "$root"/data/scenes/*.yaml; do
    "$bin" precompute "$scene" --cache "$fresh" --no-shipped
  done
else
  "$bin" precompute "$root/data/scenes/tabletop.yaml" --cache "$fresh" --no-shipped --object juice_box --aperture 0.16
  "$bin" precompute "$root/data/scenes/tabletop.yaml" --cache "$fresh" --no-shipped --object cereal_box --action sweep
  # The paper's figure scenes: their large boxes and the dumbbell are only swept.
  "$bin" precompute "$root/data/scenes/fig7_shelf.yaml" --cache "$fresh" --no-shipped --object big_box --action sweep
  "$bin" precompute "$root/data/scenes/fig1_table.yaml" --cache "$fresh" --no-shipped --object dumbbell --action sweep
fi

mkdir -p "$out"
find "$out" -mindepth 1 -maxdepth 1 -type d -exec rm -rf {} +
mv "$fresh"/* "$out"/
du -sh "$out"
