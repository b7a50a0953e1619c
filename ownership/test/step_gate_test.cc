#include "ownership/step_gate.h"

#include <gtest/gtest.h>

namespace dsim::ownership {
namespace {

const Time kT0 = Time() + std::chrono::hours(1);  // a fake clock

void Hear(Membership* m, uint32_t node, uint64_t step, Time at, bool leaving = false) {
  TimingSample t;
  t.node = node;
  t.participant = "p" + std::to_string(node);
  t.step = step;
  t.leaving = leaving;
  m->OnTiming(t, at, true);
}

TEST(StepGate, BoundedAsynchronyLetsANodeRunAtMostBStepsAheadOfTheSlowest) {
  const StepGate gate(2, false);
  EXPECT_TRUE(gate.Open(11, 10));   // step 12 is 2 ahead of 10
  EXPECT_FALSE(gate.Open(12, 10));  // step 13 would be 3 ahead
  EXPECT_TRUE(gate.Open(12, StepGate::kNoPeer));
  const StepGate sync(5, true);  // lock-step: B = 1 whatever the bound
  EXPECT_EQ(sync.bound(), 1);
  EXPECT_TRUE(sync.Open(10, 10));
  EXPECT_FALSE(sync.Open(11, 10));
  EXPECT_THROW(StepGate(0, false), std::invalid_argument);
}

TEST(StepGate, TheBoundInForceIsOneInLockStepAndAStartIsWellPastBeyondTwiceIt) {
  EXPECT_EQ(StepGate(3, false).bound(), 3);
  EXPECT_EQ(StepGate(3, true).bound(), 1);
  // A node of a world started together is at most B ahead; twice B and 4 is past that.
  EXPECT_EQ(StepGate(3, false).WellPastStart(), 10u);
  EXPECT_EQ(StepGate(3, true).WellPastStart(), 6u);
  try {
    StepGate(0, false);
    FAIL() << "a bound of 0 was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "the async bound B must be at least 1 step, got 0");
  }
}

TEST(StepGate, TheSlowestPeerIsTheSlowestLiveOneHeardWithinALease) {
  Membership m;
  Hear(&m, 2, 40, kT0);
  Hear(&m, 3, 35, After(kT0, 0.5));
  Hear(&m, 4, 10, After(kT0, 0.6), /*leaving=*/true);  // a leaving node holds no one back
  EXPECT_EQ(StepGate::SlowestPeerStep(m, After(kT0, 0.9)), 35u);
  // Node 3 not heard for more than a lease: stale, it holds no one back.
  EXPECT_EQ(StepGate::SlowestPeerStep(m, After(kT0, 0.5 + Membership::kLeaseS + 0.01)),
            StepGate::kNoPeer);
  Hear(&m, 2, 41, After(kT0, 1.2));
  EXPECT_EQ(StepGate::SlowestPeerStep(m, After(kT0, 1.6)), 41u);
  // After a freeze, a peer not heard since holds no one back either.
  m.Find(2)->heard_after_wake = false;
  EXPECT_EQ(StepGate::SlowestPeerStep(m, After(kT0, 1.6)), StepGate::kNoPeer);
}

TEST(StepGate, LockStepWaitsForTheStateOfTheStepFromLiveOwnersOnly) {
  EXPECT_FALSE(StepGate::RemoteStateReady(20, true, true, 19));
  EXPECT_TRUE(StepGate::RemoteStateReady(20, true, true, 20));
  EXPECT_FALSE(StepGate::RemoteStateReady(20, true, false, 0));
  EXPECT_TRUE(StepGate::RemoteStateReady(20, false, false, 0));  // the owner is gone
}

TEST(StepGate, APeerMoreThanBAheadRanAhead) {
  const StepGate gate(2, false);
  EXPECT_FALSE(gate.RanAhead(52, 50));
  EXPECT_TRUE(gate.RanAhead(53, 50));
}

}  // namespace
}  // namespace dsim::ownership
