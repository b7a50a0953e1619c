// A node's lifecycle in the world: start-up (the initial partition, or joining a running
// world), joining anew, and leaving with its objects handed over.
#include <ModalStatePubSubTypes.h>
#include <OwnershipPubSubTypes.h>
#include <spdlog/spdlog.h>

#include <set>

#include "sim_node/dds/sim_node_impl.h"

namespace dsim {

void SimNode::Impl::StartUp() {
  start_time = Clock::now();
  for (int i = 0; i < world->body_count(); ++i) {
    if (Owns(i)) PublishSpec(i);
  }
  // A node that owns nothing joins whatever world is running. A node of the initial
  // partition waits for the other nodes of the partition; if it finds the world already
  // well past its start (a restarted node), it joins instead of claiming objects.
  const bool joiner = OwnedCount() == 0;
  joining = joiner;
  PublishOwnedStates(true);
  PublishTiming();
  // A node of the initial partition is part of the world from the start, as its peers (all
  // starting too) see it (Survivors); a joiner from when it has joined.
  if (!joiner) joined_at = Clock::time_point::min();
  std::set<uint32_t> expected;
  for (int i = 0; i < claims.size(); ++i) {
    const Claim& c = claims.Known(i);
    if (c.owner != 0 && c.owner != me) expected.insert(c.owner);
  }
  const uint64_t started_well_past = 2 * static_cast<uint64_t>(opt.async_bound) + 4;
  const auto deadline = Clock::now() + std::chrono::duration<double>(opt.startup_timeout_s);
  bool running_world = false;
  double waited = 0;
  while (!stop) {
    ProcessIncoming();
    std::vector<uint32_t> missing;
    for (uint32_t n : expected) {
      if (!members.Known(n)) missing.push_back(n);
    }
    for (const auto& [id, p] : members.peers()) {
      running_world = running_world || (p.seen && p.step > (joiner ? 0 : started_well_past));
    }
    if (running_world || (!joiner && missing.empty())) break;
    if (joiner && !members.peers().empty() && Since(start_time) > 2.0) break;  // a world at step 0
    if (Clock::now() > deadline) {
      if (joiner)
        throw dds::DdsError("no running world found within " +
                            std::to_string(opt.startup_timeout_s) + " s on domain " +
                            std::to_string(opt.domain));
      std::string list;
      for (uint32_t n : missing) list += (list.empty() ? "" : ", ") + std::to_string(n);
      throw dds::DdsError("peers " + list + " did not appear within " +
                          std::to_string(opt.startup_timeout_s) + " s on domain " +
                          std::to_string(opt.domain));
    }
    WaitStep(&waited);
  }
  if (running_world || joiner) JoinRunningWorld();
}

void SimNode::Impl::JoinRunningWorld() {
  // A node joining a running world starts with no objects (the balancer may give it
  // some) at the slowest live node's step, from the latest published states.
  joining = true;
  for (int i = 0; i < world->body_count(); ++i) {
    if (Owns(i)) {
      // Owner unknown, epoch kept: an old claim in the history a new participant receives
      // (a hand-over to this node before a freeze) is then no news; the owner's states tell.
      claims.Set(i, {0, claims.Known(i).epoch});
      world->SetOwned(i, false);
    }
  }
  const auto deadline = Clock::now() + std::chrono::seconds(10);
  double waited = 0;
  while (!stop && Clock::now() < deadline) {
    ProcessIncoming();
    ApplyArrivals();
    // Every object's state, and the step of the world from a live peer's timing (after a
    // freeze the old timings do not count: SlowestPeerStep).
    bool all =
        members.LiveNodes(me, false).empty() ||
        ownership::StepGate::SlowestPeerStep(members, Clock::now()) != ownership::StepGate::kNoPeer;
    for (int i = 0; i < world->body_count(); ++i) all = all && (Owns(i) || remote[i].valid);
    if (all) break;
    WaitStep(&waited);
  }
  const uint64_t slowest = ownership::StepGate::SlowestPeerStep(members, Clock::now());
  world->SetStep(slowest == ownership::StepGate::kNoPeer ? world->step()
                                                         : static_cast<int64_t>(slowest));
  completed_step = world->step();
  ApplyRemoteStates();
  spdlog::info("sim_node {}: joined a running world at step {}", me, world->step());
  joining = false;
  joined_at = Clock::now();
  orphan_watch_from = Clock::now();
  PublishTiming();
}

// ---- leaving ---------------------------------------------------------------------------
void SimNode::Impl::Leave() {
  ProcessIncoming();
  const std::vector<uint32_t> targets = members.LiveNodes(me, false);
  int k = 0;
  for (int i = 0; i < world->body_count(); ++i) {
    if (!Owns(i)) continue;
    if (!targets.empty()) {
      const uint32_t to = targets[k++ % targets.size()];
      const uint32_t epoch = claims.Known(i).epoch + 1;
      PublishOwnership(i, OWNERSHIP_HANDOVER, me, to, epoch);
      claims.Set(i, {to, epoch});
      ++handed_over;
    }
    UnregisterState(i, claims.Known(i).epoch);
    world->SetOwned(i, false);
  }
  PublishTiming(true);
  outbox.WaitForAcknowledgments(own_w, 2, "Ownership");
  outbox.WaitForAcknowledgments(timing_w, 1, "NodeTiming");
  if (handed_over)
    spdlog::info("sim_node {}: handed {} objects over to {} nodes", me, handed_over,
                 targets.size());
}

}  // namespace dsim
