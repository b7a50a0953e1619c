#include "wire/remote_world.h"

#include <gtest/gtest.h>

#include <cmath>

#include "wire/wire.h"

namespace dsim::wire {
namespace {

ObjectSpec Spec(uint32_t id, int modes = 6) {
  ObjectDescription d;
  d.id = static_cast<int>(id);
  d.shape.size = {0.2, 0.15, 0.1};
  d.modes = modes;
  ObjectSpec s = ToObjectSpec(d);
  s.object_id(id);
  return s;
}

ModalState State(uint32_t id, uint32_t owner, uint32_t epoch, uint64_t step) {
  ModalState m;
  m.object_id(id);
  m.owner_node(owner);
  m.epoch(epoch);
  m.step(step);
  m.p_WB({0.0f, 0.0f, static_cast<float>(step)});
  m.q_WB({1.0f, 0.0f, 0.0f, 0.0f});
  return m;
}

TEST(RemoteWorld, RefusesObjectIdZeroAndInvalidSpecsWithTheReason) {
  RemoteWorld w;
  EXPECT_EQ(w.OnSpec(Spec(0)), "object id 0");
  ObjectSpec bad = Spec(3);
  bad.size({-1.0, 0.1, 0.1});  // builds no model
  EXPECT_NE(w.OnSpec(bad), "");
  ObjectSpec nan = Spec(4);
  nan.density(std::nan(""));
  EXPECT_EQ(w.OnSpec(nan), "non-finite field");
  EXPECT_EQ(w.object_count(), 0u);
  EXPECT_EQ(w.Find(3), nullptr);
  EXPECT_EQ(w.model_count(), 0);
}

TEST(RemoteWorld, EqualDescriptionsShareOneModel) {
  RemoteWorld w;
  ASSERT_EQ(w.OnSpec(Spec(1)), "");
  ASSERT_EQ(w.OnSpec(Spec(2)), "");
  ASSERT_EQ(w.OnSpec(Spec(3, 4)), "");
  EXPECT_EQ(w.object_count(), 3u);
  EXPECT_EQ(w.model_count(), 2);
  EXPECT_EQ(w.Find(1)->model, w.Find(2)->model);
  EXPECT_EQ(w.Find(3)->model->mode_count(), 4);
  EXPECT_FALSE(w.Find(1)->has_state);
}

TEST(RemoteWorld, AStateBeforeItsSpecIsNotHeld) {
  RemoteWorld w;
  EXPECT_EQ(w.OnState(State(5, 1, 1, 1), 0).kind, Admission::kNoSpec);
  EXPECT_EQ(w.states_before_spec(), 1);
  EXPECT_EQ(w.object_count(), 0u);
  ASSERT_EQ(w.OnSpec(Spec(5)), "");
  EXPECT_EQ(w.OnState(State(5, 1, 1, 2), 77).kind, Admission::kAccepted);
  const RemoteWorld::Object& o = *w.Find(5);
  EXPECT_TRUE(o.has_state);
  EXPECT_EQ(o.owner, 1u);
  EXPECT_EQ(o.epoch, 1u);
  EXPECT_EQ(o.step, 2u);
  EXPECT_EQ(o.source_ns, 77);
  EXPECT_EQ(o.state.p_WB.z(), 2.0);
  EXPECT_EQ(o.state.modes.size(), 6);
  EXPECT_EQ(w.states_accepted(), 1);
}

TEST(RemoteWorld, AStateIsValidatedAgainstItsModelsModeCount) {
  RemoteWorld w;
  ASSERT_EQ(w.OnSpec(Spec(1, 4)), "");
  ModalState m = State(1, 1, 1, 1);
  auto modes = m.modes();
  modes[6] = 0.5f;  // the model has 4 modes
  m.modes(modes);
  const Admission a = w.OnState(m, 0);
  EXPECT_EQ(a.kind, Admission::kInvalid);
  EXPECT_NE(a.why.find("modal amplitude 6"), std::string::npos) << a.why;
  EXPECT_FALSE(w.Find(1)->has_state);
  EXPECT_EQ(w.OnState(State(1, 0, 1, 1), 0).kind, Admission::kInvalid);  // owner 0
  EXPECT_EQ(w.states_accepted(), 0);
}

TEST(RemoteWorld, ANewerEpochSupersedes) {
  RemoteWorld w;
  ASSERT_EQ(w.OnSpec(Spec(1)), "");
  EXPECT_EQ(w.OnState(State(1, 2, 1, 10), 0).kind, Admission::kAccepted);
  EXPECT_EQ(w.OnState(State(1, 3, 2, 5), 0).kind, Admission::kAccepted);  // a hand-over
  EXPECT_EQ(w.Find(1)->owner, 3u);
  // The old owner's last state, delivered late: not drawn, whatever its step.
  EXPECT_EQ(w.OnState(State(1, 2, 1, 20), 0).kind, Admission::kOlder);
  EXPECT_EQ(w.OnState(State(1, 1, 1, 20), 0).kind, Admission::kOlder);
  EXPECT_EQ(w.Find(1)->step, 5u);
  EXPECT_EQ(w.states_older(), 2);
}

TEST(RemoteWorld, UnderOneEpochTheLowerOwnerSupersedes) {
  RemoteWorld w;
  ASSERT_EQ(w.OnSpec(Spec(1)), "");
  EXPECT_EQ(w.OnState(State(1, 3, 2, 10), 0).kind, Admission::kAccepted);
  EXPECT_EQ(w.OnState(State(1, 4, 2, 11), 0).kind, Admission::kOlder);  // the higher claimant
  EXPECT_EQ(w.Find(1)->owner, 3u);
  EXPECT_EQ(w.OnState(State(1, 1, 2, 9), 0).kind, Admission::kAccepted);  // the lower one
  EXPECT_EQ(w.Find(1)->owner, 1u);
  EXPECT_EQ(w.Find(1)->step, 9u);
  EXPECT_EQ(w.OnState(State(1, 3, 2, 12), 0).kind, Admission::kOlder);
}

TEST(RemoteWorld, UnderOneClaimOnlyALaterStepIsHeldAndAnOlderOneIsStillDecoded) {
  RemoteWorld w;
  ASSERT_EQ(w.OnSpec(Spec(1)), "");
  EXPECT_EQ(w.OnState(State(1, 2, 1, 10), 0).kind, Admission::kAccepted);
  ObjectState decoded;
  EXPECT_EQ(w.OnState(State(1, 2, 1, 9), 0, &decoded).kind, Admission::kOlder);
  EXPECT_EQ(decoded.p_WB.z(), 9.0);  // for a caller that keeps every step
  EXPECT_EQ(w.OnState(State(1, 2, 1, 10), 0).kind, Admission::kOlder);  // the same step again
  EXPECT_EQ(w.Find(1)->state.p_WB.z(), 10.0);
  EXPECT_EQ(w.OnState(State(1, 2, 1, 11), 0, &decoded).kind, Admission::kAccepted);
  EXPECT_EQ(decoded.p_WB.z(), 11.0);
  EXPECT_EQ(w.Find(1)->step, 11u);
}

TEST(RemoteWorld, ANewModelForAnObjectDropsItsState) {
  RemoteWorld w;
  ASSERT_EQ(w.OnSpec(Spec(1, 6)), "");
  ASSERT_EQ(w.OnState(State(1, 2, 3, 10), 0).kind, Admission::kAccepted);
  ASSERT_EQ(w.OnSpec(Spec(1, 6)), "");  // the same model again: the state stays
  EXPECT_TRUE(w.Find(1)->has_state);
  ASSERT_EQ(w.OnSpec(Spec(1, 4)), "");
  const RemoteWorld::Object& o = *w.Find(1);
  EXPECT_EQ(o.model->mode_count(), 4);
  EXPECT_FALSE(o.has_state);
  EXPECT_EQ(w.model_count(), 1);  // the old model is held by nobody
  // The first state for the new model is held whatever the claim before it was.
  EXPECT_EQ(w.OnState(State(1, 5, 1, 1), 0).kind, Admission::kAccepted);
  EXPECT_EQ(w.Find(1)->state.modes.size(), 4);
}

TEST(RemoteWorld, HoldsAtMostKMaxObjects) {
  RemoteWorld w;
  for (uint32_t id = 1; id <= RemoteWorld::kMaxObjects; ++id) ASSERT_EQ(w.OnSpec(Spec(id)), "");
  const uint32_t past = RemoteWorld::kMaxObjects + 1;
  EXPECT_EQ(w.OnSpec(Spec(past)), "more than 4096 objects");
  EXPECT_EQ(w.object_count(), RemoteWorld::kMaxObjects);
  EXPECT_EQ(w.Find(past), nullptr);
  EXPECT_EQ(w.OnSpec(Spec(7, 4)), "");  // an object held still takes a new model
  EXPECT_EQ(w.Find(7)->model->mode_count(), 4);
  EXPECT_EQ(w.model_count(), 2);
}

}  // namespace
}  // namespace dsim::wire
