#include "sim_node/dds/sim_node.h"

#include "sim_node/dds/sim_node_impl.h"

#include <algorithm>
#include <chrono>
#include <ctime>
#include <cmath>
#include <condition_variable>
#include <deque>
#include <fstream>
#include <map>
#include <mutex>
#include <set>
#include <sstream>
#include <thread>

#include <CommandPubSubTypes.h>
#include <ModalStatePubSubTypes.h>
#include <NodeTimingPubSubTypes.h>
#include <ObjectSpecPubSubTypes.h>
#include <OwnershipPubSubTypes.h>
#include <PredictedPosePubSubTypes.h>
#include <PredictionEventPubSubTypes.h>
#include <SoundEventPubSubTypes.h>
#include <nlohmann/json.hpp>
#include <spdlog/spdlog.h>

#include <fastdds/dds/core/LoanableSequence.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>

#include "balancer/offload_rule.h"
#include "common/json_util.h"
#include "common/realtime.h"
#include "sim_node/claim_order.h"
#include "sim_node/dds/fault_injection.h"
#include "sim_node/dds/participant.h"
#include "sim_node/dds/wire.h"
#include "physics/scene.h"
#include "physics/world.h"

namespace dsim {

namespace {

FASTDDS_SEQUENCE(ModalStateSeq, ModalState);
FASTDDS_SEQUENCE(ObjectSpecSeq, ObjectSpec);

// CPU time of the calling thread (s): the physics runs on the main thread alone.
double ThreadCpuS() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

}  // namespace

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
      throw std::invalid_argument("--own: '" + item + "' is not an object id; use all, none or ids like 1,4,7");
    }
    o.ids.push_back(static_cast<int>(v));
  }
  return o;
}


// ---- configuration --------------------------------------------------------------------
void SimNode::Impl::Configure() {
  if (opt.node_id < 1 || opt.node_id > 255) throw std::invalid_argument("--node-id must be in 1..255");
  if (opt.nodes < 1 || opt.nodes > 255) throw std::invalid_argument("--nodes must be in 1..255");
  if (opt.async_bound < 1) throw std::invalid_argument("--async-bound must be >= 1");
  if (opt.rate_hz < 0 || !std::isfinite(opt.rate_hz)) throw std::invalid_argument("--rate must be >= 0");
  scene = LoadSceneFile(opt.scene_path);
  if (opt.dt > 0) {
    scene.dt = opt.dt;
    ValidateScene(scene);
  }
  world = std::make_unique<World>(scene);
  const int n = world->body_count();
  claims.resize(n);
  remote.resize(n);
  fixed_publish_period = std::max(1, static_cast<int>(std::floor(0.5 / scene.dt)));
  const OwnSpec own = ParseOwn(opt.own);
  std::set<int> listed(own.ids.begin(), own.ids.end());
  for (int id : listed) {
    if (world->IndexOf(id) < 0) {
      throw std::invalid_argument("--own: unknown object id " + std::to_string(id) + " in " + opt.scene_path);
    }
  }
  for (int i = 0; i < n; ++i) {
    // Default partition: objects in scene order, spread evenly (contiguous blocks) over
    // nodes 1..--nodes; every node computes the same.
    uint32_t owner = static_cast<uint32_t>(1 + (static_cast<int64_t>(i) * opt.nodes) / n);
    switch (own.kind) {
      case OwnSpec::kSpread: break;
      case OwnSpec::kAll: owner = me; break;
      // A node that owns nothing joins a running world: who owns what there, it learns from
      // the states (its --nodes need not be the world's; a guessed owner under epoch 1 would
      // make it refuse the real owner's states as a claim on the same epoch).
      case OwnSpec::kNone: owner = 0; break;
      case OwnSpec::kList: owner = listed.count(world->body(i).id) ? me : (owner == me ? 0 : owner); break;
    }
    claims[i] = {owner, owner ? 1u : 0u};
    world->SetOwned(i, owner == me);
  }
  balance.rule = balancer::ParseRule(opt.balance_rule);
  balance.dead_band = opt.balance_dead_band;
  balance.cooldown_steps = opt.balance_cooldown;
  balance.Validate();
  if (opt.balance_start < 0) throw std::invalid_argument("--balance-start must be >= 0");
  cost_ema.assign(n, 0.0);
  if (!opt.metrics_path.empty()) {
    metrics.open(opt.metrics_path);
    if (!metrics) throw std::invalid_argument("cannot write --metrics " + opt.metrics_path);
  }
  ConfigureMusic();
  OpenDds();
}

// The participant and every reader and writer of this node. Called again, with a new
// participant, when the node joins anew after a freeze (RejoinAfterFreeze).
void SimNode::Impl::OpenDds() {
  const std::string qos = dds::ResolveQosFile(opt.qos_file);
  dds::DiscoveryOptions discovery{opt.peers, opt.discovery_server, opt.identity_dir};
  participant = std::make_unique<dds::Participant>(opt.domain, "sim_node." + std::to_string(me), qos, nullptr, discovery);
  auto* spec_t = participant->GetTopic<ObjectSpecPubSubType>("ObjectSpec");
  auto* state_t = participant->GetTopic<ModalStatePubSubType>("ModalState");
  auto* timing_t = participant->GetTopic<NodeTimingPubSubType>("NodeTiming");
  auto* own_t = participant->GetTopic<OwnershipPubSubType>("Ownership");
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
  cmd_r = participant->CreateReader(participant->GetTopic<CommandPubSubType>("Command"), dds::qos::kCommand, &wake);
  if (stick_of.empty()) return;
  pose_r = participant->CreateReader(participant->GetTopic<PredictedPosePubSubType>("PredictedPose"),
                                     dds::qos::kSensorStream, &wake);
  if (instrument_of.empty()) return;
  alarm_r = participant->CreateReader(participant->GetTopic<PredictionEventPubSubType>("PredictionEvent"),
                                      dds::qos::kEventLog, &wake);
  sound_w = participant->CreateWriter(participant->GetTopic<SoundEventPubSubType>("SoundEvent"), dds::qos::kEventLog);
}

