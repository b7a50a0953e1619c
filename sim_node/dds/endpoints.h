#pragma once
// NodeEndpoints: a sim_node's participant, its readers and writers, and who wrote a sample.
// Opened when the node starts and again, with a new participant, when it joins anew after a
// freeze; closed when it leaves. Every write, dispose and unregister is checked and counted in
// `written` (samples and bytes by topic, failures by kind, for the metrics) across the
// participants the node has; a failure is logged once per kind, never thrown: the protocol
// recovers as from a lost sample (the next state, the peers' time-outs). What the transports
// delayed and dropped under fault injection is counted in `faults`, one set of counters for
// every participant of the node (several nodes in one process each count their own).
// Private to sim_node/dds: it includes Fast DDS and the generated IDL types.
#include <CommandPubSubTypes.h>
#include <ModalStateBatchPubSubTypes.h>
#include <ModalStatePubSubTypes.h>
#include <NodeTimingPubSubTypes.h>
#include <ObjectSpecPubSubTypes.h>
#include <OwnershipPubSubTypes.h>
#include <SoundEventPubSubTypes.h>

#include <cstdint>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <map>
#include <memory>
#include <string>

#include "dds/fault_injection.h"
#include "dds/participant.h"
#include "dds/writer.h"
#include "sim_node/dds/wake.h"

namespace dsim {

// Where the node's participant lives and which of the optional endpoints it needs.
struct EndpointsConfig {
  uint32_t node_id = 0;
  int domain = 0;
  std::string qos_file;  // "" : the shipped profiles
  dds::DiscoveryOptions discovery;
  bool poses = false;   // PredictedPose: the scene binds sensors to sticks
  bool sounds = false;  // PredictionEvent and SoundEvent: the scene has instruments
};

struct NodeEndpoints {
  using DataReader = eprosima::fastdds::dds::DataReader;
  using SampleInfo = eprosima::fastdds::dds::SampleInfo;

  explicit NodeEndpoints(uint32_t node_id)
      : written(std::make_shared<dds::WriteCounters>("sim_node " + std::to_string(node_id))) {}
  // The participant (and its readers, whose listener is `wake`) goes first: DDS threads may
  // still call the listener while peers leave at the same moment.
  ~NodeEndpoints() { participant.reset(); }
  NodeEndpoints(const NodeEndpoints&) = delete;
  NodeEndpoints& operator=(const NodeEndpoints&) = delete;

  // A new participant and every reader and writer (throws dds::DdsError where DDS refuses).
  void Open(const EndpointsConfig& c);
  // Drops the participant and every endpoint. The writers keep their topics and counters: a
  // write until Open is counted as failed.
  void Close();
  bool open() const { return participant != nullptr; }
  // Samples of this participant's own writers also reach its readers.
  bool FromMe(const SampleInfo& info) const;
  // The writer's participant as text: its GUID prefix, 12 bytes in hex separated by dots (as
  // Fast DDS prints it).
  static std::string ParticipantOf(const SampleInfo& info);
  // The readers ModalState's writer is matched with now (its own participant's included).
  int32_t StateReaders() const;
  // The readers NodeTiming's writer is matched with now (its own participant's included).
  int32_t TimingReaders() const;
  // Deletes the joining reader of per-object states (state_r).
  void DropJoinReader();
  // A reader of a keyed topic with the profile's QoS, its writers asked for the key hash;
  // best effort where `best_effort`.
  DataReader* KeyedReader(eprosima::fastdds::dds::Topic* topic, const std::string& profile,
                          eprosima::fastdds::dds::DataReaderListener* l, bool best_effort = false);

  std::unique_ptr<dds::Participant> participant;
  WakeListener wake;
  std::shared_ptr<dds::WriteCounters> written;
  std::shared_ptr<dds::FaultCounters> faults = std::make_shared<dds::FaultCounters>();
  dds::Writer<ObjectSpec> spec_w;
  dds::Writer<ModalState> state_w;       // per object: for every other subscriber
  dds::Writer<ModalStateBatch> batch_w;  // the step's states to the other sim_nodes
  dds::Writer<NodeTiming> timing_w;
  dds::Writer<Ownership> own_w;
  dds::Writer<SoundEvent> sound_w;
  DataReader* spec_r = nullptr;   // reliable, transient-local: objects added to a running world
  DataReader* state_r = nullptr;  // reliable, transient-local: joining; deleted once running
  DataReader* batch_r = nullptr;  // best-effort ModalStateBatch: the running node's state stream
  DataReader* timing_r = nullptr;
  DataReader* own_r = nullptr;
  DataReader* cmd_r = nullptr;
  DataReader* pose_r = nullptr;   // PredictedPose, where the scene binds sensors to sticks
  DataReader* alarm_r = nullptr;  // PredictionEvent, where it has instruments
  // NodeTiming writers -> their nodes, for lost liveliness.
  std::map<eprosima::fastdds::dds::InstanceHandle_t, uint32_t> writer_to_node;
};

}  // namespace dsim
