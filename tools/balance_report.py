#!/usr/bin/env python3
"""Summary of a balance experiment from the nodes' metrics (sim_node --metrics), as JSON.

Per step: objects and the balancer's T (smoothed_iter_s = work_s x speed_factor) of every
node, the spread max/min of the T's, and the ownership invariants (every object owned by
exactly one node). Also writes DIR/series.dat for the plots. Balance means max/min <= 1.25 for
10 steps running. Moves of an object straight back to the node it came from are counted as
returns (the oscillation the dead band and the cool-down are there to prevent), in all and by
phase (before the load, under it, after it: then node 1 is fast again and objects go back).

--aggregate SUMMARY.json...: the medians over several runs' summaries (balance_experiment.sh
--runs), with each run's summary and the targets checked on every run and on the medians.
"""
import argparse
import glob
import json
import os
import statistics
import sys

# The live experiment's targets (thesis section 2.5.2: "within five to ten iterations").
TARGETS = {"steps_to_balance": 10, "steps_to_rebalance": 20}


# Balance judged by who waits: a node whose peers wait on it is the slow one, whatever its T.
WAIT_LIMIT = 0.10   # every node's wait fraction at or below this is balanced
WAIT_WINDOW = 5     # steps over which a node's wait fraction is taken


def windowed_waits(per_step, nodes, steps, window=WAIT_WINDOW):
    """step -> node -> the node's wait over its iteration and wait, over the last `window`
    steps up to that one (per_step: step -> node -> record with iter_s and wait_s)."""
    out = {}
    for k, s in enumerate(steps):
        recent = steps[max(0, k - window + 1):k + 1]
        out[s] = {}
        for n in nodes:
            it = sum(per_step[t][n]["iter_s"] for t in recent)
            wt = sum(per_step[t][n]["wait_s"] for t in recent)
            out[s][n] = wt / (it + wt) if it + wt > 0 else 0.0
    return out


def settle_waits(waits, steps, after, until=-1, limit=WAIT_LIMIT, hold=10):
    """Steps after `after` until every node's wait fraction is within `limit` for `hold` steps
    running (counted to the first of them); -1: never before `until`."""
    run = 0
    for s in steps:
        if s <= after or (until >= 0 and s >= until):
            continue
        run = run + 1 if max(waits[s].values()) <= limit else 0
        if run == hold:
            return s - hold + 1 - after
    return -1


def wait_balanced_share(waits, span, limit=WAIT_LIMIT):
    """Over the steps `span`: the share in which every node's wait fraction is within `limit`,
    and the longest run of such steps."""
    ok = [max(waits[s].values()) <= limit for s in span]
    longest = run = 0
    for o in ok:
        run = run + 1 if o else 0
        longest = max(longest, run)
    return {"wait_balanced_share_before_load": sum(ok) / len(ok) if ok else None,
            "wait_balanced_longest_run_before_load": longest}


def world_rate(per_step, nodes, steps, lo, hi):
    """The world's steps per second from step lo to hi (the slowest node's records)."""
    span = [s for s in steps if lo <= s <= hi]
    if len(span) < 2:
        return None
    t0 = max(per_step[span[0]][n]["time_unix_s"] for n in nodes)
    t1 = max(per_step[span[-1]][n]["time_unix_s"] for n in nodes)
    return (span[-1] - span[0]) / (t1 - t0) if t1 > t0 else None


def slow_node_agreement(per_step, waits, nodes, steps):
    """The share of steps where the node with the largest T is the one that waits least (the
    one its peers wait on): 1 where the rule's load signal names the slow node every step."""
    if len(nodes) < 2 or not steps:
        return None
    agree = 0
    for s in steps:
        by_t = max(nodes, key=lambda n: per_step[s][n]["smoothed_iter_s"])
        by_wait = min(nodes, key=lambda n: waits[s][n])
        agree += by_t == by_wait
    return agree / len(steps)


def median(values):
    values = [v for v in values if v is not None]
    return statistics.median(values) if values else None