// The claim on body i as this node knows it, a hand-over to it that waits for its step
// included (claim_order.h orders claims).
auto SimNode::Impl::Current(int i) const -> Claim {
  auto p = pending.find(i);
  if (p != pending.end() && HandOverHolds(p->second, claims[i])) return {me, p->second.epoch};
  return claims[i];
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

// Whether the sample was written by the participant that publishes node n's NodeTiming.
bool SimNode::Impl::FromNode(const SampleInfo& info, uint32_t n) const {
  auto it = peers.find(n);
  return it != peers.end() && it->second.seen && it->second.participant == ParticipantOf(info);
}

// ---- publishing -----------------------------------------------------------------------
void SimNode::Impl::PublishSpec(int i) {
  if (Frozen()) return;
  ObjectSpec spec = dds::ToObjectSpec(world->body(i).model->description());
  spec.object_id(static_cast<uint32_t>(world->body(i).id));
  spec_w->write(&spec);
  bytes_sent += 4 + ObjectSpec::getCdrSerializedSize(spec);
}

void SimNode::Impl::PublishState(int i) {
  ModalState m = dds::ToModalState(world->body(i), me, claims[i].epoch, static_cast<uint64_t>(world->step()));
  // Checked after the conversion, right before the write: a freeze that falls between the
  // check and the write lets one state through after the wake, and the conversion of 75
  // modes is most of the time spent here.
  if (Frozen()) {
    ++silenced_states;
    return;
  }
  state_w->write(&m);
  bytes_sent += 4 + ModalState::getCdrSerializedSize(m);
}

void SimNode::Impl::PublishOwnedStates(bool all) {
  for (int i = 0; i < world->body_count(); ++i) {
    if (!Owns(i)) continue;
    if (world->body(i).status == BodyStatus::kRemoved) continue;
    const bool fixed = world->body(i).model->fixed();
    if (all || !fixed || world->step() % fixed_publish_period == 0 || IsStick(i)) PublishState(i);
  }
}

// The measured cost of the owned objects per step (s), as the balancer weighs them.
double SimNode::Impl::OwnedCost() const {
  double c = 0;
  for (int i = 0; i < world->body_count(); ++i) {
    if (Owns(i)) c += cost_ema[static_cast<size_t>(i)];
  }
  return c;
}

bool SimNode::Impl::IsStick(int i) const {
  for (const auto& [sensor, body] : stick_of) {
    if (body == i) return true;
  }
  return false;
}

int SimNode::Impl::OwnedCount() const {
  int n = 0;
  for (int i = 0; i < world->body_count(); ++i) n += Owns(i);
  return n;
}

void SimNode::Impl::PublishTiming(bool leaving) {
  // A joining node is not part of the world yet: a timing of its step 0 would hold the
  // running nodes back (bounded asynchrony) while it waits for their states.
  if (Frozen() || joining) return;
  NodeTiming t;
  t.node_id(me);
  t.step(static_cast<uint64_t>(completed_step));  // never a step still in progress
  t.iter_s(last_iter_s);
  t.smoothed_iter_s(smoothed_iter_s);
  t.wait_s(last_wait_s);
  t.objects(static_cast<uint32_t>(OwnedCount()));
  t.cost_s(OwnedCost());
  t.leaving(leaving);
  timing_w->write(&t);
  bytes_sent += 4 + NodeTiming::getCdrSerializedSize(t);
  last_timing_publish = Clock::now();
}

void SimNode::Impl::PublishOwnership(int i, uint32_t kind, uint32_t from, uint32_t to, uint32_t epoch) {
  if (Frozen()) return;
  Ownership o = dds::ToOwnership(world->body(i), kind, from, to, epoch, static_cast<uint64_t>(world->step()));
  own_w->write(&o);
  bytes_sent += 4 + Ownership::getCdrSerializedSize(o);
}

void SimNode::Impl::Reject(const std::string& kind, const std::string& detail) {
  if (rejected[kind]++ == 0) spdlog::warn("sim_node {}: rejected {} ({}); further ones are counted", me, kind, detail);
}

// The state this node handed over is the latest the world has of the object until its new
// owner publishes: if that owner dies at once, it is what the adopter starts from (and the
// evidence that the object lived there).
void SimNode::Impl::RememberHandedOver(int i, uint32_t epoch) {
  RemoteState& r = remote[i];
  r.valid = true;
  r.step = static_cast<uint64_t>(world->step());
  r.epoch = epoch;
  r.written_ns = RealtimeNowNs();
  r.state = world->body(i).state;
}

// ---- receiving ------------------------------------------------------------------------
void SimNode::Impl::Take(uint32_t object_owner_new, int i, uint32_t epoch) {
  // Ownership of body i moved to object_owner_new with `epoch`.
  const bool was_mine = Owns(i);
  claims[i] = {object_owner_new, epoch};
  auto p = pending.find(i);
  if (p != pending.end() && !HandOverHolds(p->second, claims[i])) pending.erase(p);
  if (was_mine && object_owner_new != me) {
    world->SetOwned(i, false);
    offers_out.erase(i);
    restart_smoothing = true;
    ++released;
    spdlog::info("sim_node {}: object {} now belongs to node {} (epoch {}); releasing it", me,
                 world->body(i).id, object_owner_new, epoch);
  }
}

// Once the node runs it reads states best-effort only (see dsim.state_live in the profiles):
// the joining reader goes once every live peer that owns objects has been heard through the
// live reader (discovery matches the two readers at different times, through a discovery
// server hundreds of milliseconds apart; until then the joining reader carries the states).
void SimNode::Impl::MaybeDropJoinReader() {
  if (!state_r) return;
  for (const auto& [id, p] : peers) {
    if (p.seen && p.alive && !p.leaving && p.objects > 0 && !p.live_states) return;
  }
  ProcessStates();
  participant->DeleteReader(state_r);
  state_r = nullptr;
}

void SimNode::Impl::ProcessStates() {
  if (state_r) ProcessStates(state_r);
  ProcessStates(live_r);
  RetryHeldStates();
}

// States held for an owner not known yet: handled once it is, refused after kHoldS.
void SimNode::Impl::RetryHeldStates() {
  for (auto it = held_states.begin(); it != held_states.end();) {
    auto peer = peers.find(it->second.state.owner_node());
    if (peer != peers.end() && peer->second.seen) {
      const Arrival a = it->second;
      it = held_states.erase(it);
      HandleState(a.state, a.info);
    } else if (Since(it->second.first_seen) > kHoldS) {
      Reject("ModalState.unknown_owner", "object " + std::to_string(it->second.state.object_id()) +
                                             " claimed by unknown node " + std::to_string(it->second.state.owner_node()));
      it = held_states.erase(it);
    } else {
      ++it;
    }
  }
}

void SimNode::Impl::ProcessStates(DataReader* reader) {
  // Taken in batches: one lock of the reader's history per batch, not per sample.
  ModalStateSeq data;
  SampleInfoSeq infos;
  while (reader->take(data, infos, 512) == ReturnCode_t::RETCODE_OK) {
    for (ModalStateSeq::size_type k = 0; k < data.length(); ++k) {
      if (!infos[k].valid_data || FromMe(infos[k])) continue;
      if (reader == live_r) {
        auto p = peers.find(data[k].owner_node());
        if (p != peers.end() && FromNode(infos[k], p->first)) p->second.live_states = true;
      }
      HandleState(data[k], infos[k]);
    }
    reader->return_loan(data, infos);
  }
}

void SimNode::Impl::HandleState(const ModalState& m, const SampleInfo& info) {
  const int i = world->IndexOf(static_cast<int>(m.object_id()));
  if (i < 0) {
    // An object of a live peer that this node does not have: one added to the running world
    // before this node joined. It joins at a step boundary once its spec is known.
    auto owner = peers.find(m.owner_node());
    const bool owner_known = owner != peers.end() && owner->second.seen;
    const bool from_peer = m.owner_node() != me && (!owner_known || FromNode(info, m.owner_node()));
    auto a = arriving.find(m.object_id());
    if (!from_peer || (a == arriving.end() && arriving.size() >= kMaxArriving)) {
      Reject("ModalState.unknown_object", "object " + std::to_string(m.object_id()));
      return;
    }
    if (a == arriving.end()) {
      a = arriving.emplace(m.object_id(), Arrival{m, info, Clock::now()}).first;
    } else if (m.step() >= a->second.state.step()) {
      a->second.state = m;
      a->second.info = info;
    }
    return;
  }
  if (m.owner_node() == me) {
    Reject("ModalState.wrong_owner", "a state in this node's name from another participant");
    return;
  }
  const Claim c = Current(i);
  if (m.epoch() < c.epoch) {
    ++stale_dropped;  // a state sent before an ownership change we already know: normal
    return;
  }
  if (m.epoch() > c.epoch) {
    auto peer = peers.find(m.owner_node());
    if (peer == peers.end() || !peer->second.seen) {
      // A node whose NodeTiming has not come yet (discovery matches the topics at different
      // times; a joining node gets the states' history at once). The newest such state per
      // object waits for it a while (RetryHeldStates): a transient-local history is sent once.
      auto h = held_states.find(i);
      if (h == held_states.end()) {
        held_states.emplace(i, Arrival{m, info, Clock::now()});
      } else if (std::make_pair(m.epoch(), m.step()) >= std::make_pair(h->second.state.epoch(), h->second.state.step())) {
        h->second.state = m;
        h->second.info = info;
      }
      return;
    }
  }
  const bool owner_conflict = m.epoch() == c.epoch && m.owner_node() != c.owner;
  // Two nodes claiming one object under one epoch: the lower node id keeps it, on every
  // node alike (claim_order.h). A node that loses its claim so releases the object.
  if (owner_conflict && !ClaimSupersedes(m.epoch(), m.owner_node(), c.epoch, c.owner)) {
    Reject("ModalState.wrong_owner", "object " + std::to_string(m.object_id()) + " from node " +
                                          std::to_string(m.owner_node()));
    return;
  }
  const bool new_claim = m.epoch() > c.epoch || owner_conflict;
  ++states_received;
  RemoteState candidate;
  candidate.state = world->body(i).state;
  const std::string why = dds::FromModalState(m, world->body(i).model->mode_count(), &candidate.state);
  if (!why.empty()) {
    Reject("ModalState.invalid", why);
    return;
  }
  // The owner's participant is known from its NodeTiming (its very first states may come
  // before that): a state from another participant in its name is refused, and a state
  // that would move ownership needs the owner to be known.
  auto owner_peer = peers.find(m.owner_node());
  const bool owner_known = owner_peer != peers.end() && owner_peer->second.seen;
  if ((owner_known && !FromNode(info, m.owner_node())) || (new_claim && !owner_known)) {
    Reject("ModalState.wrong_participant", "object " + std::to_string(m.object_id()) + " in the name of node " +
                                               std::to_string(m.owner_node()) + " from another participant");
    return;
  }
  if (new_claim) Take(m.owner_node(), i, m.epoch());
  RemoteState& r = remote[i];
  // (A lower claimant's state replaces the other claimant's of the same epoch, step or not.)
  if (!new_claim && r.valid && (m.epoch() < r.epoch || (m.epoch() == r.epoch && m.step() <= r.step))) return;
  candidate.valid = true;
  candidate.step = m.step();
  candidate.epoch = m.epoch();
  candidate.written_ns = info.source_timestamp.to_ns();
  r = std::move(candidate);
  last_state_heard = Clock::now();
}

void SimNode::Impl::ProcessTimings() {
  NodeTiming t;
  SampleInfo info;
  while (timing_r->take_next_sample(&t, &info) == ReturnCode_t::RETCODE_OK) {
    if (!info.valid_data || FromMe(info)) continue;
    const std::string why = dds::ValidateNodeTiming(t);
    if (!why.empty()) {
      Reject("NodeTiming.invalid", why);
      continue;
    }
    if (t.node_id() == me) {
      Reject("NodeTiming.duplicate_node_id", "another participant publishes as node " + std::to_string(me));
      continue;
    }
    Peer& p = peers[t.node_id()];
    const std::string who = ParticipantOf(info);
    if (p.seen && p.participant != who) {
      if (p.alive && Since(p.last_heard) < kLeaseS) {
        Reject("NodeTiming.duplicate_node_id", "two participants publish as node " + std::to_string(t.node_id()));
        continue;
      }
      spdlog::info("sim_node {}: node {} restarted (new participant)", me, t.node_id());
    }
    // Heard while this node was still starting: it was in the world before this one (or
    // with it, in the initial partition), as far as any node can tell.
    if (!p.seen || !p.alive || p.participant != who) p.first_heard = running ? Clock::now() : Clock::time_point::min();
    p.participant = who;
    if (!p.alive && !t.leaving()) {
      spdlog::warn("sim_node {}: node {} is publishing again after it was declared dead", me, t.node_id());
    }
    p.seen = true;
    p.alive = true;
    p.suspect = false;
    p.last_heard = Clock::now();
    p.step = std::max(p.step, t.step());
    p.smoothed_iter_s = t.smoothed_iter_s();
    p.objects = t.objects();
    p.cost_s = t.cost_s();
    p.leaving = p.leaving || t.leaving();
    const int64_t written = info.source_timestamp.to_ns();
    if (silent && written >= decide_after_ns) p.step_after_wake = static_cast<int64_t>(t.step());
    if (written >= woke_ns) p.heard_after_wake = true;  // not one that waited in the socket
    p.writer = info.publication_handle;
    writer_to_node[info.publication_handle] = t.node_id();
  }
}

void SimNode::Impl::ApplyHandOver(int i, const Pending& h) {
  ObjectState s = h.state;
  const int64_t now = world->step();
  if (static_cast<int64_t>(h.step) < now) {
    Extrapolate(&s, static_cast<double>(now - static_cast<int64_t>(h.step)) * scene.dt);
    skipped_steps += now - static_cast<int64_t>(h.step);
  }
  if (expected_in.count(i)) {
    ++migrations_in;
    cooldown_until = std::max(cooldown_until, now + balance.cooldown_steps);
  }
  TakeOwnership(i, s, h.epoch);
  ++taken_over;
}

// This node owns body i from now on, with state s: it integrates it, stops treating it as
// remote and announces its model and state under the new epoch.
void SimNode::Impl::TakeOwnership(int i, const ObjectState& s, uint32_t epoch) {
  restart_smoothing = true;
  cost_ema[static_cast<size_t>(i)] = 0;
  expected_in.erase(i);
  world->SetState(i, s);
  claims[i] = {me, epoch};
  world->SetOwned(i, true);
  remote[i].valid = false;
  PublishSpec(i);
  PublishState(i);
}

// ---- migration ------------------------------------------------------------------------
void SimNode::Impl::PublishNegotiation(int i, uint32_t kind, uint32_t from, uint32_t to, uint64_t step, double cost_s) {
  if (Frozen()) return;
  Ownership o;
  o.object_id(static_cast<uint32_t>(world->body(i).id));
  o.kind(kind);
  o.from_node(from);
  o.to_node(to);
  o.epoch(claims[i].epoch);
  o.step(step);
  o.q_WB({1, 0, 0, 0});
  o.mode_count(static_cast<uint32_t>(world->body(i).model->mode_count()));
  o.cost_s(cost_s);
  own_w->write(&o);
  bytes_sent += 4 + Ownership::getCdrSerializedSize(o);
}

std::vector<balancer::NodeLoad> SimNode::Impl::Loads() const {
  std::vector<balancer::NodeLoad> v;
  const int n = OwnedCount();
  v.push_back({me, smoothed_iter_s, n, !stop, n ? OwnedCost() / n : 0.0});
  for (const auto& [id, p] : peers) {
    if (!p.seen || !p.alive || p.leaving) continue;
    v.push_back({id, p.smoothed_iter_s, static_cast<int>(p.objects), true, p.objects ? p.cost_s / p.objects : 0.0});
  }
  return v;
}

// An offer to this node, or the answer to one of ours. Offers are checked like claims: from
// the object's owner (its participant), for the epoch we know.
void SimNode::Impl::HandleNegotiation(const Ownership& o, const SampleInfo& info, int i) {
  if (o.kind() == OWNERSHIP_OFFER) {
    // Not for us, or an old offer from the history a joining node receives: ignored.
    if (o.to_node() != me || !running || joining || o.step() < static_cast<uint64_t>(world->step())) return;
    if (o.epoch() != claims[i].epoch && FromNode(info, o.from_node())) {
      // Offered under an epoch this node does not know yet (a hand-over still on its way)
      // or no longer: declined, not an error.
      ++offers_declined;
      PublishNegotiation(i, OWNERSHIP_REFUSE, o.from_node(), me, o.step(), 0.0);
      return;
    }
    const bool valid = o.from_node() == claims[i].owner && o.epoch() == claims[i].epoch && FromNode(info, o.from_node()) &&
                       std::isfinite(o.cost_s()) && o.cost_s() >= 0;
    if (!valid) {
      Reject("Ownership.not_the_owner", "offer of object " + std::to_string(o.object_id()) + " from node " +
                                            std::to_string(o.from_node()));
      return;
    }
    // The receiver's cap (AcceptCap): what it takes in one cool-down window, in its own time.
    bool accept = opt.balance && !stop && !silent && !InCooldown() && !expected_in.count(i);
    if (accept) {
      const auto loads = Loads();
      const double cap = balancer::AcceptCap(me, loads, balance);
      const balancer::NodeLoad* from = nullptr;
      for (const auto& l : loads) {
        if (l.node == o.from_node()) from = &l;
      }
      const double c = from ? balancer::CostOn(*from, loads.front(), o.cost_s()) : o.cost_s();
      accept = from && (accepted_cost_s + c <= cap || (accepted_cost_s == 0 && c <= 1.5 * cap));
      if (accept) accepted_cost_s += c;
    }
    if (accept) {
      expected_in[i] = {o.from_node(), o.step(), Clock::now(), Clock::time_point()};
      PublishNegotiation(i, OWNERSHIP_ACCEPT, o.from_node(), me, o.step(), o.cost_s());
    } else {
      ++offers_declined;
      PublishNegotiation(i, OWNERSHIP_REFUSE, o.from_node(), me, o.step(), o.cost_s());
    }
    return;
  }
  // ACCEPT / REFUSE of our offer.
  auto it = offers_out.find(i);
  if (o.from_node() != me || it == offers_out.end() || it->second.to != o.to_node() || !FromNode(info, o.to_node())) return;
  if (o.kind() == OWNERSHIP_REFUSE) {
    ++offers_refused;
    offers_out.erase(it);
  } else {
    it->second.accepted = true;
  }
}

// Between steps: hand over the accepted objects whose hand-over step has come; forget
// offers that went unanswered and expectations whose sender is gone.
void SimNode::Impl::ApplyMigrations() {
  const uint64_t now = static_cast<uint64_t>(world->step());
  for (auto it = offers_out.begin(); it != offers_out.end();) {
    const int i = it->first;
    const OfferOut& off = it->second;
    auto peer = peers.find(off.to);
    const bool receiver_live = peer != peers.end() && peer->second.alive && !peer->second.leaving;
    if (!Owns(i) || !receiver_live || (!off.accepted && Since(off.sent) > kOfferTimeoutS)) {
      it = offers_out.erase(it);
      continue;
    }
    if (off.accepted && now >= off.step) {
      const uint32_t epoch = claims[i].epoch + 1;
      PublishOwnership(i, OWNERSHIP_HANDOVER, me, off.to, epoch);
      claims[i] = {off.to, epoch};
      RememberHandedOver(i, epoch);
      ModalState m = dds::ToModalState(world->body(i), me, epoch, now);
      state_w->unregister_instance(&m, eprosima::fastdds::dds::HANDLE_NIL);
      world->SetOwned(i, false);
      restart_smoothing = true;
      ++migrations_out;
      cooldown_until = std::max(cooldown_until, static_cast<int64_t>(now) + balance.cooldown_steps);
      spdlog::info("sim_node {}: migrated object {} to node {} after step {}", me, world->body(i).id, off.to, now);
      it = offers_out.erase(it);
      continue;
    }
    ++it;
  }
  for (auto it = expected_in.begin(); it != expected_in.end();) {
    auto peer = peers.find(it->second.from);
    const bool sender_live = peer != peers.end() && peer->second.alive;
    ExpectedIn& e = it->second;
    if (now >= e.step && e.due_since == Clock::time_point()) e.due_since = Clock::now();
    const bool overdue = e.due_since != Clock::time_point() && Since(e.due_since) > kHandOverWaitS;
    if (overdue && sender_live && claims[it->first].owner == e.from) {
      spdlog::warn("sim_node {}: the hand-over of object {} from node {} due after step {} did not come; not waiting for it",
                   me, world->body(it->first).id, e.from, e.step);
    }
    if (!sender_live || claims[it->first].owner != e.from || overdue) {
      it = expected_in.erase(it);
    } else {
      ++it;
    }
  }
  if (offers_out.empty() && expected_in.empty() && !InCooldown()) accepted_cost_s = 0;
}

// An accepted hand-over due after step H holds this node at H until it has come (or the
// sender is gone), so the object is never without an integrating node for a step.
bool SimNode::Impl::AwaitingHandOver() const {
  const uint64_t now = static_cast<uint64_t>(world->step());
  for (const auto& [i, e] : expected_in) {
    if (now >= e.step && !pending.count(i)) return true;
  }
  return false;
}

// Once per step from --balance-start on, outside the cool-down and with no migration under
// way: the rule's offers.
void SimNode::Impl::MaybeOffer() {
  if (!opt.balance || stop || world->step() < opt.balance_start || InCooldown() || !offers_out.empty() ||
      !expected_in.empty() || !pending.empty()) {
    return;
  }
  std::vector<balancer::ObjectCost> mine;
  for (int i = 0; i < world->body_count(); ++i) {
    if (Owns(i) && world->body(i).status == BodyStatus::kActive) mine.push_back({i, cost_ema[static_cast<size_t>(i)]});
  }
  const uint64_t hand_over_at = static_cast<uint64_t>(world->step() + opt.async_bound + 2);
  for (const balancer::Transfer& t : balancer::Decide(me, Loads(), mine, balance)) {
    spdlog::info("sim_node {}: offers {} objects ({:.3g} ms) to node {} for after step {}", me, t.objects.size(),
                 t.cost_s * 1e3, t.to, hand_over_at);
    for (int i : t.objects) {
      offers_out[i] = {t.to, hand_over_at, Clock::now(), false};
      PublishNegotiation(i, OWNERSHIP_OFFER, me, t.to, hand_over_at, cost_ema[static_cast<size_t>(i)]);
      ++offers_sent;
    }
  }
}

void SimNode::Impl::UpdateCosts() {
  for (int i = 0; i < world->body_count(); ++i) {
    if (!Owns(i)) continue;
    double& c = cost_ema[static_cast<size_t>(i)];
    const double now = world->body(i).cost_s;
    c = c == 0 ? now : (1 - opt.smoothing) * c + opt.smoothing * now;
  }
}

void SimNode::Impl::ProcessOwnership() {
  Ownership o;
  SampleInfo info;
  while (own_r->take_next_sample(&o, &info) == ReturnCode_t::RETCODE_OK) {
    if (!info.valid_data || FromMe(info)) continue;
    const int i = world->IndexOf(static_cast<int>(o.object_id()));
    if (i < 0) {
      Reject("Ownership.unknown_object", "object " + std::to_string(o.object_id()));
      continue;
    }
    if (o.kind() == OWNERSHIP_OFFER || o.kind() == OWNERSHIP_ACCEPT || o.kind() == OWNERSHIP_REFUSE) {
      HandleNegotiation(o, info, i);
      continue;
    }
    // Stale, already known (our own too), or a second claim under the epoch known that
    // loses to it (claim_order.h: the lower node id's holds).
    const Claim c = Current(i);
    if (!ClaimSupersedes(o.epoch(), o.to_node(), c.epoch, c.owner)) continue;
    if (o.kind() != OWNERSHIP_HANDOVER && o.kind() != OWNERSHIP_ADOPT) continue;
    // A hand-over comes from the object's current owner; an adoption names a known node
    // and takes the object from its owner. Claims from anyone else are refused.
    auto known = [&](uint32_t n) { return n == me || (peers.count(n) && peers.at(n).seen); };
    // From the owner this node knows, or two or more epochs ahead of it: then the claimant
    // held the epoch in between (a chain of hand-overs whose first link is still on its way).
    // Or a lower node's claim under the epoch known, which was raised from the same owner.
    const bool from_owner = o.from_node() == claims[i].owner || o.epoch() > claims[i].epoch + 1 || o.epoch() == c.epoch;
    const uint32_t claimant = o.kind() == OWNERSHIP_HANDOVER ? o.from_node() : o.to_node();
    if (!from_owner || !known(o.to_node()) || (o.from_node() != me && !known(o.from_node())) ||
        !FromNode(info, claimant)) {
      if (!running || joining) {
        // The history a joining node receives: moves it learns from the states instead.
        ++ownership_history_skipped;
        continue;
      }
      Reject("Ownership.not_the_owner", "object " + std::to_string(o.object_id()) + " from node " +
                                             std::to_string(o.from_node()) + " to " + std::to_string(o.to_node()));
      continue;
    }
    ObjectState s = world->body(i).state;
    const std::string why = dds::FromOwnership(o, world->body(i).model->mode_count(), &s);
    if (!why.empty()) {
      Reject("Ownership.invalid", why);
      continue;
    }
    if (o.to_node() == me) {
      if (o.kind() == OWNERSHIP_ADOPT) continue;  // an adoption in our name we did not make
      // Installed between steps (ApplyPendingHandOvers), never in the middle of one.
      pending[i] = Pending{o.step(), o.epoch(), s};
      spdlog::info("sim_node {}: node {} hands over object {} after step {}", me, o.from_node(), o.object_id(), o.step());
    } else {
      Take(o.to_node(), i, o.epoch());
      RemoteState& r = remote[i];
      r.valid = true;
      r.step = o.step();
      r.epoch = o.epoch();
      r.written_ns = info.source_timestamp.to_ns();
      r.state = s;
    }
  }
}

// Commands: validated, then applied at their step (0: at once) by every node; object
// commands act where the object is owned.
void SimNode::Impl::ProcessCommands() {
  Command c;
  SampleInfo info;
  while (cmd_r->take_next_sample(&c, &info) == ReturnCode_t::RETCODE_OK) {
    if (!info.valid_data) continue;
    std::ostringstream writer;
    writer << info.sample_identity.writer_guid();
    if (!seen_commands.insert({writer.str(), c.command_id()}).second) continue;  // duplicate
    const std::string why = ValidateCommand(c);
    if (!why.empty()) {
      Reject("Command.invalid", why);
      continue;
    }
    if (c.step() > static_cast<uint64_t>(world->step())) {
      scheduled.push_back(c);
    } else {
      ApplyCommand(c);
    }
  }
  for (auto it = scheduled.begin(); it != scheduled.end();) {
    if (it->step() <= static_cast<uint64_t>(world->step())) {
      ApplyCommand(*it);
      it = scheduled.erase(it);
    } else {
      ++it;
    }
  }
}

std::string SimNode::Impl::ValidateCommand(const Command& c) const {
  auto finite = [](const auto& a) {
    for (double v : a) {
      if (!std::isfinite(v)) return false;
    }
    return true;
  };
  switch (c.kind()) {
    case COMMAND_APPLY_FORCE:
      if (world->IndexOf(static_cast<int>(c.object_id())) < 0) return "unknown object " + std::to_string(c.object_id());
      if (!finite(c.force()) || !finite(c.point()) || !std::isfinite(c.duration_s()) || c.duration_s() < 0 ||
          c.duration_s() > 3600) {
        return "apply_force needs finite force and point and a duration in [0, 3600] s";
      }
      return "";
    case COMMAND_REMOVE_OBJECT:
      if (world->IndexOf(static_cast<int>(c.object_id())) < 0) return "unknown object " + std::to_string(c.object_id());
      return "";
    case COMMAND_DELETE_CONSTRAINT:
      if (c.constraint() >= static_cast<uint32_t>(world->constraint_count())) {
        return "unknown constraint " + std::to_string(c.constraint()) + "; the scene has " +
               std::to_string(world->constraint_count());
      }
      return "";
    case COMMAND_PAUSE:
    case COMMAND_RESUME:
      return "";
    case COMMAND_ADD_OBJECT: {
      // An object that reached this node from its owner before the command did is this
      // command's object, not a clash.
      const bool arrived = arrived_ids.count(c.spec().object_id()) > 0;
      if (c.spec().object_id() < 1 || (world->IndexOf(static_cast<int>(c.spec().object_id())) >= 0 && !arrived))
        return "add_object needs a new object id >= 1, got " + std::to_string(c.spec().object_id());
      ObjectDescription d;
      const std::string why = dds::FromObjectSpec(c.spec(), &d);
      if (!why.empty()) return "add_object: " + why;
      if (!finite(c.position()) || !finite(c.orientation()) || !finite(c.velocity()))
        return "add_object needs a finite position, orientation and velocity";
      const Eigen::Quaterniond q(c.orientation()[0], c.orientation()[1], c.orientation()[2], c.orientation()[3]);
      if (std::abs(q.norm() - 1.0) > 1e-3) return "add_object needs a unit orientation quaternion";
      if (c.owner_node() != 0 && c.owner_node() != me) {
        auto p = peers.find(c.owner_node());
        if (p == peers.end() || !p->second.seen || !p->second.alive) return "add_object: owner node " + std::to_string(c.owner_node()) + " is not a live node";
      }
      return "";
    }
    default:
      return "unknown command kind " + std::to_string(c.kind());
  }
}

// Objects join between steps, never between a step's two halves.
void SimNode::Impl::ApplyPendingAdds() {
  for (const Command& c : pending_adds) {
    if (AddObject(c)) {
      ++commands_applied["add_object"];
      spdlog::info("sim_node {}: command {} (kind {}) applied at step {}", me, c.command_id(), c.kind(), world->step());
    }
  }
  pending_adds.clear();
}

// Every node adds the object alike; its owner (named, or the lowest live node id) simulates
// it from this step on and publishes its spec and states.
bool SimNode::Impl::AddObject(const Command& c) {
  ObjectConfig o;
  dds::FromObjectSpec(c.spec(), &o.description);  // validated in ValidateCommand
  o.description.id = static_cast<int>(c.spec().object_id());
  o.position = {c.position()[0], c.position()[1], c.position()[2]};
  o.orientation = Eigen::Quaterniond(c.orientation()[0], c.orientation()[1], c.orientation()[2], c.orientation()[3]);
  o.velocity = {c.velocity()[0], c.velocity()[1], c.velocity()[2]};
  uint32_t owner = c.owner_node();
  if (owner == 0) {
    owner = me;
    for (const auto& [id, p] : peers) {
      if (p.seen && p.alive && !p.leaving) owner = std::min(owner, id);
    }
  }
  if (world->IndexOf(o.description.id) >= 0) return true;  // it reached this node through its owner first
  int i = -1;
  try {
    i = world->AddBody(o);
  } catch (const std::exception& e) {
    Reject("Command.invalid", std::string("add_object: ") + e.what());
    return false;
  }
  claims.push_back({owner, 1});
  remote.emplace_back();
  cost_ema.push_back(0.0);
  world->SetOwned(i, owner == me);
  if (owner == me) {
    PublishSpec(i);
    PublishState(i);
  }
  spdlog::info("sim_node {}: object {} added, owned by node {}", me, o.description.id, owner);
  return true;
}

void SimNode::Impl::ApplyCommand(const Command& c) {
  switch (c.kind()) {
    case COMMAND_APPLY_FORCE: {
      const int i = world->IndexOf(static_cast<int>(c.object_id()));
      const int64_t steps = std::max<int64_t>(1, std::llround(c.duration_s() / scene.dt));
      world->AddExternalForce(i, {c.force()[0], c.force()[1], c.force()[2]}, {c.point()[0], c.point()[1], c.point()[2]},
                              world->step() + steps);
      ++commands_applied["apply_force"];
      break;
    }
    case COMMAND_REMOVE_OBJECT: {
      const int i = world->IndexOf(static_cast<int>(c.object_id()));
      if (Owns(i)) {
        ModalState m = dds::ToModalState(world->body(i), me, claims[i].epoch, static_cast<uint64_t>(world->step()));
        state_w->dispose(&m, eprosima::fastdds::dds::HANDLE_NIL);
      }
      world->RemoveBody(i);
      ++commands_applied["remove_object"];
      break;
    }
    case COMMAND_DELETE_CONSTRAINT:
      world->DeleteConstraint(static_cast<int>(c.constraint()));
      ++commands_applied["delete_constraint"];
      break;
    case COMMAND_PAUSE:
      paused = true;
      orphan_watch_from = Clock::now();
      ++commands_applied["pause"];
      break;
    case COMMAND_RESUME:
      paused = false;
      orphan_watch_from = Clock::now();
      ++commands_applied["resume"];
      break;
    case COMMAND_ADD_OBJECT:
      pending_adds.push_back(c);  // at the next step boundary (ApplyPendingAdds)
      return;
  }
  spdlog::info("sim_node {}: command {} (kind {}) applied at step {}", me, c.command_id(), c.kind(), world->step());
}

// Whether this node is silent after a freeze. Called before anything is published (and on
// every liveliness check), so that a node that has not run for more than a lease notices
// it before it writes a single sample: its peers may have declared it dead meanwhile.
bool SimNode::Impl::Frozen() {
  const auto now = Clock::now();
  if (last_ran != Clock::time_point() && std::chrono::duration<double>(now - last_ran).count() > kLeaseS) {
    OnWake(last_ran, now);
  }
  last_ran = now;
  return silent;
}

// This process did not run from froze_at to now (SIGSTOP, a stalled machine). Its peers
// stopped hearing it: after two leases of silence each declares it dead and adopts its
// objects under a new epoch. The node stays silent (publishes no state, timing or
// ownership) until it knows whether that happened (MaybeEndSilence): if so it joins the
// running world as a new joiner, else it goes on. So it never simulates an object adopted
// while it slept, and never publishes a duplicate as current. Its peers rediscover it meanwhile, with liveliness lost and
// regained on the way: no peer is judged until kWakeGraceS have passed.
void SimNode::Impl::OnWake(Clock::time_point froze_at, Clock::time_point now) {
  const double slept = std::chrono::duration<double>(now - froze_at).count();
  if (!running) return;  // starting up: discovery and the joining wait may block for a while
  ++freezes_survived;
  wake.TakeLost();
  bool have_peers = false;
  for (auto& [id, p] : peers) {
    p.last_heard = now;
    p.suspect = false;
    p.heard_after_wake = false;
    have_peers = have_peers || (p.seen && p.alive && !p.leaving);
  }
  wake_grace_until = now + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(kWakeGraceS));
  woke_at = now;
  woke_ns = RealtimeNowNs();
  if (!have_peers) {
    spdlog::warn("sim_node {}: did not run for {:.2f} s; no peer to adopt its objects, it goes on", me, slept);
    return;
  }
  silent = true;
  offers_out.clear();
  // Every peer that hears nothing declares this node dead within two leases counted from
  // froze_at. A peer's NodeTiming written half a second after that tells which it did: a
  // peer that declared it dead runs ahead of it, one that did not waits for it (bounded
  // asynchrony). Timings that waited in the socket while this process was stopped are older.
  const auto declared_by = froze_at + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(2 * kLeaseS + 0.5));
  const auto decide_after = std::max(now, declared_by);
  decide_after_ns = RealtimeNowNs() + std::chrono::duration_cast<std::chrono::nanoseconds>(decide_after - now).count();
  for (auto& [id, p] : peers) p.step_after_wake = -1;
  silence_deadline = decide_after + std::chrono::seconds(2);
  spdlog::warn("sim_node {}: did not run for {:.2f} s; silent until its {} objects are adopted", me, slept,
               OwnedCount());
}

