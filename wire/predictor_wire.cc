#include "wire/predictor_wire.h"

#include <chrono>
#include <cmath>

#include "common/json_util.h"
#include "common/realtime.h"

namespace dsim::wire {
namespace {

template <class A>
nlohmann::json Array(const A& a) {
  nlohmann::json j = nlohmann::json::array();
  for (double v : a) j.push_back(v);
  return SanitizeNonFinite(j);
}

}  // namespace

int64_t ToNs(double t_s) { return static_cast<int64_t>(std::llround(t_s * 1e9)); }
double FromNs(int64_t t_ns) { return static_cast<double>(t_ns) * 1e-9; }
int64_t RealtimeNowNs() { return dsim::RealtimeNowNs(); }

std::string ValidateSensorSample(const SensorSample& s) {
  for (double v : s.position()) {
    if (!std::isfinite(v)) return "non-finite position";
  }
  if (std::abs(static_cast<double>(s.position()[0])) > 1e4 || std::abs(s.position()[1]) > 1e4 ||
      std::abs(s.position()[2]) > 1e4)
    return "position farther than 10 km";
  if (s.t_ns() <= 0) return "time not after 1970";
  if (s.has_orientation()) {
    double n2 = 0;
    for (double v : s.orientation()) {
      if (!std::isfinite(v)) return "non-finite orientation";
      n2 += v * v;
    }
    if (std::abs(std::sqrt(n2) - 1.0) > 1e-2) return "orientation is not a unit quaternion";
  }
  return "";
}

std::string ValidatePredictedPose(const PredictedPose& p) {
  bool finite = true;
  for (double x : p.position()) finite = finite && std::isfinite(x);
  for (double x : p.velocity()) finite = finite && std::isfinite(x);
  for (double x : p.orientation()) finite = finite && std::isfinite(x);
  if (!finite) return "non-finite value";
  const auto& q = p.orientation();
  if (p.has_orientation() &&
      std::abs(std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]) - 1) > 1e-3)
    return "orientation is not a unit quaternion";
  return "";
}

std::string ValidatePredictionEvent(const PredictionEvent& e) {
  if (e.kind() < PREDICTION_MODEL_SWITCH || e.kind() > PREDICTION_BRAKING)
    return "unknown kind " + std::to_string(e.kind()) + " (PREDICTION_* are 1..4)";
  if (!std::isfinite(e.nis()) || e.nis() < 0)
    return "nis " + std::to_string(e.nis()) + " is not a finite value >= 0";
  if (!std::isfinite(e.lead_s()) || e.lead_s() < 0)
    return "lead_s " + std::to_string(e.lead_s()) + " is not a finite value >= 0";
  return "";
}

std::string ValidateSoundEvent(const SoundEvent& e) {
  if (e.kind() != SOUND_SCHEDULED && e.kind() != SOUND_CANCELLED)
    return "unknown kind " + std::to_string(e.kind());
  if (e.kind() == SOUND_SCHEDULED) return "";
  const uint32_t r = e.cancel_reason();
  if (r != CANCEL_BRAKING && r != CANCEL_NOT_REACHING && r != CANCEL_LATE_ARRIVAL)
    return "cancellation with unknown reason " + std::to_string(r);
  if (!std::isfinite(e.evidence_sigma()) || e.evidence_sigma() < 0)
    return "cancellation with evidence_sigma not finite and >= 0";
  return "";
}

nlohmann::json ToJson(const SensorSample& s) {
  return {{"sensor_id", s.sensor_id()},
          {"t_ns", s.t_ns()},
          {"sample_number", s.sample_number()},
          {"position", Array(s.position())},
          {"has_orientation", s.has_orientation()},
          {"orientation", Array(s.orientation())}};
}

nlohmann::json ToJson(const PredictedPose& s) {
  return {{"sensor_id", s.sensor_id()},
          {"lead_us", s.lead_us()},
          {"sample_t_ns", s.sample_t_ns()},
          {"target_t_ns", s.target_t_ns()},
          {"sample_number", s.sample_number()},
          {"position", Array(s.position())},
          {"velocity", Array(s.velocity())},
          {"position_covariance", Array(s.position_covariance())},
          {"has_orientation", s.has_orientation()},
          {"orientation", Array(s.orientation())},
          {"model", s.model()}};
}

nlohmann::json ToJson(const PredictionEvent& s) {
  return SanitizeNonFinite({{"sensor_id", s.sensor_id()},
                            {"event_id", s.event_id()},
                            {"t_ns", s.t_ns()},
                            {"kind", s.kind()},
                            {"from_model", s.from_model()},
                            {"to_model", s.to_model()},
                            {"nis", s.nis()},
                            {"lead_s", s.lead_s()}});
}

}  // namespace dsim::wire
