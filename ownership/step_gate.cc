#include "ownership/step_gate.h"

#include <algorithm>

namespace dsim::ownership {

uint64_t StepGate::SlowestPeerStep(const Membership& members, Time now) {
  uint64_t slowest = kNoPeer;
  for (const auto& [id, p] : members.peers()) {
    const bool fresh =
        SecondsBetween(p.last_heard, now) <= Membership::kLeaseS && p.heard_after_wake;
    if (p.seen && p.alive && !p.leaving && fresh) slowest = std::min(slowest, p.step);
  }
  return slowest;
}

}  // namespace dsim::ownership
