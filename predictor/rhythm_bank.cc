#include "predictor/rhythm_bank.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <stdexcept>

namespace dsim::predictor {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

std::string Num(double v) {
  char b[64];
  std::snprintf(b, sizeof b, "%.9g", v);
  return b;
}

double Median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

// The first tau + k P (tau in T, k >= 1) at or after not_before.
double FirstAfter(const std::vector<double>& T, double P, double not_before) {
  double best = kNaN;
  for (double tau : T) {
    const double k = std::max(1.0, std::ceil((not_before - tau) / P));
    double t = tau + k * P;
    if (t < not_before) t += P;  // rounding
    if (!(t >= best)) best = t;
  }
  return best;
}

}  // namespace

const std::vector<RhythmCandidate>& RhythmCandidates() {
  static const std::vector<RhythmCandidate> all = [] {
    std::vector<RhythmCandidate> c;
    for (int n = 1; n <= 4; ++n) c.push_back({RhythmCandidateKind::kOwnInterval, n});
    for (int m = 1; m <= 4; ++m) c.push_back({RhythmCandidateKind::kKitTatum, m});
    for (int n = 2; n <= 4; ++n) c.push_back({RhythmCandidateKind::kOwnPattern, n});
    for (int n = 2; n <= 8; ++n) c.push_back({RhythmCandidateKind::kKitPattern, n});
    return c;
  }();
  return all;
}

std::string RhythmCandidateName(const RhythmCandidate& c) {
  switch (c.kind) {
    case RhythmCandidateKind::kOwnInterval:
      return "own_interval_" + std::to_string(c.n);
    case RhythmCandidateKind::kKitTatum:
      return "kit_tatum_x" + std::to_string(c.n);
    case RhythmCandidateKind::kOwnPattern:
      return "own_pattern_" + std::to_string(c.n);
    case RhythmCandidateKind::kKitPattern:
      return "kit_pattern_" + std::to_string(c.n);
  }
  return "?";
}

RhythmBank::RhythmBank(const RhythmBankOptions& o) : options_(o) {
  const size_t n = RhythmCandidates().size();
  if (!(o.lead_s >= 0) || !(o.on_time_s > 0) || !(o.chord_s >= 0) || !(o.max_period_s > 0) ||
      !(o.max_pattern_s > 0) || o.memory < 1 || !(o.sigma_min_s > 0) || !(o.prior_weight >= 0) ||
      !(o.false_weight >= 0))
    throw std::invalid_argument(
        "RhythmBankOptions: lead_s >= 0, on_time_s > 0, chord_s >= 0, max_period_s > 0, "
        "max_pattern_s > 0, memory >= 1, sigma_min_s > 0, prior_weight >= 0 and false_weight >= 0");
  if (!o.prior.empty() && o.prior.size() != n)
    throw std::invalid_argument("RhythmBankOptions: prior has " + std::to_string(o.prior.size()) +
                                " values; give one per candidate (" + std::to_string(n) +
                                ") or none");
  recent_.assign(n, {});
  records_.assign(n, 0);
  on_time_total_.assign(n, 0);
  false_total_.assign(n, 0);
}

