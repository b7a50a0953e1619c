#include "bridge/bridge.h"

#include <fastdds/rtps/common/SerializedPayload.h>
#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iostream>
#include <map>
#include <memory>
#include <mutex>
#include <nlohmann/json.hpp>
#include <thread>
#include <type_traits>

#include "bridge/client_publisher.h"
#include "bridge/handoff_queue.h"
#include "bridge/hub.h"
#include "bridge/process_memory.h"
#include "bridge/scene_channels.h"
#include "bridge/server.h"
#include "common/json_util.h"
#include "common/latency_histogram.h"
#include "common/realtime.h"
#include "dds/reject_counter.h"
#include "dds/writer.h"
#include "idl/topic_types.h"
#include "physics/scene.h"
#include "sound/synth.h"
#include "wire/remote_world.h"

namespace dsim {
namespace {

using eprosima::fastdds::dds::DataReader;
using eprosima::fastdds::dds::SampleInfo;
using eprosima::fastrtps::rtps::SerializedPayload_t;
using eprosima::fastrtps::types::ReturnCode_t;

// Calls f in Fast DDS's receive thread whenever the reader it listens to has samples: the
// bridge takes and forwards them there, one thread wake-up fewer than waking a thread of its own.
class OnArrival : public eprosima::fastdds::dds::DataReaderListener {
 public:
  explicit OnArrival(std::function<void()> f) : f_(std::move(f)) {}
  void on_data_available(DataReader*) override { f_(); }

 private:
  std::function<void()> f_;
};

// A DDS topic's reader: each sample's CDR bytes (serialized payload with its encapsulation,
// as the writer's type support produced them) for the topic's channel, and the decoded
// sample for whoever watches it (the scene).
class TopicReader {
 public:
  virtual ~TopicReader() = default;
  virtual void Drain(std::vector<bridge::Outgoing>* out) = 0;
  virtual const char* name() const = 0;
  // Milliseconds from each sample's source timestamp to its take here (the DDS part of the
  // bridge's latency), the first kMaxLatencySamples from kLatencyAfterS after the reader's
  // creation on (not the history a late joiner is sent).
  const LatencyHistogram& take_latency_ms() const { return latency_ms_; }
  static constexpr double kLatencyAfterS = 5;

 protected:
  LatencyHistogram latency_ms_;
  int64_t measure_from_ns_ = RealtimeNowNs() + static_cast<int64_t>(kLatencyAfterS * 1e9);
};

template <class T, class PubSub>
class TypedReader : public TopicReader {
 public:
  using Observer = std::function<void(const T&, uint64_t timestamp_ns)>;
  // channel 0: not advertised (read for the scene only).
  TypedReader(dds::Participant& p, const topics::TopicInfo& t, uint32_t channel,
              eprosima::fastdds::dds::DataReaderListener* listener, Observer observer)
      : name_(t.name), channel_(channel), observer_(std::move(observer)) {
    auto qos = p.ReaderQos(t.qos_profile);
    // Room for a few samples per instance between two wake-ups of the bridge's loop.
    if (qos.history().kind == eprosima::fastdds::dds::KEEP_LAST_HISTORY_QOS &&
        qos.history().depth < 4) {
      auto& limits = qos.resource_limits();
      qos.history().depth = 4;
      limits.max_samples_per_instance = 4;
      if (limits.max_instances > 0 && limits.max_samples > 0) {
        limits.max_samples =
            std::max(limits.max_samples, limits.max_instances * 4);  // a bound, allocated as needed
      }
    }
    cached_ = qos.durability().kind == eprosima::fastdds::dds::TRANSIENT_LOCAL_DURABILITY_QOS;
    // An object's spec comes once: a loop that is behind must not lose it.
    droppable_ = name_ != topics::kObjectSpec;
    reader_ = p.CreateReader(p.GetTopic<PubSub>(t.name), qos, listener);
  }

  const char* name() const override { return name_.c_str(); }

