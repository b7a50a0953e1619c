#include "cli/echo_command.h"

#include <CommandPubSubTypes.h>
#include <ModalStatePubSubTypes.h>
#include <NodeTimingPubSubTypes.h>
#include <ObjectSpecPubSubTypes.h>
#include <OwnershipPubSubTypes.h>
#include <PredictedPosePubSubTypes.h>
#include <PredictionEventPubSubTypes.h>
#include <SensorSamplePubSubTypes.h>
#include <SoundEventPubSubTypes.h>

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <iostream>
#include <mutex>
#include <thread>

#include "common/json_util.h"
#include "sim_node/dds/participant.h"
#include "wire/predictor_wire.h"
#include "wire/wire_json.h"

namespace dsim {
namespace {

template <class T, class PubSub>
int Echo(const EchoOptions& o, const std::string& profile, const std::atomic<bool>& stop) {
  dds::DataAvailable
      notify;  // declared first: it must outlive the participant whose reader calls it
  dds::Participant p(o.domain, "dsim.echo", dds::ResolveQosFile(o.qos_file), nullptr, o.discovery);
  auto* reader = p.CreateReader(p.GetTopic<PubSub>(o.topic), profile, &notify);
  int64_t printed = 0;
  const auto deadline =
      std::chrono::steady_clock::now() + std::chrono::duration<double>(o.timeout_s);
  T sample;
  eprosima::fastdds::dds::SampleInfo info;
  while (!stop && (o.count <= 0 || printed < o.count)) {
    if (o.timeout_s > 0 && std::chrono::steady_clock::now() > deadline) break;
    notify.Wait(0.05);
    while ((o.count <= 0 || printed < o.count) &&
           reader->take_next_sample(&sample, &info) ==
               eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK) {
      if (!info.valid_data) continue;
      std::cout << DumpJsonLine(dds::ToJson(sample)) << '\n';
      ++printed;
    }
    std::cout.flush();
  }
  if (o.count > 0 && printed < o.count) {
    std::fprintf(stderr, "dsim echo: %lld of %lld samples of %s before the timeout\n",
                 static_cast<long long>(printed), static_cast<long long>(o.count), o.topic.c_str());
    return 1;
  }
  return 0;
}

}  // namespace

const std::vector<std::string>& EchoTopics() {
  static const std::vector<std::string> topics = {
      "ObjectSpec",   "ModalState",    "NodeTiming",      "Ownership", "Command",
      "SensorSample", "PredictedPose", "PredictionEvent", "SoundEvent"};
  return topics;
}

int RunEcho(const EchoOptions& o, const std::atomic<bool>& stop) {
  if (o.topic == "ObjectSpec")
    return Echo<ObjectSpec, ObjectSpecPubSubType>(o, dds::qos::kStateStream, stop);
  if (o.topic == "ModalState")
    return Echo<ModalState, ModalStatePubSubType>(o, dds::qos::kStateStream, stop);
  if (o.topic == "NodeTiming")
    return Echo<NodeTiming, NodeTimingPubSubType>(o, dds::qos::kNodeTiming, stop);
  if (o.topic == "Ownership")
    return Echo<Ownership, OwnershipPubSubType>(o, dds::qos::kEventLog, stop);
  if (o.topic == "Command") return Echo<Command, CommandPubSubType>(o, dds::qos::kCommand, stop);
  if (o.topic == "SensorSample")
    return Echo<SensorSample, SensorSamplePubSubType>(o, dds::qos::kSensorStream, stop);
  if (o.topic == "PredictedPose")
    return Echo<PredictedPose, PredictedPosePubSubType>(o, dds::qos::kSensorStream, stop);
  if (o.topic == "PredictionEvent")
    return Echo<PredictionEvent, PredictionEventPubSubType>(o, dds::qos::kEventLog, stop);
  if (o.topic == "SoundEvent")
    return Echo<SoundEvent, SoundEventPubSubType>(o, dds::qos::kEventLog, stop);
  throw std::invalid_argument("unknown topic " + o.topic);
}

}  // namespace dsim
