#include "ownership/migration.h"

#include <gtest/gtest.h>

namespace dsim::ownership {
namespace {

const Time kT0 = Time() + std::chrono::hours(1);  // a fake clock

void Hear(Membership* m, uint32_t node, Time at) {
  TimingSample t;
  t.node = node;
  t.participant = "p" + std::to_string(node);
  m->OnTiming(t, at, true);
}

balancer::BalancerConfig Config() {
  balancer::BalancerConfig c;
  c.cooldown_steps = 10;
  return c;
}

// Loads for a receiver (node 2) with room: node 1 at 20 ms with 10 objects, node 2 idle.
std::vector<balancer::NodeLoad> Loads() {
  return {{2, 0.002, 1, true, 0.002}, {1, 0.020, 10, true, 0.002}};
}

TEST(Migration, TheHandOverStepLeavesAReceiverBStepsAheadTwoStepsToAnswer) {
  // Offered after step 10 under B = 2: a receiver at most at step 12 has not passed 14.
  EXPECT_EQ(Migration::HandOverStep(10, 2), 14u);
  EXPECT_EQ(Migration::HandOverStep(10, 1), 13u);  // lock-step
}

TEST(Migration, TheSenderHandsOverAnAcceptedObjectAtItsStepAndCoolsDown) {
  ClaimTable claims(1);
  claims.Add({1, 1});
  Membership m;
  Hear(&m, 2, kT0);
  Migration mig(1, Config());
  ASSERT_TRUE(mig.MayOffer(100, false));
  mig.Offered(0, 2, 104, kT0);
  EXPECT_FALSE(mig.MayOffer(100, false));
  mig.OnAnswer(0, true, 1, 2, /*from_receiver=*/true);
  EXPECT_TRUE(mig.Tick(103, After(kT0, 0.1), claims, m, nullptr).empty());
  const auto due = mig.Tick(104, After(kT0, 0.1), claims, m, nullptr);
  ASSERT_EQ(due.size(), 1u);
  EXPECT_EQ(due[0].object, 0);
  EXPECT_EQ(due[0].to, 2u);
  EXPECT_EQ(mig.counts().migrations_out, 1);
  EXPECT_TRUE(mig.InCooldown(113));
  EXPECT_FALSE(mig.InCooldown(114));
  EXPECT_TRUE(mig.offers_out().empty());
}

TEST(Migration, AnAnswerFromAnotherParticipantOrNodeIsIgnoredAndARefusalEndsTheOffer) {
  ClaimTable claims(1);
  claims.Add({1, 1});
  Membership m;
  Hear(&m, 2, kT0);
  Migration mig(1, Config());
  mig.Offered(0, 2, 104, kT0);
  mig.OnAnswer(0, true, 1, 2, /*from_receiver=*/false);
  mig.OnAnswer(0, true, 1, 3, true);
  EXPECT_FALSE(mig.offers_out().at(0).accepted);
  mig.OnAnswer(0, false, 1, 2, true);
  EXPECT_TRUE(mig.offers_out().empty());
  EXPECT_EQ(mig.counts().offers_refused, 1);
}

TEST(Migration, AnUnansweredOfferTimesOutAndAnOfferToADeadReceiverIsVoid) {
  ClaimTable claims(1);
  claims.Add({1, 1});
  claims.Add({1, 1});
  Membership m;
  Hear(&m, 2, kT0);
  Hear(&m, 3, kT0);
  Migration mig(1, Config());
  mig.Offered(0, 2, 104, kT0);
  mig.Offered(1, 3, 104, kT0);
  mig.OnAnswer(1, true, 1, 3, true);
  m.JudgeDeaths(After(kT0, 3), false, false);  // both dead now; node 2 comes back
  Hear(&m, 2, After(kT0, 3));
  EXPECT_TRUE(
      mig.Tick(104, After(kT0, Migration::kOfferTimeoutS - 0.1), claims, m, nullptr).empty());
  EXPECT_EQ(mig.offers_out().count(1), 0u);  // accepted, but its receiver died
  EXPECT_EQ(mig.offers_out().count(0), 1u);
  mig.Tick(104, After(kT0, Migration::kOfferTimeoutS + 0.1), claims, m, nullptr);
  EXPECT_TRUE(mig.offers_out().empty());
}

TEST(Migration, TheReceiverAcceptsWithinItsCapDeclinesUnknownEpochsAndRejectsNonOwners) {
  ClaimTable claims(2);
  claims.Add({1, 4});
  claims.Add({1, 4});
  Migration mig(2, Config());
  const auto loads = [] { return Loads(); };
  OfferIn o{1, 2, 4, 110, 0.002};
  EXPECT_EQ(
      mig.OnOffer(0, {1, 3, 4, 110, 0.002}, claims.Known(0), true, true, true, 100, kT0, loads),
      OfferVerdict::kIgnore);  // to another node
  EXPECT_EQ(
      mig.OnOffer(0, {1, 2, 4, 99, 0.002}, claims.Known(0), true, true, true, 100, kT0, loads),
      OfferVerdict::kIgnore);  // an old offer (history)
  EXPECT_EQ(mig.OnOffer(0, o, claims.Known(0), true, /*open=*/false, true, 100, kT0, loads),
            OfferVerdict::kIgnore);
  EXPECT_EQ(
      mig.OnOffer(0, {1, 2, 5, 110, 0.002}, claims.Known(0), true, true, true, 100, kT0, loads),
      OfferVerdict::kDecline);  // an epoch this node does not know yet
  EXPECT_EQ(
      mig.OnOffer(0, {3, 2, 4, 110, 0.002}, claims.Known(0), true, true, true, 100, kT0, loads),
      OfferVerdict::kReject);  // not the owner
  EXPECT_EQ(mig.OnOffer(0, o, claims.Known(0), /*from_sender=*/false, true, true, 100, kT0, loads),
            OfferVerdict::kReject);
  EXPECT_EQ(mig.OnOffer(0, o, claims.Known(0), true, true, /*willing=*/false, 100, kT0, loads),
            OfferVerdict::kDecline);
  EXPECT_EQ(mig.OnOffer(0, o, claims.Known(0), true, true, true, 100, kT0, loads),
            OfferVerdict::kAccept);
  EXPECT_GT(mig.accepted_cost_s(), 0);
  EXPECT_EQ(mig.expected_in().at(0).from, 1u);
  // A cost far beyond the cap is declined.
  EXPECT_EQ(mig.OnOffer(1, {1, 2, 4, 110, 1.0}, claims.Known(1), true, true, true, 100, kT0, loads),
            OfferVerdict::kDecline);
  EXPECT_EQ(mig.counts().offers_declined, 3);
}

TEST(Migration, TheReceiverWaitsAtTheHandOverStepUntilItComesOrIsOverdue) {
  ClaimTable claims(2);
  claims.Add({1, 4});
  Membership m;
  Hear(&m, 1, kT0);
  Migration mig(2, Config());
  ASSERT_EQ(mig.OnOffer(0, {1, 2, 4, 110, 0.002}, claims.Known(0), true, true, true, 100, kT0,
                        [] { return Loads(); }),
            OfferVerdict::kAccept);
  EXPECT_FALSE(mig.AwaitingHandOver(109, claims));
  EXPECT_TRUE(mig.AwaitingHandOver(110, claims));
  claims.Hold(0, {110, 5});  // the hand-over came
  EXPECT_FALSE(mig.AwaitingHandOver(110, claims));
  claims.ClearHolds();
  std::vector<Migration::Overdue> overdue;
  Hear(&m, 1, After(kT0, 0.5));
  mig.Tick(110, After(kT0, 0.5), claims, m, &overdue);  // due since 0.5 s
  Hear(&m, 1, After(kT0, 2.4));
  mig.Tick(110, After(kT0, 2.4), claims, m, &overdue);
  EXPECT_TRUE(overdue.empty());
  EXPECT_TRUE(mig.AwaitingHandOver(110, claims));
  Hear(&m, 1, After(kT0, 0.5 + Migration::kHandOverWaitS + 0.1));
  mig.Tick(110, After(kT0, 0.5 + Migration::kHandOverWaitS + 0.1), claims, m, &overdue);
  ASSERT_EQ(overdue.size(), 1u);
  EXPECT_EQ(overdue[0].from, 1u);
  EXPECT_FALSE(mig.AwaitingHandOver(110, claims));
}

TEST(Migration, AHandOverWhoseSenderDiesBeforeTheStepStaysWithTheReceiver) {
  // The hand-over from node 1 came (a hold for after step 110) and node 1 dies at once. The
  // receiver installs it at step 110, and crash adoption does not take it: the object's
  // current claim is the receiver's.
  ClaimTable claims(2);
  claims.Add({1, 4});
  Membership m;
  Hear(&m, 1, kT0);
  Migration mig(2, Config());
  ASSERT_EQ(mig.OnOffer(0, {1, 2, 4, 110, 0.002}, claims.Known(0), true, true, true, 100, kT0,
                        [] { return Loads(); }),
            OfferVerdict::kAccept);
  claims.Hold(0, {110, 5});
  ASSERT_EQ(m.JudgeDeaths(After(kT0, 2.5), false, false), std::vector<uint32_t>{1});
  mig.Tick(105, After(kT0, 2.5), claims, m, nullptr);  // the sender is gone: not expected any more
  EXPECT_TRUE(mig.expected_in().empty());
  EXPECT_NE(claims.Current(0).owner, 1u);  // so the adoption of node 1's objects skips it
  EXPECT_EQ(claims.Current(0).owner, 2u);
  const auto due = claims.TakeDue(110);
  ASSERT_EQ(due.size(), 1u);
  mig.Installed(0, 110);
  EXPECT_EQ(mig.counts().migrations_in, 0);  // not counted as a migration: its sender died first
  claims.Move(0, 2, due[0].second.epoch);
  EXPECT_TRUE(claims.Owns(0));
}

}  // namespace
}  // namespace dsim::ownership
