#include "ownership/migration.h"

#include <algorithm>
#include <cmath>

namespace dsim::ownership {

void Migration::Offered(int i, uint32_t to, uint64_t step, Time now) {
  offers_out_[i] = {to, step, now, false};
  ++counts_.offers_sent;
}

OfferVerdict Migration::OnOffer(int i, const OfferIn& o, const Claim& known, bool from_sender,
                                bool open, bool willing, int64_t step, Time now,
                                const std::function<std::vector<balancer::NodeLoad>()>& loads) {
  // Not for us, or an old offer from the history a joining node receives: ignored.
  if (o.to != me_ || !open || o.step < static_cast<uint64_t>(step)) return OfferVerdict::kIgnore;
  if (o.epoch != known.epoch && from_sender) {
    // Offered under an epoch this node does not know yet (a hand-over still on its way)
    // or no longer: declined, not an error.
    ++counts_.offers_declined;
    return OfferVerdict::kDecline;
  }
  const bool valid = o.from == known.owner && o.epoch == known.epoch && from_sender &&
                     std::isfinite(o.cost_s) && o.cost_s >= 0;
  if (!valid) return OfferVerdict::kReject;
  // The receiver's cap (AcceptCap): what it takes in one cool-down window, in its own time.
  bool accept = willing && !InCooldown(step) && !expected_in_.count(i);
  if (accept) {
    const std::vector<balancer::NodeLoad> l = loads();
    const double cap = balancer::AcceptCap(me_, l, config_);
    const balancer::NodeLoad* from = nullptr;
    for (const auto& n : l) {
      if (n.node == o.from) from = &n;
    }
    const double c = from ? balancer::CostOn(*from, l.front(), o.cost_s) : o.cost_s;
    accept = from && (accepted_cost_s_ + c <= cap || (accepted_cost_s_ == 0 && c <= 1.5 * cap));
    if (accept) accepted_cost_s_ += c;
  }
  if (!accept) {
    ++counts_.offers_declined;
    return OfferVerdict::kDecline;
  }
  expected_in_[i] = {o.from, o.step, now, Time()};
  return OfferVerdict::kAccept;
}

void Migration::OnAnswer(int i, bool accepted, uint32_t from, uint32_t to, bool from_receiver) {
  auto it = offers_out_.find(i);
  if (from != me_ || it == offers_out_.end() || it->second.to != to || !from_receiver) return;
  if (accepted) {
    it->second.accepted = true;
  } else {
    ++counts_.offers_refused;
    offers_out_.erase(it);
  }
}

std::vector<Migration::HandOverDue> Migration::Tick(int64_t step, Time now,
                                                    const ClaimTable& claims,
                                                    const Membership& members,
                                                    std::vector<Overdue>* overdue) {
  const uint64_t at = static_cast<uint64_t>(step);
  std::vector<HandOverDue> due;
  for (auto it = offers_out_.begin(); it != offers_out_.end();) {
    const int i = it->first;
    const OfferOut& off = it->second;
    const Peer* peer = members.Find(off.to);
    const bool receiver_live = peer && peer->alive && !peer->leaving;
    if (!claims.Owns(i) || !receiver_live ||
        (!off.accepted && SecondsBetween(off.sent, now) > kOfferTimeoutS)) {
      it = offers_out_.erase(it);
      continue;
    }
    if (off.accepted && at >= off.step) {
      due.push_back({i, off.to});
      ++counts_.migrations_out;
      cooldown_until_ = std::max(cooldown_until_, step + config_.cooldown_steps);
      it = offers_out_.erase(it);
      continue;
    }
    ++it;
  }
  for (auto it = expected_in_.begin(); it != expected_in_.end();) {
    const Peer* peer = members.Find(it->second.from);
    const bool sender_live = peer && peer->alive;
    ExpectedIn& e = it->second;
    if (at >= e.step && e.due_since == Time()) e.due_since = now;
    const bool late = e.due_since != Time() && SecondsBetween(e.due_since, now) > kHandOverWaitS;
    const bool still_senders = claims.Known(it->first).owner == e.from;
    if (late && sender_live && still_senders && overdue)
      overdue->push_back({it->first, e.from, e.step});
    if (!sender_live || !still_senders || late) {
      it = expected_in_.erase(it);
    } else {
      ++it;
    }
  }
  if (offers_out_.empty() && expected_in_.empty() && !InCooldown(step)) accepted_cost_s_ = 0;
  return due;
}

bool Migration::AwaitingHandOver(int64_t step, const ClaimTable& claims) const {
  const uint64_t at = static_cast<uint64_t>(step);
  for (const auto& [i, e] : expected_in_) {
    if (at >= e.step && !claims.HasHold(i)) return true;
  }
  return false;
}

void Migration::Installed(int i, int64_t step) {
  if (!expected_in_.count(i)) return;
  ++counts_.migrations_in;
  cooldown_until_ = std::max(cooldown_until_, step + config_.cooldown_steps);
}

void Migration::Clear() {
  offers_out_.clear();
  expected_in_.clear();
  accepted_cost_s_ = 0;
}

}  // namespace dsim::ownership
