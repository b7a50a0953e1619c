#!/usr/bin/env bash
# Latency benchmark of the prediction pipeline: sensor_source (a synthetic circle at RATE Hz)
# -> predictor_node -> a subscriber (pose_latency), three processes on loopback; prints one
# JSON object with p50/p99/max of (pose received - its sensor sample's time) over COUNT poses.
# The samples are stamped when they are written (sensor_source --stamp-at-send): the figure is
# the pipeline's, not the source's wake-up lateness.
# Usage: launch_scripts/predictor_latency.sh [--count N] [--rate HZ] [--model M] [--domain D]
set -euo pipefail
source "$(dirname "$0")/common.sh"
count=10000 rate=500 model=multiple_model domain=${DSIM_DOMAIN:-97}
while [ $# -gt 0 ]; do
  case "$1" in
    --count) count=$2; shift 2 ;;
    --rate) rate=$2; shift 2 ;;
    --model) model=$2; shift 2 ;;
    --domain) domain=$2; shift 2 ;;
    -h|--help) sed -n '2,5p' "$0"; exit 0 ;;
    *) echo "predictor_latency.sh: unknown argument $1 (see --help)" >&2; exit 2 ;;
  esac
done
dsim_ensure_binaries sensor_source predictor_node pose_latency
work=$(mktemp -d)
dsim_cleanup_on_exit "$work"
"$DSIM_BIN/predictor_node" --sensor-id 1 --model "$model" --leads 0.0333,0.0667 --domain "$domain" 2> "$work/predictor.log" &
pids+=($!)
"$DSIM_BIN/pose_latency" --sensor-id 1 --lead 0.0333 --count "$count" --domain "$domain" > "$work/latency.json" 2> "$work/latency.log" &
lat=$!
duration=$(awk -v c="$count" -v r="$rate" 'BEGIN { print c / r + 3 }')
"$DSIM_BIN/sensor_source" --sensor-id 1 --synthetic circle --rate "$rate" --duration "$duration" --wait-subscribers 1 --stamp-at-send \
  --domain "$domain" 2> "$work/source.log" &
pids+=($!)
wait "$lat" || { echo "predictor_latency.sh: the subscriber failed:" >&2; cat "$work"/*.log >&2; exit 1; }
jq -c --arg model "$model" --argjson rate "$rate" '. + {model: $model, rate_hz: $rate}' "$work/latency.json"
