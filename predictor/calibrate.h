// Noise calibration (`dsim calibrate`, thesis section 3.1.2's "experimentally developed"
// noise model made systematic): per axis and per kinematic model, q and r maximise the
// likelihood of the filter's one-step innovations over a recorded trace (Ceres, L-BFGS on
// log q and log r, derivatives by automatic differentiation through the filter). With a lead,
// q is then refitted (r kept) to minimise the RMS error of predictions that lead ahead.
#pragma once

#include <string>
#include <vector>

#include "predictor/noise_model.h"
#include "predictor/trace.h"

namespace dsim::predictor {

struct CalibrationOptions {
  double lead_s = 0;        // > 0: refit q for the prediction error at this lead
  double max_gap_s = 0.25;  // the filter restarts across longer gaps, as the predictor does
  int burn_in = 10;         // samples after each (re)start that do not score
  int max_iterations = 200;
};

struct AxisFit {
  int order = 3;
  int axis = 0;
  double q = 0, r = 0;
  double cost = 0;  // mean negative log-likelihood per sample (or mean squared lead error)
  int iterations = 0;
  bool converged = false;
};

struct CalibrationResult {
  NoiseModel model;
  std::vector<AxisFit> fits;
};

// Throws std::invalid_argument if the trace is too short to fit (fewer than 100 samples).
CalibrationResult Calibrate(const Trace& trace, const CalibrationOptions& options);

}  // namespace dsim::predictor
