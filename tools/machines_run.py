#!/usr/bin/env python3
"""One run of launch_scripts/machines.sh from its nodes' metrics, as a JSON line; or, with
--summary, the medians over the runs and the speedups over the 1-machine runs, with a plot of
speedup against machines beside the ideal line per scene (gnuplot, where it is installed).

A run's rate: the world's steps past --from-step over the time from the first record of any
node at or past that step to the last record of any node. Wait fractions: each node's waiting
over its iteration and waiting, from the same records. Objects: at every step that every node
recorded, every object owned by exactly one node (objects_ok).
"""
import argparse
import json
import os
import shutil
import statistics
import subprocess
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import cpu_breakdown  # noqa: E402


def read(path):
    recs = []
    for line in open(path):
        line = line.strip()
        if line:
            j = json.loads(line)
            if not j.get("summary"):
                recs.append(j)
    return recs


def run_figures(paths, from_step):
    nodes = [read(p) for p in paths]
    nodes = [n for n in nodes if n]
    past = [[r for r in n if r["step"] >= from_step] for n in nodes]
    t0 = min(p[0]["time_unix_s"] for p in past if p)
    t1 = max(p[-1]["time_unix_s"] for p in past if p)
    first = min(p[0]["step"] for p in past if p)
    last = min(p[-1]["step"] for p in past if p)
    waits = []
    for p in past:
        it = sum(r["iter_s"] for r in p)
        wt = sum(r["wait_s"] for r in p)
        waits.append(round(wt / (it + wt), 4) if it + wt > 0 else 0.0)
    # Ownership at the steps every node recorded.
    by_step = {}
    for n in nodes:
        for r in n:
            by_step.setdefault(r["step"], []).append(r["owned_ids"])
    total = max(len(set().union(*map(set, ids))) for ids in by_step.values())
    ok = True
    for step, ids in by_step.items():
        if len(ids) != len(nodes):
            continue
        flat = [i for l in ids for i in l]
        if len(flat) != len(set(flat)) or len(set(flat)) != total:
            ok = False
    return {"steps_per_s": round((last - first) / (t1 - t0), 2) if t1 > t0 else None,
            "elapsed_s": round(t1 - t0, 4), "wait_fraction": waits,
            "mean_iter_ms": [round(1000 * statistics.mean(r["iter_s"] for r in p), 4) for p in past],
            "objects": total, "objects_ok": ok}


def summary(path, plot_dir):
    runs = [json.loads(l) for l in open(path) if l.strip()]
    groups = {}
    for r in runs:
        groups.setdefault((r["scene"], r["mode"], r["nodes"]), []).append(r)
    med = {}
    for (scene, mode, n), rs in sorted(groups.items()):
        rates = [r["steps_per_s"] for r in rs if r["steps_per_s"]]
        waits = [max(r["wait_fraction"]) for r in rs]
        cpu = [r["cpu_ms_per_world_step"]["process"] for r in rs]
        med[(scene, mode, n)] = {
            "scene": scene, "mode": mode, "nodes": n, "runs": len(rs),
            "steps_per_s": statistics.median(rates) if rates else None,
            "max_wait_fraction": statistics.median(waits),
            "cpu_ms_per_world_step": statistics.median(cpu),
            "objects_ok": all(r["objects_ok"] for r in rs)}
    rows = []
    for (scene, mode, n), m in med.items():
        base = med.get((scene, mode, 1))
        if base and base["steps_per_s"] and m["steps_per_s"]:
            m["speedup"] = round(m["steps_per_s"] / base["steps_per_s"], 3)
            m["cpu_ratio_to_1"] = round(m["cpu_ms_per_world_step"] / base["cpu_ms_per_world_step"], 3)
        rows.append(m)
    if plot_dir and shutil.which("gnuplot"):
        for scene in sorted({r["scene"] for r in rows}):
            dat = os.path.join(plot_dir, "speedup_%s.dat" % scene)
            with open(dat, "w") as f:
                for mode in ("async", "sync"):
                    f.write("# %s\n" % mode)
                    for r in sorted((r for r in rows if r["scene"] == scene and r["mode"] == mode),
                                    key=lambda r: r["nodes"]):
                        if "speedup" in r:
                            f.write("%d %g\n" % (r["nodes"], r["speedup"]))
                    f.write("\n\n")
            png = os.path.join(plot_dir, "speedup_%s.png" % scene)
            script = ("set terminal png size 640,480; set output '%s'; set key left top;"
                      "set xlabel 'machines'; set ylabel 'speedup over 1 machine';"
                      "set title '%s' noenhanced; plot x title 'ideal' lt 0, '%s' index 0 w lp title 'bounded asynchrony',"
                      " '%s' index 1 w lp title 'lock-step'" % (png, scene, dat, dat))
            subprocess.run(["gnuplot", "-e", script], check=False)
    return {"summary": rows}


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--from-step", type=int, default=50)
    ap.add_argument("--scene", default="")
    ap.add_argument("--mode", default="")
    ap.add_argument("--quota", type=float, default=0)
    ap.add_argument("--round", type=int, default=1)
    ap.add_argument("--delay", default="")
    ap.add_argument("--balance", default="off")
    ap.add_argument("--balance-rule", default="thesis")
    ap.add_argument("--async-bound", type=int, default=2)
    ap.add_argument("--summary")
    ap.add_argument("--plot-dir")
    ap.add_argument("metrics", nargs="*")
    a = ap.parse_args()
    if a.summary:
        print(json.dumps(summary(a.summary, a.plot_dir)))
        return 0
    out = {"scene": a.scene, "mode": a.mode, "nodes": len(a.metrics), "quota": a.quota,
           "round": a.round, "delay_ms": a.delay, "balance": a.balance,
           "balance_rule": a.balance_rule, "async_bound": a.async_bound}
    out.update(run_figures(a.metrics, a.from_step))
    cpu = cpu_breakdown.summarize(a.metrics, a.from_step)
    out["cpu_ms_per_world_step"] = cpu["cpu_ms_per_world_step"] if cpu else None
    print(json.dumps(out))
    return 0


if __name__ == "__main__":
    sys.exit(main())