// Ends the silence after a freeze. Its objects were adopted when a newer epoch of each has
// come, or when a peer's late timing shows it ran ahead (it declared this node dead, and
// the survivors adopt all of a dead node's objects): then this node gives up what it owned
// and joins anew. When every peer's late timing shows it waited instead, nobody declared
// it dead and it goes on with its objects. A node that hears no late timing (its peers all
// gone, or not rediscovered) goes on after kSilenceUnheardS.
void SimNode::Impl::MaybeEndSilence() {
  if (!silent) return;
  const int owned = OwnedCount();
  bool declared_dead = owned == 0, all_waited = true, any_heard = false;
  const int64_t bound = opt.sync ? 1 : opt.async_bound;
  for (const auto& [id, p] : peers) {
    if (!p.seen || p.leaving) continue;
    if (p.step_after_wake < 0) {
      all_waited = false;
      continue;
    }
    any_heard = true;
    if (p.step_after_wake > completed_step + bound) declared_dead = true;
  }
  if (declared_dead) {
    spdlog::info("sim_node {}: its objects were adopted while it did not run; it joins anew", me);
    silent = false;
    for (int i = 0; i < world->body_count(); ++i) {
      if (Owns(i)) remote[i].valid = false;  // the adopter's state replaces it
    }
    RejoinAfterFreeze();
    return;
  }
  const bool heard_enough = any_heard && (all_waited || Clock::now() > silence_deadline);
  if (!heard_enough && Since(woke_at) < kSilenceUnheardS) return;
  silent = false;
  if (heard_enough) {
    spdlog::info("sim_node {}: its peers waited for it; it goes on with its {} objects", me, owned);
  } else {
    spdlog::warn("sim_node {}: heard no peer for {:.0f} s after a freeze; it goes on with its {} objects", me,
                 kSilenceUnheardS, owned);
  }
}

