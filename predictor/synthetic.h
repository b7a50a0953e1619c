// Synthetic sensor motions with known truth (sensor_source --synthetic, the shipped test
// traces, the calibration tests).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "predictor/trace.h"

namespace dsim::predictor {

struct SyntheticOptions {
  std::string name = "drum";  // drum | circle | random_jerk
  uint64_t seed = 1;
  double duration_s = 30;
  double rate_hz = 120;
  double noise_m = 0.0005;  // standard deviation of the measurement noise per axis (m)
  // drum: the drum head's height (m), where strokes rebound (feints stop 1-3 cm above it).
  double drum_height = 0.8;
  // random_jerk: spectral density of the white jerk (m^2/s^5).
  double jerk_q = 20;
};

struct SyntheticTrace {
  Trace trace;                    // what the sensor reports (with measurement noise)
  Trace truth;                    // the noise-free motion at the same times
  std::vector<double> hit_times;  // drum: when the stick tip meets the head (s)
};

// Throws std::invalid_argument for an unknown name or bad options.
SyntheticTrace MakeSynthetic(const SyntheticOptions& options);

}  // namespace dsim::predictor
