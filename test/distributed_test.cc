// Scripted multi-process tests of the distributed simulation: real sim_node processes on
// loopback, each test on its own DDS domain, every process reaped.
#include <gtest/gtest.h>
#include <signal.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <thread>

#include "record/record_store.h"
#include "test/support/process_util.h"
#include "test/support/recorded_payloads.h"
#include "test/support/sim_node_args.h"

namespace dsim::test {
namespace {

using nlohmann::json;

const std::string kBench = Source("scenes/bench_25.yaml");

std::vector<std::string> NodeArgs(int id, int nodes, const std::string& metrics, int64_t steps,
                                  const std::vector<std::string>& extra = {}) {
  return SimNodeArgs{id, nodes, kBench, std::to_string(Domain()), metrics, steps, extra}.Argv();
}

struct Metrics {
  std::vector<json> records;  // per iteration
  json summary;
};

Metrics ReadMetrics(const std::string& path) {
  Metrics m;
  for (const auto& line : ReadLines(path)) {
    json j = json::parse(line);
    if (j.value("summary", false)) {
      m.summary = j;
    } else {
      m.records.push_back(j);
    }
  }
  return m;
}

// The ModalState messages that the recording at `path` holds so far: what its recorder has
// committed (it commits every 0.5 s while it runs); -1 while the file is not a recording yet.
int64_t RecordedStates(const std::string& path) {
  try {
    for (const TopicSummary& t : RecordReader(path).Summarize().topics) {
      if (t.name == "ModalState") return t.messages;
    }
    return 0;
  } catch (const RecordError&) {
    return -1;
  }
}

// Waits until the `dsim record` writing `path` has its readers: it adds each topic to the file
// just before it opens that topic's reader, so once all `topics` are listed it is subscribed.
bool WaitUntilRecording(const std::string& path, size_t topics) {
  return WaitUntil(
      [&] {
        try {
          return RecordReader(path).Topics().size() >= topics;
        } catch (const RecordError&) {
          return false;  // not created yet
        }
      },
      30);
}

// Waits until the recording at `path` has every state that is coming to it, its writers gone:
// no new state committed for longer than the recorder's commit period (0.5 s). What reached
// the recorder after its last commit it stores as it stops.
bool WaitUntilRecordingSettles(const std::string& path) {
  using Clock = std::chrono::steady_clock;
  int64_t last = -2;
  auto changed = Clock::now();
  return WaitUntil(
      [&] {
        const int64_t n = RecordedStates(path);
        if (n != last) {
          last = n;
          changed = Clock::now();
        }
        return n > 0 && Clock::now() - changed > std::chrono::milliseconds(600);
      },
      30, 0.05);
}

// step -> object id -> number of nodes that integrated it at that step.
std::map<int64_t, std::map<int, int>> Owners(const std::vector<Metrics>& nodes) {
  std::map<int64_t, std::map<int, int>> owners;
  for (const auto& m : nodes) {
    for (const auto& r : m.records) {
      for (int id : r["owned_ids"]) ++owners[r["step"].get<int64_t>()][id];
    }
  }
  return owners;
}

// Final positions of the reference run (dsim run) after `steps` steps.
std::map<int, std::vector<double>> Reference(const std::string& dir, int steps, double* max_speed) {
  const auto r = RunProcess({Bin("dsim"), "run", "--scene", kBench, "--steps",
                             std::to_string(steps), "--out", dir + "/ref.jsonl", "--json"});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  const auto lines = ReadLines(dir + "/ref.jsonl");
  std::map<int, std::vector<double>> out;
  *max_speed = 0;
  for (const auto& line : lines) {
    const json j = json::parse(line);
    for (const auto& o : j["objects"]) {
      const auto v = o["velocity"].get<std::vector<double>>();
      *max_speed = std::max(*max_speed, std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]));
      if (j["step"] == steps) out[o["id"]] = o["position"].get<std::vector<double>>();
    }
  }
  return out;
}

double MaxDeviation(const std::vector<Metrics>& nodes,
                    const std::map<int, std::vector<double>>& ref) {
  double worst = 0;
  int count = 0;
  for (const auto& m : nodes) {
    for (const auto& s : m.summary["final_states"]) {
      const auto p = s["position"].get<std::vector<double>>();
      const auto& q = ref.at(s["id"].get<int>());
      worst = std::max(worst, std::hypot(p[0] - q[0], p[1] - q[1], p[2] - q[2]));
      ++count;
    }
  }
  EXPECT_EQ(count, 25);
  return worst;
}

TEST(Distributed, ThreeNodesOwnEveryObjectExactlyOnceAndSeeAllStates) {
  const std::string dir = TempDir("three");
  std::vector<std::unique_ptr<Child>> nodes;
  for (int k = 1; k <= 3; ++k)
    nodes.push_back(std::make_unique<Child>(NodeArgs(k, 3, dir + "/m" + std::to_string(k), 200)));
  WaitAll(nodes, 120);
  std::vector<Metrics> m;
  for (int k = 1; k <= 3; ++k) m.push_back(ReadMetrics(dir + "/m" + std::to_string(k)));
  const auto owners = Owners(m);
  ASSERT_EQ(owners.size(), 200u);
  for (const auto& [step, ids] : owners) {
    ASSERT_EQ(ids.size(), 25u) << "step " << step;
    for (const auto& [id, n] : ids) ASSERT_EQ(n, 1) << "object " << id << " at step " << step;
  }
  for (const auto& node : m) {
    const int owned = static_cast<int>(node.records.back()["owned_ids"].size());
    EXPECT_EQ(node.summary["remote_states_held"].get<int>(), 25 - owned);  // every state reached it
    EXPECT_TRUE(node.summary["rejected"].empty()) << node.summary.dump();
    EXPECT_GT(node.summary["bytes_sent"].get<int64_t>(), 0);
  }
}

