#!/usr/bin/env bash
# Start-up with --own lists: 3 sim_nodes on scenes/bench_25.yaml, node k told the objects whose
# id is k mod 3 (1,4,..,25 / 2,5,..,23 / 3,6,..,24), started together or a stagger apart, then
# `dsim check` on the world. Repeated --starts times, each start on a domain of its own.
# Prints one JSON line per start (with --verbose) and one summary line on stdout:
#   starts, objects_lost, objects_duplicated (summed over the starts), starts_with_loss,
#   starts_with_duplicates, own_s (p50, max: from the last node's start to the moment every node
#   owns exactly its --own list, from the nodes' metrics), late_owning (starts in which that took
#   longer than --own-within, or never happened), wrong_owner (ModalState.wrong_owner rejections,
#   all nodes, all starts), joined_running (nodes started with a list that took the joiner's
#   path), nodes_failed (non-zero exits).
# Exit status: 0 when nothing was lost or duplicated, every node owned its list in time and no
# state was rejected as wrong_owner; 1 otherwise; 2 on bad arguments.
# Usage: launch_scripts/own_start_check.sh [--starts N (default 50)] [--staggers S,S,.. (default 0;
#        the starts cycle through them)] [--check-s S (default 5)] [--own-within S (default 2)]
#        [--domain BASE] [--out DIR] [--verbose] [-- extra sim_node flags, e.g. --nodes 3]
set -euo pipefail
source "$(dirname "$0")/common.sh"
starts=50 staggers=0 check_s=5 own_within=2 base=$(( 20 + $$ % 150 )) out=$DSIM_ROOT/own_start_out
verbose=0 extra=()
while [ $# -gt 0 ]; do
  case "$1" in
    --starts) starts=$2; shift 2 ;;
    --staggers) staggers=$2; shift 2 ;;
    --check-s) check_s=$2; shift 2 ;;
    --own-within) own_within=$2; shift 2 ;;
    --domain) base=$2; shift 2 ;;
    --out) out=$2; shift 2 ;;
    --verbose) verbose=1; shift ;;
    --) shift; extra=("$@"); break ;;
    -h|--help) sed -n '2,16p' "$0"; exit 0 ;;
    *) echo "own_start_check.sh: unknown argument $1 (see --help)" >&2; exit 2 ;;
  esac
done
case "$starts" in ''|*[!0-9]*|0) echo "own_start_check.sh: --starts must be a positive integer, got '$starts'" >&2; exit 2 ;; esac
case "$staggers" in ''|*[!0-9.,]*) echo "own_start_check.sh: --staggers must be seconds like 0,0.2,1, got '$staggers'" >&2; exit 2 ;; esac
dsim_ensure_binaries sim_node dsim
command -v python3 >/dev/null || { echo "own_start_check.sh: needs python3" >&2; exit 1; }
scene=$DSIM_ROOT/scenes/bench_25.yaml
IFS=, read -r -a stagger_list <<<"$staggers"
own_of() { seq 1 25 | awk -v k="$1" '$1 % 3 == k % 3' | paste -sd, -; }
mkdir -p "$out"

pids=()
cleanup() {
  for p in "${pids[@]}"; do kill -KILL "$p" 2>/dev/null || true; done
  wait 2>/dev/null || true
  pids=()
}
trap cleanup EXIT INT TERM

