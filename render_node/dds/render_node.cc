#include "render_node/dds/render_node.h"

#include <ModalStatePubSubTypes.h>
#include <ObjectSpecPubSubTypes.h>
#include <PredictedPosePubSubTypes.h>
#include <spdlog/spdlog.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <fastdds/dds/core/LoanableSequence.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <thread>

#include "common/json_util.h"
#include "common/realtime.h"
#include "common/stats.h"
#include "dds/participant.h"
#include "dds/reject_counter.h"
#include "idl/topics.h"
#include "physics/ballistic.h"
#include "physics/object_model.h"
#include "render_node/offline.h"
#include "wire/predictor_wire.h"
#include "wire/remote_world.h"

namespace dsim {
namespace {

using Clock = std::chrono::steady_clock;
using eprosima::fastdds::dds::DataReader;
using eprosima::fastdds::dds::SampleInfo;
using eprosima::fastrtps::types::ReturnCode_t;

FASTDDS_SEQUENCE(ModalStateSeq, ModalState);

int64_t SourceNs(const SampleInfo& info) {
  return static_cast<int64_t>(info.source_timestamp.seconds()) * 1000000000LL +
         info.source_timestamp.nanosec();
}

struct Sensor {
  int64_t target_ns = 0;  // the time the pose is predicted for
  int64_t received_ns = 0;
  uint32_t lead_us = 0;
  Eigen::Vector3d p = Eigen::Vector3d::Zero(), v = Eigen::Vector3d::Zero();
  bool has_orientation = false;
  Eigen::Quaterniond q = Eigen::Quaterniond::Identity();
};

}  // namespace

struct RenderNode::Impl {
  RenderNodeOptions opt;
  std::atomic<bool> stop{false};
  std::unique_ptr<render::Renderer> renderer;
  std::unique_ptr<dds::Participant> participant;
  DataReader* spec_r = nullptr;
  DataReader* state_r = nullptr;  // reliable, transient-local: the world as it is when we join
  DataReader* live_r = nullptr;   // best-effort: the running stream
  DataReader* pose_r = nullptr;
  wire::RemoteWorld world;  // models and latest states, validated and in claim order
  // Sim-time rendering: each object's recent states by step.
  std::map<uint32_t, std::map<uint64_t, ObjectState>> history;
  std::map<uint32_t, Sensor> sensors;
  dds::RejectCounter rejected{"render_node"};
  int64_t states_received = 0, poses_received = 0;
  Clock::time_point first_live;
  bool camera_set = false;

  void Reject(const std::string& kind, const std::string& detail) { rejected.Reject(kind, detail); }

  void ProcessSpecs() {
    ObjectSpec spec;
    SampleInfo info;
    while (spec_r->take_next_sample(&spec, &info) == ReturnCode_t::RETCODE_OK) {
      if (!info.valid_data) continue;
      const std::string why = world.OnSpec(spec);
      if (!why.empty())
        Reject("ObjectSpec.invalid", "object " + std::to_string(spec.object_id()) + ": " + why);
    }
  }

  void ProcessStates(DataReader* reader) {
    ModalStateSeq data;
    eprosima::fastdds::dds::SampleInfoSeq infos;
    while (reader->take(data, infos, 512) == ReturnCode_t::RETCODE_OK) {
      for (ModalStateSeq::size_type k = 0; k < data.length(); ++k) {
        if (!infos[k].valid_data) continue;
        if (reader == live_r && first_live == Clock::time_point()) first_live = Clock::now();
        HandleState(data[k], infos[k]);
      }
      reader->return_loan(data, infos);
    }
  }

  void HandleState(const ModalState& m, const SampleInfo& info) {
    ObjectState s;
    const wire::Admission a = world.OnState(m, SourceNs(info), opt.sim_dt > 0 ? &s : nullptr);
    // Before its spec (transient-local, may still be on its way; states come every step): counted
    // by the world as states_before_spec.
    if (a.kind == wire::Admission::kNoSpec) return;
    if (a.kind == wire::Admission::kInvalid) {
      Reject("ModalState.invalid", "object " + std::to_string(m.object_id()) + ": " + a.why);
      return;
    }
    if (a.kind == wire::Admission::kOlder && opt.sim_dt <= 0) return;
    ++states_received;
    if (opt.sim_dt > 0) {
      // Every step's state, for the frame of that step (a state delivered late, or superseded
      // by the one held, still counts).
      std::map<uint64_t, ObjectState>& h = history[m.object_id()];
      h[m.step()] = std::move(s);
      while (h.size() > kHistorySteps) h.erase(h.begin());
    }
  }

