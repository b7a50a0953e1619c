#!/usr/bin/env bash
# Scaling on emulated machines (thesis figs. 2-4, 2-5): each sim_node in its own CPU cgroup with
# a quota of --quota of a core (period --period-us), so that N nodes are N machines of one set
# speed and the 1-machine run at the same quota is the baseline. Every N of --nodes, each mode
# of --modes, each scene, --runs times interleaved (round k runs every configuration once).
# What the emulation does not model: the machines share the host's caches, memory bandwidth and
# kernel (a quota is time on a core, not a core of one's own: on a host with fewer cores than
# the quotas add up to, the quotas are not all met), the network is loopback (--delay adds a
# delay, not a bandwidth), and the DDS threads of a node count against its machine's quota.
# Usage: launch_scripts/machines.sh [--quota 0.25] [--period-us 5000] [--nodes "1 2 3 4 6 8"]
#        [--modes "async sync"] [--scenes "scenes/bench_25.yaml scenes/bench_400.yaml"]
#        [--steps 300] [--from-step 50] [--balance on|off] [--delay MEAN_MS,JITTER_MS]
#        [--runs 5] [--out DIR] [--domain D] [--keep-metrics] [--async-bound B]
#        [--balance-rule thesis|spread] [--pin on|off]
# --pin on: machine k also keeps to core (k - 1) mod the host's cores (taskset), so that a
# throttled node comes back on its own core's caches rather than whichever core is free.
# --keep-metrics: every run's node metrics and logs stay in DIR/runs/<scene>_<mode>_<N>_r<round>/.
# Prints one JSON object per run ({"scene","mode","nodes","quota","steps_per_s","wait_fraction",
# "cpu_ms_per_world_step","objects_ok",...}), then a summary: medians over the runs and the
# speedup over the 1-machine run of the same scene and mode; plots speedup against machines
# beside the ideal line in DIR/speedup_<scene>.png (gnuplot).
set -euo pipefail
source "$(dirname "$0")/common.sh"
source "$(dirname "$0")/machines_cgroup.sh"
quota=0.25 period_us=5000 nodes_list="1 2 3 4 6 8" modes="async sync" steps=300 from_step=50
balance=off delay="" runs=5 keep=0 bound=2 rule=thesis pin=off out=$DSIM_ROOT/machines_out domain=${DSIM_DOMAIN:-$(( 200 + $$ % 20 ))}
scenes="$DSIM_ROOT/scenes/bench_25.yaml $DSIM_ROOT/scenes/bench_400.yaml"
while [ $# -gt 0 ]; do
  case "$1" in
    --quota) quota=$2; shift 2 ;;
    --period-us) period_us=$2; shift 2 ;;
    --nodes) nodes_list=$2; shift 2 ;;
    --modes) modes=$2; shift 2 ;;
    --scenes) scenes=$2; shift 2 ;;
    --steps) steps=$2; shift 2 ;;
    --from-step) from_step=$2; shift 2 ;;
    --balance) balance=$2; shift 2 ;;
    --delay) delay=$2; shift 2 ;;
    --runs) runs=$2; shift 2 ;;
    --out) out=$2; shift 2 ;;
    --domain) domain=$2; shift 2 ;;
    --keep-metrics) keep=1; shift ;;
    --async-bound) bound=$2; shift 2 ;;
    --balance-rule) rule=$2; shift 2 ;;
    --pin) pin=$2; shift 2 ;;
    -h|--help) awk 'NR > 1 && !/^#/ {exit} NR > 1' "$0"; exit 0 ;;
    *) echo "machines.sh: unknown argument $1 (see --help)" >&2; exit 2 ;;
  esac
done
case "$balance" in on|off) ;; *) echo "machines.sh: --balance must be on or off" >&2; exit 2 ;; esac
case "$rule" in thesis|spread) ;; *) echo "machines.sh: --balance-rule must be thesis or spread" >&2; exit 2 ;; esac
case "$pin" in on|off) ;; *) echo "machines.sh: --pin must be on or off" >&2; exit 2 ;; esac
cores=$(nproc)
dsim_ensure_binaries sim_node
dsim_machines_init "$quota" "$period_us"
mkdir -p "$out"
work=$(mktemp -d)
cleanup() { dsim_stop_children; dsim_remove_machines; rm -rf "$work"; }
pids=()
trap cleanup EXIT INT TERM
results=$out/runs.jsonl
: >"$results"
for r in $(seq 1 "$runs"); do
  for scene in $scenes; do
    for mode in $modes; do
      for n in $nodes_list; do
        rm -f "$work"/m*.jsonl "$work"/e*.log
        dsim_make_machines "$n"
        for k in $(seq 1 "$n"); do
          pinned=()
          [ "$pin" = on ] && pinned=(taskset -c $(( (k - 1) % cores )))
          DSIM_INJECT_DELAY="$delay" dsim_in_machine "$k" "${pinned[@]}" "$DSIM_BIN/sim_node" --node-id "$k" --nodes "$n" --scene "$scene" \
            --mode "$mode" --async-bound "$bound" --steps "$steps" --domain "$domain" --balance "$balance" --balance-rule "$rule" --metrics "$work/m$k.jsonl" 2>"$work/e$k.log" &
          pids+=($!)
        done
        for p in "${pids[@]}"; do wait "$p" || { echo "machines.sh: a node failed:" >&2; cat "$work"/e*.log >&2; exit 1; }; done
        pids=()
        dsim_remove_machines
        python3 "$DSIM_ROOT/tools/machines_run.py" --from-step "$from_step" --scene "$(basename "$scene" .yaml)" \
          --mode "$mode" --quota "$quota" --round "$r" --delay "$delay" --balance "$balance" \
          --balance-rule "$rule" --async-bound "$bound" "$work"/m*.jsonl | tee -a "$results"
        if [ "$keep" = 1 ]; then
          kept=$out/runs/$(basename "$scene" .yaml)_${mode}_${n}_r$r
          mkdir -p "$kept" && cp "$work"/m*.jsonl "$work"/e*.log "$kept"/
        fi
        domain=$(( (domain + 1) % 230 ))
      done
    done
  done
done
python3 "$DSIM_ROOT/tools/machines_run.py" --summary "$results" --plot-dir "$out" | tee "$out/summary.json"
