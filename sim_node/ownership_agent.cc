#include "sim_node/ownership_agent.h"

#include "common/claim_order.h"

namespace dsim {

OwnershipAgent::OwnershipAgent(uint32_t me)
    : claims(me), members(me), migration(me, balancer::BalancerConfig()), me_(me) {}

void OwnershipAgent::Configure(const balancer::BalancerConfig& b, int async_bound, bool sync) {
  b.Validate();
  balance = b;
  migration = ownership::Migration(me_, balance);
  gate = ownership::StepGate(async_bound, sync);
}

int OwnershipAgent::OwnedCount() const {
  int n = 0;
  for (int i = 0; i < claims.size(); ++i) n += claims.Owns(i);
  return n;
}

bool OwnershipAgent::GateOpen(int64_t step, Clock::time_point now) const {
  return gate.Open(step, ownership::StepGate::SlowestPeerStep(members, now));
}

bool OwnershipAgent::Take(uint32_t owner, int i, uint32_t epoch) {
  if (!claims.Move(i, owner, epoch)) return false;
  migration.Released(i);
  ++counts.released;
  return true;
}

void OwnershipAgent::Took(int i, uint32_t epoch) {
  migration.Taken(i);
  claims.Set(i, {me_, epoch});
}

TransferVerdict OwnershipAgent::JudgeTransfer(const Ownership& o, int i,
                                              const std::string& participant) const {
  TransferVerdict v;
  // Stale, already known (our own too), or a second claim under the epoch known that loses to
  // it (common/claim_order.h: the lower node id's holds).
  const ownership::Claim c = claims.Current(i);
  if (!ClaimSupersedes(o.epoch(), o.to_node(), c.epoch, c.owner)) return v;
  if (o.kind() != OWNERSHIP_HANDOVER && o.kind() != OWNERSHIP_ADOPT) return v;
  // A hand-over comes from the object's current owner; an adoption names a known node and
  // takes the object from its owner. Claims from anyone else are refused.
  auto known = [&](uint32_t n) { return n == me_ || members.Known(n); };
  // From the owner this node knows, or two or more epochs ahead of it: then the claimant held
  // the epoch in between (a chain of hand-overs whose first link is still on its way). Or a
  // lower node's claim under the epoch known, which was raised from the same owner.
  const ownership::Claim& k = claims.Known(i);
  const bool from_owner =
      o.from_node() == k.owner || o.epoch() > k.epoch + 1 || o.epoch() == c.epoch;
  const uint32_t claimant = o.kind() == OWNERSHIP_HANDOVER ? o.from_node() : o.to_node();
  if (!from_owner || !known(o.to_node()) || (o.from_node() != me_ && !known(o.from_node())) ||
      !members.IsParticipantOf(claimant, participant)) {
    if (!running || joining) {
      v.kind = TransferVerdict::kHistory;  // the history a joining node receives
      return v;
    }
    v.kind = TransferVerdict::kRefuse;
    v.detail = "object " + std::to_string(o.object_id()) + " from node " +
               std::to_string(o.from_node()) + " to " + std::to_string(o.to_node());
    return v;
  }
  if (o.to_node() == me_) {
    // An adoption in this node's name that it did not make changes nothing.
    v.kind = o.kind() == OWNERSHIP_ADOPT ? TransferVerdict::kIgnore : TransferVerdict::kToMe;
    return v;
  }
  v.kind = TransferVerdict::kMoved;
  return v;
}

void OwnershipAgent::HoldHandOver(int i, uint64_t step, uint32_t epoch, const ObjectState& state) {
  claims.Hold(i, {step, epoch});
  hand_over_states_[i] = state;
}

std::vector<OwnershipAgent::DueHandOver> OwnershipAgent::TakeDueHandOvers(int64_t step) {
  std::vector<DueHandOver> due;
  for (const auto& [i, h] : claims.TakeDue(step)) {
    auto s = hand_over_states_.find(i);
    due.push_back({i, h, s->second});
    hand_over_states_.erase(s);
  }
  return due;
}

void OwnershipAgent::ForgetMigrations() {
  migration.Clear();
  claims.ClearHolds();
  hand_over_states_.clear();
}

std::string OwnershipAgent::OnClaim(const Ownership& o, int i, const std::string& participant,
                                    const RemoteState& state) {
  if (o.epoch() != 1 || o.from_node() != 0 || o.step() != 0)
    return "an initial claim is of epoch 1, from node 0, at step 0";
  // Counted once the claimant's NodeTiming is known from the same participant (Decide).
  startup->OnClaim(o.to_node(), participant, o.object_id());
  claimed_states_[i][o.to_node()] = state;
  return "";
}

const RemoteState* OwnershipAgent::ClaimedState(int i, uint32_t claimant) const {
  auto by_node = claimed_states_.find(i);
  if (by_node == claimed_states_.end()) return nullptr;
  auto s = by_node->second.find(claimant);
  return s == by_node->second.end() ? nullptr : &s->second;
}

void OwnershipAgent::EndStartup() {
  startup.reset();
  claimed_states_.clear();
}

}  // namespace dsim
