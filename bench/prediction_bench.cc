// The bank's prediction against the fixed baselines on recorded motion (not a test): the RMS
// error of the multiple-model bank over that of the best of the four baselines (hold,
// constant_velocity, smooth_velocity, desp; the best per trace and lead, chosen in hindsight),
// per trace and lead, as `dsim predict-eval` measures it (predictor/evaluate.h).
//
// - The real traces of a test data directory (test/data: the ARDrum hands, scaled by
//   --units-per-m, and the TUM VI hand-held trace; synthetic_* as well, apart), with the
//   shipped noise model (fitted on TUM VI data not shipped) or --noise.
// - With --ardrum DIR, every take of a directory of ARDrum hands (NAME_left.csv,
//   NAME_right.csv), in two halves by name order: a noise model calibrated (`dsim calibrate`'s
//   fit) on the even takes scores the odd ones and the other way round; the shipped noise model
//   scores every take beside it.
//
// Prints one JSON object: per trace and lead the bank's and the best baseline's RMS error and
// their ratio, and per set the median and the largest ratio per lead; beside the default bank
// (PredictorConfig::bank_hold_margin 1), in the same run, a bank that holds unless its shrunk
// predictions have lately been --hold-margin times better than the last sample in squared
// error (`*_hold_margin`). Exits non-zero only when
// it cannot run.
//
// Usage: prediction_bench [--data DIR] [--ardrum DIR] [--units-per-m U] [--noise FILE]
//        [--traces-json] [--hold-margin M]
#include <CLI/CLI.hpp>
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <limits>
#include <nlohmann/json.hpp>
#include <set>
#include <string>
#include <vector>

#include "predictor/calibrate.h"
#include "predictor/evaluate.h"
#include "predictor/noise_model.h"
#include "predictor/trace.h"

namespace pr = dsim::predictor;

