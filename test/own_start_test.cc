// Start-up with --own lists (ownership/startup_claims.h): sim_node processes told their objects
// on the command line, started together or a stagger apart, agree on the initial owners before
// they run. Each test on its own DDS domain, every process reaped.
#include <gtest/gtest.h>
#include <signal.h>

#include <chrono>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <set>
#include <string>
#include <thread>
#include <vector>

#include "ownership/membership.h"
#include "test/support/process_util.h"
#include "test/support/sim_node_args.h"

namespace dsim::test {
namespace {

using nlohmann::json;

const std::string kBench = Source("scenes/bench_25.yaml");
constexpr int kObjects = 25;

double UnixNow() {
  return std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
}

// The ids of bench_25 with id mod 3 == k mod 3, and the same as an --own list.
std::set<int> IdsOf(int k) {
  std::set<int> ids;
  for (int id = 1; id <= kObjects; ++id) {
    if (id % 3 == k % 3) ids.insert(id);
  }
  return ids;
}
std::string OwnList(const std::set<int>& ids) {
  std::string s;
  for (int id : ids) s += (s.empty() ? "" : ",") + std::to_string(id);
  return s;
}

std::vector<std::string> OwnNode(int k, const std::set<int>& ids, const std::string& domain,
                                 const std::string& metrics,
                                 const std::vector<std::string>& extra = {}) {
  std::vector<std::string> a = {Bin("sim_node"), "--node-id", std::to_string(k),
                                "--scene",       kBench,      "--domain",
                                domain,          "--own",     OwnList(ids),
                                "--mode",        "async",     "--rate",
                                "100",           "--metrics", metrics};
  a.insert(a.end(), extra.begin(), extra.end());
  return a;
}

// The first time (unix s) at which the node's metrics show it owning exactly `ids`; -1 if never.
double FirstOwning(const std::string& metrics, const std::set<int>& ids) {
  for (const auto& line : ReadLines(metrics)) {
    const json j = json::parse(line, nullptr, false);
    if (!j.is_object() || j.value("summary", false)) continue;
    const auto owned = j["owned_ids"].get<std::set<int>>();
    if (owned == ids) return j["time_unix_s"].get<double>();
  }
  return -1;
}

// The object ids in the nodes' final states, with how many nodes hold each.
std::map<int, int> FinalOwners(const std::vector<std::string>& metrics) {
  std::map<int, int> n;
  for (const auto& m : metrics) {
    const json summary = MetricsSummary(m);
    for (const auto& s : summary["final_states"]) ++n[s["id"].get<int>()];
  }
  return n;
}

// 20 starts of 3 nodes with the lists of id mod 3, together and 0.2, 0.5, 1 and 3 s apart (and
// half of them with --nodes 3, whose default partition is another one): dsim check finds
// nothing lost or doubled, no node rejects a correctly owned object's state as wrong_owner,
// none takes the joiner's path, and every node owns its list soon after the last one started.
TEST(OwnStart, NodesStartedWithOwnListsTogetherOrStaggeredLoseAndDoubleNothing) {
  const std::vector<double> staggers = {0, 0.2, 0.5, 1, 3};
  const std::string domain = std::to_string(Domain(11));
  // The last node to start owns its list once it has discovered its peers and heard their
  // claims; a node that has not heard a live peer within two leases would take it for dead.
  const double own_within_s = 2 * ownership::Membership::kLeaseS;
  for (int r = 0; r < 20; ++r) {
    SCOPED_TRACE("start " + std::to_string(r));
    const double stagger = staggers[static_cast<size_t>(r) % staggers.size()];
    const std::vector<std::string> extra =
        r % 2 ? std::vector<std::string>{"--nodes", "3"} : std::vector<std::string>{};
    const std::string dir = TempDir("own_start_" + std::to_string(r));
    // The checker watches from before the first start: the nodes publish no state before they
    // run, so the world is checked from its first state on.
    Child check({Bin("dsim"), "check", "--scene", kBench, "--domain", domain, "--duration",
                 std::to_string(2 * stagger + 4), "--json"});
    std::vector<std::unique_ptr<Child>> nodes;
    double last_start = 0;
    for (int k = 1; k <= 3; ++k) {
      if (k > 1) std::this_thread::sleep_for(std::chrono::duration<double>(stagger));
      last_start = UnixNow();
      nodes.push_back(std::make_unique<Child>(
          OwnNode(k, IdsOf(k), domain, dir + "/m" + std::to_string(k), extra)));
    }
    const ProcessResult rc = check.Wait(60);
    for (auto& n : nodes) n->Signal(SIGTERM);
    WaitAll(nodes, 30);
    ASSERT_EQ(rc.exit_code, 0) << rc.out << rc.err;
    const json report = json::parse(rc.out);
    EXPECT_EQ(report["objects_lost"], 0) << report.dump();
    EXPECT_EQ(report["objects_duplicated"], 0) << report.dump();
    for (int k = 1; k <= 3; ++k) {
      const std::string m = dir + "/m" + std::to_string(k);
      const json summary = MetricsSummary(m);
      ASSERT_FALSE(summary.is_null()) << "node " << k;
      EXPECT_FALSE(summary["rejected"].contains("ModalState.wrong_owner"))
          << "node " << k << ": " << summary["rejected"].dump();
      const double owning = FirstOwning(m, IdsOf(k));
      ASSERT_GT(owning, 0) << "node " << k << " never owned exactly its list";
      EXPECT_LT(owning - last_start, own_within_s) << "node " << k;
    }
  }
}

// Object 3 is in node 1's list and in node 3's: node 1 keeps it (the lower node id), node 3
// stops at start with an error naming the object and both nodes. Its other objects are
// unclaimed once it has left: nodes 1 and 2 adopt them (as a dead node's, or after the
// start-up window), and every object ends up with exactly one owner.
TEST(OwnStart, OverlappingListsStopTheLosingNodeAndLoseNothing) {
  const std::string domain = std::to_string(Domain(12));
  const std::string dir = TempDir("own_overlap");
  std::set<int> one = IdsOf(1);
  one.insert(3);
  const std::vector<std::string> extra = {"--startup-timeout", "3", "--steps", "600"};
  std::vector<std::unique_ptr<Child>> nodes;
  nodes.push_back(std::make_unique<Child>(OwnNode(1, one, domain, dir + "/m1", extra)));
  nodes.push_back(std::make_unique<Child>(OwnNode(2, IdsOf(2), domain, dir + "/m2", extra)));
  Child loser(OwnNode(3, IdsOf(3), domain, dir + "/m3", extra));
  const ProcessResult r3 = loser.Wait(60);
  EXPECT_EQ(r3.exit_code, 1) << r3.err;
  EXPECT_NE(
      r3.err.find("object 3 is claimed at start by this node (3) and by node 1, which keeps it"),
      std::string::npos)
      << r3.err;
  WaitAll(nodes, 60);
  const std::map<int, int> owners = FinalOwners({dir + "/m1", dir + "/m2"});
  ASSERT_EQ(owners.size(), static_cast<size_t>(kObjects));
  for (const auto& [id, n] : owners) EXPECT_EQ(n, 1) << "object " << id;
}

// Nobody lists the objects of id mod 3 == 0: once the start-up window is over the two nodes
// adopt them, object o going to the live nodes' [o mod 2], and run with nothing lost.
TEST(OwnStart, ObjectsNobodyListsAreAdoptedAfterTheStartupWindow) {
  const std::string domain = std::to_string(Domain(13));
  const std::string dir = TempDir("own_unclaimed");
  const std::vector<std::string> extra = {"--startup-timeout", "2", "--steps", "400"};
  Child check(
      {Bin("dsim"), "check", "--scene", kBench, "--domain", domain, "--duration", "5", "--json"});
  std::vector<std::unique_ptr<Child>> nodes;
  for (int k : {1, 2})
    nodes.push_back(std::make_unique<Child>(
        OwnNode(k, IdsOf(k), domain, dir + "/m" + std::to_string(k), extra)));
  WaitAll(nodes, 60);
  const ProcessResult rc = check.Wait(30);
  ASSERT_EQ(rc.exit_code, 0) << rc.out << rc.err;
  const json report = json::parse(rc.out);
  EXPECT_EQ(report["objects_lost"], 0) << report.dump();
  EXPECT_EQ(report["objects_duplicated"], 0) << report.dump();
  const std::map<int, int> owners = FinalOwners({dir + "/m1", dir + "/m2"});
  ASSERT_EQ(owners.size(), static_cast<size_t>(kObjects));
  for (const auto& [id, n] : owners) EXPECT_EQ(n, 1) << "object " << id;
  for (int k : {1, 2}) {
    // Node 1 (live[0]) adopts the even ids among 3, 6, .., 24, node 2 the odd ones.
    std::set<int> expected = IdsOf(k);
    for (int id : IdsOf(3)) {
      if ((id % 2 == 0) == (k == 1)) expected.insert(id);
    }
    std::set<int> finals;
    const json summary = MetricsSummary(dir + "/m" + std::to_string(k));
    for (const auto& s : summary["final_states"]) finals.insert(s["id"].get<int>());
    EXPECT_EQ(finals, expected) << "node " << k;
  }
}

}  // namespace
}  // namespace dsim::test
