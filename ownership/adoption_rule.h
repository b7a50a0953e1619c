#pragma once
// AdoptionRule: who adopts the objects of a dead node, and which objects are orphans.
//
// Crash adoption: the adopter of object o is survivors[o mod n], survivors in node-id order.
// It depends only on the object and the survivor set, not on the order in which a survivor
// learns of the others' adoptions, so every survivor computes the same. The survivors are the
// live nodes that were already part of the world kEstablishedS before the dead node was last
// heard (Survivors).
//
// Orphans: an object that nobody has published for kOrphanS while this node advanced well past
// its last state (so the world is not stalled, and a live owner would be within the asynchrony
// bound): its owner died in a way the survivors did not agree on (a hand-over to a node that
// died at once, a node that joined in the middle of an adoption). The lowest live node adopts
// it, under an epoch kOrphanEpochJump ahead of any it knows, so that the adoption supersedes
// claims it may not have heard of; its states then make every node agree.
//
// Times are the caller's steady clock, or seconds and nanoseconds of CLOCK_REALTIME where
// they are compared with a sample's source time. No DDS here.
#include <cstdint>
#include <vector>

#include "ownership/membership.h"

namespace dsim::ownership {

class AdoptionRule {
 public:
  static constexpr double kAdoptEvidenceS =
      3.0;  // a crash adoption needs a state this close to the end
  static constexpr double kEstablishedS = 1.0;  // a node this long in the world adopts (Survivors)
  static constexpr double kOrphanS = 2.5;       // > two leases: the crash adoption comes first
  static constexpr int64_t kOrphanSteps = 50;
  static constexpr uint32_t kOrphanEpochJump = 1024;
  // An adopter starts from the last state moved ballistically for at most this long: over a
  // longer gap a straight line (no gravity, no contacts) ends up inside other objects.
  static constexpr double kMaxExtrapolationS = 0.25;
  // A node that hears no state at all for this long is deaf (cut off, rediscovering): the
  // world is not, and it judges no orphans.
  static constexpr double kDeafS = 0.5;

  // The survivors of `dead` that adopt its objects: the live nodes that were already part of
  // the world kEstablishedS before `dead` was last heard. Every survivor must compute the
  // same list, and the moment each declares the death differs by up to a lease (liveliness
  // lost, or two leases of silence); a node that joined in between would be counted by some
  // and not by others, and two of them would adopt one object under one epoch. What each
  // heard of the dead node last, and when it first heard a node that joined a running world,
  // differ by the network's delay only; the nodes a node found when it started count as there
  // from the beginning (so do the nodes of the initial partition for each other). Falls back
  // to every live node when none qualifies. A yielded peer adopts nothing (QuorumGuard), and
  // a yielded dead node was last heard when it yielded. `me_in`: this node is part of the world
  // (running, not joining, not leaving); `joined_at`: since when (Time::min() for the initial
  // partition).
  // Peers not heard at `now` (Membership::Hears) are left out: silent too, they are about to
  // be declared dead (a cut that took several nodes), and whether one of them is judged a
  // moment before or after `dead` must not change the list.
  static std::vector<uint32_t> Survivors(const Membership& members, uint32_t dead, uint32_t me,
                                         bool me_in, Time joined_at, Time now);
  // The adopter of object `object_id` among `survivors` (not empty, node-id order).
  static uint32_t Adopter(uint32_t object_id, const std::vector<uint32_t>& survivors) {
    return survivors[object_id % survivors.size()];
  }
  // Whether the dead node was seen to simulate the object lately: a state of it under the
  // epoch known, written within kAdoptEvidenceS of the dead node's last timing (realtime ns).
  // A claim held from an old history (a node that joined meanwhile) may be out of date; a
  // real orphan among such objects is taken up by the orphan rule.
  static bool SeenLately(bool have_state, uint32_t state_epoch, uint32_t claim_epoch,
                         int64_t last_heard_ns, int64_t state_written_ns) {
    return have_state && state_epoch == claim_epoch &&
           last_heard_ns - state_written_ns < static_cast<int64_t>(kAdoptEvidenceS * 1e9);
  }

  // Whether this node judges orphans now: it is the lowest live node, it has watched for
  // kOrphanS (since it started running or the world was paused or resumed), and it hears
  // states. `active`: running, not paused, silent, joining or stopping.
  static bool WatchesOrphans(bool active, uint32_t me, const std::vector<uint32_t>& live_with_me,
                             double watched_s, double since_state_s);
  // Whether an object whose latest state is `age_s` old and `behind_steps` behind this
  // node's completed step is an orphan. Fixed objects are published every
  // `fixed_publish_period` steps only, and get a second more.
  static bool IsOrphan(double age_s, int64_t behind_steps, bool fixed, int64_t async_bound,
                       int64_t fixed_publish_period) {
    const int64_t steps_allowed = async_bound + (fixed ? fixed_publish_period : 0) + kOrphanSteps;
    return !(age_s < kOrphanS + (fixed ? 1.0 : 0.0) || behind_steps < steps_allowed);
  }
  // The epoch of an orphan's adoption.
  static uint32_t OrphanEpoch(uint32_t claim_epoch, uint32_t state_epoch) {
    return (claim_epoch > state_epoch ? claim_epoch : state_epoch) + kOrphanEpochJump;
  }
};

}  // namespace dsim::ownership