// Lock-step reproduces the single-process trajectory to the precision of the wire: remote
// positions travel as float32 (rounding <= 3e-8 m at |x| <= 0.5 m), modal rates not at all,
// and contact and constraint forces depend only on shared quantities. After 50 steps the
// rounding of 50 exchanges has not been amplified beyond a few times its size.
TEST(Distributed, SyncModeReproducesTheReferenceRun) {
  const std::string dir = TempDir("sync");
  double vmax = 0;
  const auto ref = Reference(dir, 50, &vmax);
  std::vector<std::unique_ptr<Child>> nodes;
  for (int k = 1; k <= 2; ++k) {
    nodes.push_back(std::make_unique<Child>(
        NodeArgs(k, 2, dir + "/m" + std::to_string(k), 50, {"--mode", "sync"})));
  }
  WaitAll(nodes, 120);
  const std::vector<Metrics> m = {ReadMetrics(dir + "/m1"), ReadMetrics(dir + "/m2")};
  EXPECT_LT(MaxDeviation(m, ref), 1e-6);
  for (const auto& node : m) EXPECT_EQ(node.summary["sync_timeouts"], 0);
}

// Bounded asynchrony delays what a node knows of its peers by at most B steps, and for a
// cross-node pair each side sees the other up to B steps late: the two trajectories of a
// contact are then out of step by up to 2 B dt, and positions differ from the reference by at
// most what an object travels in that time (v_max 2 B dt, v_max from the reference run).
TEST(Distributed, AsyncModeStaysWithinTheAsynchronyBoundOfTheReference) {
  const std::string dir = TempDir("async");
  double vmax = 0;
  const auto ref = Reference(dir, 500, &vmax);
  std::vector<std::unique_ptr<Child>> nodes;
  for (int k = 1; k <= 3; ++k) {
    nodes.push_back(std::make_unique<Child>(
        NodeArgs(k, 3, dir + "/m" + std::to_string(k), 500, {"--async-bound", "2"})));
  }
  WaitAll(nodes, 180);
  std::vector<Metrics> m;
  for (int k = 1; k <= 3; ++k) m.push_back(ReadMetrics(dir + "/m" + std::to_string(k)));
  const double bound = vmax * 2 * 2 * 0.002;
  EXPECT_LT(MaxDeviation(m, ref), bound) << "v_max " << vmax;
  // No node ever ran more than B steps ahead of the slowest: the owners table is complete
  // at every step.
  for (const auto& [step, ids] : Owners(m)) EXPECT_EQ(ids.size(), 25u) << step;
  // The gate seen from outside, on the host's clock: a node completes step s only after every
  // peer has completed s - B (a record's time is read as the step's correction ends, before the
  // batch or NodeTiming that tells the peers).
  std::vector<std::map<int64_t, double>> completed_at(m.size());
  for (size_t k = 0; k < m.size(); ++k) {
    for (const auto& r : m[k].records)
      completed_at[k][r["step"].get<int64_t>()] = r["time_unix_s"].get<double>();
  }
  int64_t checked = 0, early = 0;
  std::string first_early;
  for (size_t a = 0; a < m.size(); ++a) {
    for (const auto& [s, t] : completed_at[a]) {
      for (size_t b = 0; b < m.size(); ++b) {
        const auto peer = completed_at[b].find(s - 2);
        if (b == a || peer == completed_at[b].end()) continue;
        ++checked;
        if (peer->second < t) continue;
        if (early++ == 0)
          first_early = "node " + std::to_string(a + 1) + " completed step " + std::to_string(s) +
                        " before node " + std::to_string(b + 1) + " completed " +
                        std::to_string(s - 2);
      }
    }
  }
  EXPECT_GT(checked, 2 * 3 * 400);
  EXPECT_EQ(early, 0) << first_early;
}

TEST(Distributed, SigtermedNodeHandsItsObjectsOverWithNoneLost) {
  const std::string dir = TempDir("term");
  std::vector<std::unique_ptr<Child>> nodes;
  for (int k = 1; k <= 2; ++k) {
    nodes.push_back(std::make_unique<Child>(
        NodeArgs(k, 3, dir + "/m" + std::to_string(k), 600, {"--rate", "200"})));
  }
  auto leaver = std::make_unique<Child>(NodeArgs(3, 3, dir + "/m3", -1, {"--rate", "200"}));
  WaitForLines(dir + "/m3", 150, 60);
  leaver->Signal(SIGTERM);
  const ProcessResult r3 = leaver->Wait(30);
  EXPECT_EQ(r3.exit_code, 0) << r3.err;
  WaitAll(nodes, 120);
  const Metrics m3 = ReadMetrics(dir + "/m3");
  const std::vector<Metrics> m = {ReadMetrics(dir + "/m1"), ReadMetrics(dir + "/m2"), m3};
  EXPECT_EQ(m3.summary["handed_over"].get<int>(), 8);
  EXPECT_EQ(m[0].summary["taken_over"].get<int>() + m[1].summary["taken_over"].get<int>(), 8);
  // Never doubled; after the hand-over every object is owned again, until the end.
  const int64_t last3 = m3.records.back()["step"];
  for (const auto& [step, ids] : Owners(m)) {
    for (const auto& [id, n] : ids)
      EXPECT_EQ(n, 1) << "object " << id << " doubled at step " << step;
    if (step <= last3 || step > last3 + 10) {
      EXPECT_EQ(ids.size(), 25u) << "step " << step;
    }
  }
}

