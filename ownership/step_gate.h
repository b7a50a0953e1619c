#pragma once
// StepGate: bounded asynchrony (thesis section 2.3) and the lock-step baseline.
//
// A node starts step s+1 only while s+1 - (the slowest live peer's published step) <= B. Sync
// mode is B = 1 plus, before a step's correction, the states of exactly that step from every
// owner of a moving remote object (lock-step), but never a deadlock on a lost sample: after
// kSyncTimeoutS the step goes on with the latest states (extrapolated) and the timeout is
// counted by the caller. A peer not heard for a lease holds no one back: its step is stale (it
// is dead and about to be declared so, or this node, just woken from a freeze, has not
// rediscovered it yet), and waiting on it would stall every node that waits on this one.
#include <cstdint>
#include <stdexcept>
#include <string>

#include "ownership/membership.h"

namespace dsim::ownership {

class StepGate {
 public:
  static constexpr double kSyncTimeoutS =
      3.0;  // far beyond a step; only a lost sample waits this long
  static constexpr uint64_t kNoPeer = UINT64_MAX;

  // async_bound: B (>= 1); sync: lock-step (B = 1).
  StepGate(int async_bound, bool sync) : bound_(sync ? 1 : async_bound), sync_(sync) {
    if (async_bound < 1)
      throw std::invalid_argument("the async bound B must be at least 1 step, got " +
                                  std::to_string(async_bound));
  }

  // The B in force: the async bound, or 1 in lock-step.
  int64_t bound() const { return bound_; }
  // A peer past this step while this node, starting, is still at step 0 ran a world without
  // it: the gate lets no node of a world started together get more than B steps ahead, and this
  // allows as much again and a margin of 4 steps for the timing samples in flight.
  uint64_t WellPastStart() const { return 2 * static_cast<uint64_t>(bound_) + 4; }
  bool sync() const { return sync_; }

  // The slowest live peer's step among those heard within a lease (and since this node's
  // last freeze); kNoPeer when there is none.
  static uint64_t SlowestPeerStep(const Membership& members, Time now);
  // Whether this node, at `step` (completed), may start step + 1.
  bool Open(int64_t step, uint64_t slowest_peer_step) const {
    if (slowest_peer_step == kNoPeer) return true;
    return step + 1 - static_cast<int64_t>(slowest_peer_step) <= bound_;
  }
  // Lock-step: whether a remote moving object's state is current for `step` (or its owner is
  // gone, leaving or unknown, and nobody is waited on).
  static bool RemoteStateReady(int64_t step, bool owner_live, bool have_state,
                               uint64_t state_step) {
    if (!owner_live) return true;
    return have_state && state_step >= static_cast<uint64_t>(step);
  }
  // Whether a peer's published step shows it ran more than B ahead of this node's step
  // `completed`: it does not wait for this node (it declared it dead).
  bool RanAhead(int64_t peer_step, int64_t completed) const {
    return peer_step > completed + bound_;
  }

 private:
  int64_t bound_;
  bool sync_;
};

}  // namespace dsim::ownership
