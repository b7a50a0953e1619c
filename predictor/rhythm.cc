#include "predictor/rhythm.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <string>
#include <vector>

namespace dsim::predictor {
namespace {

double Median(std::vector<double> v) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  const size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

std::string Num(double v) {
  char b[64];
  std::snprintf(b, sizeof b, "%.9g", v);
  return b;
}

// Robust standard deviation: 1.4826 times the median absolute deviation (normal consistency).
constexpr double kMadToSigma = 1.4826;

}  // namespace

RhythmPrior::RhythmPrior(const RhythmOptions& o) : options_(o) {
  if (o.min_hits < 2 || !(o.chord_s >= 0) || !(o.sigma_min_s > 0) || !(o.max_period_s > 0))
    throw std::invalid_argument(
        "RhythmOptions: min_hits >= 2, chord_s >= 0, sigma_min_s > 0 and max_period_s > 0");
}

void RhythmPrior::AddHit(double t, int limb) {
  if (!std::isfinite(t) || limb < 0)
    throw std::invalid_argument("RhythmPrior::AddHit: t " + Num(t) + ", limb " +
                                std::to_string(limb) + "; give a finite time and a limb >= 0");
  // In its place among the limb's hits; one of a chord (within chord_s of a neighbour) is one.
  const auto insert = [&](std::deque<double>* d, size_t keep) {
    if (!d->empty() && t - d->back() > options_.max_period_s) d->clear();
    const auto at = std::lower_bound(d->begin(), d->end(), t);
    const bool near_next = at != d->end() && *at - t < options_.chord_s;
    const bool near_prev = at != d->begin() && t - *(at - 1) < options_.chord_s;
    if (near_next || near_prev) return;
    d->insert(at, t);
    while (d->size() > keep) d->pop_front();
  };
  insert(&limb_hits_[limb], kLimbIntervals + 1);
  insert(&all_hits_, 4 * kTatumIntervals);
}

double RhythmPrior::tatum() const {
  std::vector<double> iv;
  for (size_t k = all_hits_.size(); k-- > 1 && static_cast<int>(iv.size()) < kTatumIntervals;) {
    iv.push_back(all_hits_[k] - all_hits_[k - 1]);
  }
  return iv.size() >= 3 ? Median(iv) : 0.0;
}

RhythmForecast RhythmPrior::Next(int limb, double not_before) const {
  RhythmForecast f;
  const auto it = limb_hits_.find(limb);
  if (it == limb_hits_.end() || static_cast<int>(it->second.size()) < options_.min_hits) return f;
  const auto& hits = it->second;
  std::vector<double> iv;
  for (size_t k = 1; k < hits.size(); ++k) iv.push_back(hits[k] - hits[k - 1]);
  double period = Median(iv);
  std::vector<double> dev;
  for (double d : iv) dev.push_back(std::abs(d - period));
  const double spread = kMadToSigma * Median(dev);
  double t = hits.back() + period;
  const double tau = options_.snap_to_grid ? tatum() : 0.0;
  if (tau > 0) {
    const double m = std::max(1.0, std::round(period / tau));
    if (std::abs(period - m * tau) < 0.25 * tau) period = m * tau;
    t = hits.back() + period;
    const double anchor = all_hits_.back();
    const double g = anchor + std::round((t - anchor) / tau) * tau;
    if (g > hits.back() && std::abs(g - t) < 0.25 * tau) t = g;
  }
  if (!(period > 0)) return f;
  while (t < not_before) t += period;
  f.valid = true;
  f.t = t;
  f.period = period;
  f.sigma = std::hypot(std::max(options_.sigma_min_s, spread), options_.sigma_min_s);
  return f;
}

}  // namespace dsim::predictor