// Over UDP: with Fast DDS 2.9's shared-memory transport, a participant killed in the middle of
// a send can leave its peers blocked in the transport for seconds (measured: about one run in
// ten stalls a survivor 2-4 s, long enough for the other survivor to declare it dead too).
TEST(Distributed, KilledNodesObjectsAreAdoptedWithinTwoLeases) {
  const std::string dir = TempDir("kill");
  const std::vector<std::string> udp = {"--rate", "200", "--qos",
                                        std::string(DSIM_BINARY_DIR) + "/share/dsim_qos_udp.xml"};
  std::vector<std::unique_ptr<Child>> nodes;
  for (int k = 1; k <= 2; ++k) {
    nodes.push_back(
        std::make_unique<Child>(NodeArgs(k, 3, dir + "/m" + std::to_string(k), 900, udp)));
  }
  auto victim = std::make_unique<Child>(NodeArgs(3, 3, dir + "/m3", -1, udp));
  WaitForLines(dir + "/m3", 150, 60);
  const double killed_at =
      std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
  victim->Signal(SIGKILL);
  victim->Wait(10);
  WaitAll(nodes, 120);
  const Metrics m3 = ReadMetrics(dir + "/m3");
  std::set<int> victims;
  for (int id : m3.records.back()["owned_ids"]) victims.insert(id);
  ASSERT_GE(victims.size(), 7u);  // its last record may be cut short by the kill
  const std::vector<Metrics> m = {ReadMetrics(dir + "/m1"), ReadMetrics(dir + "/m2")};
  EXPECT_EQ(m[0].summary["adopted"].get<int>() + m[1].summary["adopted"].get<int>(), 8);
  for (const auto& node : m) EXPECT_TRUE(node.summary["rejected"].empty()) << node.summary.dump();
  // The first record at which the survivors own all 25 again, in wall-clock time.
  double recovered_at = 0;
  std::map<double, std::set<int>> by_time;
  for (const auto& node : m) {
    for (const auto& r : node.records) {
      double t = r["time_unix_s"];
      if (t < killed_at) continue;
      std::set<int> owned;
      for (int id : r["owned_ids"]) owned.insert(id);
      for (const auto& other : m) {
        if (&other == &node) continue;
        for (const auto& r2 : other.records) {
          if (r2["step"] == r["step"])
            for (int id : r2["owned_ids"]) owned.insert(id);
        }
      }
      if (owned.size() == 25u && (recovered_at == 0 || t < recovered_at)) recovered_at = t;
    }
  }
  ASSERT_GT(recovered_at, 0) << "the victim's objects were never adopted";
  EXPECT_LT(recovered_at - killed_at, 2.0);  // lease 1 s
  for (const auto& [step, ids] : Owners(m)) {
    for (const auto& [id, n] : ids)
      EXPECT_EQ(n, 1) << "object " << id << " doubled at step " << step;
  }
}

// Crashes one after another: the world shrinks with each death its quorum declares, down to
// two nodes. The crash of the lower of those two leaves the higher one yielded (it cannot tell
// a crash from a cut) with its objects kept; a node started again makes a quorum of three
// with it, the survivor goes on with its objects, adopts the dead node's, and the world holds
// all 25 objects again with one owner each.
TEST(Distributed, ARunOfCrashesLeavesAYieldedSurvivorThatANewNodeBringsBack) {
  const std::string dir = TempDir("crash_run");
  const std::vector<std::string> udp = {"--rate", "100", "--qos",
                                        std::string(DSIM_BINARY_DIR) + "/share/dsim_qos_udp.xml"};
  std::vector<std::unique_ptr<Child>> nodes;
  for (int k = 1; k <= 3; ++k) {
    nodes.push_back(
        std::make_unique<Child>(NodeArgs(k, 3, dir + "/m" + std::to_string(k), -1, udp)));
  }
  WaitForLines(dir + "/m3", 150, 60);
  nodes[0]->Signal(SIGKILL);
  nodes[0]->Wait(10);
  ASSERT_TRUE(WaitForText(nodes[2]->err_path(), "node 1 is gone", 10));
  nodes[1]->Signal(SIGKILL);
  nodes[1]->Wait(10);
  // Members {2, 3}: node 3 sees half of them without the lowest id.
  ASSERT_TRUE(WaitForText(nodes[2]->err_path(), "no quorum; yields", 10));
  Child joiner(NodeArgs(5, 3, dir + "/m5", -1,
                        {"--own", "none", "--rate", "100", "--qos",
                         std::string(DSIM_BINARY_DIR) + "/share/dsim_qos_udp.xml"}));
  ASSERT_TRUE(WaitForText(nodes[2]->err_path(), "it goes on with its", 30));
  ASSERT_TRUE(WaitForText(nodes[2]->err_path(), "node 2 is gone", 10));
  // The survivor and the new node hold every object between them, one owner each.
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(10);
  bool whole = false;
  while (!whole && std::chrono::steady_clock::now() < deadline) {
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
    const std::vector<Metrics> m = {ReadMetrics(dir + "/m3"), ReadMetrics(dir + "/m5")};
    for (const auto& [step, ids] : Owners(m)) whole = whole || ids.size() == 25u;
  }
  EXPECT_TRUE(whole) << "the survivor and the new node never held all 25 objects";
  nodes[2]->Signal(SIGTERM);
  joiner.Signal(SIGTERM);
  EXPECT_EQ(nodes[2]->Wait(20).exit_code, 0);
  EXPECT_EQ(joiner.Wait(20).exit_code, 0);
  const std::vector<Metrics> m = {ReadMetrics(dir + "/m3"), ReadMetrics(dir + "/m5")};
  EXPECT_EQ(m[0].summary["quorum_yields"], 1);
  EXPECT_EQ(m[0].summary["yield_go_ons"], 1);
  EXPECT_EQ(m[0].summary["yield_rejoins"], 0);
  for (const auto& [step, ids] : Owners(m)) {
    for (const auto& [id, n] : ids)
      EXPECT_EQ(n, 1) << "object " << id << " doubled at step " << step;
  }
}

