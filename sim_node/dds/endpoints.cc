// The node's participant, readers and writers, and who wrote a sample.
#include <CommandPubSubTypes.h>
#include <ModalStatePubSubTypes.h>
#include <NodeTimingPubSubTypes.h>
#include <ObjectSpecPubSubTypes.h>
#include <OwnershipPubSubTypes.h>
#include <PredictedPosePubSubTypes.h>
#include <PredictionEventPubSubTypes.h>
#include <SoundEventPubSubTypes.h>

#include <sstream>

#include "idl/topics.h"
#include "sim_node/dds/sim_node_impl.h"

namespace dsim {

// The participant and every reader and writer of this node. Called again, with a new
// participant, when the node joins anew after a freeze (RejoinAfterFreeze).
void SimNode::Impl::OpenDds() {
  const std::string qos = dds::ResolveQosFile(opt.qos_file);
  dds::DiscoveryOptions discovery{opt.peers, opt.discovery_server, opt.identity_dir};
  participant = std::make_unique<dds::Participant>(opt.domain, "sim_node." + std::to_string(me),
                                                   qos, nullptr, discovery, faults);
  auto* spec_t = participant->GetTopic<ObjectSpecPubSubType>(topics::kObjectSpec);
  auto* state_t = participant->GetTopic<ModalStatePubSubType>(topics::kModalState);
  auto* timing_t = participant->GetTopic<NodeTimingPubSubType>(topics::kNodeTimingTopic);
  auto* own_t = participant->GetTopic<OwnershipPubSubType>(topics::kOwnership);
  spec_w = participant->CreateWriter(spec_t, dds::qos::kStateStream);
  state_w = participant->CreateWriter(state_t, dds::qos::kStateStream);
  timing_w = participant->CreateWriter(timing_t, dds::qos::kNodeTiming);
  own_w = participant->CreateWriter(own_t, dds::qos::kEventLog);
  // No listener on the state stream: a listener call per sample costs ~10 us in Fast DDS
  // 2.9, milliseconds per step for hundreds of objects. States are polled; waits on them
  // use a short timeout.
  spec_r = participant->CreateReader(spec_t, dds::qos::kStateStream, nullptr);
  state_r = participant->CreateReader(state_t, dds::qos::kStateStream, nullptr);
  live_r = participant->CreateReader(state_t, dds::qos::kStateLive, nullptr);
  timing_r = participant->CreateReader(timing_t, dds::qos::kNodeTiming, &wake);
  own_r = participant->CreateReader(own_t, dds::qos::kEventLog, &wake);
  cmd_r = participant->CreateReader(participant->GetTopic<CommandPubSubType>(topics::kCommandTopic),
                                    dds::qos::kCommand, &wake);
  if (stick_of.empty()) return;
  pose_r = participant->CreateReader(
      participant->GetTopic<PredictedPosePubSubType>(topics::kPredictedPose),
      dds::qos::kSensorStream, &wake);
  if (instrument_of.empty()) return;
  alarm_r = participant->CreateReader(
      participant->GetTopic<PredictionEventPubSubType>(topics::kPredictionEvent),
      dds::qos::kEventLog, &wake);
  sound_w = participant->CreateWriter(
      participant->GetTopic<SoundEventPubSubType>(topics::kSoundEvent), dds::qos::kEventLog);
}

void SimNode::Impl::CloseDds() {
  spec_w = state_w = timing_w = own_w = sound_w = nullptr;
  spec_r = state_r = live_r = timing_r = own_r = cmd_r = pose_r = alarm_r = nullptr;
  participant.reset();
  writer_to_node.clear();
}

// Samples of this participant's own writers also reach its readers; skip them.
bool SimNode::Impl::FromMe(const SampleInfo& info) const {
  return info.sample_identity.writer_guid().guidPrefix == participant->get()->guid().guidPrefix;
}

std::string SimNode::Impl::ParticipantOf(const SampleInfo& info) {
  std::ostringstream os;
  os << info.sample_identity.writer_guid().guidPrefix;
  return os.str();
}

// Once the node runs it reads states best-effort only (see dsim.state_live in the profiles):
// the joining reader goes once every live peer that owns objects has been heard through the
// live reader (discovery matches the two readers at different times, through a discovery
// server hundreds of milliseconds apart; until then the joining reader carries the states).
void SimNode::Impl::MaybeDropJoinReader() {
  if (!state_r) return;
  for (const auto& [id, p] : members.peers()) {
    if (p.seen && p.alive && !p.leaving && p.objects > 0 && !p.live_states) return;
  }
  ProcessStates();
  participant->DeleteReader(state_r);
  state_r = nullptr;
}

void SimNode::Impl::WaitStep(double* waited, double timeout_s) {
  const auto t0 = Clock::now();
  wake.WaitFor(timeout_s);
  ProcessIncoming();
  if (std::chrono::duration<double>(Clock::now() - last_timing_publish).count() > 0.1)
    PublishTiming();
  *waited += Since(t0);
}

}  // namespace dsim
