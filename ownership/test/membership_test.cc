#include "ownership/membership.h"

#include <gtest/gtest.h>

namespace dsim::ownership {
namespace {

const Time kT0 = Time() + std::chrono::hours(1);  // a fake clock

TimingSample Timing(uint32_t node, const std::string& participant, uint64_t step,
                    bool leaving = false) {
  TimingSample t;
  t.node = node;
  t.participant = participant;
  t.step = step;
  t.objects = 3;
  t.leaving = leaving;
  return t;
}

TEST(Membership, APeerHeardWhileStartingIsInTheWorldFromTheBeginning) {
  Membership m;
  m.OnTiming(Timing(2, "p2", 0), kT0, /*running=*/false);
  m.OnTiming(Timing(3, "p3", 40), After(kT0, 5), /*running=*/true);
  EXPECT_EQ(m.Find(2)->first_heard, Time::min());
  EXPECT_EQ(m.Find(3)->first_heard, After(kT0, 5));
  EXPECT_EQ(m.LiveNodes(1, true), (std::vector<uint32_t>{1, 2, 3}));
  EXPECT_EQ(m.LiveNodes(1, false), (std::vector<uint32_t>{2, 3}));
  EXPECT_TRUE(m.IsParticipantOf(3, "p3"));
  EXPECT_FALSE(m.IsParticipantOf(3, "p2"));
}

TEST(Membership, ASecondParticipantOfALiveNodeIsADuplicateAndARestartAfterTheLeaseIsNot) {
  Membership m;
  m.OnTiming(Timing(2, "p2", 10), kT0, true);
  EXPECT_TRUE(m.OnTiming(Timing(2, "other", 11), After(kT0, 0.5), true).duplicate_node_id);
  EXPECT_TRUE(m.IsParticipantOf(2, "p2"));
  const TimingOutcome o =
      m.OnTiming(Timing(2, "p2b", 0), After(kT0, Membership::kLeaseS + 0.1), true);
  EXPECT_FALSE(o.duplicate_node_id);
  EXPECT_TRUE(o.restarted);
  EXPECT_TRUE(m.IsParticipantOf(2, "p2b"));
  EXPECT_EQ(m.Find(2)->first_heard, After(kT0, Membership::kLeaseS + 0.1));  // joined anew
  EXPECT_EQ(m.Find(2)->step, 10u);                                           // steps never go back
}

TEST(Membership, DeathNeedsTwoLeasesOfSilenceOrALostLivelinessAndOneLease) {
  Membership m;
  m.OnTiming(Timing(2, "p2", 10), kT0, true);
  m.OnTiming(Timing(3, "p3", 10), kT0, true);
  m.MarkSuspect(3);
  // Just under a lease: a spurious liveliness event kills no one.
  EXPECT_TRUE(m.JudgeDeaths(After(kT0, 0.9 * Membership::kLeaseS), false, false).empty());
  EXPECT_EQ(m.JudgeDeaths(After(kT0, 1.1 * Membership::kLeaseS), false, false),
            std::vector<uint32_t>{3});
  EXPECT_FALSE(m.Live(3));
  EXPECT_TRUE(m.JudgeDeaths(After(kT0, 1.9 * Membership::kLeaseS), false, false).empty());
  EXPECT_EQ(m.JudgeDeaths(After(kT0, 2.1 * Membership::kLeaseS), false, false),
            std::vector<uint32_t>{2});
  EXPECT_TRUE(m.JudgeDeaths(After(kT0, 9), false, false).empty());  // judged once
  // Publishing again after it was declared dead.
  EXPECT_TRUE(m.OnTiming(Timing(2, "p2", 11), After(kT0, 9), true).revived);
  EXPECT_TRUE(m.Live(2));
}

TEST(Membership, EachDeathIsHandledBeforeTheNextPeerIsJudged) {
  // Nodes 2 and 3 fall silent together: when node 2's death is handled (its objects adopted
  // by the survivors), node 3 is still live, as it is on a node that judges it a moment later.
  Membership m;
  m.OnTiming(Timing(2, "p2", 10), kT0, true);
  m.OnTiming(Timing(3, "p3", 10), kT0, true);
  std::vector<std::vector<uint32_t>> live_at_death;
  const auto dead = m.JudgeDeaths(After(kT0, 2.5), false, false, [&](uint32_t, double silent_s) {
    EXPECT_DOUBLE_EQ(silent_s, 2.5);
    live_at_death.push_back(m.LiveNodes(1, true));
  });
  EXPECT_EQ(dead, (std::vector<uint32_t>{2, 3}));
  ASSERT_EQ(live_at_death.size(), 2u);
  EXPECT_EQ(live_at_death[0], (std::vector<uint32_t>{1, 3}));
  EXPECT_EQ(live_at_death[1], (std::vector<uint32_t>{1}));
}

TEST(Membership, NoPeerIsJudgedInTheWakeGraceAndUnheardPeersAreSparedAfterAFreeze) {
  Membership m;
  m.OnTiming(Timing(2, "p2", 10), kT0, true);
  m.OnTiming(Timing(3, "p3", 10), kT0, true);
  m.Find(3)->heard_after_wake = false;
  EXPECT_TRUE(m.JudgeDeaths(After(kT0, 3), /*in_wake_grace=*/true, false).empty());
  EXPECT_EQ(m.JudgeDeaths(After(kT0, 3), false, /*spare_unheard_after_wake=*/true),
            std::vector<uint32_t>{2});
  EXPECT_EQ(m.JudgeDeaths(After(kT0, 3), false, false), std::vector<uint32_t>{3});
}

TEST(Membership, ALeavingPeerIsNoLongerLiveButIsStillJudged) {
  Membership m;
  m.OnTiming(Timing(2, "p2", 10), kT0, true);
  m.OnTiming(Timing(2, "p2", 11, /*leaving=*/true), After(kT0, 0.1), true);
  m.OnTiming(Timing(2, "p2", 12, /*leaving=*/false), After(kT0, 0.2), true);
  EXPECT_TRUE(m.Find(2)->leaving);  // leaving is for good
  EXPECT_FALSE(m.Live(2));
  EXPECT_TRUE(m.Known(2));
  EXPECT_TRUE(m.LiveNodes(1, false).empty());
  EXPECT_EQ(m.JudgeDeaths(After(kT0, 2.5), false, false), std::vector<uint32_t>{2});
}

}  // namespace
}  // namespace dsim::ownership
