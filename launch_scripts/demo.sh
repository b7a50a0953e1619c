#!/usr/bin/env bash
# The default demo: the thesis's 25-object experiment (scenes/bench_25.yaml) run for 500 steps
# in one process, with a readable summary, the modal analysis of one of its objects, and the
# per-step states written to $DSIM_DEMO_OUT (default demo_out/).
# Usage: launch_scripts/demo.sh [--scene FILE] [--steps N]
set -euo pipefail
source "$(dirname "$0")/common.sh"
scene=$DSIM_ROOT/scenes/bench_25.yaml
steps=500
while [ $# -gt 0 ]; do
  case "$1" in
    --scene) scene=$2; shift 2 ;;
    --steps) steps=$2; shift 2 ;;
    -h|--help) sed -n '2,5p' "$0"; exit 0 ;;
    *) echo "demo.sh: unknown argument $1 (see --help)" >&2; exit 2 ;;
  esac
done
out=${DSIM_DEMO_OUT:-$DSIM_ROOT/demo_out}
dsim_ensure_binaries dsim
mkdir -p "$out"
echo "== modal analysis of object 1 =="
"$DSIM_BIN/dsim" modes --scene "$scene" --object 1
echo
echo "== reference run =="
"$DSIM_BIN/dsim" run --scene "$scene" --steps "$steps" --out "$out/states.jsonl"
echo
echo "demo: states of every step are in $out/states.jsonl"
