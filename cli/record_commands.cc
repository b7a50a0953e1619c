#include "cli/record_commands.h"

#include <fastdds/rtps/common/SerializedPayload.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <sstream>
#include <thread>

#include "cli/echo_command.h"
#include "common/json_util.h"
#include "common/realtime.h"
#include "dds/participant.h"
#include "dds/writer.h"
#include "idl/topic_types.h"
#include "record/recording.h"

namespace dsim {
namespace {

using eprosima::fastdds::dds::DataReader;
using eprosima::fastrtps::rtps::SerializedPayload_t;
using eprosima::fastrtps::types::ReturnCode_t;

std::string GuidText(const eprosima::fastrtps::rtps::GUID_t& g) {
  std::ostringstream os;
  os << g;
  return os.str();
}

// One topic, type-erased: reads samples into serialized messages, or writes them back.
class TopicIo {
 public:
  TopicIo(std::string name, std::string profile)
      : name_(std::move(name)), profile_(std::move(profile)) {}
  virtual ~TopicIo() = default;
  const std::string& name() const { return name_; }
  const std::string& profile() const { return profile_; }
  virtual std::string type_name() const = 0;
  // A reader that keeps up to 1000 samples per instance: a recorder polls, and the keep-last-1
  // readers of the running nodes would drop all but the newest state between two polls.
  virtual void OpenReader(dds::Participant& p, dds::DataAvailable* notify) = 0;
  virtual void Drain(std::vector<RecordedMessage>* out) = 0;
  // Its writes are counted in `counters`.
  virtual void OpenWriter(dds::Participant& p, std::shared_ptr<dds::WriteCounters> counters) = 0;
  enum class Written { kYes, kUndecodable, kFailed };
  // kUndecodable when the payload does not decode as this topic's type; kFailed (counted)
  // when the sample was not written.
  virtual Written Write(const std::vector<uint8_t>& data) = 0;
  // Waits up to timeout_s until every matched reader has acknowledged what was written
  // (at once for a best-effort writer); false on time-out.
  virtual bool WaitForAcknowledgments(double timeout_s) = 0;

 protected:
  std::string name_, profile_;
};

template <class T, class PubSub>
class TypedTopicIo : public TopicIo {
 public:
  using TopicIo::TopicIo;
  std::string type_name() const override { return PubSub().getName(); }

  void OpenReader(dds::Participant& p, dds::DataAvailable* notify) override {
    auto qos = p.ReaderQos(profile_);
    if (qos.history().kind == eprosima::fastdds::dds::KEEP_LAST_HISTORY_QOS)
      qos.history().depth = 1000;
    qos.resource_limits().max_samples_per_instance = 1000;
    qos.resource_limits().max_instances = 4096;
    qos.resource_limits().max_samples = 1000 * 4096;  // a bound, allocated as samples come
    reader_ = p.CreateReader(p.GetTopic<PubSub>(name_), qos, notify);
  }

  void Drain(std::vector<RecordedMessage>* out) override {
    T sample;
    eprosima::fastdds::dds::SampleInfo info;
    while (reader_->take_next_sample(&sample, &info) == ReturnCode_t::RETCODE_OK) {
      if (!info.valid_data) continue;
      SerializedPayload_t payload(type_.getSerializedSizeProvider(&sample)());
      if (!type_.serialize(&sample, &payload)) continue;
      RecordedMessage m;
      m.topic = name_;
      m.timestamp_ns = RealtimeNowNs();
      m.source_timestamp_ns = info.source_timestamp.to_ns();
      m.writer = GuidText(info.sample_identity.writer_guid());
      m.data.assign(payload.data, payload.data + payload.length);
      out->push_back(std::move(m));
    }
  }

  // The topic's profile, with room for 100 samples per instance: a replay faster than the
  // run writes an object's states closer together than the keep-last-1 writers of the nodes
  // do, and a state not yet acknowledged must not be replaced by the next one.
  void OpenWriter(dds::Participant& p, std::shared_ptr<dds::WriteCounters> counters) override {
    auto qos = p.WriterQos(profile_);
    if (qos.history().kind == eprosima::fastdds::dds::KEEP_LAST_HISTORY_QOS) {
      qos.history().depth = 100;
      qos.resource_limits().max_samples_per_instance = 100;
      qos.resource_limits().max_instances = 4096;
      qos.resource_limits().max_samples = 100 * 4096;
    }
    writer_ = p.CreateWriter<PubSub>(name_, qos, std::move(counters));
  }

  Written Write(const std::vector<uint8_t>& data) override {
    SerializedPayload_t payload(static_cast<uint32_t>(data.size()));
    std::copy(data.begin(), data.end(), payload.data);
    payload.length = static_cast<uint32_t>(data.size());
    T sample;
    if (!type_.deserialize(&payload, &sample)) return Written::kUndecodable;
    return writer_.Write(sample) ? Written::kYes : Written::kFailed;
  }