double RhythmBank::CandidateNext(const std::vector<KnownHit>& hits, int limb,
                                 const RhythmCandidate& c, double not_before,
                                 const RhythmBankOptions& o) {
  std::vector<double> own, kit;
  for (const KnownHit& h : hits) {
    kit.push_back(h.t);
    if (h.limb == limb) own.push_back(h.t);
  }
  std::sort(own.begin(), own.end());
  std::sort(kit.begin(), kit.end());
  std::vector<double> beats;  // one per beat: a hit within chord_s of the previous one is left out
  for (double t : kit)
    if (beats.empty() || t - beats.back() >= o.chord_s) beats.push_back(t);
  const size_t L = own.size(), M = beats.size();
  const auto ok = [&](double P, double max) { return P >= o.chord_s && P <= max && P > 0; };
  switch (c.kind) {
    case RhythmCandidateKind::kOwnInterval: {
      if (L < static_cast<size_t>(c.n) + 1) return kNaN;
      const double P = own[L - c.n] - own[L - c.n - 1];
      return ok(P, o.max_period_s) ? FirstAfter({own[L - 1]}, P, not_before) : kNaN;
    }
    case RhythmCandidateKind::kKitTatum: {
      std::vector<double> iv;
      for (size_t k = M;
           k-- > 1 && static_cast<int>(iv.size()) < RhythmBankOptions::kTatumIntervals;)
        if (beats[k] - beats[k - 1] <= o.max_period_s) iv.push_back(beats[k] - beats[k - 1]);
      if (iv.empty()) return kNaN;
      const double P = c.n * Median(iv);
      return ok(P, c.n * o.max_period_s) ? FirstAfter({beats[M - 1]}, P, not_before) : kNaN;
    }
    case RhythmCandidateKind::kOwnPattern: {
      if (L < static_cast<size_t>(c.n) + 1) return kNaN;
      const double P = own[L - 1] - own[L - 1 - c.n];
      if (!ok(P, o.max_pattern_s)) return kNaN;
      return FirstAfter(std::vector<double>(own.end() - c.n, own.end()), P, not_before);
    }
    case RhythmCandidateKind::kKitPattern: {
      if (M < static_cast<size_t>(c.n) + 1) return kNaN;
      const double P = beats[M - 1] - beats[M - 1 - c.n];
      if (!ok(P, o.max_pattern_s)) return kNaN;
      // The limb's hits of the bar (a chord's other hits belong to its beat).
      const double from = beats[M - 1 - c.n] + 0.5 * o.chord_s, to = kit.back();
      std::vector<double> T;
      for (double t : own)
        if (t > from && t <= to) T.push_back(t);
      return T.empty() ? kNaN : FirstAfter(T, P, not_before);
    }
  }
  return kNaN;
}

void RhythmBank::AddHit(double t, int limb, double known_t) {
  if (!std::isfinite(t) || !std::isfinite(known_t) || known_t < t || limb < 0)
    throw std::invalid_argument("RhythmBank::AddHit: t " + Num(t) + ", known_t " + Num(known_t) +
                                ", limb " + std::to_string(limb) +
                                "; give finite times, known_t >= t, and a limb >= 0");
  // The record: each candidate as it stood a lead before this hit.
  const double deadline = t - options_.lead_s;
  std::vector<KnownHit> then;
  for (const KnownHit& h : hits_)
    if (h.known_t <= deadline) then.push_back(h);
  std::vector<int> limbs;  // the other limbs heard so far
  for (const KnownHit& h : hits_)
    if (h.limb != limb && std::find(limbs.begin(), limbs.end(), h.limb) == limbs.end())
      limbs.push_back(h.limb);
  const auto& cands = RhythmCandidates();
  int best = -1;
  double best_score = 0, best_p = kNaN;
  bool any = false;
  for (size_t c = 0; c < cands.size(); ++c) {
    const double p = CandidateNext(then, limb, cands[c], deadline, options_);
    if (std::isfinite(p)) {
      const double sc = Score(static_cast<int>(c), deadline);
      if (best < 0 || sc > best_score) {
        best = static_cast<int>(c);
        best_score = sc;
        best_p = p;
      }
    }
    Record r;
    r.known_t = known_t;
    r.on_time = std::isfinite(p) && std::abs(p - t) <= options_.on_time_s;
    r.error = std::isfinite(p) ? p - t : kNaN;
    any = any || r.on_time;
    // A false alarm: the candidate put another limb's hit at this one, and that limb did not play.
    for (int j : limbs) {
      const double q = CandidateNext(then, j, cands[c], deadline, options_);
      if (!std::isfinite(q) || std::abs(q - t) > options_.on_time_s) continue;
      bool played = false;
      for (const KnownHit& h : hits_)
        played = played || (h.limb == j && std::abs(h.t - t) <= options_.chord_s);
      r.false_alarm = r.false_alarm || !played;
    }
    recent_[c].push_back(r);
    while (static_cast<int>(recent_[c].size()) > 4 * options_.memory) recent_[c].pop_front();
    ++records_[c];
    on_time_total_[c] += r.on_time;
    false_total_[c] += r.false_alarm;
  }
  ++choice_records_;
  any_on_time_ += any;
  choice_on_time_ += best >= 0 && std::abs(best_p - t) <= options_.on_time_s;
  hits_.push_back({t, limb, known_t});
}

