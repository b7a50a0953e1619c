#!/usr/bin/env bash
# Throughput of dsim bridge under many reading clients on loopback: 3 sim_nodes on bench_400
# (400 ModalStates a step), the bridge, and CLIENTS WebSocket clients (bridge_bench_client,
# C++) subscribed to ModalState, once per step rate in RATES (0: as fast as the nodes step),
# one after the other in one run. Prints one JSON object; per rate: the world's ModalStates
# per second, per client the messages forwarded per second and the share dropped by its send
# buffer (over the whole run), and the CPU (cores) of the bridge, of the clients and of the
# nodes over the measured window, with the bridge's CPU per 1,000 messages forwarded (the
# clients' received rates, each measured over a window around it).
# Usage: launch_scripts/bridge_load.sh [--clients N] [--rates "20 0"] [--duration S]
#        [--send-buffer BYTES] [--domain D]
set -euo pipefail
source "$(dirname "$0")/common.sh"
clients=8 rates="20 0" duration=10 send_buffer=262144 domain=${DSIM_DOMAIN:-94}
while [ $# -gt 0 ]; do
  case "$1" in
    --clients) clients=$2; shift 2 ;;
    --rates) rates=$2; shift 2 ;;
    --duration) duration=$2; shift 2 ;;
    --send-buffer) send_buffer=$2; shift 2 ;;
    --domain) domain=$2; shift 2 ;;
    -h|--help) sed -n '2,10p' "$0"; exit 0 ;;
    *) echo "bridge_load.sh: unknown argument $1 (see --help)" >&2; exit 2 ;;
  esac
done
dsim_ensure_binaries sim_node dsim bridge_bench_client
work=$(mktemp -d)
dsim_cleanup_on_exit "$work"

# CPU seconds (user + system) of the given pids, summed.
cpu_of() {
  local total=0 p f
  for p in "$@"; do
    f=$(sed 's/.*) //' "/proc/$p/stat" 2>/dev/null) || continue
    total=$(awk -v t="$total" -v f="$f" 'BEGIN { split(f, a, " "); print t + (a[12] + a[13]) / 100 }')
  done
  echo "$total"
}

# One measurement at step rate $1; writes its JSON to file $2.
measure() {
  local rate=$1 k bridge port node_pids=() client_pids=() c0 b0 n0 c1 b1 n1 t0 t1 summary
  for k in 1 2 3; do
    "$DSIM_BIN/sim_node" --node-id "$k" --nodes 3 --scene "$DSIM_ROOT/scenes/bench_400.yaml" \
      --rate "$rate" --domain "$domain" > /dev/null 2> "$work/node_$k.log" &
    pids+=($!) node_pids+=($!)
  done
  "$DSIM_BIN/dsim" bridge --domain "$domain" --port 0 --send-buffer "$send_buffer" > "$work/bridge.out" 2> "$work/bridge.log" &
  bridge=$!
  pids+=($bridge)
  port=$(dsim_bridge_port "$bridge" "$work/bridge.out" "$work/bridge.log")
  for k in $(seq 1 "$clients"); do
    "$DSIM_BIN/bridge_bench_client" --port "$port" --warmup 3 --duration "$((duration + 2))" > "$work/client_$k.json" 2> "$work/client_$k.log" &
    client_pids+=($!) pids+=($!)
  done
  sleep 3.5  # the clients' warm-up (the late joiner's history, the world's first steps)
  t0=$(date +%s.%N) b0=$(cpu_of "$bridge") c0=$(cpu_of "${client_pids[@]}") n0=$(cpu_of "${node_pids[@]}")
  sleep "$duration"
  t1=$(date +%s.%N) b1=$(cpu_of "$bridge") c1=$(cpu_of "${client_pids[@]}") n1=$(cpu_of "${node_pids[@]}")
  for p in "${client_pids[@]}"; do wait "$p" || true; done
  kill -TERM "$bridge"
  wait "$bridge" || true
  summary=$(grep '"summary"' "$work/bridge.out" | tail -1)
  dsim_stop_children
  jq -n --slurpfile c <(cat "$work"/client_*.json) --argjson s "${summary:-null}" --argjson rate "$rate" \
    --argjson wall "$(awk -v a="$t0" -v b="$t1" 'BEGIN { print b - a }')" \
    --argjson b "$(awk -v a="$b0" -v b="$b1" 'BEGIN { print b - a }')" \
    --argjson cl "$(awk -v a="$c0" -v b="$c1" 'BEGIN { print b - a }')" \
    --argjson n "$(awk -v a="$n0" -v b="$n1" 'BEGIN { print b - a }')" '
    ($s.connections // []) as $conns
    | ([$c[].rate_hz] | sort) as $r
    | {step_rate_hz: $rate,
       forwarded_per_client_per_s: {min: ($r[0] // null), median: ($r[($r | length) / 2 | floor] // null)},
       dropped_share: (if $conns == [] then null else
         ([$conns[] | .dropped] | add) / ([$conns[] | .forwarded + .dropped] | add) end),
       cpu_cores: {bridge: ($b / $wall), clients: ($cl / $wall), nodes: ($n / $wall)},
       bridge_cpu_ms_per_1000_forwarded: ($b / $wall * 1e3 / ((([$c[].rate_hz] | add) // 1) / 1000))}' > "$2"
}

runs=()
for r in $rates; do
  measure "$r" "$work/rate_$r.json"
  runs+=("$work/rate_$r.json")
done
jq -n --slurpfile runs <(cat "${runs[@]}") --argjson clients "$clients" --argjson sb "$send_buffer" \
  '{scene: "bench_400", nodes: 3, clients: $clients, send_buffer_bytes: $sb, runs: $runs}'
