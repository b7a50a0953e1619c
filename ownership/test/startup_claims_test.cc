#include "ownership/startup_claims.h"

#include <gtest/gtest.h>

namespace dsim::ownership {
namespace {

const Time kT0 = Time() + std::chrono::hours(1);  // a fake clock

// Node `node`'s NodeTiming at `step`, from participant "p<node>".
void Hear(Membership* m, uint32_t node, uint64_t step = 0) {
  TimingSample t;
  t.node = node;
  t.participant = "p" + std::to_string(node);
  t.step = step;
  m->OnTiming(t, kT0, false);
}

const std::vector<uint32_t> kObjects{1, 2, 3, 4, 5, 6};
constexpr uint64_t kWellPast = 8;  // 2 B + 4 with B = 2

// Node 1 claims 1 and 4, node 2 claims 2 and 5, node 3 claims 3 and 6 (id mod 3).
StartupClaims NodeOne() { return StartupClaims(1, kObjects, {1, 4}); }
void ClaimByModThree(StartupClaims* c, uint32_t node) {
  for (uint32_t o : kObjects) {
    if (o % 3 == node % 3) c->OnClaim(node, "p" + std::to_string(node), o);
  }
}

TEST(StartupClaims, RunsOnceEveryObjectIsClaimedByAKnownNode) {
  StartupClaims c = NodeOne();
  Membership m;
  EXPECT_EQ(c.Decide(m, kWellPast, false, true).verdict, StartupVerdict::kWait);
  ClaimByModThree(&c, 2);
  ClaimByModThree(&c, 3);
  // The claims came before the claimants' timings: they do not count yet.
  StartupDecision d = c.Decide(m, kWellPast, false, true);
  EXPECT_EQ(d.verdict, StartupVerdict::kWait);
  EXPECT_EQ(d.unclaimed, (std::vector<uint32_t>{2, 3, 5, 6}));
  Hear(&m, 2);
  d = c.Decide(m, kWellPast, false, true);
  EXPECT_EQ(d.unclaimed, (std::vector<uint32_t>{3, 6}));
  Hear(&m, 3);
  d = c.Decide(m, kWellPast, false, true);
  ASSERT_EQ(d.verdict, StartupVerdict::kRun);
  EXPECT_EQ(d.owners,
            (std::map<uint32_t, uint32_t>{{1, 1}, {2, 2}, {3, 3}, {4, 1}, {5, 2}, {6, 3}}));
  EXPECT_TRUE(d.adopted.empty());
  EXPECT_TRUE(d.overlaps_won.empty());
}

TEST(StartupClaims, AClaimFromAnotherParticipantThanTheNodesTimingDoesNotCount) {
  StartupClaims c = NodeOne();
  Membership m;
  Hear(&m, 2);
  Hear(&m, 3);
  ClaimByModThree(&c, 2);
  for (uint32_t o : {3u, 6u}) c.OnClaim(3, "someone else", o);
  EXPECT_EQ(c.Decide(m, kWellPast, false, true).unclaimed, (std::vector<uint32_t>{3, 6}));
  // The node restarted with a new participant: only its new claims count.
  c.OnClaim(3, "p3", 3);
  EXPECT_EQ(c.Decide(m, kWellPast, false, true).unclaimed, (std::vector<uint32_t>{6}));
}

TEST(StartupClaims, OverlappingListsLeaveTheObjectToTheLowerNodeAndStopTheHigher) {
  Membership m;
  Hear(&m, 1);
  Hear(&m, 3);
  // Node 2 claims object 3 as well as node 3 does.
  StartupClaims two(2, kObjects, {2, 3, 5});
  ClaimByModThree(&two, 1);
  ClaimByModThree(&two, 3);
  StartupDecision d = two.Decide(m, kWellPast, false, true);
  ASSERT_EQ(d.verdict, StartupVerdict::kRun);
  EXPECT_EQ(d.owners.at(3), 2u);
  EXPECT_EQ(d.overlaps_won, (std::vector<std::pair<uint32_t, uint32_t>>{{3, 3}}));

  Membership m3;
  Hear(&m3, 1);
  Hear(&m3, 2);
  StartupClaims three(3, kObjects, {3, 6});
  ClaimByModThree(&three, 1);
  for (uint32_t o : {2u, 3u, 5u}) three.OnClaim(2, "p2", o);
  d = three.Decide(m3, kWellPast, false, true);
  ASSERT_EQ(d.verdict, StartupVerdict::kLostClaim);
  EXPECT_EQ(d.lost_object, 3u);
  EXPECT_EQ(d.lost_to, 2u);
}

TEST(StartupClaims, AClaimOfANodeThatAlreadyRunsHoldsAgainstALowerStartingNode) {
  Membership m;
  Hear(&m, 2);
  Hear(&m, 3, 1);  // node 3 runs: it started with its claim on 4
  StartupClaims c = NodeOne();
  ClaimByModThree(&c, 2);
  ClaimByModThree(&c, 3);
  c.OnClaim(3, "p3", 4);
  const StartupDecision d = c.Decide(m, kWellPast, false, true);
  ASSERT_EQ(d.verdict, StartupVerdict::kLostClaim);
  EXPECT_EQ(d.lost_object, 4u);
  EXPECT_EQ(d.lost_to, 3u);
}

TEST(StartupClaims, APeerWellPastTheStartMakesTheNodeYield) {
  Membership m;
  Hear(&m, 2, kWellPast);  // still within the start: the world may be waiting for this node
  StartupClaims c = NodeOne();
  EXPECT_EQ(c.Decide(m, kWellPast, false, true).verdict, StartupVerdict::kWait);
  Hear(&m, 2, kWellPast + 1);
  const StartupDecision d = c.Decide(m, kWellPast, false, true);
  EXPECT_EQ(d.verdict, StartupVerdict::kYield);
  EXPECT_EQ(d.running_peer, 2u);
  EXPECT_EQ(d.running_step, kWellPast + 1);
}

TEST(StartupClaims, UnclaimedObjectsAreAdoptedByTheCrashRuleOverTheLiveNodesAfterTheWindow) {
  Membership m;
  Hear(&m, 2);
  StartupClaims c = NodeOne();
  ClaimByModThree(&c, 2);
  // Node 3 never came: 3 and 6 are unclaimed.
  EXPECT_EQ(c.Decide(m, kWellPast, false, true).verdict, StartupVerdict::kWait);
  StartupDecision d = c.Decide(m, kWellPast, true, false);
  EXPECT_EQ(d.verdict, StartupVerdict::kMissing);
  EXPECT_EQ(d.unclaimed, (std::vector<uint32_t>{3, 6}));
  d = c.Decide(m, kWellPast, true, true);
  ASSERT_EQ(d.verdict, StartupVerdict::kRun);
  // live = {1, 2}: object 3 -> live[1] = node 2, object 6 -> live[0] = node 1.
  EXPECT_EQ(d.adopted, (std::vector<uint32_t>{6}));
  EXPECT_EQ(d.owners.at(6), 1u);
  EXPECT_EQ(d.owners.at(3), 0u);  // node 2's: this node learns it from its states
}

TEST(StartupClaims, ADeadOrLeavingClaimantsClaimsNoLongerCount) {
  Membership m;
  Hear(&m, 2);
  Hear(&m, 3);
  StartupClaims c = NodeOne();
  ClaimByModThree(&c, 2);
  ClaimByModThree(&c, 3);
  ASSERT_EQ(c.Decide(m, kWellPast, false, true).verdict, StartupVerdict::kRun);
  TimingSample leaving;
  leaving.node = 3;
  leaving.participant = "p3";
  leaving.leaving = true;
  m.OnTiming(leaving, kT0, false);
  EXPECT_EQ(c.Decide(m, kWellPast, false, true).unclaimed, (std::vector<uint32_t>{3, 6}));
}

}  // namespace
}  // namespace dsim::ownership
