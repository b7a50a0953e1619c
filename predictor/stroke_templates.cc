#include "predictor/stroke_templates.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "common/stats.h"

namespace dsim::predictor {
namespace {

void CheckOptions(const TemplateOptions& o) {
  if (!(o.step_s > 0) || o.steps < 1 || !(o.horizon_s > 0) || o.k < 1 || !(o.max_gap_s > 0) ||
      !(o.head_weight >= 0) || !std::isfinite(o.head_weight))
    throw std::invalid_argument(
        "TemplateOptions: step_s " + std::to_string(o.step_s) + ", steps " +
        std::to_string(o.steps) + ", horizon_s " + std::to_string(o.horizon_s) + ", k " +
        std::to_string(o.k) + ", max_gap_s " + std::to_string(o.max_gap_s) + ", head_weight " +
        std::to_string(o.head_weight) +
        "; step_s, horizon_s and max_gap_s must be > 0, steps and k >= 1, head_weight >= 0");
}

}  // namespace

StrokeFeatures::StrokeFeatures(const TemplateOptions& options) : o_(options) { CheckOptions(o_); }

size_t StrokeFeatures::size() const {
  return static_cast<size_t>(o_.steps) + 1 + (o_.rhythm_weight > 0 ? 4 : 0);
}

RhythmFeatures RhythmFeaturesAt(const std::vector<KnownHitTimes>& kit, int limb, double now_t,
                                double kit_t) {
  RhythmFeatures r;
  SinceKnownHits(kit, limb, now_t, kit_t, &r.since_own_s, &r.since_kit_s);
  constexpr double kChordS = 0.04, kMaxPeriodS = 1.5;
  constexpr size_t kTatumIntervals = 8;
  std::vector<double> all, own;
  for (const KnownHitTimes& h : kit) {
    if (h.known_t > now_t || h.t > kit_t) continue;
    all.push_back(h.t);
    if (h.limb == limb) own.push_back(h.t);
  }
  std::sort(all.begin(), all.end());
  std::sort(own.begin(), own.end());
  // The first of last + k period (k >= 1) after kit_t, less kit_t.
  const auto to_next = [kit_t](double last, double period) {
    return last + std::max(1.0, std::floor((kit_t - last) / period) + 1) * period - kit_t;
  };
  std::vector<double> beats, intervals;
  for (double t : all)
    if (beats.empty() || t - beats.back() >= kChordS) beats.push_back(t);
  for (size_t k = beats.size(); k-- > 1 && intervals.size() < kTatumIntervals;)
    if (beats[k] - beats[k - 1] <= kMaxPeriodS) intervals.push_back(beats[k] - beats[k - 1]);
  if (!intervals.empty()) r.to_grid_s = to_next(beats.back(), Percentile(intervals, 50));
  if (own.size() >= 2) {
    const double period = own.back() - own[own.size() - 2];
    if (period >= kChordS && period <= kMaxPeriodS) r.to_own_s = to_next(own.back(), period);
  }
  return r;
}

void SinceKnownHits(const std::vector<KnownHitTimes>& kit, int limb, double now_t, double kit_t,
                    double* since_own_s, double* since_kit_s) {
  double own = -std::numeric_limits<double>::infinity(), any = own;
  for (const KnownHitTimes& h : kit) {
    if (h.known_t > now_t || h.t > kit_t) continue;
    any = std::max(any, h.t);
    if (h.limb == limb) own = std::max(own, h.t);
  }
  const double nan = std::numeric_limits<double>::quiet_NaN();
  *since_own_s = std::isfinite(own) ? kit_t - own : nan;
  *since_kit_s = std::isfinite(any) ? kit_t - any : nan;
}

void StrokeFeatures::Add(double t, double z) {
  if (!std::isfinite(t) || !std::isfinite(z))
    throw std::invalid_argument("StrokeFeatures::Add: sample (t " + std::to_string(t) + ", z " +
                                std::to_string(z) + ") is not finite; drop it before adding");
  if (!samples_.empty() && t <= samples_.back().first)
    throw std::invalid_argument(
        "StrokeFeatures::Add: t " + std::to_string(t) + " is not after the previous sample's " +
        std::to_string(samples_.back().first) + "; samples must come in increasing time");
  if (!samples_.empty() && t - samples_.back().first > o_.max_gap_s) samples_.clear();
  samples_.emplace_back(t, z);
  // Keep one sample at or before the grid's oldest point.
  const double oldest = t - o_.steps * o_.step_s;
  while (samples_.size() > 2 && samples_[1].first <= oldest) samples_.pop_front();
}

bool StrokeFeatures::Features(double head, double since_own_s, double since_kit_s,
                              std::vector<double>* f) const {
  RhythmFeatures r;
  r.since_own_s = since_own_s;
  r.since_kit_s = since_kit_s;
  return Features(head, r, f);
}

bool StrokeFeatures::Features(double head, const RhythmFeatures& r, std::vector<double>* f) const {
  if (samples_.empty() || !std::isfinite(head)) return false;
  const double t = samples_.back().first, z = samples_.back().second;
  if (samples_.front().first > t - o_.steps * o_.step_s + 1e-12) return false;
  f->assign(size(), 0.0);
  size_t i = samples_.size() - 1;
  for (int j = 1; j <= o_.steps; ++j) {
    const double tj = t - j * o_.step_s;
    while (i > 0 && samples_[i - 1].first > tj) --i;
    // samples_[i - 1].first <= tj < samples_[i].first (or tj at the front sample)
    const auto& a = samples_[i > 0 ? i - 1 : 0];
    const auto& b = samples_[i];
    const double w = b.first > a.first ? (tj - a.first) / (b.first - a.first) : 0.0;
    (*f)[j - 1] = a.second + w * (b.second - a.second) - z;
  }
  (*f)[o_.steps] = o_.head_weight * (z - head);
  if (o_.rhythm_weight > 0) {
    const auto capped = [this](double s) {
      return std::isfinite(s) ? std::min(std::max(s, 0.0), o_.max_since_s) : o_.max_since_s;
    };
    (*f)[o_.steps + 1] = o_.rhythm_weight * capped(r.since_own_s);
    (*f)[o_.steps + 2] = o_.rhythm_weight * capped(r.since_kit_s);
    (*f)[o_.steps + 3] = o_.rhythm_weight * capped(r.to_grid_s);
    (*f)[o_.steps + 4] = o_.rhythm_weight * capped(r.to_own_s);
  }
  return true;
}

StrokeTemplates::StrokeTemplates(const TemplateOptions& options)
    : o_(options), dim_(StrokeFeatures(options).size()) {}

void StrokeTemplates::AddHand(int take, int limb, const std::vector<std::pair<double, double>>& t_z,
                              const std::function<double(double)>& head_at, double lag_s,
                              const std::vector<double>& hits,
                              const std::vector<KnownHitTimes>& kit) {
  answered_.clear();
  if (!std::isfinite(lag_s))
    throw std::invalid_argument("StrokeTemplates::AddHand: take " + std::to_string(take) +
                                " has lag " + std::to_string(lag_s) + "; it must be finite");
  if (!std::is_sorted(hits.begin(), hits.end()))
    throw std::invalid_argument("StrokeTemplates::AddHand: take " + std::to_string(take) +
                                "'s hits are not in time order; sort them");
  StrokeFeatures stream(o_);
  std::vector<double> f;
  for (const auto& [t, z] : t_z) {
    stream.Add(t, z);
    const double kit_t = t - lag_s;
    const RhythmFeatures r =
        o_.rhythm_weight > 0 ? RhythmFeaturesAt(kit, limb, t, kit_t) : RhythmFeatures{};
    if (!stream.Features(head_at(t), r, &f)) continue;
    const auto next = std::upper_bound(hits.begin(), hits.end(), kit_t);
    const double dt = next == hits.end() ? std::numeric_limits<double>::infinity() : *next - kit_t;
    features_.insert(features_.end(), f.begin(), f.end());
    labels_.push_back(dt <= o_.horizon_s ? dt : std::numeric_limits<double>::infinity());
    takes_.push_back(take);
  }
}

std::vector<double> StrokeTemplates::Neighbours(const std::vector<double>& f,
                                                int exclude_take) const {
  if (f.size() != dim_)
    throw std::invalid_argument("StrokeTemplates: a feature vector of size " +
                                std::to_string(f.size()) + "; the templates' is " +
                                std::to_string(dim_) + " (steps + 1)");
  std::string key(reinterpret_cast<const char*>(f.data()), f.size() * sizeof(double));
  key.append(reinterpret_cast<const char*>(&exclude_take), sizeof(exclude_take));
  const auto known = answered_.find(key);
  if (known != answered_.end()) return known->second;
  const size_t k = static_cast<size_t>(o_.k);
  // The k nearest so far as (distance^2, label), a max-heap on the distance.
  std::vector<std::pair<double, double>> best;
  best.reserve(k + 1);
  double worst = std::numeric_limits<double>::infinity();
  for (size_t r = 0; r < labels_.size(); ++r) {
    if (takes_[r] == exclude_take) continue;
    const double* x = &features_[r * dim_];
    double d = 0;
    for (size_t c = 0; c < dim_ && d < worst; ++c) {
      const double e = x[c] - f[c];
      d += e * e;
    }
    if (best.size() == k && d >= worst) continue;
    best.emplace_back(d, labels_[r]);
    std::push_heap(best.begin(), best.end());
    if (best.size() > k) {
      std::pop_heap(best.begin(), best.end());
      best.pop_back();
    }
    if (best.size() == k) worst = best.front().first;
  }
  std::sort_heap(best.begin(), best.end());
  std::vector<double> out;
  for (const auto& b : best) out.push_back(b.second);
  answered_.emplace(std::move(key), out);
  return out;
}

TemplateForecast StrokeTemplates::Forecast(const std::vector<double>& f, int exclude_take,
                                           double window_s) const {
  TemplateForecast r;
  const std::vector<double> n = Neighbours(f, exclude_take);
  if (n.empty()) return r;
  r.valid = true;
  std::vector<double> within;
  for (double dt : n)
    if (dt <= window_s) within.push_back(dt);
  r.p = static_cast<double>(within.size()) / static_cast<double>(n.size());
  if (within.empty()) return r;
  r.dt = Percentile(within, 50);
  std::vector<double> dev;
  for (double dt : within) dev.push_back(std::abs(dt - r.dt));
  r.sigma = 1.4826 * Percentile(dev, 50);
  return r;
}

}  // namespace dsim::predictor
