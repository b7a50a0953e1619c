#!/usr/bin/env bash
# The load-leveling experiment of thesis section 2.5.2 (figs. 2-6, 2-7): 3 sim_nodes, all 30
# objects on node 1 at the start, the offload rule switched on at --start; an outside CPU load
# (a busy process) on node 1's machine from step --load-from to --load-until.
#
# The three machines (--isolation):
#   cgroup   each node in its own CPU cgroup with a quota of --speeds of a core (default
#            0.6,0.45,0.45: machines of set, unequal speeds, 1.5 cores in all, leaving the rest
#            to DDS's threads and the machine), period --period-us; the outside load runs in
#            node 1's group, so it takes node 1's quota, not another node's. cgroup v1 (`cpu`
#            controller) or v2 (`cpu.max`), as the machine has; needs write access (root).
#            With the outside load each machine also gets its own core (taskset) where there
#            are 3 or more; on 2, node 1's machine (node 1 and the load) gets core 0 and nodes 2
#            and 3 share core 1. A thread that a quota throttles and that may run on either core
#            comes back on whichever is free, with cold caches: the CPU time of fixed work
#            (bench/work_noise) spread 1.49x (90th over 10th percentile) unpinned in a 0.6-core
#            group, 1.06x pinned, 1.05x with no quota; the nodes' work per object swung by 40 %
#            over tens of steps unpinned and by 3 % pinned. Unpinned, the busy process in node
#            1's group also ran on whichever core was free and node 1's speed swung with what
#            the other nodes did (at a constant 7 objects under the load its T read 4.5 to 10
#            ms). Nodes 2 and 3 sharing core 1 are somewhat slower than their quotas (speed
#            factors 2.4-2.5 on 0.45-core quotas), which the balancer measures like any speed.
#            Without the load (the static baseline, --noise-floor) no node is pinned: node 1
#            alone on its core is a faster machine than the two that share the other (speed
#            factors 2.06 against 2.19 on equal 0.5-core quotas, a static spread of 0.11-0.19
#            against 0.06-0.08 unpinned), and the baseline is of equal machines.
#   taskset  a core per node (node k on core k-1; the load on node 1's core) where there are 4
#            cores or more; on fewer, node 1 alone on core 0 and nodes 2 and 3 sharing core 1.
#   auto     (default) cgroup where the cgroup file system is writable, else taskset (it says so).
# The nodes run unpaced (--rate 0) under the bounded-asynchrony gate, so an iteration is the
# node's own compute, several ms on scenes/balance_30_steady.yaml (heavy like objects,
# no contacts: an object's cost does not jump).
# --rule static is the baseline: no balancing, the objects spread 10 / 10 / 10 from the start
# (the default partition), on equal machines (every quota the mean of --speeds unless --speeds
# is given) and without the load unless --load is given: its spread is the noise floor.
# --split A,B,C (static only): objects 1..A on node 1, the next B on node 2, the rest on node
# 3, in place of the default partition: the noise floor of a given split, e.g. --speeds
# 0.6,0.45,0.45 --split 12,9,9 (the quotas' balance) with --load for the pinned cores of the
# load experiment (read the steps before the load).
# --cooldown, --dead-band: sim_node's --balance-cooldown and --balance-dead-band, by default
# what sim_node ships (10 steps, 0.10), so that the experiment measures the shipped rule. Tried
# instead (docs/balancing.md): --cooldown 5 --dead-band 0.15, which balanced sooner by T under
# the load (a median 10 steps against 28, spread rule, 5 runs each) but gave a slower world
# there (88 against 101 steps/s) and no node's waits lower.
# --runs K: K runs in DIR/run1..K, then a JSON object with each run's summary and the medians
# (tools/balance_report.py --aggregate). The plots are those of the last run.
# Outputs in --out DIR: objects.png (objects per node vs step), iter.png (the balancer's T per
# node vs step), summary.json (also printed on stdout), the metrics and logs.
# --noise-floor: no nodes; the machines' own noise in the CPU time of fixed work (bench/work_noise)
# alone and three at once, as JSON.
# DSIM_BALANCE_FLAGS: more sim_node flags for every node (e.g. "--async-bound 3";
# a --balance-dead-band there takes the place of --dead-band).
# Usage: launch_scripts/balance_experiment.sh [--rule thesis|spread|static] [--steps 500] [--start 50]
#        [--load-from 150] [--load-until 350] [--no-load|--load] [--rate HZ (0: unpaced)]
#        [--isolation auto|cgroup|taskset] [--speeds 0.6,0.45,0.45] [--period-us 5000]
#        [--scene FILE] [--split A,B,C] [--cooldown STEPS (10)] [--dead-band F (0.10)] [--runs K] [--out DIR] [--domain N] [--noise-floor]
set -euo pipefail
source "$(dirname "$0")/common.sh"
source "$(dirname "$0")/machines_cgroup.sh"
rule=thesis steps=500 start=50 load_from=150 load_until=350 rate=0 domain=$(( 120 + $$ % 100 ))
noise_floor=0 split="" load=default load_on_unix="" load_off_unix="" isolation=auto speeds="" period_us=5000 runs=1 cooldown=10 dead_band=0.10 scene=$DSIM_ROOT/scenes/balance_30_steady.yaml
out=$DSIM_ROOT/balance_out
args=("$@")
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
    --load) load=1; shift ;;
    --isolation) isolation=$2; shift 2 ;;
    --speeds) speeds=$2; shift 2 ;;
    --split) split=$2; shift 2 ;;
    --period-us) period_us=$2; shift 2 ;;
    --scene) scene=$2; shift 2 ;;
    --runs) runs=$2; shift 2 ;;
    --cooldown) cooldown=$2; shift 2 ;;
    --dead-band) dead_band=$2; shift 2 ;;
    --noise-floor) noise_floor=1; shift ;;
    -h|--help) awk 'NR > 1 && !/^#/ {exit} NR > 1' "$0"; exit 0 ;;
    *) echo "balance_experiment.sh: unknown argument $1 (see --help)" >&2; exit 2 ;;
  esac
