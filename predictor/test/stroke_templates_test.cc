#include "predictor/stroke_templates.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <utility>
#include <vector>

#include "predictor/hit_eval.h"
#include "test/support/expect_throws.h"

namespace dsim::predictor {
namespace {

constexpr double kPi = 3.14159265358979323846;

// A drumming hand over a head at H: z = H + A |sin(pi t / T)| (a stick that rebounds at the
// head: contacts at t = n T, a V at each). With feint_every > 0, every feint_every-th contact
// (n a multiple of it) is a feint: the hand turns d above the head, z + d (1 - |sin|)^2 (the
// same stroke from its top, which it leaves smoothly, bent away in its lower part). Sampled at
// the irregular intervals of a consumer tracker (10-37 ms), starting at `phase`.
struct Drummer {
  double H = 0.1, A = 0.3, T = 0.5, d = 0.05;
  int feint_every = 0;  // 0: no feints
  // Whether the contact next after t (the stroke t falls in) is a feint.
  bool Feint(double t) const {
    const long n = std::lround(std::ceil(t / T));
    return feint_every > 0 && n % feint_every == 0;
  }
  double Z(double t) const {
    const double s = std::abs(std::sin(kPi * t / T));
    const long nearest = std::lround(t / T);
    const bool feint = feint_every > 0 && nearest % feint_every == 0;
    return H + A * s + (feint ? d * (1 - s) * (1 - s) : 0.0);
  }
  // The contacts at t = n T that are not feints, in (0, until].
  std::vector<double> Hits(double until) const {
    std::vector<double> h;
    for (int n = 1; n * T <= until; ++n)
      if (feint_every == 0 || n % feint_every != 0) h.push_back(n * T);
    return h;
  }
  std::vector<std::pair<double, double>> Samples(double phase, double until) const {
    const double dt[] = {0.010, 0.037, 0.014, 0.022, 0.013, 0.030, 0.011, 0.019};
    std::vector<std::pair<double, double>> s;
    int k = 0;
    for (double t = phase; t <= until; t += dt[k++ % 8]) s.emplace_back(t, Z(t));
    return s;
  }
};

const auto kHeadAt = [](double) { return 0.1; };

// A hand trace of (time, height) samples (z up).
Trace HandOf(const std::vector<std::pair<double, double>>& samples) {
  Trace hand;
  for (const auto& [t, z] : samples) {
    TraceSample s;
    s.t = t;
    s.position = {0, 0, z};
    hand.samples.push_back(s);
  }
  return hand;
}

// The drummer's hand from `phase` to `until`.
Trace HandOf(const Drummer& drummer, double phase, double until) {
  return HandOf(drummer.Samples(phase, until));
}

TEST(StrokeFeatures, ALinearFallIsItsSlopeTimesTheGridAtIrregularSamples) {
  // z = 0.5 - 2 t: linear interpolation is exact, so feature j is 2 j step_s to rounding.
  TemplateOptions o;
  o.steps = 4;
  o.head_weight = 0.5;
  StrokeFeatures f(o);
  const double dt[] = {0.010, 0.037, 0.014, 0.022, 0.013};
  double t = 0;
  for (int k = 0; k < 5; ++k, t += dt[k % 5]) f.Add(t, 0.5 - 2 * t);
  std::vector<double> x;
  ASSERT_TRUE(f.Features(0.1, 0, 0, &x));
  ASSERT_EQ(x.size(), 5u);
  for (int j = 1; j <= 4; ++j) EXPECT_NEAR(x[j - 1], 2 * j * o.step_s, 1e-12);
  EXPECT_NEAR(x[4], 0.5 * (0.5 - 2 * f.last_t() - 0.1), 1e-12);
}

TEST(StrokeFeatures, NotReadyUntilTheGridIsCoveredNorAcrossAGap) {
  TemplateOptions o;  // 9 steps of 10 ms: 90 ms of history
  StrokeFeatures f(o);
  std::vector<double> x;
  f.Add(0.0, 0.3);
  f.Add(0.05, 0.3);
  EXPECT_FALSE(f.Features(0.1, 0, 0, &x));
  f.Add(0.09, 0.3);
  EXPECT_TRUE(f.Features(0.1, 0, 0, &x));
  EXPECT_FALSE(f.Features(std::numeric_limits<double>::quiet_NaN(), 0, 0, &x));
  f.Add(0.25, 0.3);  // a gap of 160 ms restarts the stream
  EXPECT_FALSE(f.Features(0.1, 0, 0, &x));
}

TEST(StrokeFeatures, BadSamplesAreRefusedWithTheFix) {
  StrokeFeatures f;
  f.Add(0.1, 0.2);
  DSIM_EXPECT_THROWS_MESSAGE(f.Add(0.1, 0.2), std::invalid_argument, "increasing time");
  DSIM_EXPECT_THROWS_MESSAGE(f.Add(0.2, std::nan("")), std::invalid_argument, "not finite");
  TemplateOptions bad;
  bad.k = 0;
  DSIM_EXPECT_THROWS_MESSAGE(StrokeFeatures{bad}, std::invalid_argument, "k >= 1");
}

TEST(SinceKnownHits, OnlyTheHitsKnownByNowCount) {
  const std::vector<KnownHitTimes> kit = {{1.0, 0, 1.0}, {1.2, 1, 1.2}, {1.4, 0, 1.6}};
  double own = 0, any = 0;
  SinceKnownHits(kit, 0, 1.5, 1.5, &own, &any);  // the hit at 1.4 is not known before 1.6
  EXPECT_DOUBLE_EQ(own, 0.5);
  EXPECT_NEAR(any, 0.3, 1e-12);
  SinceKnownHits(kit, 1, 1.1, 1.1, &own, &any);
  EXPECT_TRUE(std::isnan(own));
  EXPECT_NEAR(any, 0.1, 1e-12);
}

TEST(RhythmFeaturesAt, TheGridsAndTheHandsNextBeatsFromTheHitsKnownByNow) {
  // Two hands alternating every 0.25 s (each every 0.5 s); the hit at 1.75 is known at 2.0 only.
  const std::vector<KnownHitTimes> kit = {
      {1.0, 0, 1.0}, {1.25, 1, 1.25}, {1.5, 0, 1.5}, {1.75, 1, 2.0}};
  RhythmFeatures r = RhythmFeaturesAt(kit, 0, 1.8, 1.8);
  EXPECT_NEAR(r.since_own_s, 0.3, 1e-12);
  EXPECT_NEAR(r.since_kit_s, 0.3, 1e-12);
  EXPECT_NEAR(r.to_grid_s, 0.2, 1e-12);    // 1.5 + 2 tatums of 0.25
  EXPECT_NEAR(r.to_own_s, 0.2, 1e-12);     // 1.5 + its interval 0.5
  r = RhythmFeaturesAt(kit, 1, 2.0, 1.8);  // now known: the grid's next beat is 2.0 as well
  EXPECT_NEAR(r.since_kit_s, 0.05, 1e-12);
  EXPECT_NEAR(r.to_grid_s, 0.2, 1e-12);
  EXPECT_NEAR(r.to_own_s, 0.45, 1e-12);    // 1.75 + 0.5
  r = RhythmFeaturesAt(kit, 1, 1.6, 1.6);  // one hit of the hand: no period of its own
  EXPECT_NEAR(r.since_own_s, 0.35, 1e-12);
  EXPECT_NEAR(r.to_grid_s, 0.15, 1e-12);
  EXPECT_TRUE(std::isnan(r.to_own_s));
  EXPECT_TRUE(std::isnan(RhythmFeaturesAt(kit, 0, 0.5, 0.5).to_grid_s));
  // As features: capped at max_since_s where none, times rhythm_weight, after the shape.
  TemplateOptions o;
  o.steps = 2;
  o.rhythm_weight = 0.5;
  StrokeFeatures f(o);
  for (double t : {0.0, 0.01, 0.02}) f.Add(t, 0.3);
  std::vector<double> x;
  ASSERT_TRUE(f.Features(0.1, RhythmFeaturesAt(kit, 1, 1.6, 1.6), &x));
  ASSERT_EQ(x.size(), 7u);
  EXPECT_NEAR(x[3], 0.5 * 0.35, 1e-12);
  EXPECT_NEAR(x[5], 0.5 * 0.15, 1e-12);
  EXPECT_NEAR(x[6], 0.5 * o.max_since_s, 1e-12);
}

TEST(StrokeTemplates, TheNearestTemplateTimesTheNextContactOfAnotherlySampledTake) {
  // Templates from 200 strokes sampled one way; queries on a take sampled from another phase,
  // on the fall 30-100 ms before each contact. The tolerance from the physics: linear
  // interpolation of the samples up to 37 ms apart errs by at most max|z''| 37^2 / 8 ms^2
  // (2 mm here), which at the fall's slowest speed in those 190 ms of grid and lead (1.2 m/s)
  // shifts the matched phase by 1.7 ms; summed over the grid's points, at most 3 times that,
  // and the templates' phases lie a fraction of a ms apart (200 strokes' samples, 10-37 ms
  // apart each).
  const Drummer drummer;
  TemplateOptions o;
  o.k = 1;
  StrokeTemplates templates(o);
  templates.AddHand(0, 0, drummer.Samples(0.0, 100.0), kHeadAt, 0.0, drummer.Hits(101), {});
  const double zpp = drummer.A * std::pow(kPi / drummer.T, 2);
  const double v_min = drummer.A * kPi / drummer.T * std::cos(kPi * 0.19 / drummer.T);
  const double tol = 3 * (zpp * 0.037 * 0.037 / 8) / v_min + 0.0005;
  StrokeFeatures stream(o);
  std::vector<double> f;
  int queried = 0;
  for (const auto& [t, z] : drummer.Samples(0.0071, 20.0)) {
    stream.Add(t, z);
    const double to_contact = drummer.T * std::ceil(t / drummer.T) - t;
    if (to_contact < 0.03 || to_contact > 0.1 || !stream.Features(0.1, 0, 0, &f)) continue;
    const TemplateForecast r = templates.Forecast(f, -1, 0.15);
    ASSERT_TRUE(r.valid);
    EXPECT_EQ(r.p, 1.0) << "at " << t;
    EXPECT_NEAR(r.dt, to_contact, tol) << "at " << t;
    ++queried;
  }
  EXPECT_GT(queried, 40);  // about 3 samples in each of the 40 strokes' 70 ms
  // The query take's own templates are left out when it is the one excluded.
  EXPECT_FALSE(templates.Forecast(f, 0, 0.15).valid);
}

TEST(StrokeTemplates, FeintsAreToldFromHitsByTheirHeightAboveTheHead) {
  // Every third stroke turns 5 cm above the head: its templates have no hit. At 30-80 ms before
  // its contact a feint's shape over the 90 ms grid differs from a hit's by d (1 - |sin|)^2
  // at its latest point less that at its oldest: 12-23 mm, 6 times the interpolation's 2 mm
  // error at least, so the 4 nearest templates are all of the query's kind.
  Drummer drummer;
  drummer.feint_every = 3;
  TemplateOptions o;
  o.k = 4;
  StrokeTemplates templates(o);
  templates.AddHand(0, 0, drummer.Samples(0.0, 100.0), kHeadAt, 0.0, drummer.Hits(101), {});
  StrokeFeatures stream(o);
  std::vector<double> f;
  int hits = 0, feints = 0;
  for (const auto& [t, z] : drummer.Samples(0.0133, 30.0)) {
    stream.Add(t, z);
    const double to_contact = drummer.T * std::ceil(t / drummer.T) - t;
    if (to_contact < 0.03 || to_contact > 0.08 || !stream.Features(0.1, 0, 0, &f)) continue;
    const TemplateForecast r = templates.Forecast(f, -1, 0.15);
    ASSERT_TRUE(r.valid);
    if (drummer.Feint(t)) {
      EXPECT_EQ(r.p, 0.0) << "a feint at " << t;
      ++feints;
    } else {
      EXPECT_EQ(r.p, 1.0) << "a hit at " << t;
      ++hits;
    }
  }
  EXPECT_GT(feints, 10);
  EXPECT_GT(hits, 2 * feints - 10);
}

TEST(StrokeTemplates, TheRhythmFeaturesTellAHitFromASilentStrokeOfTheSameShape) {
  // Every other stroke (even n) is silent and of the same shape as a hit (d = 0): the shape
  // cannot tell them apart. The rhythm features can: 30-80 ms before a contact the hand's last
  // hit lies 0.92-0.97 s back before a hit and 0.42-0.47 s before a silent stroke (T = 0.5 s,
  // hits 2 T apart), 0.5 m apart at 1 m/s, while two strokes' shapes at the same phase differ
  // by the interpolation's error, a few mm a point; the kit's grid and the hand's own next beat
  // differ by T as well. So the 4 nearest templates are all of the query's kind.
  Drummer drummer;
  drummer.feint_every = 2;
  drummer.d = 0;
  TemplateOptions o;
  o.k = 4;
  o.rhythm_weight = 1.0;
  const auto known = [&](double until) {
    std::vector<KnownHitTimes> kit;
    for (double h : drummer.Hits(until)) kit.push_back({h, 0, h});
    return kit;
  };
  StrokeTemplates templates(o);
  templates.AddHand(0, 0, drummer.Samples(0.0, 100.0), kHeadAt, 0.0, drummer.Hits(101), known(101));
  const std::vector<KnownHitTimes> kit = known(31);
  StrokeFeatures stream(o);
  std::vector<double> f;
  int hits = 0, silent = 0;
  for (const auto& [t, z] : drummer.Samples(0.0133, 30.0)) {
    stream.Add(t, z);
    const double to_contact = drummer.T * std::ceil(t / drummer.T) - t;
    if (t < 2.0 || to_contact < 0.03 || to_contact > 0.08 ||
        !stream.Features(0.1, RhythmFeaturesAt(kit, 0, t, t), &f))
      continue;
    const TemplateForecast r = templates.Forecast(f, -1, 0.15);
    ASSERT_TRUE(r.valid);
    if (drummer.Feint(t)) {
      EXPECT_EQ(r.p, 0.0) << "a silent stroke at " << t;
      ++silent;
    } else {
      EXPECT_EQ(r.p, 1.0) << "a hit at " << t;
      ++hits;
    }
  }
  EXPECT_GT(hits, 20);
  EXPECT_GT(silent, 20);
}

TEST(StrokeTemplates, BadInputIsRefusedWithTheFix) {
  StrokeTemplates templates;
  DSIM_EXPECT_THROWS_MESSAGE(templates.AddHand(0, 0, {}, kHeadAt, std::nan(""), {}, {}),
                             std::invalid_argument, "must be finite");
  DSIM_EXPECT_THROWS_MESSAGE(templates.AddHand(0, 0, {}, kHeadAt, 0.0, {2.0, 1.0}, {}),
                             std::invalid_argument, "sort them");
  DSIM_EXPECT_THROWS_MESSAGE(templates.Neighbours({0.0, 1.0}, -1), std::invalid_argument,
                             "the templates' is 10");
}

TEST(ScheduleContactSounds, TheTemplatesSoundEveryHitOfAnotherTakeOnTimeAndNoFeint) {
  // Templates from one take of a drummer with feints; the schedule on another take sampled
  // otherwise, a lead of 1/15 s: every hit sounds once within the templates' tolerance above
  // (the decision comes at most a lead and the longest recent sample interval ahead, so that
  // the features reach back 0.2 s before the contact at most), and no feint sounds.
  Drummer drummer;
  drummer.feint_every = 3;
  TemplateOptions to;
  to.k = 4;
  StrokeTemplates templates(to);
  templates.AddHand(0, 0, drummer.Samples(0.0, 100.0), kHeadAt, 0.0, drummer.Hits(101), {});
  const Trace hand = HandOf(drummer, 0.0057, 20.0);
  ContactScheduleOptions o;
  o.templates = &templates;
  o.template_min_p = 0.5;
  const auto lag = [](double) { return 0.0; };
  const std::vector<ScheduledSound> sounds =
      ScheduleContactSounds(hand, kHeadAt, lag, {}, 0, ContactMethod::kTemplate, o);
  const std::vector<double> hits = drummer.Hits(hand.samples.back().t + o.lead_s);
  const double zpp = drummer.A * std::pow(kPi / drummer.T, 2);
  const double v_min = drummer.A * kPi / drummer.T * std::cos(kPi * 0.2 / drummer.T);
  const double tol = 3 * (zpp * 0.037 * 0.037 / 8) / v_min + 0.0005;
  size_t matched = 0;
  for (const ScheduledSound& s : sounds) {
    double d = 1e9;
    for (double h : hits) d = std::min(d, std::abs(s.t - h));
    EXPECT_LT(d, tol) << "a sound at " << s.t;
    matched += d < tol;
  }
  EXPECT_EQ(matched, hits.size());
  EXPECT_EQ(sounds.size(), hits.size());
}

TEST(ScheduleContactSounds, TheTemplatesTimedByTheBankSoundOnTheKitsHitsWhereTheShapeIsEarly) {
  // The kit's hits come 12 ms after the hand's contacts the templates learned (a lag the shape
  // cannot know), each known at its time. The templates alone sound 12 ms early, to within
  // their tolerance (the test above). Timed by the bank, with a gate wider than 12 ms plus that
  // tolerance and narrower than half the period: from the third hit on (the kit's grid needs
  // one interval: its tatum, to floating-point precision) every hit sounds at its own time
  // exactly, once, and no feint sounds (the templates' share is 0 there, as above); before it
  // no candidate speaks and, with no share that sounds alone, nothing sounds.
  Drummer drummer;
  drummer.feint_every = 3;
  TemplateOptions to;
  to.k = 4;
  StrokeTemplates templates(to);
  templates.AddHand(0, 0, drummer.Samples(0.0, 100.0), kHeadAt, 0.0, drummer.Hits(101), {});
  const Trace hand = HandOf(drummer, 0.0057, 20.0);
  constexpr double kLate = 0.012;
  ContactScheduleOptions o;
  std::vector<KitHit> kit;
  std::vector<double> hits;
  for (double h : drummer.Hits(hand.samples.back().t + o.lead_s)) {
    kit.push_back({h + kLate, 0, h + kLate});
    hits.push_back(h + kLate);
  }
  const double zpp = drummer.A * std::pow(kPi / drummer.T, 2);
  const double v_min = drummer.A * kPi / drummer.T * std::cos(kPi * 0.2 / drummer.T);
  const double tol = 3 * (zpp * 0.037 * 0.037 / 8) / v_min + 0.0005;
  o.templates = &templates;
  o.template_min_p = o.template_rhythm_min_p = 0.5;
  o.template_rhythm_gate_s = kLate + tol + 0.002;
  ASSERT_LT(o.template_rhythm_gate_s, drummer.T / 2);
  const auto lag = [](double) { return 0.0; };
  const auto nearest = [&](double t) {
    double d = 1e9;
    for (double h : hits)
      if (std::abs(t - h) < std::abs(d)) d = t - h;
    return d;
  };
  const std::vector<ScheduledSound> alone =
      ScheduleContactSounds(hand, kHeadAt, lag, kit, 0, ContactMethod::kTemplate, o);
  ASSERT_EQ(alone.size(), hits.size());
  for (const ScheduledSound& s : alone) EXPECT_NEAR(nearest(s.t), -kLate, tol) << s.t;
  const std::vector<ScheduledSound> fused =
      ScheduleContactSounds(hand, kHeadAt, lag, kit, 0, ContactMethod::kTemplateRhythm, o);
  ASSERT_EQ(fused.size(), hits.size() - 2);
  for (size_t k = 0; k < fused.size(); ++k) EXPECT_NEAR(fused[k].t, hits[k + 2], 1e-9);
  // Where the share alone may sound, the two hits before the grid sound at the templates' time.
  o.template_alone_p = 0.5;
  const std::vector<ScheduledSound> warm =
      ScheduleContactSounds(hand, kHeadAt, lag, kit, 0, ContactMethod::kTemplateRhythm, o);
  ASSERT_EQ(warm.size(), hits.size());
  for (size_t k = 0; k < 2; ++k) EXPECT_NEAR(warm[k].t - hits[k], -kLate, tol);
  for (size_t k = 2; k < warm.size(); ++k) EXPECT_NEAR(warm[k].t, hits[k], 1e-9);
}

TEST(ScheduleContactSounds, TheTemplatesTimedByTheBankSoundNothingWithoutTheKitOrTemplates) {
  Drummer drummer;
  StrokeTemplates templates;
  templates.AddHand(0, 0, drummer.Samples(0.0, 20.0), kHeadAt, 0.0, drummer.Hits(21), {});
  const Trace hand = HandOf(drummer, 0.0057, 10.0);
  const auto lag = [](double) { return 0.0; };
  ContactScheduleOptions o;
  EXPECT_TRUE(ScheduleContactSounds(hand, kHeadAt, lag, {}, 0, ContactMethod::kTemplateRhythm, o)
                  .empty());  // no templates
  o.templates = &templates;
  EXPECT_TRUE(ScheduleContactSounds(hand, kHeadAt, lag, {}, 0, ContactMethod::kTemplateRhythm, o)
                  .empty());  // no hit of the kit known: no candidate
  o.template_rhythm_gate_s = -0.01;
  DSIM_EXPECT_THROWS_MESSAGE(
      ScheduleContactSounds(hand, kHeadAt, lag, {}, 0, ContactMethod::kTemplateRhythm, o),
      std::invalid_argument, "the gate must be finite and >= 0");
  o.template_rhythm_gate_s = 0.02;
  o.template_retime_s = std::numeric_limits<double>::quiet_NaN();
  DSIM_EXPECT_THROWS_MESSAGE(
      ScheduleContactSounds(hand, kHeadAt, lag, {}, 0, ContactMethod::kTemplateRhythm, o),
      std::invalid_argument, "template_retime_s nan");
}

}  // namespace
}  // namespace dsim::predictor