// Joins anew after a freeze its peers took for a death, with a new participant. The peers
// removed the old one when its lease ran out, and an endpoint of a participant that comes
// back under the same GUID is not always matched again: the side that did not expire the
// other keeps what it had acknowledged, the other never gets it again, and states of some
// peers stopped coming for good. A new participant is a new node to every peer, as a
// restarted process is. Migrations under way before the freeze are void: the peers that
// declared this node dead dropped them (an accepted hand-over would hold it back forever).
void SimNode::Impl::RejoinAfterFreeze() {
  offers_out.clear();
  expected_in.clear();
  pending.clear();
  accepted_cost_s = 0;
  spec_w = state_w = timing_w = own_w = sound_w = nullptr;
  spec_r = state_r = live_r = timing_r = own_r = cmd_r = pose_r = alarm_r = nullptr;
  participant.reset();
  writer_to_node.clear();
  for (auto& [id, p] : peers) {
    p.live_states = false;
    p.heard_after_wake = false;
  }
  OpenDds();
  wake.TakeLost();
  ++rejoins;
  JoinRunningWorld();
}

// A peer is dead when DDS reports its liveliness lost (1 s lease) and it has indeed not
// been heard from for a lease, or when it has been silent for two leases (it publishes its
// NodeTiming at least every 100 ms while alive). The cross-check keeps a misattributed or
// spurious event from killing a live peer.
void SimNode::Impl::ProcessLiveliness() {
  // A node that comes back after being declared dead learns from the epochs that its
  // objects were adopted; only losses matter here.
  //
  // This process itself may have been frozen (SIGSTOP, a stalled machine): then it heard
  // nothing because it did not run, not because the others died. Its peers dropped its
  // participant meanwhile (1 s participant lease) and it drops theirs on waking, so they
  // must discover each other again first, with liveliness lost and regained on the way: no
  // peer is judged until kWakeGraceS have passed, instead of the whole world being adopted.
  // A silent node judges no one: it is the one that was gone.
  if (Frozen()) return;
  const auto now = Clock::now();
  const std::vector<InstanceHandle_t> lost = wake.TakeLost();
  for (const auto& h : lost) {
    auto it = writer_to_node.find(h);
    if (it != writer_to_node.end()) peers[it->second].suspect = true;
  }
  // After a freeze, a node that has heard no peer again is the one cut off: it judges no one
  // until it hears someone (or kSilenceUnheardS have passed).
  bool heard_since_wake = woke_at == Clock::time_point();
  for (const auto& [id, p] : peers) heard_since_wake = heard_since_wake || (p.seen && p.heard_after_wake);
  if (!heard_since_wake && Since(woke_at) < kSilenceUnheardS) return;
  for (auto& [id, p] : peers) {
    if (!p.seen || !p.alive) continue;
    if (now < wake_grace_until) continue;  // rediscovery after a freeze churns matches and liveliness
    // A peer not heard again since the freeze may just not be rediscovered yet (that took
    // more than 5 s here at times): the others judge it; this node does only much later.
    if (!p.heard_after_wake && Since(woke_at) < kSilenceUnheardS) continue;
    const double silent = Since(p.last_heard);
    if ((p.suspect && silent > kLeaseS) || silent > 2 * kLeaseS) {
      p.alive = false;
      p.suspect = false;
      spdlog::warn("sim_node {}: node {} is gone (silent for {:.2f} s){}", me, id, silent, p.leaving ? " after leaving" : "");
      AdoptFrom(id);
    }
  }
  AdoptOrphans();
}