done
case "$rule" in thesis|spread|static) ;; *) echo "balance_experiment.sh: --rule must be thesis, spread or static, got '$rule'" >&2; exit 2 ;; esac
case "$isolation" in auto|cgroup|taskset) ;; *) echo "balance_experiment.sh: --isolation must be auto, cgroup or taskset, got '$isolation'" >&2; exit 2 ;; esac
[[ "$dead_band" =~ ^0?\.[0-9]+$|^0$ ]] || { echo "balance_experiment.sh: --dead-band must be a fraction in [0, 1), got '$dead_band'" >&2; exit 2; }
if [ -n "$split" ]; then
  [[ "$split" =~ ^[0-9]+,[0-9]+,[0-9]+$ ]] || { echo "balance_experiment.sh: --split needs 3 object counts A,B,C, got '$split'" >&2; exit 2; }
  [ "$rule" = static ] || { echo "balance_experiment.sh: --split is for --rule static (the balancing rules start with all objects on node 1)" >&2; exit 2; }
fi
[[ "$runs" =~ ^[1-9][0-9]*$ ]] || { echo "balance_experiment.sh: --runs must be a positive integer, got '$runs'" >&2; exit 2; }
command -v python3 >/dev/null || { echo "balance_experiment.sh: needs python3 (launch_scripts/install_deps.sh installs it)" >&2; exit 1; }

if [ "$runs" -gt 1 ]; then
  # Each run is this script again with --runs 1 in its own folder and domain.
  mkdir -p "$out"
  for k in $(seq 1 "$runs"); do
    bash "$0" "${args[@]}" --runs 1 --out "$out/run$k" --domain $(( (domain + k) % 230 )) >/dev/null
    echo "balance_experiment: run $k of $runs: $(cat "$out/run$k/summary.json")" >&2
  done
  python3 "$DSIM_ROOT/tools/balance_report.py" --aggregate "$out"/run*/summary.json | tee "$out/summary.json"
  for f in objects.png iter.png series.dat; do [ -f "$out/run$runs/$f" ] && cp "$out/run$runs/$f" "$out/"; done
  exit 0
fi

[ "$load" = default ] && { [ "$rule" = static ] && load=0 || load=1; }
if [ -z "$speeds" ]; then
  speeds=0.6,0.45,0.45
  [ "$rule" = static ] && speeds=0.5,0.5,0.5