namespace dsim::predictor {
namespace {

TEST(ScheduleContactSounds, TheTemplatesTimedByTheBankCancelAStrokeThatStopsAfterTheDecision) {
  // Every third stroke stops 55 ms before its contact and holds its height for 110 ms (then goes
  // on as before): until then it is a hit's stroke, so a lead ahead the templates' share is 2/3
  // (of 3 strokes of that shape, 2 hit; the templates come from takes sampled from 5 phases, so
  // that both kinds are sampled alike and 30 neighbours hold them in that proportion to within
  // a few) and the hand's last interval (own_interval_1) puts a beat there. After it stops, its
  // shape (no fall over the latest grid steps, where a hit's falls 15-20 mm a step) is only a
  // stopped stroke's: share 0, and at least one sample comes between the stop (plus a grid step)
  // and the release 5 ms before the beat (that window is 40 ms, the samples at most 37 ms apart). A
  // hit's share stays near 2/3 or above. With template_cancel_p = 0.3 every such sound is cancelled
  // and every hit from the third on still sounds at its time exactly.
  const Drummer base;
  constexpr double kStop = 0.055;
  const auto z = [&](double t) {
    const long n = std::lround(t / base.T);
    const double c = n * base.T;
    const bool stops = n % 3 == 0;
    if (stops && std::abs(t - c) < kStop) return base.Z(c - kStop);
    return base.Z(t);
  };
  const auto samples = [&](double phase, double until) {
    std::vector<std::pair<double, double>> s;
    for (const auto& [t, zz] : base.Samples(phase, until)) s.emplace_back(t, z(t));
    return s;
  };
  Drummer beats = base;
  beats.feint_every = 3;  // the contacts that are hits
  TemplateOptions to;
  to.k = 30;
  StrokeTemplates templates(to);
  // Takes sampled from several phases, so that the strokes of either kind are sampled alike.
  for (int take = 0; take < 5; ++take)
    templates.AddHand(take, 0, samples(0.0031 * take, 60.0), kHeadAt, 0.0, beats.Hits(61), {});
  const Trace hand = HandOf(samples(0.0057, 20.0));
  ContactScheduleOptions o;
  std::vector<KitHit> kit;
  const std::vector<double> hits = beats.Hits(hand.samples.back().t + o.lead_s);
  for (double h : hits) kit.push_back({h, 0, h});
  o.templates = &templates;
  o.template_rhythm_min_p = 0.5;
  o.template_rhythm_gate_s = 0.03;
  const auto lag = [](double) { return 0.0; };
  const auto at_hit = [&](double t) {
    for (double h : hits)
      if (std::abs(t - h) < 1e-9) return true;
    return false;
  };
  const auto count = [&](const std::vector<ScheduledSound>& sounds, int* on_hit, int* other) {
    *on_hit = *other = 0;
    for (const ScheduledSound& s : sounds)
      if (!s.cancelled) (at_hit(s.t) ? *on_hit : *other) += 1;
  };
  int on_hit = 0, other = 0;
  count(ScheduleContactSounds(hand, kHeadAt, lag, kit, 0, ContactMethod::kTemplateRhythm, o),
        &on_hit, &other);
  EXPECT_GT(other, 5);  // the stopped strokes sound without the cancellation
  o.template_cancel_p = 0.3;
  const std::vector<ScheduledSound> cancelled =
      ScheduleContactSounds(hand, kHeadAt, lag, kit, 0, ContactMethod::kTemplateRhythm, o);
  count(cancelled, &on_hit, &other);
  EXPECT_EQ(other, 0);
  EXPECT_EQ(on_hit, static_cast<int>(hits.size()) - 2);
}

}  // namespace
}  // namespace dsim::predictor