def within(v, limit):
    return v is not None and 0 <= v <= limit


def aggregate(paths):
    runs = [json.load(open(p)) for p in paths]
    keys = ["steps_to_balance", "steps_to_wait_balance", "wait_fraction_max_balanced",
            "slow_node_agreement", "world_steps_per_s_before_load", "spread_median_balanced", "migrations", "returned_moves",
            "back_and_forth_after_balance", "work_ms_median", "speed_factor_median",
            "wait_balanced_share_before_load", "wait_balanced_longest_run_before_load"]
    out = {"runs": len(runs), "rule": runs[0].get("rule") if runs else None,
           "isolation": runs[0].get("isolation") if runs else None,
           "speeds": runs[0].get("speeds") if runs else None, "median": {}}
    # "never" (-1) counts as the longest.
    def steps(v):
        return float("inf") if v is None or v < 0 else v
    for k in keys:
        vals = [r.get(k) for r in runs]
        if k.startswith("steps"):
            m = median([steps(v) for v in vals])
            out["median"][k] = -1 if m == float("inf") else m
        else:
            out["median"][k] = median(vals)
    phases = [r["returned_moves_by_phase"] for r in runs if "returned_moves_by_phase" in r]
    if phases:
        out["median"]["returned_moves_by_phase"] = {
            k: median([p[k] for p in phases]) for k in ("before_load", "under_load", "after_load")}
    loads = [r["load"] for r in runs if "load" in r]
    if loads:
        for k in ["steps_to_rebalance", "steps_to_rebalance_after", "steps_to_wait_balance",
                  "steps_to_wait_balance_after"]:
            m = median([steps(l.get(k)) for l in loads])
            out["median"]["load_" + k if k.startswith("steps_to_wait") else k] = \
                -1 if m == float("inf") else m
        out["median"]["load_world_steps_per_s"] = median([l.get("world_steps_per_s") for l in loads])
    out["objects_per_step"] = {"min": min(r["objects_per_step"]["min"] for r in runs),
                               "max": max(r["objects_per_step"]["max"] for r in runs)}
    out["objects_duplicated"] = sum(r["objects_duplicated"] for r in runs)
    out["objects_missing"] = sum(r["objects_missing"] for r in runs)
    t = {}
    if out["rule"] != "static":
        t["balance_within_10_steps"] = {
            "median": within(out["median"]["steps_to_balance"], TARGETS["steps_to_balance"]),
            "every_run": all(within(r["steps_to_balance"], TARGETS["steps_to_balance"]) for r in runs)}
        if loads:
            t["rebalance_within_20_steps"] = {
                "median": within(out["median"]["steps_to_rebalance"], TARGETS["steps_to_rebalance"]),
                "every_run": all(within(l["steps_to_rebalance"], TARGETS["steps_to_rebalance"])
                                 for l in loads)}
        t["wait_balance_within_10_steps"] = {
            "median": within(out["median"]["steps_to_wait_balance"], 10),
            "every_run": all(within(r.get("steps_to_wait_balance"), 10) for r in runs)}
        if loads:
            t["wait_balance_under_and_after_load_within_20_steps"] = {
                "median": within(out["median"]["load_steps_to_wait_balance"], 20) and
                within(out["median"]["load_steps_to_wait_balance_after"], 20),
                "every_run": all(within(l.get("steps_to_wait_balance"), 20) and
                                 within(l.get("steps_to_wait_balance_after"), 20) for l in loads)}
        t["no_returns"] = {"median": (out["median"]["returned_moves"] or 0) == 0,
                           "every_run": all(r.get("returned_moves", 0) == 0 for r in runs)}
        if all("back_and_forth_after_balance" in r for r in runs):
            t["no_oscillation_after_balance"] = {
                "median": out["median"]["back_and_forth_after_balance"] == 0,
                "every_run": all(r["back_and_forth_after_balance"] == 0 for r in runs)}
    else:
        sp = out["median"]["spread_median_balanced"]
        t["noise_floor_within_10_percent"] = {
            "median": sp is not None and sp <= 0.10,
            "every_run": all(r["spread_median_balanced"] is not None and r["spread_median_balanced"] <= 0.10
                             for r in runs)}
    t["all_objects_every_step_no_duplicates"] = (
        all(r["objects_per_step"]["min"] == r["objects_per_step"]["max"] == r.get("objects_in_scene") > 0
            for r in runs) and out["objects_duplicated"] == 0 and out["objects_missing"] == 0)
    out["targets"] = t
    out["each_run"] = runs
    print(json.dumps(out))
    return 0


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--dir")
    ap.add_argument("--steps", type=int)
    ap.add_argument("--start", type=int)
    ap.add_argument("--load-from", type=int, default=-1)
    ap.add_argument("--load-until", type=int, default=-1)
    # When the load really started and stopped (s since the epoch): the script starts it when
    # node 1's metrics, flushed every half second, show --load-from, so tens of steps late; the
    # steps are then node 1's at these times (its metrics' time_unix_s).
    ap.add_argument("--load-from-unix", type=float, default=None)
    ap.add_argument("--load-until-unix", type=float, default=None)
    ap.add_argument("--rule", default="thesis")
    ap.add_argument("--isolation", default=None)
    ap.add_argument("--speeds", default=None)
    ap.add_argument("--tolerance", type=float, default=0.25)
    ap.add_argument("--aggregate", nargs="+", metavar="SUMMARY")
    a = ap.parse_args()
    if a.aggregate:
        return aggregate(a.aggregate)
    if a.dir is None or a.steps is None or a.start is None:
        ap.error("--dir, --steps and --start are required (or --aggregate)")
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
    def step_at(unix_s):
        """Node 1's first step recorded at or after unix_s (the last step if none)."""
        first = nodes[0]
        for s in steps:
            if per_step[s][first].get("time_unix_s", 0) >= unix_s:
                return s
        return steps[-1]

    if a.load_from >= 0 and a.load_from_unix is not None:
        a.load_from = step_at(a.load_from_unix)
        if a.load_until_unix:
            a.load_until = step_at(a.load_until_unix)
    duplicated = missing = 0
    objects_min, objects_max = 1 << 30, 0
    spread = {}
    owner_of = {}       # object -> its owner at the previous step
    came_from = {}      # object -> the node it last came from
    moved_at = {}       # object -> the step of its last move
    returns = []        # (step, object, node it went back to, step of the move it undid)
    with open(os.path.join(a.dir, "series.dat"), "w") as out:
        out.write("# step " + " ".join(f"objects_{n}" for n in nodes) + " " +
                  " ".join(f"iter_ms_{n}" for n in nodes) + "\n")
        all_ids = None
        for s in steps:
            recs = per_step[s]
            owned = {}
            for n in nodes:
                for i in recs[n]["owned_ids"]:
                    owned[i] = owned.get(i, 0) + 1
                    prev = owner_of.get(i)
                    if prev is not None and prev != n:
                        if came_from.get(i) == n:
                            returns.append((s, i, n, moved_at.get(i)))
                        came_from[i] = prev
                        moved_at[i] = s
                    owner_of[i] = n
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

    waits = windowed_waits(per_step, nodes, steps)
    balanced = [v for s, v in spread.items() if s > a.start + 20 and (a.load_from < 0 or s < a.load_from)]
    work = [per_step[s][n].get("work_s") for s in steps for n in nodes if per_step[s][n].get("work_s")]
    speed = [per_step[s][n].get("speed_factor") for s in steps for n in nodes
             if per_step[s][n].get("speed_factor")]
    result = {
        "rule": a.rule,
        "isolation": a.isolation,
        "speeds": a.speeds,
        "nodes": len(nodes),
        "steps": len(steps),
        "balance_start": a.start,
        "steps_to_balance": settle(a.start, a.load_from if a.load_from >= 0 else -1),
        "objects_per_step": {"min": objects_min, "max": objects_max},
        "objects_in_scene": len(all_ids or ()),
        "objects_duplicated": duplicated,
        "objects_missing": missing,
        "migrations": sum(summaries[n].get("migrations_out", 0) for n in summaries),
        "returned_moves": len(returns),
        "returns": [{"step": s, "object": i, "to": n} for s, i, n, _ in returns[:20]],
        "skipped_steps": sum(summaries[n].get("skipped_steps", 0) for n in summaries),
        "rejected": {n: summaries[n].get("rejected", {}) for n in summaries},
        "spread_median_balanced": sorted(balanced)[len(balanced) // 2] if balanced else None,
        "work_ms_median": 1e3 * statistics.median(work) if work else None,
        "speed_factor_median": statistics.median(speed) if speed else None,
        # Judged by waiting (WAIT_LIMIT over WAIT_WINDOW steps, every node), T beside it.
        "steps_to_wait_balance": settle_waits(waits, steps, a.start,
                                              a.load_from if a.load_from >= 0 else -1),
        "wait_fraction_max_balanced": median(
            [max(waits[s].values()) for s in steps
             if s > a.start + 20 and (a.load_from < 0 or s < a.load_from)]),
        "slow_node_agreement": slow_node_agreement(per_step, waits, nodes, steps),
        # How much of the balanced phase before the load every node's waits are within the
        # limit, and the longest run of such steps (launch_scripts/balance_ceiling.sh: what a
        # fixed split of the machines can show at best).
        **wait_balanced_share(waits, [s for s in steps if s > a.start + 20 and
                                      (a.load_from < 0 or s < a.load_from)]),
        "world_steps_per_s_before_load": world_rate(
            per_step, nodes, steps, a.start + 20, a.load_from if a.load_from >= 0 else a.steps),
    }
    def rebalance(after, until):
        """Steps from `after` until balance again, counted from `after` but only once the load
        (or its end) has put the spread past the tolerance: before that the world is still in
        the balance it had. 0: it never left the tolerance."""
        out_at = next((s for s in steps if s > after and (until < 0 or s < until)
                       and spread[s] > a.tolerance), None)
        if out_at is None:
            return 0
        r = settle(out_at - 1, until)
        return -1 if r < 0 else r + out_at - 1 - after

    if a.load_from >= 0:
        # Moves back by phase: after the load stops, objects going back to node 1, fast again,
        # are the rule doing its work, not oscillation; before it and under it nothing changes
        # once balanced.
        result["returned_moves_by_phase"] = {
            "before_load": sum(1 for s, *_ in returns if s < a.load_from),
            "under_load": sum(1 for s, *_ in returns if a.load_from <= s < a.load_until),
            "after_load": sum(1 for s, *_ in returns if s >= a.load_until)}
        result["load"] = {"from": a.load_from, "until": a.load_until,
                          "steps_to_rebalance": rebalance(a.load_from, a.load_until),
                          "steps_to_rebalance_after": rebalance(a.load_until, -1),
                          "steps_to_wait_balance": settle_waits(waits, steps, a.load_from,
                                                                a.load_until),
                          "steps_to_wait_balance_after": settle_waits(waits, steps, a.load_until),
                          "world_steps_per_s": world_rate(per_step, nodes, steps, a.load_from,
                                                          a.load_until)}
    # Oscillation after balance: an object that went back to the node it had left, both moves
    # while nothing changed and the nodes were balanced (from the balance to the load's start,
    # from the balance under the load to its end; without the load, from the balance on).
    steady = []
    if result["steps_to_balance"] >= 0:
        steady.append((a.start + result["steps_to_balance"], a.load_from if a.load_from >= 0 else 1 << 30))
    if a.load_from >= 0 and result["load"]["steps_to_rebalance"] >= 0:
        steady.append((a.load_from + result["load"]["steps_to_rebalance"], a.load_until))
    result["back_and_forth_after_balance"] = sum(
        1 for s, _, _, before in returns
        if before is not None and any(lo <= before and s < hi for lo, hi in steady))
    print(json.dumps(result))
    return 0


if __name__ == "__main__":
    sys.exit(main())
