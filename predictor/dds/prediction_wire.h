#pragma once
// The predictor's outputs as DDS samples: a Prediction as a PredictedPose, an Alarm as a
// PredictionEvent. Here, beside the predictor's process, because it knows both the pure
// library (predictor/) and the wire (wire/, which knows only the generated types); their
// validation and JSON forms are wire/predictor_wire.h's.
#include <PredictedPose.h>
#include <PredictionEvent.h>

#include <Eigen/Geometry>
#include <cstdint>

#include "predictor/predictors.h"

namespace dsim::predictor {

// The pose predicted `lead_s` after the sample of `sample_t_ns` (its `sequence`), with the
// orientation if given (else the identity).
PredictedPose ToPredictedPose(uint32_t sensor_id, double lead_s, int64_t sample_t_ns,
                              uint64_t sequence, const Prediction& p,
                              const Eigen::Quaterniond* orientation);
PredictionEvent ToPredictionEvent(uint32_t sensor_id, uint64_t event_id, const Alarm& a);

}  // namespace dsim::predictor
