#!/usr/bin/env bash
# The data plane's floor on emulated machines: build/bin/dds_mesh (Fast DDS alone, sim_node's
# ModalStateBatch topic, QoS and gate, no physics, none of sim_node's bookkeeping) in the
# machines of launch_scripts/machines.sh (each process in a CPU cgroup of --quota of a core). N
# processes write --objects / N states each per step and spin --work-ms / N ms of CPU per step in
# place of the physics, so that the quota throttles them as it throttles sim_nodes; --work-mb is
# the memory that work streams through (split like the objects: it evicts Fast DDS's data from
# the caches between messages as the physics does; 0 spins in registers only). What N machines
# could reach if the nodes' only cost besides their share of the world's work were the
# transport: set beside machines.sh's sim_node figures on the same quota, it tells what sim_node
# adds (the pairs with remote objects, its own handling of the states, its other topics).
# Usage: launch_scripts/data_plane.sh [--quota 0.25] [--period-us 5000] [--nodes "1 2 4 8"]
#        [--objects 400] [--work-ms 6] [--work-mb 0] [--steps 1500] [--from-step 100] [--async-bound 2]
#        [--runs 3] [--domain D] [--timing]
# --timing: each node also writes NodeTiming as sim_node does beside a batch every step (every
# 50 ms), on its topic and QoS.
# Prints one JSON object per run ({"nodes","round","steps_per_s","wait_fraction",
# "states_received_per_step" (summed over the nodes: (N - 1) x --objects when none is lost),
# "cpu_ms_per_world_step": {"process","dds_threads","thread_less_work"}}) and a summary: the
# medians per N and the speedup over 1 machine.
set -euo pipefail
source "$(dirname "$0")/common.sh"
source "$(dirname "$0")/machines_cgroup.sh"
quota=0.25 period_us=5000 nodes_list="1 2 4 8" objects=400 work_ms=6 work_mb=0 steps=1500 from_step=100
bound=2 runs=3 timing="" domain=${DSIM_DOMAIN:-$(( 150 + $$ % 40 ))}
while [ $# -gt 0 ]; do
  case "$1" in
    --quota) quota=$2; shift 2 ;;
    --period-us) period_us=$2; shift 2 ;;
    --nodes) nodes_list=$2; shift 2 ;;
    --objects) objects=$2; shift 2 ;;
    --work-ms) work_ms=$2; shift 2 ;;
    --work-mb) work_mb=$2; shift 2 ;;
    --steps) steps=$2; shift 2 ;;
    --from-step) from_step=$2; shift 2 ;;
    --async-bound) bound=$2; shift 2 ;;
    --runs) runs=$2; shift 2 ;;
    --timing) timing=--timing; shift ;;
    --domain) domain=$2; shift 2 ;;
    -h|--help) awk 'NR > 1 && !/^#/ {exit} NR > 1' "$0"; exit 0 ;;
    *) echo "data_plane.sh: unknown argument $1 (see --help)" >&2; exit 2 ;;
  esac
done
dsim_ensure_binaries dds_mesh
dsim_machines_init "$quota" "$period_us"
work=$(mktemp -d)
pids=()
cleanup() { dsim_stop_children; dsim_remove_machines; rm -rf "$work"; }
trap cleanup EXIT INT TERM
for r in $(seq 1 "$runs"); do
  for n in $nodes_list; do
    rm -f "$work"/n*.json "$work"/e*.log
    dsim_make_machines "$n"
    for k in $(seq 1 "$n"); do
      # Node k's share of the objects: the counts sim_node's default partition gives.
      share=$(( (k * objects + n - 1) / n - ((k - 1) * objects + n - 1) / n ))
      dsim_in_machine "$k" "$DSIM_BIN/dds_mesh" --node-id "$k" --nodes "$n" --states "$share" \
        --steps "$steps" --from-step "$from_step" --async-bound "$bound" --domain "$domain" $timing \
        --work-us "$(python3 -c "print($work_ms * 1000 * $share / $objects)")" \
        --work-mb "$(python3 -c "print($work_mb * $share / $objects)")" \
        >"$work/n$k.json" 2>"$work/e$k.log" &
      pids+=($!)
    done
    for p in "${pids[@]}"; do wait "$p" || { echo "data_plane.sh: a node failed:" >&2; cat "$work"/e*.log >&2; exit 1; }; done
    pids=()
    dsim_remove_machines
    python3 - "$r" "$quota" "$work"/n*.json <<'PY' | tee -a "$work/runs.jsonl"
import json, sys
nodes = [json.load(open(p)) for p in sys.argv[3:]]
work_ms = sum(n["work_us"] for n in nodes) / 1e3
cpu = {k: sum(n["cpu_ms_per_step"][k] for n in nodes) for k in ("process", "dds_threads", "thread")}
print(json.dumps({
    "nodes": len(nodes), "round": int(sys.argv[1]), "quota": float(sys.argv[2]),
    "states": sum(n["states"] for n in nodes), "work_ms_per_world_step": round(work_ms, 4),
    "steps_per_s": round(min(n["steps_per_s"] for n in nodes), 2),
    "states_received_per_step": round(sum(n["states_received_per_step"] for n in nodes), 2),
    "wait_fraction": [round(n["wait_fraction"], 4) for n in sorted(nodes, key=lambda n: n["node_id"])],
    "cpu_ms_per_world_step": {"process": round(cpu["process"], 4),
                              "dds_threads": round(cpu["dds_threads"], 4),
                              "thread_less_work": round(cpu["thread"] - work_ms, 4)}}))
PY
    domain=$(( domain >= 232 ? 100 : domain + 1 ))
  done
done
python3 - "$work/runs.jsonl" <<'PY'
import json, statistics, sys
runs = [json.loads(l) for l in open(sys.argv[1])]
by_n = {}
for r in runs:
    by_n.setdefault(r["nodes"], []).append(r)
summary = []
for n, rs in sorted(by_n.items()):
    summary.append({
        "nodes": n, "runs": len(rs),
        "steps_per_s": round(statistics.median(r["steps_per_s"] for r in rs), 2),
        "max_wait_fraction": round(statistics.median(max(r["wait_fraction"]) for r in rs), 4),
        "cpu_ms_per_world_step": {k: round(statistics.median(r["cpu_ms_per_world_step"][k] for r in rs), 4)
                                  for k in rs[0]["cpu_ms_per_world_step"]}})
one = next((s for s in summary if s["nodes"] == 1), None)
for s in summary:
    if one:
        s["speedup"] = round(s["steps_per_s"] / one["steps_per_s"], 3)
        s["cpu_ratio_to_1"] = round(s["cpu_ms_per_world_step"]["process"] /
                                    one["cpu_ms_per_world_step"]["process"], 3)
print(json.dumps({"summary": summary}))
PY
