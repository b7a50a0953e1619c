#!/usr/bin/env python3
"""Summary of a balance experiment from the nodes' metrics (sim_node --metrics), as JSON.

Per step: objects and smoothed iteration time of every node, the spread max/min of the
smoothed times, and the ownership invariants (every object owned by exactly one node).
Also writes DIR/series.dat for the plots. Balance means max/min <= 1.25 for 10 steps running.
"""
import argparse
import glob
import json
import os
import sys


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--dir", required=True)
    ap.add_argument("--steps", type=int, required=True)
    ap.add_argument("--start", type=int, required=True)
    ap.add_argument("--load-from", type=int, default=-1)
    ap.add_argument("--load-until", type=int, default=-1)
    ap.add_argument("--rule", default="thesis")
    ap.add_argument("--tolerance", type=float, default=0.25)
    a = ap.parse_args()
    per_step = {}   # step -> node -> record
    summaries = {}
    for path in sorted(glob.glob(os.path.join(a.dir, "m*.jsonl"))):
        with open(path) as f:
            for line in f:
                j = json.loads(line)
                if j.get("summary"):
                    summaries[j["node"]] = j
                    continue
                per_step.setdefault(j["step"], {})[j["node"]] = j
    nodes = sorted({n for recs in per_step.values() for n in recs})
    steps = [s for s in sorted(per_step) if 1 <= s <= a.steps and len(per_step[s]) == len(nodes)]
    if not steps:
        print(json.dumps({"error": "no step with a record of every node"}))
        return 1
    duplicated = missing = 0
    objects_min, objects_max = 1 << 30, 0
    spread = {}
    with open(os.path.join(a.dir, "series.dat"), "w") as out:
        out.write("# step " + " ".join(f"objects_{n}" for n in nodes) + " " + " ".join(f"iter_ms_{n}" for n in nodes) + "\n")
        all_ids = None
        for s in steps:
            recs = per_step[s]
            owned = {}
            for n in nodes:
                for i in recs[n]["owned_ids"]:
                    owned[i] = owned.get(i, 0) + 1
            if all_ids is None:
                all_ids = set(owned)
            duplicated += sum(1 for c in owned.values() if c > 1)
            missing += len(all_ids - set(owned))
            total = sum(len(recs[n]["owned_ids"]) for n in nodes)
            objects_min, objects_max = min(objects_min, total), max(objects_max, total)
            times = [recs[n]["smoothed_iter_s"] for n in nodes]
            spread[s] = max(times) / min(times) - 1 if min(times) > 0 else float("inf")
            out.write(f"{s} " + " ".join(str(len(recs[n]["owned_ids"])) for n in nodes) + " " +
                      " ".join(f"{recs[n]['smoothed_iter_s'] * 1e3:.4f}" for n in nodes) + "\n")

    def settle(after, until):
        """Steps after `after` until the spread is within tolerance for 10 steps running."""
        run = 0
        for s in steps:
            if s <= after or (until >= 0 and s >= until):
                continue
            run = run + 1 if spread[s] <= a.tolerance else 0
            if run == 10:
                return s - 9 - after
        return -1

    result = {
        "rule": a.rule,
        "nodes": len(nodes),
        "steps": len(steps),
        "balance_start": a.start,
        "steps_to_balance": settle(a.start, a.load_from if a.load_from >= 0 else -1),
        "objects_per_step": {"min": objects_min, "max": objects_max},
        "objects_duplicated": duplicated,
        "objects_missing": missing,
        "migrations": sum(summaries[n].get("migrations_out", 0) for n in summaries),
        "skipped_steps": sum(summaries[n].get("skipped_steps", 0) for n in summaries),
        "rejected": {n: summaries[n].get("rejected", {}) for n in summaries},
        "spread_median_balanced": sorted(v for s, v in spread.items() if s > a.start + 20 and (a.load_from < 0 or s < a.load_from))[
            len([1 for s in spread if s > a.start + 20 and (a.load_from < 0 or s < a.load_from)]) // 2] if any(
            s > a.start + 20 and (a.load_from < 0 or s < a.load_from) for s in spread) else None,
    }
    if a.load_from >= 0:
        result["load"] = {"from": a.load_from, "until": a.load_until,
                          "steps_to_rebalance": settle(a.load_from, a.load_until),
                          "steps_to_rebalance_after": settle(a.load_until, -1)}
    print(json.dumps(result))
    return 0


if __name__ == "__main__":
    sys.exit(main())
