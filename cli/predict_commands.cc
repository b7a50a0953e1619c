#include "cli/predict_commands.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>

#include "common/json_util.h"
#include "predictor/calibrate.h"
#include "predictor/evaluate.h"
#include "predictor/hit_eval.h"
#include "predictor/hit_eval_json.h"
#include "predictor/noise_model.h"
#include "predictor/real_hits.h"
#include "predictor/trace.h"

namespace dsim {

int RunPredictEval(const PredictEvalOptions& o) {
  namespace pr = predictor;
  pr::Trace trace = pr::LoadTraceCsv(o.trace);
  if (o.decimate_hz > 0) trace = pr::Decimate(trace, o.decimate_hz);
  pr::EvalOptions e;
  e.leads = o.leads;
  e.config.noise =
      o.noise_file.empty() ? pr::DefaultNoiseModel() : pr::LoadNoiseModel(o.noise_file);
  if (!o.dump_dir.empty()) {
    std::filesystem::create_directories(o.dump_dir);
    e.dump_dir = o.dump_dir;
  }
  const pr::EvalResult r = pr::Evaluate(trace, e);
  nlohmann::json j;
  j["trace"] = o.trace;
  j["samples"] = trace.samples.size();
  j["rate_hz"] = trace.mean_rate();
  j["noise_model"] = e.config.noise.source;
  j["leads"] = o.leads;
  nlohmann::json models = nlohmann::json::object();
  for (const pr::ModelScore& m : r.models) {
    models[pr::ModelName(m.model)] = {
        {"rms_m", m.rms_m},
        {"scored", m.count},
        {"alarms", m.alarms},
        {"input",
         {{"accepted", m.stats.accepted}, {"gaps", m.stats.gaps}, {"jumps", m.stats.jumps}}}};
  }
  j["models"] = models;
  if (o.json) {
    std::cout << DumpJsonLine(j) << std::endl;
    return 0;
  }
  std::printf("%s: %zu samples, %.1f Hz; noise model: %s\n", o.trace.c_str(), trace.samples.size(),
              trace.mean_rate(), e.config.noise.source.c_str());
  std::printf("%-18s", "RMS error (mm)");
  for (double l : o.leads) std::printf("  lead %6.4f s", l);
  std::printf("\n");
  for (const pr::ModelScore& m : r.models) {
    std::printf("%-18s", pr::ModelName(m.model));
    for (double v : m.rms_m) std::printf("  %13.3f", 1e3 * v);
    std::printf("\n");
  }
  return 0;
}

int RunCalibrate(const CalibrateOptions& o) {
  namespace pr = predictor;
  const pr::Trace trace = pr::LoadTraceCsv(o.trace);
  pr::CalibrationOptions c;
  c.lead_s = o.lead;
  pr::CalibrationResult r = pr::Calibrate(trace, c);
  r.model.source = std::filesystem::path(o.trace).filename().string() +
                   (o.lead > 0 ? " (q for lead " + std::to_string(o.lead) + " s)" : "");
  if (!o.out.empty()) pr::SaveNoiseModel(r.model, o.out);
  nlohmann::json fits = nlohmann::json::array();
  for (const pr::AxisFit& f : r.fits) {
    fits.push_back({{"order", f.order},
                    {"axis", f.axis},
                    {"q", f.q},
                    {"r", f.r},
                    {"cost", f.cost},
                    {"iterations", f.iterations},
                    {"converged", f.converged}});
  }
  if (o.json) {
    std::cout << DumpJsonLine({{"trace", o.trace}, {"out", o.out}, {"fits", fits}}) << std::endl;
  } else {
    std::cout << pr::NoiseModelYaml(r.model);
    if (!o.out.empty()) std::fprintf(stderr, "dsim calibrate: wrote %s\n", o.out.c_str());
  }
  for (const pr::AxisFit& f : r.fits) {
    if (!f.converged)
      std::fprintf(
          stderr,
          "dsim calibrate: warning: the fit of order %d, axis %d stopped before converging\n",
          f.order, f.axis);
  }
  return 0;
}

namespace {

nlohmann::json ScoreJson(const predictor::HitScore& r) {
  return {{"hits_true", r.hits_true},
          {"hits_on_time", r.hits_on_time},
          {"false_hits", r.false_hits},
          {"missed", r.missed},
          {"sounds", r.sounds},
          {"cancelled", r.cancelled},
          {"cancelled_by_reason", CancellationsJson(r)},
          {"timing_error_ms_mean", r.timing_error_ms_mean},
          {"timing_error_ms_p95", r.timing_error_ms_p95}};
}

void PrintScores(const nlohmann::json& methods, const std::vector<std::string>& names) {
  std::printf("%-16s %8s %8s %8s %9s %10s %10s\n", "method", "on time", "false", "missed",
              "cancelled", "err mean", "err p95");
  for (const std::string& name : names) {
    const auto& r = methods[name];
    std::printf("%-16s %8d %8d %8d %9d %8.1f ms %7.1f ms\n", name.c_str(),
                r["hits_on_time"].get<int>(), r["false_hits"].get<int>(), r["missed"].get<int>(),
                r["cancelled"].get<int>(), r["timing_error_ms_mean"].get<double>(),
                r["timing_error_ms_p95"].get<double>());
  }
  // The cancellations by reason, where there were any, with their evidence's sigma.
  for (const std::string& name : names) {
    for (const auto& [reason, c] : methods[name]["cancelled_by_reason"].items()) {
      if (c["count"].get<int>() == 0) continue;
      std::printf("%-16s cancelled by %-12s %4d, sigma median %.1f, p90 %.1f, max %.1f\n",
                  name.c_str(), reason.c_str(), c["count"].get<int>(),
                  c["sigma_median"].get<double>(), c["sigma_p90"].get<double>(),
                  c["sigma_max"].get<double>());
    }
  }
}

// A real take: the two hands against the kit's MIDI hits.
int RunRealHitEval(const HitEvalCommandOptions& o, const predictor::PredictorConfig& config) {
  namespace pr = predictor;
  if (o.traces.size() != 2)
    throw std::invalid_argument("--hits needs two traces, --trace LEFT --trace RIGHT; got " +
                                std::to_string(o.traces.size()));
  pr::Trace hands[2] = {pr::LoadTraceCsv(o.traces[0]), pr::LoadTraceCsv(o.traces[1])};
  for (auto& h : hands) pr::ScalePositions(&h, o.units_per_m);
  const std::vector<pr::MidiHit> hits = pr::LoadHitsCsv(o.hits_file);
  pr::TakeEvalOptions options;
  options.hit.lead_s = o.lead;
  options.head_quantile = o.head_quantile;
  if (o.lag_given) options.lag_s = o.lag_s;
  const pr::TakeScore r = pr::EvaluateTake(hands, hits, config, options);
  nlohmann::json methods = nlohmann::json::object();
  std::vector<std::string> names;
  for (const auto& [m, score] : r.methods) {
    methods[pr::HitMethodName(m)] = ScoreJson(score);
    names.push_back(pr::HitMethodName(m));
  }
  methods["ceiling"] = ScoreJson(r.ceiling);
  names.push_back("ceiling");
  const nlohmann::json j = {{"lead_s", o.lead},
                            {"traces", o.traces},
                            {"hits", o.hits_file},
                            {"hits_by_hand", r.hits},
                            {"hits_unassigned", r.unassigned},
                            {"lag_s", r.lag_s},
                            {"lag_fitted", r.lag_fitted},
                            {"lag_pairs", r.lag_pairs},
                            {"head_height", {r.head_z[0], r.head_z[1]}},
                            {"on_time_s", options.hit.on_time_s},
                            {"methods", methods}};
  if (o.json) {
    std::cout << DumpJsonLine(j) << std::endl;
    return 0;
  }
  std::printf(
      "%s: %d hits of the hands (%d near no stroke), lag %.1f ms (%s), sounds %.4f s "
      "ahead, on time within %.0f ms\n",
      o.hits_file.c_str(), r.hits, r.unassigned, 1e3 * r.lag_s, r.lag_fitted ? "fitted" : "given",
      o.lead, 1e3 * options.hit.on_time_s);
  PrintScores(methods, names);
  return 0;
}

}  // namespace

int RunHitEval(const HitEvalCommandOptions& o) {
  namespace pr = predictor;
  if (!std::isfinite(o.drum_height)) throw std::invalid_argument("--drum-height must be finite");
  pr::PredictorConfig config;
  config.noise = o.noise_file.empty() ? pr::DefaultNoiseModel() : pr::LoadNoiseModel(o.noise_file);
  if (!o.hits_file.empty()) return RunRealHitEval(o, config);
  if (o.traces.size() != 1)
    throw std::invalid_argument("one --trace without --hits (two are the hands of a real take)");
  const pr::Trace trace = pr::LoadTraceCsv(o.traces[0]);
  pr::HitEvalOptions options;
  options.lead_s = o.lead;
  options.drum_height = o.drum_height;
  const std::vector<double> hits = pr::TrueHits(trace, o.drum_height);
  nlohmann::json methods = nlohmann::json::object();
  if (!o.dump_dir.empty()) {
    std::filesystem::create_directories(o.dump_dir);
    std::ofstream truth(std::filesystem::path(o.dump_dir) / "hits.csv");
    truth << "t\n";
    for (double t : hits) truth << t << "\n";
    std::ofstream z(std::filesystem::path(o.dump_dir) / "trace.csv");
    z << "t,z\n";
    for (const auto& s : trace.samples) z << s.t << "," << s.position.z() << "\n";
  }
  for (pr::HitMethod m : pr::AllHitMethods()) {
    const auto sounds = pr::ScheduleSounds(trace, m, config, options);
    const pr::HitScore r = pr::ScoreSounds(sounds, hits, options);
    methods[pr::HitMethodName(m)] = ScoreJson(r);
    if (!o.dump_dir.empty()) {
      std::ofstream out(std::filesystem::path(o.dump_dir) /
                        (std::string(pr::HitMethodName(m)) + ".csv"));
      out << "decided_t,t,velocity,cancelled,cancelled_t,cancel_reason,evidence_model,"
             "evidence_alarm,evidence_sigma\n";
      for (const auto& snd : sounds) {
        out << snd.decided_t << "," << snd.t << "," << snd.velocity << "," << snd.cancelled << ","
            << snd.cancelled_t << ","
            << (snd.cancelled ? musicworld::CancelReasonName(snd.evidence.reason) : "") << ","
            << snd.evidence.model << "," << snd.evidence.alarm << "," << snd.evidence.sigma << "\n";
      }
    }
  }
  const nlohmann::json j = {{"lead_s", o.lead},
                            {"drum_height", o.drum_height},
                            {"trace", o.traces[0]},
                            {"methods", methods}};
  if (o.json) {
    std::cout << DumpJsonLine(j) << std::endl;
    return 0;
  }
  std::printf("%s: %zu true hits on a head at %.3f m, sounds %.4f s ahead\n", o.traces[0].c_str(),
              hits.size(), o.drum_height, o.lead);
  std::vector<std::string> names;
  for (pr::HitMethod m : pr::AllHitMethods()) names.push_back(pr::HitMethodName(m));
  PrintScores(methods, names);
  return 0;
}

}  // namespace dsim
