#include "predictor/rhythm_bank.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "test/support/expect_throws.h"

namespace dsim::predictor {
namespace {

int Index(const std::string& name) {
  const auto& c = RhythmCandidates();
  for (size_t k = 0; k < c.size(); ++k)
    if (RhythmCandidateName(c[k]) == name) return static_cast<int>(k);
  ADD_FAILURE() << "no candidate " << name;
  return -1;
}

TEST(RhythmBank, ExactlyPeriodicAlternationIsPredictedToFloatingPointPrecision) {
  // Two hands alternating every 125 ms, each hit known at its time: every interval candidate and
  // the tatum predict each hand's next hit exactly.
  RhythmBankOptions o;
  o.lead_s = 0.05;
  RhythmBank bank(o);
  std::vector<KnownHit> hits;
  for (int k = 0; k < 12; ++k) {
    hits.push_back({0.5 + 0.125 * k, k % 2, 0.5 + 0.125 * k});
    bank.AddHit(hits.back().t, hits.back().limb, hits.back().known_t);
  }
  // Hand 1's last hit at 0.5 + 11 * 0.125 = 1.875; its next at 2.125 (hand 0 plays 2.0).
  const RhythmBankForecast f = bank.Next(1, 1.9);
  ASSERT_TRUE(f.valid);
  EXPECT_NEAR(f.t, 2.125, 1e-12);
  EXPECT_NEAR(bank.Next(0, 1.9).t, 2.0, 1e-12);
  // Each own-interval and own-pattern candidate, and the tatum times two, speaks exactly.
  for (const char* name : {"own_interval_1", "own_pattern_2", "kit_tatum_x2", "kit_pattern_2"}) {
    const double t = RhythmBank::CandidateNext(hits, 1, RhythmCandidates()[Index(name)], 1.9, o);
    EXPECT_NEAR(t, 2.125, 1e-12) << name;
  }
  // The bank's choice was right a lead before every hit from the third on.
  EXPECT_GE(bank.choice_on_time(), bank.choice_records() - 2);
  // A limb never heard: its own candidates are silent (the kit's grid alone may speak for it).
  EXPECT_TRUE(std::isnan(
      RhythmBank::CandidateNext(hits, 2, RhythmCandidates()[Index("own_interval_1")], 1.9, o)));
}

TEST(RhythmBank, ARepeatingBarIsLearnedFromItsOwnRecord) {
  // One hand plays intervals 0.2, 0.1, 0.3 s over and over (a bar of 0.6 s): its last interval
  // is wrong two times in three, the bar (own_pattern_3) always right. The record finds it.
  const double iv[] = {0.2, 0.1, 0.3};
  RhythmBankOptions o;
  o.lead_s = 0.05;
  RhythmBank bank(o);
  double t = 1.0;
  std::vector<double> times;
  for (int k = 0; k < 16; ++k) {
    times.push_back(t);
    bank.AddHit(t, 0, t);
    t += iv[k % 3];
  }
  const RhythmBankForecast f = bank.Next(0, times.back() + 1e-9);
  ASSERT_TRUE(f.valid);
  EXPECT_NEAR(f.t, t, 1e-12);  // the next hit of the bar
  // Its last memory records all on time, shrunk towards its prior of 0 by prior_weight.
  EXPECT_NEAR(bank.Score(Index("own_pattern_3")), o.memory / (o.memory + o.prior_weight), 1e-12);
  EXPECT_LT(bank.Score(Index("own_interval_1")), 0.5);
}

TEST(RhythmBank, JitteredHitsArePredictedWithinAFewSigmas) {
  // A steady 0.25 s pulse with timing jitter sigma: a candidate built on two or three hits has
  // error of standard deviation at most sqrt(6) sigma (own_interval_1: 2 t_L - t_{L-1}); every
  // forecast lies within 5 sqrt(6) sigma of the hit.
  const double sigma = 0.003;
  std::mt19937 rng(11);
  std::normal_distribution<double> jitter(0, sigma);
  RhythmBankOptions o;
  o.lead_s = 0.05;
  RhythmBank bank(o);
  std::vector<double> hits;
  for (int k = 0; k < 60; ++k) hits.push_back(1.0 + 0.25 * k + jitter(rng));
  for (size_t k = 0; k + 1 < hits.size(); ++k) {
    bank.AddHit(hits[k], 0, hits[k]);
    if (k < 4) continue;
    const RhythmBankForecast f = bank.Next(0, hits[k] + 0.05);
    ASSERT_TRUE(f.valid);
    EXPECT_NEAR(f.t, hits[k + 1], 5 * std::sqrt(6.0) * sigma) << k;
  }
}

TEST(RhythmBank, ScoresOnlyWhatWasKnownALeadBefore) {
  // A hit known only 0.2 s after it happened cannot inform the prediction of a hit 0.1 s later:
  // with a lead of 0.05 s nothing was known in time, so no candidate spoke for the third hit.
  RhythmBankOptions o;
  o.lead_s = 0.05;
  RhythmBank bank(o);
  bank.AddHit(1.0, 0, 1.0);
  bank.AddHit(1.1, 0, 1.3);
  bank.AddHit(1.2, 0, 1.3);  // its deadline 1.15: only the first hit known
  for (int c : bank.on_time()) EXPECT_EQ(c, 0);
  EXPECT_EQ(bank.choice_on_time(), 0);
}

TEST(RhythmBank, RefusesBadInput) {
  RhythmBank bank;
  DSIM_EXPECT_THROWS_MESSAGE(bank.AddHit(std::nan(""), 0, 1), std::invalid_argument,
                             "give finite times");
  DSIM_EXPECT_THROWS_MESSAGE(bank.AddHit(1.0, 0, 0.5), std::invalid_argument, "known_t >= t");
  DSIM_EXPECT_THROWS_MESSAGE(bank.AddHit(1.0, -1, 1.0), std::invalid_argument, "limb >= 0");
  RhythmBankOptions o;
  o.prior = {0.5};
  DSIM_EXPECT_THROWS_MESSAGE(RhythmBank{o}, std::invalid_argument, "one per candidate");
}

}  // namespace
}  // namespace dsim::predictor
