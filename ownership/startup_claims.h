#pragma once
// StartupClaims: the initial claims of the nodes that start a world together, as one starting
// node hears them, and what that node does next (Decide).
//
// Every node that starts with objects (its --own list, or its block of the default partition)
// announces each of them as an initial claim (epoch 1) and publishes no state before it runs;
// it learns the other objects' owners from the others' claims, never from a guess. The rules,
// the same on every node:
//  1. A claim counts once its claimant is known (its NodeTiming heard, from the participant that
//     wrote the claim) and while that claimant is live.
//  2. A node runs once every object of the scene is claimed (by itself or by counted claims).
//     The owner of an object claimed twice is the claimant that already runs (step >= 1: it
//     started with that claim), else the lower node id.
//  3. A node whose own claim loses by rule 2 stops at start (kLostClaim): the lists overlap.
//  4. A node that finds a peer well past the start (step > `well_past_step`: that world started
//     without it) claims nothing and joins it with no objects (kYield): a restarted node.
//  5. Objects nobody claims by the end of the start-up window: with `adopt_unclaimed`, object o
//     goes to live[o mod n], live the node and its live peers in node-id order (the crash
//     adoption rule, AdoptionRule::Adopter); two nodes that saw different peers then claim one
//     object under epoch 1 and the lower node id keeps it (claim_order.h). Without it (the
//     default partition, whose every block has a known node) the node fails (kMissing).
// No DDS here: the node passes node ids, participants (GUID prefixes as text) and object ids.
#include <cstdint>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "ownership/membership.h"

namespace dsim::ownership {

enum class StartupVerdict {
  kWait,       // not every object is claimed yet
  kRun,        // run with `owners`
  kYield,      // the world runs without this node: it joins with no objects
  kLostClaim,  // one of this node's claims loses (lost_object, lost_to): it stops
  kMissing,    // the window is over, objects are unclaimed and none may be adopted
};

struct StartupDecision {
  StartupVerdict verdict = StartupVerdict::kWait;
  // kRun: object id -> owner (0: an unclaimed object another node adopts; its states tell).
  std::map<uint32_t, uint32_t> owners;
  std::vector<uint32_t> adopted;          // kRun: unclaimed objects this node adopts (rule 5)
  std::vector<uint32_t> unclaimed;        // kWait, kMissing: objects nobody claims yet
  uint32_t lost_object = 0, lost_to = 0;  // kLostClaim
  uint32_t running_peer = 0;              // kYield: the peer past the start
  uint64_t running_step = 0;
  // Objects this node keeps although a higher starting node claims them too: (object, node).
  std::vector<std::pair<uint32_t, uint32_t>> overlaps_won;
};

class StartupClaims {
 public:
  // `objects`: the scene's object ids; `mine`: this node's initial claims (a subset).
  StartupClaims(uint32_t me, std::vector<uint32_t> objects, std::set<uint32_t> mine);

  // An initial claim of `object` by `node`, written by `participant`. Claims of an earlier
  // participant of that node (before a restart) are dropped.
  void OnClaim(uint32_t node, const std::string& participant, uint32_t object);
  // This node adopts `object` (rule 5): it is its claim from now on.
  void AddMine(uint32_t object) { mine_.insert(object); }

  // The decision with the peers as `members` knows them. `window_over`: the start-up window
  // has ended (rule 5).
  StartupDecision Decide(const Membership& members, uint64_t well_past_step, bool window_over,
                         bool adopt_unclaimed) const;

  const std::set<uint32_t>& mine() const { return mine_; }

 private:
  struct Heard {
    std::string participant;
    std::set<uint32_t> objects;
  };
  uint32_t me_;
  std::vector<uint32_t> objects_;
  std::set<uint32_t> mine_;
  std::map<uint32_t, Heard> heard_;  // node -> its claims
};

}  // namespace dsim::ownership
