#!/usr/bin/env bash
# The cost of distribution, in CPU time: the sum over the nodes of their CPU time per world
# step with N nodes against one node's, and where it goes (tools/cpu_breakdown.py: own
# objects, remote objects' receive / apply / pairs, the broadphase, publishing, DDS threads).
# CPU time, not wall time: a loaded machine inflates it far less than the elapsed time, so the
# figures hold where the scaling's wall-clock ones do not.
# Usage: launch_scripts/distribution_cost.sh [--nodes "1 4"] [--scene FILE] [--steps 300]
#        [--from-step 50] [--mode async|sync] [--rounds 3] [--bin DIR]... [--domain D]
# --bin DIR: a folder with a sim_node binary (default build/bin); several are run in
# alternating rounds (e.g. the binary before a change and after it), every N in each round.
# Prints one JSON object per run ({"bin","nodes","round","cpu_ms_per_world_step",...}) and a
# summary per binary: the medians of the sum of the nodes' process CPU per world step, the
# ratio of each N to N = 1, and the medians of the wall-clock rate (the slowest node's steps/s).
set -euo pipefail
source "$(dirname "$0")/common.sh"
nodes_list="1 4" scene=$DSIM_ROOT/scenes/bench_400.yaml steps=300 from_step=50 mode=async
rounds=3 bins=() domain=${DSIM_DOMAIN:-$(( 200 + $$ % 25 ))}
while [ $# -gt 0 ]; do
  case "$1" in
    --nodes) nodes_list=$2; shift 2 ;;
    --scene) scene=$2; shift 2 ;;
    --steps) steps=$2; shift 2 ;;
    --from-step) from_step=$2; shift 2 ;;
    --mode) mode=$2; shift 2 ;;
    --rounds) rounds=$2; shift 2 ;;
    --bin) bins+=("$2"); shift 2 ;;
    --domain) domain=$2; shift 2 ;;
    -h|--help) awk 'NR > 1 && !/^#/ {exit} NR > 1' "$0"; exit 0 ;;
    *) echo "distribution_cost.sh: unknown argument $1 (see --help)" >&2; exit 2 ;;
  esac
done
[ ${#bins[@]} -gt 0 ] || { dsim_ensure_binaries sim_node; bins=("$DSIM_BIN"); }
work=$(mktemp -d)
dsim_cleanup_on_exit "$work"
results="$work/results.jsonl"
for r in $(seq 1 "$rounds"); do
  for bin in "${bins[@]}"; do
    for n in $nodes_list; do
      rm -f "$work"/m*.jsonl
      for k in $(seq 1 "$n"); do
        "$bin/sim_node" --node-id "$k" --nodes "$n" --scene "$scene" --mode "$mode" \
          --steps "$steps" --domain "$domain" --metrics "$work/m$k.jsonl" 2>"$work/e$k.log" &
        pids+=($!)
      done
      for p in "${pids[@]}"; do
        wait "$p" || { echo "distribution_cost.sh: a node failed:" >&2; cat "$work"/e*.log >&2; exit 1; }
      done
      pids=()
      line=$(python3 "$DSIM_ROOT/tools/cpu_breakdown.py" --from-step "$from_step" "$work"/m*.jsonl |
        python3 -c 'import json,sys; j=json.load(sys.stdin); j.update(bin=sys.argv[1], round=int(sys.argv[2]), scene=sys.argv[3], mode=sys.argv[4]); print(json.dumps(j))' \
          "$bin" "$r" "$(basename "$scene" .yaml)" "$mode")
      echo "$line" | tee -a "$results"
      domain=$(( domain >= 232 ? 100 : domain + 1 ))  # DDS domain ids end at 232
    done
  done
done
python3 - "$results" <<'PY'
import json, statistics, sys
runs = [json.loads(l) for l in open(sys.argv[1])]
out = {}
for b in dict.fromkeys(r["bin"] for r in runs):
    by_n = {}
    for r in runs:
        if r["bin"] == b:
            by_n.setdefault(r["nodes"], []).append(r["cpu_ms_per_world_step"])
    med = {n: {k: round(statistics.median(t[k] for t in ts), 4) for k in ts[0]} for n, ts in by_n.items()}
    entry = {"cpu_ms_per_world_step_median": {str(n): m for n, m in sorted(med.items())}}
    rates = {}
    for r in runs:
        if r["bin"] == b and r.get("world_steps_per_s"):
            rates.setdefault(r["nodes"], []).append(r["world_steps_per_s"])
    entry["world_steps_per_s_median"] = {
        str(n): round(statistics.median(v), 1) for n, v in sorted(rates.items())}
    if 1 in med:
        entry["process_cpu_ratio_to_1_node"] = {
            str(n): round(m["process"] / med[1]["process"], 3) for n, m in sorted(med.items())}
    out[b] = entry
print(json.dumps({"summary": out}))
PY
