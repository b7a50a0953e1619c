// What the node hears: states, specs, timings and liveliness taken from its readers.
#include <ModalStateBatchPubSubTypes.h>
#include <ModalStatePubSubTypes.h>
#include <NodeTimingPubSubTypes.h>
#include <ObjectSpecPubSubTypes.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <fastdds/dds/core/LoanableSequence.hpp>

#include "common/cpu_clock.h"
#include "physics/ballistic.h"
#include "sim_node/dds/sim_node_impl.h"
#include "wire/wire.h"

namespace dsim {

namespace {

FASTDDS_SEQUENCE(ModalStateSeq, ModalState);
FASTDDS_SEQUENCE(ModalStateBatchSeq, ModalStateBatch);
FASTDDS_SEQUENCE(ObjectSpecSeq, ObjectSpec);

}  // namespace

void SimNode::Impl::ProcessIncoming() {
  const double cpu0 = ThreadCpuS();
  ProcessTimings();
  ProcessOwnership();
  ProcessSpecs();
  ProcessStates();
  ProcessCommands();
  ProcessLiveliness();
  ProcessPoses();
  cpu_parts.receive += ThreadCpuS() - cpu0;
}

void SimNode::Impl::ProcessStates() {
  if (io.state_r) ProcessStates(io.state_r);
  ProcessBatches();
  RetryHeldStates();
}

// States held for an owner not known yet: handled once it is, refused after kHoldS.
void SimNode::Impl::RetryHeldStates() {
  for (auto it = held_states.begin(); it != held_states.end();) {
    if (members.Known(it->second.state.owner_node())) {
      const Arrival a = it->second;
      it = held_states.erase(it);
      HandleState(a.state, a.info);
    } else if (Since(it->second.first_seen) > kHoldS) {
      Reject("ModalState.unknown_owner", "object " + std::to_string(it->second.state.object_id()) +
                                             " claimed by unknown node " +
                                             std::to_string(it->second.state.owner_node()));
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
      if (!infos[k].valid_data || io.FromMe(infos[k])) continue;
      HandleState(data[k], infos[k]);
    }
    reader->return_loan(data, infos);
  }
}

// A peer's states of a step. Every state in a batch must be in the batch's node's name; each is
// then checked as a ModalState sample of the batch's writer (HandleState).
void SimNode::Impl::ProcessBatches() {
  if (!io.batch_r) return;
  ModalStateBatchSeq data;
  SampleInfoSeq infos;
  while (io.batch_r->take(data, infos, 64) == ReturnCode_t::RETCODE_OK) {
    for (ModalStateBatchSeq::size_type k = 0; k < data.length(); ++k) {
      if (!infos[k].valid_data || io.FromMe(infos[k])) continue;
      const ModalStateBatch& b = data[k];
      // One writer and one owner for all its states: whose participant wrote it, asked once.
      const bool from_owner = FromNode(infos[k], b.node_id());
      ownership::Peer* p = members.Find(b.node_id());
      if (p && from_owner) p->live_states = true;
      for (const ModalState& m : b.states()) {
        if (m.owner_node() != b.node_id() || m.step() != b.step()) {
          Reject("ModalStateBatch.inconsistent",
                 "object " + std::to_string(m.object_id()) + " of node " +
                     std::to_string(m.owner_node()) + " at step " + std::to_string(m.step()) +
                     " in a batch of node " + std::to_string(b.node_id()) + " at step " +
                     std::to_string(b.step()));
          continue;
        }
        HandleState(m, infos[k], &from_owner);
      }
    }
    io.batch_r->return_loan(data, infos);
  }
}

void SimNode::Impl::HandleState(const ModalState& m, const SampleInfo& info,
                                const bool* from_owner) {
  auto written_by_owner = [&] { return from_owner ? *from_owner : FromNode(info, m.owner_node()); };
  const int i = world->IndexOf(static_cast<int>(m.object_id()));
  if (i < 0) {
    // An object of a live peer that this node does not have: one added to the running world
    // before this node joined. It joins at a step boundary once its spec is known.
    const bool owner_known = members.Known(m.owner_node());
    const bool from_peer = m.owner_node() != me && (!owner_known || written_by_owner());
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
  const ownership::ClaimRank rank = claims.Rank(i, m.epoch(), m.owner_node());
  if (rank == ownership::ClaimRank::kStale) {
    ++stale_dropped;  // a state sent before an ownership change we already know: normal
    return;
  }
  if (rank == ownership::ClaimRank::kNewerEpoch) {
    if (!members.Known(m.owner_node())) {
      // A node whose NodeTiming has not come yet (discovery matches the topics at different
      // times; a joining node gets the states' history at once). The newest such state per
      // object waits for it a while (RetryHeldStates): a transient-local history is sent once.
      auto h = held_states.find(i);
      if (h == held_states.end()) {
        held_states.emplace(i, Arrival{m, info, Clock::now()});
      } else if (std::make_pair(m.epoch(), m.step()) >=
                 std::make_pair(h->second.state.epoch(), h->second.state.step())) {
        h->second.state = m;
        h->second.info = info;
      }
      return;
    }
  }
  // Two nodes claiming one object under one epoch: the lower node id keeps it, on every
  // node alike (claim_order.h). A node that loses its claim so releases the object.
  if (rank == ownership::ClaimRank::kLosingClaimant) {
    Reject("ModalState.wrong_owner", "object " + std::to_string(m.object_id()) + " from node " +
                                         std::to_string(m.owner_node()));
    return;
  }
  const bool new_claim =
      rank == ownership::ClaimRank::kNewerEpoch || rank == ownership::ClaimRank::kLowerClaimant;
  ++states_received;
  RemoteState& candidate = state_scratch;  // its buffers reused: no allocation per state
  candidate.state = world->body(i).state;
  const std::string why =
      wire::FromModalState(m, world->body(i).model->mode_count(), &candidate.state);
  if (!why.empty()) {
    Reject("ModalState.invalid", why);
    return;
  }
  // The owner's participant is known from its NodeTiming (its very first states may come
  // before that): a state from another participant in its name is refused, and a state
  // that would move ownership needs the owner to be known.
  const bool owner_known = members.Known(m.owner_node());
  if ((owner_known && !written_by_owner()) || (new_claim && !owner_known)) {
    Reject("ModalState.wrong_participant",
           "object " + std::to_string(m.object_id()) + " in the name of node " +
               std::to_string(m.owner_node()) + " from another participant");
    return;
  }
  if (new_claim) Take(m.owner_node(), i, m.epoch());
  RemoteState& r = remote[i];
  // (A lower claimant's state replaces the other claimant's of the same epoch, step or not.)
  if (!new_claim && r.valid &&
      (m.epoch() < r.epoch || (m.epoch() == r.epoch && m.step() <= r.step)))
    return;
  candidate.valid = true;
  candidate.step = m.step();
  candidate.epoch = m.epoch();
  candidate.written_ns = info.source_timestamp.to_ns();
  std::swap(r, candidate);
  last_state_heard = Clock::now();
}

void SimNode::Impl::ProcessTimings() {
  NodeTiming t;
  SampleInfo info;
  while (io.timing_r->take_next_sample(&t, &info) == ReturnCode_t::RETCODE_OK) {
    if (!info.valid_data || io.FromMe(info)) continue;
    const std::string why = wire::ValidateNodeTiming(t);
    if (!why.empty()) {
      Reject("NodeTiming.invalid", why);
      continue;
    }
    if (t.node_id() == me) {
      Reject("NodeTiming.duplicate_node_id",
             "another participant publishes as node " + std::to_string(me));
      continue;
    }
    const ownership::TimingSample sample{t.node_id(), NodeEndpoints::ParticipantOf(info),
                                         t.step(),    t.smoothed_iter_s(),
                                         t.objects(), t.cost_s(),
                                         t.leaving()};
    const ownership::TimingOutcome outcome = members.OnTiming(sample, Clock::now(), running);
    if (outcome.duplicate_node_id) {
      Reject("NodeTiming.duplicate_node_id",
             "two participants publish as node " + std::to_string(t.node_id()));
      continue;
    }
    if (outcome.restarted)
      spdlog::info("sim_node {}: node {} restarted (new io.participant)", me, t.node_id());
    if (outcome.revived) {
      spdlog::warn("sim_node {}: node {} is publishing again after it was declared dead", me,
                   t.node_id());
    }
    freeze.OnPeerTiming(members.Find(t.node_id()), info.source_timestamp.to_ns(), t.step());
    io.writer_to_node[info.publication_handle] = t.node_id();
  }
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
  const std::vector<InstanceHandle_t> lost = io.wake.TakeLost();
  for (const auto& h : lost) {
    auto it = io.writer_to_node.find(h);
    if (it != io.writer_to_node.end()) members.MarkSuspect(it->second);
  }
  // After a freeze, a node that has heard no peer again is the one cut off: it judges no one
  // until it hears someone (or kSilenceUnheardS have passed).
  if (!freeze.MayJudge(members, now)) return;
  members.JudgeDeaths(now, freeze.InWakeGrace(now), freeze.SparesUnheard(now),
                      [&](uint32_t id, double silent) {
                        spdlog::warn("sim_node {}: node {} is gone (silent for {:.2f} s){}", me, id,
                                     silent, members.Find(id)->leaving ? " after leaving" : "");
                        AdoptFrom(id);
                      });
  AdoptOrphans();
}

void SimNode::Impl::ProcessSpecs() {
  ObjectSpecSeq data;
  SampleInfoSeq infos;
  while (io.spec_r->take(data, infos, 256) == ReturnCode_t::RETCODE_OK) {
    for (ObjectSpecSeq::size_type k = 0; k < data.length(); ++k) {
      if (!infos[k].valid_data || io.FromMe(infos[k])) continue;
      const ObjectSpec& spec = data[k];
      if (world->IndexOf(static_cast<int>(spec.object_id())) >= 0)
        continue;  // known (the scene, a command)
      ObjectDescription d;
      const std::string why = spec.object_id() < 1 ? "object id 0" : wire::FromObjectSpec(spec, &d);
      if (!why.empty()) {
        Reject("ObjectSpec.invalid", "object " + std::to_string(spec.object_id()) + ": " + why);
        continue;
      }
      if (spec_of.size() < kMaxArriving || spec_of.count(spec.object_id()))
        spec_of[spec.object_id()] = spec;
    }
    io.spec_r->return_loan(data, infos);
  }
}

bool SimNode::Impl::AddCommandDue(uint32_t id) const {
  auto names = [id](const Command& c) {
    return c.kind() == COMMAND_ADD_OBJECT && c.spec().object_id() == id;
  };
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
    const bool owner_known = members.Known(it->second.state.owner_node());
    if (spec == spec_of.end() || !owner_known || AddCommandDue(id)) {
      if (std::chrono::duration<double>(Clock::now() - it->second.first_seen).count() >
          2 * ownership::Membership::kLeaseS) {
        Reject("ModalState.unknown_object",
               "object " + std::to_string(id) + " (no ObjectSpec or owner for it)");
        it = arriving.erase(it);
      } else {
        ++it;
      }
      continue;
    }
    const ModalState& m = it->second.state;
    ObjectConfig o;
    wire::FromObjectSpec(spec->second, &o.description);  // validated in ProcessSpecs
    o.description.id = static_cast<int>(id);
    o.position = {m.p_WB()[0], m.p_WB()[1], m.p_WB()[2]};
    o.orientation =
        Eigen::Quaterniond(m.q_WB()[0], m.q_WB()[1], m.q_WB()[2], m.q_WB()[3]).normalized();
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
    claims.Add({0, 0});
    remote.emplace_back();
    meter.AddObject();
    world->SetOwned(i, false);
    HandleState(m, it->second.info);  // validated as any state: takes the owner and epoch
    spdlog::info("sim_node {}: object {} of node {} joined this node's world at step {}", me, id,
                 claims.Known(i).owner, world->step());
    arrived_ids.insert(id);
    it = arriving.erase(it);
  }
}

// Ballistic extrapolation of a remote state over dt_s seconds (modes held).
void SimNode::Impl::Extrapolate(ObjectState* s, double dt_s) { MoveBallistically(s, dt_s); }

void SimNode::Impl::ApplyRemoteStates() {
  const int64_t now = world->step();
  for (int i = 0; i < world->body_count(); ++i) {
    if (Owns(i) || !remote[i].valid) continue;
    ObjectState& s = state_scratch.state;  // reused: no allocation per body
    s = remote[i].state;
    Extrapolate(&s, static_cast<double>(now - static_cast<int64_t>(remote[i].step)) * scene.dt);
    world->SetState(i, s);
  }
}

}  // namespace dsim