namespace dsim::predictor {
namespace {

TEST(ScheduleContactSounds, TheTemplatesTimedByTheBankReDecideASoundThatTheStrokeShowsLate) {
  // Every third stroke holds its height for kHold from kHoldAt before its contact and then goes
  // on (its contact kHold late, the rise after it faster so that the next stroke is on time).
  // Until the hold, both kinds have one shape: a lead and a sample interval ahead (the decision;
  // the samples come at most 37 ms apart, so it falls 67-104 ms before the contact, before the
  // hold) 2/3 of the neighbours hit at the early time, so a late stroke's sound is decided
  // kHold early. Once the hold shows, its neighbours are late strokes only; a sample comes
  // between the late hit less a lead and the sample interval and the late hit less a lead (a
  // window of the longest interval), and there the sound can still be moved to the late hit.
  // No kit hits: no candidate, so the share alone sounds (at the neighbours' median).
  const Drummer base;
  constexpr double kHoldAt = 0.06, kHold = 0.06;
  const auto late = [&](double t) { return std::lround(t / base.T) % 3 == 0; };
  const auto z = [&](double t) {
    const long n = std::lround(t / base.T);
    const double c = n * base.T;
    if (n % 3 != 0 || t < c - kHoldAt) return base.Z(t);
    if (t < c - kHoldAt + kHold) return base.Z(c - kHoldAt);
    if (t < c + kHold) return base.Z(t - kHold);
    // The rise, from the late contact to the top at c + T / 2, on a faster clock.
    const double top = c + base.T / 2;
    return base.Z(c + (t - c - kHold) * (top - c) / (top - c - kHold));
  };
  const auto samples = [&](double phase, double until) {
    std::vector<std::pair<double, double>> s;
    for (const auto& [t, zz] : base.Samples(phase, until)) s.emplace_back(t, z(t));
    return s;
  };
  const auto hits_until = [&](double until) {
    std::vector<double> h;
    for (int n = 1; n * base.T <= until; ++n) h.push_back(n * base.T + (n % 3 == 0 ? kHold : 0));
    return h;
  };
  TemplateOptions to;
  to.k = 30;
  StrokeTemplates templates(to);
  for (int take = 0; take < 5; ++take)
    templates.AddHand(take, 0, samples(0.0031 * take, 60.0), kHeadAt, 0.0, hits_until(61), {});
  const Trace hand = HandOf(samples(0.0057, 20.0));
  ContactScheduleOptions o;
  o.templates = &templates;
  o.template_rhythm_min_p = o.template_alone_p = 0.5;
  const auto lag = [](double) { return 0.0; };
  const std::vector<double> hits = hits_until(hand.samples.back().t - 0.3);
  constexpr double kTol = 0.008;
  // Of the late and the other hits, how many have a sound within kTol; and the sounds near none.
  const auto count = [&](const std::vector<ScheduledSound>& sounds, int* late_on, int* other_on,
                         int* astray) {
    *late_on = *other_on = *astray = 0;
    for (double h : hits) {
      bool on = false;
      for (const ScheduledSound& s : sounds) on |= !s.cancelled && std::abs(s.t - h) <= kTol;
      if (on) (late(h - kHold / 2) ? *late_on : *other_on) += 1;
    }
    for (const ScheduledSound& s : sounds) {
      bool near = false;
      for (double h : hits) near |= std::abs(s.t - h) <= kTol;
      *astray += !s.cancelled && !near && s.t < hand.samples.back().t - 0.3;
    }
  };
  int late_hits = 0;
  for (double h : hits) late_hits += late(h - kHold / 2);
  const int other_hits = static_cast<int>(hits.size()) - late_hits;
  ASSERT_GT(late_hits, 10);
  int late_on = 0, other_on = 0, astray = 0;
  const std::vector<ScheduledSound> fixed =
      ScheduleContactSounds(hand, kHeadAt, lag, {}, 0, ContactMethod::kTemplateRhythm, o);
  count(fixed, &late_on, &other_on, &astray);
  EXPECT_EQ(late_on, 0);  // decided at the early time, and kept there
  EXPECT_EQ(other_on, other_hits);
  EXPECT_GE(astray, late_hits - 1);
  o.template_retime_s = 0.005;
  const std::vector<ScheduledSound> redecided =
      ScheduleContactSounds(hand, kHeadAt, lag, {}, 0, ContactMethod::kTemplateRhythm, o);
  count(redecided, &late_on, &other_on, &astray);
  EXPECT_EQ(late_on, late_hits);
  EXPECT_EQ(other_on, other_hits);
  EXPECT_EQ(astray, 0);
  int retimed = 0;
  for (const ScheduledSound& s : redecided) {
    retimed += s.retimed;
    // A sound is decided at least a lead before its time, a re-decided one too.
    if (!s.cancelled) {
      EXPECT_GE(s.t - s.decided_t, o.lead_s - 1e-9);
    }
  }
  EXPECT_GE(retimed, late_hits);
}

}  // namespace
}  // namespace dsim::predictor