  // Not through the Writer: a time-out is reported by the caller, not counted as a failure.
  bool WaitForAcknowledgments(double timeout_s) override {
    return writer_.get()->wait_for_acknowledgments(eprosima::fastrtps::Duration_t(timeout_s)) ==
           ReturnCode_t::RETCODE_OK;
  }

 private:
  dds::GuardedType<PubSub> type_;
  DataReader* reader_ = nullptr;
  dds::Writer<T> writer_;
};

std::unique_ptr<TopicIo> MakeTopicIo(const std::string& t) {
  return topics::WithTopicType(t, [&](auto type) -> std::unique_ptr<TopicIo> {
    using Type = decltype(type);
    return std::make_unique<TypedTopicIo<typename Type::Data, typename Type::PubSubType>>(
        t, topics::Get(t).qos_profile);
  });
}

std::vector<std::string> TopicsOrAll(const std::vector<std::string>& topics) {
  for (const auto& t : topics) {
    const auto& all = EchoTopics();
    if (std::find(all.begin(), all.end(), t) == all.end())
      throw std::invalid_argument("unknown topic " + t);
  }
  if (!topics.empty()) return topics;
  std::vector<std::string> defaults;
  for (const topics::TopicInfo& t : topics::All()) {
    if (t.by_default) defaults.push_back(t.name);
  }
  return defaults;
}

}  // namespace

int RunRecord(const RecordOptions& o, const std::atomic<bool>& stop) {
  const std::vector<std::string> names = TopicsOrAll(o.topics);
  RecordingOptions format;
  if (!o.compression.empty()) {
    if (FormatForPath(o.out) != RecordingFormat::kMcap) {
      throw RecordError("--compression applies to MCAP recordings (.mcap), not " + o.out);
    }
    format.compression = ParseMcapCompression(o.compression);
  }
  const auto out = CreateRecording(
      o.out,
      {{"domain", std::to_string(o.domain)}, {"started_ns", std::to_string(RealtimeNowNs())}},
      format);
  dds::DataAvailable notify;  // declared before the participant, whose readers call it
  dds::Participant p(o.domain, "dsim.record", dds::ResolveQosFile(o.qos_file), nullptr,
                     o.discovery);
  std::vector<std::unique_ptr<TopicIo>> topics;
  for (const auto& n : names) {
    topics.push_back(MakeTopicIo(n));
    const topics::TopicInfo* info = topics::Find(n);
    out->AddTopic(
        {n, topics.back()->type_name(), topics.back()->profile(), info ? info->schema_idl : ""});
    topics.back()->OpenReader(p, &notify);
  }
  // Once every reader exists: what is published from here on is recorded (a script may wait
  // for this line before it starts the publishers).
  std::fprintf(stderr, "dsim record: recording %zu topics to %s\n", topics.size(), o.out.c_str());
  const auto start = std::chrono::steady_clock::now();
  auto elapsed = [&] {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  };
  double last_flush = 0, last_progress = 0;
  std::vector<RecordedMessage> batch;
  auto drain = [&] {
    for (auto& t : topics) t->Drain(&batch);
    for (const auto& m : batch) out->Append(m);
    batch.clear();
  };
  while (!stop && (o.duration_s <= 0 || elapsed() < o.duration_s)) {
    notify.Wait(0.02);
    drain();
    if (elapsed() - last_flush > 0.5) {
      out->Flush();
      last_flush = elapsed();
    }
    if (elapsed() - last_progress >= 5) {
      last_progress = elapsed();
      std::fprintf(stderr, "dsim record: %lld samples in %.0f s\n",
                   static_cast<long long>(out->written()), last_progress);
    }
  }
  drain();
  out->Close();
  std::fprintf(stderr, "dsim record: %lld samples of %zu topics in %.1f s to %s\n",
               static_cast<long long>(out->written()), topics.size(), elapsed(), o.out.c_str());
  return 0;
}

int RunReplay(const ReplayOptions& o, const std::atomic<bool>& stop) {
  if (!(o.rate > 0)) throw std::invalid_argument("--rate must be > 0");
  const auto in = OpenRecording(o.file);
  const std::map<std::string, std::string> recorded = in->Topics();
  const std::vector<std::string> names =
      o.topics.empty() ? std::vector<std::string>() : TopicsOrAll(o.topics);
  dds::Participant p(o.domain, "dsim.replay", dds::ResolveQosFile(o.qos_file), nullptr,
                     o.discovery);
  auto written = std::make_shared<dds::WriteCounters>("dsim replay");
  std::map<std::string, std::unique_ptr<TopicIo>> topics;
  for (const auto& [name, type] : recorded) {
    if (!names.empty() && std::find(names.begin(), names.end(), name) == names.end()) continue;
    auto io = MakeTopicIo(name);
    if (io->type_name() != type) {
      throw RecordError(o.file + ": topic " + name + " was recorded as " + type +
                        ", this build has " + io->type_name());
    }
    io->OpenWriter(p, written);
    topics[name] = std::move(io);
  }
  // Subscribers need a moment to match the new writers before the first sample goes out.
  std::this_thread::sleep_for(std::chrono::milliseconds(500));
  int64_t sent = 0, undecodable = 0;
  int64_t first_ns = -1;
  const auto start = std::chrono::steady_clock::now();
  double last_progress = 0;
  in->ForEach(names, [&](const RecordedMessage& m) {
    if (stop) return false;
    if (first_ns < 0) first_ns = m.timestamp_ns;
    const double due_s = static_cast<double>(m.timestamp_ns - first_ns) * 1e-9 / o.rate;
    std::this_thread::sleep_until(start +
                                  std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                      std::chrono::duration<double>(due_s)));
    auto it = topics.find(m.topic);
    if (it == topics.end()) return true;
    const TopicIo::Written w = it->second->Write(m.data);
    if (w == TopicIo::Written::kFailed) return true;  // counted in `written`
    if (w == TopicIo::Written::kUndecodable) {
      if (undecodable++ == 0)
        std::fprintf(stderr, "dsim replay: a %s sample does not decode; skipped\n",
                     m.topic.c_str());
      return true;
    }
    ++sent;
    if (due_s - last_progress >= 5) {
      last_progress = due_s;
      std::fprintf(stderr, "dsim replay: %lld samples, %.0f s of the recording\n",
                   static_cast<long long>(sent), due_s * o.rate);
    }
    return true;
  });
  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  for (const auto& problem : in->Problems())
    std::fprintf(stderr, "dsim replay: %s: %s\n", o.file.c_str(), problem.c_str());
  // Reliable samples still on their way go out before the writers do (up to 5 s in all).
  const auto ack_deadline = std::chrono::steady_clock::now() + std::chrono::seconds(5);
  for (auto& [name, io] : topics) {
    const double left =
        std::chrono::duration<double>(ack_deadline - std::chrono::steady_clock::now()).count();
    if (!io->WaitForAcknowledgments(std::max(left, 0.0)))
      std::fprintf(stderr, "dsim replay: %s: not every reader acknowledged within 5 s\n",
                   name.c_str());
  }
  const nlohmann::json j = {{"sent", sent},
                            {"undecodable", undecodable},
                            {"wall_s", wall},
                            {"rate", o.rate},
                            {"write_failures", written->failures()}};  // by operation and topic
  if (o.json) {
    std::cout << DumpJsonLine(j) << std::endl;
  } else {
    std::fprintf(stderr, "dsim replay: %lld samples in %.2f s (rate %g)\n",
                 static_cast<long long>(sent), wall, o.rate);
  }
  return undecodable > 0 ? 1 : 0;
}

