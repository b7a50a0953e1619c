#!/usr/bin/env python3
"""A Jepsen-style network partition test of a shared world of 4 sim_nodes.

Usage: test/partition/partition_test.py --bin build/bin --scenario NAME --work DIR [--json]
       [--scene FILE] [--qos FILE] [--domain N] [--rate HZ] [--settle S]

Builds a network of its own: one namespace holding a bridge, and 5 namespaces (nodes 1..4 and
an observer), each with a veth on the bridge and an address in 10.78.Y.0/24 (names and Y from
the pid, so that runs side by side do not meet). Starts 4 sim_nodes (--nodes 4, unicast
--peers: the other nodes and the observer; every sample crosses the bridge over UDP), waits
until the world runs, then `dsim check --history DIR/history.jsonl` in the observer's
namespace, which reaches every node at all times. Then applies the scenario's cuts as
blackhole routes (a route in node A's namespace for B's address drops what A sends to B: B no
longer hears A; a symmetric cut holds both directions), records each cut and heal in
DIR/events.json (CLOCK_REALTIME, when the last route of it is in place or gone), lets the
world run --settle s (default 8) after the last heal, stops everything (the checker first,
then SIGTERM to the nodes, SIGKILL to what is left after 20 s) and runs
tools/partition_check.py on the history. Node logs, metrics and the checker's report stay in
DIR (node<k>.log, m<k>.jsonl, check.json, check.log, events.json, report.json).

Scenarios:
  two_two              {1,2}|{3,4} for 10 s (a tie: the side with node 1 keeps the world)
  three_one            {1,2,3}|{4} for 10 s
  one_one_two          {1}|{2}|{3,4} for 10 s (no majority anywhere: nobody adopts)
  one_way              3 -> 1 dropped for 10 s (node 3 hears node 1, node 1 does not hear 3)
  flapping             {1,2}|{3,4} cut and healed every 2 s for 20 s
  during_migration     objects piled on node 1 (--own) and balancing from step 50; the cut
                       {1,2}|{3,4} follows within ~50 ms a node's log line "offers N objects
                       ... to node M" (one across the cut if one comes within 40 s); 10 s
  heal_after_adoption  {1,2,3}|{4}, healed 3 s after nodes 1..3 publish every object node 4
                       owned at the cut (seen in the history)

Prints a JSON object (with --json only that, on stdout; without, a summary on stderr as
well): the scenario, the events, partition_check.py's report, dsim check's report, per node
its exit status and the count of its log lines naming offers, adoptions (orphans among them),
yields, ends of a yield (joins anew, goes on) and peers back after they were declared dead.
Exit status: partition_check.py's (0 all properties hold, 1 one fails), 1 as well when a node
exited before it was stopped or the world did not start; 2 on bad arguments; 77 when the test
cannot run here (not root, no `ip netns`): ctest's SKIP_RETURN_CODE.
"""
import argparse
import json
import os
import re
import shutil
import signal
import subprocess
import sys
import time

REPO = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
SKIP = 77
NODES = (1, 2, 3, 4)
OBSERVER = 100  # the observer's host number in the subnet
SCENARIOS = ("two_two", "three_one", "one_one_two", "one_way", "flapping", "during_migration",
             "heal_after_adoption")
CUT_S = 10.0
OFFER_RE = re.compile(r"sim_node (\d+): offers (\d+) objects .* to node (\d+)")


class Stop(Exception):
    """SIGINT or SIGTERM: clean up and go."""


class SetupError(Exception):
    pass


def log(msg):
    print(f"partition_test: {msg}", file=sys.stderr, flush=True)


def run(argv, check=True):
    r = subprocess.run(argv, capture_output=True, text=True)
    if check and r.returncode != 0:
        raise SetupError(f"{' '.join(argv)} failed ({r.returncode}): {r.stderr.strip()}")
    return r


def scene_object_count(path):
    """The objects of a scene file: its "- id:" entries (the scene format's object list)."""
    with open(path, encoding="utf-8") as f:
        return sum(1 for line in f if re.match(r"^\s*-\s*id:\s*\d+", line))


def netns_mounted():
    try:
        with open("/proc/self/mountinfo") as f:
            text = f.read()
    except OSError:
        return False
    return " /run/netns " in text or " /var/run/netns " in text


