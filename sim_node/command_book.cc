#include "sim_node/command_book.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

#include "common/check.h"
#include "wire/wire.h"

namespace dsim {

std::string ValidateCommand(const Command& c, const World& world, uint32_t me,
                            const IsLiveNode& live, const std::set<uint32_t>& arrived) {
  auto finite = [](const auto& a) {
    for (double v : a) {
      if (!std::isfinite(v)) return false;
    }
    return true;
  };
  switch (c.kind()) {
    case COMMAND_APPLY_FORCE:
      if (world.IndexOf(static_cast<int>(c.object_id())) < 0)
        return "unknown object " + std::to_string(c.object_id());
      if (!finite(c.force()) || !finite(c.point()) || !std::isfinite(c.duration_s()) ||
          c.duration_s() < 0 || c.duration_s() > 3600) {
        return "apply_force needs finite force and point and a duration in [0, 3600] s";
      }
      return "";
    case COMMAND_REMOVE_OBJECT:
      if (world.IndexOf(static_cast<int>(c.object_id())) < 0)
        return "unknown object " + std::to_string(c.object_id());
      return "";
    case COMMAND_DELETE_CONSTRAINT:
      if (c.constraint() >= static_cast<uint32_t>(world.constraint_count())) {
        return "unknown constraint " + std::to_string(c.constraint()) + "; the scene has " +
               std::to_string(world.constraint_count());
      }
      return "";
    case COMMAND_PAUSE:
    case COMMAND_RESUME:
      return "";
    case COMMAND_ADD_OBJECT: {
      // An object that reached this node from its owner before the command did is this
      // command's object, not a clash.
      const uint32_t id = c.spec().object_id();
      const bool came = arrived.count(id) > 0;
      if (id < 1 || (world.IndexOf(static_cast<int>(id)) >= 0 && !came))
        return "add_object needs a new object id >= 1, got " + std::to_string(id);
      ObjectDescription d;
      const std::string why = wire::FromObjectSpec(c.spec(), &d);
      if (!why.empty()) return "add_object: " + why;
      if (!finite(c.position()) || !finite(c.orientation()) || !finite(c.velocity()))
        return "add_object needs a finite position, orientation and velocity";
      const Eigen::Quaterniond q(c.orientation()[0], c.orientation()[1], c.orientation()[2],
                                 c.orientation()[3]);
      if (std::abs(q.norm() - 1.0) > 1e-3) return "add_object needs a unit orientation quaternion";
      if (c.owner_node() != 0 && c.owner_node() != me && !(live && live(c.owner_node())))
        return "add_object: owner node " + std::to_string(c.owner_node()) + " is not a live node";
      return "";
    }
    default:
      return "unknown command kind " + std::to_string(c.kind());
  }
}

const char* CommandKindName(uint32_t kind) {
  switch (kind) {
    case COMMAND_ADD_OBJECT:
      return "add_object";
    case COMMAND_APPLY_FORCE:
      return "apply_force";
    case COMMAND_REMOVE_OBJECT:
      return "remove_object";
    case COMMAND_DELETE_CONSTRAINT:
      return "delete_constraint";
    case COMMAND_PAUSE:
      return "pause";
    case COMMAND_RESUME:
      return "resume";
    default:
      return "";
  }
}

CommandBook::CommandBook(size_t remembered) : capacity_(remembered) {
  DSIM_THROW_UNLESS(remembered >= 1, "a command book remembers at least one command");
}

bool CommandBook::Admit(const std::string& writer, uint64_t command_id) {
  auto [it, added] = seen_.insert({writer, command_id});
  if (!added) return false;
  seen_order_.push_back(it);
  while (seen_.size() > capacity_) {
    seen_.erase(seen_order_.front());
    seen_order_.pop_front();
  }
  return true;
}

void CommandBook::Schedule(const Command& c) { scheduled_.push_back(c); }

std::vector<Command> CommandBook::Due(int64_t step) {
  const uint64_t now = step < 0 ? 0 : static_cast<uint64_t>(step);
  std::vector<Command> due;
  auto waits = scheduled_.begin();
  for (auto it = scheduled_.begin(); it != scheduled_.end(); ++it) {
    if (it->step() <= now) {
      due.push_back(std::move(*it));
    } else {
      if (waits != it) *waits = std::move(*it);
      ++waits;
    }
  }
  scheduled_.erase(waits, scheduled_.end());
  return due;
}

void CommandBook::HoldAdd(const Command& c) { pending_adds_.push_back(c); }

std::vector<Command> CommandBook::TakeAdds() {
  std::vector<Command> adds;
  adds.swap(pending_adds_);
  return adds;
}

bool CommandBook::AddDue(uint32_t object_id) const {
  auto names = [object_id](const Command& c) {
    return c.kind() == COMMAND_ADD_OBJECT && c.spec().object_id() == object_id;
  };
  return std::any_of(pending_adds_.begin(), pending_adds_.end(), names) ||
         std::any_of(scheduled_.begin(), scheduled_.end(), names);
}

void CommandBook::Count(uint32_t kind) {
  const std::string name = CommandKindName(kind);
  if (!name.empty()) ++applied_[name];
}

int64_t CommandBook::Applied(const std::string& name) const {
  auto it = applied_.find(name);
  return it == applied_.end() ? 0 : it->second;
}

}  // namespace dsim
