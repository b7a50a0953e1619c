// What the node publishes: every sample goes through a dds::Writer (checked, its bytes counted),
// nothing while the node is silent after a freeze, and nothing but its NodeTiming while it
// yields for want of a quorum (Quiet).
#include <CommandPubSubTypes.h>
#include <ModalStateBatchPubSubTypes.h>
#include <ModalStatePubSubTypes.h>
#include <NodeTimingPubSubTypes.h>
#include <ObjectSpecPubSubTypes.h>
#include <OwnershipPubSubTypes.h>
#include <spdlog/spdlog.h>

#include "sim_node/dds/sim_node_impl.h"
#include "wire/wire.h"

namespace dsim {

// ---- publishing -----------------------------------------------------------------------
void SimNode::Impl::PublishSpec(int i) {
  if (Quiet()) return;
  ObjectSpec spec = wire::ToObjectSpec(world->body(i).model->description());
  spec.object_id(static_cast<uint32_t>(world->body(i).id));
  io.spec_w.Write(spec);
}

void SimNode::Impl::PublishState(int i) {
  step_states.clear();
  step_states.push_back(wire::ToModalState(world->body(i), me, agent.claims.Known(i).epoch,
                                           static_cast<uint64_t>(world->step())));
  PublishStepStates(io.StateReaders());
}

void SimNode::Impl::PublishOwnedStates(bool all) {
  // A reader that matched ModalState since the last step (a viewer, a joining node) gets every
  // object's state at once, fixed ones included: while the topic had no reader its history
  // was not kept up to date.
  const int32_t readers = io.StateReaders();
  if (readers > state_readers) all = true;
  state_readers = readers;
  step_states.clear();
  for (int i = 0; i < world->body_count(); ++i) {
    if (!Owns(i)) continue;
    if (world->body(i).status == BodyStatus::kRemoved) continue;
    const bool fixed = world->body(i).model->fixed();
    if (all || !fixed || world->step() % fixed_publish_period == 0 || music->IsStick(i)) {
      step_states.push_back(wire::ToModalState(world->body(i), me, agent.claims.Known(i).epoch,
                                               static_cast<uint64_t>(world->step())));
    }
  }
  PublishStepStates(readers);
}

void SimNode::Impl::PublishStepStates(int32_t readers) {
  if (step_states.empty()) return;
  // Checked after the conversion and again before every write (Quiet: a clock reading where
  // the node is not silent): a freeze that falls among the writes, a step's tens of per-object
  // writes while a viewer reads ModalState, is noticed before the next one, so that at most the
  // write under way goes out after the wake. The rest of the step's states are not written.
  const auto silence_rest = [&](size_t from) {
    agent.counts.silenced_states += static_cast<int64_t>(step_states.size() - from);
  };
  if (Quiet()) return silence_rest(0);
  // Per object only while some subscriber reads ModalState: the sim_nodes read the batches,
  // and a write with no reader would only fill the history (which PublishOwnedStates renews
  // for the next reader that matches).
  if (!io.state_w || readers > 0) {
    for (size_t k = 0; k < step_states.size(); ++k) {
      if (k > 0 && Quiet()) return silence_rest(k);
      io.state_w.Write(step_states[k]);
    }
  }
  batch.node_id(me);
  batch.step(step_states.front().step());
  uint32_t chunk = 0;
  for (size_t k = 0; k < step_states.size(); k += MODAL_STATE_BATCH_MAX, ++chunk) {
    if (Quiet()) return silence_rest(k);
    const size_t end = std::min(step_states.size(), k + MODAL_STATE_BATCH_MAX);
    batch.chunk(chunk);
    batch.states().assign(step_states.begin() + static_cast<std::ptrdiff_t>(k),
                          step_states.begin() + static_cast<std::ptrdiff_t>(end));
    io.batch_w.Write(batch);
  }
  batch_step = static_cast<int64_t>(batch.step());
}

void SimNode::Impl::UnregisterState(int i, uint32_t epoch) {
  ModalState m =
      wire::ToModalState(world->body(i), me, epoch, static_cast<uint64_t>(world->step()));
  io.state_w.Unregister(m);
}

void SimNode::Impl::PublishTiming(bool leaving) {
  // A joining node is not part of the world yet: a timing of its step 0 would hold the
  // running nodes back (bounded asynchrony) while it waits for their states.
  if (Frozen() || agent.joining) return;
  NodeTiming t;
  t.node_id(me);
  t.step(static_cast<uint64_t>(completed_step));  // never a step still in progress
  t.iter_s(last_iter_s);
  t.smoothed_iter_s(meter.load().iteration_s());
  t.wait_s(last_wait_s);
  t.objects(static_cast<uint32_t>(OwnedCount()));
  t.cost_s(PublishedWork());
  t.leaving(leaving);
  // What it sees of the world (QuorumGuard): the peers' quorum checks and death judgements
  // read it.
  const auto now = Clock::now();
  t.yielded(agent.quorum.yielded());
  t.hears(agent.members.HeardNow(now));
  t.members(ownership::QuorumGuard::Members(agent.members));
  io.timing_w.Write(t);
  last_timing = std::move(t);
  timing_written = true;
  last_timing_publish = Clock::now();
}

// The peers read a running node's progress from its batches too (receive.cc, ProcessBatches: a
// batch of step s means step s - 1 completed), so a NodeTiming at the end of every step would
// mostly repeat it to them; each one costs a reliable write to every peer, the peers' receive
// threads and their liveliness timers. It goes out at every step while some other subscriber
// reads NodeTiming (dsim status, the bridge, a recorder: more readers matched than this node's
// own and its peers'), as ModalState does. Otherwise only where the batch did not carry the
// news: no batch at this step (no moving objects, yielded, frozen), lock-step (every node waits
// for every step), a change in what else it says (objects, yielded, the nodes heard, the
// members), or kTimingPeriodS since the last one (the load balance, liveliness); a node that
// waits while a peer may wait for it, and its batches have not said its step, publishes it at
// once (WaitStep).
void SimNode::Impl::MaybePublishTiming() {
  if (opt.sync || !timing_written || batch_step != world->step() ||
      Since(last_timing_publish) >= kTimingPeriodS ||
      last_timing.objects() != static_cast<uint32_t>(OwnedCount()) ||
      last_timing.yielded() != agent.quorum.yielded()) {
    PublishTiming();
    return;
  }
  int32_t sim_node_readers = 1;  // its own
  for (const auto& [id, p] : agent.members.peers()) sim_node_readers += p.seen ? 1 : 0;
  const auto now = Clock::now();
  if (io.TimingReaders() > sim_node_readers || last_timing.hears() != agent.members.HeardNow(now) ||
      last_timing.members() != ownership::QuorumGuard::Members(agent.members))
    PublishTiming();
}

void SimNode::Impl::PublishOwnership(int i, uint32_t kind, uint32_t from, uint32_t to,
                                     uint32_t epoch) {
  if (Quiet()) return;
  Ownership o = wire::ToOwnership(world->body(i), kind, from, to, epoch,
                                  static_cast<uint64_t>(world->step()));
  io.own_w.Write(o);
}

// ---- migration ------------------------------------------------------------------------
void SimNode::Impl::PublishNegotiation(int i, uint32_t kind, uint32_t from, uint32_t to,
                                       uint64_t step, double cost_s) {
  if (Quiet()) return;
  Ownership o;
  o.object_id(static_cast<uint32_t>(world->body(i).id));
  o.kind(kind);
  o.from_node(from);
  o.to_node(to);
  o.epoch(agent.claims.Known(i).epoch);
  o.step(step);
  o.q_WB({1, 0, 0, 0});
  o.mode_count(static_cast<uint32_t>(world->body(i).model->mode_count()));
  o.cost_s(cost_s);
  io.own_w.Write(o);
}

// The node's work (CPU time of its step's computation) as NodeTiming carries it: T / work is its
// speed factor, which the peers' offload rule scales object costs by (balancer::CostOn). 0 where
// that factor means nothing: a node without objects computes a few us per step among its DDS
// threads, too little to tell its speed by, unless a CPU quota gives it.
double SimNode::Impl::PublishedWork() const {
  return OwnedCount() > 0 || meter.load().speed_from_quota() ? meter.load().work_s() : 0.0;
}

// The measured cost of the owned objects per step (s), as the balancer weighs them.
double SimNode::Impl::OwnedCost() const {
  double c = 0;
  for (int i = 0; i < world->body_count(); ++i) {
    if (Owns(i)) c += meter.cost(i).cost_s();
  }
  return c;
}

std::vector<balancer::NodeLoad> SimNode::Impl::Loads() const {
  std::vector<balancer::NodeLoad> v;
  const int n = OwnedCount();
  // Like the peers' (from their NodeTiming, PublishedWork): the work per object and T / work,
  // unknown (0) where the published work is 0. Every node sees the same loads.
  const double work = PublishedWork();
  v.push_back({me, meter.load().iteration_s(), n, !stop, n ? meter.load().work_s() / n : 0.0,
               work > 0 ? meter.load().speed_factor() : 0.0});
  for (const auto& [id, p] : agent.members.peers()) {
    if (!p.seen || !p.alive || p.leaving) continue;
    v.push_back({id, p.smoothed_iter_s, static_cast<int>(p.objects), true,
                 p.objects ? p.cost_s / p.objects : 0.0,
                 p.cost_s > 0 ? p.smoothed_iter_s / p.cost_s : 0.0});
  }
  return v;
}

void SimNode::Impl::Reject(const std::string& kind, const std::string& detail) {
  rejected.Reject(kind, detail);
}

}  // namespace dsim
