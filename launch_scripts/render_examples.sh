#!/usr/bin/env bash
# The pictures of docs/rendering.md: one frame of each thesis example (figs. 2-8, 2-9, 2-10), made by the
# project's own commands (dsim run, then dsim render at the instant shown).
# Usage: launch_scripts/render_examples.sh [--out DIR (default docs/images)]
set -euo pipefail
source "$(dirname "$0")/common.sh"
out=$DSIM_ROOT/docs/images
while [ $# -gt 0 ]; do
  case "$1" in
    --out) out=$2; shift 2 ;;
    -h|--help) sed -n '2,4p' "$0"; exit 0 ;;
    *) echo "render_examples.sh: unknown argument $1 (see --help)" >&2; exit 2 ;;
  esac
done
dsim_ensure_binaries dsim
mkdir -p "$out"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

# name  steps  instant(s)  camera eye  camera target
examples=(
  "human_figure 2500 2.5 1.3,-2.4,1.7 0,0,1.35"
  "lattice_5x5 1400 2.8 0.9,-2.6,1.9 0,0,1.55"
  "spiked_squash 140 0.28 0.45,-0.85,0.55 -0.12,0,0.22"
)
for e in "${examples[@]}"; do
  read -r name steps at eye target <<<"$e"
  scene=$DSIM_ROOT/scenes/$name.yaml
  "$DSIM_BIN/dsim" run --scene "$scene" --steps "$steps" --out "$work/$name.jsonl" >/dev/null
  # At 1/instant frames per second of sim time the second frame is the state at the instant.
  fps=$(awk -v t="$at" 'BEGIN { printf "%.9g", 1 / t }')
  "$DSIM_BIN/dsim" render --states "$work/$name.jsonl" --scene "$scene" --out "$work/$name" --fps "$fps" \
    --width 480 --height 360 --camera-eye "$eye" --camera-target "$target" --json >/dev/null
  cp "$work/$name/frame_000002.png" "$out/$name.png"
  echo "render_examples: $out/$name.png (t = $at s; dsim run --scene scenes/$name.yaml --steps $steps, then dsim render)"
done
