#include "predictor/real_hits.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "test/support/expect_throws.h"

namespace dsim::predictor {
namespace {

const std::string kData = std::string(DSIM_SOURCE_DIR) + "/test/data/ardrum_3_4_";
// The take's units: a closed hi-hat is struck about 0.8 units above the snare, about 0.25 m
// on a kit of this size (docs/file_formats.md "Drum hits").
constexpr double kUnitsPerM = 3.3;

Trace LoadHand(const std::string& hand) {
  Trace t = LoadTraceCsv(kData + hand + ".csv");
  ScalePositions(&t, kUnitsPerM);
  return t;
}

TEST(HitsCsv, ParsesTheKitsHits) {
  const auto hits = ParseHitsCsv(
      "t,instrument,velocity,limb\n0.5,snareDrum,0.4,lefthand\n0.6,bassDrum,1,rightfeet\n", "x");
  ASSERT_EQ(hits.size(), 2u);
  EXPECT_DOUBLE_EQ(hits[0].t, 0.5);
  EXPECT_EQ(hits[0].instrument, "snareDrum");
  EXPECT_TRUE(hits[0].by_hand());
  EXPECT_FALSE(hits[1].by_hand());
  EXPECT_EQ(LoadHitsCsv(kData + "hits.csv").size(), 14u);
}

TEST(HitsCsv, RefusesMalformedLinesWithTheirPlace) {
  const std::string h = "t,instrument,velocity,limb\n";
  DSIM_EXPECT_THROWS_MESSAGE(ParseHitsCsv("t,x,y,z\n", "f.csv"), HitsError,
                             "f.csv:1: header is 't,x,y,z'; expected t,instrument,velocity,limb");
  DSIM_EXPECT_THROWS_MESSAGE(ParseHitsCsv(h + "0.1,snareDrum,1.5,lefthand\n", "f.csv"), HitsError,
                             "f.csv:2: velocity 1.5 is outside 0..1");
  DSIM_EXPECT_THROWS_MESSAGE(ParseHitsCsv(h + "nan,snareDrum,0.5,lefthand\n", "f.csv"), HitsError,
                             "f.csv:2: t 'nan' is not a finite number");
  DSIM_EXPECT_THROWS_MESSAGE(
      ParseHitsCsv(h + "0.2,snareDrum,0.5,lefthand\n0.1,tom1,0.5,lefthand\n", "f.csv"), HitsError,
      "f.csv:3: t 0.1 is earlier than the previous hit's; hits are in time order");
  DSIM_EXPECT_THROWS_MESSAGE(ParseHitsCsv(h + "0.2,snareDrum,0.5,nose\n", "f.csv"), HitsError,
                             "f.csv:2: limb 'nose'; expected lefthand, righthand, rightfeet or "
                             "unspecified");
  DSIM_EXPECT_THROWS_MESSAGE(ParseHitsCsv(h + "0.2,snareDrum\n", "f.csv"), HitsError,
                             "f.csv:2: expected 4 fields \\(t,instrument,velocity,limb\\), got 2");
}

TEST(StrokeBottoms, TimesAStrokeAtTheApexOfItsVAndSkipsTremor) {
  // A V of 0.2 m each side with its apex at 0.5 s, sampled at 100 Hz off the apex, and a
  // tremor of 1 cm (under the stroke depth of 3 cm) at 1.5 s.
  Trace t;
  for (int k = 0; k < 200; ++k) {
    TraceSample s;
    s.t = 0.003 + 0.01 * k;
    const double stroke = std::min(2.0 * std::abs(s.t - 0.5), 0.2);
    const double tremor = 0.01 * std::max(0.0, 1 - std::abs(s.t - 1.5) / 0.05);
    s.position = {0, 0, 1.0 + (s.t < 1.0 ? stroke : 0.2 - tremor)};
    t.samples.push_back(s);
  }
  const auto b = StrokeBottoms(t);
  ASSERT_EQ(b.size(), 1u);
  EXPECT_NEAR(b[0].t, 0.5, 1e-9);
}

// A hand that strokes down to z = 1 m at each of `times` (V strokes of 2 m/s, 0.2 m deep),
// sampled at 100 Hz off the apexes.
Trace Strokes(const std::vector<double>& times) {
  Trace t;
  for (int k = 0; k < 200; ++k) {
    TraceSample s;
    s.t = 0.003 + 0.01 * k;
    double d = 1e9;
    for (double c : times) d = std::min(d, std::abs(s.t - c));
    s.position = {0, 0, 1.0 + std::min(2.0 * d, 0.2)};
    t.samples.push_back(s);
  }
  return t;
}

std::vector<MidiHit> HitsAt(const std::vector<double>& times, const std::string& limb) {
  std::vector<MidiHit> hits;
  for (double t : times) hits.push_back({t, "snareDrum", 0.5, limb});
  std::sort(hits.begin(), hits.end(), [](const MidiHit& a, const MidiHit& b) { return a.t < b.t; });
  return hits;
}

TEST(AssignHits, GivesAnUnlabelledHitToTheHandWhoseStrokeFollowsIt) {
  const std::vector<StrokeBottom> bottoms[2] = {StrokeBottoms(Strokes({0.5, 1.0, 1.5})),
                                                StrokeBottoms(Strokes({0.75, 1.25}))};
  ASSERT_EQ(bottoms[0].size(), 3u);
  ASSERT_EQ(bottoms[1].size(), 2u);
  // The kit's clock 30 ms ahead of the tracker's, and a bass drum that no hand plays.
  auto hits = HitsAt({0.47, 0.72, 0.97, 1.22, 1.47}, "unspecified");
  hits.push_back({1.6, "bassDrum", 0.5, "rightfeet"});
  HandHits h = AssignHits(hits, bottoms);
  EXPECT_EQ(h.total(), 5);
  EXPECT_EQ(h.unassigned, 0);
  EXPECT_EQ(h.midi_t[0], (std::vector<double>{0.47, 0.97, 1.47}));
  EXPECT_EQ(h.midi_t[1], (std::vector<double>{0.72, 1.22}));
  // A label wins over the nearest stroke; a hit near no stroke is counted, not scored.
  h = AssignHits(HitsAt({0.47}, "righthand"), bottoms);
  EXPECT_EQ(h.midi_t[1], std::vector<double>{0.47});
  EXPECT_EQ(AssignHits(HitsAt({0.1}, "unspecified"), bottoms).unassigned, 1);
}

TEST(FitLag, IsTheMedianDelayOfTheStrokesAfterTheHitsAndFollowsAShiftOfTheKitsClock) {
  const std::vector<StrokeBottom> bottoms[2] = {StrokeBottoms(Strokes({0.5, 1.0, 1.5})),
                                                StrokeBottoms(Strokes({0.75, 1.25}))};
  const auto hits = HitsAt({0.47, 0.72, 0.97, 1.22, 1.47}, "unspecified");
  EXPECT_NEAR(FitLag(AssignHits(hits, bottoms)), 0.030, 1e-9);
  auto later = hits;
  for (auto& m : later) m.t += 0.010;
  EXPECT_NEAR(FitLag(AssignHits(later, bottoms)), 0.020, 1e-9);
}

TEST(FitLag, OnTheRealTakeTheHandsLowestPointFollowsTheContact) {
  const Trace hands[2] = {LoadHand("left"), LoadHand("right")};
  const std::vector<StrokeBottom> bottoms[2] = {StrokeBottoms(hands[0]), StrokeBottoms(hands[1])};
  const HandHits h = AssignHits(LoadHitsCsv(kData + "hits.csv"), bottoms);
  EXPECT_EQ(h.total(), 14);
  EXPECT_EQ(h.unassigned, 0);
  EXPECT_FALSE(h.midi_t[0].empty());  // the take is played with both hands
  EXPECT_FALSE(h.midi_t[1].empty());
  const double lag = FitLag(h);
  // After the contact (the stick stops first, the tracker reports later), by less than the
  // match window.
  EXPECT_GE(lag, 0.0);
  EXPECT_LT(lag, 0.05);
}

TEST(EvaluateTake, TheHandsLowestPointsMarkEveryContactWithinAFrame) {
  const Trace hands[2] = {LoadHand("left"), LoadHand("right")};
  PredictorConfig config;
  TakeEvalOptions o;
  const TakeScore r = EvaluateTake(hands, LoadHitsCsv(kData + "hits.csv"), config, o);
  EXPECT_TRUE(r.lag_fitted);
  EXPECT_EQ(r.hits, 14);
  EXPECT_EQ(r.ceiling.hits_true, 14);
  EXPECT_EQ(r.ceiling.missed, 0);
  // The tracker samples every ~14 ms: in hindsight the lowest point is off the contact by
  // about half of that on average, and always well within the match window.
  EXPECT_LT(r.ceiling.timing_error_ms_mean, 14.0);
  ASSERT_EQ(r.methods.size(), AllHitMethods().size());
  for (const auto& [m, s] : r.methods) EXPECT_EQ(s.hits_true, 14) << HitMethodName(m);
  // A given lag is used as given.
  o.lag_s = 0.0;
  const TakeScore g = EvaluateTake(hands, LoadHitsCsv(kData + "hits.csv"), config, o);
  EXPECT_FALSE(g.lag_fitted);
  EXPECT_EQ(g.lag_s, 0.0);
}

}  // namespace
}  // namespace dsim::predictor
