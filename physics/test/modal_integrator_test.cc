#include "physics/modal_integrator.h"

#include <gtest/gtest.h>

#include <cmath>

namespace dsim {
namespace {

TEST(DampedOscillatorStep, UndampedMatchesTheAnalyticSolution) {
  const double w = 37.0, dt = 0.002;
  const DampedOscillatorStep step(w, 0.0, dt);
  double q = 0.01, v = 0.0;
  for (int n = 1; n <= 10000; ++n) {
    step.Advance(0.0, &q, &v);
    EXPECT_NEAR(q, 0.01 * std::cos(w * n * dt), 1e-12);
  }
  EXPECT_NEAR(0.5 * (v * v + w * w * q * q), 0.5 * w * w * 1e-4, 1e-12);
}

TEST(DampedOscillatorStep, UnderCriticallyAndOverDampedMatchAnalytic) {
  const double w = 20.0, dt = 0.001, T = 0.5;
  const int n = static_cast<int>(T / dt);
  for (double zeta : {0.1, 1.0, 3.0}) {
    const double c = 2 * zeta * w;
    const DampedOscillatorStep step(w, c, dt);
    double q = 1.0, v = 0.0;
    for (int i = 0; i < n; ++i) step.Advance(0.0, &q, &v);
    double expected;
    if (zeta < 1) {
      const double wd = w * std::sqrt(1 - zeta * zeta);
      expected = std::exp(-zeta * w * T) * (std::cos(wd * T) + zeta * w / wd * std::sin(wd * T));
    } else if (zeta == 1.0) {
      expected = std::exp(-w * T) * (1 + w * T);
    } else {
      const double g = w * std::sqrt(zeta * zeta - 1);
      const double s = zeta * w;
      expected = std::exp(-s * T) * (std::cosh(g * T) + s / g * std::sinh(g * T));
    }
    EXPECT_NEAR(q, expected, 1e-10) << "zeta " << zeta;
  }
}

TEST(DampedOscillatorStep, ConstantLoadSettlesAtStaticDeflection) {
  const double w = 50.0;
  const DampedOscillatorStep step(w, 2 * 0.3 * w, 0.002);
  double q = 0, v = 0;
  for (int i = 0; i < 5000; ++i) step.Advance(10.0, &q, &v);
  EXPECT_NEAR(q, 10.0 / (w * w), 1e-12);
  EXPECT_NEAR(v, 0.0, 1e-12);
}

TEST(DampedOscillatorStep, StiffModesStayBoundedAtLargeSteps) {
  // omega dt = 200: any explicit scheme diverges; the exact step cannot gain energy.
  const double w = 1e5, dt = 0.002;
  for (double c : {0.0, 1.0, 1e3, 1e7}) {
    const DampedOscillatorStep step(w, c, dt);
    double q = 1e-3, v = 0;
    const double e0 = 0.5 * w * w * q * q;
    for (int i = 0; i < 10000; ++i) {
      step.Advance(0.0, &q, &v);
      ASSERT_TRUE(std::isfinite(q) && std::isfinite(v));
      ASSERT_LE(0.5 * (v * v + w * w * q * q), e0 * (1 + 1e-9));
    }
  }
}

}  // namespace
}  // namespace dsim