class Network:
    """The bridge namespace, one namespace per host, veths and addresses; blackhole routes."""

    def __init__(self, tag):
        self.tag = tag
        self.subnet = f"10.78.{tag % 250 + 1}"
        self.bridge_ns = f"dsp{tag}br"
        self.ns = {k: f"dsp{tag}n{k}" for k in NODES}
        self.ns[OBSERVER] = f"dsp{tag}obs"
        self.created = []
        self.routes = set()  # (from host, to host) blackholed
        self.was_mounted = netns_mounted()

    def addr(self, host):
        return f"{self.subnet}.{host}"

    def create(self):
        run(["ip", "netns", "add", self.bridge_ns])
        self.created.append(self.bridge_ns)
        b = ["ip", "-n", self.bridge_ns]
        run(b + ["link", "add", "br0", "type", "bridge"])
        run(b + ["link", "set", "br0", "up"])
        for host, ns in self.ns.items():
            run(["ip", "netns", "add", ns])
            self.created.append(ns)
            port = f"p{host}"
            run(["ip", "-n", ns, "link", "add", "eth0", "type", "veth", "peer", "name", port,
                 "netns", self.bridge_ns])
            run(b + ["link", "set", port, "master", "br0"])
            run(b + ["link", "set", port, "up"])
            run(["ip", "-n", ns, "addr", "add", f"{self.addr(host)}/24", "dev", "eth0"])
            run(["ip", "-n", ns, "link", "set", "eth0", "up"])
            run(["ip", "-n", ns, "link", "set", "lo", "up"])

    def exec_in(self, host, argv):
        return ["ip", "netns", "exec", self.ns[host]] + argv

    def drop(self, a, b):
        """What a sends to b is dropped: b no longer hears a."""
        if (a, b) in self.routes:
            return
        run(["ip", "-n", self.ns[a], "route", "add", "blackhole", f"{self.addr(b)}/32"])
        self.routes.add((a, b))

    def heal(self):
        for a, b in sorted(self.routes):
            run(["ip", "-n", self.ns[a], "route", "del", "blackhole", f"{self.addr(b)}/32"])
        self.routes.clear()

    def destroy(self):
        for ns in reversed(self.created):
            subprocess.run(["ip", "netns", "del", ns], capture_output=True)
        self.created = []
        # Leave the mount table as it was: ip netns add mounts /run/netns the first time.
        if not self.was_mounted and netns_mounted():
            try:
                if not os.listdir("/run/netns"):
                    subprocess.run(["umount", "/run/netns"], capture_output=True)
            except OSError:
                pass


class HistoryTail:
    """Reads the checker's history as it grows: the claims of the states, by object."""

    def __init__(self, path):
        self.path = path
        self.offset = 0
        self.partial = ""
        self.states = []  # (src_t, object, owner, epoch)

    def poll(self):
        try:
            with open(self.path, encoding="utf-8") as f:
                f.seek(self.offset)
                chunk = f.read()
                self.offset = f.tell()
        except OSError:
            return
        text = self.partial + chunk
        lines = text.split("\n")
        self.partial = lines.pop()
        for line in lines:
            if '"k":"state"' not in line:
                continue
            try:
                j = json.loads(line)
            except ValueError:
                continue
            self.states.append((j["src_t"], j["object"], j["owner"], j["epoch"]))

    def owners_at(self, t):
        """Object -> owner of its newest claim among the states written before t."""
        best = {}
        for src_t, obj, owner, epoch in self.states:
            if src_t <= t:
                key = (epoch, -owner)
                if obj not in best or key > best[obj][0]:
                    best[obj] = (key, owner)
        return {obj: v[1] for obj, v in best.items()}


class LogTail:
    """New lines of the nodes' stderr files."""

    def __init__(self, paths):
        self.offsets = {p: 0 for p in paths}
        self.partial = {p: "" for p in paths}

    def poll(self):
        out = []
        for p in self.offsets:
            try:
                with open(p, encoding="utf-8", errors="replace") as f:
                    f.seek(self.offsets[p])
                    chunk = f.read()
                    self.offsets[p] = f.tell()
            except OSError:
                continue
            lines = (self.partial[p] + chunk).split("\n")
            self.partial[p] = lines.pop()
            out.extend(lines)
        return out


