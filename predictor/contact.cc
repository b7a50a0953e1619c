#include "predictor/contact.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>

namespace dsim::predictor {
namespace {

std::string Num(double v) {
  char b[64];
  std::snprintf(b, sizeof b, "%.9g", v);
  return b;
}

// Grid points per horizon when bracketing the first crossing: a polynomial of degree <= 3 has at
// most 3 roots, and a stroke's window of a few samples cannot turn twice between two points.
constexpr int kBracketSteps = 512;

}  // namespace

ContactFit::ContactFit(const std::vector<std::pair<double, double>>& samples, int degree)
    : degree_(degree) {
  if (degree < 1 || degree > 3)
    throw std::invalid_argument("ContactFit: degree " + std::to_string(degree) +
                                "; use 1 (constant velocity), 2 (parabola) or 3 (constant jerk)");
  const int n = static_cast<int>(samples.size());
  if (n < degree + 2)
    throw std::invalid_argument("ContactFit: " + std::to_string(n) + " samples for degree " +
                                std::to_string(degree) + "; give at least " +
                                std::to_string(degree + 2) + " (the residual needs a dof)");
  for (int i = 0; i < n; ++i) {
    if (!std::isfinite(samples[i].first) || !std::isfinite(samples[i].second))
      throw std::invalid_argument("ContactFit: sample " + std::to_string(i) + " (t " +
                                  Num(samples[i].first) + ", z " + Num(samples[i].second) +
                                  ") is not finite; drop it before fitting");
    if (i > 0 && !(samples[i].first > samples[i - 1].first))
      throw std::invalid_argument("ContactFit: sample " + std::to_string(i) + " at t " +
                                  Num(samples[i].first) + " is not after the previous one (" +
                                  Num(samples[i - 1].first) + "); times must increase strictly");
  }
  t_last_ = samples.back().first;
  // tau scaled to the window's span (conditioning): u = tau / span, c_j = b_j / span^j.
  const double span = t_last_ - samples.front().first;
  const int m = degree + 1;
  Eigen::MatrixXd A(n, m);
  Eigen::VectorXd z(n);
  for (int i = 0; i < n; ++i) {
    const double u = (samples[i].first - t_last_) / span;
    double p = 1;
    for (int j = 0; j < m; ++j, p *= u) A(i, j) = p;
    z(i) = samples[i].second;
  }
  const Eigen::HouseholderQR<Eigen::MatrixXd> qr(A);
  const Eigen::VectorXd b = qr.solve(z);
  const Eigen::MatrixXd R = qr.matrixQR().topRows(m).triangularView<Eigen::Upper>();
  const Eigen::MatrixXd Rinv =
      R.triangularView<Eigen::Upper>().solve(Eigen::MatrixXd::Identity(m, m));
  const Eigen::MatrixXd cov_u = Rinv * Rinv.transpose();  // (A^T A)^-1 in u
  c_.assign(m, 0);
  cov_.assign(m * m, 0);
  for (int j = 0; j < m; ++j) {
    c_[j] = b(j) / std::pow(span, j);
    for (int k = 0; k < m; ++k) cov_[j * m + k] = cov_u(j, k) / std::pow(span, j + k);
  }
  const double rss = (A * b - z).squaredNorm();
  residual_sigma_ = std::sqrt(rss / (n - m));
}

double ContactFit::Height(double tau) const {
  double z = 0;
  for (int j = degree_; j >= 0; --j) z = z * tau + c_[j];
  return z;
}

double ContactFit::Slope(double tau) const {
  double s = 0;
  for (int j = degree_; j >= 1; --j) s = s * tau + j * c_[j];
  return s;
}

double ContactFit::VarianceFactor(double tau) const {
  const int m = degree_ + 1;
  std::vector<double> phi(m);
  double p = 1;
  for (int j = 0; j < m; ++j, p *= tau) phi[j] = p;
  double v = 0;
  for (int j = 0; j < m; ++j)
    for (int k = 0; k < m; ++k) v += phi[j] * cov_[j * m + k] * phi[k];
  return std::max(0.0, v);
}

ContactForecastFit ContactFit::Crossing(double h, double horizon_s, double sigma_n) const {
  if (!std::isfinite(h) || !std::isfinite(horizon_s) || horizon_s <= 0)
    throw std::invalid_argument("ContactFit::Crossing: head height " + Num(h) + ", horizon " +
                                Num(horizon_s) + " s; give a finite height and a horizon > 0");
  const double sn = sigma_n < 0 ? residual_sigma_ : sigma_n;
  ContactForecastFit f;
  f.height = Height(0) - h;
  f.velocity = Slope(0);
  f.sigma_z = sn * std::sqrt(VarianceFactor(0));
  if (f.height <= 0) {
    f.inside = true;
    f.t = t_last_;
    f.speed = -f.velocity;
    return f;
  }
  // The first grid interval where z - h changes sign, then bisection to the resolution of tau.
  double lo = 0;
  for (int k = 1; k <= kBracketSteps; ++k) {
    const double hi = horizon_s * k / kBracketSteps;
    if (Height(hi) - h > 0) {
      lo = hi;
      continue;
    }
    double a = lo, b = hi;
    while (true) {
      const double mid = 0.5 * (a + b);
      if (mid <= a || mid >= b) break;
      (Height(mid) - h > 0 ? a : b) = mid;
    }
    // The side nearer the root.
    const double tau = std::abs(Height(a) - h) < std::abs(Height(b) - h) ? a : b;
    f.crossing = true;
    f.t = t_last_ + tau;
    f.speed = -Slope(tau);
    const double slope = std::max(std::abs(Slope(tau)), 1e-9);
    f.sigma_t = sn * std::sqrt(VarianceFactor(tau)) / slope;
    return f;
  }
  return f;
}

ContactPredictor::ContactPredictor(const ContactOptions& o) : options_(o) {
  if (o.degree < 1 || o.degree > 3 || o.window < o.degree + 2)
    throw std::invalid_argument("ContactOptions: degree " + std::to_string(o.degree) + ", window " +
                                std::to_string(o.window) +
                                "; the degree is 1..3 and the window at least degree + 2");
  if (!(o.horizon_s > 0) || !(o.max_gap_s > 0) || o.noise_fits < 1)
    throw std::invalid_argument("ContactOptions: horizon_s, max_gap_s and noise_fits must be > 0");
}

void ContactPredictor::Reset() {
  window_.clear();
  have_last_ = false;
  last_interval_ = 0;
}

void ContactPredictor::Add(double t, double z) {
  if (!std::isfinite(t) || !std::isfinite(z))
    throw std::invalid_argument("ContactPredictor::Add: t " + Num(t) + ", z " + Num(z) +
                                " is not finite; drop such samples before");
  if (have_last_ && !(t > last_t_))
    throw std::invalid_argument("ContactPredictor::Add: t " + Num(t) +
                                " is not after the previous sample's " + Num(last_t_) +
                                "; timestamps must increase");
  if (have_last_) {
    last_interval_ = t - last_t_;
    if (last_interval_ > options_.max_gap_s) window_.clear();
  }
  have_last_ = true;
  last_t_ = t;
  window_.emplace_back(t, z);
  while (static_cast<int>(window_.size()) > options_.window) window_.pop_front();
  if (ready()) {
    const ContactFit fit({window_.begin(), window_.end()}, options_.degree);
    fit_sigmas_.push_back(fit.residual_sigma());
    while (static_cast<int>(fit_sigmas_.size()) > options_.noise_fits) fit_sigmas_.pop_front();
  }
}

double ContactPredictor::noise_sigma() const {
  if (fit_sigmas_.empty()) return 0;
  std::vector<double> v(fit_sigmas_.begin(), fit_sigmas_.end());
  std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
  return v[v.size() / 2];
}

ContactForecastFit ContactPredictor::Forecast(double h) const {
  if (!ready()) return {};
  const ContactFit fit({window_.begin(), window_.end()}, options_.degree);
  return fit.Crossing(h, options_.horizon_s, noise_sigma());
}

}  // namespace dsim::predictor
