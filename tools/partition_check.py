#!/usr/bin/env python3
"""Checks a partition test's history against the scenario's events (Jepsen-style).

Usage: tools/partition_check.py HISTORY --events EVENTS.json [--lease 1.0] [--objects IDS]

HISTORY is what `dsim check --history FILE` wrote: one JSON object per line, "k" one of
"state" (recv_t, src_t, object, owner, epoch, step), "ownership" (kind, object, from, to,
epoch, recv_t, src_t) and "timing" (node, step, leaving, yielded, hears, objects, guid,
recv_t, src_t); times in seconds of CLOCK_REALTIME, src_t the writer's source timestamp.
EVENTS.json is a list of {"t": realtime_s, "what": "cut" | "heal", ...}: a cut names either
"groups" (a partition of the nodes: [[1, 2], [3, 4]]; nodes in different groups do not hear
each other) or "one_way": [from, to] (what `from` sends is dropped; `to` stops hearing
`from`). A heal ends the cut in force; a cut replaces the one in force.

Prints one JSON object on stdout; exit status 0 when every property holds, 1 when one
fails, 2 on bad input (a message on stderr naming the file and, for a malformed line, its
line number; a last line cut short without its newline, as a killed writer leaves it, is
skipped and counted).

The protocol the properties follow (docs/architecture.md; the quorum rule): a node that has
not heard a peer for a lease (--lease, 1 s) declares it dead; a node that cannot see a
majority of the membership (more than half of the nodes, or exactly half holding the lowest
node id) yields within 0.5 s: it stops simulating and publishing its objects' states; the
majority adopts the silent nodes' objects after at least a lease; after a heal the yielded
nodes rejoin. Claims are ordered by the newer epoch first, under one epoch the lower node id.
Every state carries its claim (owner, epoch). Tolerances:

  IN_FLIGHT_S = 0.05: the time a node may still write under a claim after a newer claim's
    first state was written, for the newer claim's Ownership message to reach it (a hand-over
    is applied at its due step on both sides; with the asynchrony bound of 2 steps at 100
    steps/s, their writes differ by at most ~20-30 ms).
  YIELD_S = 0.5: the quorum rule's bound on how long a node without a majority may go on
    writing its states after the cut.

Properties (a failing one makes the exit status 1, except unpublished_s, a report):

  two_owners: objects simulated by two nodes at once. For each object, a state written by
    owner A under claim c is a violation when some claim c' newer than c, owned by B != A,
    had its first state written more than IN_FLIGHT_S before it: A went on simulating after
    B had taken over. Counts the objects and the states; examples name the object, the nodes,
    both claims and the times. Must be 0.
  minority_writes: states written during a cut by a node outside every majority group, more
    than YIELD_S + IN_FLIGHT_S after the cut and before the heal (the yield rule; with no
    majority anywhere every node is outside one). Must be 0.
  lost_after_heal: objects with no state written in the last 2 s of the history (every
    object, fixed ones too, is published at least once a second), or none written within
    3 s after the last heal (2 leases for the rejoin and a lease of slack). Must be 0.
  adoption_s: for each cut where a majority group exists, each object whose owner at the cut
    (the newest claim of a state written before it) is outside that group: the time from the
    cut to the object's first state written by a node inside the group. The max must be at
    most 2 leases + 1 s (death after a lease, the adoption rule's survivors a lease back, a
    second of slack). An object not adopted when the cut ends is a failure only if the cut
    lasted longer than that bound (the flapping cuts may heal first); it is counted as
    healed_first otherwise.
  back_after_heal_s: for each node alive at the end (a NodeTiming in the last 2 s), the time
    from the last heal to its first NodeTiming, under any participant, with yielded false (or
    absent: a type without the field) and not leaving. Must be at most 3 s (2 leases and a
    lease of slack) for every node. Nodes seen earlier but not at the end are listed.
  unpublished_s: per object, the longest gap between its written states (and from the last
    one to the end of the history), not counting the time inside cuts with no majority
    anywhere (nobody may publish then). A report, not a failure.
  spurious_yields: the yields a node began (a NodeTiming with yielded true after one without)
    while no cut was in force, or while it was inside the majority group of the cut in force
    (cuts taken to begin STAGING_S before their event's time, while their routes go in); a
    one-way cut is left out (the higher node of the pair yields by design). A report, not a
    failure: such a yield is harmless for the properties above but makes a node drop its
    objects or stall.
"""
import argparse
import json
import math
import sys

