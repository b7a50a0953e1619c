#!/usr/bin/env python3
"""Unit tests of tools/partition_check.py on small synthetic histories: 4 nodes, 8 objects
(two per node, the default spread), states at 20 per second, NodeTiming at 10 per second; a
cut {1,2}|{3,4} at T0 + 5 s healed at T0 + 15 s. Each test bends the clean history one way
and checks that the property it breaks, and only that one, fails."""
import json
import os
import subprocess
import sys
import tempfile
import unittest

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
import partition_check as pc  # noqa: E402

T0 = 1700000000.0
CUT, HEAL, END = T0 + 5.0, T0 + 15.0, T0 + 25.0
RATE = 20.0


def owner_at_start(obj):
    return (obj - 1) // 2 + 1  # objects 1, 2 on node 1, ... 7, 8 on node 4


class World:
    """A synthetic history: states per object as runs of (owner, epoch, t_from, t_to)."""

    def __init__(self):
        self.runs = {o: [] for o in range(1, 9)}
        self.yielded = {n: [] for n in range(1, 5)}  # (t_from, t_to) with yielded = true
        self.extra = []

    def run(self, obj, owner, epoch, t0, t1):
        self.runs[obj].append((owner, epoch, t0, t1))

    def lines(self):
        out = []
        for obj, runs in self.runs.items():
            for owner, epoch, t0, t1 in runs:
                t, step = t0, 0
                while t < t1:
                    out.append({"k": "state", "recv_t": t + 0.002, "src_t": t, "object": obj,
                                "owner": owner, "epoch": epoch, "step": step})
                    t += 1.0 / RATE
                    step += 1
        for n in range(1, 5):
            t, step = T0, 0
            while t < END:
                y = any(a <= t < b for a, b in self.yielded[n])
                out.append({"k": "timing", "recv_t": t + 0.002, "src_t": t, "node": n,
                            "step": step, "leaving": False, "yielded": y, "hears": [],
                            "objects": 2, "guid": f"01.0f.00.0{n}"})
                t += 0.1
                step += 10
        out.extend(self.extra)
        out.sort(key=lambda j: j["recv_t"])
        return out


def clean_two_two(adopt_after=1.5):
    """Nodes 3, 4 yield 0.3 s after the cut; 1 and 2 adopt their objects adopt_after s after
    it, under epoch 2, and keep them; 3 and 4 come back 0.5 s after the heal with nothing."""
    w = World()
    for obj in range(1, 9):
        o = owner_at_start(obj)
        if o in (1, 2):
            w.run(obj, o, 1, T0, END)
        else:
            adopter = 1 if obj % 2 else 2
            w.run(obj, o, 1, T0, CUT + 0.3)
            w.run(obj, adopter, 2, CUT + adopt_after, END)
            w.extra.append({"k": "ownership", "recv_t": CUT + adopt_after, "src_t":
                            CUT + adopt_after, "kind": "adopt", "object": obj, "from": o,
                            "to": adopter, "epoch": 2, "step": 0})
    for n in (3, 4):
        w.yielded[n].append((CUT + 0.3, HEAL + 0.5))
    return w


def cut_events(groups=([1, 2], [3, 4])):
    return [{"t": CUT, "what": "cut", "groups": [list(g) for g in groups]},
            {"t": HEAL, "what": "heal"}]


class Runner(unittest.TestCase):
    def setUp(self):
        self.dir = tempfile.TemporaryDirectory()

    def tearDown(self):
        self.dir.cleanup()

    def check(self, lines, events, *extra, raw=None):
        h = os.path.join(self.dir.name, "history.jsonl")
        e = os.path.join(self.dir.name, "events.json")
        with open(h, "w") as f:
            if raw is not None:
                f.write(raw)
            else:
                for j in lines:
                    f.write(json.dumps(j) + "\n")
        with open(e, "w") as f:
            json.dump(events, f)
        r = subprocess.run([sys.executable, os.path.join(HERE, "partition_check.py"), h,
                            "--events", e, *extra], capture_output=True, text=True)
        report = json.loads(r.stdout) if r.stdout.strip() else None
        return r.returncode, report, r.stderr


