#include "balancer/cluster_sim.h"

#include <gtest/gtest.h>

#include <string>
#include <utility>
#include <vector>

namespace dsim::balancer {
namespace {

TEST(ClusterSim, ThreeNodesAllOnOneBalanceWithinTenRounds) {
  // The thesis's experiment (fig. 2-6) in the simulated cluster: 30 like objects on node 1 of
  // 3 equal nodes; the thesis reports balance in 5-10 iterations.
  ClusterScenario s;
  s.nodes = 3;
  s.work.assign(30, 1e-3);
  s.owner.assign(30, 0);
  s.rounds = 60;
  for (Rule r : {Rule::kThesis, Rule::kSpread}) {
    BalancerConfig c;
    c.rule = r;
    const ClusterResult res = SimulateCluster(s, c);
    EXPECT_GE(res.rounds_to_balance, 0) << RuleName(r);
    EXPECT_LE(res.rounds_to_balance, 10) << RuleName(r);
    EXPECT_EQ(res.moved_after_balance, 0) << RuleName(r);
  }
}

TEST(ClusterSim, ShedsAnOutsideLoadAndRebalancesAfterIt) {
  ClusterScenario s;
  s.nodes = 3;
  s.work.assign(30, 1e-3);
  s.owner = std::vector<int>(30, 0);
  for (int o = 0; o < 30; ++o) s.owner[static_cast<size_t>(o)] = o % 3;
  s.loaded_node = 1;
  s.load = 1.0;  // node 2 at half speed
  s.load_from = 20;
  s.load_until = 60;
  s.rounds = 100;
  BalancerConfig c;
  const ClusterResult res = SimulateCluster(s, c);
  EXPECT_LT(res.objects_per_node[59][1], 10);  // shed during the load
  EXPECT_LT(res.spread[59], 0.25);
  EXPECT_LT(res.final_spread, 0.25);  // and balanced again after it
}

TEST(ClusterSim, SpreadRuleBalancesManyNodesFasterThanTheThesisRule) {
  BalancerConfig thesis, spread;
  spread.rule = Rule::kSpread;
  ClusterScenario s = ClusterScenario::AllOnOne(16, 10, 3);
  s.rounds = 200;
  const ClusterResult a = SimulateCluster(s, thesis), b = SimulateCluster(s, spread);
  ASSERT_GE(b.rounds_to_balance, 0);
  EXPECT_TRUE(a.rounds_to_balance < 0 || b.rounds_to_balance < a.rounds_to_balance);
}

TEST(ClusterSim, SpreadRuleBalancesSixtyFourNodesAndStaysBalanced) {
  // 640 objects at random on 64 nodes of speeds in [0.5, 1.5] with 2 % timing noise: whole
  // objects of about a tenth of a node's time can be placed within the 10 % tolerance, and
  // once there the dead band keeps all but a few of them still.
  BalancerConfig spread;
  spread.rule = Rule::kSpread;
  for (uint64_t seed = 1; seed <= 5; ++seed) {
    ClusterScenario s = ClusterScenario::Random(64, 10, seed);
    s.rounds = 200;
    const ClusterResult r = SimulateCluster(s, spread);
    ASSERT_GE(r.rounds_to_balance, 0) << "seed " << seed;
    EXPECT_LE(r.rounds_to_balance, 30) << "seed " << seed;
    EXPECT_LT(r.moved_after_balance, 640 / 20) << "seed " << seed;  // under 5 % of the objects
    // ... and they refine, not oscillate: no object goes back to a node that held it while the
    // timings stay within move_margin of their true values (about three standard deviations of
    // two smoothed timings); a rarer reading may send one back.
    EXPECT_LE(r.returned_after_balance, 1) << "seed " << seed;
    EXPECT_LE(r.objects_displaced, r.objects_moved);
    EXPECT_LE(r.final_spread, 0.10) << "seed " << seed;
  }
}

TEST(ClusterSim, SpreadRuleBalancesThirtyTwoNodesFromOneWithinTwentyRoundsOnEverySeed) {
  // 320 objects on node 1 of 32 nodes of speeds in [0.5, 1.5]. With the receivers' costs
  // estimated from the nodes' mean object costs, node 1 (which sheds its largest objects first
  // and keeps its smallest) looked up to 2x faster than it is, and objects sent to it later
  // pushed it past the tolerance, where the dead band held it for 40-80 rounds.
  BalancerConfig spread;
  spread.rule = Rule::kSpread;
  for (uint64_t seed = 1; seed <= 20; ++seed) {
    ClusterScenario s = ClusterScenario::AllOnOne(32, 10, seed);
    s.rounds = 150;
    const ClusterResult r = SimulateCluster(s, spread);
    ASSERT_GE(r.rounds_to_balance, 0) << "seed " << seed;
    EXPECT_LE(r.rounds_to_balance, 20) << "seed " << seed;
  }
}

TEST(ClusterSim, SpreadRuleBalancesRecordedStalledRandomScenariosWithinTenRounds) {
  // Two scenarios of bench/balance_sim in which a node sat 0-1 % past the dead band with no
  // receiver that took any of its objects within half the dead band at 1.5x the estimate: 62
  // nodes (seed 5) never balanced in 400 rounds, 25 nodes (seed 14) took 27.
  BalancerConfig spread;
  spread.rule = Rule::kSpread;
  for (const auto& [n, seed] : std::vector<std::pair<int, uint64_t>>{{62, 5}, {25, 14}}) {
    ClusterScenario s = ClusterScenario::Random(n, 10, seed);
    s.rounds = 200;
    const ClusterResult r = SimulateCluster(s, spread);
    ASSERT_GE(r.rounds_to_balance, 0) << n << " nodes, seed " << seed;
    EXPECT_LE(r.rounds_to_balance, 10) << n << " nodes, seed " << seed;
    EXPECT_EQ(r.returned_after_balance, 0) << n << " nodes, seed " << seed;
  }
}

TEST(ClusterSim, SpreadRuleNeverSwapsAnObjectBackAndForthBetweenTwoNodes) {
  // Two like nodes and objects of 1, 1 and 0.6 ms, all on node 1: no assignment is within 10 %
  // (the best is 1.6 / 1.0), and with 2 % timing noise each round any move after the first
  // would only swap which node is the slower. The rule makes the first moves and then none.
  ClusterScenario s;
  s.nodes = 2;
  s.work = {1e-3, 1e-3, 0.6e-3};
  s.owner = {0, 0, 0};
  s.rounds = 400;
  BalancerConfig spread;
  spread.rule = Rule::kSpread;
  const ClusterResult r = SimulateCluster(s, spread);
  EXPECT_LE(r.objects_moved, 2);
  EXPECT_EQ(r.objects_per_node[20], r.objects_per_node[399]);
}

TEST(ClusterSim, WhereTheThesisRuleBalancesTheSpreadRuleIsNoSlowerAndMovesFewerObjectsTwice) {
  // At 3 and 4 nodes both rules balance (from 8 on the thesis rule's share, under half an
  // object, moves nothing more). Summed over five seeds of each kind the spread rule balances in
  // no more rounds, and over the 20 runs it moves fewer objects more than the fewest moves that
  // reach its final assignment (objects_moved - objects_displaced: an object moved twice, or
  // moved and brought back) than the thesis rule, whose N - 2 divisor sheds in many small
  // rounds that overshoot and correct.
  BalancerConfig thesis, spread;
  spread.rule = Rule::kSpread;
  int extra_thesis = 0, extra_spread = 0;
  for (int n : {3, 4}) {
    for (bool all_on_one : {false, true}) {
      int rounds_thesis = 0, rounds_spread = 0;
      const std::string what =
          std::to_string(n) + " nodes" + (all_on_one ? ", all on one" : ", at random");
      for (uint64_t seed = 1; seed <= 5; ++seed) {
        ClusterScenario s = all_on_one ? ClusterScenario::AllOnOne(n, 10, seed)
                                       : ClusterScenario::Random(n, 10, seed);
        s.rounds = 200;
        const ClusterResult a = SimulateCluster(s, thesis), b = SimulateCluster(s, spread);
        ASSERT_GE(a.rounds_to_balance, 0) << what << ", seed " << seed;
        ASSERT_GE(b.rounds_to_balance, 0) << what << ", seed " << seed;
        rounds_thesis += a.rounds_to_balance;
        rounds_spread += b.rounds_to_balance;
        extra_thesis += a.objects_moved - a.objects_displaced;
        extra_spread += b.objects_moved - b.objects_displaced;
      }
      EXPECT_LE(rounds_spread, rounds_thesis) << what;
    }
  }
  EXPECT_LT(extra_spread, extra_thesis);
}

}  // namespace
}  // namespace dsim::balancer