fi
IFS=, read -r -a speed <<<"$speeds"
[ "${#speed[@]}" = 3 ] || { echo "balance_experiment.sh: --speeds needs 3 values (cores per node), got '$speeds'" >&2; exit 2; }
dsim_ensure_binaries sim_node
mkdir -p "$out"
rm -f "$out"/m*.jsonl "$out"/*.png "$out"/summary.json

# ---- the machines -------------------------------------------------------------------------
groups=()
acct_groups=()  # v1 with cpuacct mounted apart: a cpuacct group per node beside its cpu group
dsim_machine_period_us=$period_us
if [ "$isolation" != taskset ]; then
  if ! dsim_cgroups_find; then
    [ "$isolation" = cgroup ] && echo "balance_experiment: no writable CPU cgroup (/sys/fs/cgroup/cpu or cgroup v2 cpu.max); run as root or use --isolation taskset" >&2
    [ "$isolation" = cgroup ] && exit 1
    echo "balance_experiment: CPU cgroups cannot be written here; falling back to taskset" >&2
    isolation=taskset
  else
    isolation=cgroup
  fi
fi
cleanup() {
  dsim_stop_children
  dsim_remove_machines
}
pids=()
trap cleanup EXIT INT TERM
# in_machine K CMD...: runs CMD on node K's machine (its group, or its core), in place of the
# calling (sub)shell, so that `in_machine K CMD &` leaves in $! the pid of CMD itself.
in_machine() {
  local k=$1; shift
  if [ "$isolation" = cgroup ]; then
    local pin=()
    [ -n "${core[$((k - 1))]:-}" ] && pin=(taskset -c "${core[$((k - 1))]}")
    dsim_exec_in "${groups[$((k - 1))]}" "${acct_groups[$((k - 1))]:-}" "${pin[@]}" "$@"
  else
    exec taskset -c "${core[$((k - 1))]}" "$@"
  fi
}
core=()
# The CPUs this script may use (its affinity: in a container, not necessarily 0, 1, ...).
read -r -a cpu <<<"$(python3 -c 'import os; print(*sorted(os.sched_getaffinity(0)))')"
cores=${#cpu[@]}
if [ "$isolation" = cgroup ]; then
  # The cores: see --isolation cgroup above.
  if [ "$load" = 1 ] && [ "$noise_floor" = 0 ]; then
    if [ "$cores" -ge 3 ]; then
      core=("${cpu[0]}" "${cpu[1]}" "${cpu[2]}")
    elif [ "$cores" = 2 ]; then
      core=("${cpu[0]}" "${cpu[1]}" "${cpu[1]}")
    fi
  fi
  # A node's speed factor counts what the rest of its group uses of the quota (its DDS threads,
  # the outside load): sim_node reads the group's usage (cgroup v1: in the cpuacct hierarchy).
  for k in 1 2 3; do
    dsim_make_machine "dsim_balance_$$_node$k" "${speed[$((k - 1))]}"
    groups+=("$dsim_machine_cpu")
    acct_groups+=("$dsim_machine_acct")
  done
  echo "balance_experiment: cgroup $dsim_cg_kind machines of ${speeds} of a core (period ${period_us} us)${core:+, node 1 on core ${core[0]}${core[1]:+, nodes 2 and 3 on cores ${core[1]} and ${core[2]}}}" >&2
else
  if [ "$cores" -ge 4 ]; then
    core=("${cpu[0]}" "${cpu[1]}" "${cpu[2]}")
    echo "balance_experiment: taskset, a core per node (${core[*]})" >&2
  else
    core=("${cpu[0]}" "${cpu[$(( cores > 1 ? 1 : 0 ))]}" "${cpu[$(( cores > 1 ? 1 : 0 ))]}")
    if [ "$cores" = 1 ]; then
      echo "balance_experiment: taskset on 1 core: all three nodes on core ${core[0]}" >&2
    else
      echo "balance_experiment: taskset on $cores cores: node 1 alone on core ${core[0]}, nodes 2 and 3 sharing core ${core[1]}" >&2
    fi
  fi
fi

# ---- the machines' own noise (--noise-floor) ----------------------------------------------
# No nodes: bench/work_noise (fixed chunks of memory-bound work, each timed with the thread's
# CPU clock) alone on node 1's machine, then three copies at once, one on each machine. What
# their chunks' CPU time spreads is the floor under the nodes' work_s on these machines.
if [ "$noise_floor" = 1 ]; then
  [ -x "$DSIM_BIN/work_noise" ] || { echo "balance_experiment: $DSIM_BIN/work_noise not built" >&2; exit 1; }
  alone=$( (in_machine 1 "$DSIM_BIN/work_noise" --label alone) )
  for k in 1 2 3; do (in_machine "$k" "$DSIM_BIN/work_noise" --label "machine$k" >"$out/noise$k.json") & pids+=($!); done
  for p in "${pids[@]}"; do wait "$p"; done
  pids=()
  python3 -c 'import json, sys
alone = json.loads(sys.argv[1]); together = [json.load(open(p)) for p in sys.argv[2:]]
print(json.dumps({"isolation": "'"$isolation"'", "speeds": "'"$speeds"'", "alone": alone, "together": together,
                  "p90_over_p10_together_median": sorted(t["p90_over_p10"] for t in together)[1]}))' \
    "$alone" "$out/noise1.json" "$out/noise2.json" "$out/noise3.json" | tee "$out/summary.json"
  exit 0
fi

# ---- the nodes ----------------------------------------------------------------------------
if [ "$rule" = static ]; then
  common=(${DSIM_BALANCE_FLAGS:-} --scene "$scene" --nodes 3 --steps $(( steps + 20 )) --rate "$rate" --balance off
          --domain "$domain")
  joiner=()
else
  common=(${DSIM_BALANCE_FLAGS:-} --scene "$scene" --nodes 1 --steps $(( steps + 20 )) --rate "$rate" --balance on
          --balance-start "$start" --balance-rule "$rule" --balance-cooldown "$cooldown" --domain "$domain")
  [[ " ${DSIM_BALANCE_FLAGS:-} " == *" --balance-dead-band "* ]] || common+=(--balance-dead-band "$dead_band")
  joiner=(--own none)
fi
# --split: each node's ids (sim_node --own), "none" for a count of 0.
own=("" "" "")
if [ -n "$split" ]; then
  IFS=, read -r -a part <<<"$split"
  first=1
  for k in 0 1 2; do
    own[$k]=none
    [ "${part[k]}" -gt 0 ] && own[$k]=$(seq -s, "$first" $(( first + part[k] - 1 )))
    first=$(( first + part[k] ))
  done
fi
own_of() { if [ -n "${own[$(( $1 - 1 ))]}" ]; then echo "--own ${own[$(( $1 - 1 ))]}"; fi; }
for k in 2 3; do
  in_machine $k "$DSIM_BIN/sim_node" --node-id $k "${joiner[@]}" $(own_of $k) "${common[@]}" --metrics "$out/m$k.jsonl" 2>"$out/node$k.log" &
  pids+=($!)
done
sleep 1
in_machine 1 "$DSIM_BIN/sim_node" --node-id 1 $(own_of 1) "${common[@]}" --metrics "$out/m1.jsonl" 2>"$out/node1.log" &
node1=$!
pids+=($node1)
step_of_node1() { tail -n 1 "$out/m1.jsonl" 2>/dev/null | sed -n 's/.*"step":\([0-9]*\).*/\1/p'; }
# Waits until node 1 is at step $1 or has stopped.
wait_step() {
  until [ "$(step_of_node1)" != "" ] && [ "$(step_of_node1)" -ge "$1" ]; do
    kill -0 "$node1" 2>/dev/null || return 0
    sleep 0.01
  done
}
if [ "$load" = 1 ]; then
  wait_step "$load_from"
  in_machine 1 sh -c 'while :; do :; done' &
  busy=$!
  load_on_unix=$(date +%s.%N)  # the report finds node 1's step at this time in its metrics
  pids+=($busy)
  echo "balance_experiment: outside load on node 1's machine from step $(step_of_node1)" >&2
  wait_step "$load_until"
  kill -KILL "$busy" 2>/dev/null || true  # a busy loop: nothing to clean up
  load_off_unix=$(date +%s.%N)
  wait "$busy" 2>/dev/null || true
  pids=("${pids[@]:0:3}")
  echo "balance_experiment: outside load stopped at step $(step_of_node1)" >&2