TEST(Distributed, FrozenNodeStaysSilentUntilAdoptedAndJoinsAgainWithoutDuplicates) {
  // Node 2 is frozen (SIGSTOP) for 2.5 s, past its 1 s lease: nodes 1 and 3 declare it dead and
  // adopt its objects under a new epoch. On waking it must publish nothing of what it owned
  // (dsim check sees no state of a superseded epoch written after the adoption) and join the
  // running world again with no objects. Over UDP, as the kill test: Fast DDS 2.9's shared
  // memory transport can keep a stopped process's peers from rediscovering it (docs/running.md).
  const std::string dir = TempDir("freeze");
  const std::vector<std::string> udp = {"--rate", "250", "--qos",
                                        std::string(DSIM_BINARY_DIR) + "/share/dsim_qos_udp.xml"};
  const std::string domain = std::to_string(Domain());
  Child check({Bin("dsim"), "check", "--scene", kBench, "--domain", domain, "--duration", "9",
               "--json", "--history", dir + "/history.jsonl"});
  std::vector<std::unique_ptr<Child>> nodes;
  for (int k : {1, 3}) {
    nodes.push_back(
        std::make_unique<Child>(NodeArgs(k, 3, dir + "/m" + std::to_string(k), 2400, udp)));
  }
  auto frozen = std::make_unique<Child>(NodeArgs(2, 3, dir + "/m2", 1600, udp));
  WaitForLines(dir + "/m2", 300, 60);
  frozen->Signal(SIGSTOP);
  // The fault under test, a freeze of a set length: 2.5 s, past the 1 s lease (not a wait for
  // anything; the adoption it causes is checked below).
  std::this_thread::sleep_for(std::chrono::milliseconds(2500));
  frozen->Signal(SIGCONT);
  const ProcessResult r2 = frozen->Wait(60);
  EXPECT_EQ(r2.exit_code, 0) << r2.err;
  WaitAll(nodes, 60);
  const ProcessResult rc = check.Wait(30);
  ASSERT_EQ(rc.exit_code, 0) << rc.out << rc.err;
  const json report = json::parse(rc.out);
  EXPECT_EQ(report["objects_duplicated"], 0) << report.dump();
  EXPECT_EQ(report["objects_lost"], 0) << report.dump();
  EXPECT_EQ(report["adoption_s"]["count"], 8) << report.dump();  // node 2's share of 25
  // The history holds what the checker saw: every state, the adoptions of node 2's objects,
  // and node 2's timings under two participants (it rejoined under a new one).
  std::map<std::string, int> kinds;
  std::set<std::string> guids_of_2;
  std::set<int> adopted;
  int history_lines = 0;
  for (const auto& line : ReadLines(dir + "/history.jsonl")) {
    const json h = json::parse(line);
    ++history_lines;
    ++kinds[h["k"].get<std::string>()];
    ASSERT_GT(h["recv_t"].get<double>(), 1e9) << line;  // seconds of CLOCK_REALTIME
    ASSERT_LT(std::abs(h["recv_t"].get<double>() - h["src_t"].get<double>()), 5.0) << line;
    if (h["k"] == "timing" && h["node"] == 2) guids_of_2.insert(h["guid"].get<std::string>());
    if (h["k"] == "ownership" && h["kind"] == "adopt" && h["from"] == 2)
      adopted.insert(h["object"].get<int>());
  }
  EXPECT_EQ(report["history"]["lines"], history_lines) << report.dump();
  EXPECT_GE(kinds["state"], report["states_checked"].get<int>());
  EXPECT_GT(kinds["timing"], 100);
  EXPECT_EQ(adopted.size(), 8u);
  EXPECT_EQ(guids_of_2.size(), 2u);
  const Metrics m2 = ReadMetrics(dir + "/m2");
  EXPECT_EQ(m2.summary["freezes"], 1);
  EXPECT_EQ(m2.summary["rejoins"], 1);  // declared dead: it joined anew, with a new participant
  EXPECT_EQ(m2.summary["adopted"], 0);
  EXPECT_TRUE(m2.summary["rejected"].empty()) << m2.summary.dump();
  const std::vector<Metrics> m = {ReadMetrics(dir + "/m1"), m2, ReadMetrics(dir + "/m3")};
  EXPECT_EQ(m[0].summary["adopted"].get<int>() + m[2].summary["adopted"].get<int>(), 8);
  // Never two integrating nodes for one object at one step.
  for (const auto& [step, ids] : Owners(m)) {
    for (const auto& [id, n] : ids)
      EXPECT_EQ(n, 1) << "object " << id << " doubled at step " << step;
  }
}

