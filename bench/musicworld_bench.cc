// MusicWorld on real drumming (not a test): every take of a directory of hand traces with the
// kit's MIDI hits (NAME_left.csv, NAME_right.csv, NAME_hits.csv; docs/file_formats.md "Drum
// hits"), sounds scheduled a lead ahead by each method of predictor/hit_eval.h (the pose
// schedules and the time-to-contact ones), scored against the kit's hits on its own clock, every
// method knowing of the scored take only its past (predictor/real_hits.h, "causal calibration").
//
// The takes are split in two by name order (every other take): the training takes (--fit
// even|odd, or both splits in turn) choose every parameter, and the test takes are scored with
// them; both halves' figures are printed. Chosen on the training takes:
// - the lag prior (the median lag over their hits, used before a take's own warm-up);
// - the pose methods' head quantile, by the Kalman filter's hits on time (as before);
// - the time-to-contact methods' fit (degree and window), head quantile, confidence
//   (max_sigma_s), fusion gate and cancellation threshold, one after the other, each by its
//   method's hits on time less its false hits;
// - whether the cancellation is kept: only where it removes more false hits than it loses hits;
// - the rhythm bank's prior (each candidate's record on them), the score from which it speaks,
//   and for the time to contact timed by it the veto, the gate and its score bound, each by its
//   method's hits on time less its false hits (every value tried is printed under `sweeps`);
// - the stroke templates (predictor/stroke_templates.h): the training takes' strokes are the
//   templates, and their agreement bound, then their shape (history and head weight), then the
//   rhythm features' weight, then the bound again are chosen by the same merit, a training take
//   scored by the other training takes' templates only (its own left out); beside it the bound
//   with the most hits on time;
// - the templates timed by the rhythm bank (contact_template_rhythm): the candidates' score
//   bound, the gate, the templates' share, the share that sounds without a candidate, the
//   share again, the share below which a pending sound is cancelled and how much nearer a
//   later sample's decision must be for a pending sound to be re-decided: by the merit, by hits
//   on time alone (contact_template_rhythm_most_on_time), by hits on time less the false
//   hits beyond 50 % (contact_template_rhythm_false_50), by hits on time under a hard bound of
//   15 % false hits (contact_template_rhythm_false_bound_15); and by hits on time alone with the
//   templates of the shape alone, without rhythm features
//   (contact_template_shape_only_most_on_time, contact_template_rhythm_shape_only_most_on_time).
// The ceiling (the hands' own lowest points in hindsight, with each take's own lag) looks
// ahead and says so. Prints one JSON object; exits non-zero only when it cannot run.
//
// Usage: musicworld_bench --data DIR [--units-per-m U] [--lead L] [--fit even|odd|both]
//        [--noise FILE] [--takes-json]
#include <CLI/CLI.hpp>
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <functional>
#include <iostream>
#include <limits>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <string>
#include <vector>

#include "common/stats.h"
#include "predictor/hit_eval_json.h"
#include "predictor/lookahead.h"
#include "predictor/noise_model.h"
#include "predictor/real_hits.h"
#include "predictor/rhythm_bank.h"

namespace pr = dsim::predictor;
namespace musicworld = dsim::musicworld;