namespace {

const std::vector<pr::Model> kBaselines = {pr::Model::kHold, pr::Model::kConstantVelocity,
                                           pr::Model::kSmoothVelocity, pr::Model::kDesp};

struct Ratio {
  std::string trace;
  double rate_hz = 0;
  std::vector<double> bank_m, best_m, ratio;
  std::vector<std::string> best;
  // The bank with PredictorConfig::bank_hold_margin = --hold-margin, in the same run.
  std::vector<double> bank_margin_m, ratio_margin;
};

// The hold margin of the second bank scored beside the default one (--hold-margin).
double g_hold_margin = 3.0;

Ratio Score(const pr::Trace& trace, const std::string& name, const pr::NoiseModel& noise) {
  pr::EvalOptions e;
  e.config.noise = noise;
  e.models = kBaselines;
  e.models.push_back(pr::Model::kMultipleModel);
  const pr::EvalResult r = pr::Evaluate(trace, e);
  pr::EvalOptions em = e;
  em.models = {pr::Model::kMultipleModel};
  em.config.bank_hold_margin = g_hold_margin;
  const pr::EvalResult rm = pr::Evaluate(trace, em);
  Ratio out;
  out.trace = name;
  out.rate_hz = trace.mean_rate();
  for (size_t k = 0; k < r.leads.size(); ++k) {
    double best = std::numeric_limits<double>::infinity(), bank = 0;
    std::string best_name;
    for (const pr::ModelScore& m : r.models) {
      if (m.model == pr::Model::kMultipleModel) {
        bank = m.rms_m[k];
      } else if (m.rms_m[k] < best) {
        best = m.rms_m[k];
        best_name = pr::ModelName(m.model);
      }
    }
    out.bank_m.push_back(bank);
    out.best_m.push_back(best);
    out.best.push_back(best_name);
    out.ratio.push_back(best > 0 ? bank / best : 0.0);
    out.bank_margin_m.push_back(rm.models.front().rms_m[k]);
    out.ratio_margin.push_back(best > 0 ? out.bank_margin_m.back() / best : 0.0);
  }
  return out;
}

double Median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const size_t n = v.size();
  return n == 0 ? 0.0 : n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

// Median and largest ratio per lead, and per trace when asked.
nlohmann::json Summary(const std::vector<Ratio>& rs, const std::vector<double>& leads,
                       bool per_trace) {
  nlohmann::json median = nlohmann::json::array(), worst = nlohmann::json::array(),
                 worst_trace = nlohmann::json::array(), median_m = nlohmann::json::array(),
                 worst_m = nlohmann::json::array();
  for (size_t k = 0; k < leads.size(); ++k) {
    std::vector<double> v, vm;
    const Ratio* w = nullptr;
    double wm = 0;
    for (const Ratio& r : rs) {
      v.push_back(r.ratio[k]);
      vm.push_back(r.ratio_margin[k]);
      wm = std::max(wm, r.ratio_margin[k]);
      if (!w || r.ratio[k] > w->ratio[k]) w = &r;
    }
    median.push_back(Median(v));
    worst.push_back(w ? w->ratio[k] : 0.0);
    worst_trace.push_back(w ? w->trace : "");
    median_m.push_back(Median(vm));
    worst_m.push_back(wm);
  }
  nlohmann::json j = {{"traces_scored", rs.size()},
                      {"ratio_median", median},
                      {"ratio_max", worst},
                      {"ratio_max_trace", worst_trace},
                      {"hold_margin", g_hold_margin},
                      {"ratio_median_hold_margin", median_m},
                      {"ratio_max_hold_margin", worst_m}};
  if (per_trace) {
    nlohmann::json traces = nlohmann::json::array();
    for (const Ratio& r : rs) {
      traces.push_back({{"trace", r.trace},
                        {"rate_hz", r.rate_hz},
                        {"bank_rms_mm", nlohmann::json::array()},
                        {"best_baseline", r.best},
                        {"best_rms_mm", nlohmann::json::array()},
                        {"ratio", r.ratio},
                        {"ratio_hold_margin", r.ratio_margin}});
      for (size_t k = 0; k < leads.size(); ++k) {
        traces.back()["bank_rms_mm"].push_back(1e3 * r.bank_m[k]);
        traces.back()["best_rms_mm"].push_back(1e3 * r.best_m[k]);
      }
    }
    j["traces"] = traces;
  }
  return j;
}

struct Hand {
  std::string name;
  pr::Trace trace;
};

// The takes' hands, by take name; each take's left hand, then its right.
std::vector<std::vector<Hand>> LoadTakes(const std::string& dir, double units_per_m) {
  std::set<std::string> names;
  for (const auto& e : std::filesystem::directory_iterator(dir)) {
    const std::string f = e.path().filename().string();
    const std::string suffix = "_left.csv";
    if (f.size() > suffix.size() && f.compare(f.size() - suffix.size(), suffix.size(), suffix) == 0)
      names.insert(f.substr(0, f.size() - suffix.size()));
  }
  std::vector<std::vector<Hand>> takes;
  for (const std::string& n : names) {
    std::vector<Hand> hands;
    for (const char* side : {"left", "right"}) {
      const std::string path = (std::filesystem::path(dir) / (n + "_" + side + ".csv")).string();
      if (!std::filesystem::exists(path)) continue;
      Hand h{n + "_" + side, pr::LoadTraceCsv(path)};
      pr::ScalePositions(&h.trace, units_per_m);
      hands.push_back(std::move(h));
    }
    takes.push_back(std::move(hands));
  }
  return takes;
}

// One trace of the hands of every other take (from `parity`), a second apart: the calibration
// restarts its filters across the gaps as the predictor does.
pr::Trace Concatenate(const std::vector<std::vector<Hand>>& takes, size_t parity) {
  pr::Trace all;
  all.source = parity == 0 ? "ARDrum even takes" : "ARDrum odd takes";
  double offset = 0;
  for (size_t i = parity; i < takes.size(); i += 2) {
    for (const Hand& h : takes[i]) {
      if (h.trace.samples.empty()) continue;
      const double t0 = h.trace.samples.front().t;
      for (pr::TraceSample s : h.trace.samples) {
        s.t = s.t - t0 + offset;
        all.samples.push_back(s);
      }
      offset = all.samples.back().t + 1.0;
    }
  }
  return all;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"the bank's RMS error over the best fixed baseline's, on recorded traces"};
  std::string data = std::string(DSIM_SOURCE_DIR) + "/test/data", ardrum, noise_file;
  double units_per_m = 3.3;
  bool traces_json = false;
  app.add_option("--data", data, "directory of traces (tumvi_*, ardrum_*, synthetic_*)")
      ->check(CLI::ExistingDirectory);
  app.add_option("--ardrum", ardrum, "directory of ARDrum takes (NAME_left.csv, NAME_right.csv)")
      ->check(CLI::ExistingDirectory);
  app.add_option("--units-per-m", units_per_m, "ARDrum trace units per metre")
      ->check(CLI::PositiveNumber);
  app.add_option("--noise", noise_file, "noise model for --data (default: the shipped one)")
      ->check(CLI::ExistingFile);
  app.add_flag("--traces-json", traces_json, "add every ARDrum trace's figures");
  app.add_option("--hold-margin", g_hold_margin,
                 "bank_hold_margin of a second bank scored beside the default one")
      ->check(CLI::Range(1.0, 1e6));
  CLI11_PARSE(app, argc, argv);
  try {
    const pr::NoiseModel noise =
        noise_file.empty() ? pr::DefaultNoiseModel() : pr::LoadNoiseModel(noise_file);
    const std::vector<double> leads = pr::EvalOptions().leads;
    nlohmann::json j = {{"leads_s", leads}, {"baselines", nlohmann::json::array()}};
    for (pr::Model m : kBaselines) j["baselines"].push_back(pr::ModelName(m));
    std::vector<Ratio> real, synthetic;
    std::set<std::string> files;
    for (const auto& e : std::filesystem::directory_iterator(data)) {
      if (e.path().extension() == ".csv") files.insert(e.path().filename().string());
    }
    for (const std::string& f : files) {
      const bool ardrum_hand = f.rfind("ardrum_", 0) == 0 && f.find("_hits") == std::string::npos;
      const bool tumvi = f.rfind("tumvi_", 0) == 0, synth = f.rfind("synthetic_", 0) == 0;
      if (!ardrum_hand && !tumvi && !synth) continue;
      pr::Trace t = pr::LoadTraceCsv((std::filesystem::path(data) / f).string());
      if (ardrum_hand) pr::ScalePositions(&t, units_per_m);
      (synth ? synthetic : real).push_back(Score(t, f, noise));
    }
    j["data"] = {{"dir", data},
                 {"noise_model", noise.source},
                 {"real", Summary(real, leads, true)},
                 {"synthetic", Summary(synthetic, leads, true)}};
    if (!ardrum.empty()) {
      const auto takes = LoadTakes(ardrum, units_per_m);
      if (takes.size() < 2) {
        std::cerr << "prediction_bench: " << ardrum << " holds " << takes.size()
                  << " takes; fitting and scoring need at least 2" << std::endl;
        return 1;
      }
      nlohmann::json halves = nlohmann::json::object();
      std::vector<Ratio> all_fitted, all_default;
      for (size_t fit : {0, 1}) {
        const pr::Trace fit_trace = Concatenate(takes, fit);
        pr::NoiseModel fitted = pr::Calibrate(fit_trace, pr::CalibrationOptions()).model;
        fitted.source = fit_trace.source;
        std::vector<Ratio> scored, scored_default;
        for (size_t i = 1 - fit; i < takes.size(); i += 2) {
          for (const Hand& h : takes[i]) {
            scored.push_back(Score(h.trace, h.name, fitted));
            scored_default.push_back(Score(h.trace, h.name, noise));
          }
        }
        all_fitted.insert(all_fitted.end(), scored.begin(), scored.end());
        all_default.insert(all_default.end(), scored_default.begin(), scored_default.end());
        halves[fit == 0 ? "fit_even_score_odd" : "fit_odd_score_even"] = {
            {"noise_model", fitted.source},
            {"fitted_r_mm",
             {1e3 * std::sqrt(fitted.constant_velocity.r.x()),
              1e3 * std::sqrt(fitted.constant_velocity.r.y()),
              1e3 * std::sqrt(fitted.constant_velocity.r.z())}},
            {"calibrated", Summary(scored, leads, traces_json)},
            {"shipped_noise", Summary(scored_default, leads, false)}};
      }
      halves["both_halves"] = {{"calibrated", Summary(all_fitted, leads, false)},
                               {"shipped_noise", Summary(all_default, leads, false)}};
      j["ardrum"] = {{"dir", ardrum}, {"takes", takes.size()}, {"units_per_m", units_per_m}};
      j["ardrum"].update(halves);
    }
    std::cout << j.dump(1) << std::endl;
  } catch (const std::exception& e) {
    std::cerr << "prediction_bench: " << e.what() << std::endl;
    return 1;
  }
  return 0;
}
