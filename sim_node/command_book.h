#pragma once
// CommandBook: a node's book of operator commands (dsim command, the `Command` topic), without
// DDS. It decides which samples are duplicates, whether a command is valid, when it is due,
// which add_object commands wait for the next step boundary, whether the world is paused, and
// counts the commands applied by kind. The node keeps what touches the world and DDS: it takes
// the samples, applies a due command's action and adds the objects.
//
// The node's round:
//   for each sample taken:  if (!book.Admit(writer, c.command_id())) skip  (duplicate)
//                           why = ValidateCommand(c, world, me, live, arrived); reject if not ""
//                           book.Schedule(c)
//   for (c : book.Due(world.step())): apply it (add_object: book.HoldAdd(c)), book.Count(c.kind())
//   at the step boundary:   for (c : book.TakeAdds()): add the object, book.Count(add_object)
#include <Command.h>

#include <cstddef>
#include <cstdint>
#include <deque>
#include <functional>
#include <map>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "physics/world.h"

namespace dsim {

// Whether node `id` is a live peer of this node (seen and alive in its membership).
using IsLiveNode = std::function<bool(uint32_t id)>;

// Returns "" when `c` may be applied to `world` by node `me`, else why not:
//  - apply_force: a known object, finite force and point, a duration in [0, 3600] s;
//  - remove_object: a known object; delete_constraint: an index below the scene's count;
//  - pause, resume: always valid;
//  - add_object: an object id >= 1 not in the world, unless it is in `arrived` (it reached
//    this node from its owner before the command did, so it is this command's object); a
//    valid ObjectSpec (wire::FromObjectSpec); a finite position, orientation and velocity; a
//    unit orientation quaternion (within 1e-3); an owner node that is 0 (the lowest live node
//    id), `me` or a node for which `live` is true;
//  - any other kind: "unknown command kind K".
std::string ValidateCommand(const Command& c, const World& world, uint32_t me,
                            const IsLiveNode& live, const std::set<uint32_t>& arrived);

// The name of a command kind in the node's metrics ("add_object", "apply_force",
// "remove_object", "delete_constraint", "pause", "resume"); "" for an unknown kind.
const char* CommandKindName(uint32_t kind);

class CommandBook {
 public:
  // How many (writer, command_id) pairs the book remembers by default: a foreign writer can
  // make it forget old pairs, never grow it without end.
  static constexpr size_t kRememberedCommands = 65536;

  explicit CommandBook(size_t remembered = kRememberedCommands);

  // Duplicates. A command is identified by its writer (the GUID as text) and its command_id.
  // Returns true and remembers the pair the first time; false for a pair it remembers (a
  // duplicate, to be skipped). Once `capacity()` pairs are remembered, the oldest (by first
  // arrival) is forgotten to make room: a duplicate arriving after that many newer pairs is
  // taken as new.
  bool Admit(const std::string& writer, uint64_t command_id);
  size_t remembered() const { return seen_.size(); }
  size_t capacity() const { return capacity_; }

  // Scheduling. A valid command waits until the world reaches its step; step 0 or a step
  // already reached makes it due at the next Due().
  void Schedule(const Command& c);
  // The commands due at world step `step` (their step <= step), in arrival order, removed
  // from the book; the others keep waiting.
  std::vector<Command> Due(int64_t step);
  size_t scheduled() const { return scheduled_.size(); }

  // add_object commands that are due wait for the next step boundary: objects join between
  // steps, never between a step's two halves.
  void HoldAdd(const Command& c);
  // The held adds in the order they were held, removed from the book.
  std::vector<Command> TakeAdds();
  size_t held_adds() const { return pending_adds_.size(); }
  // Whether an add_object of `object_id` is held or scheduled: a state of that object coming
  // from its owner then waits for the command instead of joining as an arrival.
  bool AddDue(uint32_t object_id) const;

  // The paused state (pause and resume commands).
  void Pause() { paused_ = true; }
  void Resume() { paused_ = false; }
  bool paused() const { return paused_; }

  // Counts a command of `kind` applied, under CommandKindName(kind) (an unknown kind is not
  // counted).
  void Count(uint32_t kind);
  // The commands applied of kind `name` ("apply_force", ...); 0 if none.
  int64_t Applied(const std::string& name) const;
  // All counts by kind name, for the metrics (kinds never applied are absent).
  const std::map<std::string, int64_t>& applied() const { return applied_; }

 private:
  using Pair = std::pair<std::string, uint64_t>;

  const size_t capacity_;
  std::set<Pair> seen_;
  std::deque<std::set<Pair>::const_iterator> seen_order_;  // oldest first
  std::vector<Command> scheduled_;                         // in arrival order
  std::vector<Command> pending_adds_;                      // due, for the step boundary
  bool paused_ = false;
  std::map<std::string, int64_t> applied_;
};

}  // namespace dsim