  void ProcessPoses() {
    PredictedPose p;
    SampleInfo info;
    while (pose_r->take_next_sample(&p, &info) == ReturnCode_t::RETCODE_OK) {
      if (!info.valid_data) continue;
      const std::string why = wire::ValidatePredictedPose(p);
      if (!why.empty()) {
        Reject("PredictedPose.invalid", "sensor " + std::to_string(p.sensor_id()) + ": " + why);
        continue;
      }
      ++poses_received;
      if (p.model() == PREDICTOR_MM_SHORT_MEMORY)
        continue;  // the bank's estimate of now: no orientation
      Sensor& s = sensors[p.sensor_id()];
      const double lead_s = p.lead_us() * 1e-6;
      const bool closer = std::abs(lead_s - opt.lead_s) < std::abs(s.lead_us * 1e-6 - opt.lead_s) ||
                          s.lead_us == p.lead_us();
      if (s.received_ns != 0 && !closer) continue;  // another lead is nearer the one we render at
      if (s.received_ns != 0 && s.lead_us == p.lead_us() && p.target_t_ns() < s.target_ns) continue;
      s.lead_us = p.lead_us();
      s.target_ns = p.target_t_ns();
      s.received_ns = RealtimeNowNs();
      s.p = {p.position()[0], p.position()[1], p.position()[2]};
      s.v = {p.velocity()[0], p.velocity()[1], p.velocity()[2]};
      s.has_orientation = p.has_orientation();
      const auto& q = p.orientation();
      s.q = Eigen::Quaterniond(q[0], q[1], q[2], q[3]).normalized();
    }
  }

  void ProcessIncoming() {
    ProcessSpecs();
    if (state_r) {
      ProcessStates(state_r);
      // Once the live stream has flowed for a while, the joining reader has done its work
      // (on sim time it is the only one: every step's state counts).
      if (opt.sim_dt <= 0 && first_live != Clock::time_point() &&
          Clock::now() - first_live > std::chrono::seconds(2)) {
        ProcessStates(state_r);
        participant->DeleteReader(state_r);
        state_r = nullptr;
      }
    }
    if (live_r) ProcessStates(live_r);
    ProcessPoses();
  }

  static constexpr size_t kHistorySteps = 4096;

  // Sim-time rendering: whether every object with a state has been published up to `step`
  // (fixed objects are published twice a second and do not move: their latest state does).
  bool PublishedUpTo(uint64_t step) const {
    bool any = false;
    for (const auto& [id, o] : world.objects()) {
      if (!o.has_state) continue;
      any = true;
      if (!o.model->fixed() && o.step < step) return false;
    }
    return any;
  }

  // The world at sim step `step`: each object's state of the greatest step not after it
  // (moved ballistically over the steps in between), or its earliest one.
  render::Frame BuildSimFrame(uint64_t step) {
    render::Frame f;
    for (const auto& [id, o] : world.objects()) {
      if (!o.has_state) continue;
      const ObjectState* s = &o.state;
      double dt = 0;
      const auto h = history.find(id);
      if (h != history.end() && !h->second.empty()) {
        auto it = h->second.upper_bound(step);
        if (it != h->second.begin()) --it;
        s = &it->second;
        dt = it->first < step && !o.model->fixed()
                 ? static_cast<double>(step - it->first) * opt.sim_dt
                 : 0.0;
      }
      f.objects.push_back(Draw(id, o, *s, std::min(dt, kMaxExtrapolationS)));
    }
    AddMarkers(&f, RealtimeNowNs() + static_cast<int64_t>(opt.lead_s * 1e9));
    return f;
  }

  render::DrawObject Draw(uint32_t id, const wire::RemoteWorld::Object& o, const ObjectState& s,
                          double dt) const {
    render::DrawObject d;
    d.model = o.model;
    ObjectState moved = s;
    MoveBallistically(&moved, dt);
    d.p_WB = moved.p_WB;
    d.q_WB = moved.q_WB.normalized();
    d.modes = s.modes;
    d.color = render::PaletteColor(opt.color_by_owner ? static_cast<int>(o.owner) - 1
                                                      : static_cast<int>(id));
    return d;
  }

  // The world at realtime `at_ns`: every object's latest state moved ballistically from
  // when it was published, by at most kMaxExtrapolationS.
  render::Frame BuildFrame(int64_t at_ns) {
    render::Frame f;
    for (const auto& [id, o] : world.objects()) {
      if (!o.has_state) continue;
      f.objects.push_back(
          Draw(id, o, o.state, std::clamp((at_ns - o.source_ns) * 1e-9, 0.0, kMaxExtrapolationS)));
    }
    AddMarkers(&f, at_ns);
    return f;
  }

