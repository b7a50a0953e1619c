#!/usr/bin/env bash
# The MusicWorld demo (thesis sections 3.3-3.4), multi-process on one DDS domain: two synthetic
# drummers (sensor_source, sensors 1 and 2), a predictor_node per sensor (Kalman poses 1/30 s
# and 1/15 s ahead, the multiple-model bank's alarms), two sim_nodes sharing scenes/musicworld.yaml
# (the sticks follow the 1/30 s predictions; a stick tip predicted 1/15 s ahead inside a drum
# schedules its sound, cancelled on a braking alarm or when the prediction no longer reaches it),
# render_node (frames, and a video when ffmpeg is installed) and sound_node (the WAV).
# Prints where the frames, the video and the WAV are, and a summary.
# Usage: launch_scripts/demo.sh [--seconds S (default 10)] [--domain N]
# Outputs go to $DSIM_DEMO_OUT (default demo_out/).
set -euo pipefail
source "$(dirname "$0")/common.sh"
seconds=10 domain=$(( 20 + $$ % 200 ))
while [ $# -gt 0 ]; do
  case "$1" in
    --seconds) seconds=$2; shift 2 ;;
    --domain) domain=$2; shift 2 ;;
    -h|--help) sed -n '2,10p' "$0"; exit 0 ;;
    *) echo "demo.sh: unknown argument $1 (see --help)" >&2; exit 2 ;;
  esac
done
out=${DSIM_DEMO_OUT:-$DSIM_ROOT/demo_out}
dsim_ensure_binaries sim_node predictor_node sensor_source render_node sound_node
mkdir -p "$out"
rm -rf "$out/frames" "$out"/*.log "$out"/*.jsonl "$out/drums.wav" "$out/drums.mp4"
scene=$DSIM_ROOT/scenes/musicworld.yaml
dsim_cleanup_on_exit
common=(--domain "$domain")
for k in 1 2; do
  "$DSIM_BIN/sim_node" --node-id $k --nodes 2 --scene "$scene" --rate 250 --metrics "$out/sim_node$k.jsonl" "${common[@]}" \
    2>"$out/sim_node$k.log" &
  pids+=($!)
  "$DSIM_BIN/predictor_node" --sensor-id $k --model kalman --leads 0.0333,0.0667 "${common[@]}" 2>"$out/predictor$k.log" &
  pids+=($!)
done
"$DSIM_BIN/sound_node" --out "$out/drums.wav" --log "$out/sounds.jsonl" --duration $(( seconds + 2 )) "${common[@]}" \
  2>"$out/sound_node.log" &
sound=$!
video=()
command -v ffmpeg >/dev/null && video=(--video "$out/drums.mp4")
"$DSIM_BIN/render_node" --out "$out/frames" --frames $(( seconds * 30 )) --fps 30 --lead 0.0333 \
  --camera-eye 0.9,-1.4,1.5 --camera-target 0.05,0.15,0.8 "${video[@]}" "${common[@]}" 2>"$out/render_node.log" &
render=$!
sleep 1.5
for k in 1 2; do
  "$DSIM_BIN/sensor_source" --sensor-id $k --synthetic drum --seed $(( k * 3 - 1 )) --duration "$seconds" "${common[@]}" \
    2>"$out/sensor_source$k.log" &
  pids+=($!)
done
wait "$sound" "$render"
dsim_cleanup
pids=()
played=$(grep -c '"event":"played"' "$out/sounds.jsonl" || true)
cancelled=$(grep -c '"event":"cancelled"' "$out/sounds.jsonl" || true)
frames=$(ls "$out/frames" | grep -c '^frame_' || true)
echo "demo: MusicWorld ran ${seconds} s on DDS domain $domain"
echo "demo: sounds played $played, cancelled before release $cancelled (log $out/sounds.jsonl)"
echo "demo: audio $out/drums.wav"
echo "demo: $frames frames in $out/frames (stats $out/frames/stats.json)"
if [ -f "$out/drums.mp4" ]; then echo "demo: video $out/drums.mp4"; else echo "demo: no video (ffmpeg is not installed)"; fi
