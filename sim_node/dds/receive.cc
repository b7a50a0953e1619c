// What the node hears: states, specs, timings and liveliness taken from its readers.
#include <ModalStateBatchPubSubTypes.h>
#include <ModalStatePubSubTypes.h>
#include <NodeTimingPubSubTypes.h>
#include <ObjectSpecPubSubTypes.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <fastdds/dds/core/LoanableSequence.hpp>

#include "common/cpu_clock.h"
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
  std::vector<KeptState> ready, expired;
  remote.TakeHeld(Clock::now(), &ready, &expired);
  for (const KeptState& k : ready) HandleState(k.state, k.source);
  for (const KeptState& k : expired) {
    Reject("ModalState.unknown_owner", "object " + std::to_string(k.state.object_id()) +
                                           " claimed by unknown node " +
                                           std::to_string(k.state.owner_node()));
  }
}

void SimNode::Impl::ProcessStates(DataReader* reader) {
  // Taken in batches: one lock of the reader's history per batch, not per sample.
  ModalStateSeq data;
  SampleInfoSeq infos;
  while (reader->take(data, infos, 512) == ReturnCode_t::RETCODE_OK) {
    for (ModalStateSeq::size_type k = 0; k < data.length(); ++k) {
      if (!infos[k].valid_data || io.FromMe(infos[k])) continue;
      HandleState(data[k], Source(infos[k]));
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
      const StateSource source = Source(infos[k]);
      const bool from_owner = agent.members.IsParticipantOf(b.node_id(), source.participant);
      ownership::Peer* p = agent.members.Find(b.node_id());
      if (p && from_owner) {
        p->live_states = true;
        // Its step s is under way: s - 1 is completed, which its NodeTiming, written less
        // often than every step (MaybePublishTiming), may not have said yet. The gate reads it.
        if (p->seen && p->alive && b.step() > 0) p->step = std::max(p->step, b.step() - 1);
      }
      for (const ModalState& m : b.states()) {
        if (m.owner_node() != b.node_id() || m.step() != b.step()) {
          Reject("ModalStateBatch.inconsistent",
                 "object " + std::to_string(m.object_id()) + " of node " +
                     std::to_string(m.owner_node()) + " at step " + std::to_string(m.step()) +
                     " in a batch of node " + std::to_string(b.node_id()) + " at step " +
                     std::to_string(b.step()));
          continue;
        }
        HandleState(m, source, &from_owner);
      }
    }
    io.batch_r->return_loan(data, infos);
  }
}

StateSource SimNode::Impl::Source(const SampleInfo& info) {
  return {info.source_timestamp.to_ns(), NodeEndpoints::ParticipantOf(info)};
}

void SimNode::Impl::HandleState(const ModalState& m, const StateSource& source,
                                const bool* from_owner) {
  const Admission a = remote.Admit(m, source, from_owner);
  if (a.kind == Admission::kRefused) Reject(a.reject_kind, a.detail);
  if (a.kind == Admission::kNewClaim) Take(m.owner_node(), a.body, m.epoch());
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
    const ownership::TimingSample sample{t.node_id(),
                                         NodeEndpoints::ParticipantOf(info),
                                         t.step(),
                                         t.smoothed_iter_s(),
                                         t.objects(),
                                         t.cost_s(),
                                         t.leaving(),
                                         t.yielded(),
                                         t.hears(),
                                         t.members(),
                                         info.source_timestamp.to_ns()};
    const ownership::TimingOutcome outcome =
        agent.members.OnTiming(sample, Clock::now(), agent.running);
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
    agent.freeze.OnPeerTiming(agent.members.Find(t.node_id()), info.source_timestamp.to_ns(),
                              t.step());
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
    if (it != io.writer_to_node.end()) agent.members.MarkSuspect(it->second);
  }
  // Without a quorum of the world it yields, and judges no one (QuorumGuard).
  if (!CheckQuorum(now)) return;
  // After a freeze, a node that has heard no peer again is the one cut off: it judges no one
  // until it hears someone (or kSilenceUnheardS have passed).
  if (!agent.freeze.MayJudge(agent.members, now)) return;
  agent.members.JudgeDeaths(now, agent.freeze.InWakeGrace(now), agent.freeze.SparesUnheard(now),
                            [&](uint32_t id, double silent) {
                              spdlog::warn("sim_node {}: node {} is gone (silent for {:.2f} s){}",
                                           me, id, silent,
                                           agent.members.Find(id)->leaving ? " after leaving" : "");
                              AdoptFrom(id);
                            });
  AdoptOrphans();
}