  void Drain(std::vector<bridge::Outgoing>* out) override {
    SampleInfo info;
    while (reader_->take_next_sample(&sample_, &info) == ReturnCode_t::RETCODE_OK) {
      if (!info.valid_data) continue;
      const int64_t source_ns = info.source_timestamp.to_ns();
      const int64_t now_ns = RealtimeNowNs();
      const uint64_t ts = static_cast<uint64_t>(source_ns > 0 ? source_ns : now_ns);
      if (source_ns > measure_from_ns_)
        latency_ms_.Add(static_cast<double>(now_ns - source_ns) * 1e-6);
      if (channel_ != 0) {
        SerializedPayload_t payload(type_.getSerializedSizeProvider(&sample_)());
        if (type_.serialize(&sample_, &payload)) {
          bridge::Outgoing m;
          m.channel = channel_;
          m.timestamp_ns = ts;
          m.payload.assign(reinterpret_cast<const char*>(payload.data), payload.length);
          m.droppable = droppable_;
          if (cached_) {
            for (int i = 0; i < 16; ++i)
              m.instance.push_back(static_cast<char>(info.instance_handle.value[i]));
          }
          out->push_back(std::move(m));
        }
      }
      if (observer_) observer_(sample_, ts);
    }
  }

 private:
  std::string name_;
  uint32_t channel_;
  Observer observer_;
  bool cached_ = false;
  bool droppable_ = true;
  dds::GuardedType<PubSub> type_;
  T sample_;
  DataReader* reader_ = nullptr;
};

// The reader of topic t; the scene watches ObjectSpec and ModalState samples.
std::unique_ptr<TopicReader> MakeReader(
    dds::Participant& p, const topics::TopicInfo& t, uint32_t channel,
    eprosima::fastdds::dds::DataReaderListener* listener,
    TypedReader<ObjectSpec, ObjectSpecPubSubType>::Observer on_spec,
    TypedReader<ModalState, ModalStatePubSubType>::Observer on_state) {
  return topics::WithTopicType(t.name, [&](auto type) -> std::unique_ptr<TopicReader> {
    using Data = typename decltype(type)::Data;
    using Reader = TypedReader<Data, typename decltype(type)::PubSubType>;
    typename Reader::Observer observer;
    if constexpr (std::is_same_v<Data, ObjectSpec>) observer = on_spec;
    if constexpr (std::is_same_v<Data, ModalState>) observer = on_state;
    return std::make_unique<Reader>(p, t, channel, listener, std::move(observer));
  });
}

bridge::Channel DdsChannel(uint32_t id, const topics::TopicInfo& t) {
  return {id, t.name, "cdr", std::string("dsim::") + t.type, "omgidl", t.schema_idl};
}

constexpr const char* kKitTopic = "/dsim/kit";

std::string KitSchema() {
  return nlohmann::json{{"type", "object"},
                        {"title", "dsim.Kit"},
                        {"properties",
                         {{"instruments", {{"type", "array"}}},
                          {"sticks", {{"type", "array"}}},
                          {"client_sensors", {{"type", "array"}}},
                          {"samples", {{"type", "object"}}},
                          {"full_strike_speed_m_s", {{"type", "number"}}}}}}
      .dump();
}

// The kit of a scene (docs/file_formats.md "Bridge channels"): each instrument's head (its top,
// position z + semi-axis z, and its horizontal semi-axes), the sticks' sensors, the sensors
// clients may publish, each instrument code's sample.
nlohmann::json KitJson(const SceneConfig* scene, const std::vector<uint32_t>& client_sensors) {
  nlohmann::json samples = nlohmann::json::object();
  for (int code = 1; code <= 4; ++code) {
    const char* name = sound::InstrumentName(static_cast<sound::Instrument>(code));
    samples[std::to_string(code)] = std::string("/sounds/") + name + ".wav";
  }
  nlohmann::json instruments = nlohmann::json::array(), sticks = nlohmann::json::array();
  if (scene != nullptr) {
    for (const ObjectConfig& o : scene->objects) {
      if (o.instrument.empty()) continue;
      const Eigen::Vector3d& a = o.description.shape.size;
      instruments.push_back({{"object_id", o.description.id},
                             {"name", o.name.empty() ? o.instrument : o.name},
                             {"instrument", o.instrument},
                             {"code", static_cast<int>(sound::ParseInstrument(o.instrument))},
                             {"center", {o.position.x(), o.position.y()}},
                             {"head_z", o.position.z() + a.z()},
                             {"radius_m", {a.x(), a.y()}}});
    }
    for (const SensorConfig& k : scene->sensors)
      sticks.push_back({{"sensor_id", k.id}, {"object_id", k.object}});
  }
  return {{"instruments", instruments},
          {"sticks", sticks},
          {"client_sensors", client_sensors},
          {"samples", samples},
          {"full_strike_speed_m_s", sound::kFullStrikeSpeed}};
}

bool IsLoopback(const std::string& address) {
  return address.rfind("127.", 0) == 0 || address == "::1" || address == "localhost";
}

}  // namespace

std::string ReadTokenFile(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::invalid_argument("--token " + path + " cannot be read");
  std::string token;
  std::getline(in, token);
  while (!token.empty() && (token.back() == '\r' || token.back() == ' ')) token.pop_back();
  const bool chars_ok = std::all_of(token.begin(), token.end(), [](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '_' || c == '~' ||
           c == '-';
  });
  if (token.size() < 16 || token.size() > 256 || !chars_ok) {
    throw std::invalid_argument(
        "--token " + path +
        ": the first line must be 16..256 characters of A-Z a-z 0-9 . _ ~ - (e.g. openssl rand "
        "-hex 24 > " +
        path + ")");
  }
  return token;
}

std::string DefaultViewerDir() {
  std::error_code ec;
  const std::filesystem::path exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (ec) return "share/dsim/viewer";
  return (exe.parent_path().parent_path() / "share" / "dsim" / "viewer").string();
}

int RunBridge(const BridgeOptions& o, const std::atomic<bool>& stop) {
  // Stdout carries the JSON lines only.
  if (!spdlog::get("dsim_bridge"))
    spdlog::set_default_logger(spdlog::stderr_color_mt("dsim_bridge"));
  if (!(o.scene_rate_hz > 0) || o.scene_rate_hz > 1000)
    throw std::invalid_argument("--scene-rate must be in (0, 1000] Hz");
  if (o.port < 0 || o.port > 65535) throw std::invalid_argument("--port must be in 0..65535");
  if (o.send_buffer_bytes < 4096)
    throw std::invalid_argument("--send-buffer must be at least 4096 bytes");
  if (!(o.stats_interval_s >= 0))
    throw std::invalid_argument("--stats-interval must be a number of seconds >= 0");
  // The memory budget: the hand-off from DDS to the event loop gets a quarter of it, at most
  // 4 MiB (half a second of bench_400 at 100 steps/s); every client a send buffer of the rest.
  const size_t handoff_limit = std::min(o.memory_budget_bytes / 4, size_t{4} << 20);
  if (o.memory_budget_bytes < handoff_limit + o.send_buffer_bytes) {
    // The smallest budget B with B - min(B / 4, 4 MiB) >= the send buffer.
    const size_t least = o.send_buffer_bytes * 4 / 3 + 1 <= (size_t{16} << 20)
                             ? o.send_buffer_bytes * 4 / 3 + 1
                             : o.send_buffer_bytes + (size_t{4} << 20);
    throw std::invalid_argument("--memory-budget " + std::to_string(o.memory_budget_bytes) +
                                " leaves no room for one client's --send-buffer of " +
                                std::to_string(o.send_buffer_bytes) + " bytes; give at least " +
                                std::to_string(least) + " bytes");
  }
  const size_t max_clients = (o.memory_budget_bytes - handoff_limit) / o.send_buffer_bytes;
  for (const std::string& t : o.topics) topics::Get(t);  // throws naming the known topics
  std::string token;
  if (!o.token_file.empty()) token = ReadTokenFile(o.token_file);
  if (!IsLoopback(o.address) && token.empty() && !o.insecure) {
    throw std::invalid_argument(
        "--address " + o.address +
        " is reachable beyond this machine and the WebSocket side has no DDS Security: give "
        "--token FILE (a secret every client must present) or, knowingly, --insecure");
  }
  if (!(o.client_rate_hz > 0) || !(o.client_burst >= 1))
    throw std::invalid_argument("--client-rate must be > 0 and --client-burst >= 1");
  std::unique_ptr<SceneConfig> scene_config;
  if (!o.scene_file.empty())
    scene_config = std::make_unique<SceneConfig>(LoadSceneFile(o.scene_file));
  ClientPublishOptions cpo;
  cpo.sensors = o.client_sensors;
  cpo.command = o.client_command;
  if (scene_config) {
    cpo.has_bounds = true;
    cpo.bounds_min = scene_config->bounds_min;
    cpo.bounds_max = scene_config->bounds_max;
    for (uint32_t k : o.client_sensors) {
      const bool bound =
          std::any_of(scene_config->sensors.begin(), scene_config->sensors.end(),
                      [k](const SensorConfig& c) { return static_cast<uint32_t>(c.id) == k; });
      if (!bound) {
        throw std::invalid_argument("--client-sensors: sensor " + std::to_string(k) +
                                    " is bound to no stick in " + o.scene_file +
                                    " (its sensors: section)");
      }
    }
  }

  // Channels: the DDS topics asked for, in the table's order, then the bridge's own.
  std::vector<bridge::Channel> channels;
  std::map<std::string, uint32_t> channel_of;
  uint32_t next = 1;
  for (const topics::TopicInfo& t : topics::All()) {
    if (o.topics.empty() ? !t.by_default
                         : std::find(o.topics.begin(), o.topics.end(), t.name) == o.topics.end())
      continue;
    channel_of[t.name] = next;
    channels.push_back(DdsChannel(next++, t));
  }
  const uint32_t scene_ch = next++, tf_ch = next++, model_ch = next++, kit_ch = next++;
  channels.push_back({scene_ch, bridge::kSceneUpdateTopic, "json", "foxglove.SceneUpdate",
                      "jsonschema", bridge::SceneUpdateSchema()});
  channels.push_back({tf_ch, bridge::kFrameTransformsTopic, "json", "foxglove.FrameTransforms",
                      "jsonschema", bridge::FrameTransformsSchema()});
  channels.push_back({model_ch, bridge::kObjectModelTopic, "json", "dsim.ObjectModel", "jsonschema",
                      bridge::ObjectModelSchema()});
  channels.push_back({kit_ch, kKitTopic, "json", "dsim.Kit", "jsonschema", KitSchema()});

  bridge::ServerOptions so;
  so.address = o.address;
  so.port = static_cast<uint16_t>(o.port);
  so.www_dir = o.www_dir.empty() ? DefaultViewerDir() : o.www_dir;
  so.token = token;
  // One synthesis, two outputs: sound_node's WAV and the samples the browser plays.
  for (int code = 1; code <= 4; ++code) {
    const auto instrument = static_cast<sound::Instrument>(code);
    so.generated[std::string("/sounds/") + sound::InstrumentName(instrument) + ".wav"] =
        bridge::StaticFile{200, "audio/wav", sound::WavBytes(sound::StrikeSample(instrument))};
  }
  bridge::Server server(so);
  bridge::HubOptions ho;
  ho.server_name = "dsim bridge (domain " + std::to_string(o.domain) + ")";
  ho.session_id = std::to_string(RealtimeNowNs());
  ho.send_limit_bytes = o.send_buffer_bytes;
  ho.max_connections = max_clients;
  // Client publishing's writers: on the bridge's own participant, or under --security on one
  // with the identity of the role that may write the topic (sensor_source for SensorSample,
  // operator for Command): the viewer's identity the bridge reads with may write nothing.
  std::unique_ptr<dds::Participant> sensor_participant, command_participant;
  auto publishing_participant = [&](const std::string& role) {
    dds::DiscoveryOptions d = o.discovery;
    d.identity_dir = dds::IdentityDir(o.security_dir, role, 0);  // throws naming the missing one
    return std::make_unique<dds::Participant>(o.domain, "dsim.bridge." + role,
                                              dds::ResolveQosFile(o.qos_file), nullptr, d);
  };
  if (!o.security_dir.empty()) {
    try {
      if (!o.client_sensors.empty()) sensor_participant = publishing_participant("sensor_source");
      if (o.client_command) command_participant = publishing_participant("operator");
    } catch (const dds::DdsError& e) {
      throw std::invalid_argument(
          std::string("client publishing under --security needs the identity of the role that "
                      "may write the topic (sensor_source for --client-sensors, operator for "
                      "--client-command): ") +
          e.what());
    }
  }
  std::unique_ptr<ClientPublisher> publisher;
  if (!o.client_sensors.empty() || o.client_command) {
    // Without security the writers are the bridge's own (created below, once the participant
    // exists).
    ho.client_rate_hz = o.client_rate_hz;
    ho.client_burst = o.client_burst;
  }

  // What the receive threads and the scene tick share: the scene, the batch they fill, and the
  // readers (whose Drain runs in the receive thread of the sample).
  std::mutex mu;
  // Under mu: arrivals are handled once every reader exists (those before wait in their
  // readers' histories) and until the loop ends.
  bool ready = false, closing = false;
  // A listener never waits for mu: Fast DDS calls it holding its reader's lock, which a Drain
  // under mu on another thread waits for (a deadlock, seen at start-up under load). One that
  // finds mu taken marks its reader, which whoever holds mu next drains: the listener that has
  // it, after its own reader, or the main loop within 50 ms.
  std::vector<std::atomic<bool>> missed(topics::All().size());
  std::vector<std::unique_ptr<OnArrival>> listeners;  // before the participant: it calls them
  dds::Participant participant(o.domain, "dsim.bridge", dds::ResolveQosFile(o.qos_file), nullptr,
                               o.discovery);
  if (!o.client_sensors.empty() || o.client_command) {
    publisher = std::make_unique<ClientPublisher>(
        cpo, sensor_participant ? sensor_participant.get() : &participant,
        command_participant ? command_participant.get() : &participant,
        [] { return RealtimeNowNs(); });
    ho.client_topics = publisher->topics();
    ho.client_sink = publisher.get();
  }
  bridge::Hub hub(channels, ho, &server);
  server.SetHub(&hub);
  hub.Remember(kit_ch, static_cast<uint64_t>(RealtimeNowNs()),
               KitJson(scene_config.get(), o.client_sensors).dump(), "kit");

  // The scene: models from ObjectSpec, states from ModalState (both read whether advertised
  // or not), as a subscriber's world holds them (wire::RemoteWorld: validated, each object's
  // states in the order of the claims). Rejected samples are forwarded on their channels as
  // they came, but not drawn; nor is a state older than the one drawn, or one that came before
  // its object's ObjectSpec (counted in the summary).
  bridge::SceneChannels scene(o.vertex_tolerance_m);
  wire::RemoteWorld world;
  dds::RejectCounter rejected("dsim bridge");
  std::vector<bridge::Outgoing> batch;
  auto on_spec = [&](const ObjectSpec& spec, uint64_t ts) {
    const std::string why = world.OnSpec(spec);
    if (!why.empty()) {
      rejected.Reject("ObjectSpec", "object " + std::to_string(spec.object_id()) + ": " + why);
      return;
    }
    const int id = static_cast<int>(spec.object_id());
    scene.SetModel(id, world.Find(spec.object_id())->model);
    batch.push_back({model_ch, ts, scene.ObjectModelJson(id), std::to_string(id), false, false});
  };
  auto on_state = [&](const ModalState& m, uint64_t ts) {
    const wire::Admission a = world.OnState(m, static_cast<int64_t>(ts));
    if (a.kind == wire::Admission::kInvalid) {
      rejected.Reject("ModalState", "object " + std::to_string(m.object_id()) + ": " + a.why);
      return;
    }
    if (a.kind != wire::Admission::kAccepted) return;
    const wire::RemoteWorld::Object& held = *world.Find(m.object_id());
    scene.SetState(static_cast<int>(m.object_id()), held.state.p_WB, held.state.q_WB,
                   held.state.modes, held.owner, ts);
  };

  std::atomic<bool> failed{false};
  std::atomic<int> scene_subscribers{0};
  // Milliseconds from a DDS sample's source timestamp to its hand-off to the hub on the event
  // loop, per DDS channel (event loop only; read after it has stopped).
  std::map<uint32_t, LatencyHistogram> handoff_ms;
  const int64_t handoff_from_ns =
      RealtimeNowNs() + static_cast<int64_t>(TopicReader::kLatencyAfterS * 1e9);
  bridge::HandoffQueue handoff(handoff_limit);
  // Hands what is in `batch` to the event loop (under mu), waking it once for what waits.
  auto post_batch = [&] {
    if (batch.empty() || !handoff.Push(&batch)) return;
    server.Post(
        [&hub, &handoff, &scene_subscribers, &handoff_ms, &channel_of, handoff_from_ns, scene_ch] {
          const int64_t now_ns = RealtimeNowNs();
          for (const bridge::Outgoing& m : handoff.Take()) {
            if (m.channel <= channel_of.size() && !m.remember_only &&
                static_cast<int64_t>(m.timestamp_ns) > handoff_from_ns) {
              handoff_ms[m.channel].Add(
                  static_cast<double>(now_ns - static_cast<int64_t>(m.timestamp_ns)) * 1e-6);
            }
            if (m.remember_only) {
              hub.Remember(m.channel, m.timestamp_ns, m.payload, m.instance);
            } else {
              hub.Publish(m.channel, m.timestamp_ns, m.payload, m.instance);
            }
          }
          scene_subscribers = hub.subscribers(scene_ch);
        });
  };

  std::vector<std::unique_ptr<TopicReader>> readers;
  // Under mu, once ready: the readers whose listeners found mu taken.
  auto drain_missed = [&] {
    for (size_t k = 0; k < readers.size(); ++k) {
      if (missed[k].exchange(false)) readers[k]->Drain(&batch);
    }
  };
  // However this function is left (an exception too), arrivals stop before the readers, the
  // batch and the scene they use are gone.
  struct CloseOnExit {
    std::mutex& mu;
    bool& closing;
    ~CloseOnExit() {
      std::lock_guard<std::mutex> lock(mu);
      closing = true;
    }
  } close_on_exit{mu, closing};
  for (const topics::TopicInfo& t : topics::All()) {
    const auto ch = channel_of.find(t.name);
    const uint32_t channel = ch == channel_of.end() ? 0 : ch->second;
    const std::string n = t.name;
    if (channel == 0 && n != topics::kObjectSpec && n != topics::kModalState) continue;
    try {
      // Listener k serves readers[k] (a reader that cannot be made leaves its listener unused).
      const size_t k = readers.size();
      listeners.push_back(std::make_unique<OnArrival>([&, k] {
        std::unique_lock<std::mutex> lock(mu, std::try_to_lock);
        if (!lock.owns_lock() || !ready) {
          missed[k] = true;
          return;
        }
        if (closing) return;
        readers[k]->Drain(&batch);
        drain_missed();
        post_batch();
      }));
      readers.push_back(
          MakeReader(participant, t, channel, listeners.back().get(), on_spec, on_state));
    } catch (const dds::DdsError& e) {
      // Under DDS Security a viewer may not be granted every topic: that channel stays silent.
      spdlog::warn("dsim bridge: no reader for {}: {}", n, e.what());
    }
  }
  {
    std::lock_guard<std::mutex> lock(mu);
    ready = true;
    for (size_t k = 0; k < readers.size(); ++k) missed[k] = false;
    for (auto& r : readers) r->Drain(&batch);  // what came while the readers were made
    post_batch();
  }

  std::thread loop([&] {
    try {
      server.Run();
    } catch (const std::exception& e) {
      spdlog::error("dsim bridge: event loop: {}", e.what());
      failed = true;
    }
  });
  std::cout << DumpJsonLine({{"event", "listening"},
                             {"address", o.address},
                             {"port", server.port()},
                             {"url", "ws://" + o.address + ":" + std::to_string(server.port())},
                             {"www", so.www_dir},
                             {"channels", channels.size()}})
            << std::endl;
  spdlog::info("dsim bridge: domain {}, ws://{}:{} and http://{}:{}/ ({} channels, files from {})",
               o.domain, o.address, server.port(), o.address, server.port(), channels.size(),
               so.www_dir);

  const auto start = std::chrono::steady_clock::now();
  const auto tick = std::chrono::duration_cast<std::chrono::steady_clock::duration>(
      std::chrono::duration<double>(1.0 / o.scene_rate_hz));
  auto next_tick = start + tick;
  auto next_trim = start + std::chrono::seconds(1);
  // The server's clock to every client, 10 times a second (the time capability).
  const auto time_every = std::chrono::milliseconds(100);
  auto next_time = start;
  const auto stats_every = std::chrono::duration_cast<std::chrono::steady_clock::duration>(
      std::chrono::duration<double>(o.stats_interval_s));
  auto next_stats = start + stats_every;
  while (!stop && !failed) {
    const auto now = std::chrono::steady_clock::now();
    if (o.duration_s > 0 && now - start > std::chrono::duration<double>(o.duration_s)) break;
    std::this_thread::sleep_until(
        std::min({next_tick, next_time, now + std::chrono::milliseconds(50)}));
    {
      std::lock_guard<std::mutex> lock(mu);
      drain_missed();
      post_batch();
    }
    if (std::chrono::steady_clock::now() >= next_tick) {
      std::lock_guard<std::mutex> lock(mu);
      next_tick += tick;
      if (next_tick < std::chrono::steady_clock::now())
        next_tick = std::chrono::steady_clock::now() + tick;
      bridge::SceneChannels::Tick t = scene.Advance(scene_subscribers.load() > 0);
      for (auto& [id, m] : t.transform_per_object)
        batch.push_back({tf_ch, t.timestamp_ns, std::move(m), std::to_string(id), true});
      if (!t.transforms.empty())
        batch.push_back({tf_ch, t.timestamp_ns, std::move(t.transforms), {}, false});
      for (auto& [id, m] : t.update_per_object)
        batch.push_back({scene_ch, t.timestamp_ns, std::move(m), std::to_string(id), true});
      if (!t.update.empty())
        batch.push_back({scene_ch, t.timestamp_ns, std::move(t.update), {}, false});
      post_batch();
    }
    if (std::chrono::steady_clock::now() >= next_time) {
      next_time += time_every;
      server.Post([&hub] { hub.PublishTime(static_cast<uint64_t>(RealtimeNowNs())); });
    }
    if (std::chrono::steady_clock::now() >= next_trim) {
      next_trim += std::chrono::seconds(1);
      bridge::TrimFreeHeap();
    }
    if (o.stats_interval_s > 0 && std::chrono::steady_clock::now() >= next_stats) {
      next_stats += stats_every;
      const double t_s =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      // The hub's queues are the event loop's: read them there.
      server.Post([&hub, &handoff, t_s] {
        const bridge::ProcessMemory m = bridge::ReadProcessMemory();
        std::cout << DumpJsonLine({{"event", "memory"},
                                   {"t_s", t_s},
                                   {"rss_bytes", m.rss_bytes},
                                   {"heap_in_use_bytes", m.heap_in_use_bytes},
                                   {"heap_free_bytes", m.heap_free_bytes},
                                   {"heap_system_bytes", m.heap_system_bytes},
                                   {"clients", hub.connections()},
                                   {"held_bytes", hub.HeldBytes()},
                                   {"handoff_bytes", handoff.cost()}})
                  << std::endl;
      });
    }
  }
  {
    std::lock_guard<std::mutex> lock(mu);
    closing = true;
  }
  server.Stop();
  loop.join();

  nlohmann::json take_latency = nlohmann::json::object();
  for (const auto& r : readers) {
    const LatencyHistogram& l = r->take_latency_ms();
    if (l.count() == 0) continue;
    take_latency[r->name()] = {
        {"samples", l.count()}, {"p50", l.Percentile(50)}, {"p99", l.Percentile(99)}};
  }
  nlohmann::json handoff_latency = nlohmann::json::object();
  for (const auto& [name, channel] : channel_of) {
    const auto it = handoff_ms.find(channel);
    if (it == handoff_ms.end() || it->second.count() == 0) continue;
    handoff_latency[name] = {{"samples", it->second.count()},
                             {"p50", it->second.Percentile(50)},
                             {"p99", it->second.Percentile(99)}};
  }
  nlohmann::json published = nlohmann::json::object();
  for (const bridge::Channel& c : channels) published[c.topic] = hub.published(c.id);
  nlohmann::json connections = nlohmann::json::array();
  for (const bridge::ConnectionStats& s : hub.Stats()) {
    connections.push_back({{"remote", s.remote},
                           {"forwarded", s.forwarded},
                           {"forwarded_bytes", s.forwarded_bytes},
                           {"dropped", s.dropped},
                           {"dropped_bytes", s.dropped_bytes},
                           {"peak_held_bytes", s.peak_held_bytes},
                           {"refused", s.refused},
                           {"client_accepted", s.client_accepted},
                           {"client_rejected", s.client_rejected},
                           {"client_rate_limited", s.client_rate_limited}});
  }
  // The client publisher's writes (dds::Writer): samples by topic, failures by
  // "<operation>.<topic>".
  nlohmann::json written_by_topic = nlohmann::json::object();
  nlohmann::json write_failures_by_kind = nlohmann::json::object();
  if (publisher) {
    written_by_topic = publisher->write_counters().samples_by_topic();
    write_failures_by_kind = publisher->write_counters().failures();
  }
  std::cout << DumpJsonLine({{"event", "summary"},
                             {"published", published},
                             {"connections", connections},
                             {"objects", scene.object_count()},
                             {"models", world.model_count()},
                             {"states_older", world.states_older()},
                             {"states_before_spec", world.states_before_spec()},
                             {"http_requests", server.http_requests()},
                             {"unauthorized", server.unauthorized()},
                             {"client_publish",
                              {{"accepted", hub.client_counts().accepted},
                               {"rejected", hub.client_counts().rejected},
                               {"rate_limited", hub.client_counts().rate_limited},
                               {"written", publisher ? publisher->written() : 0},
                               {"write_failures", publisher ? publisher->write_failures() : 0},
                               {"samples_written", written_by_topic},
                               {"write_failures_by_kind", write_failures_by_kind}}},
                             {"memory_budget",
                              {{"budget_bytes", o.memory_budget_bytes},
                               {"send_buffer_bytes", o.send_buffer_bytes},
                               {"max_clients", max_clients},
                               {"handoff_limit_bytes", handoff_limit},
                               {"handoff_peak_bytes", handoff.peak_cost()},
                               {"handoff_dropped", handoff.dropped()}}},
                             {"rejected", rejected.counts()},
                             {"dds_take_latency_ms", take_latency},
                             {"handoff_latency_ms", handoff_latency}})
            << std::endl;
  return failed ? 1 : 0;
}

}  // namespace dsim
