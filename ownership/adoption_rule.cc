#include "ownership/adoption_rule.h"

#include <algorithm>

namespace dsim::ownership {

std::vector<uint32_t> AdoptionRule::Survivors(const Membership& members, uint32_t dead, uint32_t me,
                                              bool me_in, Time joined_at, Time now) {
  const Peer* d = members.Find(dead);
  // A yielded node is gone from the moment it yielded (it has published nothing since).
  const Time gone = d && d->yielded ? d->yield_heard_from : d ? d->last_heard : Time::min();
  const Time cutoff = d ? After(gone, -kEstablishedS) : Time::min();
  std::vector<uint32_t> out;
  if (me_in && joined_at <= cutoff) out.push_back(me);
  for (const auto& [id, p] : members.peers()) {
    if (id != dead && p.seen && p.alive && !p.leaving && !p.yielded && p.first_heard <= cutoff &&
        members.Hears(id, now))
      out.push_back(id);
  }
  if (out.empty()) return members.LiveNodes(me, me_in);
  std::sort(out.begin(), out.end());
  return out;
}

bool AdoptionRule::WatchesOrphans(bool active, uint32_t me,
                                  const std::vector<uint32_t>& live_with_me, double watched_s,
                                  double since_state_s) {
  if (!active || watched_s < kOrphanS) return false;
  if (since_state_s > kDeafS) return false;
  return !live_with_me.empty() && *std::min_element(live_with_me.begin(), live_with_me.end()) == me;
}

}  // namespace dsim::ownership
