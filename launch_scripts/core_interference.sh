#!/usr/bin/env bash
# What two busy cores give the physics on this machine: physics_bench's partition ceiling of
# bench_400 (the physics of each node's share, in one process) measured alone on core 0 and at
# the same time as a second copy on core 1, in alternating rounds. On cores that do not slow
# each other down the two agree; where they share a physical core, caches or memory bandwidth,
# the paired ceiling is the most that sim_nodes on both busy cores can reach over one node,
# whatever the data plane costs (docs/benchmarks.md).
# Usage: launch_scripts/core_interference.sh [--rounds K] [--steps N] [--nodes M]
# Prints one JSON object: per round the alone and paired step times (ms) of the whole scene and
# of the largest share of M nodes, and the medians with the ceilings alone (whole / share) and
# paired (whole alone / share paired: both cores busy against one).
set -euo pipefail
source "$(dirname "$0")/common.sh"
rounds=3 steps=400 nodes=2
while [ $# -gt 0 ]; do
  case "$1" in
    --rounds) rounds=$2; shift 2 ;;
    --steps) steps=$2; shift 2 ;;
    --nodes) nodes=$2; shift 2 ;;
    -h|--help) sed -n '2,11p' "$0"; exit 0 ;;
    *) echo "core_interference.sh: unknown argument $1 (see --help)" >&2; exit 2 ;;
  esac
done
command -v jq >/dev/null || { echo "core_interference.sh: needs jq (launch_scripts/install_deps.sh installs it)" >&2; exit 1; }
[ "$(nproc)" -ge 2 ] || { echo "core_interference.sh: needs at least 2 cores (this machine has $(nproc))" >&2; exit 1; }
dsim_ensure_binaries physics_bench
work=$(mktemp -d)
dsim_cleanup_on_exit "$work"
bench=("$DSIM_BIN/physics_bench" --repeats 1 --steps 10 --sizes 25 --scaling-steps 5
       --partition-nodes 1 "$nodes" --partition-steps "$steps")
# {whole, share}: ms per step of the whole scene and of the largest share.
summarise='.partition_ceiling as $p | {whole: ($p[0].node_ms_per_step[0]), share: ($p[1].node_ms_per_step | max)}'
for r in $(seq 1 "$rounds"); do
  taskset -c 0 "${bench[@]}" > "$work/alone.json"
  taskset -c 1 "${bench[@]}" > "$work/other.json" &
  pids+=($!)
  taskset -c 0 "${bench[@]}" > "$work/paired.json"
  wait "${pids[-1]}"
  jq -c -n --slurpfile a "$work/alone.json" --slurpfile p "$work/paired.json" \
    "{alone: (\$a[0] | $summarise), paired: (\$p[0] | $summarise)}" >> "$work/rounds.jsonl"
done
jq -s -c --argjson nodes "$nodes" '
  def median: sort | if length % 2 == 1 then .[length / 2 | floor] else (.[length / 2 - 1] + .[length / 2]) / 2 end;
  (map(.alone.whole) | median) as $alone_whole | (map(.alone.share) | median) as $alone_share |
  (map(.paired.whole) | median) as $paired_whole | (map(.paired.share) | median) as $paired_share |
  {scene: "bench_400", nodes: $nodes, rounds: .,
   alone_ms: {whole: $alone_whole, share: $alone_share}, paired_ms: {whole: $paired_whole, share: $paired_share},
   ceiling_alone: ($alone_whole / $alone_share), ceiling_paired: ($alone_whole / $paired_share), paired_slowdown: ($paired_whole / $alone_whole)}' "$work/rounds.jsonl"