  // Each sensor at its prediction closest to the lead, moved to realtime `at_ns`.
  void AddMarkers(render::Frame* frame, int64_t at_ns) {
    render::Frame& f = *frame;
    for (auto it = sensors.begin(); it != sensors.end();) {
      const Sensor& s = it->second;
      if (RealtimeNowNs() - s.received_ns > 1000000000LL) {  // a sensor silent for a second is gone
        it = sensors.erase(it);
        continue;
      }
      const double dt =
          std::clamp((at_ns - s.target_ns) * 1e-9, -kMaxExtrapolationS, kMaxExtrapolationS);
      render::Marker m;
      m.p_W = s.p + s.v * dt;
      m.has_orientation = s.has_orientation;
      m.q_W = s.q;
      f.markers.push_back(m);
      ++it;
    }
  }

  void MaybeFrameCamera(const render::Frame& f) {
    if (camera_set || opt.camera_given || f.objects.empty()) return;
    Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e300), hi = Eigen::Vector3d::Constant(-1e300);
    for (const auto& d : f.objects) {
      const double r = d.model->bounding_radius();
      lo = lo.cwiseMin(d.p_WB - Eigen::Vector3d::Constant(r));
      hi = hi.cwiseMax(d.p_WB + Eigen::Vector3d::Constant(r));
    }
    if (opt.render.floor) lo.z() = std::min(lo.z(), opt.render.floor_height_m);
    renderer->SetCamera(
        render::Camera::Framing(lo, hi, static_cast<double>(opt.render.width) / opt.render.height));
    camera_set = true;
  }

  void AssembleVideo(int64_t frames) {
    if (opt.video_path.empty() || frames == 0) return;
    const std::string pattern = (std::filesystem::path(opt.out_dir) / "frame_%06d.png").string();
    const std::string rate = std::to_string(opt.fps);
    const pid_t pid = fork();
    if (pid == 0) {
      execlp("ffmpeg", "ffmpeg", "-loglevel", "error", "-y", "-framerate", rate.c_str(), "-i",
             pattern.c_str(), "-pix_fmt", "yuv420p", "-vf", "pad=ceil(iw/2)*2:ceil(ih/2)*2",
             opt.video_path.c_str(), static_cast<char*>(nullptr));
      _exit(127);
    }
    int status = 0;
    if (pid < 0 || waitpid(pid, &status, 0) < 0) {
      spdlog::warn("render_node: could not run ffmpeg; the frames are in {}", opt.out_dir);
    } else if (WIFEXITED(status) && WEXITSTATUS(status) == 127) {
      spdlog::warn(
          "render_node: ffmpeg is not installed (Debian: apt-get install ffmpeg); the frames are "
          "in {}",
          opt.out_dir);
    } else if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) {
      spdlog::warn("render_node: ffmpeg failed to assemble {}; the frames are in {}",
                   opt.video_path, opt.out_dir);
    } else {
      spdlog::info("render_node: video {}", opt.video_path);
    }
  }
};

RenderNode::RenderNode(const RenderNodeOptions& options) : impl_(std::make_unique<Impl>()) {
  Impl& g = *impl_;
  g.opt = options;
  if (options.out_dir.empty()) throw std::invalid_argument("--out DIR is required");
  if (!(options.fps > 0 && options.fps <= 1000))
    throw std::invalid_argument("--fps must be in (0, 1000]");
  if (!(options.lead_s >= 0 && options.lead_s <= 1.0))
    throw std::invalid_argument("--lead must be in [0, 1] s");
  if (options.frames == 0 || options.frames < -1)
    throw std::invalid_argument("--frames must be >= 1");
  std::error_code ec;
  std::filesystem::create_directories(options.out_dir, ec);
  if (ec || !std::filesystem::is_directory(options.out_dir)) {
    throw std::invalid_argument("cannot create --out " + options.out_dir +
                                (ec ? ": " + ec.message() : ""));
  }
  g.renderer = std::make_unique<render::Renderer>(options.render);
  dds::DiscoveryOptions discovery{options.peers, options.discovery_server, options.identity_dir};
  g.participant = std::make_unique<dds::Participant>(
      options.domain, "render_node", dds::ResolveQosFile(options.qos_file), nullptr, discovery);
  auto* state_t = g.participant->GetTopic<ModalStatePubSubType>(topics::kModalState);
  g.spec_r = g.participant->CreateReader(
      g.participant->GetTopic<ObjectSpecPubSubType>(topics::kObjectSpec), dds::qos::kStateStream);
  if (options.sim_dt > 0) {
    // Reliable, and room for every state between two polls: a frame needs its step's states.
    auto qos = g.participant->ReaderQos(dds::qos::kStateStream);
    qos.history().depth = 1000;
    qos.resource_limits().max_samples_per_instance = 1000;
    qos.resource_limits().max_instances = 4096;
    qos.resource_limits().max_samples = 1000 * 4096;
    g.state_r = g.participant->CreateReader(state_t, qos);
  } else {
    g.state_r = g.participant->CreateReader(state_t, dds::qos::kStateStream);
    g.live_r = g.participant->CreateReader(state_t, dds::qos::kStateLive);
  }
  g.pose_r = g.participant->CreateReader(
      g.participant->GetTopic<PredictedPosePubSubType>(topics::kPredictedPose),
      dds::qos::kSensorStream);
}

