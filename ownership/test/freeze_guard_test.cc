#include "ownership/freeze_guard.h"

#include <gtest/gtest.h>

namespace dsim::ownership {
namespace {

const Time kT0 = Time() + std::chrono::hours(1);  // a fake clock
const int64_t kNs0 = 1'700'000'000'000'000'000;   // the fake clock's realtime at kT0

int64_t Ns(double s) { return kNs0 + static_cast<int64_t>(s * 1e9); }

void Hear(Membership* m, FreezeGuard* g, uint32_t node, uint64_t step, double at, double written) {
  TimingSample t;
  t.node = node;
  t.participant = "p" + std::to_string(node);
  t.step = step;
  m->OnTiming(t, After(kT0, at), true);
  g->OnPeerTiming(m->Find(node), Ns(written), step);
}

// A node at step 100 with peers 2 and 3 is stopped at 10 s for 3 s (past the lease).
struct Frozen {
  Membership m;
  FreezeGuard g;
  StepGate gate{2, false};
  Frozen() {
    Time froze;
    for (int k = 0; k <= 100; ++k) EXPECT_FALSE(g.Ran(After(kT0, 0.1 * k), &froze));
    Hear(&m, &g, 2, 100, 9.9, 9.9);
    Hear(&m, &g, 3, 100, 9.9, 9.9);
    EXPECT_TRUE(g.Ran(After(kT0, 13), &froze));
    EXPECT_EQ(froze, After(kT0, 10));
    EXPECT_EQ(g.OnWake(froze, After(kT0, 13), Ns(13), true, &m), WakeOutcome::kSilent);
  }
};

TEST(FreezeGuard, AFreezePastTheLeaseMakesTheNodeSilentAndHoldsItsJudgement) {
  Frozen f;
  EXPECT_TRUE(f.g.silent());
  EXPECT_EQ(f.g.freezes_survived(), 1);
  EXPECT_TRUE(f.g.InWakeGrace(After(kT0, 13 + FreezeGuard::kWakeGraceS - 0.1)));
  EXPECT_FALSE(f.g.InWakeGrace(After(kT0, 13 + FreezeGuard::kWakeGraceS + 0.1)));
  // The peers' last timings are reset to the wake: none of them counts as silent for the freeze.
  EXPECT_EQ(f.m.Find(2)->last_heard, After(kT0, 13));
  // No peer heard again yet: it judges no one.
  EXPECT_FALSE(f.g.MayJudge(f.m, After(kT0, 14)));
  EXPECT_TRUE(f.g.MayJudge(f.m, After(kT0, 13 + FreezeGuard::kSilenceUnheardS)));
  // A timing that waited in the socket (written before the wake) is not a peer heard again.
  Hear(&f.m, &f.g, 2, 101, 13.01, 9.95);
  EXPECT_FALSE(f.g.MayJudge(f.m, After(kT0, 14)));
  Hear(&f.m, &f.g, 2, 101, 13.2, 13.1);
  EXPECT_TRUE(f.g.MayJudge(f.m, After(kT0, 14)));
  EXPECT_TRUE(f.g.SparesUnheard(After(kT0, 14)));  // node 3 is not judged by this node yet
}

TEST(FreezeGuard, ShortPausesAreNoFreeze) {
  FreezeGuard g;
  Time froze;
  EXPECT_FALSE(g.Ran(kT0, &froze));
  EXPECT_FALSE(g.Ran(After(kT0, 0.9 * FreezeGuard::kLeaseS), &froze));
  EXPECT_FALSE(g.silent());
  // Starting up (discovery may block for long): no silence.
  EXPECT_TRUE(g.Ran(After(kT0, 5), &froze));
  Membership m;
  EXPECT_EQ(g.OnWake(froze, After(kT0, 5), Ns(5), false, &m), WakeOutcome::kStarting);
  EXPECT_EQ(g.OnWake(froze, After(kT0, 5), Ns(5), true, &m), WakeOutcome::kNoPeers);
  EXPECT_FALSE(g.silent());
}

TEST(FreezeGuard, APeerThatRanAheadDeclaredTheNodeDeadSoItRejoinsWithoutAWakeGrace) {
  Frozen f;
  // Declared dead by 10 s + 2 leases; timings written half a second after that, and not
  // before the wake (13 s), decide. One written at 13.1 s shows node 2 at step 140, far past
  // this node's 100 + B.
  Hear(&f.m, &f.g, 2, 140, 13.2, 13.1);
  EXPECT_TRUE(f.g.InWakeGrace(After(kT0, 13.3)));
  EXPECT_EQ(f.g.EndSilence(f.m, 5, 100, f.gate, After(kT0, 13.3)), SilenceEnd::kRejoin);
  EXPECT_FALSE(f.g.silent());
  // It joins anew on a new participant: a peer that dies 2 s later is judged by it as by the
  // others, who count it among that peer's adopters.
  EXPECT_FALSE(f.g.InWakeGrace(After(kT0, 13.3)));
}

TEST(FreezeGuard, AllPeersWaitedSoItGoesOnWithItsObjects) {
  Frozen f;
  Hear(&f.m, &f.g, 2, 102, 13.2, 13.1);
  EXPECT_EQ(f.g.EndSilence(f.m, 5, 100, f.gate, After(kT0, 13.3)),
            SilenceEnd::kStay);  // node 3 not heard
  Hear(&f.m, &f.g, 3, 101, 13.4, 13.3);
  EXPECT_EQ(f.g.EndSilence(f.m, 5, 100, f.gate, After(kT0, 13.5)), SilenceEnd::kGoOn);
  EXPECT_FALSE(f.g.silent());
  EXPECT_TRUE(f.g.InWakeGrace(After(kT0, 13.5)));  // on its old participant, still rediscovered
  EXPECT_EQ(f.g.EndSilence(f.m, 5, 100, f.gate, After(kT0, 13.6)), SilenceEnd::kNotSilent);
}

TEST(FreezeGuard, ATimingThatWaitedInTheSocketDecidesNothing) {
  Frozen f;
  // Written at 11 s, before the peers could have declared this node dead (12.5 s).
  Hear(&f.m, &f.g, 2, 140, 13.05, 11.0);
  Hear(&f.m, &f.g, 3, 140, 13.05, 11.0);
  EXPECT_EQ(f.g.EndSilence(f.m, 5, 100, f.gate, After(kT0, 13.1)), SilenceEnd::kStay);
}

TEST(FreezeGuard, ItsObjectsAdoptedMeanItRejoinsAndSilenceHeardByNoOneEnds) {
  Frozen a;
  EXPECT_EQ(a.g.EndSilence(a.m, /*owned=*/0, 100, a.gate, After(kT0, 13.1)), SilenceEnd::kRejoin);
  Frozen b;
  EXPECT_EQ(
      b.g.EndSilence(b.m, 5, 100, b.gate, After(kT0, 13 + FreezeGuard::kSilenceUnheardS - 0.1)),
      SilenceEnd::kStay);
  EXPECT_EQ(
      b.g.EndSilence(b.m, 5, 100, b.gate, After(kT0, 13 + FreezeGuard::kSilenceUnheardS + 0.1)),
      SilenceEnd::kGoOnUnheard);
  // One peer waited, the other is not heard: past the deadline (decide + 2 s) it goes on.
  Frozen c;
  Hear(&c.m, &c.g, 2, 101, 13.2, 13.1);
  EXPECT_EQ(c.g.EndSilence(c.m, 5, 100, c.gate, After(kT0, 14.4)), SilenceEnd::kStay);
  EXPECT_EQ(c.g.EndSilence(c.m, 5, 100, c.gate, After(kT0, 15.1)), SilenceEnd::kGoOn);
}

TEST(FreezeGuard, ANodeThatHearsNoOneAfterItsFreezeAsksOnceForANewParticipant) {
  Frozen a;
  const double wake = 13;
  EXPECT_FALSE(a.g.ShouldRediscover(a.m, After(kT0, wake + FreezeGuard::kRediscoverS - 0.1)));
  EXPECT_TRUE(a.g.ShouldRediscover(a.m, After(kT0, wake + FreezeGuard::kRediscoverS + 0.1)));
  EXPECT_FALSE(a.g.ShouldRediscover(a.m, After(kT0, wake + FreezeGuard::kRediscoverS + 0.2)));
  EXPECT_TRUE(a.g.silent());  // still silent: the peers' timings decide as before
  // A peer heard again since the wake: no new participant. A timing that waited in the socket
  // (written before the wake) is no such peer.
  Frozen b;
  Hear(&b.m, &b.g, 2, 101, 13.01, 9.95);
  EXPECT_TRUE(b.g.ShouldRediscover(b.m, After(kT0, wake + FreezeGuard::kRediscoverS + 0.1)));
  Frozen c;
  Hear(&c.m, &c.g, 3, 101, 13.2, 13.1);
  EXPECT_FALSE(c.g.ShouldRediscover(c.m, After(kT0, wake + FreezeGuard::kRediscoverS + 0.1)));
  // A node that is not silent (no freeze) never asks.
  FreezeGuard never;
  Membership m;
  EXPECT_FALSE(never.ShouldRediscover(m, After(kT0, 100)));
}

}  // namespace
}  // namespace dsim::ownership
