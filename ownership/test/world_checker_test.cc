#include "ownership/world_checker.h"

#include <gtest/gtest.h>

#include <limits>

#include "common/claim_order.h"

namespace dsim {
namespace {

ObservedState State(uint32_t id, uint32_t owner, uint32_t epoch, uint64_t step, double t) {
  ObservedState s;
  s.object_id = id;
  s.owner = owner;
  s.epoch = epoch;
  s.step = step;
  s.source_t = t;
  s.receive_t = t + 0.002;
  s.position = {0, 0, 1};
  return s;
}

TEST(WorldChecker, OneOwnerPublishingSteadilyIsClean) {
  WorldChecker c({}, {1, 2}, 0.0);
  for (int k = 0; k < 100; ++k) {
    c.OnState(State(1, 1, 1, k, 0.01 * k));
    c.OnState(State(2, 2, 1, k, 0.01 * k));
    c.Tick(0.01 * k);
  }
  EXPECT_EQ(c.report().states_checked, 200);
  EXPECT_TRUE(c.report().lost.empty());
  EXPECT_TRUE(c.report().duplicated.empty());
  EXPECT_EQ(c.report().states_invalid, 0);
}

TEST(WorldChecker, AnObjectSilentForLongerThanTheGapIsLostOnce) {
  WorldCheckerConfig cfg;
  cfg.max_gap_s = 1.0;
  WorldChecker c(cfg, {1, 2}, 0.0);
  c.OnState(State(1, 1, 1, 1, 0.0));
  c.OnState(State(2, 1, 1, 1, 0.0));
  for (double t = 0.1; t < 3.0; t += 0.1) {
    c.OnState(State(1, 1, 1, 1, t));  // object 2 goes silent at t = 0
    c.Tick(t);
  }
  EXPECT_EQ(c.report().lost, (std::set<uint32_t>{2}));
  EXPECT_EQ(c.report().findings.size(), 1u);
}

TEST(WorldChecker, AnObjectNeverSeenIsLost) {
  WorldCheckerConfig cfg;
  cfg.max_gap_s = 1.0;
  WorldChecker c(cfg, {7}, 10.0);
  c.Tick(10.9);
  EXPECT_TRUE(c.report().lost.empty());
  c.Tick(11.1);
  EXPECT_EQ(c.report().lost.count(7), 1u);
}

TEST(ClaimOrder, NewerEpochFirstThenTheLowerNode) {
  EXPECT_TRUE(ClaimSupersedes(4, 9, 3, 2));
  EXPECT_FALSE(ClaimSupersedes(3, 2, 4, 9));
  EXPECT_TRUE(ClaimSupersedes(3, 2, 3, 9));  // one epoch, two claimants: the lower node's holds
  EXPECT_FALSE(ClaimSupersedes(3, 9, 3, 2));
  EXPECT_FALSE(ClaimSupersedes(3, 2, 3, 2));  // the same claim
  EXPECT_TRUE(ClaimSupersedes(3, 9, 3, 0));   // an owner not known yet
  EXPECT_FALSE(ClaimSupersedes(3, 0, 3, 9));
}

TEST(WorldChecker, TwoClaimsOfOneEpochResolvedInTheGraceAreAConflictNotADuplicate) {
  WorldChecker c({}, {1}, 0.0);
  for (int k = 0; k < 10; ++k) c.OnState(State(1, 5, 2, k, 0.01 * k));
  // Node 5 dies. Nodes 9 and 4 both adopt the object under epoch 3; node 9 is heard first.
  c.OnOwnership(1, 5, 5, 9, 3, 2.0);
  c.OnState(State(1, 9, 3, 11, 2.0));
  c.OnOwnership(1, 5, 5, 4, 3, 2.004);
  c.OnState(State(1, 4, 3, 11, 2.004));
  c.OnState(State(1, 9, 3, 12, 2.01));  // node 9 has not heard node 4 yet
  for (int k = 12; k < 30; ++k) c.OnState(State(1, 4, 3, k, 2.0 + 0.01 * k));
  // A higher node's claim that comes after the lower one's loses at once.
  c.OnOwnership(1, 5, 5, 7, 3, 2.1);
  c.Tick(2.3);
  EXPECT_TRUE(c.report().duplicated.empty());
  EXPECT_TRUE(c.report().lost.empty());
  EXPECT_EQ(c.report().claim_conflicts, 1);
  ASSERT_EQ(c.report().conflicts.size(), 1u);
  EXPECT_NE(c.report().conflicts[0].find("node 4 holds it"), std::string::npos);
  EXPECT_EQ(c.report().stale_states, 1);
  // One adoption, timed from the dead owner's last state to the first state under epoch 3.
  ASSERT_EQ(c.report().adoption_s.size(), 1u);
  EXPECT_NEAR(c.report().adoption_s[0], 2.0 - 0.09, 1e-9);
}

TEST(WorldChecker, TheLosingClaimantStillPublishingAfterTheGraceIsADuplicate) {
  WorldCheckerConfig cfg;
  cfg.stale_grace_s = 0.5;
  WorldChecker c(cfg, {1}, 0.0);
  c.OnState(State(1, 9, 3, 10, 0.0));
  c.OnState(State(1, 4, 3, 10, 0.01));  // node 4 holds epoch 3 from now on
  c.OnState(State(1, 9, 3, 50, 0.4));
  EXPECT_TRUE(c.report().duplicated.empty());
  c.OnState(State(1, 9, 3, 60, 0.6));  // node 9 never gave it up
  EXPECT_EQ(c.report().duplicated.count(1), 1u);
  // A higher node that claims a lower node's current epoch is as much a duplicate.
  WorldChecker d(cfg, {1}, 0.0);
  d.OnState(State(1, 4, 3, 10, 0.0));
  d.OnState(State(1, 9, 3, 70, 0.7));
  EXPECT_EQ(d.report().duplicated.count(1), 1u);
}

TEST(WorldChecker, AdoptionWithLateInFlightStatesIsCleanAndTimed) {
  WorldChecker c({}, {1}, 0.0);
  for (int k = 0; k < 10; ++k) c.OnState(State(1, 1, 1, k, 0.01 * k));  // last at 0.09 (+2 ms)
  // Node 1 dies; node 2 adopts 2 s later.
  c.OnOwnership(1, 5, 1, 2, 2, 2.09);
  ObservedState late = State(1, 1, 1, 10, 0.095);  // written before the adoption, delivered now
  late.receive_t = 2.1;
  c.OnState(late);
  c.OnState(State(1, 2, 2, 11, 2.1));
  ASSERT_EQ(c.report().adoption_s.size(), 1u);
  EXPECT_NEAR(c.report().adoption_s[0], 2.1 - 0.09, 1e-9);
  EXPECT_TRUE(c.report().duplicated.empty());
  EXPECT_EQ(c.report().stale_states, 1);
}

TEST(WorldChecker, AdoptionTimedWhenItsStateArrivesBeforeItsOwnershipMessage) {
  WorldChecker c({}, {1}, 0.0);
  c.OnState(State(1, 1, 1, 0, 1.0));
  c.OnState(State(1, 2, 2, 1, 3.0));
  c.OnOwnership(1, 5, 1, 2, 2, 3.01);
  ASSERT_EQ(c.report().adoption_s.size(), 1u);
  EXPECT_NEAR(c.report().adoption_s[0], 2.0, 1e-9);
}

TEST(WorldChecker, AnOldOwnerStillWritingAfterTheGraceIsADuplicate) {
  WorldCheckerConfig cfg;
  cfg.stale_grace_s = 0.5;
  WorldChecker c(cfg, {1}, 0.0);
  c.OnState(State(1, 1, 1, 0, 0.0));
  c.OnOwnership(1, 4, 1, 2, 2, 1.0);  // handed over to node 2
  c.OnState(State(1, 2, 2, 1, 1.0));
  c.OnState(State(1, 1, 1, 1, 1.4));  // within the grace: in flight
  EXPECT_TRUE(c.report().duplicated.empty());
  c.OnState(State(1, 1, 1, 2, 1.6));  // written 0.6 s after: node 1 kept simulating it
  EXPECT_EQ(c.report().duplicated.count(1), 1u);
  EXPECT_TRUE(c.report().adoption_s.empty());  // a hand-over is not an adoption
}

TEST(WorldChecker, NonFiniteAndOutOfBoundsStatesAreInvalid) {
  WorldCheckerConfig cfg;
  cfg.bounds_min = {-1, -1, -1};
  cfg.bounds_max = {1, 1, 1};
  WorldChecker c(cfg, {1, 2}, 0.0);
  ObservedState a = State(1, 1, 1, 0, 0.0);
  a.finite = false;
  c.OnState(a);
  ObservedState b = State(2, 1, 1, 0, 0.0);
  b.position = {0, 0, 1.5};
  c.OnState(b);
  ObservedState n = State(2, 1, 1, 1, 0.0);
  n.position.x() = std::numeric_limits<double>::quiet_NaN();
  c.OnState(n);
  EXPECT_EQ(c.report().states_invalid, 3);
  EXPECT_EQ(c.report().invalid_objects, (std::set<uint32_t>{1, 2}));
}

}  // namespace
}  // namespace dsim
