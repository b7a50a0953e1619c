#include "ownership/startup_claims.h"

#include <algorithm>
#include <utility>

#include "ownership/adoption_rule.h"

namespace dsim::ownership {

StartupClaims::StartupClaims(uint32_t me, std::vector<uint32_t> objects, std::set<uint32_t> mine)
    : me_(me), objects_(std::move(objects)), mine_(std::move(mine)) {}

void StartupClaims::OnClaim(uint32_t node, const std::string& participant, uint32_t object) {
  if (node == me_) return;
  Heard& h = heard_[node];
  if (h.participant != participant) {
    h.participant = participant;
    h.objects.clear();
  }
  h.objects.insert(object);
}

StartupDecision StartupClaims::Decide(const Membership& members, uint64_t well_past_step,
                                      bool window_over, bool adopt_unclaimed) const {
  StartupDecision d;
  for (const auto& [id, p] : members.peers()) {
    if (id != me_ && p.seen && p.alive && !p.leaving && p.step > well_past_step) {
      d.verdict = StartupVerdict::kYield;
      d.running_peer = id;
      d.running_step = p.step;
      return d;
    }
  }
  // The counted claimants (rule 1), each with whether it runs already.
  std::map<uint32_t, bool> running_of;
  for (const auto& [node, h] : heard_) {
    if (members.Live(node) && members.IsParticipantOf(node, h.participant))
      running_of[node] = members.Find(node)->step >= 1;
  }
  for (uint32_t o : objects_) {
    // The owner by rule 2: a running claimant first, then the lower node id.
    uint32_t owner = mine_.count(o) ? me_ : 0;
    bool owner_runs = false;  // this node does not run yet
    for (const auto& [node, runs] : running_of) {
      if (!heard_.at(node).objects.count(o)) continue;
      if (owner == 0 || (runs && !owner_runs) || (runs == owner_runs && node < owner)) {
        owner = node;
        owner_runs = runs;
      }
    }
    if (owner == 0) {
      d.unclaimed.push_back(o);
      continue;
    }
    if (mine_.count(o) && owner != me_) {
      d.verdict = StartupVerdict::kLostClaim;
      d.lost_object = o;
      d.lost_to = owner;
      return d;
    }
    if (owner == me_) {
      for (const auto& [node, runs] : running_of) {
        if (heard_.at(node).objects.count(o)) d.overlaps_won.emplace_back(o, node);
      }
    }
    d.owners[o] = owner;
  }
  if (!d.unclaimed.empty()) {
    if (!window_over) return d;  // kWait
    if (!adopt_unclaimed) {
      d.verdict = StartupVerdict::kMissing;
      return d;
    }
    const std::vector<uint32_t> live = members.LiveNodes(me_, true);
    for (uint32_t o : d.unclaimed) {
      const uint32_t adopter = AdoptionRule::Adopter(o, live);
      d.owners[o] = adopter == me_ ? me_ : 0;
      if (adopter == me_) d.adopted.push_back(o);
    }
  }
  d.verdict = StartupVerdict::kRun;
  return d;
}

}  // namespace dsim::ownership
