// RemoteStates on bench_25 as node 5: which received states are taken, held, kept for later
// or refused, by the claims and the membership (sim_node/remote_states.h's rules), and the
// remote bodies moved on to the step.
#include "sim_node/remote_states.h"

#include <gtest/gtest.h>

#include <limits>

#include "wire/wire.h"

namespace dsim {
namespace {

using Clock = std::chrono::steady_clock;

struct RemoteStatesTest : ::testing::Test {
  static constexpr uint32_t kMe = 5;
  SceneConfig scene = LoadSceneFile(DSIM_SOURCE_DIR "/scenes/bench_25.yaml");
  World world{scene};
  ownership::ClaimTable claims{kMe};
  ownership::Membership members;
  RemoteStates remote{kMe, &world, &claims, &members};

  void SetUp() override {
    for (int i = 0; i < world.body_count(); ++i) claims.Add({2, 1});  // node 2's, epoch 1
    remote.Resize(static_cast<size_t>(world.body_count()));
    Hear(2);
  }
  // Node n's NodeTiming from participant "p<n>".
  void Hear(uint32_t n) {
    ownership::TimingSample t;
    t.node = n;
    t.participant = Participant(n);
    t.step = 1;
    members.OnTiming(t, Clock::now(), true);
  }
  static std::string Participant(uint32_t n) { return "p" + std::to_string(n); }
  ModalState State(int body, uint32_t owner, uint32_t epoch, uint64_t step) const {
    return wire::ToModalState(world.body(body), owner, epoch, step);
  }
  Admission::Kind Admit(const ModalState& m, const std::string& participant, int64_t ns = 7) {
    const Admission a = remote.Admit(m, {ns, participant});
    last_reject = a.reject_kind;
    return a.kind;
  }
  std::string last_reject;
};

TEST_F(RemoteStatesTest, TakesTheOwnersLaterStatesFromItsParticipantOnly) {
  EXPECT_EQ(Admit(State(0, 2, 1, 10), Participant(2), 1234), Admission::kAccepted);
  EXPECT_TRUE(remote.at(0).valid);
  EXPECT_EQ(remote.at(0).step, 10u);
  EXPECT_EQ(remote.at(0).epoch, 1u);
  EXPECT_EQ(remote.at(0).written_ns, 1234);
  EXPECT_EQ(Admit(State(0, 2, 1, 10), Participant(2)), Admission::kOlder);
  EXPECT_EQ(Admit(State(0, 2, 1, 9), Participant(2)), Admission::kOlder);
  EXPECT_EQ(Admit(State(0, 2, 1, 11), Participant(2)), Admission::kAccepted);
  EXPECT_EQ(remote.at(0).step, 11u);
  // In node 2's name from another participant.
  EXPECT_EQ(Admit(State(0, 2, 1, 12), Participant(3)), Admission::kRefused);
  EXPECT_EQ(last_reject, "ModalState.wrong_participant");
  EXPECT_EQ(remote.at(0).step, 11u);
  // A batch whose writer the caller checked once.
  const bool from_owner = true;
  EXPECT_EQ(remote.Admit(State(0, 2, 1, 12), {0, "anything"}, &from_owner).kind,
            Admission::kAccepted);
}

TEST_F(RemoteStatesTest, RefusesStatesInItsOwnNameAndInvalidOnes) {
  EXPECT_EQ(Admit(State(0, kMe, 1, 10), Participant(2)), Admission::kRefused);
  EXPECT_EQ(last_reject, "ModalState.wrong_owner");
  ModalState bad = State(0, 2, 1, 10);
  bad.p_WB()[1] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(Admit(bad, Participant(2)), Admission::kRefused);
  EXPECT_EQ(last_reject, "ModalState.invalid");
  EXPECT_FALSE(remote.at(0).valid);
}

TEST_F(RemoteStatesTest, AStateOfAnOlderClaimIsStaleAndANewerOneMovesTheClaim) {
  claims.Set(1, {2, 3});
  EXPECT_EQ(Admit(State(1, 2, 2, 10), Participant(2)), Admission::kStale);
  EXPECT_EQ(remote.stale_dropped(), 1);
  Hear(3);
  const Admission a = remote.Admit(State(1, 3, 4, 10), {0, Participant(3)});
  EXPECT_EQ(a.kind, Admission::kNewClaim);
  EXPECT_EQ(a.body, 1);
  EXPECT_EQ(remote.at(1).epoch, 4u);
  // A newer claim needs its owner known.
  EXPECT_EQ(Admit(State(2, 4, 2, 10), Participant(4)), Admission::kHeld);
}

TEST_F(RemoteStatesTest, UnderOneEpochTheLowerClaimantHolds) {
  Hear(3);
  claims.Set(3, {3, 1});  // node 3 holds epoch 1
  EXPECT_EQ(Admit(State(3, 2, 1, 5), Participant(2)), Admission::kNewClaim);  // 2 < 3
  claims.Set(3, {2, 1});
  EXPECT_EQ(Admit(State(3, 3, 1, 50), Participant(3)), Admission::kRefused);  // 3 > 2
  EXPECT_EQ(last_reject, "ModalState.wrong_owner");
  EXPECT_EQ(remote.at(3).step, 5u);
}

TEST_F(RemoteStatesTest, AStateOfAnOwnerNotKnownYetWaitsForItsTiming) {
  EXPECT_EQ(Admit(State(4, 7, 2, 10), Participant(7)), Admission::kHeld);
  EXPECT_EQ(Admit(State(4, 7, 2, 12), Participant(7)), Admission::kHeld);  // the newest kept
  EXPECT_EQ(Admit(State(5, 8, 2, 10), Participant(8)), Admission::kHeld);
  EXPECT_EQ(remote.held(), 2u);
  Hear(7);
  std::vector<KeptState> ready, expired;
  remote.TakeHeld(Clock::now(), &ready, &expired);
  ASSERT_EQ(ready.size(), 1u);
  EXPECT_EQ(ready[0].state.step(), 12u);
  EXPECT_EQ(ready[0].source.participant, Participant(7));
  EXPECT_TRUE(expired.empty());
  // Node 8 never comes: refused after kHoldS.
  remote.TakeHeld(
      Clock::now() + std::chrono::milliseconds(static_cast<int>(RemoteStates::kHoldS * 1000) + 100),
      &ready, &expired);
  ASSERT_EQ(expired.size(), 1u);
  EXPECT_EQ(expired[0].state.owner_node(), 8u);
  EXPECT_EQ(remote.held(), 0u);
}

TEST_F(RemoteStatesTest, AnObjectTheWorldLacksArrivesOnceItsSpecAndOwnerAreKnown) {
  ModalState m = State(0, 2, 1, 30);
  m.object_id(999);
  // From a foreign participant in node 2's name: not an arrival.
  EXPECT_EQ(Admit(m, Participant(3)), Admission::kRefused);
  EXPECT_EQ(last_reject, "ModalState.unknown_object");
  EXPECT_EQ(Admit(m, Participant(2)), Admission::kArriving);
  std::vector<KeptState> again, expired;
  std::vector<RemoteStates::Ready> ready;
  auto none_due = [](uint32_t) { return false; };
  remote.TakeArrivals(Clock::now(), none_due, &again, &ready, &expired);
  EXPECT_TRUE(ready.empty());  // no spec yet
  ObjectSpec spec = wire::ToObjectSpec(world.body(0).model->description());
  spec.object_id(999);
  EXPECT_EQ(remote.OnSpec(spec), "");
  // An add command of it due: it joins through the command instead.
  remote.TakeArrivals(
      Clock::now(), [](uint32_t id) { return id == 999; }, &again, &ready, &expired);
  EXPECT_TRUE(ready.empty());
  remote.TakeArrivals(Clock::now(), none_due, &again, &ready, &expired);
  ASSERT_EQ(ready.size(), 1u);
  EXPECT_EQ(ready[0].spec.object_id(), 999u);
  EXPECT_EQ(ready[0].kept.state.step(), 30u);
  EXPECT_EQ(remote.arriving(), 0u);
  // A spec that builds nothing is refused with its reason.
  spec.object_id(0);
  EXPECT_NE(remote.OnSpec(spec), "");
}

TEST_F(RemoteStatesTest, AnArrivalWithoutItsSpecIsGivenUpAfterTwoLeases) {
  ModalState m = State(0, 2, 1, 30);
  m.object_id(998);
  ASSERT_EQ(Admit(m, Participant(2)), Admission::kArriving);
  std::vector<KeptState> again, expired;
  std::vector<RemoteStates::Ready> ready;
  const auto later = Clock::now() + std::chrono::milliseconds(
                                        static_cast<int>(RemoteStates::kArrivalWaitLeases *
                                                         ownership::Membership::kLeaseS * 1000) +
                                        100);
  remote.TakeArrivals(
      later, [](uint32_t) { return false; }, &again, &ready, &expired);
  ASSERT_EQ(expired.size(), 1u);
  EXPECT_EQ(expired[0].state.object_id(), 998u);
}

TEST_F(RemoteStatesTest, RemoteBodiesAreMovedOnBallisticallyToTheStep) {
  ModalState m = State(0, 2, 1, 10);
  m.v_WB({1.0, 0.0, -2.0});
  m.w_WB({0.0, 0.0, 0.0});
  ASSERT_EQ(Admit(m, Participant(2)), Admission::kAccepted);
  const Eigen::Vector3d p0(m.p_WB()[0], m.p_WB()[1], m.p_WB()[2]);
  remote.ApplyTo(
      &world, [](int) { return false; }, 20, 0.002);
  // Ten steps of 2 ms at (1, 0, -2) m/s.
  EXPECT_NEAR(world.body(0).state.p_WB.x(), p0.x() + 0.02, 1e-12);
  EXPECT_NEAR(world.body(0).state.p_WB.z(), p0.z() - 0.04, 1e-12);
  // An owned body is not touched.
  const Eigen::Vector3d before = world.body(0).state.p_WB;
  remote.ApplyTo(
      &world, [](int i) { return i == 0; }, 40, 0.002);
  EXPECT_EQ(world.body(0).state.p_WB, before);
}

}  // namespace
}  // namespace dsim