double RhythmBank::Score(int c, double as_of) const {
  const auto& r = recent_.at(c);
  double hits = 0;
  int used = 0;
  for (auto x = r.rbegin(); x != r.rend() && used < options_.memory; ++x)
    if (x->known_t <= as_of) {
      hits += x->on_time - options_.false_weight * x->false_alarm;
      ++used;
    }
  const double prior = options_.prior.empty() ? 0.0 : options_.prior[c];
  const double w = options_.prior_weight;
  const double n = used + w;
  return n > 0 ? (hits + w * prior) / n : 0.0;
}

double RhythmBank::Spread(int c) const {
  double ss = 0;
  int n = 0;
  for (const Record& x : recent_[c])
    if (x.on_time) {
      ss += x.error * x.error;
      ++n;
    }
  return std::max(options_.sigma_min_s, n ? std::sqrt(ss / n) : options_.on_time_s);
}

std::vector<RhythmBankForecast> RhythmBank::All(int limb, double not_before) const {
  std::vector<RhythmBankForecast> out;
  const auto& cands = RhythmCandidates();
  for (size_t c = 0; c < cands.size(); ++c) {
    const double t = CandidateNext(hits_, limb, cands[c], not_before, options_);
    if (!std::isfinite(t)) continue;
    RhythmBankForecast f;
    f.valid = true;
    f.t = t;
    f.candidate = static_cast<int>(c);
    f.score = Score(f.candidate);
    f.sigma = Spread(f.candidate);
    out.push_back(f);
  }
  return out;
}

RhythmBankForecast RhythmBank::Next(int limb, double not_before) const {
  RhythmBankForecast f;
  const auto& cands = RhythmCandidates();
  for (size_t c = 0; c < cands.size(); ++c) {
    const double s = Score(static_cast<int>(c));
    if (f.valid && !(s > f.score)) continue;
    const double t = CandidateNext(hits_, limb, cands[c], not_before, options_);
    if (!std::isfinite(t)) continue;
    f.valid = true;
    f.t = t;
    f.score = s;
    f.candidate = static_cast<int>(c);
  }
  if (f.valid) f.sigma = Spread(f.candidate);
  return f;
}

void RecordRhythm(std::vector<KnownHit> hits, const RhythmBankOptions& o, RhythmRecords* r) {
  std::stable_sort(hits.begin(), hits.end(),
                   [](const KnownHit& a, const KnownHit& b) { return a.known_t < b.known_t; });
  RhythmBank bank(o);
  for (const KnownHit& h : hits) bank.AddHit(h.t, h.limb, h.known_t);
  const size_t n = RhythmCandidates().size();
  r->records.resize(n, 0);
  r->on_time.resize(n, 0);
  r->false_alarms.resize(n, 0);
  for (size_t c = 0; c < n; ++c) {
    r->records[c] += bank.records()[c];
    r->on_time[c] += bank.on_time()[c];
    r->false_alarms[c] += bank.false_alarms()[c];
  }
  r->hits += bank.choice_records();
  r->choice_on_time += bank.choice_on_time();
  r->any_on_time += bank.any_on_time();
}

}  // namespace dsim::predictor
