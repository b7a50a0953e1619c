#include "cli/world_status.h"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

namespace dsim {
namespace {

NodeTimingSeen Timing(uint32_t node, uint64_t step, uint32_t objects, double age_s = 0.05,
                      bool leaving = false) {
  NodeTimingSeen t;
  t.node = node;
  t.step = step;
  t.objects = objects;
  t.iter_s = 0.002;
  t.smoothed_iter_s = 0.0015;
  t.age_s = age_s;
  t.leaving = leaving;
  return t;
}

TEST(WorldStatus, LagIsStepsAheadOfTheSlowestLiveNode) {
  const WorldStatus w = SummarizeWorld({Timing(3, 102, 5), Timing(1, 100, 10), Timing(2, 101, 10)});
  ASSERT_EQ(w.nodes.size(), 3u);
  EXPECT_EQ(w.nodes[0].timing.node, 1u);  // in node id order
  EXPECT_EQ(w.live_nodes, 3);
  EXPECT_EQ(w.objects, 25u);
  EXPECT_EQ(w.slowest_step, 100u);
  EXPECT_EQ(w.fastest_step, 102u);
  EXPECT_EQ(w.nodes[0].lag_steps, 0);
  EXPECT_EQ(w.nodes[1].lag_steps, 1);
  EXPECT_EQ(w.nodes[2].lag_steps, 2);
}

TEST(WorldStatus, SilentAndLeavingNodesAreListedButDoNotCount) {
  // Node 2 stopped publishing 3 s ago (dead or frozen): it holds no one back and owns nothing
  // as far as the live world goes; node 4 announced that it leaves.
  const WorldStatus w =
      SummarizeWorld({Timing(1, 500, 12), Timing(2, 300, 8, 3.0), Timing(4, 499, 5, 0.1, true)});
  EXPECT_EQ(w.live_nodes, 1);
  EXPECT_EQ(w.objects, 12u);
  EXPECT_EQ(w.slowest_step, 500u);
  EXPECT_FALSE(w.nodes[1].live);
  EXPECT_EQ(w.nodes[1].lag_steps, -1);
  EXPECT_FALSE(w.nodes[2].live);
  const std::string text = FormatWorldStatus(w);
  EXPECT_NE(text.find("silent (3.0 s)"), std::string::npos) << text;
  EXPECT_NE(text.find("leaving"), std::string::npos) << text;
  const nlohmann::json j = WorldStatusJson(w);
  EXPECT_TRUE(j["nodes"][1]["lag_steps"].is_null());
  EXPECT_EQ(j["nodes"][0]["lag_steps"], 0);
  EXPECT_EQ(j["live_nodes"], 1);
}

TEST(WorldStatus, AYieldedNodeIsLiveAndSaidToHaveYielded) {
  NodeTimingSeen y = Timing(3, 400, 6);
  y.yielded = true;
  const WorldStatus w = SummarizeWorld({Timing(1, 401, 10), y});
  EXPECT_EQ(w.live_nodes, 2);
  EXPECT_NE(FormatWorldStatus(w).find("yielded"), std::string::npos);
  EXPECT_EQ(WorldStatusJson(w)["nodes"][1]["yielded"], true);
  EXPECT_EQ(WorldStatusJson(w)["nodes"][0]["yielded"], false);
}

TEST(WorldStatus, NoNodesIsAnEmptyWorld) {
  const WorldStatus w = SummarizeWorld({});
  EXPECT_EQ(w.live_nodes, 0);
  EXPECT_EQ(w.objects, 0u);
  EXPECT_NE(FormatWorldStatus(w).find("0 live nodes"), std::string::npos);
}

}  // namespace
}  // namespace dsim