class Test:
    def __init__(self, args):
        self.args = args
        self.work = os.path.abspath(args.work)
        self.net = Network(os.getpid() % 100000)
        self.nodes = {}  # node id -> Popen
        self.observer = None
        self.events = []
        self.exited_early = {}
        self.notes = {}
        self.objects = scene_object_count(args.scene)

    # --- processes ---
    def node_argv(self, k):
        a = self.args
        peers = ",".join(self.net.addr(h) for h in list(NODES) + [OBSERVER] if h != k)
        argv = [os.path.join(a.bin, "sim_node"), "--node-id", str(k), "--nodes", str(len(NODES)),
                "--scene", a.scene, "--domain", str(a.domain), "--qos", a.qos, "--peers", peers,
                "--rate", str(a.rate), "--balance", "on", "--startup-timeout", "30",
                "--mode", a.mode, "--metrics", os.path.join(self.work, f"m{k}.jsonl")]
        if a.scenario == "during_migration":
            # Objects piled on node 1 so that it offloads from step 50 on.
            own = {1: "1-13", 2: "14-17", 3: "18-21", 4: "22-25"}[k]
            lo, hi = (int(x) for x in own.split("-"))
            argv += ["--own", ",".join(str(i) for i in range(lo, hi + 1)),
                     "--balance-start", "50"]
        return argv

    def start_nodes(self):
        for k in NODES:
            err = open(os.path.join(self.work, f"node{k}.log"), "w")
            out = open(os.path.join(self.work, f"node{k}.out"), "w")
            self.nodes[k] = subprocess.Popen(self.net.exec_in(k, self.node_argv(k)), stdout=out,
                                             stderr=err, stdin=subprocess.DEVNULL,
                                             start_new_session=True)
            err.close()
            out.close()

    def metrics_lines(self, k):
        try:
            with open(os.path.join(self.work, f"m{k}.jsonl"), "rb") as f:
                return f.read().count(b"\n")
        except OSError:
            return 0

    def check_nodes_alive(self):
        for k, p in self.nodes.items():
            if k not in self.exited_early and p.poll() is not None:
                self.exited_early[k] = p.returncode
                log(f"node {k} exited ({p.returncode}) before it was stopped; "
                    f"see {self.work}/node{k}.log")

    def wait_world_runs(self, timeout_s=60):
        deadline = time.time() + timeout_s
        while time.time() < deadline:
            self.check_nodes_alive()
            if self.exited_early:
                raise SetupError(f"nodes {sorted(self.exited_early)} exited during start-up")
            if all(self.metrics_lines(k) >= 100 for k in NODES):
                return
            time.sleep(0.2)
        raise SetupError(f"the world did not run within {timeout_s} s: metrics lines "
                         f"{[self.metrics_lines(k) for k in NODES]}; see {self.work}/node*.log")

    def start_observer(self):
        a = self.args
        peers = ",".join(self.net.addr(k) for k in NODES)
        argv = [os.path.join(a.bin, "dsim"), "check", "--scene", a.scene, "--domain",
                str(a.domain), "--qos", a.qos, "--peers", peers, "--json", "--history",
                os.path.join(self.work, "history.jsonl")]
        out = open(os.path.join(self.work, "check.json"), "w")
        err = open(os.path.join(self.work, "check.log"), "w")
        self.observer = subprocess.Popen(self.net.exec_in(OBSERVER, argv), stdout=out,
                                         stderr=err, stdin=subprocess.DEVNULL,
                                         start_new_session=True)
        out.close()
        err.close()
        # Running once it has seen a state of every object.
        tail = HistoryTail(os.path.join(self.work, "history.jsonl"))
        deadline = time.time() + 30
        while time.time() < deadline:
            if self.observer.poll() is not None:
                raise SetupError(f"dsim check exited ({self.observer.returncode}); see "
                                 f"{self.work}/check.log")
            tail.poll()
            if len({s[1] for s in tail.states}) >= self.objects:
                return
            time.sleep(0.2)
        raise SetupError(f"dsim check saw {len({s[1] for s in tail.states})} of {self.objects} "
                         "objects within 30 s")

    def stop_all(self):
        if self.observer and self.observer.poll() is None:
            self.observer.send_signal(signal.SIGINT)
            try:
                self.observer.wait(15)
            except subprocess.TimeoutExpired:
                self.observer.kill()
                self.observer.wait()
        self.check_nodes_alive()
        for p in self.nodes.values():
            if p.poll() is None:
                p.send_signal(signal.SIGTERM)
        deadline = time.time() + 20
        for p in self.nodes.values():
            try:
                p.wait(max(0.1, deadline - time.time()))
            except subprocess.TimeoutExpired:
                p.kill()
                p.wait()

    def kill_all(self):
        for p in list(self.nodes.values()) + ([self.observer] if self.observer else []):
            if p.poll() is None:
                try:
                    os.killpg(p.pid, signal.SIGKILL)
                except OSError:
                    pass
                p.wait()

    # --- the scenario ---
    def cut(self, groups=None, one_way=None, note=None):
        t_start = time.time()
        if groups:
            for gi, g in enumerate(groups):
                for a in g:
                    for hi, h in enumerate(groups):
                        if hi != gi:
                            for b in h:
                                self.net.drop(a, b)
        if one_way:
            self.net.drop(one_way[0], one_way[1])
        e = {"t": time.time(), "what": "cut", "t_start": t_start}
        if groups:
            e["groups"] = [sorted(g) for g in groups]
        if one_way:
            e["one_way"] = list(one_way)
        if note:
            e["note"] = note
        self.events.append(e)
        self.save_events()
        log(f"cut {e.get('groups') or e.get('one_way')}")

    def heal(self):
        t_start = time.time()
        self.net.heal()
        self.events.append({"t": time.time(), "what": "heal", "t_start": t_start})
        self.save_events()
        log("healed")

    def save_events(self):
        with open(os.path.join(self.work, "events.json"), "w") as f:
            json.dump(self.events, f, indent=1)

    def sleep(self, seconds):
        deadline = time.time() + seconds
        while time.time() < deadline:
            self.check_nodes_alive()
            time.sleep(min(0.1, max(0.0, deadline - time.time())))

    def scenario(self):
        s = self.args.scenario
        if s == "two_two":
            self.cut(groups=[[1, 2], [3, 4]])
            self.sleep(CUT_S)
            self.heal()
        elif s == "three_one":
            self.cut(groups=[[1, 2, 3], [4]])
            self.sleep(CUT_S)
            self.heal()
        elif s == "one_one_two":
            self.cut(groups=[[1], [2], [3, 4]])
            self.sleep(CUT_S)
            self.heal()
        elif s == "one_way":
            self.cut(one_way=[3, 1])
            self.sleep(CUT_S)
            self.heal()
        elif s == "flapping":
            start = time.time()
            while time.time() - start < 20.0 - 1e-3:
                self.cut(groups=[[1, 2], [3, 4]])
                self.sleep(2.0)
                self.heal()
                if time.time() - start < 18.0:
                    self.sleep(2.0)
                else:
                    break
        elif s == "during_migration":
            self.cut_at_offer()
            self.sleep(CUT_S)
            self.heal()
        elif s == "heal_after_adoption":
            self.cut(groups=[[1, 2, 3], [4]])
            self.wait_adoption(from_node=4, by={1, 2, 3})
            self.sleep(3.0)
            self.heal()

    def cut_at_offer(self):
        side = {1: 0, 2: 0, 3: 1, 4: 1}
        tail = LogTail([os.path.join(self.work, f"node{k}.log") for k in NODES])
        tail.poll()  # offers made before the watch began are too old
        deadline = time.time() + 40
        any_offer = None
        while True:
            self.check_nodes_alive()
            for line in tail.poll():
                m = OFFER_RE.search(line)
                if not m:
                    continue
                src, dst = int(m.group(1)), int(m.group(3))
                if side.get(src) != side.get(dst):
                    self.cut(groups=[[1, 2], [3, 4]], note=f"after: {line.strip()}")
                    self.notes["offer_across_cut"] = True
                    return
                any_offer = any_offer or line.strip()
            if time.time() > deadline:
                if any_offer is None:
                    raise SetupError("no node offered objects within 40 s (balancing did not "
                                     "migrate anything); see node*.log")
                self.cut(groups=[[1, 2], [3, 4]], note=f"no offer across the cut; last: "
                         f"{any_offer}")
                self.notes["offer_across_cut"] = False
                return
            time.sleep(0.005)

    def wait_adoption(self, from_node, by, timeout_s=20):
        tail = HistoryTail(os.path.join(self.work, "history.jsonl"))
        cut_t = self.events[-1]["t"]
        deadline = time.time() + timeout_s
        while time.time() < deadline:
            self.check_nodes_alive()
            tail.poll()
            before = tail.owners_at(cut_t)
            theirs = {o for o, owner in before.items() if owner == from_node}
            adopted = {obj for src_t, obj, owner, _ in tail.states
                       if src_t > cut_t and owner in by and obj in theirs}
            if theirs and adopted >= theirs:
                self.notes["adopted_after_s"] = round(time.time() - cut_t, 3)
                log(f"node {from_node}'s {len(theirs)} objects adopted after "
                    f"{self.notes['adopted_after_s']} s")
                return
            time.sleep(0.05)
        self.notes["adopted_after_s"] = None
        log(f"node {from_node}'s objects were not all adopted within {timeout_s} s; healing")

    # --- the whole run ---
    def log_counts(self, k):
        """Lines of node k's log, by what they say (the wording of sim_node's messages)."""
        patterns = {
            "offers": " offers ",
            "adopted": "adopted object",
            "orphans": "adopted as an orphan",
            "yields": "yields",
            "joins_anew": "joins anew",
            "goes_on": "it goes on",
            "rejoins": "rejoin",
            "back_after_dead": "publishing again after it was declared dead",
            "errors": "[error]",
        }
        counts = {name: 0 for name in patterns}
        try:
            with open(os.path.join(self.work, f"node{k}.log"), errors="replace") as f:
                for line in f:
                    for name, text in patterns.items():
                        counts[name] += text in line
        except OSError:
            pass
        return counts

    def report(self, check_rc, check_report, check_err):
        dsim_check = None
        try:
            with open(os.path.join(self.work, "check.json")) as f:
                lines = [ln for ln in f.read().splitlines() if ln.strip()]
                dsim_check = json.loads(lines[-1]) if lines else None
        except (OSError, ValueError):
            pass
        if dsim_check:
            dsim_check = {k: dsim_check.get(k) for k in (
                "duration_s", "nodes_seen", "states_checked", "objects_lost",
                "objects_duplicated", "duplicated_ids", "lost_ids", "adoption_s",
                "claim_conflicts", "history")}
        nodes = {}
        for k, p in self.nodes.items():
            nodes[str(k)] = {"exit": p.returncode, "exited_early": k in self.exited_early,
                             "log": self.log_counts(k)}
        ok = check_rc == 0 and not self.exited_early
        return {
            "scenario": self.args.scenario,
            "ok": ok,
            "failed": (check_report or {}).get("failed", []) +
                      (["nodes_exited_early"] if self.exited_early else []),
            "work": self.work,
            "events": self.events,
            "notes": self.notes,
            "check": check_report,
            "check_error": check_err or None,
            "dsim_check": dsim_check,
            "nodes": nodes,
        }

    def main(self):
        os.makedirs(self.work, exist_ok=True)
        for name in os.listdir(self.work):
            if re.match(r"^(m\d+\.jsonl|node\d+\.(log|out)|check\.(json|log)|history\.jsonl|"
                        r"events\.json|report\.json)$", name):
                os.unlink(os.path.join(self.work, name))
        self.net.create()
        log(f"network {self.net.subnet}.0/24, namespaces {self.net.bridge_ns} "
            f"{' '.join(self.net.ns.values())}; work {self.work}")
        self.start_nodes()
        self.wait_world_runs()
        self.start_observer()
        self.sleep(3.0)  # a baseline before the first cut
        self.scenario()
        self.sleep(self.args.settle)
        self.stop_all()
        r = subprocess.run([sys.executable, os.path.join(REPO, "tools", "partition_check.py"),
                            os.path.join(self.work, "history.jsonl"), "--events",
                            os.path.join(self.work, "events.json"), "--objects",
                            str(self.objects)],
                           capture_output=True, text=True)
        check_report = None
        try:
            check_report = json.loads(r.stdout) if r.stdout.strip() else None
        except ValueError:
            pass
        rep = self.report(r.returncode, check_report, r.stderr.strip())
        with open(os.path.join(self.work, "report.json"), "w") as f:
            json.dump(rep, f, indent=1)
        if r.returncode == 2:
            log(f"partition_check.py refused the history: {r.stderr.strip()}")
            return 1
        return 0 if rep["ok"] else 1


