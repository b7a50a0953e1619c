#include "ownership/claim_table.h"

#include <gtest/gtest.h>

namespace dsim::ownership {
namespace {

// Node 2's view of one object (index 0).
ClaimTable OneObject(uint32_t me, Claim c) {
  ClaimTable t(me);
  t.Add(c);
  return t;
}

TEST(ClaimOrder, AHigherEpochSupersedesAndUnderOneEpochTheLowerNodeHolds) {
  EXPECT_TRUE(ClaimSupersedes(3, 9, 2, 1));
  EXPECT_FALSE(ClaimSupersedes(2, 1, 3, 9));
  EXPECT_TRUE(ClaimSupersedes(3, 2, 3, 5));
  EXPECT_FALSE(ClaimSupersedes(3, 5, 3, 2));
  EXPECT_FALSE(ClaimSupersedes(3, 2, 3, 2));  // the same claim is no news
  EXPECT_TRUE(ClaimSupersedes(3, 7, 3, 0));   // an owner not known yet: any claimant holds
  EXPECT_FALSE(ClaimSupersedes(3, 0, 3, 7));
}

TEST(ClaimTable, RanksStatesAgainstTheClaimKnown) {
  const ClaimTable t = OneObject(2, {4, 5});
  EXPECT_EQ(t.Rank(0, 4, 4), ClaimRank::kStale);
  EXPECT_EQ(t.Rank(0, 5, 4), ClaimRank::kCurrent);
  EXPECT_EQ(t.Rank(0, 6, 9), ClaimRank::kNewerEpoch);
  EXPECT_EQ(t.Rank(0, 5, 3), ClaimRank::kLowerClaimant);
  EXPECT_EQ(t.Rank(0, 5, 7), ClaimRank::kLosingClaimant);
}

// Two survivors adopted one object under one epoch (they did not see the world alike): nodes
// 3 and 5 both claim epoch 6.
TEST(ClaimTable, TwoClaimsOfOneEpochGoToTheLowerNodeOnTheClaimantThatLoses) {
  ClaimTable five = OneObject(5, {5, 6});  // node 5 adopted it
  EXPECT_TRUE(five.Owns(0));
  ASSERT_EQ(five.Rank(0, 6, 3), ClaimRank::kLowerClaimant);
  EXPECT_TRUE(five.Move(0, 3, 6));  // node 5 must release it
  EXPECT_FALSE(five.Owns(0));
  EXPECT_EQ(five.Current(0).owner, 3u);
}

TEST(ClaimTable, TwoClaimsOfOneEpochGoToTheLowerNodeOnTheClaimantThatHolds) {
  const ClaimTable three = OneObject(3, {3, 6});
  EXPECT_EQ(three.Rank(0, 6, 5), ClaimRank::kLosingClaimant);  // node 5's states are refused
  EXPECT_TRUE(three.Owns(0));
}

TEST(ClaimTable, TwoClaimsOfOneEpochGoToTheLowerNodeOnThirdParties) {
  // Node 7 heard the higher claimant first, then the lower one: it switches; heard the other
  // way round, it keeps the lower one. Either way it ends with node 3.
  ClaimTable a = OneObject(7, {1, 5});
  ASSERT_EQ(a.Rank(0, 6, 5), ClaimRank::kNewerEpoch);
  EXPECT_FALSE(a.Move(0, 5, 6));
  ASSERT_EQ(a.Rank(0, 6, 3), ClaimRank::kLowerClaimant);
  a.Move(0, 3, 6);
  ClaimTable b = OneObject(7, {1, 5});
  ASSERT_EQ(b.Rank(0, 6, 3), ClaimRank::kNewerEpoch);
  b.Move(0, 3, 6);
  EXPECT_EQ(b.Rank(0, 6, 5), ClaimRank::kLosingClaimant);
  EXPECT_EQ(a.Current(0).owner, 3u);
  EXPECT_EQ(b.Current(0).owner, 3u);
  EXPECT_EQ(a.Current(0).epoch, 6u);
}

TEST(ClaimTable, AHandOverWaitingForItsStepCountsAsThisNodesClaim) {
  // Node 4 hands object 0 over to node 2 under epoch 6 after step 100; node 2 is at step 98.
  ClaimTable t = OneObject(2, {4, 5});
  t.Hold(0, {100, 6});
  EXPECT_EQ(t.Current(0).owner, 2u);
  EXPECT_EQ(t.Current(0).epoch, 6u);
  EXPECT_FALSE(t.Owns(0));                        // not integrated before its step
  EXPECT_EQ(t.Rank(0, 5, 4), ClaimRank::kStale);  // the sender's last states under epoch 5
  EXPECT_TRUE(t.TakeDue(99).empty());
  EXPECT_TRUE(t.HasHold(0));
  const auto due = t.TakeDue(100);
  ASSERT_EQ(due.size(), 1u);
  EXPECT_EQ(due[0].first, 0);
  EXPECT_EQ(due[0].second.epoch, 6u);
  EXPECT_FALSE(t.AnyHold());
}

TEST(ClaimTable, TwoClaimsOfOneEpochForAHandOverWaitingForItsStep) {
  // While the hand-over from node 4 to node 2 (epoch 6) waits, node 1 adopts the object under
  // epoch 6 (it took node 4 for dead): node 1 is lower and holds; the hold is dropped.
  ClaimTable t = OneObject(2, {4, 5});
  t.Hold(0, {100, 6});
  EXPECT_EQ(t.Rank(0, 6, 3), ClaimRank::kLosingClaimant);  // node 3's claim loses to the hold
  ASSERT_EQ(t.Rank(0, 6, 1), ClaimRank::kLowerClaimant);
  EXPECT_FALSE(t.Move(0, 1, 6));
  EXPECT_FALSE(t.HasHold(0));
  EXPECT_EQ(t.Current(0).owner, 1u);
  EXPECT_TRUE(t.TakeDue(200).empty());
  // Under a higher node's claim of the same epoch the hold stays, and is installed.
  ClaimTable u = OneObject(2, {4, 5});
  u.Hold(0, {100, 6});
  u.Move(0, 3, 6);
  EXPECT_TRUE(u.HasHold(0));
  EXPECT_EQ(u.Current(0).owner, 2u);
  EXPECT_EQ(u.TakeDue(100).size(), 1u);
}

TEST(ClaimTable, AHoldSupersededBeforeItsStepIsNotInstalled) {
  ClaimTable t = OneObject(2, {4, 5});
  t.Hold(0, {100, 6});
  t.Move(0, 9, 7);  // a later epoch (an adoption) came first
  EXPECT_FALSE(t.HasHold(0));
  t.Hold(0, {100, 6});  // a hold that never superseded the claim known
  const auto due = t.TakeDue(100);
  EXPECT_TRUE(due.empty());
  EXPECT_FALSE(t.AnyHold());
}

}  // namespace
}  // namespace dsim::ownership
