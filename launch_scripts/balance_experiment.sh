#!/usr/bin/env bash
# The load-leveling experiment of thesis section 2.5.2 (figs. 2-6, 2-7): 3 sim_nodes on
# scenes/balance_30.yaml, all 30 objects on node 1 at the start, the offload rule switched on
# at step 50; an outside CPU load (two busy processes pinned to node 1's core) from step 150 to 350.
# Node 1 runs alone on core 0, nodes 2 and 3 share core 1 (taskset), so the outside load slows
# node 1 only and the shared core makes nodes 2 and 3 the slower machines.
# Outputs in --out DIR: objects.png (objects per node vs step), iter.png (smoothed iteration
# time per node vs step), summary.json (also printed on stdout), the metrics and logs.
# --rule static is the baseline: no balancing, the objects spread 10 / 10 / 10 from the start
# (the default partition), the same pinning and load; its spread is what the iteration times
# scatter by with no migration at all.
# DSIM_BALANCE_FLAGS: more sim_node flags for every node (e.g. "--balance-dead-band 0.15").
# Usage: launch_scripts/balance_experiment.sh [--rule thesis|spread|static] [--steps 500] [--start 50]
#        [--load-from 150] [--load-until 350] [--rate 100] [--out DIR] [--domain N] [--no-load]
set -euo pipefail
source "$(dirname "$0")/common.sh"
rule=thesis steps=500 start=50 load_from=150 load_until=350 rate=100 domain=$(( 120 + $$ % 100 )) load=1
out=$DSIM_ROOT/balance_out
while [ $# -gt 0 ]; do
  case "$1" in
    --rule) rule=$2; shift 2 ;;
    --steps) steps=$2; shift 2 ;;
    --start) start=$2; shift 2 ;;
    --load-from) load_from=$2; shift 2 ;;
    --load-until) load_until=$2; shift 2 ;;
    --rate) rate=$2; shift 2 ;;
    --out) out=$2; shift 2 ;;
    --domain) domain=$2; shift 2 ;;
    --no-load) load=0; shift ;;
    -h|--help) sed -n '2,16p' "$0"; exit 0 ;;
    *) echo "balance_experiment.sh: unknown argument $1 (see --help)" >&2; exit 2 ;;
  esac
done
case "$rule" in thesis|spread|static) ;; *) echo "balance_experiment.sh: --rule must be thesis, spread or static, got '$rule'" >&2; exit 2 ;; esac
dsim_ensure_binaries sim_node
command -v python3 >/dev/null || { echo "balance_experiment.sh: needs python3 (launch_scripts/install_deps.sh installs it)" >&2; exit 1; }
mkdir -p "$out"
rm -f "$out"/m*.jsonl "$out"/*.png "$out"/summary.json
scene=$DSIM_ROOT/scenes/balance_30.yaml
cores=$(nproc)
core_b=$(( cores > 1 ? 1 : 0 ))
pids=()
busy=""
cleanup() {
  [ -n "$busy" ] && { pkill -P "$busy" 2>/dev/null; kill "$busy" 2>/dev/null; } || true
  for p in "${pids[@]}"; do kill "$p" 2>/dev/null || true; done
  wait 2>/dev/null || true
}
trap cleanup EXIT INT TERM
if [ "$rule" = static ]; then
  common=(${DSIM_BALANCE_FLAGS:-} --scene "$scene" --nodes 3 --steps $(( steps + 20 )) --rate "$rate" --balance off
          --domain "$domain")
  joiner=()
else
  common=(${DSIM_BALANCE_FLAGS:-} --scene "$scene" --nodes 1 --steps $(( steps + 20 )) --rate "$rate" --balance on
          --balance-start "$start" --balance-rule "$rule" --domain "$domain")
  joiner=(--own none)
fi
for k in 2 3; do
  taskset -c "$core_b" "$DSIM_BIN/sim_node" --node-id $k "${joiner[@]}" "${common[@]}" --metrics "$out/m$k.jsonl" 2>"$out/node$k.log" &
  pids+=($!)
done
sleep 1
taskset -c 0 "$DSIM_BIN/sim_node" --node-id 1 "${common[@]}" --metrics "$out/m1.jsonl" 2>"$out/node1.log" &
pids+=($!)
step_of_node1() { tail -n 1 "$out/m1.jsonl" 2>/dev/null | sed -n 's/.*"step":\([0-9]*\).*/\1/p'; }
if [ "$load" = 1 ]; then
  until [ "$(step_of_node1)" != "" ] && [ "$(step_of_node1)" -ge "$load_from" ]; do sleep 0.01; done
  # Two busy processes: node 1 keeps a third of its core (alone, it would keep half, as nodes 2
  # and 3 do on theirs).
  taskset -c 0 sh -c 'sh -c "while :; do :; done" & while :; do :; done' &
  busy=$!
  echo "balance_experiment: outside load on core 0 (node 1) from step $(step_of_node1)" >&2
  until [ "$(step_of_node1)" -ge "$load_until" ]; do sleep 0.01; done
  pkill -P "$busy" 2>/dev/null || true; kill "$busy"; wait "$busy" 2>/dev/null || true; busy=""
  echo "balance_experiment: outside load stopped at step $(step_of_node1)" >&2
fi
for p in "${pids[@]}"; do wait "$p"; done
pids=()
python3 "$DSIM_ROOT/tools/balance_report.py" --dir "$out" --steps "$steps" --start "$start" \
  --load-from "$( [ "$load" = 1 ] && echo "$load_from" || echo -1 )" --load-until "$load_until" --rule "$rule" \
  >"$out/summary.json"
if command -v gnuplot >/dev/null; then
  gnuplot -e "dir='$out'; start=$start; lf=$load_from; lu=$load_until; withload=$load" "$DSIM_ROOT/tools/balance_plots.gp"
else
  echo "balance_experiment: gnuplot not found; no plots (launch_scripts/install_deps.sh installs gnuplot-nox)" >&2
fi
cat "$out/summary.json"