class Properties(Runner):
    def test_a_clean_cut_with_adoption_passes(self):
        rc, r, err = self.check(clean_two_two().lines(), cut_events())
        self.assertEqual(rc, 0, err + json.dumps(r))
        p = r["properties"]
        self.assertEqual(p["two_owners"]["count"], 0)
        self.assertEqual(p["adoption_s"]["count"], 4)  # nodes 3 and 4's objects
        self.assertAlmostEqual(p["adoption_s"]["max"], 1.5, delta=1.0 / RATE)
        self.assertEqual(p["adoption_s"]["cuts"][0]["majority"], [1, 2])  # the tie, lowest id
        self.assertEqual(p["lost_after_heal"]["count"], 0)
        self.assertAlmostEqual(p["back_after_heal_s"]["per_node"]["3"], 0.5, delta=0.11)
        self.assertAlmostEqual(p["back_after_heal_s"]["per_node"]["1"], 0.0, delta=0.11)
        # Objects 5..8 went unpublished from the yield to the adoption: 1.2 s.
        self.assertAlmostEqual(p["unpublished_s"]["max"], 1.2, delta=2.0 / RATE)

    def test_an_interleaving_fails_two_owners(self):
        w = clean_two_two()
        w.runs[5] = [(3, 1, T0, HEAL), (1, 2, CUT + 1.5, END)]  # node 3 never yields object 5
        rc, r, _ = self.check(w.lines(), cut_events())
        self.assertEqual(rc, 1)
        p = r["properties"]
        self.assertEqual(p["two_owners"]["count"], 1)
        self.assertEqual(p["two_owners"]["objects"], [5])
        ex = p["two_owners"]["examples"][0]
        self.assertEqual(ex["nodes"], [3, 1])
        self.assertEqual(ex["newer_claim"], {"owner": 1, "epoch": 2, "first_src_t": CUT + 1.5})
        self.assertAlmostEqual(ex["overlap_s"], HEAL - CUT - 1.5, delta=2.0 / RATE)
        self.assertFalse(p["minority_writes"]["ok"])  # and it wrote without a majority
        self.assertEqual(p["minority_writes"]["nodes"], [3])
        self.assertIn("two_owners", r["failed"])

    def test_two_adopters_under_one_epoch_fail_two_owners(self):
        w = clean_two_two()
        w.run(7, 2, 2, CUT + 1.6, END)  # node 1 also adopted 7 under epoch 2; the lower id wins
        rc, r, _ = self.check(w.lines(), cut_events())
        self.assertEqual(rc, 1)
        self.assertEqual(r["properties"]["two_owners"]["objects"], [7])
        self.assertEqual(r["failed"], ["two_owners"])

    def test_a_handover_within_the_in_flight_tolerance_passes(self):
        w = clean_two_two()
        # Object 1 handed from node 1 to node 2 at T0 + 20 s: node 1's last state written
        # 30 ms after node 2's first (the asynchrony bound), under 50 ms.
        w.runs[1] = [(1, 1, T0, T0 + 20.03), (2, 2, T0 + 20.0, END)]
        rc, r, err = self.check(w.lines(), cut_events())
        self.assertEqual(rc, 0, err + json.dumps(r["properties"]["two_owners"]))
        w.runs[1] = [(1, 1, T0, T0 + 20.2), (2, 2, T0 + 20.0, END)]
        rc, r, _ = self.check(w.lines(), cut_events())
        self.assertEqual(rc, 1)
        self.assertEqual(r["properties"]["two_owners"]["objects"], [1])

    def test_a_missing_object_fails_lost_after_heal(self):
        w = clean_two_two()
        w.runs[6] = [(3, 1, T0, CUT + 0.3)]  # yielded, never adopted, never back
        rc, r, _ = self.check(w.lines(), cut_events())
        self.assertEqual(rc, 1)
        lost = r["properties"]["lost_after_heal"]
        self.assertEqual(lost["objects"], [6])
        self.assertEqual(lost["none_in_last_2s"], [6])
        self.assertIn("lost_after_heal", r["failed"])
        self.assertIn("adoption_s", r["failed"])  # the 10 s cut outlasted the bound

    def test_an_object_back_late_after_the_heal_fails_lost_after_heal(self):
        w = clean_two_two()
        w.runs[2] = [(1, 1, T0, HEAL - 1.0), (1, 1, HEAL + 3.5, END)]
        rc, r, _ = self.check(w.lines(), cut_events())
        self.assertEqual(rc, 1)
        lost = r["properties"]["lost_after_heal"]
        self.assertEqual(lost["none_within_3s_of_heal"], [2])
        self.assertEqual(lost["none_in_last_2s"], [])

    def test_slow_adoption_fails(self):
        rc, r, _ = self.check(clean_two_two(adopt_after=3.5).lines(), cut_events())
        self.assertEqual(rc, 1)
        a = r["properties"]["adoption_s"]
        self.assertEqual(r["failed"], ["adoption_s"])
        self.assertEqual(a["bound_s"], 3.0)
        self.assertEqual(a["late_count"], 4)
        self.assertAlmostEqual(a["max"], 3.5, delta=1.0 / RATE)
        # A longer lease allows it: 2 x 1.5 + 1 = 4 s.
        rc, r, _ = self.check(clean_two_two(adopt_after=3.5).lines(), cut_events(), "--lease",
                              "1.5")
        self.assertEqual(rc, 0)

    def test_a_cut_healed_before_the_bound_does_not_require_adoption(self):
        w = clean_two_two()
        for obj in (5, 6, 7, 8):  # node 3, 4 resume their own objects after a 1 s cut
            w.runs[obj] = [(owner_at_start(obj), 1, T0, CUT + 0.3),
                           (owner_at_start(obj), 1, CUT + 1.2, END)]
        events = [{"t": CUT, "what": "cut", "groups": [[1, 2], [3, 4]]},
                  {"t": CUT + 1.0, "what": "heal"}]
        w.yielded = {n: [] for n in range(1, 5)}
        rc, r, err = self.check(w.lines(), events)
        self.assertEqual(rc, 0, err + json.dumps(r["properties"]))
        self.assertEqual(r["properties"]["adoption_s"]["healed_first"], 4)

    def test_a_node_still_yielded_after_the_heal_fails_back_after_heal(self):
        w = clean_two_two()
        w.yielded[4] = [(CUT + 0.3, END)]
        rc, r, _ = self.check(w.lines(), cut_events())
        self.assertEqual(rc, 1)
        b = r["properties"]["back_after_heal_s"]
        self.assertEqual(b["failed_nodes"], [4])
        self.assertIsNone(b["per_node"]["4"])
        self.assertEqual(r["failed"], ["back_after_heal_s"])

    def test_a_yield_with_no_cut_in_force_is_reported_not_failed(self):
        w = clean_two_two()
        w.yielded[2].append((HEAL + 2.0, HEAL + 2.15))  # node 2 yields, healed, for 150 ms
        rc, r, err = self.check(w.lines(), cut_events())
        self.assertEqual(rc, 0, err)
        y = r["properties"]["spurious_yields"]
        self.assertEqual(y["count"], 1)
        self.assertEqual(y["per_node"], {"2": 1})
        ex = y["examples"][0]
        self.assertEqual(ex["after"], "heal")
        self.assertAlmostEqual(ex["since_s"], 2.0, delta=0.11)
        self.assertAlmostEqual(ex["lasted_s"], 0.15, delta=0.11)
        # The minority's yields during the cut are the rule, not spurious.
        rc, r, _ = self.check(clean_two_two().lines(), cut_events())
        self.assertEqual(r["properties"]["spurious_yields"]["count"], 0)

    def test_no_majority_anywhere_nobody_adopts_and_nothing_is_lost(self):
        # {1}|{2}|{3,4}: every node yields; after the heal each resumes its own objects.
        w = World()
        for obj in range(1, 9):
            o = owner_at_start(obj)
            w.run(obj, o, 1, T0, CUT + 0.4)
            w.run(obj, o, 1, HEAL + 0.6, END)
        for n in range(1, 5):
            w.yielded[n].append((CUT + 0.4, HEAL + 0.6))
        events = cut_events(groups=([1], [2], [3, 4]))
        rc, r, err = self.check(w.lines(), events)
        self.assertEqual(rc, 0, err + json.dumps(r["properties"]))
        p = r["properties"]
        self.assertEqual(p["adoption_s"]["count"], 0)
        self.assertIsNone(p["adoption_s"]["cuts"][0]["majority"])
        # The cut itself does not count as unpublished time: only the 0.6 s after the heal.
        self.assertAlmostEqual(p["unpublished_s"]["max"], 0.6, delta=2.0 / RATE)
        # A node that goes on writing there fails minority_writes (and nothing else).
        w.run(3, 2, 1, CUT + 0.4, CUT + 2.0)
        rc, r, _ = self.check(w.lines(), events)
        self.assertEqual(rc, 1)
        self.assertEqual(r["failed"], ["minority_writes"])
        self.assertEqual(r["properties"]["minority_writes"]["nodes"], [2])


