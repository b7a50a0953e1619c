#include "predictor/real_hits.h"

#include <algorithm>
#include <cmath>
#include <fstream>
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

// Below any trace: a head that nothing reaches.
constexpr double kNoHead = 1e9;  // m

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
    out.push_back({ApexTime(S[k - 2], S[k - 1], S[k], S[k + 1], S[k + 2]), z});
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
    if (b[hand] >= 0) {
      h.lag_pairs_s[hand].push_back(lag[hand]);
      h.heights[hand].push_back(bottoms[hand][b[hand]].z);
    }
  }
  return h;
}

double FitLag(const HandHits& h) {
  std::vector<double> all = h.lag_pairs_s[0];
  all.insert(all.end(), h.lag_pairs_s[1].begin(), h.lag_pairs_s[1].end());
  return all.empty() ? 0.0 : Percentile(all, 50);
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
  std::vector<double> truth[2];
  bool has_head[2];
  for (int k = 0; k < 2; ++k) {
    for (double t : h.midi_t[k]) truth[k].push_back(t + r.lag_s);
    has_head[k] = !h.heights[k].empty();
    if (has_head[k]) r.head_z[k] = Percentile(h.heights[k], 100 * o.head_quantile);
  }
  // A hand that struck nothing in the take strikes the other hand's head (its strokes are
  // false hits); with no hit at all there is no head to strike.
  for (int k = 0; k < 2; ++k) {
    if (!has_head[k]) r.head_z[k] = has_head[1 - k] ? r.head_z[1 - k] : -kNoHead;
  }
  std::vector<ScheduledSound> ceiling[2];
  for (int k = 0; k < 2; ++k) {
    for (const StrokeBottom& b : bottoms[k]) {
      ScheduledSound s;
      s.decided_t = s.t = b.t;
      ceiling[k].push_back(s);
    }
  }
  r.ceiling = MergeScores(ScoreSounds(ceiling[0], truth[0], o.hit),
                          ScoreSounds(ceiling[1], truth[1], o.hit));
  for (HitMethod m : AllHitMethods()) {
    HitScore per_hand[2];
    for (int k = 0; k < 2; ++k) {
      HitEvalOptions ho = o.hit;
      ho.drum_height = r.head_z[k];
      per_hand[k] = ScoreSounds(ScheduleSounds(hands[k], m, config, ho), truth[k], ho);
    }
    r.methods.emplace_back(m, MergeScores(per_hand[0], per_hand[1]));
  }
  return r;
}

}  // namespace dsim::predictor
