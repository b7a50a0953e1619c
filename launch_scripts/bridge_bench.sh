#!/usr/bin/env bash
# Benchmark of dsim bridge on loopback: 3 sim_nodes on bench_25 stepping at RATE Hz (25 objects
# x RATE ModalStates per second), the bridge, and one WebSocket client subscribed to ModalState
# (bridge_bench_client), once with each QoS file: the default (idl/dsim_qos.xml, ModalState
# written synchronously) and share/dsim_qos_async.xml (published by Fast DDS's sending
# thread), one after the other in one run. Prints one JSON object; per
# profile: latency from each DDS sample's source timestamp to its arrival at the client
# (p50/p90/p99/max, ms), its parts (source timestamp to the bridge's take, and to the hand-off
# to the socket's event loop), the machine's noise floor during the run (how late a thread
# that sleeps 1 ms wakes up), and the bridge's CPU time per 1,000 forwarded messages; and,
# when bench/mcap_bench is built, its figures under "mcap".
# Usage: launch_scripts/bridge_bench.sh [--duration S] [--rate HZ] [--domain D]
set -euo pipefail
source "$(dirname "$0")/common.sh"
duration=20 rate=100 domain=${DSIM_DOMAIN:-93}
while [ $# -gt 0 ]; do
  case "$1" in
    --duration) duration=$2; shift 2 ;;
    --rate) rate=$2; shift 2 ;;
    --domain) domain=$2; shift 2 ;;
    -h|--help) sed -n '2,12p' "$0"; exit 0 ;;
    *) echo "bridge_bench.sh: unknown argument $1 (see --help)" >&2; exit 2 ;;
  esac
done
dsim_ensure_binaries sim_node dsim bridge_bench_client
work=$(mktemp -d)
dsim_cleanup_on_exit "$work"

# One measurement with QoS file $1 (empty: the default); writes its JSON to file $2.
measure() {
  local qos=$1 k bridge port client summary
  for k in 1 2 3; do
    DSIM_QOS_FILE=$qos "$DSIM_BIN/sim_node" --node-id "$k" --nodes 3 --scene "$DSIM_ROOT/scenes/bench_25.yaml" \
      --rate "$rate" --domain "$domain" > /dev/null 2> "$work/node_$k.log" &
    pids+=($!)
  done
  DSIM_QOS_FILE=$qos "$DSIM_BIN/dsim" bridge --domain "$domain" --port 0 > "$work/bridge.out" 2> "$work/bridge.log" &
  bridge=$!
  pids+=($bridge)
  port=$(dsim_bridge_port "$bridge" "$work/bridge.out" "$work/bridge.log")
  client=$(timeout $((duration + 120)) "$DSIM_BIN/bridge_bench_client" --port "$port" --warmup 3 --duration "$duration" \
    --bridge-pid "$bridge" 2> "$work/client.log") || { cat "$work/client.log" "$work/bridge.log" >&2; exit 1; }
  kill -TERM "$bridge"
  wait "$bridge" || true
  summary=$(grep '"summary"' "$work/bridge.out" | tail -1)
  dsim_stop_children  # the nodes of this measurement
  jq -n --argjson c "$client" --argjson s "${summary:-null}" --arg qos "${qos:-default}" '{
    qos_file: $qos, messages: $c.messages, received_rate_hz: $c.rate_hz,
    latency_ms: $c.latency_ms, p99_within_target: ($c.latency_ms.p99 <= 2),
    dds_take_latency_ms: ($s.dds_take_latency_ms.ModalState // null),
    handoff_latency_ms: ($s.handoff_latency_ms.ModalState // null),
    sleep_1ms_lateness_ms: ($c.sleep_1ms_lateness_ms // null),
    bridge_cpu_ms_per_1000_messages: $c.bridge_cpu_ms_per_1000_messages,
    bridge_published_modal_states: ($s.published.ModalState // null) }' > "$2"
}

measure "" "$work/default.json"
measure "$DSIM_BUILD_DIR/share/dsim_qos_async.xml" "$work/async.json"
mcap=null
if [ -x "$DSIM_BIN/mcap_bench" ]; then
  mcap=$("$DSIM_BIN/mcap_bench" 2> "$work/mcap.log" | tail -1)
  echo "$mcap" | jq -e . > /dev/null 2>&1 || mcap=null
fi
jq -n --slurpfile d "$work/default.json" --slurpfile a "$work/async.json" --argjson m "$mcap" --argjson rate "$rate" '{
  scene: "bench_25", nodes: 3, objects: 25, step_rate_hz: $rate, target_p99_ms: 2,
  default: $d[0], async: $a[0], mcap: $m }'