// dsim status lists the running nodes from their timings: both nodes live, all 25 objects
// owned by them, each at most the asynchrony bound B = 2 steps ahead of the slower one.
TEST(Distributed, StatusListsTheLiveNodesWithinTheAsynchronyBound) {
  const std::string dir = TempDir("status");
  std::vector<std::unique_ptr<Child>> nodes;
  for (int k = 1; k <= 2; ++k) {
    nodes.push_back(std::make_unique<Child>(
        NodeArgs(k, 2, dir + "/m" + std::to_string(k), 1500, {"--rate", "200"})));
  }
  WaitForLines(dir + "/m1", 100, 60);
  const auto r = RunProcess(
      {Bin("dsim"), "status", "--json", "--duration", "1.5", "--domain", std::to_string(Domain())});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json j = json::parse(r.out);
  EXPECT_EQ(j["live_nodes"], 2) << j.dump();
  EXPECT_EQ(j["objects"], 25) << j.dump();
  ASSERT_EQ(j["nodes"].size(), 2u);
  for (const auto& n : j["nodes"]) {
    EXPECT_TRUE(n["live"].get<bool>());
    EXPECT_GE(n["step"].get<int64_t>(), 100);
    EXPECT_LE(n["lag_steps"].get<int64_t>(), 2) << j.dump();
    EXPECT_GT(n["smoothed_iter_s"].get<double>(), 0);
  }
  EXPECT_LE(j["fastest_step"].get<int64_t>() - j["slowest_step"].get<int64_t>(), 2);
  for (auto& n : nodes) n->Signal(SIGTERM);
  WaitAll(nodes, 60);
  // Nobody left: a clear failure, not an empty table.
  const auto none = RunProcess(
      {Bin("dsim"), "status", "--duration", "0.5", "--domain", std::to_string(Domain())});
  EXPECT_EQ(none.exit_code, 1);
  EXPECT_NE(none.err.find("no node heard"), std::string::npos) << none.err;
}

// dsim record stores a 2-node run; dsim replay republishes it on another domain with its
// timing, where a second recorder receives the very same samples (byte for byte) in about
// the recorded span divided by the rate.
TEST(Distributed, RecordedRunReplaysTheSameSamplesWithItsTiming) {
  const std::string dir = TempDir("record");
  const std::string d1 = std::to_string(Domain()), d2 = std::to_string(Domain() + 1);
  const std::string topics = "ObjectSpec,ModalState,NodeTiming";
  Child rec({Bin("dsim"), "record", "--out", dir + "/run.db", "--topics", topics, "--domain", d1});
  ASSERT_TRUE(WaitUntilRecording(dir + "/run.db", 3))
      << "the recorder did not subscribe within 30 s; it wrote: " << ReadFile(rec.err_path());
  std::vector<std::unique_ptr<Child>> nodes;
  for (int k = 1; k <= 2; ++k) {
    nodes.push_back(std::make_unique<Child>(
        NodeArgs(k, 2, dir + "/m" + std::to_string(k), 300, {"--rate", "100"})));
  }
  WaitAll(nodes, 60);
  ASSERT_TRUE(WaitUntilRecordingSettles(dir + "/run.db")) << "the recording still grew after 30 s";
  rec.Signal(SIGTERM);
  ASSERT_EQ(rec.Wait(30).exit_code, 0);

  const auto info = RunProcess({Bin("dsim"), "info", dir + "/run.db", "--json"});
  ASSERT_EQ(info.exit_code, 0) << info.err;
  const json j = json::parse(info.out);
  const json& states = j["topics"]["ModalState"];
  // 25 objects, each published by its owner at every one of 300 steps (reliable, and the
  // recorder keeps up to 1000 samples per object between two polls); a state written before
  // the recorder's reader matched that writer reaches it only if it is the latest (history).
  EXPECT_GE(states["messages"].get<int>(), 25 * 300 * 95 / 100) << j.dump();
  EXPECT_EQ(states["writers"], 2) << j.dump();
  EXPECT_EQ(j["topics"]["NodeTiming"]["writers"], 2) << j.dump();
  EXPECT_GE(j["topics"]["ObjectSpec"]["messages"].get<int>(), 25) << j.dump();
  const double span = states["duration_s"].get<double>();
  EXPECT_GT(span, 2.5) << j.dump();  // 300 steps at 100 Hz
  EXPECT_LT(span, 8.0) << j.dump();

  Child rec2(
      {Bin("dsim"), "record", "--out", dir + "/replayed.db", "--topics", topics, "--domain", d2});
  ASSERT_TRUE(WaitUntilRecording(dir + "/replayed.db", 3))
      << "the recorder did not subscribe within 30 s; it wrote: " << ReadFile(rec2.err_path());
  const auto replay =
      RunProcess({Bin("dsim"), "replay", dir + "/run.db", "--rate", "2", "--json", "--domain", d2});
  ASSERT_EQ(replay.exit_code, 0) << replay.err;
  const json r = json::parse(replay.out);
  EXPECT_EQ(r["sent"], j["messages"]);
  EXPECT_NEAR(r["wall_s"].get<double>(), (j["duration_s"].get<double>()) / 2, 0.5) << r.dump();
  // Until the second recorder has stored as many states as were replayed (the comparison
  // below tells which differ if some never come).
  WaitUntil(
      [&] { return RecordedStates(dir + "/replayed.db") >= states["messages"].get<int64_t>(); }, 20,
      0.05);
  rec2.Signal(SIGTERM);
  ASSERT_EQ(rec2.Wait(30).exit_code, 0);

  const auto original = RecordedPayloads(dir + "/run.db", "ModalState");
  const auto replayed = RecordedPayloads(dir + "/replayed.db", "ModalState");
  EXPECT_EQ(replayed.size(), original.size());
  EXPECT_TRUE(replayed == original) << "the replayed states differ from the recorded ones";

  // A file that is not a recording: one line, exit 2.
  const auto bad = RunProcess({Bin("dsim"), "replay", kBench, "--domain", d2});
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_NE(bad.err.find("not a dsim recording"), std::string::npos) << bad.err;
}

