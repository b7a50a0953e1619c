#include "musicworld/strike_policy.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <map>
#include <stdexcept>
#include <string>

#include "test/support/expect_throws.h"

namespace dsim::musicworld {
namespace {

// Drum heads as horizontal slabs (z up): inside between bottom and top; the outward normal is
// +z in the upper half, -z in the lower.
class Slabs : public InstrumentGeometry {
 public:
  void Add(int id, double top, double thickness) { slabs_[id] = {top, top - thickness}; }
  bool Inside(int instrument, const Eigen::Vector3d& x) const override {
    const Slab& s = slabs_.at(instrument);
    return x.z() <= s.top && x.z() >= s.bottom;
  }
  Eigen::Vector3d Outward(int instrument, const Eigen::Vector3d& x) const override {
    const Slab& s = slabs_.at(instrument);
    return x.z() >= 0.5 * (s.top + s.bottom) ? Eigen::Vector3d::UnitZ()
                                             : Eigen::Vector3d(-Eigen::Vector3d::UnitZ());
  }

 private:
  struct Slab {
    double top, bottom;
  };
  std::map<int, Slab> slabs_;
};

constexpr double kHead = 0.8;  // m, the snare's head
constexpr int kSnare = 7, kTom = 8;
constexpr uint32_t kStick = 1, kOtherStick = 2;
constexpr int64_t kDt = 8'333'333;       // ns, 120 Hz samples
constexpr int64_t kLead = 66'666'667;    // ns, the sound lead (1/15 s)
constexpr int64_t kRelease = 5'000'000;  // ns, the default release before the sound

// A fake clock of sensor samples: sample k at k * kDt.
int64_t Sample(int k) { return k * kDt; }

// A pose predicted at sample k for `target`, the tip at height z moving at vz.
TipPose PoseAt(int k, int64_t target, double z, double vz) {
  TipPose p;
  p.sample_t_ns = Sample(k);
  p.target_t_ns = target;
  p.p_W = {0.01, -0.02, z};
  p.v_W = {0, 0, vz};
  return p;
}
TipPose Lead(int k, double z, double vz) { return PoseAt(k, Sample(k) + kLead, z, vz); }
TipPose Now(int k, double z, double vz) { return PoseAt(k, Sample(k), z, vz); }

// Alarms as the bank raises them (PREDICTOR_* 14: its short-memory model; 12: its
// constant-acceleration member).
constexpr uint32_t kShortMemory = 14, kConstantAcceleration = 12;
Alarm Braking(double sigma = 4.5) { return {kAlarmBraking, kShortMemory, sigma}; }
Alarm Outlier(double nis = 20.0) {
  return {kAlarmInnovationOutlier, kConstantAcceleration, std::sqrt(nis)};
}

class StrikePolicyTest : public ::testing::Test {
 protected:
  StrikePolicyTest() {
    slabs_.Add(kSnare, kHead, 0.03);
    slabs_.Add(kTom, 0.7, 0.03);
  }
  // Strikes the snare from sample k: the sound-lead pose 1 cm inside the head, falling at
  // speed. Returns the sound.
  ScheduleSound Strike(int k, double speed = 2.0) {
    const Decisions d = policy_.OnSoundPose(kStick, Lead(k, kHead - 0.01, -speed), {kSnare});
    EXPECT_EQ(d.scheduled.size(), 1u);
    return d.scheduled.empty() ? ScheduleSound{} : d.scheduled[0];
  }

