#include "wire/predictor_wire.h"

#include <chrono>
#include <cmath>

#include "common/json_util.h"
#include "common/realtime.h"

namespace dsim::dds {
namespace {

// The predictor's codes are the IDL's (PREDICTOR_*, idl/PredictedPose.idl).
namespace pr = dsim::predictor;
static_assert(pr::kCodeHold == PREDICTOR_HOLD &&
                  pr::kCodeConstantVelocity == PREDICTOR_CONSTANT_VELOCITY &&
                  pr::kCodeSmoothVelocity == PREDICTOR_SMOOTH_VELOCITY &&
                  pr::kCodeDesp == PREDICTOR_DESP && pr::kCodeKalman == PREDICTOR_KALMAN &&
                  pr::kCodeBankConstantPosition == PREDICTOR_MM_CONSTANT_POSITION &&
                  pr::kCodeBankConstantVelocity == PREDICTOR_MM_CONSTANT_VELOCITY &&
                  pr::kCodeBankConstantAcceleration == PREDICTOR_MM_CONSTANT_ACCELERATION &&
                  pr::kCodeBankManeuver == PREDICTOR_MM_MANEUVER &&
                  pr::kCodeBankShortMemory == PREDICTOR_MM_SHORT_MEMORY &&
                  pr::kCodeBankHold == PREDICTOR_MM_HOLD,
              "predictor::ModelCode and PREDICTOR_* of idl/PredictedPose.idl differ");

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

PredictedPose ToPredictedPose(uint32_t sensor_id, double lead_s, int64_t sample_t_ns,
                              uint64_t sequence, const predictor::Prediction& p,
                              const Eigen::Quaterniond* q) {
  PredictedPose m;
  m.sensor_id(sensor_id);
  m.lead_us(static_cast<uint32_t>(std::lround(lead_s * 1e6)));
  m.sample_t_ns(sample_t_ns);
  m.target_t_ns(sample_t_ns + ToNs(lead_s));
  m.sample_number(sequence);
  m.position({p.position.x(), p.position.y(), p.position.z()});
  m.velocity({p.velocity.x(), p.velocity.y(), p.velocity.z()});
  std::array<double, 9> c{};
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) c[3 * i + j] = p.position_covariance(i, j);
  }
  m.position_covariance(c);
  m.has_orientation(q != nullptr);
  if (q)
    m.orientation({q->w(), q->x(), q->y(), q->z()});
  else
    m.orientation({1.0, 0.0, 0.0, 0.0});
  m.model(p.model);
  return m;
}

PredictionEvent ToPredictionEvent(uint32_t sensor_id, uint64_t event_id,
                                  const predictor::Alarm& a) {
  PredictionEvent e;
  e.sensor_id(sensor_id);
  e.event_id(event_id);
  e.t_ns(ToNs(a.t));
  e.kind(a.kind);
  e.from_model(a.from_model);
  e.to_model(a.to_model);
  e.nis(a.nis);
  e.lead_s(a.lead);
  return e;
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

}  // namespace dsim::dds
