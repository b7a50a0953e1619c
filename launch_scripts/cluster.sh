#!/usr/bin/env bash
# Starts a world of N sim_nodes on one DDS domain, the scene's objects spread over them.
# Usage: launch_scripts/cluster.sh N SCENE [sim_node flags, e.g. --domain 5 --steps 500 --mode sync]
# Prints each node's PID, log and metrics file; Ctrl-C (or SIGTERM) stops them all, and each
# hands its objects to the others as it leaves. Logs and metrics go to $DSIM_CLUSTER_OUT
# (default cluster_out/). Exits non-zero if a node failed.
set -euo pipefail
source "$(dirname "$0")/common.sh"
if [ $# -lt 2 ] || [ "$1" = "-h" ] || [ "$1" = "--help" ]; then
  sed -n '2,6p' "$0"
  [ $# -ge 1 ] && [ "$1" != "-h" ] && [ "$1" != "--help" ] && exit 2
  exit 0
fi
n=$1 scene=$2
shift 2
if ! [[ "$n" =~ ^[0-9]+$ ]] || [ "$n" -lt 1 ] || [ "$n" -gt 255 ]; then
  echo "cluster.sh: N must be a number of nodes in 1..255, got '$n'" >&2
  exit 2
fi
[ -f "$scene" ] || { echo "cluster.sh: no scene file $scene" >&2; exit 2; }
dsim_ensure_binaries sim_node
out=${DSIM_CLUSTER_OUT:-$DSIM_ROOT/cluster_out}
mkdir -p "$out"
pids=()
stop_all() {
  trap - INT TERM
  echo "cluster: stopping ${#pids[@]} nodes" >&2
  for p in "${pids[@]}"; do kill -TERM "$p" 2>/dev/null || true; done
}
trap stop_all INT TERM
for k in $(seq 1 "$n"); do
  "$DSIM_BIN/sim_node" --node-id "$k" --nodes "$n" --scene "$scene" --metrics "$out/node_$k.jsonl" "$@" \
    > "$out/node_$k.out" 2> "$out/node_$k.log" &
  pids+=($!)
  echo "node $k: pid $! log $out/node_$k.log metrics $out/node_$k.jsonl"
done
rc=0
for k in $(seq 1 "$n"); do
  if ! wait "${pids[$((k - 1))]}"; then
    # wait returns >128 when interrupted by our own trap; wait again for the real status.
    if ! wait "${pids[$((k - 1))]}" 2>/dev/null; then
      st=$?
      if [ "$st" -ne 127 ]; then echo "cluster: node $k exited with status $st (see $out/node_$k.log)" >&2; rc=1; fi
    fi
  fi
done
echo "cluster: all $n nodes stopped"
exit $rc
