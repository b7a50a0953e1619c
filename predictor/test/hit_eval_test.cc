#include "predictor/hit_eval.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "predictor/noise_model.h"
#include "predictor/synthetic.h"
#include "test/support/expect_throws.h"

namespace dsim::predictor {
namespace {

constexpr double kPi = 3.14159265358979323846;

Trace Stroke(double h, double feint_depth, double rate = 120) {
  // One stroke of 0.4 s from 0.25 m above the head: a hit (|cos|) or a feint (cos^2 to d above).
  Trace t;
  for (int k = 0; k * (1.0 / rate) < 0.4; ++k) {
    const double s = k / rate, u = s / 0.4;
    TraceSample p;
    p.t = s;
    const double z = feint_depth > 0
                         ? h + feint_depth + (0.25 - feint_depth) * std::pow(std::cos(kPi * u), 2)
                         : h + 0.25 * std::abs(std::cos(kPi * u));
    p.position = {0, 0, z};
    t.samples.push_back(p);
  }
  return t;
}

TEST(TrueHits, FindsTheContactsOfARebound) {
  // At 120 Hz and about 2 m/s no sample lies on the head; the V apex finds the contact.
  const auto hits = TrueHits(Stroke(0.8, 0), 0.8);
  ASSERT_EQ(hits.size(), 1u);
  EXPECT_NEAR(hits[0], 0.2, 1e-3);
  // A feint that stops 1 cm above the head is no hit.
  EXPECT_TRUE(TrueHits(Stroke(0.8, 0.01), 0.8).empty());
  // The synthetic drummer's own contact times, through measurement noise.
  SyntheticOptions o;
  o.duration_s = 20;
  const SyntheticTrace s = MakeSynthetic(o);
  const auto found = TrueHits(s.trace, o.drum_height);
  ASSERT_EQ(found.size(), s.hit_times.size());
  for (size_t k = 0; k < found.size(); ++k) EXPECT_NEAR(found[k], s.hit_times[k], 0.002) << k;
}

TEST(ScoreSounds, MatchesTheNearestSoundWithinTheWindowAndCountsTheRest) {
  HitEvalOptions o;
  std::vector<ScheduledSound> sounds(4);
  sounds[0].t = 1.004;  // on time (4 ms)
  sounds[1].t = 1.02;   // a second sound for the same hit: false
  sounds[2].t = 2.2;    // far from any hit: false
  sounds[3].t = 3.0;
  sounds[3].cancelled = true;  // cancelled: not sounded, so hit 3.0 is missed
  const HitScore r = ScoreSounds(sounds, {1.0, 3.0}, o);
  EXPECT_EQ(r.hits_true, 2);
  EXPECT_EQ(r.hits_on_time, 1);
  EXPECT_EQ(r.false_hits, 2);
  EXPECT_EQ(r.missed, 1);
  EXPECT_EQ(r.sounds, 3);
  EXPECT_EQ(r.cancelled, 1);
  EXPECT_NEAR(r.timing_error_ms_mean, 4.0, 1e-9);
  // A sound 30 ms off is matched (within 50 ms) but not on time (10 ms).
  sounds = {ScheduledSound{}};
  sounds[0].t = 1.03;
  const HitScore late = ScoreSounds(sounds, {1.0}, o);
  EXPECT_EQ(late.missed, 0);
  EXPECT_EQ(late.hits_on_time, 0);
  EXPECT_NEAR(late.timing_error_ms_mean, 30.0, 1e-9);
  // Of two sounds within the window, the nearer one is the hit's, whichever came first.
  sounds = std::vector<ScheduledSound>(2);
  sounds[0].t = 0.96;
  sounds[1].t = 1.005;
  const HitScore nearest = ScoreSounds(sounds, {1.0}, o);
  EXPECT_EQ(nearest.hits_on_time, 1);
  EXPECT_EQ(nearest.false_hits, 1);
  EXPECT_NEAR(nearest.timing_error_ms_mean, 5.0, 1e-9);
}

TEST(ScoreSounds, TellsTheFalseHitsByWhereTheyLie) {
  HitEvalOptions o;
  std::vector<ScheduledSound> sounds(5);
  sounds[0].t = 1.002;  // hit 1.0, on time
  sounds[1].t = 1.12;   // 120 ms after it: a second sound of a hit that sounded
  sounds[2].t = 2.09;   // 90 ms after hit 2.0, which nothing matched: too far from its contact
  sounds[3].t = 2.9;    // 300 ms from the nearest hit: near none
  sounds[4].t = 4.0;    // 1 s from any hit
  const HitScore r = ScoreSounds(sounds, {1.0, 2.0, 3.2}, o);
  EXPECT_EQ(r.false_hits, 4);
  EXPECT_EQ(r.false_second, 1);
  EXPECT_EQ(r.false_mistimed, 1);
  EXPECT_EQ(r.false_phantom, 2);
  EXPECT_EQ(r.missed, 2);
  // A sound between a sounded and a missed hit goes by the nearer of the two.
  sounds = std::vector<ScheduledSound>(2);
  sounds[0].t = 1.0;
  sounds[1].t = 1.12;  // 120 ms after the sounded hit, 80 ms before the missed one
  const HitScore between = ScoreSounds(sounds, {1.0, 1.2}, o);
  EXPECT_EQ(between.false_mistimed, 1);
  EXPECT_EQ(between.false_second, 0);
  // A missed hit stays missed where the sound of a hit 30 ms before it lies within its window.
  sounds = std::vector<ScheduledSound>(2);
  sounds[0].t = 1.0;
  sounds[1].t = 1.13;  // 100 ms after the missed hit at 1.03
  const HitScore flam = ScoreSounds(sounds, {1.0, 1.03}, o);
  EXPECT_EQ(flam.missed, 1);
  EXPECT_EQ(flam.false_mistimed, 1);
  EXPECT_EQ(flam.false_second, 0);
  // Merged per hand, they add up.
  const HitScore both = MergeScores(r, between);
  EXPECT_EQ(both.false_second + both.false_mistimed + both.false_phantom, both.false_hits);
  EXPECT_EQ(both.false_mistimed, 2);
}

TEST(ScheduleSounds, RawLagsByThePipelineAndPredictionsDoNot) {
  SyntheticOptions so;
  so.duration_s = 20;
  so.seed = 7;
  const SyntheticTrace s = MakeSynthetic(so);
  PredictorConfig c;
  c.noise = DefaultNoiseModel();
  HitEvalOptions o;
  o.lead_s = 0.03;  // short enough for raw's late sounds to fall in the match window
  const auto hits = TrueHits(s.trace, so.drum_height);
  const HitScore raw = ScoreSounds(ScheduleSounds(s.trace, HitMethod::kRaw, c, o), hits, o);
  // Raw sounds the lead after it sees the contact, two samples after the lowest one.
  EXPECT_GT(raw.timing_error_ms_mean, 1e3 * o.lead_s);
  EXPECT_LT(raw.timing_error_ms_mean, 1e3 * (o.lead_s + 3.0 / so.rate_hz));
  const HitScore kalman = ScoreSounds(ScheduleSounds(s.trace, HitMethod::kKalman, c, o), hits, o);
  EXPECT_LT(kalman.timing_error_ms_mean, raw.timing_error_ms_mean / 2);
}

TEST(ScheduleSounds, CancellationOnlyBeforeTheReleaseAndNeverForRawOrKalman) {
  SyntheticOptions so;
  so.duration_s = 30;
  so.seed = 3;
  const SyntheticTrace s = MakeSynthetic(so);
  PredictorConfig c;
  c.noise = DefaultNoiseModel();
  HitEvalOptions o;
  for (HitMethod m : {HitMethod::kRaw, HitMethod::kSmoothVelocity, HitMethod::kKalman}) {
    for (const auto& snd : ScheduleSounds(s.trace, m, c, o))
      EXPECT_FALSE(snd.cancelled) << HitMethodName(m);
  }
  const auto with_cancel = ScheduleSounds(s.trace, HitMethod::kKalmanCancel, c, o);
  const auto without = ScheduleSounds(s.trace, HitMethod::kKalman, c, o);
  // The Kalman schedule, some of it cancelled, and after a cancellation at the last samples
  // before a release, the stroke's sound scheduled again from a later sample.
  size_t k = 0;
  double last_cancel = -1;
  for (const auto& snd : with_cancel) {
    EXPECT_GE(snd.t, snd.decided_t + o.lead_s - 1e-12);  // the pipeline delay
    if (k < without.size() && snd.t == without[k].t && snd.decided_t == without[k].decided_t) {
      ++k;
    } else {
      EXPECT_GT(last_cancel, 0) << "a sound at " << snd.t
                                << " s that the Kalman schedule does not have";
      EXPECT_GT(snd.decided_t, last_cancel);
      EXPECT_LT(snd.decided_t, last_cancel + 0.1);
    }
    if (snd.cancelled) {
      EXPECT_LE(snd.cancelled_t, snd.t - o.release_s + 1e-12);
      last_cancel = snd.cancelled_t;
    }
  }
  EXPECT_EQ(k, without.size());
}

TEST(Bank, BrakingAlarmsComeForAFeintAndNotBeforeAHit) {
  // A stroke of the drummer's middling size (sensor_source --synthetic drum: 0.12-0.3 m, 0.22-
  // 0.45 s): from 0.2 m above the head, bottom at 0.15 s of 0.3 s.
  const double h = 0.8, A = 0.2, T = 0.3, contact = T / 2;
  PredictorConfig c;
  c.noise = DefaultNoiseModel();
  std::mt19937_64 rng(5);
  std::normal_distribution<double> noise(0, 0.0005);  // the drummer's default noise
  for (int trial = 0; trial < 20; ++trial) {
    for (double depth : {0.0, 0.01, 0.03}) {
      SensorPredictor bank(Model::kMultipleModel, c);
      double first = -1;
      for (int k = 0; k / 120.0 < T; ++k) {
        const double t = k / 120.0, u = t / T;
        const double z = depth > 0 ? h + depth + (A - depth) * std::pow(std::cos(kPi * u), 2)
                                   : h + A * std::abs(std::cos(kPi * u));
        const Eigen::Vector3d y =
            Eigen::Vector3d(0, 0, z) + Eigen::Vector3d(noise(rng), noise(rng), noise(rng));
        std::vector<Alarm> alarms;
        ASSERT_TRUE(bank.Add(t, y, nullptr, &alarms));
        for (const Alarm& a : alarms) {
          if (a.kind == Alarm::kBraking && first < 0) first = a.t;
        }
      }
      if (depth == 0) {
        EXPECT_TRUE(first < 0 || first > contact) << "a hit braked at " << first << " s";
      } else {
        // Braking starts at u = 0.25; the alarm leaves at least 2 samples before the bottom,
        // the time a sound decided a lead ahead has before its release.
        EXPECT_GT(first, T / 4) << "depth " << depth;
        EXPECT_LT(first, contact - 2.0 / 120) << "depth " << depth;
      }
    }
  }
}

// On generated drummers (seeds not shipped), the cancellation removes most of the false hits
// that the Kalman schedule alone sounds (most are feints), and misses few hits.
TEST(ScheduleSounds, CancellationRemovesMostFalseHitsAndKeepsTheHits) {
  PredictorConfig c;
  c.noise = DefaultNoiseModel();
  HitEvalOptions o;
  int kalman_false = 0, cancel_false = 0, hits_true = 0, cancel_missed = 0;
  for (uint64_t seed : {11, 12, 13}) {
    SyntheticOptions so;
    so.duration_s = 30;
    so.seed = seed;
    const SyntheticTrace s = MakeSynthetic(so);
    const auto hits = TrueHits(s.trace, so.drum_height);
    const HitScore kalman = ScoreSounds(ScheduleSounds(s.trace, HitMethod::kKalman, c, o), hits, o);
    const HitScore cancel =
        ScoreSounds(ScheduleSounds(s.trace, HitMethod::kKalmanCancel, c, o), hits, o);
    // Only sounds of the Kalman schedule are cancelled: the hits on time are kept.
    EXPECT_GE(cancel.hits_on_time, kalman.hits_on_time - 1) << "seed " << seed;
    kalman_false += kalman.false_hits;
    cancel_false += cancel.false_hits;
    hits_true += cancel.hits_true;
    cancel_missed += cancel.missed;
  }
  EXPECT_GT(kalman_false, 20);                // 15 % of the strokes are feints
  EXPECT_LE(3 * cancel_false, kalman_false);  // at least two thirds removed
  EXPECT_LE(cancel_missed, 0.03 * hits_true);
}

TEST(ShortMemoryFit, RecoversAConstantAccelerationAtTheLatestSample) {
  ShortMemoryFit fit(5);
  const Eigen::Vector3d p0(0.1, -0.2, 1.0), v0(2.0, 0.0, -3.0), a0(0.0, 1.0, 30.0);
  for (int k = 0; k < 5; ++k) {
    EXPECT_FALSE(fit.ready());
    const double t = k / 120.0;
    fit.Add(t, p0 + v0 * t + 0.5 * a0 * t * t);
  }
  ASSERT_TRUE(fit.ready());
  const double t = 4 / 120.0;
  EXPECT_LT((fit.position() - (p0 + v0 * t + 0.5 * a0 * t * t)).norm(), 1e-9);
  EXPECT_LT((fit.velocity() - (v0 + a0 * t)).norm(), 1e-7);
  EXPECT_LT((fit.acceleration() - a0).norm(), 1e-5);
  // Moving down and decelerating: braking by the acceleration's component against the motion.
  const Eigen::Vector3d v = v0 + a0 * t;
  EXPECT_NEAR(fit.braking(), -a0.dot(v) / v.norm(), 1e-5);
  EXPECT_GT(fit.braking(), 0);
  fit.Reset();
  EXPECT_FALSE(fit.ready());
  EXPECT_THROW(ShortMemoryFit(3), std::invalid_argument);
}

TEST(ShortMemoryFit, ItsAccelerationNoiseIsTheLeastSquaresFactorOverDtSquared) {
  // n = 5: sum (u^2 - 2)^2 over u = -2..2 is 14, the acceleration twice the quadratic
  // coefficient: c_5 = 2 / sqrt(14).
  EXPECT_NEAR(ShortMemoryFit::AccelerationSigmaFactor(5), 2 / std::sqrt(14.0), 1e-15);
  // n = 3 interpolates: a = (y0 - 2 y1 + y2) / dt^2, of sigma sqrt(1 + 4 + 1) sigma_p / dt^2.
  EXPECT_NEAR(ShortMemoryFit::AccelerationSigmaFactor(3), std::sqrt(6.0), 1e-15);
  DSIM_EXPECT_THROWS_MESSAGE(ShortMemoryFit::AccelerationSigmaFactor(2), std::invalid_argument,
                             "at least 3 samples; got 2");
  // The fit's own factor, from (A^T A)^-1 at the samples' times, is c_n^2 / dt^4 for equally
  // spaced samples, at any rate and start time (to rounding of the 3x3 solve).
  for (int n : {4, 5, 7, 10}) {
    for (double dt : {1 / 120.0, 1 / 72.0}) {
      ShortMemoryFit fit(n);
      for (int k = 0; k < n; ++k) fit.Add(1e3 + k * dt, Eigen::Vector3d::Zero());
      ASSERT_TRUE(fit.ready());
      const double c = ShortMemoryFit::AccelerationSigmaFactor(n);
      EXPECT_NEAR(std::sqrt(fit.acceleration_variance_factor()) * dt * dt, c, 1e-6 * c)
          << "n " << n << ", dt " << dt;
    }
  }
}

TEST(ShortMemoryFit, TheSpreadOfItsBrakingUnderNoiseIsBrakingSigma) {
  // Monte Carlo: 5 samples at 120 Hz of a stick moving at 2 m/s along a slant (no true
  // acceleration), with independent noise of different sigma per axis. The spread of the fitted
  // acceleration per axis and of braking() must be the ones predicted. With M trials the
  // sample standard deviation has a relative standard error of 1/sqrt(2 (M - 1)); the test
  // allows 4 of them (0.9 % at M = 100000).
  constexpr int kTrials = 100000, kN = 5;
  const double dt = 1 / 120.0;
  const Eigen::Vector3d sigma_p(0.0003, 0.0005, 0.0008);  // m
  const Eigen::Vector3d r = sigma_p.cwiseProduct(sigma_p);
  const Eigen::Vector3d v = Eigen::Vector3d(1.0, 0.5, -2.0).normalized() * 2.0;
  std::mt19937_64 rng(7);
  std::normal_distribution<double> unit(0, 1);
  Eigen::Vector3d sum_a2 = Eigen::Vector3d::Zero();
  double sum_b = 0, sum_b2 = 0, predicted = 0;
  for (int trial = 0; trial < kTrials; ++trial) {
    ShortMemoryFit fit(kN);
    for (int k = 0; k < kN; ++k) {
      const Eigen::Vector3d e(unit(rng), unit(rng), unit(rng));
      fit.Add(k * dt, v * (k * dt) + sigma_p.cwiseProduct(e));
    }
    ASSERT_TRUE(fit.ready());
    sum_a2 += fit.acceleration().cwiseProduct(fit.acceleration());
    sum_b += fit.braking();
    sum_b2 += fit.braking() * fit.braking();
    predicted = fit.braking_sigma(r);  // the same at every trial to first order
  }
  const double tolerance = 4 / std::sqrt(2.0 * (kTrials - 1));
  const double c5 = ShortMemoryFit::AccelerationSigmaFactor(kN);
  for (int i = 0; i < 3; ++i) {
    const double measured = std::sqrt(sum_a2(i) / kTrials);  // the true acceleration is 0
    const double expected = c5 * sigma_p(i) / (dt * dt);
    EXPECT_NEAR(measured / expected, 1.0, tolerance) << "axis " << i;
  }
  const double mean_b = sum_b / kTrials;
  const double spread_b = std::sqrt(sum_b2 / kTrials - mean_b * mean_b);
  const Eigen::Vector3d u = v.normalized();
  const double expected_b = c5 * std::sqrt(u.cwiseProduct(u).dot(r)) / (dt * dt);
  // braking_sigma takes the direction as the fitted velocity's; its trial-to-trial change is
  // second order (the velocity's noise, ~0.1 m/s, against 2 m/s).
  EXPECT_NEAR(predicted / expected_b, 1.0, 0.01);
  EXPECT_NEAR(spread_b / expected_b, 1.0, tolerance);
  // Unbiased to first order; the second-order bias (the direction is the fitted velocity's,
  // whose noise correlates with the acceleration's across the motion) is a few per cent of the
  // spread at 2 m/s.
  EXPECT_LT(std::abs(mean_b), 0.1 * expected_b);
}

TEST(Bank, TheBrakingThresholdFromTheDefaultNoiseModelIsNearTheOld8MetresPerSecondSquared) {
  // bank_brake_sigmas standard deviations of the 5-sample fit at 120 Hz with the default noise
  // model's position noise, for a motion along each axis: 6.8, 5.9 and 8.6 m/s^2. A drum stroke
  // is vertical (z), where a constant 8 m/s^2 was the threshold before.
  const PredictorConfig c;
  const NoiseModel& m = DefaultNoiseModel();
  const double dt = 1 / 120.0;
  Eigen::Vector3d threshold;
  for (int i = 0; i < 3; ++i) {
    threshold(i) = c.bank_brake_sigmas *
                   ShortMemoryFit::AccelerationSigmaFactor(c.bank_brake_samples) *
                   std::sqrt(m.constant_acceleration.r(i)) / (dt * dt);
  }
  EXPECT_NEAR(threshold.z(), 8.0, 1.0);
  EXPECT_GT(threshold.minCoeff(), 5.0);
  EXPECT_LT(threshold.maxCoeff(), 10.0);
  // The fit's own sigma for a vertical motion sampled at 120 Hz is the same threshold.
  ShortMemoryFit fit(c.bank_brake_samples);
  for (int k = 0; k < c.bank_brake_samples; ++k) fit.Add(k * dt, {0, 0, 1.0 - 2.0 * k * dt});
  ASSERT_TRUE(fit.ready());
  EXPECT_NEAR(c.bank_brake_sigmas * fit.braking_sigma(m.constant_acceleration.r), threshold.z(),
              1e-6 * threshold.z());
}

TEST(Bank, ABrakingAlarmCarriesItsSigmaSquaredAndTheShortMemoryModel) {
  // A stick at 1 m/s down, braking at 60 m/s^2 from t = 0.1 s (a feint stopping short).
  PredictorConfig c;
  c.noise = DefaultNoiseModel();
  SensorPredictor bank(Model::kMultipleModel, c);
  std::vector<Alarm> braking;
  for (int k = 0; k < 20; ++k) {
    const double t = k / 120.0, tb = std::max(0.0, t - 0.1);
    const double z = 1.0 - t + 30.0 * tb * tb;
    std::vector<Alarm> alarms;
    ASSERT_TRUE(bank.Add(t, {0, 0, z}, nullptr, &alarms));
    const ShortMemoryFit* fit = bank.short_memory();
    ASSERT_NE(fit, nullptr);
    for (const Alarm& a : alarms) {
      if (a.kind != Alarm::kBraking) continue;
      braking.push_back(a);
      // nis is the square of the deceleration over its sigma under the noise model (the motion
      // along z: the z axis's position noise).
      const double sigma = fit->braking_sigma(c.noise.constant_acceleration.r);
      EXPECT_NEAR(
          sigma,
          std::sqrt(fit->acceleration_variance_factor() * c.noise.constant_acceleration.r.z()),
          1e-9 * sigma);
      EXPECT_NEAR(a.nis, std::pow(fit->braking() / sigma, 2), 1e-9 * a.nis);
    }
  }
  ASSERT_FALSE(braking.empty());
  for (const Alarm& a : braking) {
    EXPECT_EQ(a.from_model, kCodeBankShortMemory);
    EXPECT_EQ(a.to_model, kCodeBankShortMemory);
    EXPECT_GT(a.nis, c.bank_brake_sigmas * c.bank_brake_sigmas);
    EXPECT_EQ(a.lead, 0.0);
  }
}

TEST(ScheduleSounds, EveryCancellationNamesItsEvidence) {
  PredictorConfig c;
  c.noise = DefaultNoiseModel();
  HitEvalOptions o;
  SyntheticOptions so;
  so.duration_s = 30;
  so.seed = 12;
  const SyntheticTrace s = MakeSynthetic(so);
  const auto sounds = ScheduleSounds(s.trace, HitMethod::kKalmanCancel, c, o);
  const HitScore score = ScoreSounds(sounds, TrueHits(s.trace, so.drum_height), o);
  int cancelled = 0;
  for (const ScheduledSound& snd : sounds) {
    if (!snd.cancelled) continue;
    ++cancelled;
    const musicworld::CancelEvidence& e = snd.evidence;
    switch (e.reason) {
      case musicworld::CancelReason::kBraking:
        EXPECT_EQ(e.alarm, static_cast<uint32_t>(Alarm::kBraking));
        EXPECT_EQ(e.model, kCodeBankShortMemory);
        EXPECT_GT(e.sigma, c.bank_brake_sigmas);  // an alarm raised above the threshold
        break;
      case musicworld::CancelReason::kNotReaching:
        EXPECT_NE(e.alarm, static_cast<uint32_t>(Alarm::kBraking));
        EXPECT_GE(e.sigma, 0.0);
        break;
      case musicworld::CancelReason::kLateArrival:
        EXPECT_EQ(e.alarm, 0u);
        EXPECT_EQ(e.model, kCodeBankShortMemory);
        EXPECT_GT(e.sigma, 1.0);  // later than the tolerance
        EXPECT_LE(e.sigma, musicworld::StrikePolicy::kMaxLateness);
        break;
    }
  }
  EXPECT_GT(cancelled, 0);
  EXPECT_EQ(score.cancelled, cancelled);
  size_t by_reason = 0;
  for (const auto& sigmas : score.cancel_sigmas) by_reason += sigmas.size();
  EXPECT_EQ(static_cast<int>(by_reason), cancelled);
  // The summary of one reason's sigmas.
  const CancelSummary none = SummariseCancellations({});
  EXPECT_EQ(none.count, 0);
  EXPECT_EQ(none.sigma_max, 0.0);
  const CancelSummary some = SummariseCancellations({4.0, 3.0, 9.0});
  EXPECT_EQ(some.count, 3);
  EXPECT_EQ(some.sigma_min, 3.0);
  EXPECT_EQ(some.sigma_median, 4.0);
  EXPECT_EQ(some.sigma_max, 9.0);
  // Merged scores pool them.
  const HitScore twice = MergeScores(score, score);
  for (size_t k = 0; k < 3; ++k)
    EXPECT_EQ(twice.cancel_sigmas[k].size(), 2 * score.cancel_sigmas[k].size());
}
}  // namespace
}  // namespace dsim::predictor