RenderNode::~RenderNode() = default;

void RenderNode::Stop() { impl_->stop = true; }

int RenderNode::Run() {
  Impl& g = *impl_;
  std::vector<double> frame_ms;
  int64_t frames = 0, late = 0;
  const auto start = Clock::now();
  const auto period = std::chrono::duration<double>(1.0 / g.opt.fps);
  spdlog::info("render_node: {}x{} at {} fps, lead {} s, frames to {}", g.opt.render.width,
               g.opt.render.height, g.opt.fps, g.opt.lead_s, g.opt.out_dir);
  int64_t incomplete = 0;  // sim time: frames drawn after kSimWaitS without every object's state
  while (!g.stop && g.opt.sim_dt > 0 && (g.opt.frames < 0 || frames < g.opt.frames)) {
    const uint64_t step = static_cast<uint64_t>(
        std::llround(static_cast<double>(frames) / (g.opt.fps * g.opt.sim_dt)));
    const auto wait_from = Clock::now();
    bool complete = false;
    while (!g.stop && !(complete = g.PublishedUpTo(step))) {
      if (Clock::now() - wait_from > std::chrono::duration<double>(kSimWaitS) &&
          g.states_received > 0)
        break;
      g.ProcessIncoming();
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
    if (g.stop) break;
    incomplete += !complete;
    const auto t0 = Clock::now();
    const render::Frame f = g.BuildSimFrame(step);
    g.MaybeFrameCamera(f);
    g.renderer->Render(f);
    render::WritePng(g.renderer->Capture(),
                     (std::filesystem::path(g.opt.out_dir) / render::FrameName(++frames)).string());
    frame_ms.push_back(std::chrono::duration<double, std::milli>(Clock::now() - t0).count());
  }
  while (!g.stop && g.opt.sim_dt <= 0 && (g.opt.frames < 0 || frames < g.opt.frames)) {
    const auto due =
        start + std::chrono::duration_cast<Clock::duration>(period * static_cast<double>(frames));
    while (!g.stop && Clock::now() < due) {
      g.ProcessIncoming();
      std::this_thread::sleep_for(
          std::min<Clock::duration>(std::chrono::milliseconds(2), due - Clock::now()));
    }
    if (g.stop) break;
    const auto t0 = Clock::now();
    g.ProcessIncoming();
    const render::Frame f =
        g.BuildFrame(RealtimeNowNs() + static_cast<int64_t>(g.opt.lead_s * 1e9));
    g.MaybeFrameCamera(f);
    g.renderer->Render(f);
    render::WritePng(g.renderer->Capture(),
                     (std::filesystem::path(g.opt.out_dir) / render::FrameName(++frames)).string());
    const auto t1 = Clock::now();
    frame_ms.push_back(std::chrono::duration<double, std::milli>(t1 - t0).count());
    if (t1 > due + std::chrono::duration_cast<Clock::duration>(period)) ++late;
  }
  const double wall_s = std::chrono::duration<double>(Clock::now() - start).count();
  int drawn = 0;
  for (const auto& [id, o] : g.world.objects()) drawn += o.has_state;
  nlohmann::json stats = {
      {"frames", frames},
      {"fps", wall_s > 0 ? frames / wall_s : 0.0},
      {"fps_target", g.opt.fps},
      {"frame_time_ms", {{"p50", Percentile(frame_ms, 50)}, {"p99", Percentile(frame_ms, 99)}}},
      {"late_frames", late},
      {"sim_dt", g.opt.sim_dt},
      {"incomplete_frames", incomplete},
      {"width", g.opt.render.width},
      {"height", g.opt.render.height},
      {"lead_s", g.opt.lead_s},
      {"objects", drawn},
      {"sensors", g.sensors.size()},
      {"meshes_uploaded", g.renderer->stats().meshes_uploaded},
      {"states_received", g.states_received},
      {"states_before_spec", g.world.states_before_spec()},
      {"poses_received", g.poses_received},
      {"rejected", g.rejected.counts()},
  };
  const std::string path = (std::filesystem::path(g.opt.out_dir) / "stats.json").string();
  std::ofstream(path) << DumpJsonLine(stats) << "\n";
  spdlog::info("render_node: {} frames ({} late), {} objects; stats in {}", frames, late, drawn,
               path);
  g.AssembleVideo(frames);
  return 0;
}

}  // namespace dsim
