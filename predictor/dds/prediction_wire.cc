#include "predictor/dds/prediction_wire.h"

#include <array>
#include <cmath>

#include "wire/predictor_wire.h"

namespace dsim::predictor {

// The predictor's codes are the IDL's (PREDICTOR_*, idl/PredictedPose.idl).
static_assert(kCodeHold == PREDICTOR_HOLD && kCodeConstantVelocity == PREDICTOR_CONSTANT_VELOCITY &&
                  kCodeSmoothVelocity == PREDICTOR_SMOOTH_VELOCITY && kCodeDesp == PREDICTOR_DESP &&
                  kCodeKalman == PREDICTOR_KALMAN &&
                  kCodeBankConstantPosition == PREDICTOR_MM_CONSTANT_POSITION &&
                  kCodeBankConstantVelocity == PREDICTOR_MM_CONSTANT_VELOCITY &&
                  kCodeBankConstantAcceleration == PREDICTOR_MM_CONSTANT_ACCELERATION &&
                  kCodeBankManeuver == PREDICTOR_MM_MANEUVER &&
                  kCodeBankShortMemory == PREDICTOR_MM_SHORT_MEMORY &&
                  kCodeBankHold == PREDICTOR_MM_HOLD,
              "predictor::ModelCode and PREDICTOR_* of idl/PredictedPose.idl differ");

PredictedPose ToPredictedPose(uint32_t sensor_id, double lead_s, int64_t sample_t_ns,
                              uint64_t sequence, const Prediction& p, const Eigen::Quaterniond* q) {
  PredictedPose m;
  m.sensor_id(sensor_id);
  m.lead_us(static_cast<uint32_t>(std::lround(lead_s * 1e6)));
  m.sample_t_ns(sample_t_ns);
  m.target_t_ns(sample_t_ns + wire::ToNs(lead_s));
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

PredictionEvent ToPredictionEvent(uint32_t sensor_id, uint64_t event_id, const Alarm& a) {
  PredictionEvent e;
  e.sensor_id(sensor_id);
  e.event_id(event_id);
  e.t_ns(wire::ToNs(a.t));
  e.kind(a.kind);
  e.from_model(a.from_model);
  e.to_model(a.to_model);
  e.nis(a.nis);
  e.lead_s(a.lead);
  return e;
}

}  // namespace dsim::predictor