namespace dsim::predictor {
namespace {

TEST(ScheduleContactSounds, TheRhythmBankSoundsAnExactAlternationOnTime) {
  // Two hands alternating every 0.25 s (each hand every 0.5 s), each hit known at its time; the
  // hand's trace only gives the clock (10 ms frames). Once a hand has two known hits its own
  // last interval is exact, and the kit's one-tatum grid, which gives this hand the other hand's
  // beats, scores no better than 0 (one on time, one false alarm per beat pair): every sound
  // from the hand's third hit on is at a hit to floating-point precision, and none is false.
  Trace hand;
  for (int k = 0; k < 460; ++k) {  // to 4.6 s: the next beat after the last hit, 5 s, not yet due
    TraceSample s;
    s.t = 0.004 + 0.01 * k;
    s.position = {0, 0, 0.3};
    hand.samples.push_back(s);
  }
  std::vector<KitHit> kit;
  std::vector<double> own;
  for (int k = 0; k < 18; ++k) {
    const double t = 0.5 + 0.25 * k;
    kit.push_back({t, k % 2, t});
    if (k % 2 == 0) own.push_back(t);
  }
  ContactScheduleOptions o;
  o.bank_min_score = -1;  // every forecast speaks
  const auto head = [](double) { return 0.0; };
  const auto lag = [](double) { return 0.0; };
  const std::vector<ScheduledSound> sounds =
      ScheduleContactSounds(hand, head, lag, kit, 0, ContactMethod::kRhythmBank, o);
  int exact = 0;
  for (const ScheduledSound& s : sounds) {
    if (s.t < own[2] - 0.01) continue;  // the warm-up
    double d = 1e9;
    for (double h : own) d = std::min(d, std::abs(s.t - h));
    EXPECT_LT(d, 1e-9) << "a sound at " << s.t;
    exact += d < 1e-9;
  }
  // Hits 3..9 of the hand, each sounded once.
  EXPECT_EQ(exact, static_cast<int>(own.size()) - 2);
}

}  // namespace
}  // namespace dsim::predictor
