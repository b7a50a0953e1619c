#!/usr/bin/env bash
# Drum sounds scheduled 1/15 s ahead (thesis sections 3.3-3.4, fig. 3-1): raw positions,
# smoothing + velocity, the Kalman filter, and the Kalman filter with multiple-model
# cancellation, on the same trace: hits on time, timing error, false hits, missed hits.
# Definitions in predictor/hit_eval.h. Default trace: the shipped synthetic drummer
# (test/data/synthetic_drum_seed2.csv, head at 0.8 m); any trace in the format of docs/file_formats.md with
# z up works with --trace F --drum-height H.
# Writes DIR/hits.png (stick height, true contacts and each method's sounds over the first
# seconds) and DIR/summary.json; prints the JSON with --json, else a table.
# A real take: --trace LEFT --trace RIGHT --hits HITS.csv [--lag S] [--units-per-m U] scores
# the two hands against the kit's MIDI hits (docs/file_formats.md "Drum hits"; no plot).
# Usage: launch_scripts/musicworld_eval.sh [--trace F --drum-height H] [--json] [--out DIR]
#        launch_scripts/musicworld_eval.sh --trace L --trace R --hits H [--lag S] [--units-per-m U] [--json]
set -euo pipefail
source "$(dirname "$0")/common.sh"
trace=$DSIM_ROOT/test/data/synthetic_drum_seed2.csv height=0.8 json=0 out=$DSIM_ROOT/musicworld_eval_out
traces=() real=()
while [ $# -gt 0 ]; do
  case "$1" in
    --trace) trace=$2; traces+=(--trace "$2"); shift 2 ;;
    --hits|--lag|--units-per-m) real+=("$1" "$2"); shift 2 ;;
    --drum-height) height=$2; shift 2 ;;
    --json) json=1; shift ;;
    --out) out=$2; shift 2 ;;
    -h|--help) sed -n '2,13p' "$0"; exit 0 ;;
    *) echo "musicworld_eval.sh: unknown argument $1 (see --help)" >&2; exit 2 ;;
  esac
done
dsim_ensure_binaries dsim
mkdir -p "$out"
if [ ${#real[@]} -gt 0 ]; then
  "$DSIM_BIN/dsim" musicworld-eval "${traces[@]}" "${real[@]}" --json >"$out/summary.json"
  if [ "$json" = 1 ]; then cat "$out/summary.json"; else "$DSIM_BIN/dsim" musicworld-eval "${traces[@]}" "${real[@]}"; fi
  exit 0
fi
"$DSIM_BIN/dsim" musicworld-eval --trace "$trace" --drum-height "$height" --json --dump "$out" >"$out/summary.json"
if command -v gnuplot >/dev/null; then
  gnuplot -e "dir='$out'; h=$height" "$DSIM_ROOT/tools/hits_plot.gp"
else
  echo "musicworld_eval.sh: gnuplot not found; no plot (launch_scripts/install_deps.sh installs gnuplot-nox)" >&2
fi
if [ "$json" = 1 ]; then
  cat "$out/summary.json"
else
  "$DSIM_BIN/dsim" musicworld-eval --trace "$trace" --drum-height "$height"
  echo "musicworld_eval: plot $out/hits.png, JSON $out/summary.json" >&2
fi
