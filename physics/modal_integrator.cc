#include "physics/modal_integrator.h"

#include <cmath>

#include "common/check.h"

namespace dsim {

DampedOscillatorStep::DampedOscillatorStep(double omega, double c, double dt) {
  DSIM_DEMAND(omega > 0 && c >= 0 && dt > 0);
  const double w2 = omega * omega;
  inv_omega2_ = 1.0 / w2;
  const double s = 0.5 * c;
  const double disc = w2 - s * s;
  if (std::abs(disc) <= 1e-12 * w2) {
    // Critical damping: exp(-s t) [[1 + s t, t], [-w2 t, 1 - s t]].
    const double e = std::exp(-s * dt);
    a_ = {e * (1 + s * dt), e * dt, -e * w2 * dt, e * (1 - s * dt)};
  } else if (disc > 0) {
    const double wd = std::sqrt(disc);
    const double e = std::exp(-s * dt);
    const double cs = std::cos(wd * dt), sn = std::sin(wd * dt);
    a_ = {e * (cs + s / wd * sn), e * sn / wd, -e * w2 / wd * sn, e * (cs - s / wd * sn)};
  } else {
    // Over-damped: written with the two decaying exponentials to avoid cosh overflow.
    const double g = std::sqrt(-disc);
    const double e1 = std::exp((-s + g) * dt);  // slow
    const double e2 = std::exp((-s - g) * dt);  // fast
    const double ch = 0.5 * (e1 + e2), sh = 0.5 * (e1 - e2);
    a_ = {ch + s / g * sh, sh / g, -w2 / g * sh, ch - s / g * sh};
  }
}

}  // namespace dsim
