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
      if (world->IndexOf(static_cast<int>(c.object_id())) < 0)
        return "unknown object " + std::to_string(c.object_id());
      if (!finite(c.force()) || !finite(c.point()) || !std::isfinite(c.duration_s()) ||
          c.duration_s() < 0 || c.duration_s() > 3600) {
        return "apply_force needs finite force and point and a duration in [0, 3600] s";
      }
      return "";
    case COMMAND_REMOVE_OBJECT:
      if (world->IndexOf(static_cast<int>(c.object_id())) < 0)
        return "unknown object " + std::to_string(c.object_id());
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
      const bool arrived = remote.arrived().count(c.spec().object_id()) > 0;
      if (c.spec().object_id() < 1 ||
          (world->IndexOf(static_cast<int>(c.spec().object_id())) >= 0 && !arrived))
        return "add_object needs a new object id >= 1, got " + std::to_string(c.spec().object_id());
      ObjectDescription d;
      const std::string why = wire::FromObjectSpec(c.spec(), &d);
      if (!why.empty()) return "add_object: " + why;
      if (!finite(c.position()) || !finite(c.orientation()) || !finite(c.velocity()))
        return "add_object needs a finite position, orientation and velocity";
      const Eigen::Quaterniond q(c.orientation()[0], c.orientation()[1], c.orientation()[2],
                                 c.orientation()[3]);
      if (std::abs(q.norm() - 1.0) > 1e-3) return "add_object needs a unit orientation quaternion";
      if (c.owner_node() != 0 && c.owner_node() != me) {
        const ownership::Peer* p = members.Find(c.owner_node());
        if (!p || !p->seen || !p->alive)
          return "add_object: owner node " + std::to_string(c.owner_node()) + " is not a live node";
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
      spdlog::info("sim_node {}: command {} (kind {}) applied at step {}", me, c.command_id(),
                   c.kind(), world->step());
    }
  }
  pending_adds.clear();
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
    for (const auto& [id, p] : members.peers()) {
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
  claims.Add({owner, 1});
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
      ++commands_applied["apply_force"];
      break;
    }
    case COMMAND_REMOVE_OBJECT: {
      const int i = world->IndexOf(static_cast<int>(c.object_id()));
      if (Owns(i)) {
        ModalState m = wire::ToModalState(world->body(i), me, claims.Known(i).epoch,
                                          static_cast<uint64_t>(world->step()));
        io.state_w.Dispose(m);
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
  spdlog::info("sim_node {}: command {} (kind {}) applied at step {}", me, c.command_id(), c.kind(),
               world->step());
}

}  // namespace dsim