IN_FLIGHT_S = 0.05
YIELD_S = 0.5
RECENT_S = 2.0
AFTER_HEAL_S = 3.0
BACK_AFTER_HEAL_S = 3.0
MAX_EXAMPLES = 5
STAGING_S = 0.1


class BadInput(Exception):
    pass


def claim_key(epoch, owner):
    """Sorts claims from the oldest to the newest: newer epoch first, then the lower owner."""
    return (epoch, -owner)


def _number(obj, key, where, integer=False):
    if key not in obj:
        raise BadInput(f"{where}: no \"{key}\"")
    v = obj[key]
    if isinstance(v, bool) or not isinstance(v, (int, float)):
        raise BadInput(f"{where}: \"{key}\" must be a number, got {json.dumps(v)}")
    if integer and (not isinstance(v, int) or v < 0):
        raise BadInput(f"{where}: \"{key}\" must be a non-negative integer, got {json.dumps(v)}")
    if not math.isfinite(v):
        raise BadInput(f"{where}: \"{key}\" is not finite")
    return v


def read_history(path):
    """Returns (states, ownership, timings, skipped_last_line) from a history file."""
    states, ownership, timings = [], [], []
    try:
        with open(path, encoding="utf-8") as f:
            text = f.read()
    except OSError as e:
        raise BadInput(f"{path}: cannot read the history ({e.strerror})")
    except UnicodeDecodeError as e:
        raise BadInput(f"{path}: not UTF-8 text ({e})")
    lines = text.split("\n")
    cut_short = not text.endswith("\n") and lines[-1] != ""
    skipped = False
    for n, line in enumerate(lines, start=1):
        if not line.strip():
            continue
        where = f"{path}:{n}"
        try:
            obj = json.loads(line)
        except ValueError as e:
            if cut_short and n == len(lines):
                skipped = True  # the writer was stopped mid-line
                continue
            raise BadInput(f"{where}: malformed JSON line ({e})")
        if not isinstance(obj, dict):
            raise BadInput(f"{where}: a line must be a JSON object")
        k = obj.get("k")
        if k == "state":
            states.append({
                "recv_t": _number(obj, "recv_t", where),
                "src_t": _number(obj, "src_t", where),
                "object": _number(obj, "object", where, True),
                "owner": _number(obj, "owner", where, True),
                "epoch": _number(obj, "epoch", where, True),
                "step": _number(obj, "step", where, True),
            })
        elif k == "ownership":
            for key in ("kind",):
                if key not in obj:
                    raise BadInput(f"{where}: no \"{key}\"")
            ownership.append({
                "kind": obj["kind"],
                "recv_t": _number(obj, "recv_t", where),
                "src_t": _number(obj, "src_t", where),
                "object": _number(obj, "object", where, True),
                "from": _number(obj, "from", where, True),
                "to": _number(obj, "to", where, True),
                "epoch": _number(obj, "epoch", where, True),
            })
        elif k == "timing":
            yielded = obj.get("yielded")
            if yielded is not None and not isinstance(yielded, bool):
                raise BadInput(f"{where}: \"yielded\" must be true, false or null")
            leaving = obj.get("leaving", False)
            if not isinstance(leaving, bool):
                raise BadInput(f"{where}: \"leaving\" must be true or false")
            timings.append({
                "recv_t": _number(obj, "recv_t", where),
                "src_t": _number(obj, "src_t", where),
                "node": _number(obj, "node", where, True),
                "step": _number(obj, "step", where, True),
                "leaving": leaving,
                "yielded": yielded,
                "hears": obj.get("hears"),
                "guid": obj.get("guid", ""),
                "invalid": obj.get("invalid", ""),
            })
        else:
            raise BadInput(f"{where}: unknown line kind {json.dumps(k)}; "
                           "the kinds are state, ownership, timing")
    if not states:
        raise BadInput(f"{path}: no state in the history (did dsim check see the world?)")
    return states, ownership, timings, skipped