fi
for p in "${pids[@]}"; do wait "$p"; done
pids=()
dsim_remove_machines
python3 "$DSIM_ROOT/tools/balance_report.py" --dir "$out" --steps "$steps" --start "$start" \
  --load-from "$( [ "$load" = 1 ] && echo "$load_from" || echo -1 )" --load-until "$load_until" --rule "$rule" \
  --isolation "$isolation" --speeds "$speeds" \
  ${load_on_unix:+--load-from-unix "$load_on_unix" --load-until-unix "${load_off_unix:-0}"} >"$out/summary.json"
if command -v gnuplot >/dev/null; then
  # The shaded load: node 1's steps when the load really started and stopped (the report's).
  read -r lf lu < <(python3 -c 'import json, sys; l = json.load(open(sys.argv[1])).get("load") or {}
print(l.get("from", sys.argv[2]), l.get("until", sys.argv[3]))' "$out/summary.json" "$load_from" "$load_until")
  gnuplot -e "dir='$out'; start=$start; lf=$lf; lu=$lu; withload=$load" "$DSIM_ROOT/tools/balance_plots.gp"
else
  echo "balance_experiment: gnuplot not found; no plots (launch_scripts/install_deps.sh installs gnuplot-nox)" >&2
fi
cat "$out/summary.json"
