#pragma once
// Exact step of a damped modal oscillator under a load held constant over the step:
//   q'' + c q' + omega^2 q = Q,   c = alpha + beta omega^2 (Rayleigh, thesis eq. 2.5).
// With x = q - Q / omega^2 the homogeneous solution is advanced by the 2x2 transition
// matrix exp([[0, 1], [-omega^2, -c]] dt) in closed form (under-, critically and
// over-damped), so the step is unconditionally stable for any stiffness and dt.
#include <array>

namespace dsim {

class DampedOscillatorStep {
 public:
  DampedOscillatorStep() = default;
  // omega > 0 (rad/s), c >= 0 (1/s), dt > 0 (s).
  DampedOscillatorStep(double omega, double c, double dt);

  // Advances (q, v) by dt under load Q.
  void Advance(double load, double* q, double* v) const {
    const double qs = load * inv_omega2_;
    const double x = *q - qs;
    const double xv = *v;
    *q = qs + a_[0] * x + a_[1] * xv;
    *v = a_[2] * x + a_[3] * xv;
  }

  const std::array<double, 4>& transition() const { return a_; }

 private:
  std::array<double, 4> a_{1, 0, 0, 1};  // row-major [a11 a12; a21 a22]
  double inv_omega2_ = 0;
};

}  // namespace dsim
