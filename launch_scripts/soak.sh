#!/usr/bin/env bash
# Soak test: a shared world under faults must lose and duplicate nothing.
# 4 sim_nodes on scenes/bench_25.yaml with balancing on, every node sending through the fault
# injection of its transport (DSIM_INJECT_LOSS 10 % of data messages dropped, DSIM_INJECT_DELAY
# 2 +- 1 ms on every message). Every 10 s a random node is killed (SIGKILL) and a fresh one,
# with a new node id and no objects, joins; 5 s after every second kill a random node is frozen
# (SIGSTOP) for 2.5 s, past its 1 s lease, and woken (SIGCONT). `dsim check` watches the
# world meanwhile (one owner per object, no object unpublished for longer than the adoption
# time, no NaN or out-of-bounds state).
# Prints one JSON line on stdout: faults_injected (kills and freezes counted where sent,
# dropped and delayed messages counted by the transports), adoption_s (p50, max), objects_lost,
# objects_duplicated, samples_rejected (by the nodes and by the checker), and more. On a failure
# it also prints on stderr the faults as sent and every node's log lines that name an object of
# a finding (the evidence, for a run whose --out folder is gone).
# Exit status: 0 if nothing was lost or duplicated, no state was invalid and every kind of
# fault was injected; 1 otherwise; 2 on bad arguments.
# Usage: launch_scripts/soak.sh [--minutes M (default 2)] [--out DIR] [--domain N] [--seed S]
#        [--kill-every S (default 10)] [--rate HZ (default 100)]
set -euo pipefail
source "$(dirname "$0")/common.sh"
minutes=2 out=$DSIM_ROOT/soak_out domain=$(( 140 + $$ % 90 )) seed=$$ kill_every=10 rate=100
while [ $# -gt 0 ]; do
  case "$1" in
    --minutes) minutes=$2; shift 2 ;;
    --out) out=$2; shift 2 ;;
    --domain) domain=$2; shift 2 ;;
    --seed) seed=$2; shift 2 ;;
    --kill-every) kill_every=$2; shift 2 ;;
    --rate) rate=$2; shift 2 ;;
    -h|--help) sed -n '2,18p' "$0"; exit 0 ;;
    *) echo "soak.sh: unknown argument $1 (see --help)" >&2; exit 2 ;;
  esac
done
case "$minutes" in ''|*[!0-9.]*) echo "soak.sh: --minutes must be a positive number, got '$minutes'" >&2; exit 2 ;; esac
case "$kill_every" in ''|*[!0-9]*|0) echo "soak.sh: --kill-every must be a positive integer, got '$kill_every'" >&2; exit 2 ;; esac
dsim_ensure_binaries sim_node dsim
command -v python3 >/dev/null || { echo "soak.sh: needs python3 (launch_scripts/install_deps.sh installs it)" >&2; exit 1; }
mkdir -p "$out"
rm -f "$out"/m*.jsonl "$out"/node*.log "$out"/check.json "$out"/check.log "$out"/faults.log "$out"/report.json
scene=$DSIM_ROOT/scenes/bench_25.yaml
duration=$(python3 -c "print(int(round(float('$minutes') * 60)))")
[ "$duration" -ge 20 ] || { echo "soak.sh: --minutes must be at least 0.34 (20 s)" >&2; exit 2; }
RANDOM=$seed

declare -A pid_of=()   # node id -> pid, live nodes only
checker=""
cleanup() {
  [ -n "$checker" ] && kill "$checker" 2>/dev/null || true
  for id in "${!pid_of[@]}"; do kill -CONT "${pid_of[$id]}" 2>/dev/null || true; kill "${pid_of[$id]}" 2>/dev/null || true; done
  wait 2>/dev/null || true
}
trap cleanup EXIT INT TERM

