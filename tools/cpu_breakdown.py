#!/usr/bin/env python3
"""The cost of distribution from one run's metrics (sim_node --metrics, one file per node), as
JSON: CPU time per step and node by part, and summed over the nodes per world step.

From the first record at or past --from-step to each node's last record (the cumulative cpu_*
fields of the records), per step:
  process      the node's process, every thread (CLOCK_PROCESS_CPUTIME_ID)
  dds_threads  the process less the stepping thread: Fast DDS's receive and event threads
  receive      the stepping thread taking and checking the readers' samples
  apply_remote moving the remote states on to the step and into the world
  remote_pairs the candidate pairs with a remote body (their vertex updates and contact tests):
               the loads' CPU time in the proportion of the pairs' wall time
  broadphase   the boxes and pairs of every body (remote ones included), the same way
  own          the rest of the drift and the loads: the owned bodies' own work
  publish      the writes (states, timing)
  other        the rest of the stepping thread (the gate, the metrics, the balancer)
and the wall-clock rate: steps_per_s per node over the same records, world_steps_per_s the
slowest node's.
Usage: tools/cpu_breakdown.py [--from-step 50] METRICS...
"""
import argparse
import json
import sys


def node_records(path):
    recs = []
    with open(path) as f:
        for line in f:
            line = line.strip()
            if not line:
                continue
            j = json.loads(line)
            if j.get("summary") or "cpu_process_s" not in j:
                continue
            recs.append(j)
    return recs


def breakdown(recs, from_step):
    """Per-step CPU (ms) by part between the first record at or past from_step and the last."""
    start = next((r for r in recs if r["step"] >= from_step), None)
    end = recs[-1] if recs else None
    if start is None or end is None or end["step"] <= start["step"]:
        return None
    steps = end["step"] - start["step"]

    def d(key):
        return end[key] - start[key]

    correct_cpu, correct_wall = d("cpu_correct_s"), d("correct_wall_s")
    cpu_per_wall = correct_cpu / correct_wall if correct_wall > 0 else 1.0
    remote_pairs = min(correct_cpu, d("remote_pairs_wall_s") * cpu_per_wall)
    broadphase = min(correct_cpu - remote_pairs, d("broadphase_wall_s") * cpu_per_wall)
    parts = {
        "process": d("cpu_process_s"),
        "thread": d("cpu_thread_s"),
        "receive": d("cpu_receive_s"),
        "apply_remote": d("cpu_apply_remote_s"),
        "remote_pairs": remote_pairs,
        "broadphase": broadphase,
        "own": d("cpu_predict_s") + correct_cpu - remote_pairs - broadphase,
        "publish": d("cpu_publish_s"),
    }
    parts["dds_threads"] = parts["process"] - parts["thread"]
    parts["other"] = parts["thread"] - sum(
        parts[k] for k in ("receive", "apply_remote", "remote_pairs", "broadphase", "own",
                           "publish"))
    out = {k: round(1000.0 * v / steps, 4) for k, v in parts.items()}
    out["steps"] = steps
    out["remote_pairs_per_step"] = round((end["remote_pairs"] - start["remote_pairs"]) / steps, 2)
    out["remote_vertex_updates_per_step"] = round(
        (end["remote_vertex_updates"] - start["remote_vertex_updates"]) / steps, 2)
    out["objects"] = end.get("objects")
    wall = end.get("wall_s", 0) - start.get("wall_s", 0)
    out["steps_per_s"] = round(steps / wall, 1) if wall > 0 else None
    return out


def summarize(paths, from_step):
    nodes = {}
    for p in paths:
        recs = node_records(p)
        if not recs:
            continue
        b = breakdown(recs, from_step)
        if b is not None:
            nodes[recs[-1]["node"]] = b
    if not nodes:
        return None
    keys = ["process", "thread", "dds_threads", "receive", "apply_remote", "remote_pairs",
            "broadphase", "own", "publish", "other"]
    total = {k: round(sum(n[k] for n in nodes.values()), 4) for k in keys}
    rates = [n["steps_per_s"] for n in nodes.values() if n.get("steps_per_s")]
    return {"nodes": len(nodes), "from_step": from_step,
            "cpu_ms_per_world_step": total,
            "world_steps_per_s": min(rates) if rates else None,
            "per_node": {str(k): v for k, v in sorted(nodes.items())}}


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--from-step", type=int, default=50)
    ap.add_argument("metrics", nargs="+")
    a = ap.parse_args()
    s = summarize(a.metrics, a.from_step)
    if s is None:
        print("cpu_breakdown.py: no records with cpu_* fields past step %d" % a.from_step,
              file=sys.stderr)
        return 1
    print(json.dumps(s))
    return 0


if __name__ == "__main__":
    sys.exit(main())
