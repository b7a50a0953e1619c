#include "ownership/quorum_guard.h"

#include <gtest/gtest.h>

#include <map>
#include <set>

namespace dsim::ownership {
namespace {

const Time kT0 = Time() + std::chrono::hours(1);  // a fake clock

// A world of nodes 1..n and who hears whom, as node `me` learns it from the NodeTimings.
class Net {
 public:
  Net(uint32_t me, uint32_t n) : me_(me), n_(n), m_(me) {
    for (uint32_t a = 1; a <= n; ++a)
      for (uint32_t b = 1; b <= n; ++b) hears_[a].insert(b);
  }
  // a no longer hears b.
  void Cut(uint32_t a, uint32_t b) { hears_[a].erase(b); }
  void CutBoth(uint32_t a, uint32_t b) {
    Cut(a, b);
    Cut(b, a);
  }
  void Heal() {
    for (uint32_t a = 1; a <= n_; ++a)
      for (uint32_t b = 1; b <= n_; ++b) hears_[a].insert(b);
  }
  // Every node that `me` hears publishes at t; the others' timings do not arrive.
  void Publish(Time t, std::map<uint32_t, uint64_t> steps = {}, std::set<uint32_t> yielded = {},
               std::map<uint32_t, std::vector<uint32_t>> members = {}) {
    for (uint32_t a = 1; a <= n_; ++a) {
      if (a == me_ || !hears_[me_].count(a)) continue;
      TimingSample s;
      s.node = a;
      s.participant = "p" + std::to_string(a);
      s.step = steps.count(a) ? steps[a] : 100;
      s.yielded = yielded.count(a) > 0;
      for (uint32_t b : hears_[a])
        if (b != a) s.hears.push_back(b);
      if (members.count(a)) {
        s.members = members[a];
      } else {
        for (uint32_t b = 1; b <= n_; ++b) s.members.push_back(b);
      }
      m_.OnTiming(s, t, true);
    }
  }
  Membership& m() { return m_; }