next_id=1
start_node() {  # start_node [sim_node flags...]: a node with the next id
  local id=$next_id
  next_id=$(( next_id + 1 ))
  DSIM_INJECT_LOSS=10 DSIM_INJECT_DELAY=2,1 "$DSIM_BIN/sim_node" --node-id "$id" --scene "$scene" --domain "$domain" \
    --rate "$rate" --balance on --balance-start 100 --startup-timeout 30 --metrics "$out/m$id.jsonl" "$@" \
    2>"$out/node$id.log" &
  pid_of[$id]=$!
}
pick_live_node() {  # sets $picked (no subshell: $RANDOM must advance here)
  local ids=("${!pid_of[@]}")
  picked=${ids[$(( RANDOM % ${#ids[@]} ))]}
}

for k in 1 2 3 4; do start_node --nodes 4; done
# The checker watches until shortly before the end; the nodes stop after it (leaving on
# SIGTERM hands objects over, and the last one to leave takes the world with it).
"$DSIM_BIN/dsim" check --scene "$scene" --domain "$domain" --duration "$(( duration - 2 ))" --json \
  >"$out/check.json" 2>"$out/check.log" &
checker=$!

kills=0 freezes=0
t0=$(date +%s)
next_fault=$kill_every
while [ $(( $(date +%s) - t0 )) -lt $(( duration - 5 )) ]; do
  sleep 0.2
  now=$(( $(date +%s) - t0 ))
  [ "$now" -ge "$next_fault" ] || continue
  pick_live_node
  victim=$picked
  kill -KILL "${pid_of[$victim]}" 2>/dev/null || true
  wait "${pid_of[$victim]}" 2>/dev/null || true
  unset "pid_of[$victim]"
  kills=$(( kills + 1 ))
  echo "$now s: killed node $victim; node $next_id joins" >>"$out/faults.log"
  start_node --own none
  if [ $(( kills % 2 )) = 1 ] && [ $(( now + kill_every / 2 + 3 )) -lt $(( duration - 5 )) ]; then
    sleep "$(( kill_every / 2 ))"
    pick_live_node
    frozen=$picked
    kill -STOP "${pid_of[$frozen]}"
    freezes=$(( freezes + 1 ))
    echo "$(( $(date +%s) - t0 )) s: froze node $frozen for 2.5 s" >>"$out/faults.log"
    sleep 2.5
    kill -CONT "${pid_of[$frozen]}"
  fi
  next_fault=$(( next_fault + kill_every ))
done
wait "$checker" || true
checker=""
for id in "${!pid_of[@]}"; do kill -TERM "${pid_of[$id]}" 2>/dev/null || true; done
for id in "${!pid_of[@]}"; do wait "${pid_of[$id]}" 2>/dev/null || true; done
pid_of=()

python3 - "$out" "$kills" "$freezes" "$minutes" <<'EOF'
import glob, json, os, sys
out, kills, freezes, minutes = sys.argv[1], int(sys.argv[2]), int(sys.argv[3]), float(sys.argv[4])
dropped = delayed = rejected = freezes_detected = nodes = 0
for path in sorted(glob.glob(os.path.join(out, "m*.jsonl"))):
    last = None
    with open(path) as f:
        for line in f:
            line = line.strip()
            if not line:
                continue
            try:
                last = json.loads(line)
            except ValueError:
                pass  # the last line of a killed node may be cut short
    if last is None:
        continue
    nodes += 1
    dropped += last.get("dropped_messages", 0)
    delayed += last.get("delayed_messages", 0)
    freezes_detected += last.get("freezes", 0)
    r = last.get("rejected_total")
    rejected += r if r is not None else sum(last.get("rejected", {}).values())
try:
    with open(os.path.join(out, "check.json")) as f:
        check = json.loads(f.read().strip().splitlines()[-1])
except (OSError, ValueError, IndexError):
    print(json.dumps({"error": "dsim check wrote no report; see " + os.path.join(out, "check.log")}))
    sys.exit(1)
report = {
    "minutes": minutes,
    "nodes_started": nodes,
    "faults_injected": {"kills": kills, "freezes": freezes, "dropped_messages": dropped, "delayed_messages": delayed},
    "freezes_detected": freezes_detected,
    "adoption_s": {"p50": check["adoption_s"]["p50"], "max": check["adoption_s"]["max"], "count": check["adoption_s"]["count"]},
    "objects_lost": check["objects_lost"],
    "objects_duplicated": check["objects_duplicated"],
    "samples_rejected": rejected + sum(check["rejected"].values()),
    "states_checked": check["states_checked"],
    "states_invalid": check["states_invalid"],
    "stale_states": check["stale_states"],
    "claim_conflicts": check["claim_conflicts"],
    "findings": check["findings"],
    "conflicts": check["conflicts"],
}
with open(os.path.join(out, "report.json"), "w") as f:
    json.dump(report, f, indent=1)
print(json.dumps(report, separators=(",", ":")))
ok = (report["objects_lost"] == 0 and report["objects_duplicated"] == 0 and report["states_invalid"] == 0
      and all(v > 0 for v in report["faults_injected"].values()))
if not ok:
    # The evidence, on stderr, so that a run whose folder is gone (a CI clone) still shows it:
    # the faults as sent and every node's log lines that name an object of a finding.
    import re
    def show(title, lines, limit=150):
        print(title, file=sys.stderr)
        for line in lines[-limit:]:
            print("  " + line, file=sys.stderr)
    try:
        with open(os.path.join(out, "faults.log")) as f:
            show("soak.sh: faults sent:", f.read().splitlines())
    except OSError:
        pass
    named = sorted({int(m) for text in report["findings"] + report["conflicts"]
                    for m in re.findall(r"object (\d+)", text)})
    for obj in named:
        pattern = re.compile(r"\bobject %d\b" % obj)
        lines = []
        for path in sorted(glob.glob(os.path.join(out, "node*.log")),
                           key=lambda p: int(re.sub(r"\D", "", os.path.basename(p)) or 0)):
            with open(path, errors="replace") as f:
                lines += ["%s: %s" % (os.path.basename(path), l.rstrip()) for l in f if pattern.search(l)]
        show("soak.sh: the nodes' log lines that name object %d (%s):" % (obj, out), lines)
sys.exit(0 if ok else 1)
EOF
