// Three SimNodes in one process (the class's in-process lifecycle: configure in the
// constructor, Run(), Stop()), on one DDS domain of this test's own: they share bench_25 in
// lock-step to the end of their steps, every object owned by exactly one node at every step
// and at the end, and the world's final states those of the single-process run.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <future>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "physics/scene.h"
#include "physics/world.h"
#include "sim_node/dds/sim_node.h"
#include "test/support/process_util.h"

namespace dsim::test {
namespace {

using nlohmann::json;

constexpr int kNodes = 3;
constexpr int kSteps = 50;

struct NodeRun {
  std::vector<json> records;
  json summary;
};

NodeRun ReadRun(const std::string& path) {
  NodeRun r;
  for (const auto& line : ReadLines(path)) {
    json j = json::parse(line);
    if (j.value("summary", false)) {
      r.summary = j;
    } else {
      r.records.push_back(j);
    }
  }
  return r;
}

TEST(InProcessNodes, ThreeNodesInOneBinaryShareTheWorldInLockStep) {
  const std::string scene = Source("scenes/bench_25.yaml");
  const std::string dir = TempDir("inprocess_nodes");
  std::vector<std::unique_ptr<SimNode>> nodes;
  for (int k = 1; k <= kNodes; ++k) {
    SimNodeOptions o;
    o.node_id = k;
    o.nodes = kNodes;
    o.scene_path = scene;
    o.sync = true;
    o.steps = kSteps;
    o.domain = Domain(7);
    o.metrics_path = dir + "/m" + std::to_string(k);
    nodes.push_back(std::make_unique<SimNode>(o));
  }
  std::vector<std::future<int>> runs;
  for (auto& n : nodes) runs.push_back(std::async(std::launch::async, [&n] { return n->Run(); }));
  // A node that never finishes is stopped (and the test fails) rather than hanging it.
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
  bool finished = true;
  for (auto& r : runs) finished = finished && r.wait_until(deadline) == std::future_status::ready;
  if (!finished) {
    for (auto& n : nodes) n->Stop();
  }
  ASSERT_TRUE(finished) << "the nodes did not finish " << kSteps << " steps within 120 s";
  for (auto& r : runs) EXPECT_EQ(r.get(), 0);
  nodes.clear();  // every participant gone before the files are read

  std::vector<NodeRun> runs_read;
  for (int k = 1; k <= kNodes; ++k) runs_read.push_back(ReadRun(dir + "/m" + std::to_string(k)));

  // The single-process reference: World::Step() as `dsim run` does.
  World ref(LoadSceneFile(scene));
  for (int s = 0; s < kSteps; ++s) ref.Step();

  // Every object integrated by exactly one node at every step.
  std::map<int64_t, std::map<int, int>> owners;
  for (const auto& r : runs_read) {
    ASSERT_EQ(r.records.size(), static_cast<size_t>(kSteps));
    for (const auto& rec : r.records) {
      for (int id : rec["owned_ids"]) ++owners[rec["step"].get<int64_t>()][id];
    }
  }
  ASSERT_EQ(owners.size(), static_cast<size_t>(kSteps));
  for (const auto& [step, ids] : owners) {
    ASSERT_EQ(ids.size(), static_cast<size_t>(ref.body_count())) << "step " << step;
    for (const auto& [id, n] : ids) ASSERT_EQ(n, 1) << "object " << id << " at step " << step;
  }

  // At the end each object is in exactly one node's final states, at the reference's state to
  // the precision of the wire (lock-step: positions travel as float32, <= 3e-8 m at |x| <=
  // 0.5 m, and 50 exchanges are not amplified beyond a few times that; see
  // Distributed.SyncModeReproducesTheReferenceRun).
  std::map<int, int> final_owner_count;
  for (const auto& r : runs_read) {
    EXPECT_EQ(r.summary["final_step"].get<int64_t>(), kSteps);
    EXPECT_EQ(r.summary["sync_timeouts"].get<int64_t>(), 0);
    EXPECT_TRUE(r.summary["rejected"].empty()) << r.summary["rejected"].dump();
    // Every sample written (an acknowledgment wait at the end may time out: the peers leave
    // at the same moment, their readers with them).
    for (const auto& [kind, n] : r.summary["publish_failures"].items()) {
      EXPECT_EQ(kind.rfind("wait_for_acknowledgments.", 0), 0u) << kind << ": " << n;
    }
    // Every other object's state reached each node.
    const int owned = static_cast<int>(r.summary["final_states"].size());
    EXPECT_EQ(r.summary["remote_states_held"].get<int>(), ref.body_count() - owned);
    for (const auto& s : r.summary["final_states"]) {
      const int id = s["id"].get<int>();
      ++final_owner_count[id];
      const int i = ref.IndexOf(id);
      ASSERT_GE(i, 0) << "object " << id;
      const auto p = s["position"].get<std::vector<double>>();
      const Eigen::Vector3d& q = ref.body(i).state.p_WB;
      EXPECT_LT(std::hypot(p[0] - q.x(), p[1] - q.y(), p[2] - q.z()), 1e-6) << "object " << id;
    }
  }
  ASSERT_EQ(final_owner_count.size(), static_cast<size_t>(ref.body_count()));
  for (const auto& [id, n] : final_owner_count) EXPECT_EQ(n, 1) << "object " << id;
}

}  // namespace
}  // namespace dsim::test