// Waits until the render node has its readers: it logs its first line as it starts drawing,
// after they are created.
bool WaitUntilRendering(const Child& render) {
  return WaitForText(render.err_path(), "render_node: 160x120 at ", 30);
}

// render_node --sim-dt draws frames at instants of sim time: a live run and two replays of
// its recording at different speeds give the same pictures, byte for byte. The first 6 frames
// (1 s of wall time at --rate 100) are left aside: the nodes start stepping at once, and a
// subscriber still matching them, which takes longer on a loaded machine, got those states
// only as history.
TEST(Distributed, RenderingOnSimTimeGivesTheSameFramesLiveAndReplayed) {
  const std::string dir = TempDir("simtime");
  const std::string d1 = std::to_string(Domain()), d2 = std::to_string(Domain() + 1);
  const int frames = 16;  // 30 fps of sim time: 16 frames = 0.5 s = 250 steps of 2 ms
  auto render = [&](const std::string& out, const std::string& domain) {
    return std::make_unique<Child>(std::vector<std::string>{
        Bin("render_node"), "--out", out, "--sim-dt", "0.002", "--fps", "30", "--frames",
        std::to_string(frames), "--width", "160", "--height", "120", "--camera-eye", "0,-2.5,1.5",
        "--camera-target", "0,0,0.2", "--domain", domain});
  };
  Child rec({Bin("dsim"), "record", "--out", dir + "/run.db", "--topics", "ObjectSpec,ModalState",
             "--domain", d1});
  auto live = render(dir + "/live", d1);
  ASSERT_TRUE(WaitUntilRecording(dir + "/run.db", 2))
      << "the recorder did not subscribe within 30 s; it wrote: " << ReadFile(rec.err_path());
  ASSERT_TRUE(WaitUntilRendering(*live));
  std::vector<std::unique_ptr<Child>> nodes;
  for (int k = 1; k <= 2; ++k) {
    nodes.push_back(std::make_unique<Child>(
        NodeArgs(k, 2, dir + "/m" + std::to_string(k), 300, {"--rate", "100"})));
  }
  WaitAll(nodes, 60);
  ASSERT_EQ(live->Wait(30).exit_code, 0);
  rec.Signal(SIGTERM);
  ASSERT_EQ(rec.Wait(30).exit_code, 0);
  for (const auto& [name, rate] :
       {std::pair<std::string, std::string>{"replay1", "1"}, {"replay3", "3"}}) {
    auto r = render(dir + "/" + name, d2);
    ASSERT_TRUE(WaitUntilRendering(*r));
    const auto replay =
        RunProcess({Bin("dsim"), "replay", dir + "/run.db", "--rate", rate, "--domain", d2});
    ASSERT_EQ(replay.exit_code, 0) << replay.err;
    ASSERT_EQ(r->Wait(30).exit_code, 0);
  }
  for (const std::string name : {"live", "replay1", "replay3"}) {
    const json stats = json::parse(ReadFile(dir + "/" + name + "/stats.json"));
    EXPECT_EQ(stats["frames"], frames) << name;
    EXPECT_EQ(stats["incomplete_frames"], 0) << name << " " << stats.dump();
  }
  int compared = 0;
  const int first_compared = 7;
  for (int n = first_compared; n <= frames; ++n) {
    char file[32];
    std::snprintf(file, sizeof file, "/frame_%06d.png", n);
    const std::string live_png = ReadFile(dir + "/live" + file);
    ASSERT_FALSE(live_png.empty()) << file;
    EXPECT_TRUE(ReadFile(dir + "/replay1" + file) == live_png)
        << "replay at rate 1 differs from the live run at " << file;
    EXPECT_TRUE(ReadFile(dir + "/replay3" + file) == live_png)
        << "replay at rate 3 differs from the live run at " << file;
    ++compared;
  }
  EXPECT_EQ(compared, frames - first_compared + 1);
  // The world moved: the last frame is not the first one compared.
  EXPECT_FALSE(ReadFile(dir + "/live/frame_000007.png") ==
               ReadFile(dir + "/live/frame_000016.png"));
}

TEST(Distributed, NodeStartedMidRunJoinsAtTheCurrentStep) {
  const std::string dir = TempDir("join");
  std::vector<std::unique_ptr<Child>> nodes;
  for (int k = 1; k <= 2; ++k) {
    nodes.push_back(std::make_unique<Child>(
        NodeArgs(k, 2, dir + "/m" + std::to_string(k), 700, {"--rate", "200"})));
  }
  WaitForLines(dir + "/m1", 200, 60);
  auto joiner =
      std::make_unique<Child>(NodeArgs(3, 2, dir + "/m3", 200, {"--own", "none", "--rate", "200"}));
  const ProcessResult rj = joiner->Wait(60);
  EXPECT_EQ(rj.exit_code, 0) << rj.err;
  WaitAll(nodes, 120);
  const Metrics m3 = ReadMetrics(dir + "/m3");
  ASSERT_FALSE(m3.records.empty());
  EXPECT_GE(m3.records.front()["step"].get<int64_t>(), 200);
  EXPECT_EQ(m3.summary["remote_states_held"].get<int>(), 25);  // every object's latest state
  EXPECT_TRUE(m3.summary["rejected"].empty()) << m3.summary.dump();
  // The running nodes kept every object owned throughout.
  const std::vector<Metrics> m = {ReadMetrics(dir + "/m1"), ReadMetrics(dir + "/m2")};
  for (const auto& [step, ids] : Owners(m)) {
    if (step < 700) {
      EXPECT_EQ(ids.size(), 25u) << step;
    }
  }
}

