#pragma once
// A bank of rhythm candidates for a limb's next hit, chosen by their own causal record on the
// stream: what each candidate would have predicted a lead before each past hit, and how often
// that was on time (the causal counterpart of lookahead.h's rhythm oracle, which picks the best
// candidate per hit in hindsight).
//
// Candidates (RhythmCandidates()), each a template of times T and a period P, predicting the
// limb's hits at tau + k P (tau in T, k >= 1); the forecast for `not_before` is the first such
// time at or after it. From the hits known so far, the limb's (own, h_1 .. h_L) and the kit's
// (every limb's, hits within chord_s of the previous one left out: one beat; a_1 .. a_M):
// - kOwnInterval n (1..4): T = {h_L}, P = h_{L-n+1} - h_{L-n} (one of the limb's last intervals).
// - kKitTatum m (1..4): T = {a_M}, P = m tatum, the tatum the median of the kit's last
//   kTatumIntervals intervals.
// - kOwnPattern n (2..4): the limb's last n intervals repeat: P = h_L - h_{L-n},
//   T = {h_{L-n+1} .. h_L}.
// - kKitPattern n (2..8): the kit's last n intervals (a bar) repeat, and the limb plays in it
//   as it did: P = a_M - a_{M-n}, T = the limb's hits in (a_M - P, a_M].
// A period outside [chord_s, max_pattern_s] (kOwnInterval, kKitTatum: max_period_s) makes the
// candidate silent.
//
// The record: when a hit (t, limb) becomes known, each candidate is run on the hits known by
// t - lead_s (their known_t) for that limb with not_before = t - lead_s, and its error
// (prediction - t) kept; a silent candidate counts as wrong. The candidate is also run for every
// other limb heard: where it puts that limb's hit within on_time_s of this one and that limb did
// not play within chord_s of it, the record is a false alarm (a kit-wide grid that gives every
// hand every beat). Both limbs' hits count for every candidate (a drummer's groove is shared).
// A candidate's score is the mean over its last `memory` records of (on time: |error| <=
// on_time_s) - false_weight (false alarm), shrunk towards its prior (the training takes' mean,
// prior_weight pseudo-records); the forecast is the best scoring
// candidate that speaks, with its score and spread (the RMS of its recent on-time errors, no
// less than sigma_min_s). Ties go to the candidate listed first.
//
// Units: s. Bad input: a non-finite time, a known time before the hit, a negative limb, or
// options out of range throw std::invalid_argument naming the value.
#include <deque>
#include <limits>
#include <string>
#include <utility>
#include <vector>

namespace dsim::predictor {

enum class RhythmCandidateKind { kOwnInterval, kKitTatum, kOwnPattern, kKitPattern };

struct RhythmCandidate {
  RhythmCandidateKind kind = RhythmCandidateKind::kOwnInterval;
  int n = 1;  // the interval back, the tatum multiple, or the pattern's intervals
};

// The bank's candidates, in their fixed order (the index is the candidate's id).
const std::vector<RhythmCandidate>& RhythmCandidates();
std::string RhythmCandidateName(const RhythmCandidate& c);

struct RhythmBankOptions {
  double lead_s = 1.0 / 15;  // records are of predictions made this long before each hit
  double on_time_s = 0.020;  // a prediction this close to the hit was right
  double chord_s = 0.04;     // kit hits closer than this are one beat
  double max_period_s = 1.5;
  double max_pattern_s = 4.0;  // the longest repeating pattern
  int memory = 8;              // records per candidate
  double sigma_min_s = 0.008;
  // Per candidate (RhythmCandidates() order): its on-time share on the training takes; empty:
  // all 0.
  std::vector<double> prior;
  double prior_weight = 2;
  // A record's worth: 1 when on time, less false_weight when the candidate put another limb's
  // hit at this one's time and that limb did not play within chord_s of it.
  double false_weight = 1;
  static constexpr int kTatumIntervals = 8;
};

struct RhythmBankForecast {
  bool valid = false;
  double t = 0;      // s
  double sigma = 0;  // s
  double score = 0;  // the chosen candidate's shrunk on-time share
  int candidate = -1;
};

// A hit with its limb, as the bank knows it.
struct KnownHit {
  double t = 0;
  int limb = 0;
  double known_t = 0;  // when it (and its limb) became known, >= t
};

class RhythmBank {
 public:
  explicit RhythmBank(const RhythmBankOptions& options = {});
  // A hit that has just become known (its known_t: now). Hits may come out of time order.
  void AddHit(double t, int limb, double known_t);
  // The limb's next hit at or after not_before by the best scoring candidate that speaks.
  RhythmBankForecast Next(int limb, double not_before) const;
  // Every candidate that speaks for limb at or after not_before: (time, score), in candidate
  // order (valid, t, score and candidate set; sigma as Next gives it).
  std::vector<RhythmBankForecast> All(int limb, double not_before) const;
  // Candidate c on `hits` (any order; each one's known_t is not looked at) for limb's first hit
  // at or after not_before; NaN when it is silent.
  static double CandidateNext(const std::vector<KnownHit>& hits, int limb, const RhythmCandidate& c,
                              double not_before, const RhythmBankOptions& o);
  // Candidate c's shrunk score from the records of the hits known by as_of (the last memory of
  // them).
  double Score(int c, double as_of = std::numeric_limits<double>::infinity()) const;
  // The bank's own choice as it stood a lead before each hit (the best scoring candidate that
  // spoke then, by the records known then): how many hits it was scored on, and on time.
  int choice_records() const { return choice_records_; }
  int choice_on_time() const { return choice_on_time_; }
  // Hits on which some candidate was on time (in hindsight: the best candidate per hit).
  int any_on_time() const { return any_on_time_; }
  // Per candidate: records and on-time ones, over the whole stream.
  const std::vector<int>& records() const { return records_; }
  const std::vector<int>& on_time() const { return on_time_total_; }
  const std::vector<int>& false_alarms() const { return false_total_; }

 private:
  struct Record {
    bool on_time = false;
    double error = 0;
    double known_t = 0;  // the scored hit's
    bool false_alarm = false;
  };
  double Spread(int c) const;
  RhythmBankOptions options_;
  std::vector<KnownHit> hits_;
  std::vector<std::deque<Record>> recent_;
  std::vector<int> records_, on_time_total_, false_total_;
  int choice_records_ = 0, choice_on_time_ = 0, any_on_time_ = 0;
};

// The records over streams of hits (RecordRhythm adds one).
struct RhythmRecords {
  std::vector<int> records, on_time, false_alarms;  // per candidate
  int hits = 0;
  int choice_on_time = 0;  // the bank's own choice, a lead before each hit (causal)
  int any_on_time = 0;     // some candidate on time (looks ahead: the best one per hit)
};
// One stream (the bank's AddHit in known_t order, with o's prior) added to *r.
void RecordRhythm(std::vector<KnownHit> hits, const RhythmBankOptions& o, RhythmRecords* r);

}  // namespace dsim::predictor
