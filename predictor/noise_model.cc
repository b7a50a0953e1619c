#include "predictor/noise_model.h"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <fstream>
#include <iomanip>
#include <sstream>

#include "predictor/default_noise_yaml.h"

namespace dsim::predictor {
namespace {

Eigen::Vector3d PositiveTriple(const YAML::Node& node, const std::string& where) {
  if (!node || !node.IsSequence() || node.size() != 3)
    throw NoiseModelError(where + " must be a list of 3 numbers");
  Eigen::Vector3d v;
  for (int i = 0; i < 3; ++i) {
    try {
      v(i) = node[i].as<double>();
    } catch (const YAML::Exception&) {
      throw NoiseModelError(where + "[" + std::to_string(i) + "] is not a number");
    }
    if (!std::isfinite(v(i)) || v(i) <= 0)
      throw NoiseModelError(where + "[" + std::to_string(i) + "] must be > 0 and finite");
  }
  return v;
}

KinematicNoise Section(const YAML::Node& root, const std::string& key, const std::string& source) {
  const YAML::Node n = root[key];
  if (!n || !n.IsMap())
    throw NoiseModelError(source + ": missing section '" + key + "' (with q and r)");
  KinematicNoise k;
  k.q = PositiveTriple(n["q"], source + ": " + key + ".q");
  k.r = PositiveTriple(n["r"], source + ": " + key + ".r");
  return k;
}

void Emit(std::ostringstream& out, const char* key, const KinematicNoise& k, const char* q_unit,
          const char* r_unit) {
  out << key << ":\n";
  out << "  q: [" << k.q(0) << ", " << k.q(1) << ", " << k.q(2) << "]   # " << q_unit << "\n";
  out << "  r: [" << k.r(0) << ", " << k.r(1) << ", " << k.r(2) << "]   # " << r_unit << "\n";
}

}  // namespace

NoiseModel ParseNoiseModel(const std::string& yaml_text, const std::string& source) {
  YAML::Node root;
  try {
    root = YAML::Load(yaml_text);
  } catch (const YAML::Exception& e) {
    throw NoiseModelError(source + ": not YAML: " + e.what());
  }
  if (!root.IsMap()) throw NoiseModelError(source + ": expected a map of noise sections");
  NoiseModel m;
  m.constant_acceleration = Section(root, "constant_acceleration", source);
  m.constant_velocity = Section(root, "constant_velocity", source);
  m.constant_position = Section(root, "constant_position", source);
  m.orientation = Section(root, "orientation", source);
  m.source = root["fitted_on"] ? root["fitted_on"].as<std::string>() : source;
  return m;
}

NoiseModel LoadNoiseModel(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw NoiseModelError(path + ": cannot open the noise model");
  std::stringstream buf;
  buf << in.rdbuf();
  return ParseNoiseModel(buf.str(), path);
}

const NoiseModel& DefaultNoiseModel() {
  static const NoiseModel model =
      ParseNoiseModel(kDefaultNoiseYaml, "predictor/default_noise.yaml");
  return model;
}

std::string NoiseModelYaml(const NoiseModel& m) {
  std::ostringstream out;
  out << std::setprecision(6);
  out << "# dsim predictor noise model: per axis x, y, z, q is the spectral density of the white "
         "noise\n"
         "# on the model's highest derivative and r the variance of one position (or rotation) "
         "sample.\n";
  std::string src = m.source;
  for (char& c : src)
    if (c == '"' || c == '\n') c = ' ';
  out << "fitted_on: \"" << src << "\"\n";
  Emit(out, "constant_acceleration", m.constant_acceleration, "m^2/s^5 (jerk)", "m^2");
  Emit(out, "constant_velocity", m.constant_velocity, "m^2/s^3 (acceleration)", "m^2");
  Emit(out, "constant_position", m.constant_position, "m^2/s (velocity)", "m^2");
  Emit(out, "orientation", m.orientation, "rad^2/s^5 (angular jerk)", "rad^2");
  return out.str();
}

void SaveNoiseModel(const NoiseModel& m, const std::string& path) {
  std::ofstream out(path);
  if (!out) throw NoiseModelError(path + ": cannot write the noise model");
  out << NoiseModelYaml(m);
  if (!out) throw NoiseModelError(path + ": writing the noise model failed");
}

}  // namespace dsim::predictor
