// The node's participant, readers and writers, and who wrote a sample.
#include "sim_node/dds/endpoints.h"

#include <CommandPubSubTypes.h>
#include <ModalStateBatchPubSubTypes.h>
#include <ModalStatePubSubTypes.h>
#include <NodeTimingPubSubTypes.h>
#include <ObjectSpecPubSubTypes.h>
#include <OwnershipPubSubTypes.h>
#include <PredictedPosePubSubTypes.h>
#include <PredictionEventPubSubTypes.h>
#include <SoundEventPubSubTypes.h>

#include "common/cpu_clock.h"
#include "idl/topics.h"
#include "sim_node/dds/sim_node_impl.h"

namespace dsim {

// The participant and every reader and writer of this node. Called again, with a new
// participant, when the node joins anew after a freeze (RejoinAnew).
void SimNode::Impl::OpenDds() {
  io.Open(
      {me, opt.domain, opt.qos_file, opt.discovery, music->has_sticks(), music->has_instruments()});
}

void NodeEndpoints::Open(const EndpointsConfig& c) {
  const std::string qos = dds::ResolveQosFile(c.qos_file);
  participant = std::make_unique<dds::Participant>(
      c.domain, "sim_node." + std::to_string(c.node_id), qos, nullptr, c.discovery, faults);
  auto* spec_t = participant->GetTopic<ObjectSpecPubSubType>(topics::kObjectSpec);
  auto* state_t = participant->GetTopic<ModalStatePubSubType>(topics::kModalState);
  auto* batch_t = participant->GetTopic<ModalStateBatchPubSubType>(topics::kModalStateBatch);
  auto* timing_t = participant->GetTopic<NodeTimingPubSubType>(topics::kNodeTimingTopic);
  auto* own_t = participant->GetTopic<OwnershipPubSubType>(topics::kOwnership);
  spec_w = participant->CreateWriter<ObjectSpecPubSubType>(topics::kObjectSpec,
                                                           dds::qos::kStateStream, written);
  state_w = participant->CreateWriter<ModalStatePubSubType>(topics::kModalState,
                                                            dds::qos::kStateStream, written);
  batch_w = participant->CreateWriter<ModalStateBatchPubSubType>(topics::kModalStateBatch,
                                                                 dds::qos::kStateBatch, written);
  timing_w = participant->CreateWriter<NodeTimingPubSubType>(topics::kNodeTimingTopic,
                                                             dds::qos::kNodeTiming, written);
  own_w = participant->CreateWriter<OwnershipPubSubType>(topics::kOwnership, dds::qos::kEventLog,
                                                         written);
  // No listener on the per-object state stream: a listener call per sample costs ~10 us in
  // Fast DDS 2.9, milliseconds per step for hundreds of objects; the joining reader is polled.
  // A peer's batch is one sample per step: its arrival wakes a lock-step wait at once.
  spec_r = KeyedReader(spec_t, dds::qos::kStateStream, nullptr);
  state_r = KeyedReader(state_t, dds::qos::kStateStream, nullptr);
  batch_r = KeyedReader(batch_t, dds::qos::kStateBatch, &wake);
  // The peers' NodeTiming is read best effort (its writer stays reliable, for any other reader
  // that asks for it): a node writes it at least every 50 ms and the next replaces a lost one,
  // where a reliable reader acknowledges every sample of every peer. On 8 machines of 0.2 core
  // Fast DDS's threads took 3.7-7.0 ms of CPU per world step so, against 5.3-7.3 with reliable
  // readers (docs/benchmarks.md). Liveliness, the crash signal, is the writer's, for either.
  timing_r = KeyedReader(timing_t, dds::qos::kNodeTiming, &wake, /*best_effort=*/true);
  own_r = KeyedReader(own_t, dds::qos::kEventLog, &wake);
  cmd_r = participant->CreateReader(participant->GetTopic<CommandPubSubType>(topics::kCommandTopic),
                                    dds::qos::kCommand, &wake);
  if (!c.poses) return;
  pose_r = participant->CreateReader(
      participant->GetTopic<PredictedPosePubSubType>(topics::kPredictedPose),
      dds::qos::kSensorStream, &wake);
  if (!c.sounds) return;
  alarm_r = participant->CreateReader(
      participant->GetTopic<PredictionEventPubSubType>(topics::kPredictionEvent),
      dds::qos::kEventLog, &wake);
  sound_w = participant->CreateWriter<SoundEventPubSubType>(topics::kSoundEvent,
                                                            dds::qos::kEventLog, written);
}

// A reader of a keyed topic that asks its writers for the key hash in every DATA (inline QoS;
// the profile's QoS otherwise). Fast DDS 2.9 writers send it only to readers that expect inline
// QoS; without it the reader's receive thread deserializes every sample to compute its key
// (a whole batch of a hundred states, before the take deserializes it again).
NodeEndpoints::DataReader* NodeEndpoints::KeyedReader(eprosima::fastdds::dds::Topic* topic,
                                                      const std::string& profile,
                                                      eprosima::fastdds::dds::DataReaderListener* l,
                                                      bool best_effort) {
  eprosima::fastdds::dds::DataReaderQos q = participant->ReaderQos(profile);
  q.expects_inline_qos(true);
  if (best_effort) q.reliability().kind = eprosima::fastdds::dds::BEST_EFFORT_RELIABILITY_QOS;
  return participant->CreateReader(topic, q, l);
}

void NodeEndpoints::Close() {
  // The writers keep their topics and counters: a call until OpenDds is counted as failed.
  spec_w.Reset();
  state_w.Reset();
  batch_w.Reset();
  timing_w.Reset();
  own_w.Reset();
  sound_w.Reset();
  spec_r = state_r = batch_r = timing_r = own_r = cmd_r = pose_r = alarm_r = nullptr;
  participant.reset();
  writer_to_node.clear();
}

// Samples of this participant's own writers also reach its readers; skip them.
bool NodeEndpoints::FromMe(const SampleInfo& info) const {
  return info.sample_identity.writer_guid().guidPrefix == participant->get()->guid().guidPrefix;
}

// The writer's participant as text: its GUID prefix, 12 bytes in hex separated by dots (as
// Fast DDS prints it). Formatted by hand: called for every state received.
std::string NodeEndpoints::ParticipantOf(const SampleInfo& info) {
  static constexpr char kHex[] = "0123456789abcdef";
  const auto& prefix = info.sample_identity.writer_guid().guidPrefix;
  std::string s;
  s.reserve(3 * prefix.size);
  for (size_t k = 0; k < prefix.size; ++k) {
    if (k) s += '.';
    s += kHex[prefix.value[k] >> 4];
    s += kHex[prefix.value[k] & 0xf];
  }
  return s;
}

// Once the node runs it reads its peers' batches only (see dsim.state_batch in the profiles):
// the joining reader goes once every live peer that owns objects has been heard through the
// batch reader (discovery matches the two readers at different times, through a discovery
// server hundreds of milliseconds apart; until then the joining reader carries the states).
void SimNode::Impl::MaybeDropJoinReader() {
  if (!io.state_r) return;
  for (const auto& [id, p] : agent.members.peers()) {
    if (p.seen && p.alive && !p.leaving && p.objects > 0 && !p.live_states) return;
  }
  ProcessStates();
  io.DropJoinReader();
}

void NodeEndpoints::DropJoinReader() {
  if (!state_r) return;
  participant->DeleteReader(state_r);
  state_r = nullptr;
}

namespace {
template <class W>
int32_t MatchedReaders(const W& w) {
  eprosima::fastdds::dds::PublicationMatchedStatus status;
  if (!w || w.get()->get_publication_matched_status(status) !=
                eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK)
    return 0;
  return status.current_count;
}
}  // namespace

int32_t NodeEndpoints::StateReaders() const { return MatchedReaders(state_w); }
int32_t NodeEndpoints::TimingReaders() const { return MatchedReaders(timing_w); }

// Whether a peer may be held at its gate by the step this node's peers know it completed:
// the NodeTiming's, or one less than its latest batch's. A peer P at step c_P waits while c_P
// + 1 - known > B; the step this node knows of it, k_P (from its latest batch, or its
// NodeTiming), is at least c_P - 1 (a peer waiting at a step's start has not written that
// step's batch). Publishing the step completed now frees it where known + B <= c_P <
// completed + B.
bool SimNode::Impl::PeerMayWaitForMe(bool trust_batch) const {
  const int64_t completed = completed_step;
  int64_t known = timing_written ? static_cast<int64_t>(last_timing.step()) : -1;
  if (trust_batch && batch_step > 0) known = std::max(known, batch_step - 1);
  if (known >= completed) return false;
  const int64_t b = agent.gate.bound();
  for (const auto& [id, p] : agent.members.peers()) {
    if (!p.seen || !p.alive || p.leaving) continue;
    const int64_t k = static_cast<int64_t>(p.step);
    if (k + 1 >= known + b && k < completed + b) return true;
  }
  return false;
}

void SimNode::Impl::TellStep() {
  const double cpu0 = ThreadCpuS();
  PublishTiming();
  cpu_parts.publish += ThreadCpuS() - cpu0;
}

// The batch is best effort: where the batch of this step is lost to a peer, that peer may wait
// for the step it tells until the next NodeTiming. A wait at the gate that lasts kRetellS tells
// the completed step again on NodeTiming, where a peer may wait for it. The peers read that
// best effort too: where both are lost, a wait that goes on tells it again within 0.1 s
// (WaitStep), and the next step's batch tells the next.
void SimNode::Impl::WaitAtGate(double* waited) {
  const auto t0 = Clock::now();
  while (!stop && !GateOpen()) {
    if (agent.running && Since(t0) >= kRetellS && PeerMayWaitForMe(false)) TellStep();
    WaitStep(waited);
  }
}

void SimNode::Impl::WaitStep(double* waited, double timeout_s) {
  const auto t0 = Clock::now();
  // A node about to wait tells its peers the step it completed where one of them may be
  // waiting for exactly that step and its batches have not told it (MaybePublishTiming): at the
  // gate of bounded asynchrony only where this step wrote no batch; lock-step's gate, a pause
  // and a hand-over wait at a step's start, before its batch.
  if (agent.running && PeerMayWaitForMe()) TellStep();
  io.wake.Wait(timeout_s);
  ProcessIncoming();
  // A subscriber that matches ModalState while the world waits (paused, at the step gate)
  // gets every state now, not at the next step.
  if (agent.running && io.StateReaders() > state_readers) PublishOwnedStates(true);
  if (std::chrono::duration<double>(Clock::now() - last_timing_publish).count() > 0.1)
    PublishTiming();
  *waited += Since(t0);
}

}  // namespace dsim
