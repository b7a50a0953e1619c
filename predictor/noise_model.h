// Noise models of the predictors (YAML; `dsim calibrate` writes them, `predictor_node
// --noise FILE` and `dsim predict-eval --noise FILE` read them).
#pragma once

#include <stdexcept>
#include <string>

#include "predictor/kalman.h"

namespace dsim::predictor {

struct NoiseModel {
  KinematicNoise constant_acceleration;  // the Kalman filter; q in m^2/s^5
  KinematicNoise constant_velocity;      // bank member; q in m^2/s^3
  KinematicNoise constant_position;      // bank member; q in m^2/s
  KinematicNoise orientation;  // constant angular acceleration; q in rad^2/s^5, r in rad^2
  std::string source;          // what it was fitted on
};

class NoiseModelError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// The project's shipped default (predictor/default_noise.yaml, compiled in).
const NoiseModel& DefaultNoiseModel();
NoiseModel ParseNoiseModel(const std::string& yaml_text, const std::string& source);
NoiseModel LoadNoiseModel(const std::string& path);
std::string NoiseModelYaml(const NoiseModel& model);
void SaveNoiseModel(const NoiseModel& model, const std::string& path);

}  // namespace dsim::predictor