def read_events(path):
    """Returns the events sorted by time, each with its groups (or one_way) checked."""
    try:
        with open(path, encoding="utf-8") as f:
            events = json.load(f)
    except OSError as e:
        raise BadInput(f"{path}: cannot read the events ({e.strerror})")
    except ValueError as e:
        raise BadInput(f"{path}: malformed JSON ({e})")
    if not isinstance(events, list):
        raise BadInput(f"{path}: the events must be a JSON list")
    out = []
    for i, e in enumerate(events):
        where = f"{path}: event {i}"
        if not isinstance(e, dict):
            raise BadInput(f"{where}: must be a JSON object")
        t = _number(e, "t", where)
        what = e.get("what")
        if what == "heal":
            out.append({"t": t, "what": "heal"})
            continue
        if what != "cut":
            raise BadInput(f"{where}: \"what\" must be \"cut\" or \"heal\", got {json.dumps(what)}")
        if "groups" in e:
            groups = e["groups"]
            if (not isinstance(groups, list) or len(groups) < 2 or
                    not all(isinstance(g, list) and g for g in groups) or
                    not all(isinstance(n, int) and not isinstance(n, bool) and n > 0
                            for g in groups for n in g)):
                raise BadInput(f"{where}: \"groups\" must be a list of at least 2 non-empty "
                               "lists of node ids, e.g. [[1, 2], [3, 4]]")
            flat = [n for g in groups for n in g]
            if len(flat) != len(set(flat)):
                raise BadInput(f"{where}: a node is in two groups: {json.dumps(groups)}")
            out.append({"t": t, "what": "cut", "groups": [sorted(g) for g in groups]})
        elif "one_way" in e:
            ow = e["one_way"]
            if (not isinstance(ow, list) or len(ow) != 2 or
                    not all(isinstance(n, int) and not isinstance(n, bool) and n > 0 for n in ow)
                    or ow[0] == ow[1]):
                raise BadInput(f"{where}: \"one_way\" must be [from, to], two node ids")
            out.append({"t": t, "what": "cut", "one_way": ow})
        else:
            raise BadInput(f"{where}: a cut needs \"groups\" or \"one_way\"")
    out.sort(key=lambda e: e["t"])
    return out


def majority_group(groups):
    """The group that holds a majority (more than half, or half with the lowest id), or None."""
    nodes = [n for g in groups for n in g]
    total, lowest = len(nodes), min(nodes)
    for g in groups:
        if 2 * len(g) > total or (2 * len(g) == total and lowest in g):
            return g
    return None


def cut_windows(events, end_t):
    """The cuts as windows: t0, t1 (the heal, the next cut or the end), the cut itself."""
    windows = []
    for i, e in enumerate(events):
        if e["what"] != "cut":
            continue
        t1 = end_t
        for later in events[i + 1:]:
            t1 = later["t"]
            break
        windows.append({"t0": e["t"], "t1": max(t1, e["t"]), "event": e})
    return windows


def overlap(a0, a1, b0, b1):
    return max(0.0, min(a1, b1) - max(a0, b0))


def percentile(values, q):
    if not values:
        return None
    v = sorted(values)
    k = (len(v) - 1) * q / 100.0
    lo, hi = math.floor(k), math.ceil(k)
    return v[lo] + (v[hi] - v[lo]) * (k - lo)


