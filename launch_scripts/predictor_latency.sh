#!/usr/bin/env bash
# Latency benchmark of the prediction pipeline: sensor_source (a synthetic circle at RATE Hz)
# -> predictor_node -> a subscriber (pose_latency), three processes on loopback; prints one
# JSON object with p50/p99/max of (pose received - its sensor sample's time) over COUNT poses.
# The samples are stamped when they are written (sensor_source --stamp-at-send): the figure is
# the pipeline's, not the source's wake-up lateness.
# --peers also times, in alternating rounds on the same machine, the transport alone: Fast
# DDS's round trip of the same sample type and QoS (dds_ping ping/pong, two hops as the
# pipeline has) and Cyclone DDS's (ddsperf ping/pong, same rate and size, when installed;
# its figures are the medians of its 1 s windows, which dds_ping also reports: compare
# cyclone_rtt_p99_us with fastdds_window_rtt_p99_us). Then the JSON has one entry per round and
# the medians over rounds, and what the pipeline adds to Fast DDS's round trip.
# Usage: launch_scripts/predictor_latency.sh [--count N] [--rate HZ] [--model M] [--domain D]
#                                            [--peers] [--rounds R]
set -euo pipefail
source "$(dirname "$0")/common.sh"
count=10000 rate=500 model=multiple_model domain=${DSIM_DOMAIN:-97} peers=0 rounds=1
while [ $# -gt 0 ]; do
  case "$1" in
    --count) count=$2; shift 2 ;;
    --rate) rate=$2; shift 2 ;;
    --model) model=$2; shift 2 ;;
    --domain) domain=$2; shift 2 ;;
    --peers) peers=1; shift ;;
    --rounds) rounds=$2; shift 2 ;;
    -h|--help) sed -n '2,13p' "$0"; exit 0 ;;
    *) echo "predictor_latency.sh: unknown argument $1 (see --help)" >&2; exit 2 ;;
  esac
done
[[ "$rounds" =~ ^[1-9][0-9]*$ ]] || { echo "predictor_latency.sh: --rounds takes a positive integer" >&2; exit 2; }
[[ "$count" =~ ^[1-9][0-9]*$ ]] || { echo "predictor_latency.sh: --count takes a positive integer" >&2; exit 2; }
dsim_ensure_binaries sensor_source predictor_node pose_latency dds_ping
work=$(mktemp -d)
dsim_cleanup_on_exit "$work"
duration=$(awk -v c="$count" -v r="$rate" 'BEGIN { print c / r + 3 }')

