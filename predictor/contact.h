#pragma once
// Time to contact of a falling stick (or hand) with a drum head: the sound is scheduled for
// the predicted contact itself, not for a pose at a fixed lead.
//
// ContactFit: the height z(t) fitted over a window of samples at their own, irregular times by
// least squares with a polynomial of degree d in tau = t - t_last (d = 2: a parabola, constant
// acceleration, as Oda, Finkelstein and Fiebrink fit a mallet's head; d = 3: constant jerk),
//   z(tau) = c_0 + c_1 tau + ... + c_d tau^d,   c = argmin |A c - z|^2,  A_ij = tau_i^j,
// and the crossing of the head's height H solved for directly: the first root tau* > 0 of
// z(tau) = H within the horizon (bracketed on a fine grid, then bisected to the floating-point
// resolution of tau). Its uncertainty: with independent position noise sigma_n per sample, the
// fitted height at tau has variance sigma_n^2 phi^T (A^T A)^-1 phi (phi_j = tau^j), and to first
// order the crossing time has standard deviation
//   sigma_t = sigma_n sqrt(phi*^T (A^T A)^-1 phi*) / |z'(tau*)|.
// sigma_n is the fit's own residual standard deviation sqrt(RSS / (n - d - 1)) unless the
// caller gives the stream's (ContactPredictor).
//
// ContactPredictor: one sensor's height stream, the last `window` samples (restarted after a
// gap), and the stream's noise: the median of the residual standard deviations of its recent
// fits (a running estimate from the stream itself, not a noise model fitted elsewhere).
//
// Units: s and m (any length unit works if the head's height is in it). Bad input (a time or
// height that is NaN or infinite, a time not after the previous one, a window too short for
// the degree) throws std::invalid_argument naming the value and the fix.
#include <deque>
#include <utility>
#include <vector>

namespace dsim::predictor {

struct ContactOptions {
  int degree = 2;          // 1, 2 or 3
  int window = 5;          // samples fitted, at least degree + 2 (residuals need a dof)
  double horizon_s = 0.3;  // how far ahead a crossing is looked for
  double max_gap_s = 0.1;  // a longer interval restarts the window
  int noise_fits = 51;     // ContactPredictor: the stream's noise is the median of this many fits
};

// Where a fitted height crosses the head.
struct ContactForecastFit {
  bool crossing = false;  // z(0) > H and z reaches H within the horizon
  bool inside = false;    // z(0) <= H: at or below the head now (crossing at tau = 0)
  double t = 0;           // the crossing's time (s, absolute); the latest sample's when inside
  double sigma_t = 0;     // its standard deviation (s)
  double speed = 0;       // -z'(tau*) (m/s, > 0 falling) at the crossing
  double height = 0;      // z(0) - H: the fitted height above the head now (m)
  double sigma_z = 0;     // the fitted height's standard deviation now (m)
  double velocity = 0;    // z'(0) (m/s)
};

class ContactFit {
 public:
  // Fits the samples (t_i, z_i), times strictly increasing. Throws std::invalid_argument on
  // non-finite values, times not increasing, fewer than degree + 2 samples, or a degree
  // outside 1..3.
  ContactFit(const std::vector<std::pair<double, double>>& samples, int degree);

  const std::vector<double>& coefficients() const { return c_; }  // c_0 .. c_d, in tau
  double t_last() const { return t_last_; }
  double Height(double tau) const;
  double Slope(double tau) const;
  // sqrt(RSS / (n - d - 1)) (m)
  double residual_sigma() const { return residual_sigma_; }
  // phi^T (A^T A)^-1 phi: the fitted height's variance at tau per unit noise variance.
  double VarianceFactor(double tau) const;

  // The crossing of height h, with noise sigma_n per sample (< 0: the fit's residual sigma).
  ContactForecastFit Crossing(double h, double horizon_s, double sigma_n = -1) const;

 private:
  int degree_;
  double t_last_ = 0;
  std::vector<double> c_;
  std::vector<double> cov_;  // (A^T A)^-1, row-major (d + 1)^2
  double residual_sigma_ = 0;
};

class ContactPredictor {
 public:
  explicit ContactPredictor(const ContactOptions& options = {});
  void Reset();
  // Adds a sample. Throws std::invalid_argument on a non-finite time or height, or a time not
  // after the previous sample's.
  void Add(double t, double z);
  bool ready() const { return static_cast<int>(window_.size()) >= options_.window; }
  // The stream's noise (m): the median residual sigma of its recent fits; 0 before any fit.
  double noise_sigma() const;
  // The crossing of head height h from the current window (crossing false until ready).
  ContactForecastFit Forecast(double h) const;
  // The interval between the last two samples (s; 0 until two).
  double last_interval() const { return last_interval_; }
  const ContactOptions& options() const { return options_; }

 private:
  ContactOptions options_;
  std::deque<std::pair<double, double>> window_;
  std::deque<double> fit_sigmas_;
  bool have_last_ = false;
  double last_t_ = 0;
  double last_interval_ = 0;
};

}  // namespace dsim::predictor
