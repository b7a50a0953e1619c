#include "cli/predict_commands.h"

#include <cstdio>
#include <filesystem>
#include <iostream>

#include <nlohmann/json.hpp>

#include "common/json_util.h"
#include "predictor/calibrate.h"
#include "predictor/evaluate.h"
#include "predictor/noise_model.h"
#include "predictor/trace.h"

namespace dsim {

int RunPredictEval(const PredictEvalOptions& o) {
  namespace pr = predictor;
  pr::Trace trace = pr::LoadTraceCsv(o.trace);
  if (o.decimate_hz > 0) trace = pr::Decimate(trace, o.decimate_hz);
  pr::EvalOptions e;
  e.leads = o.leads;
  e.config.noise = o.noise_file.empty() ? pr::DefaultNoiseModel() : pr::LoadNoiseModel(o.noise_file);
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
    models[pr::ModelName(m.model)] = {{"rms_m", m.rms_m}, {"scored", m.count}, {"alarms", m.alarms},
                                      {"input", {{"accepted", m.stats.accepted}, {"gaps", m.stats.gaps},
                                                 {"jumps", m.stats.jumps}}}};
  }
  j["models"] = models;
  if (o.json) {
    std::cout << DumpJsonLine(j) << std::endl;
    return 0;
  }
  std::printf("%s: %zu samples, %.1f Hz; noise model: %s\n", o.trace.c_str(), trace.samples.size(), trace.mean_rate(),
              e.config.noise.source.c_str());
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
  r.model.source = std::filesystem::path(o.trace).filename().string() + (o.lead > 0 ? " (q for lead " + std::to_string(o.lead) + " s)" : "");
  if (!o.out.empty()) pr::SaveNoiseModel(r.model, o.out);
  nlohmann::json fits = nlohmann::json::array();
  for (const pr::AxisFit& f : r.fits) {
    fits.push_back({{"order", f.order}, {"axis", f.axis}, {"q", f.q}, {"r", f.r}, {"cost", f.cost},
                    {"iterations", f.iterations}, {"converged", f.converged}});
  }
  if (o.json) {
    std::cout << DumpJsonLine({{"trace", o.trace}, {"out", o.out}, {"fits", fits}}) << std::endl;
  } else {
    std::cout << pr::NoiseModelYaml(r.model);
    if (!o.out.empty()) std::fprintf(stderr, "dsim calibrate: wrote %s\n", o.out.c_str());
  }
  for (const pr::AxisFit& f : r.fits) {
    if (!f.converged)
      std::fprintf(stderr, "dsim calibrate: warning: the fit of order %d, axis %d stopped before converging\n", f.order, f.axis);
  }
  return 0;
}

}  // namespace dsim
