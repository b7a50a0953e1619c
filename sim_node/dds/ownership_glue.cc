// The node's side of the ownership protocol: Ownership messages and the samples that carry
// claims go in, the decisions of ownership/ (ClaimTable, Migration, AdoptionRule, StepGate,
// FreezeGuard) come out as integrated objects and published claims.
#include <ModalStatePubSubTypes.h>
#include <OwnershipPubSubTypes.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <cmath>

#include "common/realtime.h"
#include "physics/ballistic.h"
#include "sim_node/dds/sim_node_impl.h"
#include "wire/wire.h"

namespace dsim {

using ownership::AdoptionRule;

// ---- claims -----------------------------------------------------------------------------
void SimNode::Impl::Take(uint32_t owner, int i, uint32_t epoch) {
  if (agent.Take(owner, i, epoch)) {
    world->SetOwned(i, false);
    meter.RestartSmoothing();
    spdlog::info("sim_node {}: object {} now belongs to node {} (epoch {}); releasing it", me,
                 world->body(i).id, owner, epoch);
  }
}

void SimNode::Impl::TakeOwnership(int i, const ObjectState& s, uint32_t epoch) {
  meter.RestartSmoothing();
  meter.ClearObjectCost(i);
  agent.Took(i, epoch);
  world->SetState(i, s);
  world->SetOwned(i, true);
  remote.at(i).valid = false;
  PublishSpec(i);
  PublishState(i);
}

// The state this node handed over is the latest the world has of the object until its new
// owner publishes: if that owner dies at once, it is what the adopter starts from (and the
// evidence that the object lived there).
void SimNode::Impl::RememberHandedOver(int i, uint32_t epoch) {
  RemoteState& r = remote.at(i);
  r.valid = true;
  r.step = static_cast<uint64_t>(world->step());
  r.epoch = epoch;
  r.written_ns = RealtimeNowNs();
  r.state = world->body(i).state;
}

void SimNode::Impl::ProcessOwnership() {
  Ownership o;
  SampleInfo info;
  while (io.own_r->take_next_sample(&o, &info) == ReturnCode_t::RETCODE_OK) {
    if (!info.valid_data || io.FromMe(info)) continue;
    const int i = world->IndexOf(static_cast<int>(o.object_id()));
    if (i < 0) {
      Reject("Ownership.unknown_object", "object " + std::to_string(o.object_id()));
      continue;
    }
    if (o.kind() == OWNERSHIP_OFFER || o.kind() == OWNERSHIP_ACCEPT ||
        o.kind() == OWNERSHIP_REFUSE) {
      HandleNegotiation(o, info, i);
      continue;
    }
    if (o.kind() == OWNERSHIP_CLAIM) {
      HandleClaim(o, info, i);
      continue;
    }
    const TransferVerdict v = agent.JudgeTransfer(o, i, NodeEndpoints::ParticipantOf(info));
    if (v.kind == TransferVerdict::kIgnore) continue;
    if (v.kind == TransferVerdict::kHistory) {
      ++agent.counts.history_skipped;  // moves a joining node learns from the states instead
      continue;
    }
    if (v.kind == TransferVerdict::kRefuse) {
      Reject("Ownership.not_the_owner", v.detail);
      continue;
    }
    ObjectState s = world->body(i).state;
    const std::string why = wire::FromOwnership(o, world->body(i).model->mode_count(), &s);
    if (!why.empty()) {
      Reject("Ownership.invalid", why);
      continue;
    }
    if (v.kind == TransferVerdict::kToMe) {
      // Installed between steps (ApplyPendingHandOvers), never in the middle of one.
      agent.HoldHandOver(i, o.step(), o.epoch(), s);
      spdlog::info("sim_node {}: node {} hands over object {} after step {}", me, o.from_node(),
                   o.object_id(), o.step());
    } else {
      Take(o.to_node(), i, o.epoch());
      RemoteState& r = remote.at(i);
      r.valid = true;
      r.step = o.step();
      r.epoch = o.epoch();
      r.written_ns = info.source_timestamp.to_ns();
      r.state = s;
    }
  }
}

// Initial claims count while this node starts with claims of its own (StartupClaims); a
// running node, or one joining, takes none: a claim never moves an object of a running world.
void SimNode::Impl::HandleClaim(const Ownership& o, const SampleInfo& info, int i) {
  if (!agent.TakesClaims()) {
    ++agent.counts.history_skipped;
    return;
  }
  RemoteState r;
  r.state = world->body(i).state;
  std::string why = wire::FromOwnership(o, world->body(i).model->mode_count(), &r.state);
  r.valid = true;
  r.step = 0;
  r.epoch = 1;
  r.written_ns = info.source_timestamp.to_ns();
  if (why.empty()) why = agent.OnClaim(o, i, NodeEndpoints::ParticipantOf(info), r);
  if (!why.empty())
    Reject("Ownership.invalid", "claim of object " + std::to_string(o.object_id()) + ": " + why);
}

// Hand-overs carry the state after the sender's step h; the receiver integrates the object
// from step h+1 on. Called between steps only. A receiver already past h extrapolates the
// state to its step (counted as skipped steps); one still before h waits.
void SimNode::Impl::ApplyPendingHandOvers() {
  for (const OwnershipAgent::DueHandOver& d : agent.TakeDueHandOvers(world->step()))
    ApplyHandOver(d.body, d.hold, d.state);
}

void SimNode::Impl::ApplyHandOver(int i, const ownership::HandOverHold& h,
                                  const ObjectState& state) {
  ObjectState s = state;
  const int64_t now = world->step();
  if (static_cast<int64_t>(h.step) < now) {
    MoveBallistically(&s, static_cast<double>(now - static_cast<int64_t>(h.step)) * scene.dt);
    agent.counts.skipped_steps += now - static_cast<int64_t>(h.step);
  }
  agent.migration.Installed(i, now);
  TakeOwnership(i, s, h.epoch);
  ++agent.counts.taken_over;
}

// ---- migration --------------------------------------------------------------------------
// An offer to this node, or the answer to one of ours. Offers are checked like claims: from
// the object's owner (its participant), for the epoch we know.
void SimNode::Impl::HandleNegotiation(const Ownership& o, const SampleInfo& info, int i) {
  if (o.kind() == OWNERSHIP_OFFER) {
    const ownership::OfferIn offer{o.from_node(), o.to_node(), o.epoch(), o.step(), o.cost_s()};
    const bool willing = opt.balance && !stop && !agent.Held();
    switch (agent.migration.OnOffer(i, offer, agent.claims.Known(i), FromNode(info, o.from_node()),
                                    agent.running && !agent.joining, willing, world->step(),
                                    Clock::now(), [this] { return Loads(); })) {
      case ownership::OfferVerdict::kIgnore:
        return;
      case ownership::OfferVerdict::kReject:
        Reject("Ownership.not_the_owner", "offer of object " + std::to_string(o.object_id()) +
                                              " from node " + std::to_string(o.from_node()));
        return;
      case ownership::OfferVerdict::kDecline:
        PublishNegotiation(i, OWNERSHIP_REFUSE, o.from_node(), me, o.step(),
                           o.epoch() != agent.claims.Known(i).epoch ? 0.0 : o.cost_s());
        return;
      case ownership::OfferVerdict::kAccept:
        PublishNegotiation(i, OWNERSHIP_ACCEPT, o.from_node(), me, o.step(), o.cost_s());
        return;
    }
    return;
  }
  // ACCEPT / REFUSE of our offer.
  agent.migration.OnAnswer(i, o.kind() == OWNERSHIP_ACCEPT, o.from_node(), o.to_node(),
                           FromNode(info, o.to_node()));
}

// Between steps: hand over the accepted objects whose hand-over step has come; forget
// offers that went unanswered and expectations whose sender is gone.
void SimNode::Impl::ApplyMigrations() {
  const uint64_t now = static_cast<uint64_t>(world->step());
  std::vector<ownership::Migration::Overdue> overdue;
  for (const auto& d :
       agent.migration.Tick(world->step(), Clock::now(), agent.claims, agent.members, &overdue)) {
    const int i = d.object;
    const uint32_t epoch = agent.claims.Known(i).epoch + 1;
    PublishOwnership(i, OWNERSHIP_HANDOVER, me, d.to, epoch);
    agent.claims.Set(i, {d.to, epoch});
    RememberHandedOver(i, epoch);
    UnregisterState(i, epoch);
    world->SetOwned(i, false);
    meter.RestartSmoothing();
    spdlog::info("sim_node {}: migrated object {} to node {} after step {}", me, world->body(i).id,
                 d.to, now);
  }
  for (const auto& e : overdue) {
    spdlog::warn(
        "sim_node {}: the hand-over of object {} from node {} due after step {} did not come; not "
        "waiting for it",
        me, world->body(e.object).id, e.from, e.step);
  }
}

// Once per step from --balance-start on, outside the cool-down and with no migration under
// way: the rule's offers.
void SimNode::Impl::MaybeOffer() {
  if (!opt.balance || stop || world->step() < opt.balance_start ||
      !agent.migration.MayOffer(world->step(), agent.claims.AnyHold()) || !meter.load().settled()) {
    return;
  }
  // The rule weighs objects in this node's T, which they make up together: each object's
  // measured cost (the CPU time of its computation, World's Body::cost_s) is scaled so that
  // the owned objects' costs sum to T. The measured costs are work; T is work times the speed
  // factor, and a receiver's cost is estimated from them in units of T (balancer::CostOn):
  // unscaled, a move from a node on 0.6 of a core to empty nodes on 0.45 looked half as
  // costly there as it was.
  std::vector<balancer::ObjectCost> mine;
  double measured = 0;
  for (int i = 0; i < world->body_count(); ++i) {
    if (Owns(i) && world->body(i).status == BodyStatus::kActive) {
      mine.push_back({i, meter.cost(i).cost_s(), {}, {}});
      measured += mine.back().cost_s;
    }
  }
  const double scale =
      measured > 0 && meter.load().iteration_s() > 0 ? meter.load().iteration_s() / measured : 1;
  for (auto& o : mine) o.cost_s *= scale;
  const std::vector<balancer::NodeLoad> loads = Loads();
  if (!balancer::MayOffer(me, loads, mine.size(), agent.balance)) return;
  // Where each lies: its broadphase neighbours, this node's by index and the others' counted
  // by their owner, so that the rule gives the objects next to the receiver's.
  std::vector<int> slot(static_cast<size_t>(world->body_count()), -1);
  for (size_t k = 0; k < mine.size(); ++k)
    slot[static_cast<size_t>(mine[k].id)] = static_cast<int>(k);
  auto note = [&](int a, int b) {
    const int k = slot[static_cast<size_t>(a)];
    if (k < 0) return;
    balancer::ObjectCost& o = mine[static_cast<size_t>(k)];
    if (slot[static_cast<size_t>(b)] >= 0) {
      o.near_mine.push_back(b);
      return;
    }
    if (Owns(b) || world->body(b).status != BodyStatus::kActive) return;
    const uint32_t owner = agent.claims.Current(b).owner;
    if (owner == 0 || owner == me) return;
    auto it = std::find_if(o.near_nodes.begin(), o.near_nodes.end(),
                           [&](const auto& e) { return e.first == owner; });
    if (it == o.near_nodes.end())
      o.near_nodes.emplace_back(owner, 1);
    else
      ++it->second;
  };
  for (const auto& [a, b] : world->broadphase_pairs()) {
    note(a, b);
    note(b, a);
  }
  const uint64_t hand_over_at =
      ownership::Migration::HandOverStep(world->step(), agent.gate.bound());
  for (const balancer::Transfer& t : balancer::Decide(me, loads, mine, agent.balance)) {
    spdlog::info("sim_node {}: offers {} objects ({:.3g} ms) to node {} for after step {}", me,
                 t.objects.size(), t.cost_s * 1e3, t.to, hand_over_at);
    for (int i : t.objects) {
      agent.migration.Offered(i, t.to, hand_over_at, Clock::now());
      PublishNegotiation(i, OWNERSHIP_OFFER, me, t.to, hand_over_at,
                         meter.cost(i).cost_s() * scale);
    }
  }
}

// ---- crash and orphan adoption ------------------------------------------------------------
void SimNode::Impl::AdoptFrom(uint32_t dead) {
  // A node that is leaving, or not yet part of the world (starting, joining: its peers do
  // not count it among the survivors), adopts nothing; it only learns who does.
  const bool me_in = !stop && agent.running && !agent.joining;
  const std::vector<uint32_t> survivors =
      AdoptionRule::Survivors(agent.members, dead, me, me_in, agent.joined_at, Clock::now());
  if (survivors.empty()) return;
  // When the dead node was last heard (its timings; a stalled world publishes no states), or
  // when it yielded (it has published no state since).
  const ownership::Peer* d = agent.members.Find(dead);
  const int64_t last_heard_ns =
      d->yielded ? d->yielded_ns
                 : RealtimeNowNs() - static_cast<int64_t>(Since(d->last_heard) * 1e9);
  for (int i = 0; i < world->body_count(); ++i) {
    // An object whose hand-over from the dead node to this one waits for its step is this
    // node's: it was handed over before the death.
    if (agent.claims.Current(i).owner != dead) continue;
    const uint32_t adopter =
        AdoptionRule::Adopter(static_cast<uint32_t>(world->body(i).id), survivors);
    // Two epochs on: a hand-over the dead node may have made just before (its epoch + 1, cut
    // off on its way) loses to the adoption wherever it arrives.
    const uint32_t old_epoch = agent.claims.Known(i).epoch;
    const uint32_t epoch = old_epoch + 2;
    if (adopter != me) {
      agent.claims.Set(i, {adopter, epoch});
      // The dead node's last state is the latest the world has of the object until the adopter
      // publishes: if the adopter is gone too (a cut that took both), it is what the next
      // adopter starts from, and the evidence that the object lived.
      if (remote.at(i).valid && remote.at(i).epoch == old_epoch) remote.at(i).epoch = epoch;
      continue;
    }
    // Only what the dead node was seen to simulate lately (AdoptionRule::SeenLately).
    if (!AdoptionRule::SeenLately(remote.at(i).valid, remote.at(i).epoch,
                                  agent.claims.Known(i).epoch, last_heard_ns,
                                  remote.at(i).written_ns)) {
      spdlog::info(
          "sim_node {}: object {} of node {} not adopted: no recent state of it from that node", me,
          world->body(i).id, dead);
      continue;
    }
    ObjectState s = world->body(i).state;
    if (remote.at(i).valid) {
      s = remote.at(i).state;
      MoveBallistically(&s, std::min(static_cast<double>(world->step() -
                                                         static_cast<int64_t>(remote.at(i).step)) *
                                         scene.dt,
                                     AdoptionRule::kMaxExtrapolationS));
    }
    TakeOwnership(i, s, epoch);
    ++agent.counts.adopted;
    PublishOwnership(i, OWNERSHIP_ADOPT, dead, me, epoch);
    spdlog::info("sim_node {}: adopted object {} of node {} (epoch {})", me, world->body(i).id,
                 dead, epoch);
  }
}

void SimNode::Impl::AdoptOrphans() {
  const bool active =
      agent.running && !commands.paused() && !agent.Held() && !agent.joining && !stop;
  if (!AdoptionRule::WatchesOrphans(active, me, agent.members.LiveNodes(me, true),
                                    Since(agent.orphan_watch_from),
                                    Since(remote.last_state_heard()))) {
    return;
  }
  const int64_t now_ns = RealtimeNowNs();
  for (int i = 0; i < world->body_count(); ++i) {
    if (Owns(i) || world->body(i).status == BodyStatus::kRemoved || !remote.at(i).valid) continue;
    const bool fixed = world->body(i).model->fixed();
    const double age = static_cast<double>(now_ns - remote.at(i).written_ns) * 1e-9;
    const int64_t behind = completed_step - static_cast<int64_t>(remote.at(i).step);
    if (!AdoptionRule::IsOrphan(age, behind, fixed, agent.gate.bound(), fixed_publish_period))
      continue;
    const uint32_t from = agent.claims.Known(i).owner;
    const uint32_t epoch =
        AdoptionRule::OrphanEpoch(agent.claims.Known(i).epoch, remote.at(i).epoch);
    ObjectState st = remote.at(i).state;
    MoveBallistically(
        &st, std::min(static_cast<double>(behind) * scene.dt, AdoptionRule::kMaxExtrapolationS));
    spdlog::warn(
        "sim_node {}: object {} (node {}, epoch {}) unpublished for {:.1f} s; adopted as an orphan",
        me, world->body(i).id, from, agent.claims.Known(i).epoch, age);
    TakeOwnership(i, st, epoch);
    ++agent.counts.orphans_adopted;
    PublishOwnership(i, OWNERSHIP_ADOPT, from, me, epoch);
  }
}

// ---- pacing -------------------------------------------------------------------------------
// Whether the step after the last completed one may go on: at a step's start (lock-step), or
// before its correction (bounded asynchrony), where world->step() is already the next.
bool SimNode::Impl::GateOpen() const { return agent.GateOpen(completed_step, Clock::now()); }

// Sync: every remote moving object has its state of exactly this step (or its owner is
// gone, leaving or unknown).
bool SimNode::Impl::HaveAllRemoteStates() const {
  for (int i = 0; i < world->body_count(); ++i) {
    if (Owns(i) || world->body(i).model->fixed() || world->body(i).status == BodyStatus::kRemoved)
      continue;
    const uint32_t owner = agent.claims.Known(i).owner;
    const ownership::Peer* p = agent.members.Find(owner);
    const bool owner_live = owner != 0 && p && p->alive && !p->leaving;
    if (!ownership::StepGate::RemoteStateReady(world->step(), owner_live, remote.at(i).valid,
                                               remote.at(i).step))
      return false;
  }
  return true;
}

// ---- freezes ------------------------------------------------------------------------------
// Whether this node is silent after a freeze. Called before anything is published (and on
// every liveliness check), so that a node that has not run for more than a lease notices
// it before it writes a single sample: its peers may have declared it dead meanwhile.
bool SimNode::Impl::Frozen() {
  const auto now = Clock::now();
  Clock::time_point froze_at;
  if (agent.freeze.Ran(now, &froze_at)) OnWake(froze_at, now);
  return agent.freeze.silent();
}

// This process did not run from froze_at to now (FreezeGuard).
void SimNode::Impl::OnWake(Clock::time_point froze_at, Clock::time_point now) {
  const double slept = std::chrono::duration<double>(now - froze_at).count();
  switch (agent.freeze.OnWake(froze_at, now, RealtimeNowNs(), agent.running, &agent.members)) {
    case ownership::WakeOutcome::kStarting:
      return;
    case ownership::WakeOutcome::kNoPeers:
      io.wake.TakeLost();
      spdlog::warn(
          "sim_node {}: did not run for {:.2f} s; no peer to adopt its objects, it goes on", me,
          slept);
      return;
    case ownership::WakeOutcome::kSilent:
      io.wake.TakeLost();
      agent.migration.DropOffers();
      spdlog::warn("sim_node {}: did not run for {:.2f} s; silent until its {} objects are adopted",
                   me, slept, OwnedCount());
      return;
  }
}

// Ends the silence after a freeze (FreezeGuard::EndSilence), or a yield whose node was declared
// dead meanwhile (QuorumGuard: it joins anew).
void SimNode::Impl::MaybeEndSilence() {
  if (agent.rejoin_due) {
    agent.rejoin_due = false;
    RejoinAnew();
    return;
  }
  if (!agent.freeze.silent()) return;
  if (agent.freeze.ShouldRediscover(agent.members, Clock::now())) {
    spdlog::warn(
        "sim_node {}: heard no peer {:.0f} s after a freeze; it opens a new participant, still "
        "silent",
        me, ownership::FreezeGuard::kRediscoverS);
    NewParticipant();
    return;
  }
  const int owned = OwnedCount();
  switch (agent.freeze.EndSilence(agent.members, owned, completed_step, agent.gate, Clock::now())) {
    case ownership::SilenceEnd::kNotSilent:
    case ownership::SilenceEnd::kStay:
      return;
    case ownership::SilenceEnd::kRejoin:
      spdlog::info("sim_node {}: its objects were adopted while it did not run; it joins anew", me);
      RejoinAnew();
      return;
    case ownership::SilenceEnd::kGoOn:
      spdlog::info("sim_node {}: its peers waited for it; it goes on with its {} objects", me,
                   owned);
      agent.quorum.Defer(ownership::After(Clock::now(), ownership::Membership::kHearS));
      return;
    case ownership::SilenceEnd::kGoOnUnheard:
      spdlog::warn(
          "sim_node {}: heard no peer for {:.0f} s after a freeze; it goes on with its {} objects",
          me, ownership::FreezeGuard::kSilenceUnheardS, owned);
      return;
  }
}

// Closes this node's DDS endpoints and opens them again on a new participant, which every peer
// discovers as a new one; the wake-ups the old readers left are dropped.
void SimNode::Impl::NewParticipant() {
  io.Close();
  OpenDds();
  io.wake.TakeLost();
}

// Joins anew, with no objects and a new participant, after a freeze or a yield its peers took
// for a death; the adopters' states replace what it held of its objects. The peers
// removed the old one when its lease ran out, and an endpoint of a participant that comes
// back under the same GUID is not always matched again: the side that did not expire the
// other keeps what it had acknowledged, the other never gets it again, and states of some
// peers stopped coming for good. A new participant is a new node to every peer, as a
// restarted process is. Migrations under way before the freeze are void: the peers that
// declared this node dead dropped them (an accepted hand-over would hold it back forever).
void SimNode::Impl::RejoinAnew() {
  for (int i = 0; i < world->body_count(); ++i) {
    if (Owns(i)) remote.at(i).valid = false;
  }
  agent.ForgetMigrations();
  agent.quorum.Reset();
  for (auto& [id, p] : agent.members.peers()) {
    p.live_states = false;
    p.heard_after_wake = false;
  }
  NewParticipant();
  ++agent.counts.rejoins;
  JoinRunningWorld();
}

}  // namespace dsim