// The quorum check of a running node (ownership/quorum_guard.h): false while it yields, and
// for a joiner that hears no quorum (it judges no one).
bool SimNode::Impl::CheckQuorum(Clock::time_point now) {
  if (!agent.running || agent.joining || stop) {
    // Not part of the world: a peer's yield is not this node's to count (a joiner that
    // adopted nothing would still drop the yielded node from its members).
    agent.members.HoldYieldWatch(now);
    // Nor a silence, unless it hears a quorum: a join that falls in a cut would otherwise
    // declare the other side dead and run on as a quorum of its own side (QuorumGuard).
    return !agent.joining || agent.quorum.MayJudge(agent.members, now);
  }
  if (agent.rejoin_due) return false;  // joins anew between steps
  const ownership::QuorumVerdict v = agent.quorum.Check(&agent.members, now);
  const ownership::QuorumView& view = agent.quorum.last_view();
  auto ids = [](const std::vector<uint32_t>& list) {
    std::string s;
    for (uint32_t n : list) s += (s.empty() ? "" : ",") + std::to_string(n);
    return s;
  };
  switch (v) {
    case ownership::QuorumVerdict::kHold:
    case ownership::QuorumVerdict::kDisabled:
      return true;
    case ownership::QuorumVerdict::kYield:
      agent.migration.DropOffers();
      if (view.cut_from_lower != 0) {
        spdlog::warn(
            "sim_node {}: cut from node {}, which its peers still hear; yields (the higher node "
            "of the two): simulates and publishes none of its {} objects",
            me, view.cut_from_lower, OwnedCount());
      } else {
        spdlog::warn(
            "sim_node {}: sees {} of the world's {} nodes ({} of {}), no quorum; yields: "
            "simulates and publishes none of its {} objects until it sees one",
            me, view.connected.size(), view.members.size(), ids(view.connected), ids(view.members),
            OwnedCount());
      }
      PublishTiming();
      return false;
    case ownership::QuorumVerdict::kStay:
      return false;
    case ownership::QuorumVerdict::kGoOn:
      ++agent.counts.yield_go_ons;
      spdlog::info(
          "sim_node {}: sees a quorum again ({} of {}); nobody adopted its objects, it goes on "
          "with its {} objects",
          me, ids(view.connected), ids(view.members), OwnedCount());
      PublishTiming();
      return true;
    case ownership::QuorumVerdict::kRejoin:
      ++agent.counts.yield_rejoins;
      spdlog::info(
          "sim_node {}: sees a quorum again ({} of {}); it was declared dead meanwhile and joins "
          "anew",
          me, ids(view.connected), ids(view.members));
      agent.rejoin_due = true;  // between steps (MaybeEndSilence)
      return false;
  }
  return true;
}

void SimNode::Impl::ProcessSpecs() {
  ObjectSpecSeq data;
  SampleInfoSeq infos;
  while (io.spec_r->take(data, infos, 256) == ReturnCode_t::RETCODE_OK) {
    for (ObjectSpecSeq::size_type k = 0; k < data.length(); ++k) {
      if (!infos[k].valid_data || io.FromMe(infos[k])) continue;
      const std::string why = remote.OnSpec(data[k]);
      if (!why.empty())
        Reject("ObjectSpec.invalid", "object " + std::to_string(data[k].object_id()) + ": " + why);
    }
    io.spec_r->return_loan(data, infos);
  }
}

// Between steps: objects of live peers that this node did not have join the world, as
// remote objects at their owner's latest state. A state whose spec never comes is rejected.
void SimNode::Impl::ApplyArrivals() {
  std::vector<KeptState> again, expired;
  std::vector<RemoteStates::Ready> ready;
  remote.TakeArrivals(
      Clock::now(), [this](uint32_t id) { return commands.AddDue(id); }, &again, &ready, &expired);
  for (const KeptState& k : again) HandleState(k.state, k.source);
  for (const KeptState& k : expired) {
    Reject("ModalState.unknown_object",
           "object " + std::to_string(k.state.object_id()) + " (no ObjectSpec or owner for it)");
  }
  for (const RemoteStates::Ready& r : ready) {
    const ModalState& m = r.kept.state;
    const uint32_t id = m.object_id();
    ObjectConfig o;
    wire::FromObjectSpec(r.spec, &o.description);  // validated in RemoteStates::OnSpec
    o.description.id = static_cast<int>(id);
    o.position = {m.p_WB()[0], m.p_WB()[1], m.p_WB()[2]};
    o.orientation =
        Eigen::Quaterniond(m.q_WB()[0], m.q_WB()[1], m.q_WB()[2], m.q_WB()[3]).normalized();
    o.velocity = {m.v_WB()[0], m.v_WB()[1], m.v_WB()[2]};
    int i = -1;
    try {
      i = world->AddBody(o);
    } catch (const std::exception& e) {
      Reject("ObjectSpec.invalid", "object " + std::to_string(id) + ": " + e.what());
      continue;
    }
    agent.claims.Add({0, 0});
    remote.Resize(static_cast<size_t>(world->body_count()));
    meter.AddObject();
    world->SetOwned(i, false);
    HandleState(m, r.kept.source);  // validated as any state: takes the owner and epoch
    spdlog::info("sim_node {}: object {} of node {} joined this node's world at step {}", me, id,
                 agent.claims.Known(i).owner, world->step());
    remote.MarkArrived(id);
  }
}

void SimNode::Impl::ApplyRemoteStates() {
  remote.ApplyTo(
      world.get(), [this](int i) { return Owns(i); }, world->step(), scene.dt);
}

}  // namespace dsim