namespace {

struct Take {
  int id = 0;  // its index in name order
  std::string name;
  pr::Trace hands[2];
  std::vector<pr::MidiHit> hits;
};

std::vector<Take> LoadTakes(const std::string& dir, double units_per_m) {
  std::set<std::string> names;
  for (const auto& e : std::filesystem::directory_iterator(dir)) {
    const std::string f = e.path().filename().string();
    const std::string suffix = "_hits.csv";
    if (f.size() > suffix.size() && f.compare(f.size() - suffix.size(), suffix.size(), suffix) == 0)
      names.insert(f.substr(0, f.size() - suffix.size()));
  }
  std::vector<Take> takes;
  for (const std::string& n : names) {
    Take t;
    t.id = static_cast<int>(takes.size());
    t.name = n;
    const std::string base = (std::filesystem::path(dir) / n).string();
    t.hands[0] = pr::LoadTraceCsv(base + "_left.csv");
    t.hands[1] = pr::LoadTraceCsv(base + "_right.csv");
    for (auto& h : t.hands) pr::ScalePositions(&h, units_per_m);
    t.hits = pr::LoadHitsCsv(base + "_hits.csv");
    takes.push_back(std::move(t));
  }
  return takes;
}

// The median of the lag pairs of the takes (the lag prior), from their hindsight bottoms.
double LagPrior(const std::vector<const Take*>& takes, const pr::StrokeOptions& so) {
  std::vector<double> all;
  for (const Take* t : takes) {
    const std::vector<pr::StrokeBottom> b[2] = {pr::StrokeBottoms(t->hands[0], so),
                                                pr::StrokeBottoms(t->hands[1], so)};
    const pr::HandHits h = pr::AssignHits(t->hits, b);
    for (int k = 0; k < 2; ++k)
      all.insert(all.end(), h.lag_pairs_s[k].begin(), h.lag_pairs_s[k].end());
  }
  if (all.empty()) return pr::StrokeOptions::kNominalLag;
  std::sort(all.begin(), all.end());
  return all[all.size() / 2];
}

// A take's hand hits as the rhythm bank learns them: each with its limb and when it is known.
std::vector<pr::KnownHit> KnownHitsOf(const Take& t, const pr::StrokeOptions& so) {
  const std::vector<pr::StrokeBottom> b[2] = {pr::StrokeBottoms(t.hands[0], so),
                                              pr::StrokeBottoms(t.hands[1], so)};
  const pr::HandHits h = pr::AssignHits(t.hits, b);
  std::vector<pr::KnownHit> out;
  for (int k = 0; k < 2; ++k)
    for (size_t i = 0; i < h.midi_t[k].size(); ++i)
      out.push_back({h.midi_t[k][i], k, h.known_t[k][i]});
  return out;
}

struct Totals {
  std::map<std::string, pr::HitScore> methods;
  std::vector<pr::TakeScore> per_take;
};

Totals Evaluate(const std::vector<const Take*>& takes, const pr::PredictorConfig& config,
                const pr::TakeEvalOptions& o, bool keep_takes) {
  Totals t;
  for (const Take* take : takes) {
    pr::TakeEvalOptions ot = o;
    ot.contact.exclude_take = take->id;  // a training take is scored by the others' templates
    pr::TakeScore s = pr::EvaluateTake(take->hands, take->hits, config, ot);
    t.methods["ceiling"] = pr::MergeScores(t.methods["ceiling"], s.ceiling);
    for (const auto& [m, score] : s.methods)
      t.methods[pr::HitMethodName(m)] = pr::MergeScores(t.methods[pr::HitMethodName(m)], score);
    for (const auto& [m, score] : s.contact_methods)
      t.methods[pr::ContactMethodName(m)] =
          pr::MergeScores(t.methods[pr::ContactMethodName(m)], score);
    if (keep_takes) t.per_take.push_back(std::move(s));
  }
  return t;
}

// What the training takes choose the time-to-contact parameters by: hits on time, less the false
// hits beyond 15 % of the hits (the target's bound on false hits, as a penalty).
double Merit(const pr::HitScore& s) {
  return s.hits_on_time - std::max(0.0, s.false_hits - 0.15 * s.hits_true);
}

nlohmann::json ScoreJson(const pr::HitScore& s) {
  const double n = std::max(1, s.hits_true);
  return {{"hits_true", s.hits_true},
          {"on_time", s.hits_on_time},
          {"on_time_fraction", s.hits_on_time / n},
          {"missed", s.missed},
          {"missed_fraction", s.missed / n},
          {"false_hits", s.false_hits},
          {"false_fraction", s.false_hits / n},
          {"false_by_where",
           {{"second_sound_of_a_sounded_hit", s.false_second},
            {"near_a_missed_hit", s.false_mistimed},
            {"near_no_hit", s.false_phantom}}},
          {"cancelled", s.cancelled},
          {"retimed", s.retimed},
          {"cancelled_by_reason", CancellationsJson(s)},
          {"timing_error_ms_mean", s.timing_error_ms_mean},
          {"timing_error_ms_median", s.errors_ms.empty() ? 0.0 : dsim::Percentile(s.errors_ms, 50)},
          {"timing_error_ms_p95", s.timing_error_ms_p95}};
}

pr::LookaheadScore Lookahead(const std::vector<const Take*>& takes, const pr::TakeEvalOptions& o,
                             const pr::LookaheadOptions& lo) {
  pr::LookaheadScore all;
  for (const Take* t : takes)
    all = pr::MergeLookahead(all, pr::LookaheadTake(t->hands, t->hits, o, lo));
  return all;
}

// The ceilings that look ahead (predictor/lookahead.h), as shares of the hands' hits.
nlohmann::json LookaheadJson(const pr::LookaheadScore& s, double on_time_s) {
  const double n = std::max(1, s.hits);
  const auto share = [n](int k) { return k / n; };
  const auto ms = [](const std::vector<double>& v, double p) {
    return 1e3 * dsim::Percentile(v, p);
  };
  nlohmann::json members = nlohmann::json::array();
  const auto family = pr::ExtrapolationFamily(pr::LookaheadOptions().max_window);
  for (size_t m = 0; m < family.size() && m < s.member_true.size(); ++m)
    members.push_back({{"degree", family[m].degree},
                       {"window", family[m].window},
                       {"true_head_take_lag", share(s.member_true[m])},
                       {"causal_head_take_lag", share(s.member_causal_head[m])},
                       {"causal_head_causal_lag", share(s.member_causal[m])}});
  std::vector<double> dev_abs;
  int dev_in = 0;
  for (double d : s.lag_deviation_s) {
    dev_abs.push_back(std::abs(d));
    dev_in += std::abs(d) <= on_time_s;
  }
  int long_frames = 0;
  for (double d : s.frame_intervals_s) long_frames += d > on_time_s;
  return {
      {"looks_ahead", true},
      {"hits", s.hits},
      {"with_stroke_bottom", share(s.with_bottom)},
      {"decision_sample_fresh", share(s.fresh_sample)},
      {"falling_at_deadline", share(s.falling)},
      {"kinematic_oracle",
       {{"latest_sample", share(s.oracle)},
        {"any_sample_in_search", share(s.oracle_any_sample)},
        {"own_lag", share(s.oracle_own_lag)},
        {"no_tracker_latency", share(s.oracle_no_latency)},
        {"causal_head", share(s.oracle_causal_head)},
        {"causal_head_and_lag", share(s.oracle_causal_head_lag)},
        {"member_chosen_causally_not_looking_ahead", share(s.causal_choice)}}},
      {"members", members},
      {"rhythm_oracle", share(s.rhythm_oracle)},
      {"kinematic_or_rhythm_oracle", share(s.kinematic_or_rhythm)},
      {"frame_interval_ms",
       {{"p5", ms(s.frame_intervals_s, 5)},
        {"p50", ms(s.frame_intervals_s, 50)},
        {"p95", ms(s.frame_intervals_s, 95)},
        {"p99", ms(s.frame_intervals_s, 99)},
        {"max", ms(s.frame_intervals_s, 100)},
        {"share_over_on_time",
         long_frames / std::max(1.0, static_cast<double>(s.frame_intervals_s.size()))}}},
      {"take_lag_ms",
       {{"takes", s.take_lags_s.size()},
        {"p10", ms(s.take_lags_s, 10)},
        {"p50", ms(s.take_lags_s, 50)},
        {"p90", ms(s.take_lags_s, 90)}}},
      {"lag_deviation_from_take_ms",
       {{"pairs", dev_abs.size()},
        {"abs_p50", ms(dev_abs, 50)},
        {"abs_p90", ms(dev_abs, 90)},
        {"share_within_on_time", dev_in / std::max(1.0, static_cast<double>(dev_abs.size()))}}}};
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"MusicWorld on real drumming: sounds a lead ahead against the kit's MIDI hits"};
  std::string data, noise_file, fit = "both";
  double units_per_m = 1.0, lead = 1.0 / 15;
  bool takes_json = false;
  app.add_option("--data", data, "directory of NAME_left.csv, NAME_right.csv, NAME_hits.csv")
      ->required()
      ->check(CLI::ExistingDirectory);
  app.add_option("--units-per-m", units_per_m, "trace units per metre")->check(CLI::PositiveNumber);
  app.add_option("--lead", lead, "sound pipeline lead (s)")->check(CLI::Range(0.001, 1.0));
  app.add_option("--fit", fit, "the training takes (every other in name order), or both splits")
      ->check(CLI::IsMember({"even", "odd", "both"}));
  app.add_option("--noise", noise_file, "noise model (default: the shipped one)")
      ->check(CLI::ExistingFile);
  app.add_flag("--takes-json", takes_json, "add every test take's figures");
  CLI11_PARSE(app, argc, argv);
  try {
    const std::vector<Take> takes = LoadTakes(data, units_per_m);
    if (takes.size() < 2) {
      std::cerr << "musicworld_bench: " << data << " holds " << takes.size()
                << " takes; fitting and scoring need at least 2" << std::endl;
      return 1;
    }
    pr::PredictorConfig config;
    config.noise = noise_file.empty() ? pr::DefaultNoiseModel() : pr::LoadNoiseModel(noise_file);
    nlohmann::json out = {{"data", data},
                          {"units_per_m", units_per_m},
                          {"lead_s", lead},
                          {"on_time_s", pr::TakeEvalOptions().hit.on_time_s},
                          {"splits", nlohmann::json::object()}};
    std::vector<size_t> parities;
    if (fit != "odd") parities.push_back(0);
    if (fit != "even") parities.push_back(1);
    for (size_t parity : parities) {
      std::vector<const Take*> train, test;
      for (size_t i = 0; i < takes.size(); ++i)
        (i % 2 == parity ? train : test).push_back(&takes[i]);
      pr::TakeEvalOptions o;
      o.hit.lead_s = lead;
      o.lag_prior_s = LagPrior(train, o.stroke);
      // The pose methods' head quantile.
      nlohmann::json chosen = {{"lag_prior_ms", 1e3 * o.lag_prior_s}};
      {
        pr::TakeEvalOptions oq = o;
        oq.contact_methods = false;
        int best = -1;
        for (double q : {0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9}) {
          oq.head_quantile = q;
          const int on_time = Evaluate(train, config, oq, false).methods.at("kalman").hits_on_time;
          if (on_time > best) {
            best = on_time;
            o.head_quantile = q;
          }
        }
        chosen["pose_head_quantile"] = o.head_quantile;
      }
      // The time-to-contact methods, one parameter after the other, on the training takes.
      pr::TakeEvalOptions oc = o;
      oc.hit_methods = false;
      nlohmann::json rhythm_records_train, rhythm_records_test;
      // The value of `values` by which `method` scores best on the training takes, set in oc; the
      // sweep printed under `sweep_name`.
      // choose_in: the same for the options *into, by `merit`.
      const auto choose_in = [&](pr::TakeEvalOptions* into,
                                 const std::function<double(const pr::HitScore&)>& merit,
                                 const std::string& sweep_name, const std::string& method,
                                 const std::vector<double>& values,
                                 const std::function<void(pr::TakeEvalOptions*, double)>& set) {
        double best_v = values.front();
        double best = -std::numeric_limits<double>::infinity();
        nlohmann::json& sweep = chosen["sweeps"][sweep_name];
        for (double v : values) {
          pr::TakeEvalOptions trial = *into;
          set(&trial, v);
          // Only the method chosen for is run (each method schedules on its own).
          for (pr::ContactMethod cm : pr::AllContactMethods())
            if (pr::ContactMethodName(cm) == method) trial.contact_only = {cm};
          const pr::HitScore sc = Evaluate(train, config, trial, false).methods.at(method);
          const double m = merit(sc);
          sweep.push_back({{"value", v},
                           {"on_time", sc.hits_on_time},
                           {"false", sc.false_hits},
                           {"missed", sc.missed}});
          if (m > best) {
            best = m;
            best_v = v;
          }
        }
        set(into, best_v);
        return best_v;
      };
      const auto choose_as = [&](const char* sweep_name, const char* method,
                                 const std::vector<double>& values,
                                 const std::function<void(pr::TakeEvalOptions*, double)>& set) {
        return choose_in(&oc, Merit, sweep_name, method, values, set);
      };
      const auto choose = [&](const char* method, const std::vector<double>& values,
                              const std::function<void(pr::TakeEvalOptions*, double)>& set) {
        return choose_as(method, method, values, set);
      };
      // Fits: (degree, window) coded as degree * 10 + window.
      const double fit_code =
          choose("contact", {14, 15, 24, 25, 26, 35, 36}, [](auto* t, double v) {
            t->contact.fit.degree = static_cast<int>(v) / 10;
            t->contact.fit.window = static_cast<int>(v) % 10;
          });
      const double q = choose("contact", {0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9},
                              [](auto* t, double v) { t->head_quantile = v; });
      const double max_sigma = choose("contact", {0.005, 0.01, 0.02, 0.04, 0.08, 1.0},
                                      [](auto* t, double v) { t->contact.max_sigma_s = v; });
      const double gate = choose("contact_rhythm", {1, 2, 3, 5, 1e3},
                                 [](auto* t, double v) { t->contact.fuse_gate_sigmas = v; });
      const double cancel = choose("contact_rhythm_cancel", {1, 2, 3, 5, 8, 13},
                                   [](auto* t, double v) { t->contact.cancel_sigmas = v; });
      // The rhythm bank: each candidate's on-time share on the training takes is its prior; then
      // the score from which it speaks, and the gate within which it times a kinematic crossing.
      {
        pr::RhythmBankOptions bo = oc.contact.bank;
        bo.lead_s = lead;
        bo.on_time_s = o.hit.on_time_s;
        pr::RhythmRecords plain;
        for (const Take* t : train) pr::RecordRhythm(KnownHitsOf(*t, o.stroke), bo, &plain);
        bo.prior.assign(plain.records.size(), 0.0);
        nlohmann::json prior = nlohmann::json::object();
        for (size_t c = 0; c < plain.records.size(); ++c) {
          bo.prior[c] = (plain.on_time[c] - bo.false_weight * plain.false_alarms[c]) /
                        std::max(1.0, 1.0 * plain.records[c]);
          prior[pr::RhythmCandidateName(pr::RhythmCandidates()[c])] = bo.prior[c];
        }
        oc.contact.bank = bo;
        chosen["rhythm_bank_prior"] = prior;
        // Prediction a lead ahead, no schedule: the bank's causal choice, the best candidate
        // fixed on the training takes, and the best candidate per hit (looks ahead).
        const auto records = [&](const std::vector<const Take*>& set) {
          pr::RhythmRecords r;
          for (const Take* t : set) pr::RecordRhythm(KnownHitsOf(*t, o.stroke), bo, &r);
          size_t fixed = 0;  // the best fixed one on the training takes, by on time alone
          for (size_t c = 0; c < plain.on_time.size(); ++c)
            if (plain.on_time[c] > plain.on_time[fixed]) fixed = c;
          const double n = std::max(1, r.hits);
          return nlohmann::json{
              {"hits", r.hits},
              {"bank_choice_on_time", r.choice_on_time / n},
              {"best_fixed_candidate", pr::RhythmCandidateName(pr::RhythmCandidates()[fixed])},
              {"best_fixed_on_time", r.on_time[fixed] / n},
              {"any_candidate_on_time_looks_ahead", r.any_on_time / n}};
        };
        rhythm_records_train = records(train);
        rhythm_records_test = records(test);
      }
      const double bank_min = choose("rhythm_bank", {-1, 0, 0.1, 0.2, 0.3, 0.4, 0.5, 0.6},
                                     [](auto* t, double v) { t->contact.bank_min_score = v; });
      const double veto =
          choose("contact_bank", {0, 1}, [](auto* t, double v) { t->contact.bank_veto = v > 0; });
      const double bank_gate = choose("contact_bank", {0.01, 0.02, 0.03, 0.05, 0.08},
                                      [](auto* t, double v) { t->contact.bank_gate_s = v; });
      const double cb_min =
          choose("contact_bank", {-1, 0, 0.1, 0.2, 0.3, 0.4},
                 [](auto* t, double v) { t->contact.contact_bank_min_score = v; });
      // The stroke templates: every training take's hands, with the time-to-contact methods'
      // head quantile; a training take is scored by the other training takes' templates. The
      // training takes choose the neighbours' agreement bound, then the shape (how many steps
      // of history, the head's weight), then the bound again.
      pr::TemplateOptions tpo;
      pr::StrokeTemplates templates(tpo);
      const auto build = [&](const pr::TemplateOptions& to) {
        templates = pr::StrokeTemplates(to);
        for (const Take* t : train) pr::AddTakeTemplates(t->id, t->hands, t->hits, oc, &templates);
        oc.contact.templates = &templates;
      };
      build(tpo);
      const std::vector<double> min_ps = {0.4, 0.5, 0.6, 0.7, 0.8};
      const auto set_p = [](auto* t, double v) { t->contact.template_min_p = v; };
      choose("contact_template", min_ps, set_p);
      // Shapes: steps * 10 + the head's weight in tenths.
      choose_as("contact_template_shape", "contact_template", {62, 65, 92, 95, 122, 125},
                [&](pr::TakeEvalOptions*, double v) {
                  pr::TemplateOptions to = tpo;
                  to.steps = static_cast<int>(v) / 10;
                  to.head_weight = 0.1 * (static_cast<int>(v) % 10);
                  build(to);
                });
      // The templates of the shape alone (no rhythm features), kept to be scored beside.
      const pr::StrokeTemplates shape_only = templates;
      // The rhythm features' weight (m of shape per s since the hand's and the kit's last hits).
      choose_as("contact_template_rhythm_weight", "contact_template", {0, 0.1, 0.3, 1, 3},
                [&](pr::TakeEvalOptions*, double v) {
                  pr::TemplateOptions to = templates.options();
                  to.rhythm_weight = v;
                  build(to);
                });
      const double min_p = choose_as("contact_template_min_p", "contact_template", min_ps, set_p);
      chosen["template_steps"] = templates.options().steps;
      chosen["template_step_s"] = templates.options().step_s;
      chosen["template_head_weight"] = templates.options().head_weight;
      chosen["template_k"] = templates.options().k;
      chosen["template_rhythm_weight"] = templates.options().rhythm_weight;
      chosen["template_min_p"] = min_p;
      // Beside it, the bound with the most hits on time on the training takes, false hits
      // whatever they are (contact_template_most_on_time).
      double min_p_on_time = min_p;
      int most_on_time = -1;
      for (const auto& v : chosen["sweeps"]["contact_template_min_p"])
        if (v["on_time"].get<int>() > most_on_time) {
          most_on_time = v["on_time"].get<int>();
          min_p_on_time = v["value"].get<double>();
        }
      chosen["template_min_p_most_on_time"] = min_p_on_time;
      chosen["templates"] = templates.size();
      // The templates timed by the rhythm bank (contact_template_rhythm): the candidates' score
      // bound, the gate, the templates' share, the share that sounds without a candidate, and
      // the share again; once by the merit, once by hits on time alone
      // (contact_template_rhythm_most_on_time), each from the templates' bound with the most
      // hits on time.
      const auto on_time_alone = [](const pr::HitScore& s) { return 1.0 * s.hits_on_time; };
      pr::TakeEvalOptions tr_merit = oc, tr_on_time = oc;
      const auto choose_fused = [&](pr::TakeEvalOptions* into,
                                    const std::function<double(const pr::HitScore&)>& merit,
                                    const std::string& tag, double start_p) {
        into->contact.template_rhythm_min_p = start_p;
        const auto name = [&](const char* what) {
          return "contact_template_rhythm_" + std::string(what) + tag;
        };
        const char* m = "contact_template_rhythm";
        const std::vector<double> shares = {0.2, 0.3, 0.4, 0.5, 0.6, 0.7};
        const auto set_share = [](auto* t, double v) { t->contact.template_rhythm_min_p = v; };
        choose_in(into, merit, name("min_score"), m, {-1, 0, 0.1, 0.2, 0.3, 0.4},
                  [](auto* t, double v) { t->contact.template_rhythm_min_score = v; });
        choose_in(into, merit, name("gate"), m, {0.005, 0.01, 0.015, 0.02, 0.03, 0.05, 0.08},
                  [](auto* t, double v) { t->contact.template_rhythm_gate_s = v; });
        choose_in(into, merit, name("min_p"), m, shares, set_share);
        choose_in(into, merit, name("alone_p"), m, {0.4, 0.5, 0.6, 0.7, 0.8, 0.9, 2},
                  [](auto* t, double v) { t->contact.template_alone_p = v; });
        choose_in(into, merit, name("min_p_again"), m, shares, set_share);
        choose_in(into, merit, name("cancel_p"), m, {0, 0.05, 0.1, 0.2},
                  [](auto* t, double v) { t->contact.template_cancel_p = v; });
        choose_in(into, merit, name("retime_s"), m, {0, 0.002, 0.005, 0.01, 0.02},
                  [](auto* t, double v) { t->contact.template_retime_s = v; });
        chosen["template_rhythm" + tag] = {{"min_score", into->contact.template_rhythm_min_score},
                                           {"gate_s", into->contact.template_rhythm_gate_s},
                                           {"min_p", into->contact.template_rhythm_min_p},
                                           {"alone_p", into->contact.template_alone_p},
                                           {"cancel_p", into->contact.template_cancel_p},
                                           {"retime_s", into->contact.template_retime_s}};
      };
      choose_fused(&tr_merit, Merit, "", min_p_on_time);
      choose_fused(&tr_on_time, on_time_alone, "_most_on_time", min_p_on_time);
      // And by hits on time less the false hits beyond 50 % of the hits (a looser bound on them;
      // contact_template_rhythm_false_50).
      const auto merit_50 = [](const pr::HitScore& s) {
        return s.hits_on_time - std::max(0.0, s.false_hits - 0.5 * s.hits_true);
      };
      pr::TakeEvalOptions tr_50 = oc;
      choose_fused(&tr_50, merit_50, "_false_50", min_p_on_time);
      // And by hits on time under a hard bound of 15 % false hits (the target's): a choice with
      // more false hits is worth only less than any within the bound, the fewer the better
      // (contact_template_rhythm_false_bound_15).
      const auto merit_bound = [](const pr::HitScore& s) {
        const double over = s.false_hits - 0.15 * s.hits_true;
        return over <= 0 ? 1.0 * s.hits_on_time : -over;
      };
      pr::TakeEvalOptions tr_bound = oc;
      choose_fused(&tr_bound, merit_bound, "_false_bound_15", min_p_on_time);
      // The same by hits on time alone with the templates of the shape alone: their bound, then
      // the fused method on them (contact_template_shape_only_most_on_time,
      // contact_template_rhythm_shape_only_most_on_time).
      pr::TakeEvalOptions shape_on_time = oc;
      shape_on_time.contact.templates = &shape_only;
      choose_in(&shape_on_time, on_time_alone, "contact_template_shape_only_min_p",
                "contact_template", min_ps, set_p);
      chosen["template_shape_only_min_p_most_on_time"] = shape_on_time.contact.template_min_p;
      pr::TakeEvalOptions shape_fused = shape_on_time;
      choose_fused(&shape_fused, on_time_alone, "_shape_only_most_on_time",
                   shape_on_time.contact.template_min_p);
      oc.contact.template_rhythm_min_score = tr_merit.contact.template_rhythm_min_score;
      oc.contact.template_rhythm_gate_s = tr_merit.contact.template_rhythm_gate_s;
      oc.contact.template_rhythm_min_p = tr_merit.contact.template_rhythm_min_p;
      oc.contact.template_alone_p = tr_merit.contact.template_alone_p;
      oc.contact.template_cancel_p = tr_merit.contact.template_cancel_p;
      oc.contact.template_retime_s = tr_merit.contact.template_retime_s;
      chosen["bank_veto"] = veto > 0;
      chosen["contact_bank_min_score"] = cb_min;
      chosen["bank_min_score"] = bank_min;
      chosen["bank_gate_s"] = bank_gate;
      chosen["contact_degree"] = static_cast<int>(fit_code) / 10;
      chosen["contact_window"] = static_cast<int>(fit_code) % 10;
      chosen["contact_head_quantile"] = q;
      chosen["contact_max_sigma_s"] = max_sigma;
      chosen["fuse_gate_sigmas"] = gate;
      chosen["cancel_sigmas"] = cancel;
      o.contact = oc.contact;
      const auto run = [&](const std::vector<const Take*>& set, bool keep) {
        Totals pose = Evaluate(
            set, config,
            [&] {
              pr::TakeEvalOptions x = o;
              x.contact_methods = false;
              return x;
            }(),
            keep);
        const Totals contact = Evaluate(set, config, oc, false);
        for (const auto& [name, score] : contact.methods)
          if (name != "ceiling") pose.methods[name] = score;
        // One contact method's score under other options, run alone.
        const auto alone = [&](pr::TakeEvalOptions opts, bool fused_method) {
          opts.contact_only = {fused_method ? pr::ContactMethod::kTemplateRhythm
                                            : pr::ContactMethod::kTemplate};
          return Evaluate(set, config, opts, false)
              .methods.at(fused_method ? "contact_template_rhythm" : "contact_template");
        };
        pr::TakeEvalOptions most = oc;
        most.contact.template_min_p = min_p_on_time;
        pose.methods["contact_template_most_on_time"] = alone(most, false);
        pose.methods["contact_template_rhythm_most_on_time"] = alone(tr_on_time, true);
        // The same never re-deciding a pending sound (its margin is chosen last, so the other
        // choices are the same).
        pr::TakeEvalOptions fixed = tr_on_time;
        fixed.contact.template_retime_s = 0;
        pose.methods["contact_template_rhythm_most_on_time_not_redecided"] = alone(fixed, true);
        pose.methods["contact_template_rhythm_false_50"] = alone(tr_50, true);
        pose.methods["contact_template_rhythm_false_bound_15"] = alone(tr_bound, true);
        pose.methods["contact_template_shape_only_most_on_time"] = alone(shape_on_time, false);
        pose.methods["contact_template_rhythm_shape_only_most_on_time"] = alone(shape_fused, true);
        return pose;
      };
      const Totals tr = run(train, false), te = run(test, takes_json);
      const auto cancel_effect = [](const Totals& t) {
        const pr::HitScore& a = t.methods.at("contact_rhythm");
        const pr::HitScore& b = t.methods.at("contact_rhythm_cancel");
        return nlohmann::json{{"false_removed", a.false_hits - b.false_hits},
                              {"hits_lost", b.missed - a.missed},
                              {"on_time_change", b.hits_on_time - a.hits_on_time}};
      };
      const nlohmann::json eff_train = cancel_effect(tr), eff_test = cancel_effect(te);
      chosen["cancellation_kept"] =
          eff_train["false_removed"].get<int>() > eff_train["hits_lost"].get<int>();
      // The ceilings that look ahead, with the time-to-contact methods' head quantile and priors.
      pr::LookaheadOptions lo;
      lo.lead_s = lead;
      lo.on_time_s = o.hit.on_time_s;
      const pr::LookaheadScore la_train = Lookahead(train, oc, lo),
                               la_test = Lookahead(test, oc, lo);
      // The best causal method on the test takes against the kinematic oracle there.
      std::string best_name;
      int best_on_time = -1;
      for (const auto& [name, score] : te.methods)
        if (name != "ceiling" && score.hits_on_time > best_on_time) {
          best_on_time = score.hits_on_time;
          best_name = name;
        }
      const nlohmann::json vs_oracle = {
          {"best_causal_method", best_name},
          {"best_causal_on_time", best_on_time / std::max(1.0, 1.0 * la_test.hits)},
          {"ratio_to_kinematic_oracle",
           best_on_time / std::max(1.0, 1.0 * la_test.oracle_any_sample)},
          {"ratio_to_kinematic_or_rhythm_oracle",
           best_on_time / std::max(1.0, 1.0 * la_test.kinematic_or_rhythm)}};
      nlohmann::json names_train = nlohmann::json::array(), names_test = nlohmann::json::array();
      for (const Take* t : train) names_train.push_back(t->name);
      for (const Take* t : test) names_test.push_back(t->name);
      nlohmann::json m_train = nlohmann::json::object(), m_test = nlohmann::json::object();
      for (const auto& [name, score] : tr.methods) m_train[name] = ScoreJson(score);
      for (const auto& [name, score] : te.methods) m_test[name] = ScoreJson(score);
      nlohmann::json split = {{"train_takes", names_train},
                              {"test_takes", names_test},
                              {"chosen_on_train", chosen},
                              {"train",
                               {{"methods", m_train},
                                {"cancellation", eff_train},
                                {"rhythm_prediction_at_deadline", rhythm_records_train},
                                {"looking_ahead", LookaheadJson(la_train, o.hit.on_time_s)}}},
                              {"test",
                               {{"methods", m_test},
                                {"cancellation", eff_test},
                                {"rhythm_prediction_at_deadline", rhythm_records_test},
                                {"looking_ahead", LookaheadJson(la_test, o.hit.on_time_s)},
                                {"best_causal_vs_oracle", vs_oracle}}}};
      if (takes_json) {
        nlohmann::json per = nlohmann::json::array();
        for (size_t k = 0; k < te.per_take.size(); ++k) {
          const pr::TakeScore& s = te.per_take[k];
          nlohmann::json m = nlohmann::json::object();
          for (const auto& [method, score] : s.methods)
            m[pr::HitMethodName(method)] = ScoreJson(score);
          m["ceiling"] = ScoreJson(s.ceiling);
          per.push_back({{"take", test[k]->name},
                         {"lag_hindsight_ms", 1e3 * s.lag_s},
                         {"lag_pairs", s.lag_pairs},
                         {"head_z_m_at_end", {s.head_z[0], s.head_z[1]}},
                         {"methods", m}});
        }
        split["test_takes_figures"] = per;
      }
      out["splits"][parity == 0 ? "fit_even_score_odd" : "fit_odd_score_even"] = split;
    }
    std::cout << out.dump(1) << std::endl;
  } catch (const std::exception& e) {
    std::cerr << "musicworld_bench: " << e.what() << std::endl;
    return 1;
  }
  return 0;
}
