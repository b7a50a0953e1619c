#include "ownership/adoption_rule.h"

#include <gtest/gtest.h>

namespace dsim::ownership {
namespace {

const Time kT0 = Time() + std::chrono::hours(1);  // a fake clock

void Hear(Membership* m, uint32_t node, Time at, bool running) {
  TimingSample t;
  t.node = node;
  t.participant = "p" + std::to_string(node);
  m->OnTiming(t, at, running);
}

// One survivor's view: nodes 2 and 4 of the initial partition (heard while starting), node 6
// joined the running world, node 4 dies. `delay`: how much later this survivor hears every
// sample (the network's delay to it).
Membership View(double delay, double joiner_first_heard, double dead_last_heard) {
  Membership m;
  Hear(&m, 2, After(kT0, delay), false);
  Hear(&m, 4, After(kT0, delay), false);
  Hear(&m, 6, After(kT0, joiner_first_heard + delay), true);
  Hear(&m, 2, After(kT0, dead_last_heard + delay), true);
  Hear(&m, 4, After(kT0, dead_last_heard + delay), true);
  // Nodes 2 and 6 are heard on; node 4 is judged dead a lease and more later.
  Hear(&m, 2, After(kT0, dead_last_heard + 1.5 + delay), true);
  Hear(&m, 6, After(kT0, dead_last_heard + 1.5 + delay), true);
  return m;
}

// When the dead node of View(...) is judged.
Time Judged(double dead_last_heard) { return After(kT0, dead_last_heard + 1.6); }

TEST(AdoptionRule, TheSurvivorsAreTheNodesInTheWorldBeforeTheDeadWasLastHeard) {
  // Node 4 last heard at 20 s: the cutoff is 19 s. Node 6 joined at 10 s: a survivor.
  const Membership m = View(0, 10, 20);
  EXPECT_EQ(AdoptionRule::Survivors(m, 4, 1, true, Time::min(), Judged(20)),
            (std::vector<uint32_t>{1, 2, 6}));
  // This node joined at 19.5 s, after the cutoff: it does not adopt.
  EXPECT_EQ(AdoptionRule::Survivors(m, 4, 1, true, After(kT0, 19.5), Judged(20)),
            (std::vector<uint32_t>{2, 6}));
  // This node is leaving (or joining): not among them.
  EXPECT_EQ(AdoptionRule::Survivors(m, 4, 1, false, Time::min(), Judged(20)),
            (std::vector<uint32_t>{2, 6}));
}

TEST(AdoptionRule, ANodeThatJoinedWithinTheNetworkDelayOfTheCutoffIsCountedAlikeByEverySurvivor) {
  // Node 6 first heard 2 ms before and 2 ms after the cutoff (the dead node last heard at
  // 20 s, cutoff 19 s); two survivors hear everything 0 and 40 ms late (a network delay much
  // longer than the margin). Each decides the same for node 6.
  for (double margin : {-0.002, 0.002}) {
    const double joined = 20 - AdoptionRule::kEstablishedS + margin;
    const Membership near = View(0, joined, 20);
    const Membership far = View(0.040, joined, 20);
    const auto a = AdoptionRule::Survivors(near, 4, 1, true, Time::min(), Judged(20));
    const auto b = AdoptionRule::Survivors(far, 4, 1, true, Time::min(), Judged(20.04));
    EXPECT_EQ(a, b) << "margin " << margin;
    const bool six_in = std::find(a.begin(), a.end(), 6u) != a.end();
    EXPECT_EQ(six_in, margin < 0) << "margin " << margin;
    // So every object has one adopter on both.
    for (uint32_t id = 1; id <= 25; ++id)
      EXPECT_EQ(AdoptionRule::Adopter(id, a), AdoptionRule::Adopter(id, b));
  }
}

TEST(AdoptionRule, APeerSilentTooIsNoSurvivorWhicheverDeathIsJudgedFirst) {
  // A cut takes nodes 3 and 4 at 20 s; this node (1) and node 2 remain. Node 4 is judged a
  // moment before node 3 on one node and after it on another: the survivors of each are 1, 2.
  Membership m;
  for (uint32_t n : {2u, 3u, 4u}) Hear(&m, n, kT0, false);
  for (uint32_t n : {2u, 3u, 4u}) Hear(&m, n, After(kT0, 20), true);
  Hear(&m, 2, After(kT0, 21.2), true);
  EXPECT_EQ(AdoptionRule::Survivors(m, 4, 1, true, Time::min(), After(kT0, 21.2)),
            (std::vector<uint32_t>{1, 2}));
  m.Find(4)->alive = false;
  EXPECT_EQ(AdoptionRule::Survivors(m, 3, 1, true, Time::min(), After(kT0, 21.21)),
            (std::vector<uint32_t>{1, 2}));
}

TEST(AdoptionRule, FallsBackToEveryLiveNodeWhenNoneIsEstablished) {
  Membership m;
  Hear(&m, 4, kT0, true);
  Hear(&m, 6, After(kT0, 0.5), true);
  Hear(&m, 4, After(kT0, 0.6), true);
  m.Find(4)->alive = false;  // declared dead
  // Cutoff -0.4 s: nobody was there (this node joined at 0.1 s).
  EXPECT_EQ(AdoptionRule::Survivors(m, 4, 1, true, After(kT0, 0.1), After(kT0, 0.7)),
            (std::vector<uint32_t>{1, 6}));
}

TEST(AdoptionRule, TheAdopterIsTheObjectIdModuloTheSurvivors) {
  const std::vector<uint32_t> s{1, 2, 6};
  EXPECT_EQ(AdoptionRule::Adopter(3, s), 1u);
  EXPECT_EQ(AdoptionRule::Adopter(4, s), 2u);
  EXPECT_EQ(AdoptionRule::Adopter(8, s), 6u);
}

TEST(AdoptionRule, AdoptionNeedsARecentStateUnderTheEpochKnown) {
  const int64_t last = 100'000'000'000;
  const auto s = [](double x) { return static_cast<int64_t>(x * 1e9); };
  EXPECT_TRUE(AdoptionRule::SeenLately(true, 3, 3, last, last - s(2.9)));
  EXPECT_FALSE(
      AdoptionRule::SeenLately(true, 3, 3, last, last - s(AdoptionRule::kAdoptEvidenceS + 0.1)));
  EXPECT_FALSE(AdoptionRule::SeenLately(true, 2, 3, last, last));  // a state of an older claim
  EXPECT_FALSE(AdoptionRule::SeenLately(false, 3, 3, last, last));
}

TEST(AdoptionRule, AnOrphanIsUnpublishedForLongWhileTheWorldAdvancedWellPast) {
  const int64_t b = 2, period = 25;
  const int64_t far = b + AdoptionRule::kOrphanSteps;
  EXPECT_TRUE(AdoptionRule::IsOrphan(AdoptionRule::kOrphanS + 0.1, far, false, b, period));
  EXPECT_FALSE(AdoptionRule::IsOrphan(AdoptionRule::kOrphanS - 0.1, far, false, b, period));
  EXPECT_FALSE(AdoptionRule::IsOrphan(AdoptionRule::kOrphanS + 0.1, far - 1, false, b,
                                      period));  // a stalled world
  // A fixed object is published every `period` steps and gets a second more.
  EXPECT_FALSE(AdoptionRule::IsOrphan(AdoptionRule::kOrphanS + 0.5, far + period, true, b, period));
  EXPECT_FALSE(
      AdoptionRule::IsOrphan(AdoptionRule::kOrphanS + 1.1, far + period - 1, true, b, period));
  EXPECT_TRUE(AdoptionRule::IsOrphan(AdoptionRule::kOrphanS + 1.1, far + period, true, b, period));
  EXPECT_EQ(AdoptionRule::OrphanEpoch(7, 9), 9 + AdoptionRule::kOrphanEpochJump);
  EXPECT_EQ(AdoptionRule::OrphanEpoch(9, 7), 9 + AdoptionRule::kOrphanEpochJump);
}

TEST(AdoptionRule, OnlyTheLowestLiveNodeThatHearsStatesJudgesOrphans) {
  EXPECT_TRUE(AdoptionRule::WatchesOrphans(true, 1, {1, 3}, AdoptionRule::kOrphanS, 0.1));
  EXPECT_FALSE(AdoptionRule::WatchesOrphans(true, 3, {1, 3}, AdoptionRule::kOrphanS, 0.1));
  EXPECT_FALSE(AdoptionRule::WatchesOrphans(true, 1, {1, 3}, AdoptionRule::kOrphanS - 0.1, 0.1));
  EXPECT_FALSE(
      AdoptionRule::WatchesOrphans(true, 1, {1, 3}, 10, AdoptionRule::kDeafS + 0.1));  // deaf
  EXPECT_FALSE(AdoptionRule::WatchesOrphans(false, 1, {1, 3}, 10, 0.1));
}

}  // namespace
}  // namespace dsim::ownership