for r in $(seq 0 $(( starts - 1 ))); do
  stagger=${stagger_list[$(( r % ${#stagger_list[@]} ))]}
  domain=$(( base + r % 60 ))
  dir=$out/start_$r
  rm -rf "$dir"; mkdir -p "$dir"
  pids=()
  for k in 1 2 3; do
    [ "$k" -gt 1 ] && sleep "$stagger"
    python3 -c 'import time; print(repr(time.time()))' >"$dir/start_$k"
    "$DSIM_BIN/sim_node" --domain "$domain" --node-id "$k" --scene "$scene" --own "$(own_of "$k")" \
      --mode async --rate 100 --steps 100000 --metrics "$dir/m$k.jsonl" "${extra[@]}" \
      >/dev/null 2>"$dir/node$k.log" &
    pids+=($!)
  done
  "$DSIM_BIN/dsim" check --scene "$scene" --domain "$domain" --duration "$check_s" --json \
    >"$dir/check.json" 2>"$dir/check.log" || true
  rc=()
  for p in "${pids[@]}"; do kill -TERM "$p" 2>/dev/null || true; done
  for p in "${pids[@]}"; do if wait "$p"; then rc+=(0); else rc+=($?); fi; done
  pids=()
  echo "${rc[*]}" >"$dir/rc"
  python3 - "$dir" "$stagger" "$own_within" "$verbose" <<'EOF'
import json, os, sys
d, stagger, within, verbose = sys.argv[1], float(sys.argv[2]), float(sys.argv[3]), sys.argv[4] == "1"
own = {k: sorted(i for i in range(1, 26) if i % 3 == k % 3) for k in (1, 2, 3)}
last_start = max(float(open(os.path.join(d, "start_%d" % k)).read()) for k in (1, 2, 3))
res = {"stagger_s": stagger}
try:
    c = json.loads(open(os.path.join(d, "check.json")).read().strip().splitlines()[-1])
    res["lost"], res["duplicated"] = c["objects_lost"], c["objects_duplicated"]
    res["lost_ids"], res["duplicated_ids"] = c["lost_ids"], c["duplicated_ids"]
except Exception:
    res["lost"], res["duplicated"], res["check_failed"] = 25, 0, True
owning_at, wrong, joined = [], 0, 0
for k in (1, 2, 3):
    t = None
    summary = {}
    try:
        for line in open(os.path.join(d, "m%d.jsonl" % k)):
            try:
                j = json.loads(line)
            except ValueError:
                continue
            if j.get("summary"):
                summary = j
            elif t is None and sorted(j["owned_ids"]) == own[k]:
                t = j["time_unix_s"]  # (the hand-overs when the nodes stop come later)
    except FileNotFoundError:
        pass
    owning_at.append(t)
    wrong += summary.get("rejected", {}).get("ModalState.wrong_owner", 0)
    try:
        joined += open(os.path.join(d, "node%d.log" % k), errors="replace").read().count(
            "joined a running world")
    except FileNotFoundError:
        pass
res["own_s"] = None if None in owning_at else round(max(owning_at) - last_start, 3)
res["wrong_owner"] = wrong
res["joined_running"] = joined
res["rc"] = [int(x) for x in open(os.path.join(d, "rc")).read().split()]
with open(os.path.join(d, "result.json"), "w") as f:
    json.dump(res, f)
if verbose:
    print(json.dumps(res), flush=True)
EOF
done
trap - EXIT INT TERM

python3 - "$out" "$starts" "$own_within" <<'EOF'
import json, os, sys
out, starts, within = sys.argv[1], int(sys.argv[2]), float(sys.argv[3])
rs = [json.load(open(os.path.join(out, "start_%d" % r, "result.json"))) for r in range(starts)]
own = sorted(r["own_s"] for r in rs if r["own_s"] is not None)
def pct(v, q):
    return v[min(len(v) - 1, int(q * len(v)))] if v else None
s = {
    "starts": starts,
    "staggers_s": sorted(set(r["stagger_s"] for r in rs)),
    "objects_lost": sum(r["lost"] for r in rs),
    "objects_duplicated": sum(r["duplicated"] for r in rs),
    "starts_with_loss": sum(1 for r in rs if r["lost"]),
    "starts_with_duplicates": sum(1 for r in rs if r["duplicated"]),
    "own_s": {"p50": pct(own, 0.5), "max": own[-1] if own else None},
    "late_owning": sum(1 for r in rs if r["own_s"] is None or r["own_s"] > within),
    "wrong_owner": sum(r["wrong_owner"] for r in rs),
    "joined_running": sum(r["joined_running"] for r in rs),
    "nodes_failed": sum(1 for r in rs for c in r["rc"] if c != 0),
}
print(json.dumps(s))
ok = (s["objects_lost"] == 0 and s["objects_duplicated"] == 0 and s["late_owning"] == 0
      and s["wrong_owner"] == 0 and s["nodes_failed"] == 0)
sys.exit(0 if ok else 1)
EOF
