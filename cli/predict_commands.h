#pragma once
// dsim predict-eval --trace F [--leads L1,L2,..] [--json] [--dump DIR] [--noise FILE]
//                   [--decimate HZ]
//   every predictor replayed causally on a trace; RMS position error per lead.
// dsim calibrate --trace F [--lead L] [--out FILE] [--json]
//   fits the predictors' noise model to a trace (Ceres) and writes it as YAML.
#include <string>
#include <vector>

namespace dsim {

struct PredictEvalOptions {
  std::string trace;
  std::vector<double> leads = {1.0 / 30, 1.0 / 15, 1.0 / 10};
  bool json = false;
  std::string dump_dir;
  std::string noise_file;
  double decimate_hz = 0;
};
int RunPredictEval(const PredictEvalOptions& o);

struct CalibrateOptions {
  std::string trace;
  double lead = 0;
  std::string out;
  bool json = false;
};
int RunCalibrate(const CalibrateOptions& o);

// dsim musicworld-eval --trace F [--drum-height H] [--lead L] [--json] [--dump DIR]
//   sounds of drum hits scheduled by raw, smooth_velocity, kalman and kalman_cancel against the
//   trace's own contacts with a flat head at H (predictor/hit_eval.h).
// dsim musicworld-eval --trace LEFT --trace RIGHT --hits HITS [--lag S] [--units-per-m U]
//                      [--head-quantile Q] [--lead L] [--json]
//   the same methods on a real take, the two hands' traces, against the kit's MIDI hits shifted
//   by the fitted (or given) tracker-to-MIDI lag; a hit is on time within 20 ms
//   (predictor/real_hits.h).
struct HitEvalCommandOptions {
  std::vector<std::string> traces;
  double drum_height = 0.8;
  double lead = 1.0 / 15;
  bool json = false;
  std::string dump_dir;
  std::string noise_file;
  std::string hits_file;
  double lag_s = 0;
  bool lag_given = false;
  double units_per_m = 1.0;
  double head_quantile = 0.5;
};
int RunHitEval(const HitEvalCommandOptions& o);

}  // namespace dsim
