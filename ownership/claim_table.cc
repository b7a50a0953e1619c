#include "ownership/claim_table.h"

namespace dsim::ownership {

int ClaimTable::Add(Claim c) {
  claims_.push_back(c);
  return size() - 1;
}

Claim ClaimTable::Current(int i) const {
  auto h = holds_.find(i);
  if (h != holds_.end() && HoldSupersedes(h->second, Known(i))) return {me_, h->second.epoch};
  return Known(i);
}

ClaimRank ClaimTable::Rank(int i, uint32_t epoch, uint32_t owner) const {
  const Claim c = Current(i);
  if (epoch < c.epoch) return ClaimRank::kStale;
  if (epoch > c.epoch) return ClaimRank::kNewerEpoch;
  if (owner == c.owner) return ClaimRank::kCurrent;
  return ClaimSupersedes(epoch, owner, c.epoch, c.owner) ? ClaimRank::kLowerClaimant
                                                         : ClaimRank::kLosingClaimant;
}

bool ClaimTable::Move(int i, uint32_t owner, uint32_t epoch) {
  const bool was_mine = Owns(i);
  claims_[static_cast<size_t>(i)] = {owner, epoch};
  auto h = holds_.find(i);
  if (h != holds_.end() && !HoldSupersedes(h->second, Known(i))) holds_.erase(h);
  return was_mine && owner != me_;
}

std::vector<std::pair<int, HandOverHold>> ClaimTable::TakeDue(int64_t step) {
  std::vector<std::pair<int, HandOverHold>> due;
  for (auto it = holds_.begin(); it != holds_.end();) {
    if (static_cast<int64_t>(it->second.step) <= step) {
      if (HoldSupersedes(it->second, Known(it->first))) due.emplace_back(it->first, it->second);
      it = holds_.erase(it);
    } else {
      ++it;
    }
  }
  return due;
}

}  // namespace dsim::ownership
