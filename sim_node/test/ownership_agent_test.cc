// OwnershipAgent as node 1 of a world of four objects: claims taken and released, what an
// Ownership message of another node does (docs/architecture.md's hand-over and adoption
// rules), hand-overs held to their step, initial claims while starting, and the step gate.
#include "sim_node/ownership_agent.h"

#include <gtest/gtest.h>

#include <stdexcept>

namespace dsim {
namespace {

using Clock = std::chrono::steady_clock;

struct OwnershipAgentTest : ::testing::Test {
  OwnershipAgent agent{1};

  void SetUp() override {
    for (int i = 0; i < 4; ++i) agent.claims.Add({2, 1});  // node 2's, epoch 1
    agent.claims.Set(3, {1, 1});                           // body 3 is this node's
    Hear(2, 10);
    Hear(3, 10);
    agent.running = true;
  }
  void Hear(uint32_t n, uint64_t step) {
    ownership::TimingSample t;
    t.node = n;
    t.participant = "p" + std::to_string(n);
    t.step = step;
    agent.members.OnTiming(t, Clock::now(), true);
  }
  static Ownership Message(uint32_t kind, uint32_t from, uint32_t to, uint32_t epoch,
                           uint32_t object = 7) {
    Ownership o;
    o.kind(kind);
    o.from_node(from);
    o.to_node(to);
    o.epoch(epoch);
    o.object_id(object);
    o.step(20);
    return o;
  }
};

TEST_F(OwnershipAgentTest, ConfigureValidatesTheBalancerAndSetsTheGatesBound) {
  balancer::BalancerConfig b;
  agent.Configure(b, 3, false);
  EXPECT_EQ(agent.gate.bound(), 3);
  agent.Configure(b, 3, true);
  EXPECT_EQ(agent.gate.bound(), 1);  // lock-step
  EXPECT_THROW(agent.Configure(b, 0, false), std::invalid_argument);
  b.dead_band = -1;
  EXPECT_THROW(agent.Configure(b, 2, false), std::invalid_argument);
}

TEST_F(OwnershipAgentTest, ReleasesWhatANewerClaimTakesAndOwnsWhatItTook) {
  EXPECT_TRUE(agent.Owns(3));
  EXPECT_EQ(agent.OwnedCount(), 1);
  EXPECT_FALSE(agent.Take(3, 0, 2));  // not this node's: nothing released
  EXPECT_EQ(agent.claims.Known(0).owner, 3u);
  EXPECT_TRUE(agent.Take(2, 3, 2));
  EXPECT_FALSE(agent.Owns(3));
  EXPECT_EQ(agent.counts.released, 1);
  agent.Took(1, 5);
  EXPECT_TRUE(agent.Owns(1));
  EXPECT_EQ(agent.claims.Known(1).epoch, 5u);
  EXPECT_EQ(agent.OwnedCount(), 1);
}

TEST_F(OwnershipAgentTest, AHandOverFromTheOwnersParticipantMovesTheObject) {
  EXPECT_EQ(agent.JudgeTransfer(Message(OWNERSHIP_HANDOVER, 2, 3, 2), 0, "p2").kind,
            TransferVerdict::kMoved);
  EXPECT_EQ(agent.JudgeTransfer(Message(OWNERSHIP_HANDOVER, 2, 1, 2), 0, "p2").kind,
            TransferVerdict::kToMe);
  // Not a newer claim: the claim held (epoch 1) stands.
  EXPECT_EQ(agent.JudgeTransfer(Message(OWNERSHIP_HANDOVER, 2, 3, 1), 0, "p2").kind,
            TransferVerdict::kIgnore);
  // Negotiation messages are not transfers.
  EXPECT_EQ(agent.JudgeTransfer(Message(OWNERSHIP_OFFER, 2, 3, 2), 0, "p2").kind,
            TransferVerdict::kIgnore);
}

TEST_F(OwnershipAgentTest, ATransferFromAnyoneButTheOwnerIsRefusedWhileRunning) {
  // Node 2's hand-over written by node 3's participant.
  TransferVerdict v = agent.JudgeTransfer(Message(OWNERSHIP_HANDOVER, 2, 3, 2, 7), 0, "p3");
  EXPECT_EQ(v.kind, TransferVerdict::kRefuse);
  EXPECT_EQ(v.detail, "object 7 from node 2 to 3");
  // From node 3, which does not own body 0 (and is one epoch ahead only).
  EXPECT_EQ(agent.JudgeTransfer(Message(OWNERSHIP_HANDOVER, 3, 1, 2), 0, "p3").kind,
            TransferVerdict::kRefuse);
  // To a node nobody has heard of.
  EXPECT_EQ(agent.JudgeTransfer(Message(OWNERSHIP_HANDOVER, 2, 9, 2), 0, "p2").kind,
            TransferVerdict::kRefuse);
  // The same heard while joining is the history of the world: its states tell.
  agent.joining = true;
  EXPECT_EQ(agent.JudgeTransfer(Message(OWNERSHIP_HANDOVER, 2, 3, 2), 0, "p3").kind,
            TransferVerdict::kHistory);
}

TEST_F(OwnershipAgentTest, TwoEpochsAheadTheClaimantHeldTheEpochBetween) {
  // A chain 2 -> 3 -> ... whose first link has not come: node 3 hands over under epoch 3.
  EXPECT_EQ(agent.JudgeTransfer(Message(OWNERSHIP_HANDOVER, 3, 2, 3), 0, "p3").kind,
            TransferVerdict::kMoved);
}

TEST_F(OwnershipAgentTest, AnAdoptionNamesItsAdopterWhoWritesIt) {
  // Node 3 adopts node 2's object.
  EXPECT_EQ(agent.JudgeTransfer(Message(OWNERSHIP_ADOPT, 2, 3, 2), 0, "p3").kind,
            TransferVerdict::kMoved);
  EXPECT_EQ(agent.JudgeTransfer(Message(OWNERSHIP_ADOPT, 2, 3, 2), 0, "p2").kind,
            TransferVerdict::kRefuse);
  // An adoption in this node's name by another participant (this node's own samples never
  // reach the agent) is refused.
  EXPECT_EQ(agent.JudgeTransfer(Message(OWNERSHIP_ADOPT, 2, 1, 2), 0, "p2").kind,
            TransferVerdict::kRefuse);
}

TEST_F(OwnershipAgentTest, AHandOverToThisNodeIsInstalledAtItsStep) {
  ObjectState s;
  s.p_WB = {1, 2, 3};
  agent.HoldHandOver(0, 20, 2, s);
  EXPECT_TRUE(agent.TakeDueHandOvers(19).empty());
  const auto due = agent.TakeDueHandOvers(20);
  ASSERT_EQ(due.size(), 1u);
  EXPECT_EQ(due[0].body, 0);
  EXPECT_EQ(due[0].hold.step, 20u);
  EXPECT_EQ(due[0].hold.epoch, 2u);
  EXPECT_EQ(due[0].state.p_WB, s.p_WB);
  EXPECT_TRUE(agent.TakeDueHandOvers(21).empty());
  agent.HoldHandOver(1, 30, 2, s);
  agent.ForgetMigrations();
  EXPECT_TRUE(agent.TakeDueHandOvers(100).empty());
}

TEST_F(OwnershipAgentTest, InitialClaimsCountOnlyWhileStartingWithClaims) {
  EXPECT_FALSE(agent.TakesClaims());
  agent.running = false;
  agent.startup = std::make_unique<ownership::StartupClaims>(1, std::vector<uint32_t>{5, 6, 7, 8},
                                                             std::set<uint32_t>{8});
  ASSERT_TRUE(agent.TakesClaims());
  RemoteState r;
  r.valid = true;
  r.state.p_WB = {0, 0, 1};
  Ownership claim = Message(OWNERSHIP_CLAIM, 0, 2, 1, 5);
  claim.step(0);
  EXPECT_EQ(agent.OnClaim(claim, 0, "p2", r), "");
  ASSERT_NE(agent.ClaimedState(0, 2), nullptr);
  EXPECT_EQ(agent.ClaimedState(0, 2)->state.p_WB.z(), 1.0);
  EXPECT_EQ(agent.ClaimedState(0, 3), nullptr);
  Ownership late = claim;
  late.epoch(2);
  EXPECT_EQ(agent.OnClaim(late, 0, "p2", r),
            "an initial claim is of epoch 1, from node 0, at step 0");
  agent.EndStartup();
  EXPECT_FALSE(agent.TakesClaims());
  EXPECT_EQ(agent.ClaimedState(0, 2), nullptr);
}

TEST_F(OwnershipAgentTest, TheGateHoldsANodeBMoreStepsAheadOfTheSlowestPeer) {
  agent.Configure(balancer::BalancerConfig(), 2, false);
  // Peers at step 10: steps 11 and 12 may start, 13 not.
  EXPECT_TRUE(agent.GateOpen(10, Clock::now()));
  EXPECT_TRUE(agent.GateOpen(11, Clock::now()));
  EXPECT_FALSE(agent.GateOpen(12, Clock::now()));
}

}  // namespace
}  // namespace dsim
