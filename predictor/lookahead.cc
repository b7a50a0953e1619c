#include "predictor/lookahead.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "common/stats.h"

namespace dsim::predictor {
namespace {

// The member the causal choice starts from (and keeps on ties): a straight line through the last
// 5 samples (ExtrapolationFamily's index 3), what the training takes chose for the time to
// contact.
constexpr size_t kDefaultMember = 3;

// Grid points per horizon when bracketing the first crossing (as ContactFit::Crossing).
constexpr int kBracketSteps = 512;

void Check(bool ok, const std::string& what) {
  if (!ok) throw std::invalid_argument("LookaheadOptions: " + what);
}

// The times of one hand's hits known by t, in time order.
std::vector<double> KnownBy(const HandHits& h, int hand, double t) {
  std::vector<double> out;
  for (size_t i = 0; i < h.midi_t[hand].size(); ++i)
    if (h.known_t[hand][i] <= t) out.push_back(h.midi_t[hand][i]);
  return out;
}

}  // namespace

std::vector<Extrapolation> ExtrapolationFamily(int max_window) {
  std::vector<Extrapolation> f;
  for (int d = 1; d <= 3; ++d)
    for (int n = d + 1; n <= max_window; ++n) f.push_back({d, n});
  return f;
}

double ExtrapolatedCrossing(const std::vector<std::pair<double, double>>& s, int degree, double h,
                            double horizon_s) {
  const int n = static_cast<int>(s.size());
  const int m = degree + 1;
  if (degree < 1 || degree > 3 || n < m)
    throw std::invalid_argument("ExtrapolatedCrossing: " + std::to_string(n) +
                                " samples for degree " + std::to_string(degree) +
                                "; give a degree 1..3 and at least degree + 1 samples");
  const double t_last = s.back().first;
  const double span = t_last - s.front().first;
  if (!(span > 0))
    throw std::invalid_argument(
        "ExtrapolatedCrossing: the samples span no time; times must "
        "increase strictly");
  // u = tau / span for conditioning; z(tau) = sum b_j (tau / span)^j.
  Eigen::MatrixXd A(n, m);
  Eigen::VectorXd z(n);
  for (int i = 0; i < n; ++i) {
    const double u = (s[i].first - t_last) / span;
    double p = 1;
    for (int j = 0; j < m; ++j, p *= u) A(i, j) = p;
    z(i) = s[i].second;
  }
  const Eigen::VectorXd b = A.householderQr().solve(z);
  const auto height = [&](double tau) {
    const double u = tau / span;
    double v = 0;
    for (int j = m - 1; j >= 0; --j) v = v * u + b(j);
    return v;
  };
  if (height(0) <= h) return t_last;
  double lo = 0;
  for (int k = 1; k <= kBracketSteps; ++k) {
    const double hi = horizon_s * k / kBracketSteps;
    if (height(hi) > h) {
      lo = hi;
      continue;
    }
    double a = lo, c = hi;
    for (int it = 0; it < 100 && c - a > 1e-12; ++it) {
      const double mid = 0.5 * (a + c);
      (height(mid) > h ? a : c) = mid;
    }
    return t_last + 0.5 * (a + c);
  }
  return std::numeric_limits<double>::quiet_NaN();
}

LookaheadScore LookaheadTake(const Trace hands[2], const std::vector<MidiHit>& hits,
                             const TakeEvalOptions& o, const LookaheadOptions& lo) {
  Check(lo.lead_s > 0, "lead_s " + std::to_string(lo.lead_s) + " must be > 0");
  Check(lo.on_time_s > 0, "on_time_s " + std::to_string(lo.on_time_s) + " must be > 0");
  Check(lo.horizon_s > 0, "horizon_s " + std::to_string(lo.horizon_s) + " must be > 0");
  Check(lo.max_window >= 2, "max_window " + std::to_string(lo.max_window) + " must be >= 2");
  const std::vector<StrokeBottom> bottoms[2] = {StrokeBottoms(hands[0], o.stroke),
                                                StrokeBottoms(hands[1], o.stroke)};
  const HandHits h = AssignHits(hits, bottoms);
  const double lag_take = FitLag(h);
  const CausalCalibration cal(h, bottoms, o.lag_prior_s, o.head_quantile, o.lag_warmup_pairs,
                              o.head_warmup_pairs);
  const std::vector<Extrapolation> family = ExtrapolationFamily(lo.max_window);
  const double L = lo.lead_s;
  LookaheadScore r;
  r.member_true.assign(family.size(), 0);
  r.member_causal_head.assign(family.size(), 0);
  r.member_causal.assign(family.size(), 0);
  if (!h.lag_pairs_s[0].empty() || !h.lag_pairs_s[1].empty()) {
    r.take_lags_s.push_back(lag_take);
    for (int k = 0; k < 2; ++k)
      for (double p : h.lag_pairs_s[k]) r.lag_deviation_s.push_back(p - lag_take);
  }
  for (int k = 0; k < 2; ++k) {
    const auto& S = hands[k].samples;
    for (size_t i = 1; i < S.size(); ++i) r.frame_intervals_s.push_back(S[i].t - S[i - 1].t);
    // Member e from sample j (the latest it uses) against head H: its crossing, moved onto the
    // kit's clock, within on_time_s of the hit. Not clamped to the decision's time plus the lead
    // as a schedule is: the deadline's sample is chosen by the hit, and a clamped sound would be
    // on time by that choice alone (frames come less than on_time_s apart).
    const auto on_time = [&](const Extrapolation& e, size_t j, double H, double lag, double t_h) {
      if (!std::isfinite(H) || j + 1 < static_cast<size_t>(e.window)) return false;
      std::vector<std::pair<double, double>> w;
      for (size_t q = j + 1 - e.window; q <= j; ++q) w.emplace_back(S[q].t, S[q].position.z());
      const double tc = ExtrapolatedCrossing(w, e.degree, H, lo.horizon_s);
      if (!std::isfinite(tc)) return false;
      return std::abs(tc - lag - t_h) <= lo.on_time_s;
    };
    // The latest sample stamped at or before t; S.size() when none.
    const auto latest = [&](double t) {
      const auto it = std::upper_bound(S.begin(), S.end(), t,
                                       [](double v, const TraceSample& s) { return v < s.t; });
      return it == S.begin() ? S.size() : static_cast<size_t>(it - S.begin()) - 1;
    };
    // The causal choice: each member's record on this hand's earlier hits (on time with the
    // causal head and lag at their decision samples), counted once each hit is known.
    std::vector<std::pair<double, std::vector<bool>>> records;  // (known_t, on time per member)
    for (size_t i = 0; i < h.midi_t[k].size(); ++i) {
      ++r.hits;
      const double t_h = h.midi_t[k][i];
      const double deadline = t_h - L;
      const int b = h.bottom_of[k][i];
      bool kinematic_any = false;
      const size_t j = latest(deadline);
      if (b >= 0) ++r.with_bottom;
      if (j < S.size() && j >= 1) {
        const double s_t = S[j].t;
        if (deadline - s_t <= lo.fresh_s) ++r.fresh_sample;
        if (S[j].position.z() < S[j - 1].position.z()) ++r.falling;
        const double Hc = cal.Head(k, s_t), lag_c = cal.Lag(s_t);
        bool any_true = false, any_own = false, any_ch = false, any_c = false;
        for (size_t m = 0; m < family.size(); ++m) {
          const Extrapolation& e = family[m];
          if (b >= 0) {
            const double H = bottoms[k][b].z;
            const bool ok = on_time(e, j, H, lag_take, t_h);
            r.member_true[m] += ok;
            any_true |= ok;
            any_own |= on_time(e, j, H, bottoms[k][b].t - t_h, t_h);
          }
          const bool ch = on_time(e, j, Hc, lag_take, t_h);
          const bool c = on_time(e, j, Hc, lag_c, t_h);
          r.member_causal_head[m] += ch;
          r.member_causal[m] += c;
          any_ch |= ch;
          any_c |= c;
        }
        {
          std::vector<int> wins(family.size(), 0);
          for (const auto& [known, ok] : records)
            if (known <= s_t)
              for (size_t m = 0; m < family.size(); ++m) wins[m] += ok[m];
          size_t pick = std::min<size_t>(kDefaultMember, family.size() - 1);
          for (size_t m = 0; m < family.size(); ++m)
            if (wins[m] > wins[pick]) pick = m;
          std::vector<bool> ok(family.size());
          for (size_t m = 0; m < family.size(); ++m) ok[m] = on_time(family[m], j, Hc, lag_c, t_h);
          r.causal_choice += ok[pick];
          records.emplace_back(h.known_t[k][i], ok);
        }
        r.oracle += any_true;
        r.oracle_own_lag += any_own;
        r.oracle_causal_head += any_ch;
        r.oracle_causal_head_lag += any_c;
        if (b >= 0) {
          const double H = bottoms[k][b].z;
          for (size_t q = j; q >= 1 && S[q].t >= deadline - lo.search_s && !kinematic_any; --q)
            for (const Extrapolation& e : family)
              if (on_time(e, q, H, lag_take, t_h)) {
                kinematic_any = true;
                break;
              }
        }
      }
      r.oracle_any_sample += kinematic_any;
      if (b >= 0) {
        // A tracker without latency: the decision L before the hand's own contact on its clock.
        const size_t j2 = latest(t_h + lag_take - L);
        bool ok = false;
        if (j2 < S.size())
          for (const Extrapolation& e : family)
            ok = ok || on_time(e, j2, bottoms[k][b].z, lag_take, t_h);
        r.oracle_no_latency += ok;
      }
      // The rhythm oracle, from the hits known by the deadline.
      bool rhythm = false;
      const std::vector<double> own = KnownBy(h, k, deadline);
      std::vector<double> all = own;
      const std::vector<double> other = KnownBy(h, 1 - k, deadline);
      all.insert(all.end(), other.begin(), other.end());
      std::sort(all.begin(), all.end());
      const auto near = [&](double c) { return std::abs(c - t_h) <= lo.on_time_s; };
      for (size_t q = own.size(); q >= 2 && q + LookaheadOptions::kRhythmIntervals > own.size();
           --q)
        rhythm = rhythm || near(own.back() + (own[q - 1] - own[q - 2]));
      std::vector<double> beats;
      for (size_t q = all.size(); q >= 2 && beats.size() < LookaheadOptions::kTatumIntervals; --q)
        if (all[q - 1] - all[q - 2] >= lo.chord_s) beats.push_back(all[q - 1] - all[q - 2]);
      if (!beats.empty()) {
        const double tatum = Percentile(beats, 50);
        for (int mult = 1; mult <= 4; ++mult) rhythm = rhythm || near(all.back() + mult * tatum);
      }
      r.rhythm_oracle += rhythm;
      r.kinematic_or_rhythm += rhythm || kinematic_any;
    }
  }
  return r;
}

LookaheadScore MergeLookahead(const LookaheadScore& a, const LookaheadScore& b) {
  LookaheadScore r = a;
  r.hits += b.hits;
  r.with_bottom += b.with_bottom;
  r.fresh_sample += b.fresh_sample;
  r.falling += b.falling;
  r.oracle += b.oracle;
  r.oracle_any_sample += b.oracle_any_sample;
  r.oracle_own_lag += b.oracle_own_lag;
  r.oracle_no_latency += b.oracle_no_latency;
  r.oracle_causal_head += b.oracle_causal_head;
  r.oracle_causal_head_lag += b.oracle_causal_head_lag;
  r.causal_choice += b.causal_choice;
  r.rhythm_oracle += b.rhythm_oracle;
  r.kinematic_or_rhythm += b.kinematic_or_rhythm;
  const auto add = [](std::vector<int>* x, const std::vector<int>& y) {
    if (x->empty()) x->assign(y.size(), 0);
    for (size_t k = 0; k < y.size() && k < x->size(); ++k) (*x)[k] += y[k];
  };
  add(&r.member_true, b.member_true);
  add(&r.member_causal_head, b.member_causal_head);
  add(&r.member_causal, b.member_causal);
  const auto cat = [](std::vector<double>* x, const std::vector<double>& y) {
    x->insert(x->end(), y.begin(), y.end());
  };
  cat(&r.frame_intervals_s, b.frame_intervals_s);
  cat(&r.take_lags_s, b.take_lags_s);
  cat(&r.lag_deviation_s, b.lag_deviation_s);
  return r;
}

}  // namespace dsim::predictor
