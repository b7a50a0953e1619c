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
  if (OwnedCount() > 0) {
    StartWithClaims();
    return;
  }
  // A node that owns nothing joins whatever world is running (or one still at step 0).
  agent.joining = true;
  PublishTiming();
  const auto deadline = Clock::now() + std::chrono::duration<double>(opt.startup_timeout_s);
  double waited = 0;
  while (!stop) {
    ProcessIncoming();
    bool running_world = false;
    for (const auto& [id, p] : agent.members.peers())
      running_world = running_world || (p.seen && p.step > 0);
    if (running_world) break;
    if (!agent.members.peers().empty() && Since(start_time) > 2.0) break;  // a world at step 0
    if (Clock::now() > deadline)
      throw dds::DdsError("no running world found within " + std::to_string(opt.startup_timeout_s) +
                          " s on domain " + std::to_string(opt.domain));
    WaitStep(&waited);
  }
  JoinRunningWorld();
}

// The start-up rules are StartupClaims's (ownership/startup_claims.h). The node announces its
// claims (Ownership CLAIM, epoch 1, with the state at step 0) and its NodeTiming (step 0, its
// object count) and publishes no state before it runs: a state would be a claim that a running
// world has to rank, and one of a node that then yields would lose its object.
void SimNode::Impl::StartWithClaims() {
  std::vector<uint32_t> ids;
  std::set<uint32_t> mine;
  for (int i = 0; i < world->body_count(); ++i) {
    const uint32_t id = static_cast<uint32_t>(world->body(i).id);
    ids.push_back(id);
    if (Owns(i)) mine.insert(id);
  }
  agent.startup = std::make_unique<ownership::StartupClaims>(me, ids, mine);
  for (int i = 0; i < world->body_count(); ++i) {
    if (!Owns(i)) continue;
    PublishSpec(i);
    PublishOwnership(i, OWNERSHIP_CLAIM, 0, me, 1);
  }
  PublishTiming();
  // Part of the world from the start, as its peers (all starting too) see it (Survivors).
  agent.joined_at = Clock::time_point::min();
  const uint64_t well_past = agent.gate.WellPastStart();
  const bool list = ParseOwn(opt.own).kind == OwnSpec::kList;
  double waited = 0;
  while (!stop) {
    ProcessIncoming();
    const bool window_over = Since(start_time) > opt.startup_timeout_s;
    const ownership::StartupDecision d =
        agent.startup->Decide(agent.members, well_past, window_over, list);
    switch (d.verdict) {
      case ownership::StartupVerdict::kWait:
        WaitStep(&waited);
        continue;
      case ownership::StartupVerdict::kRun:
        InstallStartupOwners(d);
        agent.EndStartup();
        return;
      case ownership::StartupVerdict::kYield:
        // Its claims were never part of that world: no running node takes an initial claim.
        spdlog::info(
            "sim_node {}: node {} is at step {}, past the start: the world runs without this "
            "node's initial claims; it joins with no objects",
            me, d.running_peer, d.running_step);
        agent.EndStartup();
        JoinRunningWorld();
        return;
      case ownership::StartupVerdict::kLostClaim: {
        // Leaving voids its claims on every starting peer (a claim counts while its node is
        // live); a running peer that counted them adopts its objects as a dead node's.
        PublishTiming(true);
        io.timing_w.WaitForAcknowledgments(1);
        for (int i = 0; i < world->body_count(); ++i) world->SetOwned(i, false);
        throw dds::DdsError(
            "object " + std::to_string(d.lost_object) + " is claimed at start by this node (" +
            std::to_string(me) + ") and by node " + std::to_string(d.lost_to) +
            ", which keeps it (the node already running, else the lower node id); give each "
            "object to one node's --own (or use --own none to join with no objects)");
      }
      case ownership::StartupVerdict::kMissing: {
        std::string list_text;
        for (uint32_t n : agent.partition_peers) {
          if (!agent.members.Live(n))
            list_text += (list_text.empty() ? "" : ", ") + std::to_string(n);
        }
        if (list_text.empty())
          list_text = "claiming objects " + std::to_string(d.unclaimed.front());
        throw dds::DdsError("peers " + list_text + " did not appear within " +
                            std::to_string(opt.startup_timeout_s) + " s on domain " +
                            std::to_string(opt.domain));
      }
    }
  }
}

