#include "balancer/offload_rule.h"

#include <gtest/gtest.h>

#include <map>
#include <numeric>
#include <set>

#include "test/support/expect_throws.h"

namespace dsim::balancer {
namespace {

std::vector<ObjectCost> Costs(std::vector<double> c) {
  std::vector<ObjectCost> out;
  for (size_t k = 0; k < c.size(); ++k) out.push_back({static_cast<int>(k + 1), c[k], {}, {}});
  return out;
}

std::vector<NodeLoad> Loads(std::vector<double> T) {
  std::vector<NodeLoad> out;
  for (size_t k = 0; k < T.size(); ++k)
    out.push_back({static_cast<uint32_t>(k + 1), T[k], 10, true, 0});
  return out;
}

TEST(ThesisRule, FractionIsEq2_31) {
  // T = (3, 1, 1): T_avg = 5/3, W_1 = (3 - 5/3) / (3 * max(3 - 2, 1)) = 4/9.
  EXPECT_NEAR(ThesisFraction(3, 5.0 / 3, 3), 4.0 / 9, 1e-12);
  // N = 2: the divisor is 1, W = (3 - 2) / 3.
  EXPECT_NEAR(ThesisFraction(3, 2, 2), 1.0 / 3, 1e-12);
  EXPECT_EQ(ThesisFraction(1, 2, 3), 0.0);  // below the average: nothing
  EXPECT_EQ(ThesisFraction(0, 0, 3), 0.0);
}

TEST(ThesisRule, OffloadsOnlyToTheLowestNodeTheFractionOfItsCost) {
  BalancerConfig c;
  const auto t = Decide(1, Loads({3, 1.2, 1}), Costs(std::vector<double>(30, 0.1)), c);
  ASSERT_EQ(t.size(), 1u);
  EXPECT_EQ(t[0].to, 3u);  // the lowest T
  // W = (3 - 5.2/3) / 3 of 3.0 s of object cost, in whole 0.1 s objects.
  const double target = (3 - 5.2 / 3) / 3 * 3.0;
  EXPECT_NEAR(t[0].target_s, target, 1e-12);
  EXPECT_NEAR(t[0].cost_s, target, 0.05 + 1e-12);
}

TEST(ThesisRule, ManyAboveOneBelowDoNotOverloadIt) {
  // Four nodes at 2 s and one at 0.5 s: T_avg = 1.7. Each above-average node sheds
  // (2 - 1.7) / 3 s, so the one receiver gets 0.4 s in all and stays below the average,
  // where without the N - 2 divisor it would get 1.2 s and end at the average at best.
  BalancerConfig c;
  const auto loads = Loads({2, 2, 2, 2, 0.5});
  double to_receiver = 0;
  for (uint32_t n = 1; n <= 4; ++n) {
    const auto t = Decide(n, loads, Costs(std::vector<double>(200, 0.01)), c);
    ASSERT_EQ(t.size(), 1u);
    EXPECT_EQ(t[0].to, 5u);
    to_receiver += t[0].cost_s;
  }
  EXPECT_NEAR(to_receiver, 4 * 0.1, 4 * 0.005 + 1e-9);
  EXPECT_LT(0.5 + to_receiver, 1.7);
  EXPECT_TRUE(Decide(5, loads, Costs({0.1, 0.1}), c).empty());
}

TEST(Rules, EqualTimingsDeadBandAndNodesWithoutObjectsMoveNothing) {
  for (Rule r : {Rule::kThesis, Rule::kSpread}) {
    BalancerConfig c;
    c.rule = r;
    EXPECT_TRUE(Decide(1, Loads({1, 1, 1}), Costs({0.1, 0.2, 0.3}), c).empty()) << RuleName(r);
    // 7.5 % above the average: within the 10 % dead band.
    EXPECT_TRUE(Decide(1, Loads({1.075, 0.975, 0.95}), Costs({0.1, 0.2, 0.3}), c).empty())
        << RuleName(r);
    // A node with no objects offers nothing, and is a receiver for the others.
    EXPECT_TRUE(Decide(3, Loads({2, 1, 0}), {}, c).empty()) << RuleName(r);
    const auto t = Decide(1, Loads({2, 1, 0}), Costs(std::vector<double>(20, 0.1)), c);
    ASSERT_FALSE(t.empty()) << RuleName(r);
    EXPECT_EQ(t[0].to, 3u) << RuleName(r);
    // Alone, or with one object, nothing moves.
    EXPECT_TRUE(Decide(1, Loads({2}), Costs({0.1, 0.2}), c).empty()) << RuleName(r);
    EXPECT_TRUE(Decide(1, Loads({2, 0.5}), Costs({0.1}), c).empty()) << RuleName(r);
  }
}

TEST(Rules, ALeavingNodeReceivesNothing) {
  BalancerConfig c;
  auto loads = Loads({2, 1, 0.5});
  loads[2].can_receive = false;
  const auto t = Decide(1, loads, Costs(std::vector<double>(20, 0.1)), c);
  ASSERT_EQ(t.size(), 1u);
  EXPECT_EQ(t[0].to, 2u);
}

TEST(SpreadRule, ServesSeveralReceiversWithinTheirRooms) {
  // T = (4, 1, 1, 2): T_avg = 2 (speeds unknown: the level is the average). A receiver's room
  // is its deficit, 1. Node 1's excess of 2 s is planned largest room first, ties by node id:
  // 1 to node 2 and 1 to node 3, in objects of 0.1 s, each rounded to whole objects: 10 to
  // each. The 20th leaves node 1 and node 3 both at 2.0 where they were 2.1 and 1.9: the pair
  // ends nearer, so it goes.
  BalancerConfig c;
  c.rule = Rule::kSpread;
  const auto t = Decide(1, Loads({4, 1, 1, 2}), Costs(std::vector<double>(40, 0.1)), c);
  ASSERT_EQ(t.size(), 2u);
  std::map<uint32_t, double> cost;
  for (const auto& x : t) cost[x.to] = x.cost_s;
  ASSERT_EQ(cost.size(), 2u);
  EXPECT_NEAR(cost[2], 1.0, 1e-9);
  EXPECT_NEAR(cost[3], 1.0, 1e-9);
  for (const auto& [to, x] : cost)
    EXPECT_LE(x, 1.0 + 1e-9) << "node " << to;  // never more than a room
  // Node 4 is at the average: it neither sends nor is planned anything.
  EXPECT_TRUE(Decide(4, Loads({4, 1, 1, 2}), Costs(std::vector<double>(20, 0.1)), c).empty());
}

TEST(SpreadRule, AMoveMustBringThePairNearer) {
  // Two nodes at 1.3 and 1.0: the object of 0.3 would leave them at 1.0 and 1.3, as far apart
  // as before, and the one of 1.0 farther: nothing moves.
  BalancerConfig c;
  c.rule = Rule::kSpread;
  EXPECT_TRUE(Decide(1, Loads({1.3, 1.0}), Costs({1.0, 0.3}), c).empty());
}

TEST(ChooseObjects, MatchesTheTargetAndKeepsOneObject) {
  double cost = 0;
  auto ids = ChooseObjects(Costs({5, 3, 2, 1}), 4, 64, &cost);
  EXPECT_DOUBLE_EQ(cost, 4);  // 3 + 1
  EXPECT_EQ(ids, (std::vector<int>{2, 4}));
  ids = ChooseObjects(Costs({5, 3, 2, 1}), 100, 64, &cost);
  EXPECT_EQ(ids.size(), 3u);  // never the last object
  ids = ChooseObjects(Costs({5, 3}), 0.5, 64, &cost);
  EXPECT_TRUE(ids.empty());  // nothing comes nearer 0.5 than nothing
  ids = ChooseObjects(Costs(std::vector<double>(10, 1)), 8, 3, &cost);
  EXPECT_EQ(ids.size(), 3u);  // the offer size cap
  ids = ChooseObjects(Costs({2, 2, 2}), 2.9, 64, &cost);
  EXPECT_DOUBLE_EQ(cost, 2);  // 2 is nearer 2.9 than 4
}

// A row of n like objects, ids 1..n, each next to the one before and after; the first is next
// to an object of node `left`, the last to one of node `right` (0: none).
std::vector<ObjectCost> Row(int n, double cost, uint32_t left, uint32_t right) {
  std::vector<ObjectCost> out = Costs(std::vector<double>(static_cast<size_t>(n), cost));
  for (int k = 0; k < n; ++k) {
    if (k > 0) out[static_cast<size_t>(k)].near_mine.push_back(k);
    if (k + 1 < n) out[static_cast<size_t>(k)].near_mine.push_back(k + 2);
  }
  if (left) out.front().near_nodes.push_back({left, 1});
  if (right) out.back().near_nodes.push_back({right, 1});
  return out;
}

TEST(Locality, TheThesisRuleGivesTheEndOfTheRowNextToTheReceiver) {
  // 30 like objects in a row; node 3, the lowest, lies past its last. The 0.1 s objects that
  // make up the rule's amount are the ones nearest node 3, one after the other: two nodes then
  // test one pair of the row, as before, where a choice by cost alone (ids 1, 2, ...) would
  // have given the far end and added a second.
  BalancerConfig c;
  const auto t = Decide(1, Loads({3, 1.2, 1}), Row(30, 0.1, 2, 3), c);
  ASSERT_EQ(t.size(), 1u);
  EXPECT_EQ(t[0].to, 3u);
  const size_t n = t[0].objects.size();
  ASSERT_GE(n, 5u);
  std::set<int> given(t[0].objects.begin(), t[0].objects.end());
  for (size_t k = 0; k < n; ++k) EXPECT_TRUE(given.count(static_cast<int>(30 - k))) << 30 - k;
  // The amount is unchanged by where the objects lie.
  const auto by_cost = Decide(1, Loads({3, 1.2, 1}), Costs(std::vector<double>(30, 0.1)), c);
  ASSERT_EQ(by_cost.size(), 1u);
  EXPECT_EQ(by_cost[0].objects.size(), n);
}

TEST(Locality, TheSpreadRuleGivesEachReceiverTheEndNextToIt) {
  // Node 1 holds a row of 40 between node 2 (before its first object) and node 3 (after its
  // last): T = (4, 1, 1, 2) plans 1 s to each of 2 and 3. Each gets the objects of its own end,
  // so that node 1 keeps one run in the middle and the row is cut in two places, as before.
  BalancerConfig c;
  c.rule = Rule::kSpread;
  const auto t = Decide(1, Loads({4, 1, 1, 2}), Row(40, 0.1, 2, 3), c);
  ASSERT_EQ(t.size(), 2u);
  std::map<uint32_t, std::set<int>> to;
  for (const auto& x : t) to[x.to].insert(x.objects.begin(), x.objects.end());
  ASSERT_EQ(to[2].size(), 10u);
  ASSERT_EQ(to[3].size(), 10u);
  EXPECT_EQ(*to[2].begin(), 1);
  EXPECT_EQ(*to[2].rbegin(), 10);
  EXPECT_EQ(*to[3].begin(), 31);
  EXPECT_EQ(*to[3].rbegin(), 40);
}

TEST(Locality, ARowWithNoNeighbourOnTheReceiverIsCutOnce) {
  // The receiver is next to none of the row: the objects that go are those with the fewest
  // neighbours left here, an end of the row and then the next one along it, so that the row
  // is cut once (a choice by cost alone would cut it anew for every object).
  BalancerConfig c;
  const auto t = Decide(1, Loads({3, 1.2, 1}), Row(30, 0.1, 0, 0), c);
  ASSERT_EQ(t.size(), 1u);
  std::set<int> given(t[0].objects.begin(), t[0].objects.end());
  ASSERT_GE(given.size(), 2u);
  const int lo = *given.begin(), hi = *given.rbegin();
  EXPECT_EQ(static_cast<size_t>(hi - lo + 1), given.size());  // one run
  EXPECT_TRUE(lo == 1 || hi == 30);                           // at an end
}

TEST(AcceptCap, IsTheDeficitWithSlack) {
  BalancerConfig c;
  EXPECT_NEAR(AcceptCap(2, Loads({3, 1, 2}), c), (2 - 1) * 1.25, 1e-12);
  EXPECT_EQ(AcceptCap(1, Loads({3, 1, 2}), c), 0.0);
  EXPECT_EQ(AcceptCap(9, Loads({3, 1, 2}), c), 0.0);
}

TEST(CostOn, ScalesByTheRelativeCostPerObject) {
  NodeLoad slow{1, 2, 10, true, 0.2}, fast{2, 1, 10, true, 0.1}, unknown{3, 0, 0, true, 0};
  EXPECT_DOUBLE_EQ(CostOn(slow, fast, 0.4), 0.2);
  EXPECT_DOUBLE_EQ(CostOn(slow, unknown, 0.4), 0.4);
}

TEST(CostOn, ScalesBySpeedFactorsWhereBothAreKnown) {
  // Node 1 on a quarter of a core (speed factor 4), node 2 on half a core (2): an object that
  // costs 0.4 s of node 1's time costs 0.2 s of node 2's, whatever their mean object costs say
  // (node 1 kept its smallest objects).
  NodeLoad quarter{1, 2, 10, true, 0.05, 4}, half{2, 1, 10, true, 0.1, 2};
  EXPECT_DOUBLE_EQ(CostOn(quarter, half, 0.4), 0.2);
  half.speed_factor = 0;  // unknown on one side: the mean object costs again
  EXPECT_DOUBLE_EQ(CostOn(quarter, half, 0.4), 0.8);
}

TEST(SpreadRule, ASlowNodeWithCoarseObjectsJustPastTheDeadBandShedsOne) {
  // T = (1.12, 0.88, 1.0), T_avg = 1. Node 1 is twice as slow as the others (speed factor 2)
  // and holds 5 objects of 0.224 s, 0.112 s on a receiver. Sending one to node 2 leaves node 1
  // at 0.896 and node 2 at 0.992: the receiver ends above the sender, but the larger of the two
  // times goes down from 1.12, and node 2 stays below the settle bound even at
  // cost_error_speed_known times the estimate (0.88 + 1.1 x 0.112 = 1.003 <= 1.07).
  BalancerConfig c;
  c.rule = Rule::kSpread;
  std::vector<NodeLoad> loads = {
      {1, 1.12, 5, true, 0.224, 2}, {2, 0.88, 8, true, 0.11, 1}, {3, 1.0, 9, true, 0.111, 1}};
  const auto t = Decide(1, loads, Costs(std::vector<double>(5, 0.224)), c);
  ASSERT_EQ(t.size(), 1u);
  EXPECT_EQ(t[0].to, 2u);
  EXPECT_EQ(t[0].objects.size(), 1u);
  // Nodes 2 and 3 at 0.97 (T_avg 1.02, node 1 still past the offer trigger 1.08 x 1.02):
  // 0.97 + 1.1 x 0.112 = 1.093 > 1.07 x 1.02 = 1.091, so nothing moves (the noise of the
  // receiver's own timing could make it a sender).
  loads[1].iter_s = 0.97;
  loads[2].iter_s = 0.97;
  EXPECT_TRUE(Decide(1, loads, Costs(std::vector<double>(5, 0.224)), c).empty());
}

TEST(SpreadRule, ASenderWhosePlanMovesNothingMakesTheMoveThatLeavesThePairLowest) {
  // T = (1.15, 0.85, 0.90, 1.00), T_avg = 0.975; node 1 (speed factor 2, the others 1) holds 5
  // objects of 0.23, which cost 0.115 on the others. The level (speed-weighted) is
  // (0.575 + 0.85 + 0.90 + 1.00) / (0.5 + 3) = 0.95: node 1's excess, 0.1 of work, all goes to
  // node 2, the receiver with the most room; there one object would leave node 2 (0.965) above
  // what node 1 keeps (0.92): no planned move. Its single move, careful, at 1.1 x the estimate:
  // to node 2 the pair's larger time becomes max(0.85 + 0.115 + 0.0115, 0.92) = 0.9765, to
  // node 3 1.0265, both below the careful bound 1.07 x 0.975 = 1.043: node 2.
  BalancerConfig c;
  c.rule = Rule::kSpread;
  const std::vector<NodeLoad> loads = {{1, 1.15, 5, true, 0.23, 2},
                                       {2, 0.85, 10, true, 0.085, 1},
                                       {3, 0.90, 10, true, 0.09, 1},
                                       {4, 1.00, 10, true, 0.10, 1}};
  const auto t = Decide(1, loads, Costs(std::vector<double>(5, 0.23)), c);
  ASSERT_EQ(t.size(), 1u);
  EXPECT_EQ(t[0].to, 2u);
  EXPECT_EQ(t[0].objects.size(), 1u);
}

// The same, with node 4 a sender too (T 1.10; the level 0.979): matched first (its excess, 0.121
// of work, is the larger), it fills node 2, and node 2 with node 4's share would end, at 1.1 x
// the estimate, at 0.85 + 0.115 + 0.121 + 0.0115 = 1.098, past the careful bound 1.07 x 1.0.
// Node 1's plan to node 3 (0.079) moves nothing (node 3 would end above what node 1 keeps):
// its single move goes to node 3 (1.0265).
TEST(SpreadRule, TheSingleMoveCountsTheOtherSendersShares) {
  BalancerConfig c;
  c.rule = Rule::kSpread;
  const std::vector<NodeLoad> loads = {{1, 1.15, 5, true, 0.23, 2},
                                       {2, 0.85, 10, true, 0.085, 1},
                                       {3, 0.90, 10, true, 0.09, 1},
                                       {4, 1.10, 10, true, 0.11, 1}};
  const auto t = Decide(1, loads, Costs(std::vector<double>(5, 0.23)), c);
  ASSERT_EQ(t.size(), 1u);
  EXPECT_EQ(t[0].to, 3u);
  EXPECT_EQ(t[0].objects.size(), 1u);
}

TEST(SpreadRule, PlansToTheSpeedWeightedLevelAsWork) {
  // The live experiment's start: 30 like objects on node 1 (0.6 of a core, speed factor 1.8,
  // T 13.6 ms), nodes 2 and 3 empty on 0.45 of a core (2.4). An object costs 0.4533 ms on node
  // 1 and 0.6044 on the others. The level: (13.6 / 1.8) / (1 / 1.8 + 2 / 2.4) = 5.44 ms, where
  // node 1 keeps 12 and each receiver has 9 (12 x 0.4533 = 9 x 0.6044 = 5.44): 18 objects in
  // one round, and no receiver ends past the level.
  BalancerConfig c;
  c.rule = Rule::kSpread;
  const std::vector<NodeLoad> loads = {
      {1, 13.6, 30, true, 13.6 / 1.8 / 30, 1.8}, {2, 0, 0, true, 0, 2.4}, {3, 0, 0, true, 0, 2.4}};
  const auto t = Decide(1, loads, Costs(std::vector<double>(30, 13.6 / 30)), c);
  ASSERT_EQ(t.size(), 2u);
  size_t moved = 0;
  for (const auto& x : t) {
    EXPECT_EQ(x.objects.size(), 9u) << "node " << x.to;
    moved += x.objects.size();
  }
  EXPECT_EQ(moved, 18u);
}

TEST(SpreadRule, ANodeBetweenTheOfferTriggerAndTheBandOffersAndOneJustBelowDoesNot) {
  // The offer trigger sits at (1 + offer_at x dead_band) T_avg = 1.08 T_avg, inside the 10 %
  // band: a node at 1.09 is within the tolerance but offers, so that timing noise cannot hide a
  // node just past the band from the rule; one at 1.07 does not.
  BalancerConfig c;
  c.rule = Rule::kSpread;
  std::vector<NodeLoad> loads = {
      {1, 1.09, 10, true, 0.109, 1}, {2, 0.86, 10, true, 0.086, 1}, {3, 1.05, 10, true, 0.105, 1}};
  const auto t = Decide(1, loads, Costs(std::vector<double>(10, 0.109)), c);
  ASSERT_EQ(t.size(), 1u);
  EXPECT_EQ(t[0].to, 2u);
  loads = {
      {1, 1.07, 10, true, 0.107, 1}, {2, 0.88, 10, true, 0.088, 1}, {3, 1.05, 10, true, 0.105, 1}};
  EXPECT_TRUE(Decide(1, loads, Costs(std::vector<double>(10, 0.107)), c).empty());
}

// A stalled configuration recorded in bench/balance_sim (13 nodes at random, seed 9, round 31,
// times and costs in units of the average time): node 3, fast (speed factor 0.746), sits 14 %
// above the average with 12 objects of 0.075-0.108; the receivers with the most room are slow
// (node 8, 2.1x) or only just below the average. Every move left some receiver above half the
// dead band at 1.5x the estimate, so nothing moved for 50 rounds.
std::vector<NodeLoad> StalledLoads() {
  const std::vector<std::pair<double, double>> t_sf = {
      {0.9633, 0.987}, {1.0478, 1.032}, {1.1415, 0.746}, {1.0194, 0.770}, {1.0026, 1.366},
      {1.0139, 1.956}, {0.9656, 0.704}, {0.8696, 1.574}, {1.0221, 0.731}, {0.9814, 1.901},
      {0.9903, 1.257}, {0.9842, 0.998}, {0.9983, 1.209}};
  std::vector<NodeLoad> out;
  for (size_t k = 0; k < t_sf.size(); ++k)
    out.push_back({static_cast<uint32_t>(k + 1), t_sf[k].first, 12, true, t_sf[k].first / 12,
                   t_sf[k].second});
  return out;
}

std::vector<ObjectCost> StalledObjects() {
  return Costs({0.0752, 0.0985, 0.0917, 0.0938, 0.0929, 0.1076, 0.0769, 0.1018, 0.1025, 0.0751,
                0.0931, 0.0985});
}

TEST(SpreadRule, ARecordedStalledSenderJustPastTheBandMovesWithinTheBounds) {
  // Node 3 at 1.14 x the average, just past the dead band: a marginal sender, whose every move
  // is careful (ReceiverMayTake). It moves (once it moved nothing for hundreds of rounds), and
  // each receiver ends below the settle bound at cost_error_speed_known times the estimate
  // (no sender even then) and move_margin dead bands below the sender's time.
  BalancerConfig c;
  c.rule = Rule::kSpread;
  const std::vector<NodeLoad> loads = StalledLoads();
  const std::vector<ObjectCost> mine = StalledObjects();
  double avg = 0;
  for (const auto& n : loads) avg += n.iter_s / static_cast<double>(loads.size());
  const auto t = Decide(3, loads, mine, c);
  ASSERT_FALSE(t.empty());
  const NodeLoad& self = loads[2];
  const double err = c.cost_error_speed_known;
  const double settle = 1 + c.settle_at * c.dead_band, margin = c.move_margin * c.dead_band;
  double shed = 0;
  for (const auto& x : t) {
    const NodeLoad& to = loads[x.to - 1];
    const double there = CostOn(self, to, x.cost_s);
    EXPECT_LE(to.iter_s + err * there, settle * avg + 1e-12) << "to node " << x.to;
    EXPECT_LE(to.iter_s + err * there, self.iter_s - margin * avg + 1e-12) << "to node " << x.to;
    shed += x.cost_s;
  }
  EXPECT_LT(self.iter_s - shed, 1.10 * avg);  // the sender is within the band after it
  EXPECT_GT(self.iter_s - shed, 0.90 * avg);  // and did not shed past it
}

TEST(SpreadRule, NoMoveOnlySwapsWhichOfTwoNodesIsTheSlower) {
  // Two like nodes, T = (1.6, 1.0): either object of node 1 (1.0 or 0.6) would leave node 2 at
  // or above node 1's present time at 1.5x the estimate, so the larger of the two times would
  // not go down: nothing moves, and nothing can come back the next round.
  BalancerConfig c;
  c.rule = Rule::kSpread;
  std::vector<NodeLoad> loads = {{1, 1.6, 2, true, 0.8, 1}, {2, 1.0, 1, true, 1.0, 1}};
  EXPECT_TRUE(Decide(1, loads, Costs({1.0, 0.6}), c).empty());
  EXPECT_TRUE(Decide(2, loads, Costs({1.0}), c).empty());
  // With a third object of 0.1 the move of it lowers the pair's larger time: it goes.
  loads[0].iter_s = 1.7;
  loads[0].objects = 3;
  const auto t = Decide(1, loads, Costs({1.0, 0.6, 0.1}), c);
  ASSERT_EQ(t.size(), 1u);
  EXPECT_EQ(t[0].objects, (std::vector<int>{3}));
}

TEST(Config, ParsesRulesAndRejectsBadParameters) {
  EXPECT_EQ(ParseRule("thesis"), Rule::kThesis);
  EXPECT_EQ(ParseRule("spread"), Rule::kSpread);
  DSIM_EXPECT_THROWS_MESSAGE(ParseRule("magic"), std::invalid_argument,
                             "must be thesis or spread, got 'magic'");
  BalancerConfig c;
  c.dead_band = -1;
  DSIM_EXPECT_THROWS_MESSAGE(c.Validate(), std::invalid_argument,
                             R"(dead_band must be in \[0, 1\))");
  c = BalancerConfig();
  c.spread_gain = 0;
  DSIM_EXPECT_THROWS_MESSAGE(c.Validate(), std::invalid_argument,
                             R"(spread_gain must be in \(0, 1\])");
  c = BalancerConfig();
  c.settle_at = c.offer_at + 0.05;  // a receiver settled above the trigger would offer next
  DSIM_EXPECT_THROWS_MESSAGE(c.Validate(), std::invalid_argument,
                             R"(settle_at must be in \(0, offer_at\])");
  c = BalancerConfig();
  c.move_margin = 0;
  DSIM_EXPECT_THROWS_MESSAGE(c.Validate(), std::invalid_argument,
                             R"(move_margin must be in \(0, 1\])");
}

}  // namespace
}  // namespace dsim::balancer
