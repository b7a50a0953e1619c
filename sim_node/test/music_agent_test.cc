// MusicWorldAgent on the MusicWorld scene: strikes of the instruments this node owns become
// SoundEvents, alarms cancel them before their release and not after, sticks follow their
// poses. The scene (scenes/musicworld.yaml): the snare (object 1, body 0) is centred at
// (0, 0, 0.74) with a half height of 0.06 m, so its head is at 0.80 m; sensor 1 moves stick 5.
#include "sim_node/music_agent.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <set>
#include <vector>

namespace dsim {
namespace {

constexpr int64_t kT0 = 1'000'000'000'000;  // ns, any clock
constexpr int64_t kSoundLeadNs = 66'667'000;

PredictedPose Pose(uint32_t sensor, double x, double y, double z, double vz, uint32_t lead_us,
                   int64_t sample_ns, uint32_t model = PREDICTOR_KALMAN) {
  PredictedPose p;
  p.sensor_id(sensor);
  p.position({x, y, z});
  p.velocity({0, 0, vz});
  p.orientation({1, 0, 0, 0});
  p.has_orientation(false);
  p.lead_us(lead_us);
  p.sample_t_ns(sample_ns);
  p.target_t_ns(sample_ns + static_cast<int64_t>(lead_us) * 1000);
  p.model(model);
  return p;
}

struct MusicAgent : ::testing::Test {
  SceneConfig scene = LoadSceneFile(DSIM_SOURCE_DIR "/scenes/musicworld.yaml");
  World world{scene};
  std::set<int> owned{0, 1, 2, 3, 4, 5};  // body indices this node owns
  std::vector<SoundEvent> out;
  MusicWorldAgent agent{7, scene, &world, [this](int i) { return owned.count(i) > 0; },
                        [this](const SoundEvent& e) { out.push_back(e); }};
  const int snare = world.IndexOf(1);
  const int stick = world.IndexOf(5);

