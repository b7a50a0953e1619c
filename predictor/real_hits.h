#pragma once
// Drum hits of a real kit (its MIDI output) against the tracked hands that played them: the
// ground truth of `dsim musicworld-eval --hits` (docs/file_formats.md "Drum hits").
//
// A kit's MIDI hit is the true contact of a stick with a pad, measured independently of the
// tracker, on its own clock: the tracked hand's lowest point comes some tens of ms after it
// (tracker and MIDI latencies differ, and the hand is not the stick's tip). So:
// - Stroke bottoms: the lowest samples of a hand trace that the hand falls to and rises from by
//   at least min_depth within kStrokeWindow on each side (a tremor is not a stroke), timed at
//   the V apex of the two samples on each side where the fall and the rise meet between them.
// - Assignment: a hit of a hand (every instrument but the bass drum, played by the foot) goes
//   to the hand its limb names; an unlabelled one to the hand with a stroke bottom nearest to
//   the hit plus the nominal lag, within [kLagMin, kLagMax] of it.
// - Scoring: every method is scored against the kit's hits themselves (its clock), per hand.
// - What a method may know (causal calibration, CausalCalibration): at time t, the lag pairs
//   (bottom - hit) and the bottoms' heights of the hits whose bottom is known by t (a bottom is
//   known once the hand has risen min_depth from it, StrokeBottom::known_t). The lag it
//   schedules with is the median of those pairs once there are lag_warmup_pairs of them, before
//   that lag_prior_s (the median over the training takes); a hand's head is the head_quantile of
//   its known pairs' heights once it has head_warmup_pairs, before that of its known bottoms,
//   before any the other hand's, before that none (nothing strikes). A sound a method decides
//   at t is moved onto the kit's clock by the lag known at t.
// - Lag in hindsight: the median over the whole take of its pairs (FitLag); only the ceiling
//   uses it.
// - Ceiling (it looks ahead): the stroke bottoms themselves, seen in hindsight and shifted by
//   the take's own lag in hindsight, scored as a method would be: how well the hand's own
//   lowest point marks the contact on this tracker. No causal method that times its sounds by
//   the hand's motion can be expected to beat it.
//
// Bad input: a malformed hits file is refused with HitsError ("file:line: reason").
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "predictor/hit_eval.h"
#include "predictor/predictors.h"
#include "predictor/stroke_templates.h"
#include "predictor/trace.h"

namespace dsim::predictor {

struct MidiHit {
  double t = 0;  // s, on the kit's clock (the take's start at 0)
  std::string instrument;
  double velocity = 0;  // 0..1
  std::string limb;     // lefthand, righthand, rightfeet, unspecified
  // Played by a hand: not the bass drum (its pedal) and not a foot.
  bool by_hand() const { return instrument != "bassDrum" && limb != "rightfeet"; }
};

class HitsError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

std::vector<MidiHit> LoadHitsCsv(const std::string& path);
std::vector<MidiHit> ParseHitsCsv(const std::string& text, const std::string& source);

struct StrokeBottom {
  double t = 0;        // the V apex (s)
  double z = 0;        // the lowest sample's height (trace units)
  double known_t = 0;  // the first sample by which the rise of min_depth has been seen (s)
};

struct StrokeOptions {
  double min_depth = 0.03;                       // the fall and the rise on each side, at least (m)
  static constexpr double kStrokeWindow = 0.25;  // s each side of the lowest sample
  // The window of (bottom - hit) in which a bottom can be a hit's: the hand reaches its lowest
  // point after the stick's contact by up to a few frames; before it by at most one.
  static constexpr double kLagMin = -0.06;     // s
  static constexpr double kLagMax = 0.15;      // s
  static constexpr double kNominalLag = 0.02;  // s: ties between the hands go to the nearer one
  // Hits of one hand closer than this are one stroke (two pads struck at once: cymbal and
  // hi-hat, a rim shot).
  static constexpr double kSameStroke = 0.012;  // s
};

std::vector<StrokeBottom> StrokeBottoms(const Trace& trace, const StrokeOptions& o = {});

// A take's hits as the hands played them.
struct HandHits {
  std::vector<double> midi_t[2];        // per hand: the hit times on the kit's clock (sorted)
  std::vector<double> lag_pairs_s[2];   // per hand: (bottom - hit) of the hits matched to a bottom
  std::vector<double> heights[2];       // per hand: the matched bottoms' heights
  std::vector<double> pair_known_t[2];  // per hand: when each pair is known (its bottom's known_t)
  // per hand, per hit: when the hit and its hand are known (a labelled hit at its time, an
  // unlabelled one when the bottom it was assigned by is known)
  std::vector<double> known_t[2];
  // per hand, per hit: the index of its stroke bottom in that hand's bottoms, -1 for none
  std::vector<int> bottom_of[2];
  int unassigned = 0;  // unlabelled hits near no bottom of either hand
  int total() const { return static_cast<int>(midi_t[0].size() + midi_t[1].size()); }
};

HandHits AssignHits(const std::vector<MidiHit>& hits, const std::vector<StrokeBottom> bottoms[2]);

// The take's lag (s): the median of its lag pairs; 0 without any.
double FitLag(const HandHits& h);

// What a method may know of a take at time t (the header's "causal calibration").
class CausalCalibration {
 public:
  CausalCalibration(const HandHits& h, const std::vector<StrokeBottom> bottoms[2],
                    double lag_prior_s, double head_quantile, int lag_warmup_pairs,
                    int head_warmup_pairs);
  double Lag(double t) const;
  // NaN where no head is known yet.
  double Head(int hand, double t) const;