void SimNode::Impl::ProcessSpecs() {
  ObjectSpecSeq data;
  SampleInfoSeq infos;
  while (spec_r->take(data, infos, 256) == ReturnCode_t::RETCODE_OK) {
    for (ObjectSpecSeq::size_type k = 0; k < data.length(); ++k) {
      if (!infos[k].valid_data || FromMe(infos[k])) continue;
      const ObjectSpec& spec = data[k];
      if (world->IndexOf(static_cast<int>(spec.object_id())) >= 0) continue;  // known (the scene, a command)
      ObjectDescription d;
      const std::string why = spec.object_id() < 1 ? "object id 0" : dds::FromObjectSpec(spec, &d);
      if (!why.empty()) {
        Reject("ObjectSpec.invalid", "object " + std::to_string(spec.object_id()) + ": " + why);
        continue;
      }
      if (spec_of.size() < kMaxArriving || spec_of.count(spec.object_id())) spec_of[spec.object_id()] = spec;
    }
    spec_r->return_loan(data, infos);
  }
}

bool SimNode::Impl::AddCommandDue(uint32_t id) const {
  auto names = [id](const Command& c) { return c.kind() == COMMAND_ADD_OBJECT && c.spec().object_id() == id; };
  return std::any_of(pending_adds.begin(), pending_adds.end(), names) ||
         std::any_of(scheduled.begin(), scheduled.end(), names);
}