TEST(Distributed, SimNodeRejectsBadOptionsWithOneLine) {
  const std::vector<std::vector<std::string>> cases = {
      {Bin("sim_node"), "--scene", kBench},
      {Bin("sim_node"), "--node-id", "0", "--scene", kBench},
      {Bin("sim_node"), "--node-id", "1", "--scene", kBench, "--own", "1,x"},
      {Bin("sim_node"), "--node-id", "1", "--scene", kBench, "--own", "99"},
      {Bin("sim_node"), "--node-id", "1", "--scene", kBench, "--mode", "sideways"},
      {Bin("sim_node"), "--node-id", "1", "--scene", "/nonexistent.yaml"},
  };
  for (const auto& argv : cases) {
    const auto r = RunProcess(argv);
    EXPECT_EQ(r.exit_code, 2) << argv.back() << ": " << r.err;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  }
}

// DSIM_INJECT_DELAY delays every message in the transport: in lock-step, step s+1 waits for
// every peer's step s, which comes at least the delay after it was sent, so N steps take at
// least N delays; the nodes count the messages they delayed and still finish together.
TEST(Distributed, InjectedDelaySlowsLockStepByAtLeastTheDelayPerStep) {
  const std::string dir = TempDir("delay");
  const int steps = 60;
  const double delay_s = 0.005;
  ::setenv("DSIM_INJECT_DELAY", "5,0", 1);
  std::vector<std::unique_ptr<Child>> nodes;
  for (int k = 1; k <= 2; ++k) {
    nodes.push_back(std::make_unique<Child>(
        NodeArgs(k, 2, dir + "/m" + std::to_string(k), steps, {"--mode", "sync"})));
  }
  ::unsetenv("DSIM_INJECT_DELAY");
  WaitAll(nodes, 120);
  for (int k = 1; k <= 2; ++k) {
    const Metrics m = ReadMetrics(dir + "/m" + std::to_string(k));
    ASSERT_EQ(m.records.size(), static_cast<size_t>(steps));
    EXPECT_GT(m.summary["delayed_messages"].get<int64_t>(), steps) << m.summary.dump();
    EXPECT_EQ(m.summary["sync_timeouts"], 0);
    const double elapsed =
        m.records.back()["wall_s"].get<double>() - m.records.front()["wall_s"].get<double>();
    EXPECT_GE(elapsed, (steps - 1) * delay_s) << "node " << k;
  }
}

// Lock-step with more nodes than cores: the world slows down, but every step's states arrive,
// so no node waits out the step gate's time-out (kSyncTimeoutS, 3 s). With ModalState
// published by Fast DDS's sending thread (share/dsim_qos_async.xml) three nodes on two cores
// lost states and waited out several time-outs per hundred steps of bench_400.
TEST(Distributed, ThreeLockStepNodesOnBench400NeverTimeOut) {
  const std::string dir = TempDir("lockstep3");
  const int steps = 100;
  std::vector<std::unique_ptr<Child>> nodes;
  for (int k = 1; k <= 3; ++k) {
    nodes.push_back(std::make_unique<Child>(SimNodeArgs{
        k,
        3,
        Source("scenes/bench_400.yaml"),
        std::to_string(Domain()),
        dir + "/m" + std::to_string(k),
        steps,
        {"--mode", "sync"}}.Argv()));
  }
  WaitAll(nodes, 180);
  for (int k = 1; k <= 3; ++k) {
    const Metrics m = ReadMetrics(dir + "/m" + std::to_string(k));
    EXPECT_EQ(m.records.size(), static_cast<size_t>(steps)) << "node " << k;
    EXPECT_EQ(m.summary["sync_timeouts"], 0) << "node " << k << ": " << m.summary.dump();
  }
}

// DSIM_INJECT_LOSS drops 10 % of the data messages in the transport: reliable topics resend,
// the running nodes extrapolate over lost states, and every object keeps exactly one owner.
TEST(Distributed, InjectedLossDropsDataButNoObjectIsLostOrDoubled) {
  const std::string dir = TempDir("loss");
  const int steps = 400;
  ::setenv("DSIM_INJECT_LOSS", "10", 1);
  std::vector<std::unique_ptr<Child>> nodes;
  for (int k = 1; k <= 3; ++k) {
    nodes.push_back(std::make_unique<Child>(
        NodeArgs(k, 3, dir + "/m" + std::to_string(k), steps, {"--rate", "200"})));
  }
  ::unsetenv("DSIM_INJECT_LOSS");
  WaitAll(nodes, 120);
  std::vector<Metrics> m;
  for (int k = 1; k <= 3; ++k) m.push_back(ReadMetrics(dir + "/m" + std::to_string(k)));
  for (const auto& n : m) {
    EXPECT_GT(n.summary["dropped_messages"].get<int64_t>(), 0) << n.summary.dump();
    EXPECT_EQ(n.summary["adopted"], 0);  // a lost NodeTiming must not look like a death
    EXPECT_TRUE(n.summary["rejected"].empty()) << n.summary.dump();
  }
  const auto owners = Owners(m);
  int64_t last = steps;
  for (const auto& n : m) last = std::min(last, n.records.back()["step"].get<int64_t>());
  for (const auto& [step, ids] : owners) {
    if (step > last) continue;  // the nodes leave one after another at the end
    EXPECT_EQ(ids.size(), 25u) << "step " << step;
    for (const auto& [id, count] : ids)
      EXPECT_EQ(count, 1) << "object " << id << " at step " << step;
  }
}