void SimNode::Impl::InstallStartupOwners(const ownership::StartupDecision& d) {
  for (const auto& [o, n] : d.overlaps_won) {
    spdlog::warn(
        "sim_node {}: object {} is claimed at start by node {} too; this node keeps it (the lower "
        "node id), node {} stops",
        me, o, n, n);
  }
  for (const auto& [id, owner] : d.owners) {
    const int i = world->IndexOf(static_cast<int>(id));
    // A claim newer than the initial ones (a state of a peer that runs already, taken as any
    // state while this node waited) stays.
    if (owner == me || agent.claims.Known(i).epoch > 1) continue;
    agent.claims.Set(i, owner ? Claim{owner, 1} : Claim{0, 0});
    world->SetOwned(i, false);
    // The claim's state (step 0) is the object's until its owner's states come, and the
    // evidence that it lives there should that owner die at once; a state that came from
    // that owner meanwhile is newer.
    if (owner == 0 || remote.at(i).valid) continue;
    if (const RemoteState* claimed = agent.ClaimedState(i, owner)) remote.at(i) = *claimed;
  }
  for (uint32_t id : d.adopted) {
    const int i = world->IndexOf(static_cast<int>(id));
    spdlog::warn(
        "sim_node {}: object {} was claimed by no node within --startup-timeout ({} s); this node "
        "adopts it (object id mod the {} live nodes)",
        me, id, opt.startup_timeout_s, agent.members.LiveNodes(me, true).size());
    agent.claims.Set(i, {me, 1});
    world->SetOwned(i, true);
    PublishSpec(i);
    PublishOwnership(i, OWNERSHIP_CLAIM, 0, me, 1);
  }
  PublishOwnedStates(true);
  PublishTiming();
  spdlog::info("sim_node {}: starts the world with its {} objects", me, OwnedCount());
}

void SimNode::Impl::JoinRunningWorld() {
  // A node joining a running world starts with no objects (the balancer may give it
  // some) at the slowest live node's step, from the latest published states.
  agent.joining = true;
  for (int i = 0; i < world->body_count(); ++i) {
    if (Owns(i)) {
      // Owner unknown, epoch kept: an old claim in the history a new participant receives
      // (a hand-over to this node before a freeze) is then no news; the owner's states tell.
      agent.claims.Set(i, {0, agent.claims.Known(i).epoch});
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
    bool all = agent.members.LiveNodes(me, false).empty() ||
               ownership::StepGate::SlowestPeerStep(agent.members, Clock::now()) !=
                   ownership::StepGate::kNoPeer;
    for (int i = 0; i < world->body_count(); ++i) all = all && (Owns(i) || remote.at(i).valid);
    if (all) break;
    WaitStep(&waited);
  }
  const uint64_t slowest = ownership::StepGate::SlowestPeerStep(agent.members, Clock::now());
  world->SetStep(slowest == ownership::StepGate::kNoPeer ? world->step()
                                                         : static_cast<int64_t>(slowest));
  completed_step = world->step();
  ApplyRemoteStates();
  spdlog::info("sim_node {}: joined a running world at step {}", me, world->step());
  agent.joining = false;
  agent.quorum.Defer(ownership::After(Clock::now(), ownership::Membership::kHearS));
  agent.joined_at = Clock::now();
  agent.orphan_watch_from = Clock::now();
  PublishTiming();
}

// ---- leaving ---------------------------------------------------------------------------
void SimNode::Impl::Leave() {
  ProcessIncoming();
  const std::vector<uint32_t> targets = agent.members.LiveNodes(me, false);
  int k = 0;
  for (int i = 0; i < world->body_count(); ++i) {
    if (!Owns(i)) continue;
    if (!targets.empty()) {
      const uint32_t to = targets[k++ % targets.size()];
      const uint32_t epoch = agent.claims.Known(i).epoch + 1;
      PublishOwnership(i, OWNERSHIP_HANDOVER, me, to, epoch);
      agent.claims.Set(i, {to, epoch});
      ++agent.counts.handed_over;
    }
    UnregisterState(i, agent.claims.Known(i).epoch);
    world->SetOwned(i, false);
  }
  PublishTiming(true);
  io.own_w.WaitForAcknowledgments(2);
  io.timing_w.WaitForAcknowledgments(1);
  if (agent.counts.handed_over)
    spdlog::info("sim_node {}: handed {} objects over to {} nodes", me, agent.counts.handed_over,
                 targets.size());
}

}  // namespace dsim
