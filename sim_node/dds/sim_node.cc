#include "sim_node/dds/sim_node.h"

#include <spdlog/spdlog.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <set>
#include <sstream>
#include <thread>

#include "common/cpu_clock.h"
#include "common/realtime.h"
#include "physics/partition.h"
#include "sim_node/dds/sim_node_impl.h"

namespace dsim {

OwnSpec ParseOwn(const std::string& text) {
  OwnSpec o;
  if (text.empty()) return o;
  if (text == "all") {
    o.kind = OwnSpec::kAll;
    return o;
  }
  if (text == "none") {
    o.kind = OwnSpec::kNone;
    return o;
  }
  o.kind = OwnSpec::kList;
  std::stringstream ss(text);
  for (std::string item; std::getline(ss, item, ',');) {
    char* end = nullptr;
    const long v = std::strtol(item.c_str(), &end, 10);
    if (item.empty() || *end != '\0' || v < 1 || v > 0x7fffffff) {
      throw std::invalid_argument("--own: '" + item +
                                  "' is not an object id; use all, none or ids like 1,4,7");
    }
    o.ids.push_back(static_cast<int>(v));
  }
  return o;
}

void SimNode::Impl::Configure() {
  if (opt.node_id < 1 || opt.node_id > 255)
    throw std::invalid_argument("--node-id must be in 1..255");
  if (opt.nodes < 1 || opt.nodes > 255) throw std::invalid_argument("--nodes must be in 1..255");
  if (opt.rate_hz < 0 || !std::isfinite(opt.rate_hz))
    throw std::invalid_argument("--rate must be >= 0");
  scene = LoadSceneFile(opt.scene_path);
  if (opt.dt > 0) {
    scene.dt = opt.dt;
    ValidateScene(scene);
  }
  world = std::make_unique<World>(scene);
  const int n = world->body_count();
  for (int i = 0; i < n; ++i) agent.claims.Add({});
  remote = RemoteStates(me, world.get(), &agent.claims, &agent.members);
  remote.Resize(static_cast<size_t>(n));
  fixed_publish_period = std::max(1, static_cast<int>(std::floor(0.5 / scene.dt)));
  const OwnSpec own = ParseOwn(opt.own);
  std::set<int> listed(own.ids.begin(), own.ids.end());
  for (int id : listed) {
    if (world->IndexOf(id) < 0) {
      throw std::invalid_argument("--own: unknown object id " + std::to_string(id) + " in " +
                                  opt.scene_path);
    }
  }
  // Default partition (the scene's `partition`: blocks of its order or regions of space) over
  // nodes 1..--nodes; every node computes the same.
  const std::vector<uint32_t> initial_owner = InitialOwners(scene, opt.nodes);
  for (int i = 0; i < n; ++i) {
    const uint32_t block = initial_owner[static_cast<size_t>(i)];
    bool mine = false;
    switch (own.kind) {
      case OwnSpec::kSpread:
        mine = block == me;
        if (!mine) agent.partition_peers.insert(block);
        break;
      case OwnSpec::kAll:
        mine = true;
        break;
      case OwnSpec::kNone:
        break;
      case OwnSpec::kList:
        mine = listed.count(world->body(i).id) > 0;
        break;
    }
    // Only this node's own initial claims: the others' owners it learns from their announced
    // claims (StartUp) or, joining a running world, from their states. A guessed owner under
    // epoch 1 would make it refuse the real owner's states as a losing claim of that epoch.
    agent.claims.Set(i, mine ? Claim{me, 1} : Claim{0, 0});
    world->SetOwned(i, mine);
  }
  agent.Configure(opt.balancer, opt.async_bound, opt.sync);
  agent.quorum.Enable(opt.quorum);
  if (opt.balance_start < 0) throw std::invalid_argument("--balance-start must be >= 0");
  meter.ResizeObjects(static_cast<size_t>(n));
  if (!opt.metrics_path.empty()) {
    metrics.open(opt.metrics_path);
    if (!metrics) throw std::invalid_argument("cannot write --metrics " + opt.metrics_path);
  }
  music = std::make_unique<MusicWorldAgent>(
      me, scene, world.get(), [this](int i) { return Owns(i); },
      [this](const SoundEvent& e) { io.sound_w.Write(e); });
  OpenDds();
}

// ---- the loop --------------------------------------------------------------------------
int SimNode::Impl::Run() {
  StartUp();
  agent.running = true;
  if (opt.balance && meter.QuotaShare() > 0)
    spdlog::info("sim_node {}: the speed factor counts the CPU quota of {} ({:.3g} of a core)", me,
                 meter.quota().description(), meter.QuotaShare());
  agent.orphan_watch_from = Clock::now();
  agent.quorum.Defer(ownership::After(Clock::now(), ownership::Membership::kHearS));
  int64_t done = 0;
  double total_iter = 0, total_wait = 0;
  const auto pace_start = Clock::now();
  while (!stop && (opt.steps < 0 || done < opt.steps)) {
    double waited = 0;
    ProcessIncoming();
    MaybeEndSilence();
    if (!agent.Held()) {
      ApplyMigrations();
      ApplyPendingHandOvers();
    }
    // Lock-step's gate is here, before the step's states go out: a peer still correcting step s
    // must not receive this node's states of s + 1 as if they were of s. Bounded asynchrony's is
    // after them (below).
    while (!stop &&
           (agent.Held() || commands.paused() || (opt.sync && !GateOpen()) || AwaitingHandOver())) {
      WaitStep(&waited);
      MaybeEndSilence();
      if (!agent.Held()) ApplyMigrations();
    }
    if (stop) break;
    ApplyPendingHandOvers();
    ApplyPendingAdds();
    ApplyArrivals();
    MaybeDropJoinReader();
    music->MoveSticks(RealtimeNowNs());
    const auto t0 = Clock::now();
    const double cpu0 = ThreadCpuS();
    meter.BeginComputation(cpu0);
    world->Predict();
    const double cpu_predicted = ThreadCpuS();
    PublishOwnedStates(false);
    double compute = Since(t0);
    double cpu = ThreadCpuS() - cpu0;
    cpu_parts.predict += cpu_predicted - cpu0;
    cpu_parts.publish += cpu0 + cpu - cpu_predicted;
    if (opt.sync) {
      // Lock-step, but never a deadlock on a lost sample: after kSyncTimeoutS the step goes
      // on with the latest states (extrapolated) and the timeout is counted (StepGate).
      const auto sync_start = Clock::now();
      while (!stop && !HaveAllRemoteStates()) {
        if (Since(sync_start) > ownership::StepGate::kSyncTimeoutS) {
          if (agent.counts.sync_timeouts++ == 0)
            spdlog::warn("sim_node {}: lock-step wait timed out at step {}", me, world->step());
          break;
        }
        WaitStep(&waited, 0.0003);
      }
    } else {
      // Bounded asynchrony: this step's correction waits until every live peer has completed
      // step s - B. The node waits with its batch of s already out, which tells its peers that
      // s - 1 is completed: a peer that waits for that needs nothing more from it (no
      // NodeTiming before the wait, unless the wait is long: WaitAtGate), and its states reach
      // them a wait earlier.
      ProcessIncoming();
      WaitAtGate(&waited);
    }
    const auto t1 = Clock::now();
    const double cpu1 = ThreadCpuS();
    ApplyRemoteStates();
    const double cpu_applied = ThreadCpuS();
    const auto t_correct = Clock::now();
    world->Correct();
    cpu_parts.correct_wall += Since(t_correct);
    completed_step = world->step();
    completed_unix_s =
        std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
    compute += Since(t1);
    const double cpu_corrected = ThreadCpuS();
    cpu += cpu_corrected - cpu1;
    cpu_parts.apply_remote += cpu_applied - cpu1;
    cpu_parts.correct += cpu_corrected - cpu_applied;
    const StepStats& st = world->last_stats();
    cpu_parts.broadphase_wall += st.broadphase_s;
    cpu_parts.pairs_wall += st.pairs_s;
    cpu_parts.remote_pairs_wall += st.remote_pairs_s;
    cpu_parts.remote_pairs += st.remote_pairs;
    cpu_parts.remote_vertex_updates += st.remote_vertex_updates;
    last_iter_s = compute;
    last_wait_s = waited;
    meter.EndIteration(done == 0, cpu);
    for (int i = 0; i < world->body_count(); ++i) {
      if (Owns(i)) meter.AddObjectCost(i, world->body(i).cost_s);
    }
    const double cpu_timing = ThreadCpuS();
    MaybePublishTiming();
    cpu_parts.publish += ThreadCpuS() - cpu_timing;
    ++done;
    total_iter += compute;
    total_wait += waited;
    WriteMetrics(world->step(), compute, waited);
    MaybeOffer();
    if (opt.rate_hz > 0) {
      std::this_thread::sleep_until(pace_start +
                                    std::chrono::duration_cast<Clock::duration>(
                                        std::chrono::duration<double>(done / opt.rate_hz)));
    }
  }
  const nlohmann::json final_states = OwnedStates();
  Leave();
  WriteSummary(done, total_iter, total_wait, final_states);
  spdlog::info("sim_node {}: stopped at step {} after {} steps", me, world->step(), done);
  return 0;
}

SimNode::SimNode(const SimNodeOptions& options) : impl_(std::make_unique<Impl>(options)) {
  impl_->Configure();
}
SimNode::~SimNode() = default;
int SimNode::Run() { return impl_->Run(); }
void SimNode::Stop() { impl_->stop = true; }

}  // namespace dsim
