// Offline, causal evaluation of the predictors on a trace (`dsim predict-eval`): every model
// is fed the samples in order and, after each, predicts every lead; the error is measured
// against the trace itself, linearly interpolated at t + lead.
#pragma once

#include <string>
#include <vector>

#include "predictor/predictors.h"
#include "predictor/trace.h"

namespace dsim::predictor {

struct EvalOptions {
  std::vector<double> leads = {1.0 / 30, 1.0 / 15, 1.0 / 10};
  std::vector<Model> models = AllModels();
  PredictorConfig config;
  double max_truth_gap_s = 0.1;  // no truth across a longer gap between trace samples
  std::string dump_dir;          // if set: <dump_dir>/<model>.csv with t,lead,x,y,z
};

struct ModelScore {
  Model model;
  std::vector<double> rms_m;     // per lead
  std::vector<long long> count;  // predictions scored per lead
  InputStats stats;
  long long alarms = 0;
};

struct EvalResult {
  std::vector<double> leads;
  std::vector<ModelScore> models;
};

EvalResult Evaluate(const Trace& trace, const EvalOptions& options);

}  // namespace dsim::predictor
