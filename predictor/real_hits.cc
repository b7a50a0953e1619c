#include "predictor/real_hits.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>

#include "common/stats.h"

namespace dsim::predictor {
namespace {

[[noreturn]] void Fail(const std::string& source, int line, const std::string& why) {
  throw HitsError(source + ":" + std::to_string(line) + ": " + why);
}

std::vector<std::string> SplitComma(const std::string& s) {
  std::vector<std::string> out;
  std::string field;
  std::istringstream in(s);
  while (std::getline(in, field, ',')) out.push_back(field);
  if (!s.empty() && s.back() == ',') out.emplace_back();
  return out;
}

double Number(const std::string& field, const std::string& what, const std::string& source,
              int line) {
  size_t used = 0;
  double v = 0;
  try {
    v = std::stod(field, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used == 0 || used != field.size() || !std::isfinite(v))
    Fail(source, line, what + " '" + field + "' is not a finite number");
  return v;
}

// The V apex of the fall (a, b) and the rise (c, d) where it lies between b and c, else the
// lowest sample's time.
double ApexTime(const TraceSample& a, const TraceSample& b, const TraceSample& low,
                const TraceSample& c, const TraceSample& d) {
  double t = 0, z = 0;
  return VApex(a, b, c, d, &t, &z) ? t : low.t;
}

}  // namespace

std::vector<MidiHit> ParseHitsCsv(const std::string& text, const std::string& source) {
  std::istringstream in(text);
  std::string line;
  int n = 0;
  if (!std::getline(in, line))
    Fail(source, 1, "empty file; expected the header t,instrument,velocity,limb");
  ++n;
  if (!line.empty() && line.back() == '\r') line.pop_back();
  if (line != "t,instrument,velocity,limb")
    Fail(source, 1, "header is '" + line + "'; expected t,instrument,velocity,limb");
  std::vector<MidiHit> hits;
  while (std::getline(in, line)) {
    ++n;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty()) continue;
    const auto f = SplitComma(line);
    if (f.size() != 4)
      Fail(source, n,
           "expected 4 fields (t,instrument,velocity,limb), got " + std::to_string(f.size()));
    MidiHit h;
    h.t = Number(f[0], "t", source, n);
    if (h.t < 0) Fail(source, n, "t " + f[0] + " is negative; times start at 0");
    if (!hits.empty() && h.t < hits.back().t)
      Fail(source, n, "t " + f[0] + " is earlier than the previous hit's; hits are in time order");
    h.instrument = f[1];
    if (h.instrument.empty()) Fail(source, n, "the instrument is empty");
    h.velocity = Number(f[2], "velocity", source, n);
    if (h.velocity < 0 || h.velocity > 1) Fail(source, n, "velocity " + f[2] + " is outside 0..1");
    h.limb = f[3];
    if (h.limb != "lefthand" && h.limb != "righthand" && h.limb != "rightfeet" &&
        h.limb != "unspecified")
      Fail(source, n,
           "limb '" + h.limb + "'; expected lefthand, righthand, rightfeet or unspecified");
    hits.push_back(h);
  }
  return hits;
}

std::vector<MidiHit> LoadHitsCsv(const std::string& path) {
  std::ifstream f(path);
  if (!f) throw HitsError(path + ": cannot open the hits file");
  std::stringstream ss;
  ss << f.rdbuf();
  return ParseHitsCsv(ss.str(), path);
}

std::vector<StrokeBottom> StrokeBottoms(const Trace& trace, const StrokeOptions& o) {
  std::vector<StrokeBottom> out;
  const auto& S = trace.samples;
  const double W = StrokeOptions::kStrokeWindow;
  for (size_t k = 2; k + 2 < S.size(); ++k) {
    const double z = S[k].position.z();
    if (!(z < S[k - 1].position.z() && z <= S[k + 1].position.z())) continue;
    double before = z, after = z;
    for (size_t j = k; j-- > 0 && S[j].t >= S[k].t - W;)
      before = std::max(before, S[j].position.z());
    for (size_t j = k + 1; j < S.size() && S[j].t <= S[k].t + W; ++j)
      after = std::max(after, S[j].position.z());
    if (before - z < o.min_depth || after - z < o.min_depth) continue;
    double known = S[k + 2].t;
    for (size_t j = k + 1; j < S.size(); ++j) {
      if (S[j].position.z() - z >= o.min_depth) {
        known = std::max(known, S[j].t);
        break;
      }
    }
    out.push_back({ApexTime(S[k - 2], S[k - 1], S[k], S[k + 1], S[k + 2]), z, known});
  }
  return out;
}

HandHits AssignHits(const std::vector<MidiHit>& hits, const std::vector<StrokeBottom> bottoms[2]) {
  HandHits h;
  // The bottom of hand `hand` that hit time t may be, nearest to the nominal lag; -1 if none.
  const auto nearest = [&](int hand, double t, double* lag) {
    int best = -1;
    double best_d = 0;
    for (size_t i = 0; i < bottoms[hand].size(); ++i) {
      const double d = bottoms[hand][i].t - t;
      if (d < StrokeOptions::kLagMin || d > StrokeOptions::kLagMax) continue;
      if (best < 0 || std::abs(d - StrokeOptions::kNominalLag) <
                          std::abs(best_d - StrokeOptions::kNominalLag)) {
        best = static_cast<int>(i);
        best_d = d;
      }
    }
    *lag = best_d;
    return best;
  };
  for (const MidiHit& m : hits) {
    if (!m.by_hand()) continue;
    double lag[2] = {0, 0};
    const int b[2] = {nearest(0, m.t, &lag[0]), nearest(1, m.t, &lag[1])};
    int hand = -1;
    if (m.limb == "lefthand") {
      hand = 0;
    } else if (m.limb == "righthand") {
      hand = 1;
    } else if (b[0] >= 0 && b[1] >= 0) {
      hand = std::abs(lag[0] - StrokeOptions::kNominalLag) <=
                     std::abs(lag[1] - StrokeOptions::kNominalLag)
                 ? 0
                 : 1;
    } else if (b[0] >= 0 || b[1] >= 0) {
      hand = b[0] >= 0 ? 0 : 1;
    }
    if (hand < 0) {
      ++h.unassigned;
      continue;
    }
    auto& times = h.midi_t[hand];
    if (!times.empty() && m.t - times.back() < StrokeOptions::kSameStroke) continue;
    times.push_back(m.t);
    const bool labelled = m.limb == "lefthand" || m.limb == "righthand";
    h.known_t[hand].push_back(
        labelled || b[hand] < 0 ? m.t : std::max(m.t, bottoms[hand][b[hand]].known_t));
    h.bottom_of[hand].push_back(b[hand]);
    if (b[hand] >= 0) {
      h.lag_pairs_s[hand].push_back(lag[hand]);
      h.heights[hand].push_back(bottoms[hand][b[hand]].z);
      h.pair_known_t[hand].push_back(std::max(m.t, bottoms[hand][b[hand]].known_t));
    }
  }
  return h;
}

double FitLag(const HandHits& h) {
  std::vector<double> all = h.lag_pairs_s[0];
  all.insert(all.end(), h.lag_pairs_s[1].begin(), h.lag_pairs_s[1].end());
  return all.empty() ? 0.0 : Percentile(all, 50);
}

CausalCalibration::CausalCalibration(const HandHits& h, const std::vector<StrokeBottom> bottoms[2],
                                     double lag_prior_s, double head_quantile, int lag_warmup_pairs,
                                     int head_warmup_pairs)
    : h_(h),
      bottoms_(bottoms),
      lag_prior_s_(lag_prior_s),
      q_(head_quantile),
      lag_warmup_(lag_warmup_pairs),
      head_warmup_(head_warmup_pairs) {}

double CausalCalibration::Lag(double t) const {
  std::vector<double> known;
  for (int k = 0; k < 2; ++k) {
    for (size_t i = 0; i < h_.lag_pairs_s[k].size(); ++i)
      if (h_.pair_known_t[k][i] <= t) known.push_back(h_.lag_pairs_s[k][i]);
  }
  return static_cast<int>(known.size()) >= lag_warmup_ && !known.empty() ? Percentile(known, 50)
                                                                         : lag_prior_s_;
}

double CausalCalibration::HeadOwn(int hand, double t) const {
  std::vector<double> z;
  for (size_t i = 0; i < h_.heights[hand].size(); ++i)
    if (h_.pair_known_t[hand][i] <= t) z.push_back(h_.heights[hand][i]);
  if (static_cast<int>(z.size()) >= head_warmup_ && !z.empty()) return Percentile(z, 100 * q_);
  z.clear();
  for (const StrokeBottom& b : bottoms_[hand])
    if (b.known_t <= t) z.push_back(b.z);
  return z.empty() ? std::numeric_limits<double>::quiet_NaN() : Percentile(z, 100 * q_);
}

double CausalCalibration::Head(int hand, double t) const {
  const double own = HeadOwn(hand, t);
  return std::isnan(own) ? HeadOwn(1 - hand, t) : own;
}

TakeScore EvaluateTake(const Trace hands[2], const std::vector<MidiHit>& hits,
                       const PredictorConfig& config, const TakeEvalOptions& o) {
  const std::vector<StrokeBottom> bottoms[2] = {StrokeBottoms(hands[0], o.stroke),
                                                StrokeBottoms(hands[1], o.stroke)};
  const HandHits h = AssignHits(hits, bottoms);
  TakeScore r;
  r.lag_fitted = std::isnan(o.lag_s);
  r.lag_s = r.lag_fitted ? FitLag(h) : o.lag_s;
  r.lag_pairs = static_cast<int>(h.lag_pairs_s[0].size() + h.lag_pairs_s[1].size());
  r.hits = h.total();
  r.unassigned = h.unassigned;
  const CausalCalibration cal(h, bottoms, o.lag_prior_s, o.head_quantile, o.lag_warmup_pairs,
                              o.head_warmup_pairs);
  const auto lag_at = [&](double t) { return r.lag_fitted ? cal.Lag(t) : o.lag_s; };
  // The truth: the kit's hits, on its own clock.
  std::vector<double> truth[2];
  for (int k = 0; k < 2; ++k) {
    truth[k] = h.midi_t[k];
    r.head_z[k] = cal.Head(k, std::numeric_limits<double>::infinity());  // at the take's end
  }
  // The ceiling looks ahead: the bottoms, less the take's own lag in hindsight.
  std::vector<ScheduledSound> ceiling[2];
  for (int k = 0; k < 2; ++k) {
    for (const StrokeBottom& b : bottoms[k]) {
      ScheduledSound s;
      s.decided_t = s.t = b.t - r.lag_s;
      ceiling[k].push_back(s);
    }
  }
  r.ceiling = MergeScores(ScoreSounds(ceiling[0], truth[0], o.hit),
                          ScoreSounds(ceiling[1], truth[1], o.hit));
  if (o.hit_methods) {
    for (HitMethod m : AllHitMethods()) {
      HitScore per_hand[2];
      for (int k = 0; k < 2; ++k) {
        HitEvalOptions ho = o.hit;
        ho.head_at = [&cal, k](double t) { return cal.Head(k, t); };
        std::vector<ScheduledSound> sounds = ScheduleSounds(hands[k], m, config, ho);
        for (ScheduledSound& s : sounds) s.t -= lag_at(s.decided_t);
        per_hand[k] = ScoreSounds(sounds, truth[k], ho);
      }
      r.methods.emplace_back(m, MergeScores(per_hand[0], per_hand[1]));
    }
  }
  if (o.contact_methods) {
    std::vector<KitHit> kit;
    for (int k = 0; k < 2; ++k)
      for (size_t i = 0; i < h.midi_t[k].size(); ++i)
        kit.push_back({h.midi_t[k][i], k, h.known_t[k][i]});
    ContactScheduleOptions co = o.contact;
    co.lead_s = o.hit.lead_s;
    for (ContactMethod m : AllContactMethods()) {
      if ((m == ContactMethod::kTemplate || m == ContactMethod::kTemplateRhythm) && !co.templates)
        continue;
      if (!o.contact_only.empty() &&
          std::find(o.contact_only.begin(), o.contact_only.end(), m) == o.contact_only.end())
        continue;
      HitScore per_hand[2];
      for (int k = 0; k < 2; ++k) {
        const auto head_at = [&cal, k](double t) { return cal.Head(k, t); };
        per_hand[k] = ScoreSounds(ScheduleContactSounds(hands[k], head_at, lag_at, kit, k, m, co),
                                  truth[k], o.hit);
      }
      r.contact_methods.emplace_back(m, MergeScores(per_hand[0], per_hand[1]));
    }
  }
  return r;
}

void AddTakeTemplates(int take, const Trace hands[2], const std::vector<MidiHit>& hits,
                      const TakeEvalOptions& o, StrokeTemplates* templates) {
  const std::vector<StrokeBottom> bottoms[2] = {StrokeBottoms(hands[0], o.stroke),
                                                StrokeBottoms(hands[1], o.stroke)};
  const HandHits h = AssignHits(hits, bottoms);
  const CausalCalibration cal(h, bottoms, o.lag_prior_s, o.head_quantile, o.lag_warmup_pairs,
                              o.head_warmup_pairs);
  const double lag = FitLag(h);
  std::vector<KnownHitTimes> kit;
  for (int k = 0; k < 2; ++k)
    for (size_t i = 0; i < h.midi_t[k].size(); ++i)
      kit.push_back({h.midi_t[k][i], k, h.known_t[k][i]});
  for (int k = 0; k < 2; ++k) {
    std::vector<std::pair<double, double>> t_z;
    for (const TraceSample& s : hands[k].samples) t_z.emplace_back(s.t, s.position.z());
    templates->AddHand(
        take, k, t_z, [&cal, k](double t) { return cal.Head(k, t); }, lag, h.midi_t[k], kit);
  }
}

}  // namespace dsim::predictor
