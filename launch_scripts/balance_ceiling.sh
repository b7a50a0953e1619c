#!/usr/bin/env bash
# What any fixed split of the load-leveling experiment's machines can show at best, judged by
# who waits: launch_scripts/balance_experiment.sh --rule static --load --split A,B,C for each
# split (the experiment's machines and pinning: quotas 0.6, 0.45, 0.45 of a core, node 1 on
# core 0 and nodes 2 and 3 on core 1 on this 2-core machine), in --rounds interleaved rounds,
# 200 steps each, read from step 70 (20 after the start) until the outside load starts (step
# 170; it only pins the machines as the experiment does). Per split, the medians of: the
# world's steps per second, the share of steps in which every node's wait fraction (over its
# last 5 steps) is 0.10 or less, the longest run of such steps, and the largest wait in the
# median step. A rule that
# moves objects can do no better than the best fixed split between its moves, so the best
# split's share is the ceiling of the experiment's wait target (every node at 0.10 or less
# for 10 steps running) on these machines. Per node beside it: the stepping thread's CPU time
# and the wall time per step, its CPU as a share of its quota, and its wait fraction.
# Usage: launch_scripts/balance_ceiling.sh [--splits "12,9,9 13,9,8 ..."] [--rounds 3]
#        [--speeds 0.6,0.45,0.45] [--period-us 5000] [--out DIR]
# Prints one JSON object; exits non-zero only when it cannot run.
set -euo pipefail
source "$(dirname "$0")/common.sh"
splits="10,10,10 11,10,9 11,9,10 11,11,8 12,9,9 12,10,8 12,8,10 13,9,8 13,8,9 14,8,8 12,11,7 13,10,7"
rounds=3 speeds=0.6,0.45,0.45 period_us=5000 out=$DSIM_ROOT/balance_ceiling_out
while [ $# -gt 0 ]; do
  case "$1" in
    --splits) splits=$2; shift 2 ;;
    --rounds) rounds=$2; shift 2 ;;
    --speeds) speeds=$2; shift 2 ;;
    --period-us) period_us=$2; shift 2 ;;
    --out) out=$2; shift 2 ;;
    *) echo "balance_ceiling.sh: unknown argument '$1'" >&2; exit 2 ;;
  esac
done
[[ "$rounds" =~ ^[1-9][0-9]*$ ]] || { echo "balance_ceiling.sh: --rounds must be a positive integer, got '$rounds'" >&2; exit 2; }
for s in $splits; do
  [[ "$s" =~ ^[0-9]+,[0-9]+,[0-9]+$ ]] || { echo "balance_ceiling.sh: a split is A,B,C, got '$s'" >&2; exit 2; }
done
mkdir -p "$out"
for r in $(seq 1 "$rounds"); do
  for s in $splits; do
    d="$out/${s//,/_}/round$r"
    mkdir -p "$d"
    bash "$DSIM_ROOT/launch_scripts/balance_experiment.sh" --rule static --load --speeds "$speeds" \
      --period-us "$period_us" --split "$s" --steps 200 --load-from 170 --load-until 190 \
      --runs 1 --out "$d" >/dev/null 2>"$d.log" ||
      { echo "balance_ceiling.sh: the run of split $s failed:" >&2; cat "$d.log" >&2; exit 1; }
    echo "balance_ceiling: round $r, split $s done" >&2
  done
done
python3 - "$out" "$rounds" "$speeds" $splits <<'EOF'
import json, os, statistics, sys
out, rounds, speeds, splits = sys.argv[1], int(sys.argv[2]), sys.argv[3], sys.argv[4:]
quota = [float(q) for q in speeds.split(",")]


def per_node(d, summary):
    """Per node over the steps read (from 20 after the start to the load): the stepping
    thread's CPU per step, the wall time per step, its share of its quota, its wait fraction."""
    lo = summary["balance_start"] + 20
    hi = summary["load"]["from"] if "load" in summary else 1 << 30
    nodes = []
    for k in range(1, len(quota) + 1):
        recs = [json.loads(line) for line in open(os.path.join(d, f"m{k}.jsonl"))]
        recs = [x for x in recs if not x.get("summary") and lo <= x["step"] < hi]
        steps = len(recs) - 1
        if steps < 1:
            sys.exit(f"balance_ceiling.sh: node {k} of {d} recorded no steps from {lo} to {hi}")
        cpu = (recs[-1]["cpu_thread_s"] - recs[0]["cpu_thread_s"]) / steps
        wall = (recs[-1]["time_unix_s"] - recs[0]["time_unix_s"]) / steps
        it = sum(x["iter_s"] for x in recs[1:])
        wt = sum(x["wait_s"] for x in recs[1:])
        nodes.append({"cpu_ms_per_step": cpu * 1e3, "wall_ms_per_step": wall * 1e3,
                      "share_of_quota": cpu / wall / quota[k - 1], "wait_fraction": wt / (it + wt)})
    return nodes


res = {}
for s in splits:
    dirs = [os.path.join(out, s.replace(",", "_"), f"round{r}") for r in range(1, rounds + 1)]
    runs = [json.load(open(os.path.join(d, "summary.json"))) for d in dirs]
    nodes = [per_node(d, x) for d, x in zip(dirs, runs)]
    med = lambda k: statistics.median([x[k] for x in runs if x.get(k) is not None])
    res[s] = {"steps_per_s": round(med("world_steps_per_s_before_load"), 1),
              "wait_balanced_share": round(med("wait_balanced_share_before_load"), 3),
              "wait_balanced_longest_run": med("wait_balanced_longest_run_before_load"),
              "wait_fraction_max": round(med("wait_fraction_max_balanced"), 3),
              "objects_lost_or_duplicated": sum(x["objects_missing"] + x["objects_duplicated"]
                                                for x in runs),
              # per node, the median over the rounds
              "nodes": [{k: round(statistics.median(r[n][k] for r in nodes), 3)
                         for k in nodes[0][n]} for n in range(len(quota))]}
best = max(res, key=lambda s: (res[s]["wait_balanced_share"], res[s]["steps_per_s"]))
fastest = max(res, key=lambda s: res[s]["steps_per_s"])
print(json.dumps({"rounds": rounds, "splits": res, "best_by_waits": best,
                  "fastest": fastest,
                  "note": "before the outside load; wait_balanced_share: steps with every node's "
                          "wait fraction <= 0.10 (5-step window)"}))
EOF
