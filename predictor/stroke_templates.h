#pragma once
// Analog forecast of a hand's next hit: the recent shape of its height, compared with the
// strokes of training takes whose hits are known, says whether a hit comes within the lead and
// when (a nearest-neighbour forecast over stroke templates).
//
// Features (StrokeFeatures), at each sample t of one hand's stream: the heights at
// t - j step_s (j = 1..steps), interpolated linearly between the samples at their own, irregular
// times, less the height at t (the stroke's shape, free of the pad's height), and the height at
// t above the head as known then, times head_weight; with rhythm_weight > 0 four more
// (RhythmFeatures, on the kit's clock, from the hits known at t): the time since this hand's
// latest known hit and since the kit's (any hand's), and the time to the kit's grid's next beat
// (its latest beat plus whole tatums, the tatum the median of its last 8 intervals between beats,
// hits within 40 ms one beat) and to the hand's own next (its latest hit plus whole periods of
// its last interval), each capped at max_since_s (also where none is known yet), times
// rhythm_weight (m/s: how many metres of shape a second of rhythm weighs). Undefined (not ready)
// until the stream covers t - steps step_s without a gap over max_gap_s. (Every sample is compared,
// rising or falling: at 1/15 s a fifth of the hits' hands are not yet falling a lead before the
// hit.)
//
// Templates (StrokeTemplates): every sample of the training takes' hands with its features and
// its label: the time from the sample to the hand's next hit, both on the kit's clock (the
// sample's time less the take's lag), or none when that is over horizon_s. A query finds the k
// templates nearest in Euclidean distance (leaving out those of one take, so that a take scored
// with templates of its own takes is scored by the others only) and returns their labels.
// Forecast(window): the share of the k whose hit lies within `window` of the sample (p), and
// the median and the scaled median absolute deviation (1.4826 MAD, the standard deviation for
// a normal spread) of those hits' times: a sound is scheduled where p is high enough, at the
// neighbours' median.
//
// Units: s and m. Bad input (a non-finite time or height, a time not after the previous one,
// options out of range, a feature vector of the wrong size) throws std::invalid_argument
// naming the value and the fix.
#include <deque>
#include <functional>
#include <limits>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

namespace dsim::predictor {

struct TemplateOptions {
  double step_s = 0.010;     // the features' grid (s)
  int steps = 9;             // heights at t - j step_s, j = 1..steps
  double head_weight = 0.2;  // weight of the height above the head in the distance
  double horizon_s = 0.3;    // a hit further ahead than this is none
  int k = 16;                // neighbours
  double max_gap_s = 0.1;    // a longer interval restarts the stream
  double rhythm_weight = 0;  // m/s; 0: no rhythm features
  double max_since_s = 1.0;  // the rhythm features' cap (s)
};

// The rhythm features at kit_t from the hits known by now_t (the header's; NaN: none;
// RhythmFeaturesAt below).
struct RhythmFeatures {
  double since_own_s = std::numeric_limits<double>::quiet_NaN();
  double since_kit_s = std::numeric_limits<double>::quiet_NaN();
  double to_grid_s = std::numeric_limits<double>::quiet_NaN();  // to the kit grid's next beat
  double to_own_s = std::numeric_limits<double>::quiet_NaN();   // to the hand's own next
};

// One hand's stream of heights and its features at the latest sample.
class StrokeFeatures {
 public:
  explicit StrokeFeatures(const TemplateOptions& options = {});
  // Adds a sample. Throws std::invalid_argument on a non-finite time or height, or a time not
  // after the previous sample's.
  void Add(double t, double z);
  // The features at the latest sample against head height `head`, since_own_s and since_kit_s
  // the times since the hand's and the kit's latest known hits (NaN: none; unused without
  // rhythm features). False: not ready, or the head not finite.
  bool Features(double head, double since_own_s, double since_kit_s, std::vector<double>* f) const;
  // The same with every rhythm feature (RhythmFeaturesAt).
  bool Features(double head, const RhythmFeatures& r, std::vector<double>* f) const;
  size_t size() const;  // steps + 1, + 4 with rhythm features
  double last_t() const { return samples_.empty() ? 0.0 : samples_.back().first; }

 private:
  TemplateOptions o_;
  std::deque<std::pair<double, double>> samples_;
};

// A kit's hit as the rhythm features know it.
struct KnownHitTimes {
  double t = 0;        // s, the kit's clock
  int limb = 0;        // the hand
  double known_t = 0;  // s: known from then on (the stream's clock)
};

// The times since limb's and the kit's latest hits known by now_t, both from kit_t (NaN: none).
void SinceKnownHits(const std::vector<KnownHitTimes>& kit, int limb, double now_t, double kit_t,
                    double* since_own_s, double* since_kit_s);

RhythmFeatures RhythmFeaturesAt(const std::vector<KnownHitTimes>& kit, int limb, double now_t,
                                double kit_t);

struct TemplateForecast {
  bool valid = false;  // neighbours found
  double p = 0;        // share of the k neighbours with a hit within the window
  double dt = std::numeric_limits<double>::infinity();  // median time to that hit (s)
  double sigma = 0;                                     // 1.4826 MAD of those times (s)
};

class StrokeTemplates {
 public:
  explicit StrokeTemplates(const TemplateOptions& options = {});
  // Adds the templates of one hand of training take `take`: its trace (z up, m), its head as
  // known at each time (NaN: none yet), the take's lag (s, tracker behind the kit), the hand's
  // hits on the kit's clock (sorted; the labels) and the kit's hits as they became known
  // (hit time, limb, known time; the rhythm features, from the hits known at each sample).
  // Throws std::invalid_argument on a non-finite lag or unsorted hits.
  void AddHand(int take, int limb, const std::vector<std::pair<double, double>>& t_z,
               const std::function<double(double)>& head_at, double lag_s,
               const std::vector<double>& hits, const std::vector<KnownHitTimes>& kit);
  size_t size() const { return labels_.size(); }
  const TemplateOptions& options() const { return o_; }
  // The time to the next hit (s) of the k nearest templates not of take exclude_take, nearest
  // first (infinity: none within the horizon). Throws std::invalid_argument when f is not of
  // the features' size (StrokeFeatures::size). The answer is kept for the same query (a take
  // scored again with other schedule parameters searches once); AddHand forgets them.
  std::vector<double> Neighbours(const std::vector<double>& f, int exclude_take) const;
  // The forecast from those neighbours for a hit within window_s of the sample.
  TemplateForecast Forecast(const std::vector<double>& f, int exclude_take, double window_s) const;

 private:
  TemplateOptions o_;
  size_t dim_;
  std::vector<double> features_;  // size() x dim_, row-major
  std::vector<double> labels_;    // s to the next hit, infinity: none
  std::vector<int> takes_;
  mutable std::unordered_map<std::string, std::vector<double>> answered_;
};

}  // namespace dsim::predictor
