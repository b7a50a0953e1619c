#pragma once
// Wire forms of the sensor topics: SensorSample / PredictedPose / PredictionEvent / SoundEvent
// validated as they come off the wire, and JSON views for tools. The predictor's outputs as
// samples are predictor/dds/prediction_wire.h's (the wire knows only the generated types).
#include <PredictedPose.h>
#include <PredictionEvent.h>
#include <SensorSample.h>
#include <SoundEvent.h>

#include <nlohmann/json.hpp>
#include <string>

namespace dsim::wire {

// Seconds of CLOCK_REALTIME <-> int64 ns on the wire.
int64_t ToNs(double t_s);
double FromNs(int64_t t_ns);
int64_t RealtimeNowNs();

// Empty if the sample is usable; else why not (non-finite values, a non-unit quaternion).
std::string ValidateSensorSample(const SensorSample& s);

// Empty if a predicted pose is usable; else why not (a non-finite position, velocity,
// orientation or target time; with has_orientation, an orientation that is not a unit
// quaternion within 1e-3).
std::string ValidatePredictedPose(const PredictedPose& p);

// Empty if the alarm is usable; else why not (an unknown kind, a nis or lead that is negative
// or not finite).
std::string ValidatePredictionEvent(const PredictionEvent& e);

// Empty if a SoundEvent's kind and evidence are usable; else why not: a kind that is not
// SOUND_SCHEDULED or SOUND_CANCELLED, or a cancellation with an unknown cancel_reason or an
// evidence_sigma that is negative or not finite (idl/SoundEvent.idl). A scheduled sound's
// instrument and time are the player's to check.
std::string ValidateSoundEvent(const SoundEvent& e);

nlohmann::json ToJson(const SensorSample& s);
nlohmann::json ToJson(const PredictedPose& s);
nlohmann::json ToJson(const PredictionEvent& s);

}  // namespace dsim::wire