int RunInfo(const std::string& file, bool json) {
  const auto in = OpenRecording(file);
  const RecordingSummary s = in->Summarize();
  // A damaged recording (MCAP cut short, a chunk that does not check) says what it lost.
  for (const auto& p : s.problems)
    std::fprintf(stderr, "dsim info: %s: %s\n", file.c_str(), p.c_str());
  const double duration = static_cast<double>(s.last_ns - s.first_ns) * 1e-9;
  if (json) {
    nlohmann::json topics = nlohmann::json::object();
    for (const auto& t : s.topics) {
      topics[t.name] = {{"type", t.type},
                        {"messages", t.messages},
                        {"bytes", t.bytes},
                        {"writers", t.writers},
                        {"first_ns", t.first_ns},
                        {"duration_s", static_cast<double>(t.last_ns - t.first_ns) * 1e-9}};
    }
    nlohmann::json j = {{"file", file},           {"messages", s.messages},
                        {"bytes", s.bytes},       {"duration_s", duration},
                        {"start_ns", s.first_ns}, {"metadata", s.metadata},
                        {"topics", topics}};
    if (!s.problems.empty()) j["problems"] = s.problems;
    std::cout << DumpJsonLine(j) << std::endl;
    return 0;
  }
  std::printf("%s: %lld messages, %lld bytes, %.2f s (domain %s)\n", file.c_str(),
              static_cast<long long>(s.messages), static_cast<long long>(s.bytes), duration,
              s.metadata.count("domain") ? s.metadata.at("domain").c_str() : "?");
  std::printf("%-16s %-22s %10s %12s %8s %10s\n", "topic", "type", "messages", "bytes", "writers",
              "rate_hz");
  for (const auto& t : s.topics) {
    const double d = static_cast<double>(t.last_ns - t.first_ns) * 1e-9;
    std::printf("%-16s %-22s %10lld %12lld %8lld %10.1f\n", t.name.c_str(), t.type.c_str(),
                static_cast<long long>(t.messages), static_cast<long long>(t.bytes),
                static_cast<long long>(t.writers),
                d > 0 ? static_cast<double>(t.messages - 1) / d : 0.0);
  }
  return 0;
}

}  // namespace dsim
