#include "topics.h"

#include <SoundEvent.h>

#include <stdexcept>

namespace dsim::topics {
namespace detail {
extern const char* const kSchemaObjectSpec;
extern const char* const kSchemaModalState;
extern const char* const kSchemaModalStateBatch;
extern const char* const kSchemaNodeTiming;
extern const char* const kSchemaOwnership;
extern const char* const kSchemaCommand;
extern const char* const kSchemaSensorSample;
extern const char* const kSchemaPredictedPose;
extern const char* const kSchemaPredictionEvent;
extern const char* const kSchemaSoundEvent;
}  // namespace detail

const std::vector<TopicInfo>& All() {
  static const std::vector<TopicInfo> topics = {
      {kObjectSpec, "ObjectSpec", kStateStream, detail::kSchemaObjectSpec, "sim_node",
       "sim_node render_node"},
      {kModalState, "ModalState", kStateStream, detail::kSchemaModalState, "sim_node",
       "sim_node render_node"},
      {kModalStateBatch, "ModalStateBatch", kStateBatch, detail::kSchemaModalStateBatch, "sim_node",
       "sim_node", false},
      {kNodeTimingTopic, "NodeTiming", kNodeTiming, detail::kSchemaNodeTiming, "sim_node",
       "sim_node render_node"},
      {kOwnership, "Ownership", kEventLog, detail::kSchemaOwnership, "sim_node", "sim_node"},
      {kCommandTopic, "Command", kCommand, detail::kSchemaCommand, "operator", "sim_node"},
      {kSensorSample, "SensorSample", kSensorStream, detail::kSchemaSensorSample, "sensor_source",
       "predictor_node"},
      {kPredictedPose, "PredictedPose", kSensorStream, detail::kSchemaPredictedPose,
       "predictor_node", "sim_node render_node"},
      {kPredictionEvent, "PredictionEvent", kEventLog, detail::kSchemaPredictionEvent,
       "predictor_node", "sim_node"},
      {kSoundEvent, "SoundEvent", kEventLog, detail::kSchemaSoundEvent, "sim_node", "sound_node"},
  };
  return topics;
}

const TopicInfo* Find(const std::string& name) {
  for (const TopicInfo& t : All()) {
    if (name == t.name) return &t;
  }
  return nullptr;
}

const TopicInfo& Get(const std::string& name) {
  const TopicInfo* t = Find(name);
  if (t == nullptr)
    throw std::invalid_argument("unknown topic '" + name + "'; the topics are " + Names());
  return *t;
}

std::string Names() {
  std::string out;
  for (const TopicInfo& t : All()) {
    if (!out.empty()) out += ", ";
    out += t.name;
  }
  return out;
}

std::string CancelReasonName(uint32_t code) {
  switch (code) {
    case 0:
      return "none";
    case CANCEL_BRAKING:
      return "braking";
    case CANCEL_NOT_REACHING:
      return "not_reaching";
    case CANCEL_LATE_ARRIVAL:
      return "late_arrival";
    default:
      return "unknown " + std::to_string(code);
  }
}

}  // namespace dsim::topics
