// Operator commands (dsim command): validated, then applied at their step by every node.
#include <CommandPubSubTypes.h>
#include <ModalStatePubSubTypes.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <cmath>
#include <sstream>

#include "sim_node/dds/sim_node_impl.h"
#include "wire/wire.h"

namespace dsim {

// Commands: validated, then applied at their step (0: at once) by every node; object
// commands act where the object is owned.
void SimNode::Impl::ProcessCommands() {
  Command c;
  SampleInfo info;
  while (io.cmd_r->take_next_sample(&c, &info) == ReturnCode_t::RETCODE_OK) {
    if (!info.valid_data) continue;
    std::ostringstream writer;
    writer << info.sample_identity.writer_guid();
    if (!commands.Admit(writer.str(), c.command_id())) continue;  // duplicate
    const std::string why = ValidateCommand(
        c, *world, me,
        [this](uint32_t n) {
          const ownership::Peer* p = agent.members.Find(n);
          return p && p->seen && p->alive;
        },
        remote.arrived());
    if (!why.empty()) {
      Reject("Command.invalid", why);
      continue;
    }
    commands.Schedule(c);
  }
  for (const Command& due : commands.Due(world->step())) ApplyCommand(due);
}

// Objects join between steps, never between a step's two halves.
void SimNode::Impl::ApplyPendingAdds() {
  for (const Command& c : commands.TakeAdds()) {
    if (AddObject(c)) {
      commands.Count(COMMAND_ADD_OBJECT);
      spdlog::info("sim_node {}: command {} (kind {}) applied at step {}", me, c.command_id(),
                   c.kind(), world->step());
    }
  }
}

// Every node adds the object alike; its owner (named, or the lowest live node id) simulates
// it from this step on and publishes its spec and states.
bool SimNode::Impl::AddObject(const Command& c) {
  ObjectConfig o;
  wire::FromObjectSpec(c.spec(), &o.description);  // validated in ValidateCommand
  o.description.id = static_cast<int>(c.spec().object_id());
  o.position = {c.position()[0], c.position()[1], c.position()[2]};
  o.orientation = Eigen::Quaterniond(c.orientation()[0], c.orientation()[1], c.orientation()[2],
                                     c.orientation()[3]);
  o.velocity = {c.velocity()[0], c.velocity()[1], c.velocity()[2]};
  uint32_t owner = c.owner_node();
  if (owner == 0) {
    owner = me;
    for (const auto& [id, p] : agent.members.peers()) {
      if (p.seen && p.alive && !p.leaving) owner = std::min(owner, id);
    }
  }
  if (world->IndexOf(o.description.id) >= 0)
    return true;  // it reached this node through its owner first
  int i = -1;
  try {
    i = world->AddBody(o);
  } catch (const std::exception& e) {
    Reject("Command.invalid", std::string("add_object: ") + e.what());
    return false;
  }
  agent.claims.Add({owner, 1});
  remote.Resize(static_cast<size_t>(world->body_count()));
  meter.AddObject();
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
      world->AddExternalForce(i, {c.force()[0], c.force()[1], c.force()[2]},
                              {c.point()[0], c.point()[1], c.point()[2]}, world->step() + steps);
      commands.Count(COMMAND_APPLY_FORCE);
      break;
    }
    case COMMAND_REMOVE_OBJECT: {
      const int i = world->IndexOf(static_cast<int>(c.object_id()));
      if (Owns(i)) {
        ModalState m = wire::ToModalState(world->body(i), me, agent.claims.Known(i).epoch,
                                          static_cast<uint64_t>(world->step()));
        io.state_w.Dispose(m);
      }
      world->RemoveBody(i);
      commands.Count(COMMAND_REMOVE_OBJECT);
      break;
    }
    case COMMAND_DELETE_CONSTRAINT:
      world->DeleteConstraint(static_cast<int>(c.constraint()));
      commands.Count(COMMAND_DELETE_CONSTRAINT);
      break;
    case COMMAND_PAUSE:
      commands.Pause();
      agent.orphan_watch_from = Clock::now();
      commands.Count(COMMAND_PAUSE);
      break;
    case COMMAND_RESUME:
      commands.Resume();
      agent.orphan_watch_from = Clock::now();
      commands.Count(COMMAND_RESUME);
      break;
    case COMMAND_ADD_OBJECT:
      commands.HoldAdd(c);  // at the next step boundary (ApplyPendingAdds)
      return;
  }
  spdlog::info("sim_node {}: command {} (kind {}) applied at step {}", me, c.command_id(), c.kind(),
               world->step());
}

}  // namespace dsim
