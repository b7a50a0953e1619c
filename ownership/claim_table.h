#pragma once
// ClaimTable: the claim (owner, epoch) on every object of the world as one node knows it, and
// the hand-overs to that node that wait for their step (hand-over holds).
//
// Claims are ordered by common/claim_order.h: a higher epoch supersedes a lower one; under one
// epoch claimed by two nodes the lower node id holds, on every node alike. A hand-over to this
// node is installed between steps only (its state is after the sender's step H, the receiver
// integrates from H + 1); until then it is a hold, and it counts as this node's claim whenever
// it supersedes the claim known (Current): a state of the sender under the old epoch is stale,
// and a second claim of the hand-over's epoch by a higher node loses to it.
//
// Objects are numbered by their index in the node's world (0..size()-1). Owner 0 is an owner
// not known (yet). No DDS here: the node converts samples to (owner, epoch) before asking.
#include <cstddef>
#include <cstdint>
#include <map>
#include <utility>
#include <vector>

#include "common/claim_order.h"

namespace dsim::ownership {

struct Claim {
  uint32_t owner = 0;
  uint32_t epoch = 0;
};

// A hand-over to this node whose state is after `step` of its sender.
struct HandOverHold {
  uint64_t step = 0;
  uint32_t epoch = 0;
};

// How a claim that a sample brings (a ModalState's owner and epoch) ranks against the claim known.
enum class ClaimRank {
  kStale,           // an older epoch: sent before an ownership change already known
  kCurrent,         // the claim known
  kNewerEpoch,      // a higher epoch: the object moved
  kLowerClaimant,   // the epoch known, claimed by a lower node id: it holds from now on
  kLosingClaimant,  // the epoch known, claimed by a higher node id: it loses to the claim known
};

class ClaimTable {
 public:
  explicit ClaimTable(uint32_t me) : me_(me) {}

  uint32_t me() const { return me_; }
  int size() const { return static_cast<int>(claims_.size()); }
  // Appends an object with claim c; returns its index.
  int Add(Claim c);
  // Resets every object's claim (the initial partition).
  void Set(int i, Claim c) { claims_.at(static_cast<size_t>(i)) = c; }

  // The claim known from the samples, without the holds.
  const Claim& Known(int i) const { return claims_[static_cast<size_t>(i)]; }
  bool Owns(int i) const { return claims_[static_cast<size_t>(i)].owner == me_; }
  // The claim on object i, a hand-over to this node that waits for its step included.
  Claim Current(int i) const;
  // Whether the hand-over hold h supersedes the claim c.
  bool HoldSupersedes(const HandOverHold& h, const Claim& c) const {
    return ClaimSupersedes(h.epoch, me_, c.epoch, c.owner);
  }

  // How (epoch, owner) ranks against Current(i).
  ClaimRank Rank(int i, uint32_t epoch, uint32_t owner) const;

  // The object moved to `owner` under `epoch` (a state or an Ownership message of a new claim).
  // A hold that no longer supersedes it is dropped. Returns whether this node owned the object
  // before and no longer does (it must release it).
  bool Move(int i, uint32_t owner, uint32_t epoch);

  // A hand-over to this node, installed once this node has completed `h.step`.
  void Hold(int i, const HandOverHold& h) { holds_[i] = h; }
  bool HasHold(int i) const { return holds_.count(i) > 0; }
  bool AnyHold() const { return !holds_.empty(); }
  void ClearHolds() { holds_.clear(); }
  // Removes the holds due at `step` (their sender's step <= step) and returns those that still
  // supersede the claim known, in object order: the hand-overs to install now.
  std::vector<std::pair<int, HandOverHold>> TakeDue(int64_t step);

 private:
  uint32_t me_;
  std::vector<Claim> claims_;          // per object index
  std::map<int, HandOverHold> holds_;  // object index -> hand-over waiting for its step
};

}  // namespace dsim::ownership