def check_two_owners(by_object):
    violating_objects, violating_states, examples = set(), 0, []
    for obj, states in sorted(by_object.items()):
        first = {}  # claim -> first src_t
        for s in states:
            c = (s["epoch"], s["owner"])
            if c not in first or s["src_t"] < first[c]:
                first[c] = s["src_t"]
        claims = sorted(first, key=lambda c: claim_key(*c))
        # For each claim, the earliest first state of a newer claim of another owner.
        newer_first = {}
        for i, c in enumerate(claims):
            best = None
            for d in claims[i + 1:]:
                if d[1] != c[1] and (best is None or first[d] < first[best]):
                    best = d
            newer_first[c] = best
        per_pair = {}
        for s in states:
            c = (s["epoch"], s["owner"])
            d = newer_first[c]
            if d is None or s["src_t"] <= first[d] + IN_FLIGHT_S:
                continue
            violating_states += 1
            violating_objects.add(obj)
            p = per_pair.setdefault((c, d), {"first": s["src_t"], "last": s["src_t"], "n": 0})
            p["first"] = min(p["first"], s["src_t"])
            p["last"] = max(p["last"], s["src_t"])
            p["n"] += 1
        for (c, d), p in sorted(per_pair.items(), key=lambda kv: kv[1]["first"]):
            if len(examples) < MAX_EXAMPLES:
                examples.append({
                    "object": obj,
                    "nodes": [c[1], d[1]],
                    "stale_claim": {"owner": c[1], "epoch": c[0]},
                    "newer_claim": {"owner": d[1], "epoch": d[0], "first_src_t": first[d]},
                    "stale_writes": p["n"],
                    "stale_first_src_t": p["first"],
                    "stale_last_src_t": p["last"],
                    "overlap_s": round(p["last"] - first[d], 3),
                })
    return {
        "count": len(violating_objects),
        "objects": sorted(violating_objects),
        "states": violating_states,
        "examples": examples,
        "ok": not violating_objects,
    }


def check_minority_writes(states, windows):
    count, examples, nodes = 0, [], set()
    for w in windows:
        e = w["event"]
        if "groups" not in e:
            continue
        major = majority_group(e["groups"])
        inside = set(major) if major else set()
        t_from = w["t0"] + YIELD_S + IN_FLIGHT_S
        per_node = {}
        for s in states:
            if s["owner"] in inside or not (t_from < s["src_t"] < w["t1"]):
                continue
            count += 1
            nodes.add(s["owner"])
            p = per_node.setdefault(s["owner"], {"n": 0, "last": s["src_t"]})
            p["n"] += 1
            p["last"] = max(p["last"], s["src_t"])
        for node, p in sorted(per_node.items()):
            if len(examples) < MAX_EXAMPLES:
                examples.append({"node": node, "cut_t": w["t0"], "states": p["n"],
                                 "last_after_cut_s": round(p["last"] - w["t0"], 3)})
    return {"count": count, "nodes": sorted(nodes), "examples": examples, "ok": count == 0}


def check_lost(by_object, objects, end_t, last_heal):
    lost_end, lost_heal = [], []
    for obj in objects:
        ts = [s["src_t"] for s in by_object.get(obj, [])]
        if not any(t >= end_t - RECENT_S for t in ts):
            lost_end.append(obj)
        if last_heal is not None and not any(last_heal <= t <= last_heal + AFTER_HEAL_S
                                             for t in ts):
            lost_heal.append(obj)
    lost = sorted(set(lost_end) | set(lost_heal))
    return {
        "count": len(lost),
        "objects": lost,
        "none_in_last_2s": lost_end,
        "none_within_3s_of_heal": lost_heal,
        "ok": not lost,
    }


def check_adoption(by_object, windows, lease):
    bound = 2 * lease + 1.0
    times, late, healed_first, per_cut = [], [], 0, []
    for w in windows:
        e = w["event"]
        if "groups" not in e:
            continue
        major = majority_group(e["groups"])
        if major is None:
            per_cut.append({"cut_t": w["t0"], "majority": None, "objects": 0})
            continue
        inside = set(major)
        n_here = 0
        for obj, states in sorted(by_object.items()):
            before = [s for s in states if s["src_t"] <= w["t0"]]
            if not before:
                continue
            owner = max(before, key=lambda s: claim_key(s["epoch"], s["owner"]))["owner"]
            if owner in inside:
                continue
            n_here += 1
            after = [s["src_t"] for s in states
                     if s["owner"] in inside and w["t0"] < s["src_t"] <= w["t1"]]
            if after:
                dt = min(after) - w["t0"]
                times.append(dt)
                if dt > bound:
                    late.append({"object": obj, "cut_t": w["t0"], "from": owner,
                                 "adoption_s": round(dt, 3)})
            elif w["t1"] - w["t0"] > bound:
                late.append({"object": obj, "cut_t": w["t0"], "from": owner, "adoption_s": None})
            else:
                healed_first += 1
        per_cut.append({"cut_t": w["t0"], "majority": major, "objects": n_here})
    return {
        "count": len(times),
        "p50": percentile(times, 50),
        "max": max(times) if times else None,
        "bound_s": bound,
        "late": late[:MAX_EXAMPLES],
        "late_count": len(late),
        "healed_first": healed_first,
        "cuts": per_cut,
        "ok": not late,
    }


