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
// - Lag: the median over the take of (bottom - hit) of the assigned hits, fitted per take and
//   reported, or given (--lag). The true contacts on the tracker's clock are the hits plus it.
// - Ceiling: the stroke bottoms themselves, seen in hindsight and shifted by the lag, scored as
//   a method would be: how well the hand's own lowest point marks the contact on this tracker.
//   No causal method that times its sounds by the hand's motion can be expected to beat it.
//
// Bad input: a malformed hits file is refused with HitsError ("file:line: reason").
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "predictor/hit_eval.h"
#include "predictor/predictors.h"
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
  double t = 0;  // the V apex (s)
  double z = 0;  // the lowest sample's height (trace units)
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
  std::vector<double> midi_t[2];       // per hand: the hit times on the kit's clock (sorted)
  std::vector<double> lag_pairs_s[2];  // per hand: (bottom - hit) of the hits matched to a bottom
  std::vector<double> heights[2];      // per hand: the matched bottoms' heights
  int unassigned = 0;                  // unlabelled hits near no bottom of either hand
  int total() const { return static_cast<int>(midi_t[0].size() + midi_t[1].size()); }
};

HandHits AssignHits(const std::vector<MidiHit>& hits, const std::vector<StrokeBottom> bottoms[2]);

// The take's lag (s): the median of its lag pairs; 0 without any.
double FitLag(const HandHits& h);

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
};

struct TakeScore {
  double lag_s = 0;
  bool lag_fitted = false;
  int lag_pairs = 0;
  double head_z[2] = {0, 0};
  int hits = 0;  // hits of the hands, as assigned (the true contacts scored against)
  int unassigned = 0;
  HitScore ceiling;  // the stroke bottoms in hindsight, shifted by the lag
  std::vector<std::pair<HitMethod, HitScore>> methods;
};

TakeScore EvaluateTake(const Trace hands[2], const std::vector<MidiHit>& hits,
                       const PredictorConfig& config, const TakeEvalOptions& o);

}  // namespace dsim::predictor