  Slabs slabs_;
  StrikePolicy policy_{slabs_};
};

TEST_F(StrikePolicyTest, AStrokeThatHitsIsScheduledForThePredictedTimeAndReleased) {
  // The tip falls at 2 m/s and reaches the head at t_hit; each sample predicts it a lead ahead.
  const double speed = 2.0;
  const int64_t t_hit = Sample(60) + 3'000'000;
  auto z_at = [&](int64_t t) { return kHead + speed * (t_hit - t) * 1e-9; };
  int k = 40;
  Decisions d;
  for (; d.scheduled.empty() && k < 80; ++k) {
    d = policy_.OnSoundPose(kStick, Lead(k, z_at(Sample(k) + kLead), -speed), {kSnare, kTom});
    EXPECT_TRUE(d.cancelled.empty());
  }
  ASSERT_EQ(d.scheduled.size(), 1u);
  const int k0 = k - 1;  // the first sample whose prediction is inside the head
  EXPECT_LE(z_at(Sample(k0) + kLead), kHead);
  EXPECT_GT(z_at(Sample(k0 - 1) + kLead), kHead);
  const ScheduleSound s = d.scheduled[0];
  EXPECT_EQ(s.sound_id, 1u);
  EXPECT_EQ(s.sensor, kStick);
  EXPECT_EQ(s.instrument, kSnare);  // not the tom, 10 cm below
  EXPECT_EQ(s.t_ns, Sample(k0) + kLead);
  EXPECT_NEAR(s.strike_speed, speed, 1e-12);  // along the inward normal
  EXPECT_FALSE(s.again);
  // The estimates of now follow the true motion: at the last two before the release the stick
  // reaches the head within a sample of the sound's time, well inside the 30 ms tolerance.
  const int64_t release = s.t_ns - kRelease;
  for (int j = k0 + 1; Sample(j) < release; ++j) {
    EXPECT_TRUE(policy_.OnEstimateNow(kStick, Now(j, z_at(Sample(j)), -speed), Sample(j)).empty())
        << j;
    EXPECT_TRUE(policy_.Release(Sample(j)).empty());
  }
  EXPECT_EQ(policy_.pending(), 1u);
  EXPECT_TRUE(policy_.Release(release - 1).empty());
  EXPECT_EQ(policy_.Release(release), std::vector<uint64_t>{s.sound_id});
  EXPECT_EQ(policy_.pending(), 0u);
  // Released: a braking alarm now cancels nothing.
  EXPECT_TRUE(policy_.OnAlarm(kStick, Braking(), release).empty());
}

TEST_F(StrikePolicyTest, AFeintThatStopsShortIsCancelledOnBraking) {
  const ScheduleSound s = Strike(10);
  // The hand stops the stick 2 cm above the head: the bank's estimate of now says so.
  EXPECT_TRUE(policy_.OnEstimateNow(kStick, Now(11, kHead + 0.02, -0.3), Sample(11)).empty());
  const Decisions d = policy_.OnAlarm(kStick, Braking(), Sample(11));
  ASSERT_EQ(d.cancelled.size(), 1u);
  EXPECT_EQ(d.cancelled[0].sound_id, s.sound_id);
  EXPECT_EQ(d.cancelled[0].sensor, kStick);
  EXPECT_EQ(d.cancelled[0].instrument, kSnare);
  EXPECT_EQ(d.cancelled[0].evidence.reason, CancelReason::kBraking);
  EXPECT_STREQ(CancelReasonName(d.cancelled[0].evidence.reason), "braking");
  // Its evidence is the braking alarm's: the short-memory model, 4.5 sigma (copied, exact).
  EXPECT_EQ(d.cancelled[0].evidence.model, kShortMemory);
  EXPECT_EQ(d.cancelled[0].evidence.alarm, static_cast<uint32_t>(kAlarmBraking));
  EXPECT_EQ(d.cancelled[0].evidence.sigma, 4.5);
  EXPECT_EQ(policy_.pending(), 0u);
  EXPECT_TRUE(policy_.Release(s.t_ns).empty());  // cancelled, so never released
}

TEST_F(StrikePolicyTest, ABrakingAlarmWithNoEstimateOfNowCancels) {
  Strike(10);
  const Decisions d = policy_.OnAlarm(kStick, Braking(), Sample(11));
  ASSERT_EQ(d.cancelled.size(), 1u);
  EXPECT_EQ(d.cancelled[0].evidence.reason, CancelReason::kBraking);
}

TEST_F(StrikePolicyTest, ABrakingReboundWithin5mmOfTheInstrumentKeepsTheSound) {
  const ScheduleSound s = Strike(10);
  // 4 mm above the head, rebounding: within the 5 mm re-arm distance, the strike's own rebound.
  policy_.OnEstimateNow(kStick, Now(11, kHead + 0.004, 0.5), Sample(11));
  EXPECT_TRUE(policy_.OnAlarm(kStick, Braking(), Sample(11)).cancelled.empty());
  // Inside the head, too.
  policy_.OnEstimateNow(kStick, Now(12, kHead - 0.002, 0.5), Sample(12));
  EXPECT_TRUE(policy_.OnAlarm(kStick, Braking(), Sample(12)).cancelled.empty());
  // 6 mm above: the hand is stopping a stick that has not come down.
  policy_.OnEstimateNow(kStick, Now(13, kHead + 0.006, -0.1), Sample(13));
  const Decisions d = policy_.OnAlarm(kStick, Braking(), Sample(13));
  ASSERT_EQ(d.cancelled.size(), 1u);
  EXPECT_EQ(d.cancelled[0].sound_id, s.sound_id);
  EXPECT_TRUE(policy_.Near(kSnare, {0, 0, kHead + 0.0049}));
  EXPECT_FALSE(policy_.Near(kSnare, {0, 0, kHead + 0.0051}));
}

TEST_F(StrikePolicyTest, AStrikeRearmsOnlyOnceTheTipHasLeftBy5mm) {
  Strike(10);
  // Noise about the surface: 4 mm out and back in strikes nothing.
  Decisions d = policy_.OnSoundPose(kStick, Lead(11, kHead + 0.004, 0.2), {kSnare});
  EXPECT_TRUE(d.empty());
  d = policy_.OnSoundPose(kStick, Lead(12, kHead - 0.001, -0.2), {kSnare});
  EXPECT_TRUE(d.scheduled.empty());
  // 6 mm out: re-armed, and the next entry is a strike of its own.
  d = policy_.OnSoundPose(kStick, Lead(13, kHead + 0.006, 0.5), {kSnare});
  ASSERT_EQ(d.rearmed.size(), 1u);
  EXPECT_EQ(d.rearmed[0].sensor, kStick);
  EXPECT_EQ(d.rearmed[0].instrument, kSnare);
  EXPECT_FALSE(d.rearmed[0].inside);
  const ScheduleSound second = Strike(14, 1.0);
  EXPECT_EQ(second.sound_id, 2u);
  EXPECT_EQ(second.t_ns, Sample(14) + kLead);
  EXPECT_NEAR(second.strike_speed, 1.0, 1e-12);
}

TEST_F(StrikePolicyTest, APredictionThatOvershootsThroughTheInstrumentDoesNotStrikeAgainFromBelow) {
  Strike(10);
  // The prediction carries the motion on through the 3 cm slab and out below it...
  Decisions d = policy_.OnSoundPose(kStick, Lead(11, kHead - 0.04, -2.0), {kSnare});
  EXPECT_TRUE(d.empty());
  // ...and back up into it: the tip left on the other side from where it entered.
  d = policy_.OnSoundPose(kStick, Lead(12, kHead - 0.02, 1.0), {kSnare});
  EXPECT_TRUE(d.scheduled.empty());
  // Out above by 6 mm it re-arms.
  d = policy_.OnSoundPose(kStick, Lead(13, kHead + 0.006, 1.0), {kSnare});
  EXPECT_EQ(d.rearmed.size(), 1u);
}

TEST_F(StrikePolicyTest, AnotherAlarmKeepsASoundTheStickReachesWithin50msAfterItsTime) {
  const ScheduleSound s = Strike(10);
  // The next prediction (for the sound's time plus a sample) is above the head, coming down
  // at 0.5 m/s: it reaches the head 45 ms after the sound's time. Kept.
  const double v = 0.5;
  TipPose p = Lead(11, 0, -v);
  p.p_W.z() = kHead + v * (0.045 - (p.target_t_ns - s.t_ns) * 1e-9);
  policy_.OnSoundPose(kStick, p, {kSnare});
  EXPECT_TRUE(policy_.OnAlarm(kStick, Outlier(), Sample(11)).empty());
  // Reaching it 60 ms after: cancelled.
  p = Lead(12, 0, -v);
  p.p_W.z() = kHead + v * (0.060 - (p.target_t_ns - s.t_ns) * 1e-9);
  policy_.OnSoundPose(kStick, p, {kSnare});
  const Decisions d = policy_.OnAlarm(kStick, Outlier(30.0), Sample(12));
  ASSERT_EQ(d.cancelled.size(), 1u);
  EXPECT_EQ(d.cancelled[0].sound_id, s.sound_id);
  EXPECT_EQ(d.cancelled[0].evidence.reason, CancelReason::kNotReaching);
  // Its evidence is the innovation alarm's: the model whose innovation it was, sqrt(nis).
  EXPECT_EQ(d.cancelled[0].evidence.model, kConstantAcceleration);
  EXPECT_EQ(d.cancelled[0].evidence.alarm, static_cast<uint32_t>(kAlarmInnovationOutlier));
  EXPECT_EQ(d.cancelled[0].evidence.sigma, std::sqrt(30.0));
}

TEST_F(StrikePolicyTest, AResetOrAModelSwitchCancelsWithItsOwnKindAndSigma) {
  Strike(10);
  TipPose p = Lead(11, kHead + 0.2, 0.5);  // going away: reaches nothing
  policy_.OnSoundPose(kStick, p, {kSnare});
  const Decisions d = policy_.OnAlarm(kStick, {kAlarmModelSwitch, 11, 2.5}, Sample(11));
  ASSERT_EQ(d.cancelled.size(), 1u);
  EXPECT_EQ(d.cancelled[0].evidence.reason, CancelReason::kNotReaching);
  EXPECT_EQ(d.cancelled[0].evidence.alarm, static_cast<uint32_t>(kAlarmModelSwitch));
  EXPECT_EQ(d.cancelled[0].evidence.model, 11u);
  EXPECT_EQ(d.cancelled[0].evidence.sigma, 2.5);
  Strike(13);
  policy_.OnSoundPose(kStick, Lead(14, kHead + 0.2, 0.5), {kSnare});
  const Decisions r = policy_.OnAlarm(kStick, {kAlarmReset, 0, 0.0}, Sample(14));
  ASSERT_EQ(r.cancelled.size(), 1u);
  EXPECT_EQ(r.cancelled[0].evidence.alarm, static_cast<uint32_t>(kAlarmReset));
  EXPECT_EQ(r.cancelled[0].evidence.sigma, 0.0);
}

TEST_F(StrikePolicyTest,
       AnOvershootSeenAtTheLastSamplesIsCancelledRearmedAndScheduledAgainUnchecked) {
  const int k0 = 10;
  const ScheduleSound s = Strike(k0);
  const int64_t release = s.t_ns - kRelease;
  // The stick, by the bank, stays 5 cm above, coming down at 0.5 m/s: it would reach the head
  // 100 ms from now, later than the sound's time plus 30 ms. Until the last two samples before
  // the release (k0 + 6 and k0 + 7 at 120 Hz with the sound 1/15 s ahead) nothing is checked.
  const double z_late = kHead + 0.05, v_late = -0.5;
  int k = k0 + 1;
  for (; Sample(k) + 2 * kDt <= release; ++k) {
    EXPECT_TRUE(policy_.OnEstimateNow(kStick, Now(k, z_late, v_late), Sample(k)).empty()) << k;
  }
  EXPECT_EQ(k, k0 + 6);
  TipPose late = Now(k, z_late, v_late);
  late.model = kShortMemory;
  Decisions d = policy_.OnEstimateNow(kStick, late, Sample(k));
  ASSERT_EQ(d.cancelled.size(), 1u);
  EXPECT_EQ(d.cancelled[0].sound_id, s.sound_id);
  EXPECT_EQ(d.cancelled[0].evidence.reason, CancelReason::kLateArrival);
  // The evidence: the estimate's model, no alarm, and the lateness in tolerances: the stick
  // reaches the head 100 ms from now, (100 ms - the 16.7 ms to the sound's time) / 30 ms. The
  // crossing is bisected to well under 1e-3 tolerances (30 us).
  EXPECT_EQ(d.cancelled[0].evidence.model, kShortMemory);
  EXPECT_EQ(d.cancelled[0].evidence.alarm, 0u);
  const double to_sound = (s.t_ns - Sample(k)) * 1e-9;
  EXPECT_NEAR(d.cancelled[0].evidence.sigma, (0.05 / 0.5 - to_sound) / 0.03, 1e-3);
  ASSERT_EQ(d.rearmed.size(), 1u);
  EXPECT_TRUE(d.rearmed[0].inside);
  // The predicted tip still inside: the next sound-lead pose schedules the strike again, a
  // lead later.
  d = policy_.OnSoundPose(kStick, Lead(k, kHead - 0.015, -0.5), {kSnare});
  ASSERT_EQ(d.scheduled.size(), 1u);
  const ScheduleSound again = d.scheduled[0];
  EXPECT_TRUE(again.again);
  EXPECT_EQ(again.t_ns, Sample(k) + kLead);
  // At its own last samples the same late stick does not cancel it.
  for (++k; Sample(k) < again.t_ns - kRelease; ++k) {
    EXPECT_TRUE(policy_.OnEstimateNow(kStick, Now(k, z_late, v_late), Sample(k)).cancelled.empty())
        << k;
  }
  EXPECT_EQ(policy_.Release(again.t_ns - kRelease), std::vector<uint64_t>{again.sound_id});
}

TEST_F(StrikePolicyTest, AStickThatReachesWithin30msAtTheLastSamplesIsKept) {
  const int k0 = 10;
  const ScheduleSound s = Strike(k0);
  // At k0 + 6 (sound 16.7 ms ahead) the stick is where, at 1 m/s, it reaches the head 25 ms
  // after the sound's time: kept. At k0 + 7 it is where it reaches it 35 ms after: cancelled.
  const double v = 1.0;
  policy_.OnEstimateNow(kStick, Now(k0 + 5, kHead + 0.1, -v), Sample(k0 + 5));
  auto z_for = [&](int k, double late_s) {
    return kHead + v * ((s.t_ns - Sample(k)) * 1e-9 + late_s);
  };
  EXPECT_TRUE(
      policy_.OnEstimateNow(kStick, Now(k0 + 6, z_for(k0 + 6, 0.025), -v), Sample(k0 + 6)).empty());
  const Decisions d =
      policy_.OnEstimateNow(kStick, Now(k0 + 7, z_for(k0 + 7, 0.035), -v), Sample(k0 + 7));
  ASSERT_EQ(d.cancelled.size(), 1u);
  EXPECT_EQ(d.cancelled[0].evidence.reason, CancelReason::kLateArrival);
  // 35 ms late against the 30 ms tolerance (bisected to well under 1e-3 of it).
  EXPECT_NEAR(d.cancelled[0].evidence.sigma, 0.035 / 0.030, 1e-3);
}

TEST_F(StrikePolicyTest, AStickMovingAwayAtTheLastSamplesIsAtTheMostLateness) {
  const int k0 = 10;
  Strike(k0);
  policy_.OnEstimateNow(kStick, Now(k0 + 5, kHead + 0.02, 0.5), Sample(k0 + 5));
  const Decisions d = policy_.OnEstimateNow(kStick, Now(k0 + 6, kHead + 0.02, 0.5), Sample(k0 + 6));
  ASSERT_EQ(d.cancelled.size(), 1u);
  EXPECT_EQ(d.cancelled[0].evidence.reason, CancelReason::kLateArrival);
  EXPECT_EQ(d.cancelled[0].evidence.sigma, StrikePolicy::kMaxLateness);
}

TEST_F(StrikePolicyTest, AStickAlreadyInsideAtTheLastSamplesReachesTheInstrument) {
  const int k0 = 10;
  Strike(k0);
  policy_.OnEstimateNow(kStick, Now(k0 + 5, kHead + 0.01, -1.0), Sample(k0 + 5));
  // Struck early and rebounding out fast: it has reached the head, the sound is kept.
  EXPECT_TRUE(
      policy_.OnEstimateNow(kStick, Now(k0 + 6, kHead - 0.001, 2.0), Sample(k0 + 6)).empty());
}

TEST_F(StrikePolicyTest, AlarmsAndEstimatesConcernOnlyTheirOwnStick) {
  const ScheduleSound mine = Strike(10);
  const Decisions other =
      policy_.OnSoundPose(kOtherStick, Lead(10, 0.7 - 0.01, -1.0), {kSnare, kTom});
  ASSERT_EQ(other.scheduled.size(), 1u);
  EXPECT_EQ(other.scheduled[0].instrument, kTom);
  EXPECT_EQ(other.scheduled[0].sound_id, mine.sound_id + 1);
  const Decisions d = policy_.OnAlarm(kOtherStick, Braking(), Sample(11));
  ASSERT_EQ(d.cancelled.size(), 1u);
  EXPECT_EQ(d.cancelled[0].sound_id, other.scheduled[0].sound_id);
  EXPECT_EQ(policy_.pending(), 1u);
  // An alarm other than braking for a stick with no sound-lead pose yet decides nothing.
  EXPECT_TRUE(policy_.OnAlarm(5, Outlier(), Sample(11)).empty());
  // Instruments the caller does not schedule for are not struck.
  EXPECT_TRUE(policy_.OnSoundPose(3, Lead(12, kHead - 0.01, -1.0), {}).empty());
}

TEST_F(StrikePolicyTest, BadInputIsRefusedWithAClearMessage) {
  DSIM_EXPECT_THROWS_MESSAGE(
      policy_.OnSoundPose(kStick, Lead(1, std::numeric_limits<double>::quiet_NaN(), -1.0),
                          {kSnare}),
      std::invalid_argument, "sensor 1 has a non-finite position or velocity; validate poses");
  DSIM_EXPECT_THROWS_MESSAGE(
      policy_.OnEstimateNow(kStick, Now(1, kHead, std::numeric_limits<double>::infinity()),
                            Sample(1)),
      std::invalid_argument, "OnEstimateNow: sensor 1 has a non-finite");
  EXPECT_EQ(policy_.pending(), 0u);
  Strike(2);
  DSIM_EXPECT_THROWS_MESSAGE(
      policy_.OnAlarm(kStick, Braking(std::numeric_limits<double>::quiet_NaN()), Sample(3)),
      std::invalid_argument,
      "sensor 1 has an alarm of kind 4 with sigma -?nan; it must be a finite");
  DSIM_EXPECT_THROWS_MESSAGE(policy_.OnAlarm(kStick, Outlier(-4.0), Sample(3)),
                             std::invalid_argument, "kind 2 with sigma -?nan");
  DSIM_EXPECT_THROWS_MESSAGE(policy_.OnAlarm(kStick, {kAlarmModelSwitch, 11, -1.0}, Sample(3)),
                             std::invalid_argument, "kind 1 with sigma -1\\.0+; it must be");
  EXPECT_EQ(policy_.pending(), 1u);  // nothing cancelled by a refused alarm
  StrikePolicyOptions o;
  o.arrival_tolerance_s = -0.01;
  DSIM_EXPECT_THROWS_MESSAGE(StrikePolicy(slabs_, o), std::invalid_argument,
                             "arrival_tolerance_s is -0\\.01.*must be a finite value >= 0");
  o = {};
  o.release_s = std::numeric_limits<double>::quiet_NaN();
  DSIM_EXPECT_THROWS_MESSAGE(StrikePolicy(slabs_, o), std::invalid_argument,
                             "release_s is .*must be a finite value");
}

// Contact forecasts of one stroke: the contact at 1.000 s, forecast from samples 14 ms apart.
ContactForecast Forecast(double sample_s, double contact_s, double sigma_s) {
  ContactForecast f;
  f.sample_t_ns = static_cast<int64_t>(std::llround(sample_s * 1e9));
  f.contact = true;
  f.contact_t_ns = static_cast<int64_t>(std::llround(contact_s * 1e9));
  f.sigma_s = sigma_s;
  f.speed = 2.0;
  return f;
}
constexpr int64_t kInterval = 14'000'000;  // ns

TEST(StrikePolicyContact, SchedulesTheContactOnceItIsWithinTheLead) {
  Slabs g;
  g.Add(kSnare, kHead, 0.02);
  StrikePolicy policy(g);
  ContactRule rule;  // 1/15 s ahead
  // 100 ms ahead: not yet (the next sample, 14 ms on, still leaves more than the lead).
  EXPECT_TRUE(policy.OnContactForecast(kStick, kSnare, Forecast(0.900, 1.0, 0.002), rule, kInterval)
                  .scheduled.empty());
  // 75 ms ahead: the next sample would be 61 ms ahead, inside the lead: schedule now, for the
  // contact itself.
  const Decisions d =
      policy.OnContactForecast(kStick, kSnare, Forecast(0.925, 1.0, 0.002), rule, kInterval);
  ASSERT_EQ(d.scheduled.size(), 1u);
  EXPECT_EQ(d.scheduled[0].t_ns, 1'000'000'000);
  // One sound per stroke: later forecasts of the same contact schedule nothing.
  EXPECT_TRUE(
      policy.OnContactForecast(kStick, kSnare, Forecast(0.939, 1.001, 0.002), rule, kInterval)
          .scheduled.empty());
  // After the sound's time, with no contact imminent, the next stroke schedules again.
  ContactForecast away = Forecast(1.05, 0, 0);
  away.contact = false;
  policy.OnContactForecast(kStick, kSnare, away, rule, kInterval);
  EXPECT_EQ(policy.OnContactForecast(kStick, kSnare, Forecast(1.19, 1.25, 0.002), rule, kInterval)
                .scheduled.size(),
            1u);
}

TEST(StrikePolicyContact, NeverSchedulesSoonerThanTheLeadNorAnUncertainForecast) {
  Slabs g;
  g.Add(kSnare, kHead, 0.02);
  StrikePolicy policy(g);
  ContactRule rule;
  rule.max_sigma_s = 0.01;
  // 30 ms ahead, too uncertain: nothing; then certain: due a lead after the sample (late).
  EXPECT_TRUE(policy.OnContactForecast(kStick, kSnare, Forecast(0.97, 1.0, 0.02), rule, kInterval)
                  .scheduled.empty());
  const Decisions d =
      policy.OnContactForecast(kStick, kSnare, Forecast(0.97, 1.0, 0.005), rule, kInterval);
  ASSERT_EQ(d.scheduled.size(), 1u);
  EXPECT_EQ(d.scheduled[0].t_ns, static_cast<int64_t>(std::llround((0.97 + 1.0 / 15) * 1e9)));
}

TEST(StrikePolicyContact, CancelsOnlyOnEvidenceBeyondItsSigmas) {
  Slabs g;
  g.Add(kSnare, kHead, 0.02);
  StrikePolicy policy(g);
  ContactRule rule;
  rule.cancel_sigmas = 3;
  ASSERT_EQ(policy.OnContactForecast(kStick, kSnare, Forecast(0.925, 1.0, 0.002), rule, kInterval)
                .scheduled.size(),
            1u);
  // 25 ms later than the sound: within the 30 ms arrival tolerance, kept.
  EXPECT_TRUE(
      policy.OnContactForecast(kStick, kSnare, Forecast(0.939, 1.025, 0.002), rule, kInterval)
          .cancelled.empty());
  // 40 ms later with sigma 5 ms: (40 - 30) / 5 = 2 sigmas, under 3: kept.
  EXPECT_TRUE(
      policy.OnContactForecast(kStick, kSnare, Forecast(0.953, 1.040, 0.005), rule, kInterval)
          .cancelled.empty());
  // 50 ms later with sigma 5 ms: 4 sigmas: cancelled, naming them.
  const Decisions d =
      policy.OnContactForecast(kStick, kSnare, Forecast(0.967, 1.050, 0.005), rule, kInterval);
  ASSERT_EQ(d.cancelled.size(), 1u);
  EXPECT_EQ(d.cancelled[0].evidence.reason, CancelReason::kNotReaching);
  EXPECT_EQ(d.cancelled[0].evidence.alarm, 0u);
  EXPECT_NEAR(d.cancelled[0].evidence.sigma, 4.0, 1e-6);
}

TEST(StrikePolicyContact, RefusesBadForecasts) {
  Slabs g;
  g.Add(kSnare, kHead, 0.02);
  StrikePolicy policy(g);
  ContactForecast f = Forecast(0.9, 1.0, std::nan(""));
  DSIM_EXPECT_THROWS_MESSAGE(policy.OnContactForecast(kStick, kSnare, f, ContactRule(), kInterval),
                             std::invalid_argument, "sigma_s .*must be a finite value >= 0");
}

}  // namespace
}  // namespace dsim::musicworld