def check_back_after_heal(timings, last_heal, end_t):
    nodes = sorted({t["node"] for t in timings})
    alive = sorted({t["node"] for t in timings if t["src_t"] >= end_t - RECENT_S})
    per_node, failed = {}, []
    if last_heal is not None:
        for n in alive:
            back = [t["src_t"] for t in timings
                    if t["node"] == n and t["src_t"] >= last_heal and t["yielded"] is not True
                    and not t["leaving"]]
            dt = min(back) - last_heal if back else None
            per_node[str(n)] = None if dt is None else round(dt, 3)
            if dt is None or dt > BACK_AFTER_HEAL_S:
                failed.append(n)
    guids = {}
    for t in timings:
        guids.setdefault(t["node"], set()).add(t["guid"])
    return {
        "per_node": per_node,
        "max": max((v for v in per_node.values() if v is not None), default=None),
        "bound_s": BACK_AFTER_HEAL_S,
        "failed_nodes": failed,
        "not_alive_at_end": [n for n in nodes if n not in alive],
        "participants": {str(n): len(g) for n, g in sorted(guids.items())},
        "ok": not failed,
    }


def check_unpublished(by_object, objects, windows, end_t):
    quiet = []  # windows with no majority anywhere
    for w in windows:
        e = w["event"]
        if "groups" in e and majority_group(e["groups"]) is None:
            quiet.append((w["t0"], w["t1"]))
    worst = {}
    for obj in objects:
        ts = sorted(s["src_t"] for s in by_object.get(obj, []))
        if not ts:
            continue
        best = (0.0, ts[0])
        for a, b in zip(ts, ts[1:] + [end_t]):
            gap = (b - a) - sum(overlap(a, b, q0, q1) for q0, q1 in quiet)
            if gap > best[0]:
                best = (gap, a)
        worst[obj] = best
    values = [g for g, _ in worst.values()]
    top = sorted(worst.items(), key=lambda kv: -kv[1][0])[:MAX_EXAMPLES]
    return {
        "p50": percentile(values, 50),
        "max": max(values) if values else None,
        "worst": [{"object": o, "gap_s": round(g, 3), "from_src_t": a} for o, (g, a) in top],
    }


def check_spurious_yields(timings, events, windows):
    starts = []  # (node, t, lasted_s)
    by_node = {}
    for t in timings:
        by_node.setdefault(t["node"], []).append(t)
    for node, ts in sorted(by_node.items()):
        ts.sort(key=lambda t: t["src_t"])
        began = None
        for prev, cur in zip([None] + ts[:-1], ts):
            was = prev is not None and prev["yielded"] is True
            if cur["yielded"] is True and not was and prev is not None:
                began = cur["src_t"]
            if cur["yielded"] is not True and was and began is not None:
                starts.append((node, began, cur["src_t"] - began))
                began = None
        if began is not None:
            starts.append((node, began, None))
    found, per_node = [], {}
    for node, t, lasted in starts:
        in_force = None
        for w in windows:
            if w["t0"] - STAGING_S <= t < w["t1"]:
                in_force = w
        if in_force is not None:
            e = in_force["event"]
            if "groups" not in e:
                continue
            major = majority_group(e["groups"])
            if major is None or node not in major:
                continue
        before = [e for e in events if e["t"] <= t]
        last = before[-1] if before else None
        per_node[str(node)] = per_node.get(str(node), 0) + 1
        found.append({"node": node, "t": t,
                      "after": last["what"] if last else "start",
                      "since_s": round(t - last["t"], 3) if last else None,
                      "lasted_s": None if lasted is None else round(lasted, 3)})
    return {"count": len(found), "per_node": per_node, "examples": found[:MAX_EXAMPLES]}