 private:
  double HeadOwn(int hand, double t) const;
  const HandHits& h_;
  const std::vector<StrokeBottom>* bottoms_;
  double lag_prior_s_, q_;
  int lag_warmup_, head_warmup_;
};

// One take: the two hands' traces (positions in m, z up) and the kit's hits.
struct TakeEvalOptions {
  TakeEvalOptions() { hit.on_time_s = 0.020; }
  // On time within 20 ms of the kit's hit; drum_height is set per hand (head_quantile).
  HitEvalOptions hit;
  StrokeOptions stroke;
  // The tracker-to-MIDI lag (s); NaN: fitted (FitLag).
  double lag_s = std::numeric_limits<double>::quiet_NaN();
  // Each hand's drum head, for the methods that strike a head: this quantile of the heights of
  // the hand's bottoms at its hits (the kit's pads as this take's tracker frame puts them; the
  // pads differ in height and the hand's lowest point scatters about them with the stick's
  // angle). Chosen on the takes used for fitting. A hand with no hit in the take strikes the
  // other hand's head.
  double head_quantile = 0.5;
  // Causal calibration (CausalCalibration): the lag before lag_warmup_pairs pairs are known
  // (the training takes' median), and the warm-ups.
  double lag_prior_s = StrokeOptions::kNominalLag;
  int lag_warmup_pairs = 3;
  int head_warmup_pairs = 2;
  // The time-to-contact methods (ScheduleContactSounds); lead_s is set from hit.lead_s.
  ContactScheduleOptions contact;
  // Which of the methods to run (others are left out of TakeScore).
  bool hit_methods = true;
  bool contact_methods = true;
  // Of the time-to-contact methods only these (empty: all).
  std::vector<ContactMethod> contact_only;
};

struct TakeScore {
  double lag_s = 0;  // in hindsight (the ceiling's), or the given one
  bool lag_fitted = false;
  int lag_pairs = 0;
  double head_z[2] = {0, 0};
  int hits = 0;  // hits of the hands, as assigned (the true contacts scored against)
  int unassigned = 0;
  HitScore ceiling;  // the stroke bottoms in hindsight, shifted by the lag
  std::vector<std::pair<HitMethod, HitScore>> methods;
  std::vector<std::pair<ContactMethod, HitScore>> contact_methods;
};

TakeScore EvaluateTake(const Trace hands[2], const std::vector<MidiHit>& hits,
                       const PredictorConfig& config, const TakeEvalOptions& o);

// Adds a training take's strokes to `templates` (the time-to-contact template method): both
// hands' heights, each hand's head as the methods learn it (CausalCalibration with o's
// quantile and warm-ups, so that the templates see the heads a scored take will), the hands' hits
// as assigned, and the take's own lag in hindsight (FitLag; a training take may look ahead).
void AddTakeTemplates(int take, const Trace hands[2], const std::vector<MidiHit>& hits,
                      const TakeEvalOptions& o, StrokeTemplates* templates);

}  // namespace dsim::predictor
