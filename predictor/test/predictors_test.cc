#include "predictor/predictors.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>
#include <string>

#include "predictor/evaluate.h"
#include "predictor/noise_model.h"
#include "predictor/synthetic.h"
#include "test/support/expect_throws.h"

namespace dsim::predictor {
namespace {

constexpr double kPi = 3.14159265358979323846;

double AngleBetween(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b) {
  return QuaternionLog(a.conjugate() * b).norm();
}

TEST(Orientation, ExpAndLogAreInverseAndUseTheHalfAngle) {
  const Eigen::Vector3d v(0.3, -1.2, 0.7);
  EXPECT_LT((QuaternionLog(QuaternionExp(v)) - v).norm(), 1e-12);
  const Eigen::Quaterniond q = QuaternionExp(Eigen::Vector3d(0, 0, kPi / 2));
  EXPECT_NEAR(q.w(), std::cos(kPi / 4),
              1e-15);  // cos of half the angle in w (eqs. 3.21-3.22 swap them)
  EXPECT_NEAR(q.z(), std::sin(kPi / 4), 1e-15);
  EXPECT_LT(
      AngleBetween(q, Eigen::Quaterniond(Eigen::AngleAxisd(kPi / 2, Eigen::Vector3d::UnitZ()))),
      1e-12);
}

// q(t) = q0 exp(w t) with a constant body-frame rate: the re-linearised filter's rotation
// vector moves at constant velocity, which it tracks exactly.
TEST(Orientation, ConstantAngularVelocityIsPredictedExactly) {
  const Eigen::Quaterniond q0(Eigen::AngleAxisd(0.4, Eigen::Vector3d(1, 2, 3).normalized()));
  const Eigen::Vector3d w(1.5, -0.7, 3.0);  // rad/s, body frame
  auto at = [&](double t) { return q0 * QuaternionExp(w * t); };
  KinematicNoise noise;
  noise.q.setConstant(100);
  noise.r.setConstant(1e-6);
  OrientationFilter f(noise);
  double t = 0;
  for (int k = 0; k < 400; ++k, t += 0.01) f.Update(t, at(t));
  t -= 0.01;
  for (double lead : {0.0, 1.0 / 30, 1.0 / 15, 1.0 / 10})
    EXPECT_LT(AngleBetween(f.Predict(lead), at(t + lead)), 1e-8) << lead;
  EXPECT_LT((f.angular_velocity() - w).norm(), 1e-6);
}

TEST(Baselines, EachIsExactOnTheMotionItAssumes) {
  PredictorConfig c;
  std::vector<Alarm> alarms;
  const Eigen::Vector3d p0(0.2, 0.1, 1.0), v(1.0, -2.0, 0.5);
  for (Model m : {Model::kConstantVelocity, Model::kSmoothVelocity, Model::kDesp}) {
    auto p = MakeTranslationPredictor(m, c);
    for (int k = 0; k < 200; ++k) p->Add(k / 100.0, p0 + v * (k / 100.0), &alarms);
    EXPECT_LT((p->Predict(1.0 / 15).position - (p0 + v * (1.99 + 1.0 / 15))).norm(), 1e-9)
        << ModelName(m);
  }
  auto hold = MakeTranslationPredictor(Model::kHold, c);
  hold->Add(0, p0, &alarms);
  hold->Add(0.01, p0 + v, &alarms);
  EXPECT_EQ(hold->Predict(0.1).position, p0 + v);
}

// Still, then a straight line, then a tight circle: the bank's winner follows the dynamics,
// announcing each change.
TEST(MultipleModel, PicksTheModelThatFitsAndRaisesASwitchWhenItChanges) {
  PredictorConfig c;
  c.noise.constant_position = {Eigen::Vector3d::Constant(1e-6), Eigen::Vector3d::Constant(2.5e-7)};
  c.noise.constant_velocity = {Eigen::Vector3d::Constant(1e-2), Eigen::Vector3d::Constant(2.5e-7)};
  c.noise.constant_acceleration = {Eigen::Vector3d::Constant(50),
                                   Eigen::Vector3d::Constant(2.5e-7)};
  SensorPredictor p(Model::kMultipleModel, c);
  std::mt19937 rng(5);
  std::normal_distribution<double> noise(0, 5e-4);
  std::vector<Alarm> alarms;
  std::vector<std::pair<double, uint32_t>> switches;
  uint32_t winner_at_end[3] = {0, 0, 0};
  const Eigen::Vector3d start(0, 0, 1);
  const double rate = 120;
  for (int k = 0; k < 6 * rate; ++k) {
    const double t = k / rate;
    Eigen::Vector3d y;
    if (t < 2) {
      y = start;
    } else if (t < 4) {
      y = start + Eigen::Vector3d(1.0, 0.5, 0) * (t - 2);
    } else {
      const Eigen::Vector3d c0 = start + Eigen::Vector3d(2.0, 1.0, 0);
      const double w = 2 * kPi * 2.0 * (t - 4);  // 2 Hz, 0.1 m: 16 m/s^2 centripetal
      y = c0 + 0.1 * Eigen::Vector3d(std::sin(w), 1 - std::cos(w), 0) * 1.0;
    }
    y += Eigen::Vector3d(noise(rng), noise(rng), noise(rng));
    alarms.clear();
    ASSERT_TRUE(p.Add(t, y, nullptr, &alarms));
    for (const Alarm& a : alarms) {
      if (a.kind == Alarm::kModelSwitch) switches.push_back({t, a.to_model});
    }
    if (k == 2 * rate - 1) winner_at_end[0] = p.Predict(0).model;
    if (k == 4 * rate - 1) winner_at_end[1] = p.Predict(0).model;
    if (k == 6 * rate - 1) winner_at_end[2] = p.Predict(0).model;
  }
  EXPECT_EQ(winner_at_end[0], kCodeBankConstantPosition);
  EXPECT_EQ(winner_at_end[1], kCodeBankConstantVelocity);
  EXPECT_EQ(winner_at_end[2], kCodeBankConstantAcceleration);
  auto switched_to = [&](uint32_t code, double from, double to) {
    for (const auto& [t, m] : switches) {
      if (m == code && t >= from && t <= to) return true;
    }
    return false;
  };
  EXPECT_TRUE(switched_to(kCodeBankConstantVelocity, 2.0, 2.3));
  EXPECT_TRUE(switched_to(kCodeBankConstantAcceleration, 4.0, 4.3));
}

// A sensor that moves 2 cm at once (and stays): the lead-delayed innovations are off while
// predictions from before the move, and then from the filters' transient after it, come due
// (about two leads); the alarms fall in that window, a few per move, and none while still.
TEST(MultipleModel, OutlierAlarmsComeOnlyAroundAMoveAndDoNotChatter) {
  PredictorConfig c;
  SensorPredictor p(Model::kMultipleModel, c);
  std::mt19937 rng(9);
  std::normal_distribution<double> noise(0, 3e-4);
  std::vector<Alarm> alarms;
  int near_first = 0, near_second = 0, elsewhere = 0;
  const double window = 2 * c.bank_detection_lead + 0.05;
  for (int k = 0; k < 3 * 120; ++k) {
    const double t = k / 120.0;
    const double x = (t >= 1.0 ? 0.02 : 0.0) + (t >= 2.0 ? 0.02 : 0.0);
    alarms.clear();
    ASSERT_TRUE(
        p.Add(t, Eigen::Vector3d(x + noise(rng), noise(rng), 1.0 + noise(rng)), nullptr, &alarms));
    for (const Alarm& a : alarms) {
      if (a.kind != Alarm::kInnovationOutlier) continue;
      if (t >= 1.0 && t < 1.0 + window)
        ++near_first;
      else if (t >= 2.0 && t < 2.0 + window)
        ++near_second;
      else
        ++elsewhere;
    }
  }
  EXPECT_GE(near_first, 1);
  EXPECT_LE(near_first, 2);
  EXPECT_GE(near_second, 1);
  EXPECT_LE(near_second, 2);
  EXPECT_EQ(elsewhere, 0);
}

TEST(SensorPredictor, BadInputIsCountedAndNeverMakesANaN) {
  PredictorConfig c;
  for (Model m : AllModels()) {
    SensorPredictor p(m, c);
    std::vector<Alarm> alarms;
    const double nan = std::numeric_limits<double>::quiet_NaN();
    EXPECT_TRUE(p.Add(0.00, {0, 0, 1}, nullptr, &alarms));
    EXPECT_TRUE(p.Add(0.01, {0.01, 0, 1}, nullptr, &alarms));
    EXPECT_FALSE(p.Add(0.02, {nan, 0, 1}, nullptr, &alarms));
    EXPECT_FALSE(p.Add(std::numeric_limits<double>::infinity(), {0, 0, 1}, nullptr, &alarms));
    EXPECT_FALSE(p.Add(0.01, {0.02, 0, 1}, nullptr, &alarms));   // not after the previous
    EXPECT_FALSE(p.Add(0.005, {0.02, 0, 1}, nullptr, &alarms));  // earlier still
    EXPECT_TRUE(p.Add(1.50, {0.02, 0, 1}, nullptr, &alarms));    // after a 1.5 s drop-out
    EXPECT_TRUE(p.Add(1.51, {5.0, 0, 1}, nullptr, &alarms));     // 500 m/s: a jump
    EXPECT_TRUE(p.Add(1.52, {5.01, 0, 1}, nullptr, &alarms));
    const Eigen::Quaterniond bad(2, 0, 0, 0);
    EXPECT_TRUE(p.Add(1.53, {5.02, 0, 1}, &bad, &alarms));
    EXPECT_EQ(p.stats().non_finite, 2) << ModelName(m);
    EXPECT_EQ(p.stats().non_increasing, 2) << ModelName(m);
    EXPECT_EQ(p.stats().gaps, 1) << ModelName(m);
    EXPECT_EQ(p.stats().jumps, 1) << ModelName(m);
    EXPECT_EQ(p.stats().bad_quaternion, 1) << ModelName(m);
    int resets = 0;
    for (const Alarm& a : alarms) resets += a.kind == Alarm::kReset;
    EXPECT_EQ(resets, 2) << ModelName(m);
    for (double lead : {0.0, 1.0 / 30, 1.0}) {
      const Prediction pr = p.Predict(lead);
      EXPECT_TRUE(pr.position.allFinite() && pr.velocity.allFinite() &&
                  pr.position_covariance.allFinite())
          << ModelName(m);
      // Restarted at the new place (moving at 1 m/s since).
      if (lead < 0.1) {
        EXPECT_LT((pr.position - Eigen::Vector3d(5.02, 0, 1)).norm(), 0.1) << ModelName(m);
      }
    }
  }
}

// The evaluation is causal and scores against the trace itself: on a noise-free circle the
// predictors' errors follow their models' known biases (hold: the chord, |dp| ~ v lead).
TEST(Evaluate, ScoresEveryModelAgainstTheTraceAtEveryLead) {
  SyntheticOptions o;
  o.name = "circle";
  o.noise_m = 0;
  o.duration_s = 5;
  const SyntheticTrace s = MakeSynthetic(o);
  EvalOptions e;
  const EvalResult r = Evaluate(s.trace, e);
  ASSERT_EQ(r.models.size(), AllModels().size());
  for (const ModelScore& m : r.models) {
    ASSERT_EQ(m.rms_m.size(), 3u);
    for (size_t k = 0; k < 3; ++k) EXPECT_GT(m.count[k], 500) << ModelName(m.model);
    // Errors grow with the lead.
    EXPECT_LT(m.rms_m[0], m.rms_m[2]) << ModelName(m.model);
  }
  // hold on a 0.2 m circle at 1 Hz: the chord 2 r sin(pi f lead).
  const double chord = 2 * 0.2 * std::sin(kPi * 1.0 / 30);
  EXPECT_NEAR(r.models[2].rms_m[0], chord, 0.02 * chord);
}

// With the noise model fitted on hand-held motion (the shipped default), the bank predicts
// drum strokes, which that model does not fit, within 10 % of the best fixed baseline at
// every lead (its manoeuvre member), and smooth motion as well as the Kalman filter (its
// fitted members): one predictor for both.
TEST(MultipleModel, PredictsDrumStrokesAndSmoothMotionAtEveryLead) {
  auto rms = [](const EvalResult& r, Model m) {
    for (const ModelScore& s : r.models) {
      if (s.model == m) return s.rms_m;
    }
    return std::vector<double>{};
  };
  for (const char* motion : {"drum", "circle"}) {
    SyntheticOptions o;
    o.name = motion;
    o.seed = 11;
    o.duration_s = 20;
    o.noise_m = 5e-4;
    const SyntheticTrace s = MakeSynthetic(o);
    EvalOptions e;
    e.config.noise = DefaultNoiseModel();
    const EvalResult r = Evaluate(s.trace, e);
    const auto mm = rms(r, Model::kMultipleModel), kalman = rms(r, Model::kKalman);
    for (size_t k = 0; k < r.leads.size(); ++k) {
      double best = std::numeric_limits<double>::infinity();
      for (Model b : {Model::kHold, Model::kConstantVelocity, Model::kSmoothVelocity, Model::kDesp})
        best = std::min(best, rms(r, b)[k]);
      EXPECT_LE(mm[k], 1.10 * best) << motion << " lead " << r.leads[k];
      EXPECT_LE(mm[k], 1.10 * kalman[k]) << motion << " lead " << r.leads[k];
    }
    if (std::string(motion) == "drum") {
      // Without the manoeuvre member the fitted models lag each stroke.
      e.config.bank_maneuver_q_scale = 0;
      e.models = {Model::kMultipleModel, Model::kConstantVelocity};
      const EvalResult r0 = Evaluate(s.trace, e);
      EXPECT_GT(rms(r0, Model::kMultipleModel)[0], 1.2 * rms(r0, Model::kConstantVelocity)[0]);
    }
  }
}

std::vector<double> RmsOf(const EvalResult& r, Model m) {
  for (const ModelScore& s : r.models) {
    if (s.model == m) return s.rms_m;
  }
  return {};
}

// A tracker like the ARDrum hands' (72 Hz, frame times 10-18 ms apart) on motion whose
// future is not in its past: a random walk (independent steps of 20 mm per axis), and one
// sample in 30 a glitch 150 mm off in a random direction. Holding the last sample is the best
// prediction; a velocity taken from the samples only adds the last step and the glitches
// (constant velocity errs by about sqrt(1 + (lead / dt)^2) times hold). The bank, whose
// filters all extrapolate, learns to hold: within 2 % of hold at 1/30 s, 6 % at every lead.
TEST(MultipleModel, HoldsWhereAVelocityFromTheSamplesIsWorseThanNone) {
  std::mt19937 rng(7);
  std::normal_distribution<double> step(0.0, 0.02), direction(0.0, 1.0);
  std::uniform_real_distribution<double> jitter(0.010, 0.018), u(0.0, 1.0);
  Trace trace;
  Eigen::Vector3d p(0, 0, 1);
  double t = 0;
  for (int k = 0; k < 3000; ++k) {
    Eigen::Vector3d y = p;
    if (u(rng) < 1.0 / 30)
      y += 0.15 * Eigen::Vector3d(direction(rng), direction(rng), direction(rng)).normalized();
    trace.samples.push_back({t, y, Eigen::Quaterniond::Identity()});
    t += jitter(rng);
    p += Eigen::Vector3d(step(rng), step(rng), step(rng));
  }
  EvalOptions e;
  e.models = {Model::kMultipleModel, Model::kHold, Model::kConstantVelocity};
  const EvalResult r = Evaluate(trace, e);
  const auto bank = RmsOf(r, Model::kMultipleModel), hold = RmsOf(r, Model::kHold),
             cv = RmsOf(r, Model::kConstantVelocity);
  for (size_t k = 0; k < r.leads.size(); ++k) {
    EXPECT_GT(cv[k], 1.3 * hold[k]) << "lead " << r.leads[k];  // a trace that favours hold
    // The shrinkage's factor is estimated from about the last 100 predictions, those a lead
    // apart nearly alike at the longer leads: 1.00 / 1.02 / 1.05 times hold here.
    EXPECT_LE(bank[k], (k == 0 ? 1.02 : 1.06) * hold[k]) << "lead " << r.leads[k];
  }
  // Without the hold member and the shrinkage the bank extrapolates like the others.
  e.config.bank_hold_member = false;
  e.config.bank_shrink = false;
  e.models = {Model::kMultipleModel};
  const auto extrapolating = RmsOf(Evaluate(trace, e), Model::kMultipleModel);
  EXPECT_GT(extrapolating[0], bank[0]);
}

// On smooth motion the bank still extrapolates: on a 0.2 m circle at 1 Hz (0.3 mm noise) hold
// errs by the chord, 2 r sin(omega lead / 2) ~ r omega lead, and an extrapolation along the
// velocity misses only the curvature, omega^2 r lead^2 / 2: omega lead / 2 of the chord (0.10,
// 0.21, 0.31 at 1/30, 1/15, 1/10 s). The bank is within twice that of the chord.
TEST(MultipleModel, OnASmoothCircleBeatsHoldByTheCurvatureMargin) {
  SyntheticOptions o;
  o.name = "circle";
  o.noise_m = 3e-4;
  o.duration_s = 10;
  const SyntheticTrace s = MakeSynthetic(o);
  EvalOptions e;
  e.models = {Model::kMultipleModel, Model::kHold};
  const EvalResult r = Evaluate(s.trace, e);
  const auto bank = RmsOf(r, Model::kMultipleModel), hold = RmsOf(r, Model::kHold);
  const double omega = 2 * kPi;
  for (size_t k = 0; k < r.leads.size(); ++k) {
    const double lead = r.leads[k];
    EXPECT_LT(bank[k], 2 * (omega * lead / 2) * hold[k]) << "lead " << lead;
  }
}

TEST(MultipleModel, RefusesABadConfiguration) {
  auto make = [](auto change) {
    PredictorConfig c;
    change(c);
    return SensorPredictor(Model::kMultipleModel, c);
  };
  DSIM_EXPECT_THROWS_MESSAGE(make([](PredictorConfig& c) {
                               c.bank_score_leads = {1.0 / 30, 0.0};
                             }),
                             std::invalid_argument, "bank score leads must be positive and finite");
  DSIM_EXPECT_THROWS_MESSAGE(make([](PredictorConfig& c) { c.bank_error_power = -1; }),
                             std::invalid_argument, "bank error power must be positive and finite");
  DSIM_EXPECT_THROWS_MESSAGE(
      make([](PredictorConfig& c) { c.bank_maneuver_q_scale = std::nan(""); }),
      std::invalid_argument, "bank manoeuvre q scale must be >= 0 and finite");
  EXPECT_NO_THROW(make([](PredictorConfig& c) { c.bank_maneuver_q_scale = 0; }));
  DSIM_EXPECT_THROWS_MESSAGE(make([](PredictorConfig& c) { c.bank_shrink_forgetting = 0; }),
                             std::invalid_argument,
                             "bank shrink forgetting must be above 0 and at most 1");
  DSIM_EXPECT_THROWS_MESSAGE(make([](PredictorConfig& c) { c.bank_forgetting = 1.5; }),
                             std::invalid_argument,
                             "bank forgetting must be above 0 and at most 1");
}

}  // namespace
}  // namespace dsim::predictor