def analyse(history_path, events_path, lease, objects_arg=None):
    states, ownership, timings, skipped = read_history(history_path)
    events = read_events(events_path)
    end_t = max([s["recv_t"] for s in states] + [t["recv_t"] for t in timings] +
                [o["recv_t"] for o in ownership])
    by_object = {}
    for s in states:
        by_object.setdefault(s["object"], []).append(s)
    for v in by_object.values():
        v.sort(key=lambda s: s["src_t"])
    objects = sorted(objects_arg) if objects_arg else sorted(
        set(by_object) | {o["object"] for o in ownership})
    windows = cut_windows(events, end_t)
    heals = [e["t"] for e in events if e["what"] == "heal"]
    last_heal = max(heals) if heals else None
    props = {
        "two_owners": check_two_owners(by_object),
        "minority_writes": check_minority_writes(states, windows),
        "lost_after_heal": check_lost(by_object, objects, end_t, last_heal),
        "adoption_s": check_adoption(by_object, windows, lease),
        "back_after_heal_s": check_back_after_heal(timings, last_heal, end_t),
        "unpublished_s": check_unpublished(by_object, objects, windows, end_t),
        "spurious_yields": check_spurious_yields(timings, events, windows),
    }
    failed = [name for name, p in props.items() if p.get("ok") is False]
    adopts = [o for o in ownership if o["kind"] == "adopt"]
    return {
        "ok": not failed,
        "failed": failed,
        "properties": props,
        "history": {
            "states": len(states),
            "ownership": len(ownership),
            "adopt_messages": len(adopts),
            "timings": len(timings),
            "timings_invalid": sum(1 for t in timings if t["invalid"]),
            "yielded_field": any(t["yielded"] is not None for t in timings),
            "yielded_timings": sum(1 for t in timings if t["yielded"] is True),
            "start_t": min(s["src_t"] for s in states),
            "end_t": end_t,
            "skipped_last_line": skipped,
        },
        "objects": len(objects),
        "events": events,
        "lease_s": lease,
    }


def parse_objects(text):
    try:
        if "," in text:
            ids = [int(x) for x in text.split(",")]
        else:
            ids = list(range(1, int(text) + 1))
    except ValueError:
        raise BadInput(f"--objects must be a count N (ids 1..N) or ids 1,2,5, got '{text}'")
    if not ids or any(i <= 0 for i in ids):
        raise BadInput(f"--objects must name positive ids, got '{text}'")
    return ids


def main(argv):
    ap = argparse.ArgumentParser(
        description="Check a partition test's history (dsim check --history) against its "
        "events.")
    ap.add_argument("history", help="the history, JSON lines (dsim check --history FILE)")
    ap.add_argument("--events", required=True, help="the scenario's events, a JSON list")
    ap.add_argument("--lease", type=float, default=1.0,
                    help="the liveliness lease of the nodes (s), default 1.0")
    ap.add_argument("--objects", help="the world's objects: a count N (ids 1..N) or ids 1,2,5 "
                    "(default: every object in the history)")
    try:
        args = ap.parse_args(argv)
    except SystemExit as e:
        return 0 if e.code == 0 else 2
    try:
        if not (args.lease > 0 and math.isfinite(args.lease)):
            raise BadInput(f"--lease must be a positive number of seconds, got {args.lease}")
        objects = parse_objects(args.objects) if args.objects else None
        report = analyse(args.history, args.events, args.lease, objects)
    except BadInput as e:
        print(f"partition_check.py: {e}", file=sys.stderr)
        return 2
    print(json.dumps(report))
    return 0 if report["ok"] else 1


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
