#!/usr/bin/env bash
# Scaling benchmark (thesis figs. 2-4 and 2-5): elapsed time of STEPS steps with 1..MAX nodes,
# lock-step (sync) against bounded asynchrony (async, B = 2), on bench_25 and bench_400.
# Each node is pinned to a core (taskset, node k on core (k-1) mod nproc) so that the figures
# say what the cores did; more nodes than cores oversubscribe them.
# Usage: launch_scripts/scaling.sh [--steps N] [--max-nodes M] [--scenes "a.yaml b.yaml"] [--domain D]
#                                  [--delay MEAN_MS,JITTER_MS]
# --delay: every node's messages leave MEAN +- JITTER ms late (DSIM_INJECT_DELAY: a delaying
# UDP transport; shared memory, data sharing and intra-process delivery off).
# Prints one JSON object per run on stdout ({"scene","mode","nodes","elapsed_s","steps_per_s",
# "wait_fraction":[per node],"bytes_per_object_update"}) and a summary line with the speedups.
set -euo pipefail
source "$(dirname "$0")/common.sh"
steps=500 max_nodes=4 domain=${DSIM_DOMAIN:-61} delay=""
scenes="$DSIM_ROOT/scenes/bench_25.yaml $DSIM_ROOT/scenes/bench_400.yaml"
while [ $# -gt 0 ]; do
  case "$1" in
    --steps) steps=$2; shift 2 ;;
    --max-nodes) max_nodes=$2; shift 2 ;;
    --scenes) scenes=$2; shift 2 ;;
    --domain) domain=$2; shift 2 ;;
    --delay) delay=$2; shift 2 ;;
    -h|--help) sed -n '2,12p' "$0"; exit 0 ;;
    *) echo "scaling.sh: unknown argument $1 (see --help)" >&2; exit 2 ;;
  esac
done
command -v jq >/dev/null || { echo "scaling.sh: needs jq (launch_scripts/install_deps.sh installs it)" >&2; exit 1; }
dsim_ensure_binaries sim_node
cores=$(nproc)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
results=()
for scene in $scenes; do
  for mode in sync async; do
    for n in $(seq 1 "$max_nodes"); do
      pids=()
      for k in $(seq 1 "$n"); do
        DSIM_INJECT_DELAY="$delay" taskset -c $(( (k - 1) % cores )) "$DSIM_BIN/sim_node" --node-id "$k" --nodes "$n" --scene "$scene" \
          --mode "$mode" --steps "$steps" --domain "$domain" --metrics "$work/m$k.jsonl" 2> "$work/e$k.log" &
        pids+=($!)
      done
      for p in "${pids[@]}"; do wait "$p" || { echo "scaling.sh: a node failed:" >&2; cat "$work"/e*.log >&2; exit 1; }; done
      # Elapsed: from the first step record of any node to the last one of any node.
      line=$(cat "$work"/m*.jsonl | jq -s -c --arg scene "$(basename "$scene" .yaml)" --arg mode "$mode" --arg delay "$delay" --argjson n "$n" --argjson steps "$steps" '
        (map(select(.summary != true))) as $r | (map(select(.summary == true))) as $s |
        ($r | map(.time_unix_s) | min) as $t0 | ($r | map(.time_unix_s) | max) as $t1 |
        {scene: $scene, mode: $mode, nodes: $n, delay_ms: $delay, steps: $steps, elapsed_s: ($t1 - $t0),
         steps_per_s: ($steps / ($t1 - $t0)),
         wait_fraction: ($s | sort_by(.node) | map(.wait_fraction)),
         mean_iter_ms: ($s | sort_by(.node) | map(.mean_iter_s * 1000)),
         sync_timeouts: ($s | map(.sync_timeouts) | add),
         delayed_messages: ($s | map(.delayed_messages) | add),
         bytes_per_object_update: (($s | map(.bytes_sent) | add) / ($steps * ($r | map(.objects) | add) / $steps))}')
      echo "$line"
      results+=("$line")
      rm -f "$work"/m*.jsonl
      domain=$(( domain + 1 ))
    done
  done
done
printf '%s\n' "${results[@]}" | jq -s -c '
  group_by(.scene) | map({scene: .[0].scene,
    speedup: (. as $g | ($g | map(select(.nodes == 1 and .mode == "async")) | .[0].elapsed_s) as $base |
      $g | map({mode, nodes, speedup: ($base / .elapsed_s)})),
    async_over_sync: (. as $g | $g | map(select(.mode == "async")) | map(. as $a |
      {nodes: $a.nodes, ratio: (($g | map(select(.mode == "sync" and .nodes == $a.nodes)) | .[0].elapsed_s) / $a.elapsed_s)}))})
  | {summary: ., delay_ms: "'"$delay"'"}'