 private:
  uint32_t me_, n_;
  Membership m_;
  std::map<uint32_t, std::set<uint32_t>> hears_;
};

TEST(QuorumGuard, MoreThanHalfOrHalfWithTheLowestIdIsAQuorum) {
  const std::vector<uint32_t> four = {1, 2, 3, 4};
  EXPECT_TRUE(QuorumGuard::IsQuorum(four, {1, 2, 3}));
  EXPECT_TRUE(QuorumGuard::IsQuorum(four, {2, 3, 4}));
  EXPECT_TRUE(QuorumGuard::IsQuorum(four, {1, 2}));   // the tie: the side with node 1
  EXPECT_FALSE(QuorumGuard::IsQuorum(four, {3, 4}));  // the other side of it
  EXPECT_FALSE(QuorumGuard::IsQuorum(four, {1}));
  EXPECT_FALSE(QuorumGuard::IsQuorum(four, {2}));
  EXPECT_TRUE(QuorumGuard::IsQuorum({5}, {5}));  // a world of one
  EXPECT_TRUE(QuorumGuard::IsQuorum({2, 7}, {2}));
  EXPECT_FALSE(QuorumGuard::IsQuorum({2, 7}, {7}));
  EXPECT_FALSE(QuorumGuard::IsQuorum({1, 2, 3}, {3}));
  // Two disjoint sides of one membership never both hold a quorum.
  for (uint32_t mask = 1; mask < 15; ++mask) {
    std::vector<uint32_t> a, b;
    for (uint32_t n = 1; n <= 4; ++n) (mask >> (n - 1) & 1 ? a : b).push_back(n);
    EXPECT_FALSE(QuorumGuard::IsQuorum(four, a) && QuorumGuard::IsQuorum(four, b)) << mask;
  }
}

TEST(QuorumGuard, TheMinoritySideOfATwoTwoCutYieldsWithinTheHearingWindow) {
  for (uint32_t me : {1u, 2u, 3u, 4u}) {
    Net net(me, 4);
    QuorumGuard g;
    net.Publish(kT0);
    ASSERT_EQ(g.Check(&net.m(), kT0), QuorumVerdict::kHold) << me;
    for (uint32_t a : {1u, 2u})
      for (uint32_t b : {3u, 4u}) net.CutBoth(a, b);
    // Timings every 100 ms; the other side's stop coming.
    for (double t = 0.1; t <= 0.4 + 1e-9; t += 0.1) net.Publish(After(kT0, t));
    EXPECT_EQ(g.Check(&net.m(), After(kT0, 0.45)), QuorumVerdict::kHold) << me;
    net.Publish(After(kT0, 0.5));
    const QuorumVerdict v = g.Check(&net.m(), After(kT0, 0.55));
    EXPECT_EQ(v, me <= 2 ? QuorumVerdict::kHold : QuorumVerdict::kYield) << me;
    EXPECT_EQ(g.yielded(), me > 2);
  }
}

TEST(QuorumGuard, TheHigherNodeOfAOneWayCutYieldsAndTheLowerGoesOn) {
  // Node 3 hears node 1, node 1 no longer hears node 3; 2 and 4 hear everyone.
  for (uint32_t me : {1u, 3u}) {
    Net net(me, 4);
    QuorumGuard g;
    net.Publish(kT0);
    net.Cut(1, 3);
    net.Publish(After(kT0, 0.6));
    EXPECT_EQ(g.Check(&net.m(), After(kT0, 0.6)), QuorumVerdict::kHold) << me;
    net.Publish(After(kT0, 0.7));
    EXPECT_EQ(g.Check(&net.m(), After(kT0, 0.7)), QuorumVerdict::kHold) << me;
    net.Publish(After(kT0, 0.9));
    const QuorumVerdict v = g.Check(&net.m(), After(kT0, 0.9));
    EXPECT_EQ(v, me == 3 ? QuorumVerdict::kYield : QuorumVerdict::kHold) << me;
    if (me == 3) {
      EXPECT_EQ(g.last_view().cut_from_lower, 1u);
    }
  }
}

TEST(QuorumGuard, ALowerPeerThatDiedIsNoCutEvenWhileTheOthersStillListIt) {
  // Node 1 stops; node 3's peers list it in their NodeTimings for up to a period longer.
  Net net(3, 4);
  QuorumGuard g;
  net.Publish(kT0);
  net.Cut(3, 1);  // node 3 hears node 1 no more ...
  for (double t = 0.1; t <= 0.5 + 1e-9; t += 0.1) net.Publish(After(kT0, t));
  EXPECT_EQ(g.Check(&net.m(), After(kT0, 0.55)), QuorumVerdict::kHold);
  EXPECT_EQ(g.last_view().cut_from_lower, 1u);
  net.Cut(2, 1);  // ... and the others not either, a period later: it is gone
  net.Cut(4, 1);
  net.Publish(After(kT0, 0.65));
  EXPECT_EQ(g.Check(&net.m(), After(kT0, 0.7)), QuorumVerdict::kHold);
  EXPECT_EQ(g.last_view().cut_from_lower, 0u);
  net.Publish(After(kT0, 1.15));
  EXPECT_EQ(g.Check(&net.m(), After(kT0, 1.2)), QuorumVerdict::kHold);
}

TEST(QuorumGuard, AYieldEndsByGoingOnUnlessAPeerLeftItOutOfItsMembers) {
  for (int declared : {0, 1, 2}) {
    Net net(4, 4);
    QuorumGuard g;
    net.Publish(kT0);
    for (uint32_t a : {1u, 2u, 3u}) net.CutBoth(a, 4);
    net.Publish(After(kT0, 0.6));
    ASSERT_EQ(g.Check(&net.m(), After(kT0, 0.6)), QuorumVerdict::kYield);
    net.Publish(After(kT0, 3));
    EXPECT_EQ(g.Check(&net.m(), After(kT0, 3)), QuorumVerdict::kStay);
    net.Heal();
    if (declared == 0) {
      net.Publish(After(kT0, 5), {{1, 101}, {2, 102}, {3, 100}});  // they waited for node 4
    } else if (declared == 1) {
      net.Publish(After(kT0, 5), {{1, 400}, {2, 400}, {3, 400}});  // they ran on, counting it
    } else {
      // Its members leave node 4 out (it was declared dead), whatever the steps say.
      net.Publish(After(kT0, 5), {}, {}, {{2, {1, 2, 3}}});
    }
    const QuorumVerdict v = g.Check(&net.m(), After(kT0, 5));
    // Running ahead is no evidence (the gate does not wait for a peer it does not hear).
    EXPECT_EQ(v, declared == 2 ? QuorumVerdict::kRejoin : QuorumVerdict::kGoOn) << declared;
    EXPECT_EQ(g.yielded(), declared == 2);  // until the node has joined anew
    g.Reset();
    EXPECT_FALSE(g.yielded());
  }
}

TEST(QuorumGuard, WhenEveryNodeYieldedTheyAllGoOnAfterTheHeal) {
  // {1} | {2} | {3,4}: nobody holds a quorum, nobody adopts; after the heal every peer is
  // yielded and none ran ahead.
  Net net(3, 4);
  QuorumGuard g;
  net.Publish(kT0);
  for (uint32_t a : {1u, 2u}) {
    for (uint32_t b = 1; b <= 4; ++b)
      if (a != b) net.CutBoth(a, b);
  }
  net.Publish(After(kT0, 0.6), {}, {4});
  ASSERT_EQ(g.Check(&net.m(), After(kT0, 0.6)), QuorumVerdict::kYield);
  net.Heal();
  net.Publish(After(kT0, 10), {{1, 99}, {2, 101}, {4, 100}}, {1, 2, 4});
  EXPECT_EQ(g.Check(&net.m(), After(kT0, 10)), QuorumVerdict::kGoOn);
}

TEST(QuorumGuard, ADeferredCheckHoldsWhileItHearsAQuorumAndOffNeverYields) {
  // Node 2 has just joined: node 1 publishes, but its NodeTimings do not list node 2 yet.
  Net net(2, 2);
  net.Cut(1, 2);
  net.Publish(kT0);
  QuorumGuard deferred;
  deferred.Defer(After(kT0, 2));
  EXPECT_EQ(deferred.Check(&net.m(), After(kT0, 0.1)), QuorumVerdict::kHold);
  EXPECT_FALSE(deferred.last_view().quorum);
  EXPECT_TRUE(deferred.last_view().hears_quorum);
  // Cut both ways: node 2 no longer hears node 1 either; deferred or not, it yields once
  // node 1 is unheard for kHearS.
  net.Cut(2, 1);
  net.Publish(After(kT0, 0.3));
  EXPECT_EQ(deferred.Check(&net.m(), After(kT0, 0.45)), QuorumVerdict::kHold);
  EXPECT_EQ(deferred.Check(&net.m(), After(kT0, 0.55)), QuorumVerdict::kYield);
  QuorumGuard off;
  off.Enable(false);
  EXPECT_EQ(off.Check(&net.m(), After(kT0, 2.1)), QuorumVerdict::kDisabled);
  EXPECT_FALSE(off.yielded());
  EXPECT_TRUE(off.MayJudge(net.m(), After(kT0, 2.1)));
}

TEST(QuorumGuard, ANodeThatJoinsDuringACutYieldsAtOnceAndItsJoinJudgesNoOne) {
  // {1,2} | {3,4} while node 3 joins anew: it hears node 4 only. Joining, it runs no check,
  // and may not declare nodes 1 and 2 dead, which their silence alone would: its members
  // would shrink to {3, 4}, a quorum of what is left, while nodes 1 and 2 run on.
  Net net(3, 4);
  QuorumGuard g;
  net.Publish(kT0);
  EXPECT_TRUE(g.MayJudge(net.m(), kT0));
  for (uint32_t a : {1u, 2u})
    for (uint32_t b : {3u, 4u}) net.CutBoth(a, b);
  for (double t = 0.1; t <= 2.5 + 1e-9; t += 0.1) net.Publish(After(kT0, t));
  const Time now = After(kT0, 2.5);
  EXPECT_FALSE(g.MayJudge(net.m(), now));
  Membership copy = net.m();
  EXPECT_EQ(copy.JudgeDeaths(now, false, false), (std::vector<uint32_t>{1, 2}));
  // Joined (a peer heard, node 4), it holds only while it hears a quorum: it yields at once.
  g.Defer(After(now, Membership::kHearS));
  EXPECT_EQ(g.Check(&net.m(), now), QuorumVerdict::kYield);
}

TEST(Membership, ASilentPeerThatAConnectedPeerStillHearsIsNotDead) {
  // Node 1 no longer hears node 3 (a one-way or single-link cut); 2 and 4 do.
  Net net(1, 4);
  net.Publish(kT0);
  net.Cut(1, 3);
  for (double t = 0.1; t <= 3 + 1e-9; t += 0.1) net.Publish(After(kT0, t));
  EXPECT_TRUE(net.m().JudgeDeaths(After(kT0, 3), false, false).empty());
  // Once they declared it dead (their members leave it out), node 1 does too.
  net.Publish(After(kT0, 3.1), {}, {}, {{2, {1, 2, 4}}, {4, {1, 2, 4}}});
  EXPECT_EQ(net.m().JudgeDeaths(After(kT0, 3.1), false, false), std::vector<uint32_t>{3});
}

TEST(Membership, SilenceSeenWhileYieldedCountsForNothing) {
  Net net(1, 3);
  net.Publish(kT0);
  net.CutBoth(1, 3);
  net.CutBoth(2, 3);
  net.Publish(After(kT0, 10));
  net.m().RestartWatch(After(kT0, 10));  // this node was yielded until now
  EXPECT_TRUE(net.m().JudgeDeaths(After(kT0, 10.5), false, false).empty());
  EXPECT_TRUE(net.m().JudgeDeaths(After(kT0, 11.9), false, false).empty());
  net.Publish(After(kT0, 11.9));
  EXPECT_EQ(net.m().JudgeDeaths(After(kT0, 12.1), false, false), std::vector<uint32_t>{3});
}

TEST(Membership, AYieldedPeerIsDeadAfterItWasWatchedYieldedForALease) {
  Net net(1, 3);
  net.Publish(kT0);
  for (double t = 0.1; t <= 0.9 + 1e-9; t += 0.1) net.Publish(After(kT0, t), {}, {3});
  EXPECT_TRUE(net.m().JudgeDeaths(After(kT0, 0.9), false, false).empty());
  net.Publish(After(kT0, 1.2), {}, {3});
  EXPECT_EQ(net.m().JudgeDeaths(After(kT0, 1.2), false, false), std::vector<uint32_t>{3});
  // Its yielded timings do not revive it; the members leave it out.
  EXPECT_FALSE(net.m().Live(3));
  Net joiner(1, 3);  // a node that is not part of the world yet watches no yield
  joiner.Publish(kT0, {}, {3});
  for (double t = 0.5; t <= 3 + 1e-9; t += 0.5) {
    joiner.Publish(After(kT0, t), {}, {3});
    joiner.m().HoldYieldWatch(After(kT0, t));
  }
  EXPECT_TRUE(joiner.m().JudgeDeaths(After(kT0, 3), false, false).empty());
  net.Publish(After(kT0, 1.3), {}, {3});
  EXPECT_FALSE(net.m().Live(3));
  EXPECT_EQ(QuorumGuard::Members(net.m()), (std::vector<uint32_t>{1, 2}));
}

}  // namespace
}  // namespace dsim::ownership