// Between steps: objects of live peers that this node did not have join the world, as
// remote objects at their owner's latest state. A state whose spec never comes is rejected.
void SimNode::Impl::ApplyArrivals() {
  for (auto it = arriving.begin(); it != arriving.end();) {
    const uint32_t id = it->first;
    if (world->IndexOf(static_cast<int>(id)) >= 0) {  // added meanwhile by a command
      HandleState(it->second.state, it->second.info);
      it = arriving.erase(it);
      continue;
    }
    auto spec = spec_of.find(id);
    auto owner = peers.find(it->second.state.owner_node());
    const bool owner_known = owner != peers.end() && owner->second.seen;
    if (spec == spec_of.end() || !owner_known || AddCommandDue(id)) {
      if (std::chrono::duration<double>(Clock::now() - it->second.first_seen).count() > 2 * kLeaseS) {
        Reject("ModalState.unknown_object", "object " + std::to_string(id) + " (no ObjectSpec or owner for it)");
        it = arriving.erase(it);
      } else {
        ++it;
      }
      continue;
    }
    const ModalState& m = it->second.state;
    ObjectConfig o;
    dds::FromObjectSpec(spec->second, &o.description);  // validated in ProcessSpecs
    o.description.id = static_cast<int>(id);
    o.position = {m.p_WB()[0], m.p_WB()[1], m.p_WB()[2]};
    o.orientation = Eigen::Quaterniond(m.q_WB()[0], m.q_WB()[1], m.q_WB()[2], m.q_WB()[3]).normalized();
    o.velocity = {m.v_WB()[0], m.v_WB()[1], m.v_WB()[2]};
    spec_of.erase(spec);
    int i = -1;
    try {
      i = world->AddBody(o);
    } catch (const std::exception& e) {
      Reject("ObjectSpec.invalid", "object " + std::to_string(id) + ": " + e.what());
      it = arriving.erase(it);
      continue;
    }
    claims.push_back({0, 0});
    remote.emplace_back();
    cost_ema.push_back(0.0);
    world->SetOwned(i, false);
    HandleState(m, it->second.info);  // validated as any state: takes the owner and epoch
    spdlog::info("sim_node {}: object {} of node {} joined this node's world at step {}", me, id, claims[i].owner,
                 world->step());
    arrived_ids.insert(id);
    it = arriving.erase(it);
  }
}

void SimNode::Impl::ProcessIncoming() {
  ProcessTimings();
  ProcessOwnership();
  ProcessSpecs();
  ProcessStates();
  ProcessCommands();
  ProcessLiveliness();
  ProcessPoses();
}

// Hand-overs carry the state after the sender's step h; the receiver integrates the object
// from step h+1 on. Called between steps only. A receiver already past h extrapolates the
// state to its step (counted as skipped steps); one still before h waits.
void SimNode::Impl::ApplyPendingHandOvers() {
  for (auto it = pending.begin(); it != pending.end();) {
    if (static_cast<int64_t>(it->second.step) <= world->step()) {
      if (HandOverHolds(it->second, claims[it->first])) ApplyHandOver(it->first, it->second);
      it = pending.erase(it);
    } else {
      ++it;
    }
  }
}

std::vector<uint32_t> SimNode::Impl::LiveNodes(bool include_me) const {
  std::vector<uint32_t> out;
  if (include_me) out.push_back(me);
  for (const auto& [id, p] : peers) {
    if (p.seen && p.alive && !p.leaving) out.push_back(id);
  }
  std::sort(out.begin(), out.end());
  return out;
}

// The survivors of `dead` that adopt its objects: the live nodes that were already part of
// the world kEstablishedS before `dead` was last heard. Every survivor must compute the
// same list, and the moment each declares the death differs by up to a lease (liveliness
// lost, or two leases of silence); a node that joined in between would be counted by some
// and not by others, and two of them would adopt one object under one epoch. What each
// heard of the dead node last, and when it first heard a node that joined a running world,
// differ by the network's delay only; the nodes a node found when it started count as there
// from the beginning (so do the nodes of the initial partition for each other). Falls back
// to every live node when none qualifies.
std::vector<uint32_t> SimNode::Impl::Survivors(uint32_t dead) const {
  const auto cutoff = peers.at(dead).last_heard - std::chrono::duration_cast<Clock::duration>(
                                                      std::chrono::duration<double>(kEstablishedS));
  const bool me_in = !stop && running && !joining;
  std::vector<uint32_t> out;
  if (me_in && joined_at <= cutoff) out.push_back(me);
  for (const auto& [id, p] : peers) {
    if (id != dead && p.seen && p.alive && !p.leaving && p.first_heard <= cutoff) out.push_back(id);
  }
  if (out.empty()) return LiveNodes(me_in);
  std::sort(out.begin(), out.end());
  return out;
}