  // A stroke of sensor 1 predicted (at the sound lead) 1 cm into the snare's head at 2 m/s.
  void StrikeSnare(int64_t sample_ns) {
    EXPECT_EQ(agent.OnPose(Pose(1, 0, 0, 0.79, -2.0, 66667, sample_ns), sample_ns), "");
  }
};

TEST_F(MusicAgent, KnowsItsSticksAndInstruments) {
  EXPECT_TRUE(agent.has_sticks());
  EXPECT_TRUE(agent.has_instruments());
  EXPECT_TRUE(agent.BindsSensor(1));
  EXPECT_TRUE(agent.BindsSensor(2));
  EXPECT_FALSE(agent.BindsSensor(3));
  EXPECT_TRUE(agent.IsStick(stick));
  EXPECT_FALSE(agent.IsStick(snare));
}

TEST_F(MusicAgent, AStrokeIntoAnOwnedInstrumentSchedulesItsSoundAtThePredictedTime) {
  StrikeSnare(kT0);
  ASSERT_EQ(out.size(), 1u);
  const SoundEvent& e = out[0];
  EXPECT_EQ(e.kind(), SOUND_SCHEDULED);
  EXPECT_EQ(e.node_id(), 7u);
  EXPECT_EQ(e.event_id() >> 40, 7u);  // the node's id in the high bits
  EXPECT_EQ(e.event_id() & ((uint64_t{1} << 40) - 1), 1u);
  EXPECT_EQ(e.sensor_id(), 1u);
  EXPECT_EQ(e.object_id(), 1u);
  EXPECT_EQ(e.instrument(), INSTRUMENT_SNARE);
  EXPECT_EQ(e.scheduled_t_ns(), kT0 + kSoundLeadNs);
  // Straight down onto a flat head: the whole 2 m/s is along its inward normal.
  EXPECT_NEAR(e.strike_velocity(), 2.0, 0.05);
  EXPECT_EQ(agent.sounds_scheduled(), 1);
  EXPECT_EQ(agent.sounds_pending(), 1u);
  // Still inside on the next pose: the same stroke, no second sound.
  StrikeSnare(kT0 + 5'000'000);
  EXPECT_EQ(out.size(), 1u);
}

TEST_F(MusicAgent, AnInstrumentOfAnotherNodeIsNotScheduledHere) {
  owned.erase(snare);
  StrikeSnare(kT0);
  EXPECT_TRUE(out.empty());
}

TEST_F(MusicAgent, PosesOfUnboundSensorsAreIgnoredAndBadPosesRefused) {
  EXPECT_EQ(agent.OnPose(Pose(9, 0, 0, 0.79, -2.0, 66667, kT0), kT0), "");
  PredictedPose nan = Pose(1, 0, 0, std::numeric_limits<double>::quiet_NaN(), -2.0, 66667, kT0);
  EXPECT_NE(agent.OnPose(nan, kT0), "");
  PredictedPose skew = Pose(1, 0, 0, 0.79, -2.0, 66667, kT0);
  skew.has_orientation(true);
  skew.orientation({1, 1, 0, 0});
  EXPECT_NE(agent.OnPose(skew, kT0), "");
  EXPECT_TRUE(out.empty());
}

TEST_F(MusicAgent, ABrakingAlarmBeforeTheReleaseCancelsTheSoundWithItsEvidence) {
  StrikeSnare(kT0);
  ASSERT_EQ(out.size(), 1u);
  PredictionEvent alarm;
  alarm.sensor_id(1);
  alarm.kind(PREDICTION_BRAKING);
  alarm.from_model(PREDICTOR_KALMAN);
  alarm.nis(9.0);
  agent.OnAlarm(alarm, kT0 + 10'000'000);
  ASSERT_EQ(out.size(), 2u);
  const SoundEvent& c = out[1];
  EXPECT_EQ(c.kind(), SOUND_CANCELLED);
  EXPECT_EQ(c.event_id(), out[0].event_id());
  EXPECT_EQ(c.cancel_reason(), CANCEL_BRAKING);
  EXPECT_EQ(c.evidence_alarm(), PREDICTION_BRAKING);
  EXPECT_EQ(c.evidence_model(), PREDICTOR_KALMAN);
  EXPECT_DOUBLE_EQ(c.evidence_sigma(), 3.0);  // sqrt(nis)
  EXPECT_EQ(agent.sounds_cancelled(), 1);
  EXPECT_EQ(agent.sounds_pending(), 0u);
}

TEST_F(MusicAgent, AReleasedSoundIsNoLongerCancelled) {
  StrikeSnare(kT0);
  // 5 ms before its time the sound is released to the players.
  agent.Release(kT0 + kSoundLeadNs - 4'000'000);
  EXPECT_EQ(agent.sounds_pending(), 0u);
  PredictionEvent alarm;
  alarm.sensor_id(1);
  alarm.kind(PREDICTION_BRAKING);
  alarm.nis(9.0);
  agent.OnAlarm(alarm, kT0 + kSoundLeadNs - 3'000'000);
  EXPECT_EQ(out.size(), 1u);
  EXPECT_EQ(agent.sounds_cancelled(), 0);
}

TEST_F(MusicAgent, AnOwnedStickFollowsItsRenderPoseCarriedOnToNow) {
  // A pose 1/30 s ahead, moving up at 1 m/s; 10 ms after its target time the stick is 1 cm
  // higher.
  const PredictedPose p = Pose(1, 0.1, 0.2, 1.0, 1.0, 33333, kT0);
  ASSERT_EQ(agent.OnPose(p, kT0), "");
  agent.MoveSticks(p.target_t_ns() + 10'000'000);
  EXPECT_NEAR(world.body(stick).state.p_WB.x(), 0.1, 1e-12);
  EXPECT_NEAR(world.body(stick).state.p_WB.y(), 0.2, 1e-12);
  EXPECT_NEAR(world.body(stick).state.p_WB.z(), 1.01, 1e-9);
  EXPECT_NEAR(world.body(stick).state.v_WB.z(), 1.0, 1e-12);
  // Carried on at most 0.2 s.
  agent.MoveSticks(p.target_t_ns() + 5'000'000'000);
  EXPECT_NEAR(world.body(stick).state.p_WB.z(), 1.2, 1e-9);
}

TEST_F(MusicAgent, AStickOfAnotherNodeIsNotMoved) {
  owned.erase(stick);
  const Eigen::Vector3d before = world.body(stick).state.p_WB;
  ASSERT_EQ(agent.OnPose(Pose(1, 0.1, 0.2, 1.0, 1.0, 33333, kT0), kT0), "");
  agent.MoveSticks(kT0);
  EXPECT_EQ(world.body(stick).state.p_WB, before);
}

}  // namespace
}  // namespace dsim
