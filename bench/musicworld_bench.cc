// MusicWorld on real drumming (not a test): every take of a directory of hand traces with the
// kit's MIDI hits (NAME_left.csv, NAME_right.csv, NAME_hits.csv; docs/file_formats.md "Drum
// hits"), sounds scheduled a lead ahead by each method of predictor/hit_eval.h, scored against
// the hits shifted by each take's fitted tracker-to-MIDI lag (predictor/real_hits.h).
//
// The one free parameter, the head quantile (where between a hand's lowest points the pads are
// taken), is chosen on the fitting takes (every other take in name order, --fit even|odd) by the
// Kalman filter's hits on time; the figures are those of the other takes, with the ceiling (the
// hands' own lowest points in hindsight) beside them. Prints one JSON object.
//
// Usage: musicworld_bench --data DIR [--units-per-m U] [--lead L] [--fit even|odd]
//        [--noise FILE] [--takes-json]
#include <CLI/CLI.hpp>
#include <algorithm>
#include <filesystem>
#include <iostream>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <string>
#include <vector>

#include "predictor/hit_eval_json.h"
#include "predictor/noise_model.h"
#include "predictor/real_hits.h"

namespace pr = dsim::predictor;
namespace musicworld = dsim::musicworld;

namespace {

struct Take {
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

nlohmann::json ScoreJson(const pr::HitScore& s) {
  const double n = std::max(1, s.hits_true);
  return {{"hits_true", s.hits_true},
          {"on_time", s.hits_on_time},
          {"on_time_fraction", s.hits_on_time / n},
          {"missed", s.missed},
          {"missed_fraction", s.missed / n},
          {"false_hits", s.false_hits},
          {"false_fraction", s.false_hits / n},
          {"cancelled", s.cancelled},
          {"cancelled_by_reason", CancellationsJson(s)},
          {"timing_error_ms_mean", s.timing_error_ms_mean},
          {"timing_error_ms_p95", s.timing_error_ms_p95}};
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"MusicWorld on real drumming: sounds a lead ahead against the kit's MIDI hits"};
  std::string data, noise_file, fit = "even";
  double units_per_m = 1.0, lead = 1.0 / 15;
  bool takes_json = false;
  app.add_option("--data", data, "directory of NAME_left.csv, NAME_right.csv, NAME_hits.csv")
      ->required()
      ->check(CLI::ExistingDirectory);
  app.add_option("--units-per-m", units_per_m, "trace units per metre")->check(CLI::PositiveNumber);
  app.add_option("--lead", lead, "sound pipeline lead (s)")->check(CLI::Range(0.001, 1.0));
  app.add_option("--fit", fit, "the takes the head quantile is chosen on")
      ->check(CLI::IsMember({"even", "odd"}));
  app.add_option("--noise", noise_file, "noise model (default: the shipped one)")
      ->check(CLI::ExistingFile);
  app.add_flag("--takes-json", takes_json, "add every scored take's figures");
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
    pr::TakeEvalOptions o;
    o.hit.lead_s = lead;
    const size_t fit_parity = fit == "even" ? 0 : 1;
    const auto evaluate = [&](size_t parity, double q, std::vector<pr::TakeScore>* per_take) {
      pr::TakeEvalOptions oq = o;
      oq.head_quantile = q;
      std::map<std::string, pr::HitScore> total;
      pr::HitScore ceiling;
      for (size_t i = parity; i < takes.size(); i += 2) {
        const pr::TakeScore s = pr::EvaluateTake(takes[i].hands, takes[i].hits, config, oq);
        ceiling = pr::MergeScores(ceiling, s.ceiling);
        for (const auto& [m, score] : s.methods)
          total[pr::HitMethodName(m)] = pr::MergeScores(total[pr::HitMethodName(m)], score);
        if (per_take) per_take->push_back(s);
      }
      total["ceiling"] = ceiling;
      return total;
    };
    double best_q = 0.5;
    int best_on_time = -1;
    nlohmann::json fit_curve = nlohmann::json::array();
    for (double q : {0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9}) {
      const auto total = evaluate(fit_parity, q, nullptr);
      const int on_time = total.at("kalman").hits_on_time;
      fit_curve.push_back({{"head_quantile", q}, {"kalman_on_time", on_time}});
      if (on_time > best_on_time) {
        best_on_time = on_time;
        best_q = q;
      }
    }
    std::vector<pr::TakeScore> per_take;
    const auto total = evaluate(1 - fit_parity, best_q, &per_take);
    nlohmann::json methods = nlohmann::json::object();
    for (const auto& [name, score] : total) methods[name] = ScoreJson(score);
    std::vector<double> lags;
    nlohmann::json takes_out = nlohmann::json::array();
    for (size_t i = 1 - fit_parity, k = 0; i < takes.size(); i += 2, ++k) {
      const pr::TakeScore& s = per_take[k];
      lags.push_back(1e3 * s.lag_s);
      if (takes_json) {
        nlohmann::json m = nlohmann::json::object();
        for (const auto& [method, score] : s.methods)
          m[pr::HitMethodName(method)] = ScoreJson(score);
        m["ceiling"] = ScoreJson(s.ceiling);
        takes_out.push_back({{"take", takes[i].name},
                             {"lag_ms", 1e3 * s.lag_s},
                             {"lag_pairs", s.lag_pairs},
                             {"head_z_m", {s.head_z[0], s.head_z[1]}},
                             {"methods", m}});
      }
    }
    std::sort(lags.begin(), lags.end());
    nlohmann::json j = {{"data", data},
                        {"units_per_m", units_per_m},
                        {"lead_s", lead},
                        {"on_time_s", o.hit.on_time_s},
                        {"takes_fit", (takes.size() + 1 - fit_parity) / 2},
                        {"takes_scored", per_take.size()},
                        {"head_quantile", best_q},
                        {"fit_curve", fit_curve},
                        {"lag_ms_min", lags.front()},
                        {"lag_ms_median", lags[lags.size() / 2]},
                        {"lag_ms_max", lags.back()},
                        {"methods", methods}};
    if (takes_json) j["takes"] = takes_out;
    std::cout << j.dump(1) << std::endl;
  } catch (const std::exception& e) {
    std::cerr << "musicworld_bench: " << e.what() << std::endl;
    return 1;
  }
  return 0;
}
