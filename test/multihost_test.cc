// Two "hosts" in their own network namespaces, joined by a veth pair the test creates (and
// removes): a world of two sim_nodes found through unicast peers, and through a Fast DDS
// discovery server. No route for multicast exists between them, and the profiles are
// UDP-only, so every sample crosses the veth. Needs root (CAP_NET_ADMIN); skipped otherwise.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <map>
#include <nlohmann/json.hpp>
#include <set>

#include "test/support/process_util.h"

namespace dsim::test {
namespace {

using nlohmann::json;

class Hosts : public ::testing::Test {
 protected:
  // Whether /run/netns is a mount point (ip netns add makes it one).
  static bool NetnsMounted() {
    const std::string mounts = ReadFile("/proc/self/mountinfo");
    return mounts.find(" /run/netns ") != std::string::npos ||
           mounts.find(" /var/run/netns ") != std::string::npos;
  }

  void SetUp() override {
    if (::geteuid() != 0) GTEST_SKIP() << "needs root for ip netns";
    netns_was_mounted_ = NetnsMounted();
    const int tag = static_cast<int>(::getpid() % 100000);
    ns_a_ = "dsim" + std::to_string(tag) + "a";
    ns_b_ = "dsim" + std::to_string(tag) + "b";
    const std::string va = "v" + std::to_string(tag) + "a", vb = "v" + std::to_string(tag) + "b";
    const int net = 20 + tag % 200;
    addr_a_ = "10.77." + std::to_string(net) + ".1";
    addr_b_ = "10.77." + std::to_string(net) + ".2";
    const std::string script =
        "set -e; ip netns add " + ns_a_ + "; ip netns add " + ns_b_ + "; ip link add " + va +
        " type veth peer name " + vb + "; ip link set " + va + " netns " + ns_a_ +
        "; ip link set " + vb + " netns " + ns_b_ + "; ip -n " + ns_a_ + " addr add " + addr_a_ +
        "/24 dev " + va + "; ip -n " + ns_b_ + " addr add " + addr_b_ + "/24 dev " + vb +
        "; ip -n " + ns_a_ + " link set " + va + " up; ip -n " + ns_b_ + " link set " + vb +
        " up; ip -n " + ns_a_ + " link set lo up; ip -n " + ns_b_ + " link set lo up";
    if (std::system(("bash -c '" + script + "' 2>/dev/null").c_str()) != 0) {
      TearDown();
      GTEST_SKIP() << "cannot create network namespaces here";
    }
    created_ = true;
  }
  void TearDown() override {
    if (ns_a_.empty()) return;
    std::system(
        ("ip netns del " + ns_a_ + " 2>/dev/null; ip netns del " + ns_b_ + " 2>/dev/null").c_str());
    // Leave the mount table as it was: undo the /run/netns mount that ip netns add made, if
    // it was not there before and no namespace is left in it.
    if (!netns_was_mounted_ && NetnsMounted()) {
      std::system("[ -z \"$(ls -A /run/netns 2>/dev/null)\" ] && umount /run/netns 2>/dev/null");
    }
  }

  std::vector<std::string> InNs(const std::string& ns, std::vector<std::string> argv) {
    std::vector<std::string> out = {"/usr/sbin/ip", "netns", "exec", ns};
    out.insert(out.end(), argv.begin(), argv.end());
    return out;
  }

  std::vector<std::string> Node(int id, const std::string& metrics,
                                std::vector<std::string> extra) {
    std::vector<std::string> a = {Bin("sim_node"),
                                  "--node-id",
                                  std::to_string(id),
                                  "--nodes",
                                  "2",
                                  "--scene",
                                  Source("scenes/bench_25.yaml"),
                                  "--steps",
                                  "150",
                                  "--rate",
                                  "200",
                                  "--domain",
                                  "3",
                                  "--qos",
                                  std::string(DSIM_BINARY_DIR) + "/share/dsim_qos_udp.xml",
                                  "--metrics",
                                  metrics};
    a.insert(a.end(), extra.begin(), extra.end());
    return a;
  }

  // Both nodes ran, each object had one owner at every step, every state crossed over. (Paced:
  // a writer that runs ahead of its sending thread replaces an unsent state by the newer one.)
  void CheckWorld(const std::string& dir) {
    std::map<int64_t, std::map<int, int>> owners;
    for (int k = 1; k <= 2; ++k) {
      json summary;
      for (const auto& line : ReadLines(dir + "/m" + std::to_string(k))) {
        const json j = json::parse(line);
        if (j.value("summary", false)) {
          summary = j;
          continue;
        }
        for (int id : j["owned_ids"]) ++owners[j["step"].get<int64_t>()][id];
      }
      ASSERT_FALSE(summary.is_null());
      EXPECT_EQ(summary["steps"], 150);
      EXPECT_GE(summary["remote_states_held"].get<int>(), 12);
      EXPECT_GT(summary["states_received"].get<int>(), 150 * 8);
    }
    EXPECT_EQ(owners.size(), 150u);
    for (const auto& [step, ids] : owners) {
      EXPECT_EQ(ids.size(), 25u) << step;
      for (const auto& [id, n] : ids) EXPECT_EQ(n, 1) << id << " at " << step;
    }
  }

  std::string ns_a_, ns_b_, addr_a_, addr_b_;
  bool created_ = false;
  bool netns_was_mounted_ = false;
};

TEST_F(Hosts, NodesFindEachOtherThroughUnicastPeers) {
  const std::string dir = TempDir("hosts_peers");
  Child a(InNs(ns_a_, Node(1, dir + "/m1", {"--peers", addr_b_})));
  Child b(InNs(ns_b_, Node(2, dir + "/m2", {"--peers", addr_a_})));
  for (Child* c : {&a, &b}) {
    const auto r = c->Wait(120);
    ASSERT_EQ(r.exit_code, 0) << r.err;
  }
  CheckWorld(dir);
}

TEST_F(Hosts, NodesFindEachOtherThroughADiscoveryServer) {
  const std::string dir = TempDir("hosts_server");
  const std::string server = addr_a_ + ":11811";
  Child ds(
      InNs(ns_a_, {"/usr/bin/fast-discovery-server", "-i", "0", "-l", addr_a_, "-p", "11811"}));
  Child a(InNs(ns_a_, Node(1, dir + "/m1", {"--discovery-server", server})));
  Child b(InNs(ns_b_, Node(2, dir + "/m2", {"--discovery-server", server})));
  for (Child* c : {&a, &b}) {
    const auto r = c->Wait(120);
    ASSERT_EQ(r.exit_code, 0) << r.err;
  }
  ds.Signal(SIGINT);
  ds.Wait(10);
  CheckWorld(dir);
}

// Without peers or a server, the two hosts cannot discover each other (no multicast route):
// the test above is meaningful, and the node says why it gave up.
TEST_F(Hosts, WithoutPeersTheNodesDoNotFindEachOther) {
  const std::string dir = TempDir("hosts_none");
  auto args = Node(1, dir + "/m1", {"--startup-timeout", "3"});
  const auto r = RunProcess(InNs(ns_a_, args));
  EXPECT_EQ(r.exit_code, 1);
  EXPECT_NE(r.err.find("peers 2 did not appear within"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace dsim::test
