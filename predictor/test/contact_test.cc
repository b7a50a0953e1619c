#include "predictor/contact.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "predictor/rhythm.h"
#include "test/support/expect_throws.h"

namespace dsim::predictor {
namespace {

constexpr double kG = 9.81;  // m/s^2

// A tip falling from z0 at speed v0 under an acceleration a (z = z0 - v0 t - a t^2 / 2) at the
// irregular times of a consumer tracker (10-37 ms apart).
std::vector<std::pair<double, double>> Fall(double z0, double v0, double a, int n) {
  const double dt[] = {0.010, 0.037, 0.014, 0.022, 0.013, 0.030, 0.011};
  std::vector<std::pair<double, double>> s;
  double t = 0;
  for (int k = 0; k < n; ++k) {
    s.emplace_back(t, z0 - v0 * t - 0.5 * a * t * t);
    t += dt[k % 7];
  }
  return s;
}

TEST(ContactFit, AParabolaThroughExactSamplesPredictsTheCrossingToFloatingPointPrecision) {
  const double z0 = 0.30, v0 = 1.5, h = 0.0;
  const auto s = Fall(z0, v0, kG, 5);
  const ContactFit fit(s, 2);
  const ContactForecastFit f = fit.Crossing(h, 0.5);
  ASSERT_TRUE(f.crossing);
  // z0 - v0 t - g t^2 / 2 = h: t = (-v0 + sqrt(v0^2 + 2 g (z0 - h))) / g.
  const double t_true = (-v0 + std::sqrt(v0 * v0 + 2 * kG * (z0 - h))) / kG;
  // The fit reproduces the samples to rounding; the crossing's error is that over the slope.
  const double eps = std::numeric_limits<double>::epsilon();
  EXPECT_NEAR(f.t, t_true, 1e3 * eps);
  EXPECT_NEAR(f.speed, v0 + kG * t_true, 1e-9);
  EXPECT_LT(fit.residual_sigma(), 1e-12);
  EXPECT_LT(f.sigma_t, 1e-9);  // exact samples: no residual, no spread
}

TEST(ContactFit, ConstantJerkFitsACubicExactly) {
  std::vector<std::pair<double, double>> s;
  double t = 0;
  for (int k = 0; k < 6; ++k, t += 0.01 + 0.004 * (k % 3))
    s.emplace_back(t, 0.2 - 0.5 * t - 2 * t * t - 30 * t * t * t);
  const ContactFit fit(s, 3);
  const ContactForecastFit f = fit.Crossing(0.0, 0.5);
  ASSERT_TRUE(f.crossing);
  const double tc = f.t;
  EXPECT_NEAR(0.2 - 0.5 * tc - 2 * tc * tc - 30 * tc * tc * tc, 0.0, 1e-12);
}

TEST(ContactFit, NoisySamplesCrossWithinTheirPredictedSpread) {
  // 2000 noisy strokes: the crossing's error over its predicted sigma (from the known noise)
  // has a standard deviation near 1 (the first-order propagation; 5 % of it at the slopes of a
  // stroke), and its mean is near 0 well inside 3 / sqrt(n) of that.
  std::mt19937 rng(7);
  const double sigma_n = 0.001;  // m
  std::normal_distribution<double> noise(0, sigma_n);
  const double z0 = 0.5, v0 = 2.0;  // 0.26 m above the head at the last sample
  const double t_true = (-v0 + std::sqrt(v0 * v0 + 2 * kG * z0)) / kG;
  double sum = 0, sum2 = 0;
  const int n = 2000;
  for (int i = 0; i < n; ++i) {
    auto s = Fall(z0, v0, kG, 6);
    for (auto& p : s) p.second += noise(rng);
    const ContactForecastFit f = ContactFit(s, 2).Crossing(0.0, 0.5, sigma_n);
    ASSERT_TRUE(f.crossing);
    const double u = (f.t - t_true) / f.sigma_t;
    sum += u;
    sum2 += u * u;
  }
  const double mean = sum / n, sd = std::sqrt(sum2 / n - mean * mean);
  EXPECT_NEAR(sd, 1.0, 0.15);
  EXPECT_NEAR(mean, 0.0, 0.15);
}

TEST(ContactFit, ReportsInsideAndNoCrossing) {
  const auto s = Fall(0.1, 0.0, -1.0, 5);  // rising (negative acceleration downward)
  const ContactForecastFit up = ContactFit(s, 2).Crossing(0.0, 0.3);
  EXPECT_FALSE(up.crossing);
  EXPECT_FALSE(up.inside);
  EXPECT_GT(up.height, 0.0);
  const ContactForecastFit in = ContactFit(s, 2).Crossing(0.5, 0.3);
  EXPECT_TRUE(in.inside);
}

TEST(ContactFit, RefusesBadInput) {
  DSIM_EXPECT_THROWS_MESSAGE(ContactFit({{0, 0}, {0.01, 0}, {0.01, 0}, {0.02, 0}}, 2),
                             std::invalid_argument, "not after the previous one");
  DSIM_EXPECT_THROWS_MESSAGE(ContactFit({{0, 0}, {0.01, std::nan("")}, {0.02, 0}, {0.03, 0}}, 2),
                             std::invalid_argument, "is not finite");
  DSIM_EXPECT_THROWS_MESSAGE(ContactFit({{0, 0}, {0.01, 0}, {0.02, 0}}, 2), std::invalid_argument,
                             "give at least 4");
  ContactPredictor p;
  p.Add(0.0, 0.1);
  DSIM_EXPECT_THROWS_MESSAGE(p.Add(0.0, 0.1), std::invalid_argument, "timestamps must increase");
  DSIM_EXPECT_THROWS_MESSAGE(p.Add(0.1, std::nan("")), std::invalid_argument, "not finite");
}

TEST(ContactPredictor, StreamNoiseIsTheFitsResidualScale) {
  // White noise of sigma about a still hand: the residual sigma of a 5-sample parabola fit is
  // an unbiased estimate of sigma in variance; its median over many fits lies within 25 % of it.
  std::mt19937 rng(3);
  const double sigma = 0.002;
  std::normal_distribution<double> noise(0, sigma);
  ContactPredictor p;
  for (int k = 0; k < 400; ++k) p.Add(0.014 * k, 0.5 + noise(rng));
  EXPECT_NEAR(p.noise_sigma(), sigma, 0.25 * sigma);
}

TEST(RhythmPrior, PredictsTheNextHitOfASteadyAlternation) {
  // Two hands alternating every 125 ms: each hand's next hit 250 ms after its last, the kit's
  // tatum 125 ms.
  RhythmPrior r;
  for (int k = 0; k < 8; ++k) r.AddHit(0.5 + 0.125 * k, k % 2);
  EXPECT_NEAR(r.tatum(), 0.125, 1e-12);
  const RhythmForecast f = r.Next(1, 1.375 + 1e-9);  // hand 1's last hit at 1.375
  ASSERT_TRUE(f.valid);
  EXPECT_NEAR(f.t, 1.625, 1e-12);
  EXPECT_NEAR(f.sigma, std::hypot(0.008, 0.008), 1e-12);  // no spread: the floor
  // Later than one period: the period added again.
  EXPECT_NEAR(r.Next(1, 1.7).t, 1.875, 1e-12);
  EXPECT_FALSE(r.Next(2, 0).valid);  // a limb never heard
}

TEST(RhythmPrior, RefusesBadInput) {
  RhythmPrior r;
  DSIM_EXPECT_THROWS_MESSAGE(r.AddHit(std::nan(""), 0), std::invalid_argument,
                             "give a finite time");
  DSIM_EXPECT_THROWS_MESSAGE(r.AddHit(0.1, -1), std::invalid_argument, "limb >= 0");
}

}  // namespace
}  // namespace dsim::predictor
