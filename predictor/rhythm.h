#pragma once
// A rhythm prior on the next hit of each limb (beat tracking): the times of the past hits give a
// tempo and a phase, hence a predicted time for a limb's next hit, with its spread.
//
// - Tatum (the kit's pulse): tau = the median of the last kTatumIntervals intervals between
//   successive hits of any limb, intervals under chord_s left out (pads struck at once).
// - A limb's period: P = the median of its last kLimbIntervals intervals, snapped to the nearest
//   whole number m >= 1 of tatums when within a quarter tatum of it (P = m tau).
// - Phase: the limb's next hit is its last hit plus P, moved to the nearest point of the kit's
//   grid, the latest hit of any limb plus whole tatums, when that point lies within a quarter
//   tatum (the other limbs' hits since the limb's last one carry the newer phase).
// - Spread: sigma = max(sigma_min_s, 1.4826 MAD) of the limb's recent intervals about their
//   median (the robust standard deviation of its timing), plus in quadrature sigma_min_s.
// Next(limb, not_before) is the first predicted hit at or after not_before (the period added
// as often as needed), and is valid only once the limb has min_hits hits.
//
// Hits may come out of order (a hit whose limb is known only later): each is put in its place.
// Bad input: a non-finite time or a negative limb throws std::invalid_argument naming it.
#include <deque>
#include <map>

namespace dsim::predictor {

struct RhythmOptions {
  int min_hits = 3;            // of the limb before it predicts (two intervals)
  double chord_s = 0.04;       // hits closer than this are one beat
  double sigma_min_s = 0.008;  // s: a drummer's timing is no steadier than this
  double max_period_s = 1.5;   // a longer pause is not a period: the limb starts afresh
  bool snap_to_grid = true;    // snap period and phase to the kit's tatum grid
};

struct RhythmForecast {
  bool valid = false;
  double t = 0;       // s
  double sigma = 0;   // s
  double period = 0;  // s: the limb's period used
};

class RhythmPrior {
 public:
  static constexpr int kTatumIntervals = 8;
  static constexpr int kLimbIntervals = 4;
  explicit RhythmPrior(const RhythmOptions& options = {});
  void AddHit(double t, int limb);
  RhythmForecast Next(int limb, double not_before) const;
  // The kit's tatum (s); 0 until it has three intervals.
  double tatum() const;

 private:
  RhythmOptions options_;
  std::map<int, std::deque<double>> limb_hits_;
  std::deque<double> all_hits_;  // every limb's, in the order given (times non-decreasing)
};

}  // namespace dsim::predictor