// Crash adoption: the adopter of object o is survivors[o mod n], survivors in node-id
// order. It depends only on the object and the survivor set, not on the order in which a
// survivor learns of the others' adoptions, so every survivor computes the same.
void SimNode::Impl::AdoptFrom(uint32_t dead) {
  // A node that is leaving, or not yet part of the world (starting, joining: its peers do
  // not count it among the survivors), adopts nothing; it only learns who does.
  const std::vector<uint32_t> survivors = Survivors(dead);
  if (survivors.empty()) return;
  // When the dead node was last heard (its timings; a stalled world publishes no states).
  const int64_t last_heard_ns = RealtimeNowNs() - static_cast<int64_t>(Since(peers[dead].last_heard) * 1e9);
  for (int i = 0; i < world->body_count(); ++i) {
    // An object whose hand-over from the dead node to this one waits for its step is this
    // node's: it was handed over before the death.
    if (Current(i).owner != dead) continue;
    const uint32_t adopter = survivors[static_cast<size_t>(world->body(i).id) % survivors.size()];
    const uint32_t epoch = claims[i].epoch + 1;
    if (adopter != me) {
      claims[i] = {adopter, epoch};
      continue;
    }
    // Only what the dead node was seen to simulate lately (a state of it within
    // kAdoptEvidenceS of its last timing): a claim this node holds from an old history (a
    // node that joined meanwhile) may be out of date; a real orphan among such objects is
    // taken up by AdoptOrphans.
    const bool seen_lately = remote[i].valid && remote[i].epoch == claims[i].epoch &&
                             last_heard_ns - remote[i].written_ns < static_cast<int64_t>(kAdoptEvidenceS * 1e9);
    if (!seen_lately) {
      spdlog::info("sim_node {}: object {} of node {} not adopted: no recent state of it from that node", me,
                   world->body(i).id, dead);
      continue;
    }
    ObjectState s = world->body(i).state;
    if (remote[i].valid) {
      s = remote[i].state;
      Extrapolate(&s, std::min(static_cast<double>(world->step() - static_cast<int64_t>(remote[i].step)) * scene.dt,
                               kMaxExtrapolationS));
    }
    TakeOwnership(i, s, epoch);
    ++adopted;
    PublishOwnership(i, OWNERSHIP_ADOPT, dead, me, epoch);
    spdlog::info("sim_node {}: adopted object {} of node {} (epoch {})", me, world->body(i).id, dead, epoch);
  }
}

// An object that nobody has published for kOrphanS while this node advanced well past its
// last state (so the world is not stalled, and a live owner would be within the asynchrony
// bound): its owner died in a way the survivors did not agree on (a hand-over to a node that
// died at once, a node that joined in the middle of an adoption). The lowest live node
// adopts it, under an epoch kOrphanEpochJump ahead of any it knows, so that the adoption
// supersedes claims it may not have heard of; its states then make every node agree.
void SimNode::Impl::AdoptOrphans() {
  if (!running || paused || silent || joining || stop || Since(orphan_watch_from) < kOrphanS) return;
  // A node that hears no state at all is deaf (cut off, rediscovering): the world is not.
  if (Since(last_state_heard) > 0.5) return;
  const std::vector<uint32_t> live = LiveNodes(true);
  if (live.empty() || *std::min_element(live.begin(), live.end()) != me) return;
  const int64_t now_ns = RealtimeNowNs();
  const int64_t bound = opt.sync ? 1 : opt.async_bound;
  for (int i = 0; i < world->body_count(); ++i) {
    if (Owns(i) || world->body(i).status == BodyStatus::kRemoved || !remote[i].valid) continue;
    const bool fixed = world->body(i).model->fixed();
    const double age = static_cast<double>(now_ns - remote[i].written_ns) * 1e-9;
    const int64_t behind = completed_step - static_cast<int64_t>(remote[i].step);
    const int64_t steps_allowed = bound + (fixed ? fixed_publish_period : 0) + kOrphanSteps;
    if (age < kOrphanS + (fixed ? 1.0 : 0.0) || behind < steps_allowed) continue;
    const uint32_t from = claims[i].owner;
    const uint32_t epoch = std::max(claims[i].epoch, remote[i].epoch) + kOrphanEpochJump;
    ObjectState st = remote[i].state;
    Extrapolate(&st, std::min(static_cast<double>(behind) * scene.dt, kMaxExtrapolationS));
    spdlog::warn("sim_node {}: object {} (node {}, epoch {}) unpublished for {:.1f} s; adopted as an orphan", me,
                 world->body(i).id, from, claims[i].epoch, age);
    TakeOwnership(i, st, epoch);
    ++orphans_adopted;
    PublishOwnership(i, OWNERSHIP_ADOPT, from, me, epoch);
  }
}

// Ballistic extrapolation of a remote state over dt_s seconds (modes held).
void SimNode::Impl::Extrapolate(ObjectState* s, double dt_s) {
  if (dt_s <= 0) return;
  s->p_WB += s->v_WB * dt_s;
  const double angle = s->w_WB.norm() * dt_s;
  if (angle > 0) {
    s->q_WB = (Eigen::Quaterniond(Eigen::AngleAxisd(angle, s->w_WB.normalized())) * s->q_WB).normalized();
  }
}

void SimNode::Impl::ApplyRemoteStates() {
  const int64_t now = world->step();
  for (int i = 0; i < world->body_count(); ++i) {
    if (Owns(i) || !remote[i].valid) continue;
    ObjectState s = remote[i].state;
    Extrapolate(&s, static_cast<double>(now - static_cast<int64_t>(remote[i].step)) * scene.dt);
    world->SetState(i, s);
  }
}

// ---- pacing ----------------------------------------------------------------------------
// The slowest live peer's step. A peer not heard for a lease holds no one back: its step is
// stale (it is dead and about to be declared so, or this node, just woken from a freeze,
// has not rediscovered it yet), and waiting on it would stall every node that waits on
// this one.
uint64_t SimNode::Impl::SlowestPeerStep() const {
  uint64_t slowest = UINT64_MAX;
  for (const auto& [id, p] : peers) {
    const bool fresh = Since(p.last_heard) <= kLeaseS && p.heard_after_wake;
    if (p.seen && p.alive && !p.leaving && fresh) slowest = std::min(slowest, p.step);
  }
  return slowest;
}

bool SimNode::Impl::GateOpen() const {
  const uint64_t slowest = SlowestPeerStep();
  if (slowest == UINT64_MAX) return true;
  const int64_t bound = opt.sync ? 1 : opt.async_bound;
  return static_cast<int64_t>(world->step()) + 1 - static_cast<int64_t>(slowest) <= bound;
}

// Sync: every remote moving object has its state of exactly this step (or its owner is
// gone, leaving or unknown).
bool SimNode::Impl::HaveAllRemoteStates() const {
  const uint64_t now = static_cast<uint64_t>(world->step());
  for (int i = 0; i < world->body_count(); ++i) {
    if (Owns(i) || world->body(i).model->fixed() || world->body(i).status == BodyStatus::kRemoved) continue;
    const uint32_t owner = claims[i].owner;
    auto it = peers.find(owner);
    if (owner == 0 || it == peers.end() || !it->second.alive || it->second.leaving) continue;
    if (!remote[i].valid || remote[i].step < now) return false;
  }
  return true;
}

void SimNode::Impl::WaitStep(double* waited, double timeout_s) {
  const auto t0 = Clock::now();
  wake.WaitFor(timeout_s);
  ProcessIncoming();
  if (std::chrono::duration<double>(Clock::now() - last_timing_publish).count() > 0.1) PublishTiming();
  *waited += Since(t0);
}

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
  for (const auto& c : claims) {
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
      auto it = peers.find(n);
      if (it == peers.end() || !it->second.seen) missing.push_back(n);
    }
    for (const auto& [id, p] : peers) {
      running_world = running_world || (p.seen && p.step > (joiner ? 0 : started_well_past));
    }
    if (running_world || (!joiner && missing.empty())) break;
    if (joiner && !peers.empty() && Since(start_time) > 2.0) break;  // a world at step 0
    if (Clock::now() > deadline) {
      if (joiner) throw dds::DdsError("no running world found within " + std::to_string(opt.startup_timeout_s) +
                                      " s on domain " + std::to_string(opt.domain));
      std::string list;
      for (uint32_t n : missing) list += (list.empty() ? "" : ", ") + std::to_string(n);
      throw dds::DdsError("peers " + list + " did not appear within " + std::to_string(opt.startup_timeout_s) +
                          " s on domain " + std::to_string(opt.domain));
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
      claims[i] = {0, claims[i].epoch};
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
    bool all = LiveNodes(false).empty() || SlowestPeerStep() != UINT64_MAX;
    for (int i = 0; i < world->body_count(); ++i) all = all && (Owns(i) || remote[i].valid);
    if (all) break;
    WaitStep(&waited);
  }
  const uint64_t slowest = SlowestPeerStep();
  world->SetStep(slowest == UINT64_MAX ? world->step() : static_cast<int64_t>(slowest));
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
  const std::vector<uint32_t> targets = LiveNodes(false);
  int k = 0;
  for (int i = 0; i < world->body_count(); ++i) {
    if (!Owns(i)) continue;
    if (!targets.empty()) {
      const uint32_t to = targets[k++ % targets.size()];
      const uint32_t epoch = claims[i].epoch + 1;
      PublishOwnership(i, OWNERSHIP_HANDOVER, me, to, epoch);
      claims[i] = {to, epoch};
      ++handed_over;
    }
    ModalState m = dds::ToModalState(world->body(i), me, claims[i].epoch, static_cast<uint64_t>(world->step()));
    state_w->unregister_instance(&m, eprosima::fastdds::dds::HANDLE_NIL);
    world->SetOwned(i, false);
  }
  PublishTiming(true);
  own_w->wait_for_acknowledgments(eprosima::fastrtps::Duration_t(2, 0));
  timing_w->wait_for_acknowledgments(eprosima::fastrtps::Duration_t(1, 0));
  if (handed_over) spdlog::info("sim_node {}: handed {} objects over to {} nodes", me, handed_over, targets.size());
}