class BadInput(Runner):
    def test_a_malformed_line_exits_2_with_its_line_number(self):
        lines = [json.dumps(j) for j in clean_two_two().lines()[:5]]
        lines.insert(2, '{"k": "state", "recv_t": 1.0, ')
        rc, r, err = self.check(None, cut_events(), raw="\n".join(lines) + "\n")
        self.assertEqual(rc, 2)
        self.assertIsNone(r)
        self.assertIn("history.jsonl:3: malformed JSON line", err)

    def test_a_last_line_cut_short_is_skipped(self):
        lines = [json.dumps(j) for j in clean_two_two().lines()]
        rc, r, err = self.check(None, cut_events(), raw="\n".join(lines) + '\n{"k": "sta')
        self.assertEqual(rc, 0, err)
        self.assertTrue(r["history"]["skipped_last_line"])

    def test_missing_fields_and_unknown_kinds_are_named(self):
        rc, _, err = self.check([{"k": "state", "recv_t": 1.0, "src_t": 1.0, "object": 1}],
                                cut_events())
        self.assertEqual(rc, 2)
        self.assertIn('history.jsonl:1: no "owner"', err)
        rc, _, err = self.check([{"k": "frob"}], cut_events())
        self.assertEqual(rc, 2)
        self.assertIn('unknown line kind "frob"', err)
        rc, _, err = self.check([{"k": "timing", "recv_t": 1, "src_t": 1, "node": 1, "step": 1,
                                  "yielded": "yes"}], cut_events())
        self.assertEqual(rc, 2)
        self.assertIn('"yielded" must be true, false or null', err)

    def test_bad_events_exit_2(self):
        good = clean_two_two().lines()
        for events, message in [
            ({"t": 1}, "the events must be a JSON list"),
            ([{"t": 1, "what": "snap"}], '"what" must be "cut" or "heal"'),
            ([{"t": 1, "what": "cut"}], 'a cut needs "groups" or "one_way"'),
            ([{"t": 1, "what": "cut", "groups": [[1, 2]]}], '"groups" must be a list'),
            ([{"t": 1, "what": "cut", "groups": [[1, 2], [2, 3]]}], "a node is in two groups"),
            ([{"t": 1, "what": "cut", "one_way": [3]}], '"one_way" must be [from, to]'),
            ([{"what": "heal"}], 'event 0: no "t"'),
        ]:
            rc, _, err = self.check(good, events)
            self.assertEqual(rc, 2, message)
            self.assertIn(message, err)

    def test_an_empty_history_or_a_missing_file_exits_2(self):
        rc, _, err = self.check([], cut_events())
        self.assertEqual(rc, 2)
        self.assertIn("no state in the history", err)
        r = subprocess.run([sys.executable, os.path.join(HERE, "partition_check.py"),
                            "/nonexistent/history.jsonl", "--events", "/nonexistent/e.json"],
                           capture_output=True, text=True)
        self.assertEqual(r.returncode, 2)
        self.assertIn("cannot read the history", r.stderr)
        r = subprocess.run([sys.executable, os.path.join(HERE, "partition_check.py")],
                           capture_output=True, text=True)
        self.assertEqual(r.returncode, 2)


class Majority(unittest.TestCase):
    def test_majority_and_the_lowest_id_tie_break(self):
        self.assertEqual(pc.majority_group([[1, 2, 3], [4]]), [1, 2, 3])
        self.assertEqual(pc.majority_group([[4], [1, 2, 3]]), [1, 2, 3])
        self.assertEqual(pc.majority_group([[3, 4], [1, 2]]), [1, 2])
        self.assertIsNone(pc.majority_group([[1], [2], [3, 4]]))
        self.assertEqual(pc.majority_group([[2], [1, 3], [4, 5, 6, 7]]), [4, 5, 6, 7])

    def test_claim_order_newer_epoch_then_lower_owner(self):
        self.assertLess(pc.claim_key(1, 1), pc.claim_key(2, 4))
        self.assertLess(pc.claim_key(2, 4), pc.claim_key(2, 1))


if __name__ == "__main__":
    unittest.main()