# One pipeline run: prints pose_latency's JSON line.
pipeline() {
  "$DSIM_BIN/predictor_node" --sensor-id 1 --model "$model" --leads 0.0333,0.0667 --domain "$domain" 2> "$work/predictor.log" &
  pids+=($!)
  "$DSIM_BIN/pose_latency" --sensor-id 1 --lead 0.0333 --count "$count" --domain "$domain" > "$work/latency.json" 2> "$work/latency.log" &
  local lat=$!
  "$DSIM_BIN/sensor_source" --sensor-id 1 --synthetic circle --rate "$rate" --duration "$duration" --wait-subscribers 1 --stamp-at-send \
    --domain "$domain" 2> "$work/source.log" &
  pids+=($!)
  wait "$lat" || { echo "predictor_latency.sh: the subscriber failed:" >&2; cat "$work"/*.log >&2; exit 1; }
  dsim_stop_children
  jq -c --arg model "$model" --argjson rate "$rate" '. + {model: $model, rate_hz: $rate}' "$work/latency.json"
}

# Fast DDS's round trip on the pipeline's type and QoS.
fastdds_rtt() {
  "$DSIM_BIN/dds_ping" --role pong --domain "$domain" --timeout $(( ${duration%.*} + 30 )) 2> "$work/pong.log" &
  pids+=($!)
  "$DSIM_BIN/dds_ping" --role ping --rate "$rate" --count "$count" --domain "$domain" > "$work/ping.json" 2> "$work/ping.log" ||
    { echo "predictor_latency.sh: dds_ping failed:" >&2; cat "$work"/p*ng.log >&2; exit 1; }
  dsim_stop_children
  cat "$work/ping.json"
}

# Cyclone DDS's round trip (ddsperf, best effort as the pipeline's QoS, 124-byte samples):
# medians of its 1 s windows' percentiles.
cyclone_rtt() {
  ddsperf -u -i "$domain" pong > /dev/null 2>&1 &
  pids+=($!)
  local secs
  secs=$(awk -v c="$count" -v r="$rate" 'BEGIN { s = int(c / r + 0.999); print (s < 2 ? 2 : s) + 1 }')
  ddsperf -u -i "$domain" -D "$secs" ping "${rate}Hz" size 124 > "$work/ddsperf.log" 2>&1 || true
  dsim_stop_children
  awk '/ size [0-9]+ mean / {
         for (i = 1; i <= NF; i++) { if ($i == "50%") p50[n] = $(i+1); if ($i == "99%") p99[n] = $(i+1); if ($i == "max") mx[n] = $(i+1) }
         n++ }
       function us(s) { v = s + 0; if (s ~ /ms$/) v *= 1000; else if (s ~ /ns$/) v /= 1000; else if (s ~ /[0-9]s$/) v *= 1e6; return v }
       function median(a, k,   i, j, t, b) { for (i = 0; i < k; i++) b[i] = us(a[i]);
         for (i = 1; i < k; i++) for (j = i; j > 0 && b[j-1] > b[j]; j--) { t = b[j]; b[j] = b[j-1]; b[j-1] = t }
         return k % 2 ? b[(k-1)/2] : (b[k/2-1] + b[k/2]) / 2 }
       END { if (n == 0) { print "null"; exit }
             m = 0; for (i = 0; i < n; i++) if (us(mx[i]) > m) m = us(mx[i])
             printf "{\"windows\":%d,\"rtt_p50_us\":%.1f,\"rtt_p99_us\":%.1f,\"rtt_max_us\":%.1f}\n", n, median(p50, n), median(p99, n), m }' "$work/ddsperf.log"
}

if [ "$peers" = 0 ] && [ "$rounds" = 1 ]; then
  pipeline
  exit 0
fi
: > "$work/rounds.jsonl"
for r in $(seq "$rounds"); do
  p=$(pipeline)
  f=null c=null
  if [ "$peers" = 1 ]; then
    f=$(fastdds_rtt)
    if command -v ddsperf > /dev/null; then c=$(cyclone_rtt); fi
  fi
  echo "{\"round\":$r,\"pipeline\":$p,\"fastdds_rtt\":$f,\"cyclone_rtt\":$c}" >> "$work/rounds.jsonl"
done
jq -sc --arg model "$model" --argjson rate "$rate" '
  def med: map(select(. != null)) | sort | if length == 0 then null
    elif length % 2 == 1 then .[length / 2 | floor] else (.[length / 2 - 1] + .[length / 2]) / 2 end;
  {model: $model, rate_hz: $rate, rounds: .,
   median: {pipeline_p50_us: (map(.pipeline.p50_us) | med), pipeline_p99_us: (map(.pipeline.p99_us) | med),
            fastdds_rtt_p50_us: (map(.fastdds_rtt.rtt_p50_us) | med), fastdds_rtt_p99_us: (map(.fastdds_rtt.rtt_p99_us) | med),
            fastdds_window_rtt_p99_us: (map(.fastdds_rtt.window_rtt_p99_us) | med),
            cyclone_rtt_p50_us: (map(.cyclone_rtt.rtt_p50_us) | med), cyclone_rtt_p99_us: (map(.cyclone_rtt.rtt_p99_us) | med)},
   target_p99_us: 300}
  | .median += {pipeline_minus_fastdds_rtt_p50_us: (if .median.fastdds_rtt_p50_us then .median.pipeline_p50_us - .median.fastdds_rtt_p50_us else null end),
                pipeline_minus_fastdds_rtt_p99_us: (if .median.fastdds_rtt_p99_us then .median.pipeline_p99_us - .median.fastdds_rtt_p99_us else null end)}' "$work/rounds.jsonl"
