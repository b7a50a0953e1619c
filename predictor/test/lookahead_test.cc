#include "predictor/lookahead.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

namespace dsim::predictor {
namespace {

// Exact samples of z(t) at the given times.
template <class F>
std::vector<std::pair<double, double>> Samples(const std::vector<double>& t, F z) {
  std::vector<std::pair<double, double>> s;
  for (double v : t) s.emplace_back(v, z(v));
  return s;
}

TEST(ExtrapolatedCrossing, IsExactForAMotionOfItsOwnDegree) {
  // Irregular frame times, as the tracker's.
  const std::vector<double> t = {0.0, 0.013, 0.041, 0.052, 0.080, 0.097};
  // A line falling at 2 m/s from 1 m: crosses 0.5 m at 0.25 s.
  const auto line = Samples(t, [](double x) { return 1.0 - 2.0 * x; });
  // A parabola z = 1 - 1.5 x - 10 x^2 (a hand accelerating down): crosses 0.5 m where
  // 10 x^2 + 1.5 x - 0.5 = 0.
  const auto parab = Samples(t, [](double x) { return 1.0 - 1.5 * x - 10.0 * x * x; });
  const double x_parab = (-1.5 + std::sqrt(1.5 * 1.5 + 4 * 10 * 0.5)) / 20;
  // The bisection ends at 1e-12 s; the fit's rounding is far below it.
  constexpr double kTol = 1e-9;
  for (int n = 2; n <= 6; ++n) {
    const std::vector<std::pair<double, double>> w(line.end() - n, line.end());
    EXPECT_NEAR(ExtrapolatedCrossing(w, 1, 0.5, 0.3), 0.25, kTol) << n;
  }
  for (int n = 3; n <= 6; ++n) {
    const std::vector<std::pair<double, double>> w(parab.end() - n, parab.end());
    EXPECT_NEAR(ExtrapolatedCrossing(w, 2, 0.5, 0.3), x_parab, kTol) << n;
    if (n >= 4) {
      EXPECT_NEAR(ExtrapolatedCrossing(w, 3, 0.5, 0.3), x_parab, kTol) << n;
    }
  }
  // Already below: the last sample's time; no crossing within the horizon: NaN.
  EXPECT_DOUBLE_EQ(ExtrapolatedCrossing(line, 1, 0.9, 0.3), 0.097);
  EXPECT_TRUE(std::isnan(ExtrapolatedCrossing(line, 1, 0.0, 0.3)));
}

TEST(ExtrapolationFamily, HoldsEveryDegreeAndWindow) {
  const auto f = ExtrapolationFamily(6);
  ASSERT_EQ(f.size(), 5u + 4u + 3u);
  EXPECT_EQ(f.front().degree, 1);
  EXPECT_EQ(f.front().window, 2);
  EXPECT_EQ(f.back().degree, 3);
  EXPECT_EQ(f.back().window, 6);
}

// One hand striking z = 0 at 2 m/s in V strokes every 0.5 s from 0.5 s (0.3 m deep, so each
// stroke's fall lasts 0.15 s), sampled every 10 ms off the apexes; the kit's hits `lag` before
// the hand's lowest points.
TEST(LookaheadTake, ConstantVelocityStrokesAreOnTimeAtEveryLeadShorterThanTheFall) {
  const double lag = 0.012;
  Trace hands[2];
  std::vector<MidiHit> hits;
  std::vector<double> apex;
  for (int k = 0; k < 6; ++k) apex.push_back(0.5 + 0.5 * k);
  for (int k = 0; k < 350; ++k) {
    TraceSample s;
    s.t = 0.003 + 0.01 * k;
    double d = 1e9;
    for (double c : apex) d = std::min(d, std::abs(s.t - c));
    s.position = {0, 0, std::min(2.0 * d, 0.3)};
    hands[0].samples.push_back(s);
    s.position = {0, 0, 0.3};
    hands[1].samples.push_back(s);
  }
  for (double c : apex) hits.push_back({c - lag, "snareDrum", 0.5, "lefthand"});
  TakeEvalOptions o;
  LookaheadOptions lo;
  lo.lead_s = 1.0 / 15;
  const LookaheadScore r = LookaheadTake(hands, hits, o, lo);
  ASSERT_EQ(r.hits, 6);
  EXPECT_EQ(r.with_bottom, 6);
  // The deadline falls 67 ms before each hit: on the fall (0.15 s long), with a sample at most
  // 10 ms old and falling.
  EXPECT_EQ(r.fresh_sample, 6);
  EXPECT_EQ(r.falling, 6);
  // The lowest sample lies 3 ms past the apex at 2 m/s, 6 mm above it (the stroke's head), which
  // the fall's line crosses 3 ms before the apex: within 20 ms for every member.
  EXPECT_EQ(r.oracle, 6);
  EXPECT_EQ(r.oracle_any_sample, 6);
  EXPECT_EQ(r.oracle_own_lag, 6);
  EXPECT_EQ(r.oracle_no_latency, 6);
  EXPECT_EQ(r.member_true[0], 6);  // constant velocity from the last two samples
  // Exact lags: every pair's deviation from the take's lag is the apex's rounding (0).
  ASSERT_EQ(r.take_lags_s.size(), 1u);
  EXPECT_NEAR(r.take_lags_s[0], lag, 1e-9);
  for (double d : r.lag_deviation_s) EXPECT_NEAR(d, 0, 1e-9);
  // Frame intervals: 10 ms each, 349 per hand.
  ASSERT_EQ(r.frame_intervals_s.size(), 2u * 349u);
  for (double d : r.frame_intervals_s) EXPECT_NEAR(d, 0.01, 1e-12);
  // A steady period of 0.5 s: from the third hit on, the last hit plus its last interval is
  // exact (the first two have fewer than two known hits).
  EXPECT_EQ(r.rhythm_oracle, 4);
  EXPECT_EQ(r.kinematic_or_rhythm, 6);

  // A lead longer than the fall (0.15 s) plus the lag: the deadline's sample is at the top of
  // the stroke, flat, and no member crosses.
  lo.lead_s = 0.2;
  const LookaheadScore late = LookaheadTake(hands, hits, o, lo);
  EXPECT_EQ(late.falling, 0);
  EXPECT_EQ(late.oracle, 0);
  // The causal choice is one of the members the causal head and lag's oracle picks from: never
  // on time where none of them is.
  EXPECT_LE(r.causal_choice, r.oracle_causal_head_lag);
  EXPECT_LE(late.causal_choice, late.oracle_causal_head_lag);
}

TEST(LookaheadTake, RefusesABadLead) {
  Trace hands[2];
  LookaheadOptions lo;
  lo.lead_s = 0;
  EXPECT_THROW(LookaheadTake(hands, {}, TakeEvalOptions(), lo), std::invalid_argument);
}

}  // namespace
}  // namespace dsim::predictor
