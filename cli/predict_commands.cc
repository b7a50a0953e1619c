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
#include "predictor/noise_model.h"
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

int RunHitEval(const HitEvalCommandOptions& o) {
  namespace pr = predictor;
  if (!std::isfinite(o.drum_height)) throw std::invalid_argument("--drum-height must be finite");
  const pr::Trace trace = pr::LoadTraceCsv(o.trace);
  pr::PredictorConfig config;
  config.noise = o.noise_file.empty() ? pr::DefaultNoiseModel() : pr::LoadNoiseModel(o.noise_file);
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
    methods[pr::HitMethodName(m)] = {{"hits_true", r.hits_true},
                                     {"hits_on_time", r.hits_on_time},
                                     {"false_hits", r.false_hits},
                                     {"missed", r.missed},
                                     {"sounds", r.sounds},
                                     {"cancelled", r.cancelled},
                                     {"timing_error_ms_mean", r.timing_error_ms_mean},
                                     {"timing_error_ms_p95", r.timing_error_ms_p95}};
    if (!o.dump_dir.empty()) {
      std::ofstream out(std::filesystem::path(o.dump_dir) /
                        (std::string(pr::HitMethodName(m)) + ".csv"));
      out << "decided_t,t,velocity,cancelled,cancelled_t\n";
      for (const auto& snd : sounds) {
        out << snd.decided_t << "," << snd.t << "," << snd.velocity << "," << snd.cancelled << ","
            << snd.cancelled_t << "\n";
      }
    }
  }
  const nlohmann::json j = {
      {"lead_s", o.lead}, {"drum_height", o.drum_height}, {"trace", o.trace}, {"methods", methods}};
  if (o.json) {
    std::cout << DumpJsonLine(j) << std::endl;
    return 0;
  }
  std::printf("%s: %zu true hits on a head at %.3f m, sounds %.4f s ahead\n", o.trace.c_str(),
              hits.size(), o.drum_height, o.lead);
  std::printf("%-16s %8s %8s %8s %8s %10s %10s\n", "method", "on time", "false", "missed",
              "cancelled", "err mean", "err p95");
  for (pr::HitMethod m : pr::AllHitMethods()) {
    const auto& r = methods[pr::HitMethodName(m)];
    std::printf("%-16s %8d %8d %8d %8d %8.1f ms %7.1f ms\n", pr::HitMethodName(m),
                r["hits_on_time"].get<int>(), r["false_hits"].get<int>(), r["missed"].get<int>(),
                r["cancelled"].get<int>(), r["timing_error_ms_mean"].get<double>(),
                r["timing_error_ms_p95"].get<double>());
  }
  return 0;
}

}  // namespace dsim