// ---- metrics ---------------------------------------------------------------------------
void SimNode::Impl::WriteMetrics(int64_t step, double iter_s, double wait_s) {
  if (!metrics.is_open()) return;
  std::string line = "{\"node\":" + std::to_string(me) + ",\"step\":" + std::to_string(step) + ",\"wall_s\":";
  AppendJsonNumber(line, Since(start_time), 9);
  line += ",\"time_unix_s\":";
  AppendJsonNumber(line, std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count(), 16);
  line += ",\"iter_s\":";
  AppendJsonNumber(line, iter_s, 6);
  line += ",\"smoothed_iter_s\":";
  AppendJsonNumber(line, smoothed_iter_s, 6);
  line += ",\"wait_s\":";
  AppendJsonNumber(line, wait_s, 6);
  line += ",\"objects\":" + std::to_string(OwnedCount());
  line += ",\"cost_s\":";
  AppendJsonNumber(line, OwnedCost(), 6);
  line += ",\"migrations_in\":" + std::to_string(migrations_in);
  line += ",\"migrations_out\":" + std::to_string(migrations_out);
  line += ",\"bytes_sent\":" + std::to_string(bytes_sent);
  line += ",\"contacts\":" + std::to_string(world->last_stats().contact_pairs);
  // Running totals, so that the last record of a killed node still tells what it saw.
  int64_t rejected_total = 0;
  for (const auto& [kind, n] : rejected) rejected_total += n;
  line += ",\"rejected_total\":" + std::to_string(rejected_total);
  line += ",\"dropped_messages\":" + std::to_string(dds::DroppedMessages());
  line += ",\"delayed_messages\":" + std::to_string(dds::DelayedMessages());
  line += ",\"freezes\":" + std::to_string(freezes_survived);
  line += ",\"owned_ids\":[";
  bool first = true;
  for (int i = 0; i < world->body_count(); ++i) {
    if (!Owns(i)) continue;
    line += (first ? "" : ",") + std::to_string(world->body(i).id);
    first = false;
  }
  line += "]}\n";
  metrics << line;
  if (Since(last_metrics_flush) > 0.5) {
    metrics.flush();
    last_metrics_flush = Clock::now();
  }
}

// The objects this node owns, with their states (for the summary; taken before leaving).
nlohmann::json SimNode::Impl::OwnedStates() const {
  nlohmann::json states = nlohmann::json::array();
  for (int i = 0; i < world->body_count(); ++i) {
    if (!Owns(i)) continue;
    const auto& b = world->body(i);
    states.push_back({{"id", b.id},
                      {"position", {b.state.p_WB.x(), b.state.p_WB.y(), b.state.p_WB.z()}},
                      {"orientation", {b.state.q_WB.w(), b.state.q_WB.x(), b.state.q_WB.y(), b.state.q_WB.z()}}});
  }
  return states;
}

void SimNode::Impl::WriteSummary(int64_t steps_done, double total_iter_s, double total_wait_s, const nlohmann::json& final_states) {
  if (!metrics.is_open()) return;
  nlohmann::json j;
  j["summary"] = true;
  j["node"] = me;
  j["steps"] = steps_done;
  j["final_step"] = world->step();
  j["wall_s"] = Since(start_time);
  j["mean_iter_s"] = steps_done ? total_iter_s / steps_done : 0.0;
  j["wait_fraction"] = (total_iter_s + total_wait_s) > 0 ? total_wait_s / (total_iter_s + total_wait_s) : 0.0;
  j["bytes_sent"] = bytes_sent;
  j["rejected"] = rejected;
  j["adopted"] = adopted;
  j["handed_over"] = handed_over;
  j["taken_over"] = taken_over;
  j["released"] = released;
  j["freezes"] = freezes_survived;
  j["rejoins"] = rejoins;
  j["orphans_adopted"] = orphans_adopted;
  j["silenced_states"] = silenced_states;
  j["skipped_steps"] = skipped_steps;
  j["migrations_in"] = migrations_in;
  j["migrations_out"] = migrations_out;
  j["offers_sent"] = offers_sent;
  j["offers_refused"] = offers_refused;     // by the receivers of this node's offers
  j["offers_declined"] = offers_declined;   // offers to this node it did not take
  j["balance_rule"] = opt.balance ? balancer::RuleName(balance.rule) : "off";
  j["sounds_scheduled"] = sounds_scheduled;
  j["sounds_cancelled"] = sounds_cancelled;
  j["commands_applied"] = commands_applied;
  int seen = 0;
  for (const auto& r : remote) seen += r.valid;
  j["remote_states_held"] = seen;
  j["states_received"] = states_received;
  j["stale_dropped"] = stale_dropped;
  j["ownership_history_skipped"] = ownership_history_skipped;
  j["sync_timeouts"] = sync_timeouts;
  j["delayed_messages"] = dds::DelayedMessages();  // by DSIM_INJECT_DELAY, counted where delayed
  j["dropped_messages"] = dds::DroppedMessages();  // by DSIM_INJECT_LOSS, counted where dropped
  j["final_states"] = final_states;
  metrics << DumpJsonLine(j) << "\n";
  metrics.flush();
}

// ---- the loop --------------------------------------------------------------------------
int SimNode::Impl::Run() {
  StartUp();
  running = true;
  orphan_watch_from = Clock::now();
  int64_t done = 0;
  double total_iter = 0, total_wait = 0;
  const auto pace_start = Clock::now();
  while (!stop && (opt.steps < 0 || done < opt.steps)) {
    double waited = 0;
    ProcessIncoming();
    MaybeEndSilence();
    if (!silent) {
      ApplyMigrations();
      ApplyPendingHandOvers();
    }
    while (!stop && (silent || paused || !GateOpen() || AwaitingHandOver())) {
      WaitStep(&waited);
      MaybeEndSilence();
      if (!silent) ApplyMigrations();
    }
    if (stop) break;
    ApplyPendingHandOvers();
    ApplyPendingAdds();
    ApplyArrivals();
    MaybeDropJoinReader();
    MoveSticks();
    const auto t0 = Clock::now();
    const double cpu0 = ThreadCpuS();
    world->Predict();
    PublishOwnedStates(false);
    double compute = Since(t0);
    double cpu = ThreadCpuS() - cpu0;
    if (opt.sync) {
      // Lock-step, but never a deadlock on a lost sample: after kSyncTimeoutS the step goes
      // on with the latest states (extrapolated) and the timeout is counted.
      const auto sync_start = Clock::now();
      while (!stop && !HaveAllRemoteStates()) {
        if (Since(sync_start) > kSyncTimeoutS) {
          if (sync_timeouts++ == 0) spdlog::warn("sim_node {}: lock-step wait timed out at step {}", me, world->step());
          break;
        }
        WaitStep(&waited, 0.0003);
      }
    } else {
      ProcessIncoming();
    }
    const auto t1 = Clock::now();
    const double cpu1 = ThreadCpuS();
    ApplyRemoteStates();
    world->Correct();
    completed_step = world->step();
    compute += Since(t1);
    cpu += ThreadCpuS() - cpu1;
    last_iter_s = compute;
    last_wait_s = waited;
    // The balancer's T: the median CPU time of the last kTimingWindow iterations times this
    // node's share of its core. A process sharing a core is preempted now and then, in the
    // middle of an iteration or not, so single wall times scatter (by tens of ms on 2 cores);
    // the CPU time measures the work alone and restarts when the owned set changed (the old
    // samples no longer describe it), and the share, averaged over kShareWindow iterations,
    // shows a slower machine or an outside load that lasts.
    if (done == 0 || restart_smoothing) recent_iter_s.clear();
    recent_iter_s.push_back(cpu);
    if (recent_iter_s.size() > kTimingWindow) recent_iter_s.pop_front();
    recent_share.emplace_back(compute, cpu);
    if (recent_share.size() > kShareWindow) recent_share.pop_front();
    double wall_sum = 0, cpu_sum = 0;
    for (const auto& [w, c] : recent_share) {
      wall_sum += w;
      cpu_sum += c;
    }
    const double share = cpu_sum > 1e-6 ? std::max(1.0, wall_sum / cpu_sum) : 1.0;
    std::vector<double> sorted(recent_iter_s.begin(), recent_iter_s.end());
    std::nth_element(sorted.begin(), sorted.begin() + static_cast<std::ptrdiff_t>(sorted.size() / 2), sorted.end());
    smoothed_iter_s = sorted[sorted.size() / 2] * share;
    restart_smoothing = false;
    UpdateCosts();
    PublishTiming();
    ++done;
    total_iter += compute;
    total_wait += waited;
    WriteMetrics(world->step(), compute, waited);
    MaybeOffer();
    if (opt.rate_hz > 0) {
      std::this_thread::sleep_until(pace_start + std::chrono::duration_cast<Clock::duration>(
                                                     std::chrono::duration<double>(done / opt.rate_hz)));
    }
  }
  const nlohmann::json final_states = OwnedStates();
  Leave();
  WriteSummary(done, total_iter, total_wait, final_states);
  spdlog::info("sim_node {}: stopped at step {} after {} steps", me, world->step(), done);
  return 0;
}


SimNode::SimNode(const SimNodeOptions& options) : impl_(std::make_unique<Impl>(options)) { impl_->Configure(); }
SimNode::~SimNode() = default;
int SimNode::Run() { return impl_->Run(); }
void SimNode::Stop() { impl_->stop = true; }

}  // namespace dsim

