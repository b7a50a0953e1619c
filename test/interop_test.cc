// Another vendor's DDS subscribes to a running world: a subscriber built with Eclipse Cyclone
// DDS on the types its idlc generates from idl/*.idl (tools/cyclone_echo) receives the
// ObjectSpec and ModalState of a 2-node world with the same values as `dsim echo` receives.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "test/support/process_util.h"

namespace dsim::test {
namespace {

using nlohmann::json;
const std::string kBench = Source("scenes/bench_25.yaml");

std::vector<json> JsonLines(const std::string& text) {
  std::vector<json> out;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    if (!line.empty()) out.push_back(json::parse(line));
  }
  return out;
}

// Equal as the 32-bit floats (ModalState) or doubles (ObjectSpec) both decoded.
void ExpectSameNumbers(const json& a, const json& b, const std::string& what) {
  ASSERT_EQ(a.size(), b.size()) << what;
  for (size_t i = 0; i < a.size(); ++i) {
    const double x = a[i].get<double>(), y = b[i].get<double>();
    EXPECT_NEAR(x, y, 1e-7 * std::max(1.0, std::abs(x))) << what << "[" << i << "]";
  }
}

// Until every node has applied the pause: each logs "command N (kind 3) applied at step S"
// (kind 3 is COMMAND_PAUSE of idl/Command.idl) as it takes the command, before the step it
// would have integrated next, and integrates nothing while paused.
void WaitUntilPaused(const std::vector<std::unique_ptr<Child>>& nodes) {
  for (const auto& node : nodes)
    ASSERT_TRUE(WaitForText(node->err_path(), "(kind 3) applied at step", 15));
}

TEST(Interop, CycloneDdsSubscriberReceivesWhatDsimEchoReceives) {
  const std::string dir = TempDir("interop");
  const std::string domain = std::to_string(Domain());
  std::vector<std::unique_ptr<Child>> nodes;
  for (int k = 1; k <= 2; ++k) {
    nodes.push_back(std::make_unique<Child>(
        std::vector<std::string>{Bin("sim_node"), "--node-id", std::to_string(k), "--nodes", "2",
                                 "--scene", kBench, "--domain", domain, "--steps", "2000", "--rate",
                                 "200", "--metrics", dir + "/m" + std::to_string(k)}));
  }
  WaitForLines(dir + "/m1", 50, 60);
  // The models: all 25 from the transient-local history, the same through either vendor.
  {
    Child cyclone({Bin("cyclone_echo"), "ObjectSpec", domain, "25", "20"});
    const auto ours = RunProcess({Bin("dsim"), "echo", "ObjectSpec", "--count", "25", "--timeout",
                                  "20", "--domain", domain});
    const ProcessResult theirs = cyclone.Wait(30);
    ASSERT_EQ(theirs.exit_code, 0) << theirs.err;
    ASSERT_EQ(ours.exit_code, 0) << ours.err;
    std::map<int, json> by_id;
    for (const json& s : JsonLines(ours.out)) by_id[s["object_id"].get<int>()] = s;
    const std::vector<json> specs = JsonLines(theirs.out);
    ASSERT_EQ(specs.size(), 25u);
    for (const json& s : specs) {
      const int id = s["object_id"].get<int>();
      ASSERT_TRUE(by_id.count(id)) << id;
      const json& o = by_id[id];
      ExpectSameNumbers(s["size"], o["size"], "size of " + std::to_string(id));
      ExpectSameNumbers(s["exponents"], o["exponents"], "exponents of " + std::to_string(id));
      EXPECT_DOUBLE_EQ(s["density"].get<double>(), o["density"].get<double>());
      EXPECT_EQ(s["mode_count"], o["mode_count"]);
      EXPECT_EQ(s["is_fixed"], o["is_fixed"]);
    }
  }
  // The states: with the world paused, both get the latest state of every object from the
  // transient-local history, the same step of each through either vendor. Each prints what it
  // receives in 6 s: on a loaded machine a state still in flight as the world paused can come
  // besides the history (an older step of one object), so the latest of each object counts.
  const auto pause = RunProcess({Bin("dsim"), "command", "pause", "--domain", domain});
  ASSERT_EQ(pause.exit_code, 0) << pause.err;
  ASSERT_NO_FATAL_FAILURE(WaitUntilPaused(nodes));
  Child cyclone({Bin("cyclone_echo"), "ModalState", domain, "1000", "6"});
  const auto ours = RunProcess(
      {Bin("dsim"), "echo", "ModalState", "--count", "1000", "--timeout", "6", "--domain", domain});
  const ProcessResult theirs = cyclone.Wait(30);
  ASSERT_EQ(RunProcess({Bin("dsim"), "command", "resume", "--domain", domain}).exit_code, 0);
  auto latest = [](const std::string& out) {
    std::map<int, json> by_id;
    for (const json& s : JsonLines(out)) {
      const int id = s["object_id"].get<int>();
      if (!by_id.count(id) || s["step"].get<uint64_t>() > by_id[id]["step"].get<uint64_t>())
        by_id[id] = s;
    }
    return by_id;
  };
  const std::map<int, json> by_id = latest(ours.out), theirs_by_id = latest(theirs.out);
  ASSERT_EQ(by_id.size(), 25u) << ours.err;
  ASSERT_EQ(theirs_by_id.size(), 25u) << theirs.err;
  std::set<int> ids;
  for (const auto& [id, s] : theirs_by_id) {
    ids.insert(id);
    ASSERT_TRUE(by_id.count(id)) << id;
    const json& o = by_id.at(id);
    EXPECT_EQ(s["step"], o["step"]) << id;
    EXPECT_EQ(s["owner_node"], o["owner_node"]) << id;
    EXPECT_EQ(s["epoch"], o["epoch"]) << id;
    for (const char* f : {"p_WB", "q_WB", "v_WB", "w_WB", "modes"})
      ExpectSameNumbers(s[f], o[f], f);
  }
  EXPECT_EQ(ids.size(), 25u);
  for (auto& n : nodes) EXPECT_EQ(n->Wait(60).exit_code, 0);
}

}  // namespace
}  // namespace dsim::test
