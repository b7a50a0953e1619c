#pragma once
// What a prediction ahead of time could at best do on a take of real drumming: ceilings that
// LOOK AHEAD (they use each hit's stroke in hindsight), not methods. They say how far the
// causal methods of predictor/hit_eval.h are from what the tracked hands allow at a lead L.
//
// Clocks and deadline, as the causal schedules have them (ScheduleContactSounds): a sound for a
// kit hit at t_h must be decided from the hand's samples stamped at or before t_h - L (the
// decision deadline); a forecast crossing t* of the hand's trace (the tracker's clock) is
// t* - lag on the kit's clock. A hit is on time when that forecast is within on_time_s of t_h
// (not clamped to the decision's time plus L, as a schedule clamps its sound: the deadline's
// sample is picked by the hit, and frames come less than on_time_s apart). Every share below is of
// all the hands' hits (AssignHits), those without a stroke bottom counting as failures.
//
// - Extrapolation family: polynomials of degree d = 1 (constant velocity), 2 (constant
//   acceleration), 3 (constant jerk) through (n = d + 1, exact) or least-squares fitted to
//   (n > d + 1) the last n samples at their own times, n <= max_window: the kinematic
//   extrapolations and the time-to-contact fits of predictor/contact.h. A member's crossing is
//   the first root of z(t) = H after the last sample within horizon_s (the last sample's time
//   when it is at or below H).
// - Kinematic oracle: a hit is on time when some member, from the latest sample before the
//   deadline, with H the stroke's own lowest sample (hindsight) and the take's lag in
//   hindsight (FitLag), sounds on time. Variants: the decision from any sample of the
//   search_s before the deadline (the ideal sample), the hit's own lag (its bottom - hit), the
//   deadline L before the hand's own contact on the tracker (t_h + lag - L: a tracker without
//   latency), and the causal head and lag (CausalCalibration at the decision sample) with the
//   member still chosen in hindsight. Beside them, the causal counterpart (it does not look
//   ahead): the member with the most on-time hits of the hand's earlier hits known by then.
// - Each member alone at the latest sample, with (a) the true head and the take's lag, (b) the
//   causal head and the take's lag, (c) the causal head and lag: what the head and the lag cost
//   a fixed extrapolation, before any confidence gate or false hit.
// - Samples: the decision sample no older than fresh_s at the deadline; the hand falling there
//   (its last step down); the frame intervals.
// - Lag: each take's median (bottom - hit) pair, and every pair's deviation from its take's
//   median (the tracker's own timing noise against the kit: no lag, however learned, times a
//   hit better than its pair's deviation from it).
// - Rhythm oracle: of the hits known by the deadline (KitHit::known_t), the hand's last hit plus
//   one of its last kRhythmIntervals intervals, or the kit's last hit plus m = 1..4 of its
//   tatum (the median of its last intervals of at least chord_s); on time when the best of
//   these is within on_time_s of t_h.
// Bad input: options with a non-positive lead, tolerance, horizon or a window under 2 throw
// std::invalid_argument naming the option.
#include <utility>
#include <vector>

#include "predictor/real_hits.h"

namespace dsim::predictor {

struct LookaheadOptions {
  double lead_s = 1.0 / 15;
  double on_time_s = 0.020;
  int max_window = 6;      // samples, at least 2
  double horizon_s = 0.3;  // how far past the last sample a crossing is looked for
  double search_s = 0.05;  // the ideal sample: any this long before the deadline
  double fresh_s = 0.020;  // a decision sample at most this old at the deadline
  double chord_s = 0.04;   // kit intervals shorter than this are one beat (RhythmOptions)
  static constexpr int kRhythmIntervals = 4;
  static constexpr int kTatumIntervals = 8;
};

struct Extrapolation {
  int degree = 1;
  int window = 2;
};
// d = 1..3, n = d + 1..max_window, in that order.
std::vector<Extrapolation> ExtrapolationFamily(int max_window);

// The crossing time (absolute, s) of height h by the degree-d polynomial fitted to samples
// (t_i, z_i) (times increasing, at least d + 1), the first after the last sample within
// horizon_s; the last sample's time when its fitted height is at or below h; NaN when none.
double ExtrapolatedCrossing(const std::vector<std::pair<double, double>>& samples, int degree,
                            double h, double horizon_s);

struct LookaheadScore {
  int hits = 0;
  int with_bottom = 0;  // matched to a stroke bottom (a lag pair)
  int fresh_sample = 0;
  int falling = 0;
  int oracle = 0;  // best member, latest sample, true head, take's lag
  int oracle_any_sample = 0;
  int oracle_own_lag = 0;
  int oracle_no_latency = 0;
  int oracle_causal_head = 0;      // best member, causal head, take's lag
  int oracle_causal_head_lag = 0;  // best member, causal head and lag
  // Not looking ahead: the member with the most on-time hits among the hand's earlier hits known
  // by the decision sample (a straight line through 5 samples until one has more), causal head
  // and lag.
  int causal_choice = 0;
  std::vector<int> member_true;  // per ExtrapolationFamily member: (a), (b), (c) above
  std::vector<int> member_causal_head;
  std::vector<int> member_causal;
  int rhythm_oracle = 0;
  int kinematic_or_rhythm = 0;  // oracle_any_sample or rhythm_oracle
  std::vector<double> frame_intervals_s;
  std::vector<double> take_lags_s;      // one per take with a pair
  std::vector<double> lag_deviation_s;  // each pair's (pair - its take's median)
};

// One take (hands in m, z up). o gives the strokes, the causal calibration and its priors as the
// methods run them.
LookaheadScore LookaheadTake(const Trace hands[2], const std::vector<MidiHit>& hits,
                             const TakeEvalOptions& o, const LookaheadOptions& lo);

LookaheadScore MergeLookahead(const LookaheadScore& a, const LookaheadScore& b);

}  // namespace dsim::predictor
