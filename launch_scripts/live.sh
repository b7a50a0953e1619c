#!/usr/bin/env bash
# MusicWorld live: the kit of scenes/musicworld_live.yaml on 2 sim_nodes, a predictor_node for the
# pointer's sensor 3 (and, with --drummers, the two synthetic drummers on sensors 1 and 2 with
# their predictors), sound_node (into drums.wav, or with --play DEVICE on that ALSA device as it
# goes: "default" is the machine's sound, "null" a sink for a machine without a card) and
# dsim bridge, whose page plays every sound in the browser and turns the pointer over the kit
# into sensor 3's samples. Prints the page's URL (JSON line {"event":"live","url":...}) and runs
# until Ctrl-C (or --seconds).
# Usage: launch_scripts/live.sh [--drummers] [--seconds S] [--port P] [--address A --token FILE]
#        [--play DEVICE] [--domain N]
# Outputs (logs, drums.wav without --play, sounds.jsonl) go to $DSIM_LIVE_OUT (default live_out/).
set -euo pipefail
source "$(dirname "$0")/common.sh"
seconds=0 domain=$(( 20 + $$ % 200 )) port=8765 address=127.0.0.1 drummers=0 play=() token=()
while [ $# -gt 0 ]; do
  case "$1" in
    --drummers) drummers=1; shift ;;
    --seconds) seconds=$2; shift 2 ;;
    --port) port=$2; shift 2 ;;
    --address) address=$2; shift 2 ;;
    --token) token=(--token "$2"); shift 2 ;;
    --play) [ $# -ge 2 ] || { echo "live.sh: --play needs a device (default, null, hw:0)" >&2; exit 2; }
      play=(--play "$2"); shift 2 ;;
    --domain) domain=$2; shift 2 ;;
    -h|--help) sed -n '2,12p' "$0"; exit 0 ;;
    *) echo "live.sh: unknown argument $1 (see --help)" >&2; exit 2 ;;
  esac
done
out=${DSIM_LIVE_OUT:-$DSIM_ROOT/live_out}
dsim_ensure_binaries sim_node predictor_node sensor_source sound_node dsim
mkdir -p "$out"
rm -f "$out"/*.log "$out"/*.jsonl "$out/drums.wav"
scene=$DSIM_ROOT/scenes/musicworld_live.yaml
dsim_cleanup_on_exit
common=(--domain "$domain")
sensors=(3)
[ "$drummers" = 1 ] && sensors=(1 2 3)
for k in 1 2; do
  "$DSIM_BIN/sim_node" --node-id $k --nodes 2 --scene "$scene" --rate 250 --metrics "$out/sim_node$k.jsonl" "${common[@]}" \
    2>"$out/sim_node$k.log" &
  pids+=($!)
done
for s in "${sensors[@]}"; do
  "$DSIM_BIN/predictor_node" --sensor-id "$s" --model kalman --leads 0.0333,0.0667 "${common[@]}" 2>"$out/predictor$s.log" &
  pids+=($!)
done
duration=()
[ "$seconds" != 0 ] && duration=(--duration "$seconds")
# To the device as it goes (nothing kept: a live session may last hours), else into the WAV.
wav=(--out "$out/drums.wav")
[ ${#play[@]} -gt 0 ] && wav=()
"$DSIM_BIN/sound_node" "${wav[@]}" --log "$out/sounds.jsonl" "${play[@]}" "${duration[@]}" "${common[@]}" \
  2>"$out/sound_node.log" &
sound=$!
pids+=($sound)
"$DSIM_BIN/dsim" bridge --port "$port" --address "$address" --scene "$scene" --client-sensors 3 "${token[@]}" \
  "${duration[@]}" "${common[@]}" >"$out/bridge.jsonl" 2>"$out/bridge.log" &
bridge=$!
pids+=($bridge)
for _ in $(seq 100); do
  grep -q '"event":"listening"' "$out/bridge.jsonl" 2>/dev/null && break
  kill -0 "$bridge" 2>/dev/null || { echo "live.sh: dsim bridge exited: $(tail -3 "$out/bridge.log")" >&2; exit 1; }
  sleep 0.1
done
grep -q '"event":"listening"' "$out/bridge.jsonl" || { echo "live.sh: dsim bridge did not listen within 60 s" >&2; exit 1; }
kill -0 "$sound" 2>/dev/null || { echo "live.sh: sound_node exited: $(tail -2 "$out/sound_node.log")" >&2; exit 1; }
listen_port=$(sed -n 's/.*"event":"listening".*"port":\([0-9]*\).*/\1/p' "$out/bridge.jsonl" | head -1)
host=$address
[ "$host" = 0.0.0.0 ] && host=$(hostname -I 2>/dev/null | awk '{print $1}')
query=""
[ ${#token[@]} -gt 0 ] && query="?token=$(head -1 "${token[1]}")"
url="http://$host:$listen_port/$query"
if [ "$drummers" = 1 ]; then
  sleep 1.5
  for k in 1 2; do
    "$DSIM_BIN/sensor_source" --sensor-id $k --synthetic drum --seed $(( k * 3 - 1 )) \
      --duration "${seconds/#0/100000}" "${common[@]}" 2>"$out/sensor_source$k.log" &
    pids+=($!)
  done
fi
echo "{\"event\":\"live\",\"url\":\"$url\",\"domain\":$domain,\"out\":\"$out\"}"
echo "live.sh: open $url (click once for sound; drum on the pad over the kit: flick down across the line)" >&2
if [ "$seconds" != 0 ]; then
  sleep "$seconds"
else
  wait "$bridge"
fi