TEST(Distributed, WithoutInjectionNothingIsDelayed) {
  const std::string dir = TempDir("nodelay");
  std::vector<std::unique_ptr<Child>> nodes;
  nodes.push_back(std::make_unique<Child>(NodeArgs(1, 1, dir + "/m1", 20)));
  WaitAll(nodes, 60);
  EXPECT_EQ(ReadMetrics(dir + "/m1").summary["delayed_messages"], 0);
  EXPECT_EQ(ReadMetrics(dir + "/m1").summary["dropped_messages"], 0);
}

}  // namespace
}  // namespace dsim::test

namespace dsim::test {
namespace {

// The load-leveling experiment in small (thesis 2.5.2): all 30 objects of balance_30 start on
// node 1 of 3; from step 20 the offload rule migrates objects over Ownership. Every object
// is integrated by exactly one node at every step, none is skipped (a hand-over's receiver
// waits for it), node 1 sheds work to both others, and the count stays 30.
void CheckBalancing(const std::string& rule) {
  const std::string dir = TempDir("balance_" + rule);
  const std::string scene = Source("scenes/balance_30.yaml");
  const int steps = 260, start = 20;
  std::vector<std::unique_ptr<Child>> nodes;
  auto args = [&](int id, const std::vector<std::string>& extra) {
    std::vector<std::string> a = {Bin("sim_node"),
                                  "--node-id",
                                  std::to_string(id),
                                  "--nodes",
                                  "1",
                                  "--scene",
                                  scene,
                                  "--steps",
                                  std::to_string(steps),
                                  "--rate",
                                  "100",
                                  "--balance",
                                  "on",
                                  "--balance-start",
                                  std::to_string(start),
                                  "--balance-rule",
                                  rule,
                                  "--domain",
                                  std::to_string(Domain()),
                                  "--metrics",
                                  dir + "/m" + std::to_string(id)};
    a.insert(a.end(), extra.begin(), extra.end());
    return a;
  };
  nodes.push_back(std::make_unique<Child>(args(2, {"--own", "none"})));
  nodes.push_back(std::make_unique<Child>(args(3, {"--own", "none"})));
  nodes.push_back(std::make_unique<Child>(args(1, {})));
  WaitAll(nodes, 90);
  std::vector<Metrics> m;
  for (int k = 1; k <= 3; ++k) m.push_back(ReadMetrics(dir + "/m" + std::to_string(k)));
  // Steps at which every node ran, before the first one left at the end.
  int64_t first = 0, last = 1 << 30;
  for (const auto& n : m) {
    ASSERT_FALSE(n.records.empty());
    first = std::max(first, n.records.front()["step"].get<int64_t>());
    last = std::min(last, n.records.back()["step"].get<int64_t>());
  }
  ASSERT_LT(first + 100, last);
  const auto owners = Owners(m);
  for (int64_t s = first; s <= last; ++s) {
    const auto& o = owners.at(s);
    EXPECT_EQ(o.size(), 30u) << "step " << s;
    for (const auto& [id, count] : o) EXPECT_EQ(count, 1) << "object " << id << " at step " << s;
  }
  int64_t migrated = 0;
  for (const auto& n : m) {
    // (No skipped step while all ran: checked above step by step. The summary's skipped_steps
    // may count the final hand-overs of the nodes that leave at --steps to peers already ahead.)
    EXPECT_TRUE(n.summary["rejected"].empty()) << n.summary["rejected"].dump();
    EXPECT_EQ(n.summary["balance_rule"], rule);
    migrated += n.summary["migrations_in"].get<int64_t>();
  }
  EXPECT_GT(m[0].summary["migrations_out"].get<int64_t>(), 0);
  // Every node works once the rule has run: node 1 no longer holds everything.
  const auto& at_end =
      m[0].records[static_cast<size_t>(last - m[0].records.front()["step"].get<int64_t>())];
  ASSERT_EQ(at_end["step"], last);
  EXPECT_LT(at_end["owned_ids"].size(), 30u);
  for (size_t k = 1; k < 3; ++k) {
    bool worked = false;
    for (const auto& r : m[k].records) worked = worked || !r["owned_ids"].empty();
    EXPECT_TRUE(worked) << "node " << k + 1 << " never received an object";
  }
  // Hand-overs counted on both sides alike: every one sent by step s - 10 was received by
  // step s (a hand-over takes a few steps), and none received that was not sent.
  auto at = [&](const Metrics& n, int64_t step, const char* key) {
    for (const auto& r : n.records) {
      if (r["step"] == step) return r[key].get<int64_t>();
    }
    ADD_FAILURE() << "no record of step " << step;
    return int64_t{0};
  };
  int64_t out_before = 0, out_at = 0, in_at = 0;
  for (const auto& n : m) {
    out_before += at(n, last - 10, "migrations_out");
    out_at += at(n, last, "migrations_out");
    in_at += at(n, last, "migrations_in");
  }
  EXPECT_GT(migrated, 0);
  EXPECT_LE(out_before, in_at);
  EXPECT_LE(in_at, out_at);
}

TEST(Balancing, ThesisRuleMigratesObjectsWithoutDuplicatesOrGaps) { CheckBalancing("thesis"); }
TEST(Balancing, SpreadRuleMigratesObjectsWithoutDuplicatesOrGaps) { CheckBalancing("spread"); }

}  // namespace
}  // namespace dsim::test
