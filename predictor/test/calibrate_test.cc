#include "predictor/calibrate.h"

#include <gtest/gtest.h>

#include "predictor/synthetic.h"
#include "test/support/expect_throws.h"

namespace dsim::predictor {
namespace {

// Data from the constant-acceleration model itself (white jerk q, white noise r): maximum
// likelihood recovers both.
TEST(Calibrate, RecoversKnownProcessAndMeasurementNoise) {
  SyntheticOptions o;
  o.name = "random_jerk";
  o.seed = 21;
  o.duration_s = 80;
  o.rate_hz = 100;
  o.jerk_q = 20;     // m^2/s^5
  o.noise_m = 1e-3;  // r = 1e-6 m^2
  const SyntheticTrace s = MakeSynthetic(o);
  const CalibrationResult c = Calibrate(s.trace, {});
  for (int a = 0; a < 3; ++a) {
    EXPECT_NEAR(c.model.constant_acceleration.q(a), 20.0, 0.2 * 20.0) << "axis " << a;
    EXPECT_NEAR(c.model.constant_acceleration.r(a), 1e-6, 0.2 * 1e-6) << "axis " << a;
  }
  for (const AxisFit& f : c.fits)
    EXPECT_TRUE(f.converged) << "order " << f.order << " axis " << f.axis;
}

TEST(Calibrate, RefusesATooShortTrace) {
  SyntheticOptions o;
  o.name = "circle";
  o.duration_s = 0.5;
  DSIM_EXPECT_THROWS_MESSAGE(Calibrate(MakeSynthetic(o).trace, {}), std::invalid_argument,
                             "calibration needs at least 100 samples");
}

}  // namespace
}  // namespace dsim::predictor