def summary(rep):
    c = rep.get("check") or {}
    p = c.get("properties", {})
    two = p.get("two_owners", {})
    lost = p.get("lost_after_heal", {})
    adopt = p.get("adoption_s", {})
    back = p.get("back_after_heal_s", {})
    minority = p.get("minority_writes", {})
    unpub = p.get("unpublished_s", {})
    return (f"{rep['scenario']}: {'PASS' if rep['ok'] else 'FAIL ' + ','.join(rep['failed'])}; "
            f"two_owners {two.get('count')} objects ({two.get('states')} states), "
            f"minority_writes {minority.get('count')}, lost_after_heal {lost.get('count')}, "
            f"adoption p50 {adopt.get('p50')} max {adopt.get('max')} s "
            f"(late {adopt.get('late_count')}), back_after_heal max {back.get('max')} s "
            f"(failed {back.get('failed_nodes')}), unpublished max {unpub.get('max')} s")


def main(argv):
    ap = argparse.ArgumentParser(description="Network partition test of 4 sim_nodes.")
    ap.add_argument("--bin", required=True, help="the binaries' folder (build/bin)")
    ap.add_argument("--scenario", required=True, choices=SCENARIOS)
    ap.add_argument("--work", required=True, help="folder for logs, history and report")
    ap.add_argument("--json", action="store_true", help="print only the JSON report on stdout")
    ap.add_argument("--scene", default=os.path.join(REPO, "scenes", "bench_25.yaml"))
    ap.add_argument("--qos", help="Fast DDS profiles (default: BIN/../share/dsim_qos_udp.xml)")
    ap.add_argument("--domain", type=int, default=100 + os.getpid() % 100)
    ap.add_argument("--rate", type=float, default=100.0, help="steps per second (default 100)")
    ap.add_argument("--mode", choices=("async", "sync"), default="async",
                    help="the nodes' --mode: bounded asynchrony (default) or lock-step")
    ap.add_argument("--settle", type=float, default=8.0,
                    help="seconds the world runs after the last heal (default 8)")
    try:
        args = ap.parse_args(argv)
    except SystemExit as e:
        return 0 if e.code == 0 else 2
    args.bin = os.path.abspath(args.bin)
    args.qos = os.path.abspath(args.qos or os.path.join(args.bin, "..", "share",
                                                        "dsim_qos_udp.xml"))
    args.scene = os.path.abspath(args.scene)
    for path, what in ((os.path.join(args.bin, "sim_node"), "sim_node"),
                       (os.path.join(args.bin, "dsim"), "dsim"), (args.qos, "the QoS file"),
                       (args.scene, "the scene")):
        if not os.path.exists(path):
            print(f"partition_test: {what} not found at {path}", file=sys.stderr)
            return 2
    if not 0 <= args.domain <= 232:
        print(f"partition_test: --domain must be 0..232, got {args.domain}", file=sys.stderr)
        return 2
    if os.geteuid() != 0:
        print("partition_test: skipped: needs root for network namespaces (ip netns)",
              file=sys.stderr)
        return SKIP
    if shutil.which("ip") is None:
        print("partition_test: skipped: the ip command (iproute2) is not installed",
              file=sys.stderr)
        return SKIP
    probe = f"dsp{os.getpid() % 100000}probe"
    was_mounted = netns_mounted()
    # What the test does, tried once: a namespace, entered (`ip -n` mounts in it, which some
    # containers refuse), with a bridge and its loopback up.
    r = subprocess.run(["ip", "netns", "add", probe], capture_output=True, text=True)
    if r.returncode == 0:
        for step in (["ip", "-n", probe, "link", "set", "lo", "up"],
                     ["ip", "-n", probe, "link", "add", "br0", "type", "bridge"]):
            r = subprocess.run(step, capture_output=True, text=True)
            if r.returncode != 0:
                break
        subprocess.run(["ip", "netns", "del", probe], capture_output=True)
    if r.returncode != 0:
        print(f"partition_test: skipped: cannot create and enter network namespaces with a "
              f"bridge here ({r.stderr.strip()})", file=sys.stderr)
        if not was_mounted and netns_mounted():
            subprocess.run(["umount", "/run/netns"], capture_output=True)
        return SKIP
    if not was_mounted and netns_mounted():
        subprocess.run(["umount", "/run/netns"], capture_output=True)

    def on_signal(signum, frame):
        raise Stop()

    signal.signal(signal.SIGINT, on_signal)
    signal.signal(signal.SIGTERM, on_signal)
    test = Test(args)
    rc, error = 1, None
    try:
        rc = test.main()
    except SetupError as e:
        error = str(e)
        log(error)
    except Stop:
        error = "stopped by a signal"
        log(f"{error}; cleaning up")
    finally:
        signal.signal(signal.SIGINT, signal.SIG_IGN)
        signal.signal(signal.SIGTERM, signal.SIG_IGN)
        test.kill_all()
        test.net.destroy()
    path = os.path.join(test.work, "report.json")
    if error is None and os.path.exists(path):
        with open(path) as f:
            rep = json.load(f)
        print(json.dumps(rep))
        if not args.json:
            log(summary(rep))
    else:
        print(json.dumps({"scenario": args.scenario, "ok": False, "error": error,
                          "work": test.work, "events": test.events,
                          "nodes_exited_early": test.exited_early}))
    return rc


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
