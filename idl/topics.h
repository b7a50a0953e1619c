// The one table of dsim's DDS topics: name -> IDL type -> QoS profile -> schema.
// Every topic is named after its type (module dsim). Processes, the CLI, the certificate script
// (launch_scripts/make_certs.sh checks its role lists against `dsim topics`), recordings and the
// WebSocket bridge all read this table; no other place lists the topics.
// Free of DDS headers: include it anywhere.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace dsim::topics {

// QoS profile names of idl/dsim_qos.xml, by intent (docs/architecture.md "QoS").
inline constexpr const char* kParticipantProfile = "dsim.participant";
inline constexpr const char* kStateStream = "dsim.state_stream";  // ObjectSpec, ModalState
inline constexpr const char* kStateLive =
    "dsim.state_live";  // a ModalState reader of the live stream
inline constexpr const char* kStateBatch = "dsim.state_batch";      // ModalStateBatch
inline constexpr const char* kNodeTiming = "dsim.node_timing";      // NodeTiming
inline constexpr const char* kSensorStream = "dsim.sensor_stream";  // SensorSample, PredictedPose
inline constexpr const char* kEventLog =
    "dsim.event_log";                                    // Ownership, PredictionEvent, SoundEvent
inline constexpr const char* kCommand = "dsim.command";  // Command

// Topic names (= type names).
inline constexpr const char* kObjectSpec = "ObjectSpec";
inline constexpr const char* kModalState = "ModalState";
inline constexpr const char* kModalStateBatch = "ModalStateBatch";
inline constexpr const char* kNodeTimingTopic = "NodeTiming";
inline constexpr const char* kOwnership = "Ownership";
inline constexpr const char* kCommandTopic = "Command";
inline constexpr const char* kSensorSample = "SensorSample";
inline constexpr const char* kPredictedPose = "PredictedPose";
inline constexpr const char* kPredictionEvent = "PredictionEvent";
inline constexpr const char* kSoundEvent = "SoundEvent";

struct TopicInfo {
  const char* name;  // DDS topic name, e.g. "ModalState"
  const char* type;  // IDL struct in module dsim, e.g. "ModalState" (full name dsim::ModalState)
  const char*
      qos_profile;  // writer and reader profile of idl/dsim_qos.xml, e.g. "dsim.state_stream"
  // The type's IDL flattened into one self-contained text: its file with every #include replaced
  // by the included file (each once), as an OMG IDL schema for tools that decode CDR themselves.
  const char* schema_idl;
  // The roles (launch_scripts/make_certs.sh) whose processes write and read the topic,
  // space-separated. Roles granted every topic (replay writes all, viewer and operator read
  // all) are not listed.
  const char* publishers;
  const char* subscribers;
  // Whether recorders and bridges take the topic when no topics are named. ModalStateBatch
  // is not taken: it carries the same states as ModalState, for the sim_nodes.
  bool by_default = true;
};

// Every topic, in the order of the IDL files (ObjectSpec, ModalState, ModalStateBatch, NodeTiming,
// Ownership, Command, SensorSample, PredictedPose, PredictionEvent, SoundEvent).
const std::vector<TopicInfo>& All();

// The topic of that name, or nullptr.
const TopicInfo* Find(const std::string& name);

// The topic of that name; throws std::invalid_argument naming the known topics otherwise.
const TopicInfo& Get(const std::string& name);

// "ObjectSpec, ModalState, ..." for messages.
std::string Names();

// A SoundEvent's cancel_reason by name (CANCEL_* of idl/SoundEvent.idl: "braking",
// "not_reaching", "late_arrival"); "none" for a scheduled sound's 0, "unknown N" otherwise.
std::string CancelReasonName(uint32_t code);

}  // namespace dsim::topics
