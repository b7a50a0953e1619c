#!/usr/bin/env python3
"""Unit tests of tools/balance_report.py on synthetic metrics: the wait-based judgement (every
node's windowed wait fraction, the steps to balance by it, the world's rate, whether T names the
node the others wait on) and the whole report on a synthetic run."""
import json
import os
import subprocess
import sys
import tempfile
import unittest

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import balance_report as br  # noqa: E402


def synthetic(steps, iter_of, wait_of, t_of=None, dt=0.01):
    """per_step: step -> node -> record, iter_of(step, node) and wait_of(step, node) in s."""
    per_step = {}
    for s in steps:
        per_step[s] = {}
        for n in (1, 2, 3):
            per_step[s][n] = {"iter_s": iter_of(s, n), "wait_s": wait_of(s, n),
                              "smoothed_iter_s": (t_of or iter_of)(s, n),
                              "time_unix_s": 1000.0 + s * dt}
    return per_step


class WaitJudgement(unittest.TestCase):
    def test_windowed_wait_fraction(self):
        steps = list(range(1, 21))
        ps = synthetic(steps, lambda s, n: 0.004, lambda s, n: 0.004 if n == 2 else 0.0)
        w = br.windowed_waits(ps, [1, 2, 3], steps, window=5)
        self.assertAlmostEqual(w[10][2], 0.5)
        self.assertEqual(w[10][1], 0.0)

    def test_wait_balanced_share_and_longest_run(self):
        # Node 2 waits half its time in steps 11-15 and 31-33, nobody otherwise: with the
        # 5-step window the waits are past 0.10 in steps 11-19 and 31-37.
        steps = list(range(1, 51))
        ps = synthetic(steps, lambda s, n: 0.004,
                       lambda s, n: 0.004 if n == 2 and (11 <= s <= 15 or 31 <= s <= 33) else 0.0)
        w = br.windowed_waits(ps, [1, 2, 3], steps, window=5)
        r = br.wait_balanced_share(w, steps)
        self.assertAlmostEqual(r["wait_balanced_share_before_load"], (50 - 9 - 7) / 50)
        self.assertEqual(r["wait_balanced_longest_run_before_load"], 50 - 37)
        self.assertIsNone(br.wait_balanced_share(w, [])["wait_balanced_share_before_load"])

    def test_settles_once_no_node_waits(self):
        # Nodes 2 and 3 wait on node 1 until step 30, then nobody waits.
        steps = list(range(1, 101))
        ps = synthetic(steps, lambda s, n: 0.004,
                       lambda s, n: 0.003 if (n != 1 and s <= 30) else 0.0001)
        w = br.windowed_waits(ps, [1, 2, 3], steps, window=5)
        # Step 35's 5-step window (31-35) is the first without the waits of step 30.
        self.assertEqual(br.settle_waits(w, steps, after=20), 35 - 20)
        self.assertEqual(br.settle_waits(w, steps, after=20, until=40), -1)

    def test_world_rate(self):
        steps = list(range(1, 101))
        ps = synthetic(steps, lambda s, n: 0.004, lambda s, n: 0.0, dt=0.02)
        self.assertAlmostEqual(br.world_rate(ps, [1, 2, 3], steps, 10, 60), 50.0)

    def test_t_that_names_the_wrong_node_is_seen(self):
        # Node 1 is slow (2 and 3 wait on it), but its T says node 3 is.
        steps = list(range(1, 41))
        ps = synthetic(steps, lambda s, n: 0.004, lambda s, n: 0.0 if n == 1 else 0.002,
                       t_of=lambda s, n: 0.006 if n == 3 else 0.004)
        w = br.windowed_waits(ps, [1, 2, 3], steps)
        self.assertEqual(br.slow_node_agreement(ps, w, [1, 2, 3], steps), 0.0)
        ps = synthetic(steps, lambda s, n: 0.004, lambda s, n: 0.0 if n == 1 else 0.002,
                       t_of=lambda s, n: 0.006 if n == 1 else 0.004)
        self.assertEqual(br.slow_node_agreement(ps, w, [1, 2, 3], steps), 1.0)


class WholeReport(unittest.TestCase):
    def test_report_of_a_synthetic_run(self):
        # All 30 objects on node 1 until step 55, then 10 each; nodes 2 and 3 wait until then.
        d = tempfile.mkdtemp()
        for n in (1, 2, 3):
            with open(os.path.join(d, "m%d.jsonl" % n), "w") as f:
                for s in range(1, 201):
                    if s <= 55:
                        ids = list(range(1, 31)) if n == 1 else []
                    else:
                        ids = list(range(10 * (n - 1) + 1, 10 * n + 1))
                    it = 0.003 * len(ids) / 10 + 0.0002
                    wait = 0.002 if (s <= 55 and n != 1) else 0.0001
                    f.write(json.dumps({"node": n, "step": s, "iter_s": it, "wait_s": wait,
                                        "smoothed_iter_s": it, "time_unix_s": 1000 + 0.01 * s,
                                        "owned_ids": ids, "work_s": it, "speed_factor": 1.0}) + "\n")
                f.write(json.dumps({"summary": True, "node": n, "migrations_out": 20 if n == 1 else 0}) + "\n")
        out = subprocess.run([sys.executable, os.path.join(os.path.dirname(__file__), "balance_report.py"),
                              "--dir", d, "--steps", "200", "--start", "50"],
                             capture_output=True, text=True, check=True)
        r = json.loads(out.stdout)
        self.assertEqual(r["objects_duplicated"], 0)
        self.assertEqual(r["objects_missing"], 0)
        self.assertEqual(r["steps_to_wait_balance"], 6 + 4)  # step 56's window clears at 60
        self.assertLessEqual(r["wait_fraction_max_balanced"], 0.10)
        self.assertAlmostEqual(r["world_steps_per_s_before_load"], 100.0, places=3)


if __name__ == "__main__":
    unittest.main()
