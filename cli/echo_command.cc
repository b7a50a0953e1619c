#include "cli/echo_command.h"

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <iostream>
#include <mutex>
#include <thread>

#include "common/json_util.h"
#include "dds/participant.h"
#include "idl/topic_types.h"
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
      std::cout << DumpJsonLine(wire::ToJson(sample)) << '\n';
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
  static const std::vector<std::string> names = [] {
    std::vector<std::string> n;
    for (const topics::TopicInfo& t : topics::All()) n.push_back(t.name);
    return n;
  }();
  return names;
}

int RunEcho(const EchoOptions& o, const std::atomic<bool>& stop) {
  return topics::WithTopicType(o.topic, [&](auto type) {
    using Type = decltype(type);
    return Echo<typename Type::Data, typename Type::PubSubType>(o, topics::Get(o.topic).qos_profile,
                                                                stop);
  });
}

}  // namespace dsim
