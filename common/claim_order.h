#pragma once
// The order of the claims on one object. A claim is (epoch, owner): every hand-over and every
// adoption raises the epoch, and a newer epoch supersedes an older one. Two claims under one
// epoch come from a crash that the survivors did not see alike: two of them adopt the object
// (one counted among the survivors a node that had joined a moment before the owner died,
// another did not), or one adopts it while the dead owner's hand-over to another node is
// still on its way. Then the lower node id's claim holds, on every node and for every
// observer alike, and the other claimant withdraws as soon as it hears the lower one.
#include <cstdint>

namespace dsim {

// Whether the claim (epoch, owner) supersedes the claim held (held_epoch, held_owner). Owner 0
// is an owner not known (yet): any claim of its epoch supersedes it, and it supersedes none.
constexpr bool ClaimSupersedes(uint32_t epoch, uint32_t owner, uint32_t held_epoch,
                               uint32_t held_owner) {
  if (epoch != held_epoch) return epoch > held_epoch;
  return owner != 0 && owner != held_owner && (held_owner == 0 || owner < held_owner);
}

}  // namespace dsim
