#include "ownership/membership.h"

#include <algorithm>

namespace dsim::ownership {

TimingOutcome Membership::OnTiming(const TimingSample& t, Time now, bool running) {
  Peer& p = peers_[t.node];
  TimingOutcome outcome;
  if (p.seen && p.participant != t.participant) {
    if (p.alive && SecondsBetween(p.last_heard, now) < kLeaseS) {
      outcome.duplicate_node_id = true;
      return outcome;
    }
    outcome.restarted = true;
  }
  const bool same = p.seen && p.participant == t.participant;
  if (t.yielded && (!same || !p.yielded)) {
    p.yield_heard_from = now;
    p.yield_watched_from = now;
    p.yielded_ns = t.written_ns;
  }
  p.yielded = t.yielded;
  p.hears = t.hears;
  p.members = t.members;
  // A yielded node declared dead stays dead: it publishes nothing of its objects, and it
  // comes back as a new participant or, when nobody ran on without it, un-yielded.
  if (same && !p.alive && t.yielded) {
    p.last_heard = now;
    return outcome;
  }
  if (!p.seen || !p.alive || p.participant != t.participant)
    p.first_heard = running ? now : Time::min();
  p.participant = t.participant;
  outcome.revived = !p.alive && !t.leaving;
  p.seen = true;
  p.alive = true;
  p.suspect = false;
  p.last_heard = now;
  p.step = std::max(p.step, t.step);
  p.smoothed_iter_s = t.smoothed_iter_s;
  p.objects = t.objects;
  p.cost_s = t.cost_s;
  p.leaving = p.leaving || t.leaving;
  return outcome;
}

void Membership::MarkSuspect(uint32_t n) { peers_[n].suspect = true; }

std::vector<uint32_t> Membership::JudgeDeaths(
    Time now, bool in_wake_grace, bool spare_unheard_after_wake,
    const std::function<void(uint32_t, double)>& on_death) {
  std::vector<uint32_t> dead;
  for (auto& [id, p] : peers_) {
    if (!p.seen || !p.alive) continue;
    if (in_wake_grace) continue;  // rediscovery after a freeze churns matches and liveliness
    // A peer not heard again since the freeze may just not be rediscovered yet (that took
    // more than 5 s here at times): the others judge it; this node does only much later.
    if (!p.heard_after_wake && spare_unheard_after_wake) continue;
    const double silent = SecondsBetween(std::max(p.last_heard, watch_from_), now);
    const bool silent_dead =
        ((p.suspect && silent > kLeaseS) || silent > 2 * kLeaseS) && !HeardByConnected(id, now);
    const bool yield_dead = p.yielded && SecondsBetween(p.yield_watched_from, now) > kYieldAdoptS;
    if (silent_dead || yield_dead) {
      p.alive = false;
      p.suspect = false;
      dead.push_back(id);
      if (on_death) on_death(id, silent);
    }
  }
  return dead;
}

std::vector<uint32_t> Membership::LiveNodes(uint32_t me, bool include_me) const {
  std::vector<uint32_t> out;
  if (include_me) out.push_back(me);
  for (const auto& [id, p] : peers_) {
    if (p.seen && p.alive && !p.leaving) out.push_back(id);
  }
  std::sort(out.begin(), out.end());
  return out;
}

bool Membership::Hears(uint32_t n, Time now) const {
  const Peer* p = Find(n);
  return p && p->seen && SecondsBetween(p->last_heard, now) < kHearS;
}

std::vector<uint32_t> Membership::HeardNow(Time now) const {
  std::vector<uint32_t> out;
  for (const auto& [id, p] : peers_) {
    if (Hears(id, now)) out.push_back(id);
  }
  return out;
}

bool Membership::Connected(uint32_t n, Time now) const {
  return me_ != 0 && Hears(n, now) && Lists(Find(n)->hears, me_);
}

bool Membership::HeardByConnected(uint32_t n, Time now) const {
  for (const auto& [id, p] : peers_) {
    if (id != n && p.alive && Connected(id, now) && Lists(p.hears, n) && Lists(p.members, n))
      return true;
  }
  return false;
}

void Membership::RestartWatch(Time now) {
  watch_from_ = now;
  HoldYieldWatch(now);
  for (auto& [id, p] : peers_) p.suspect = false;
}

void Membership::HoldYieldWatch(Time now) {
  for (auto& [id, p] : peers_) p.yield_watched_from = now;
}

bool Membership::Known(uint32_t n) const {
  auto it = peers_.find(n);
  return it != peers_.end() && it->second.seen;
}

bool Membership::Live(uint32_t n) const {
  auto it = peers_.find(n);
  return it != peers_.end() && it->second.seen && it->second.alive && !it->second.leaving;
}

bool Membership::IsParticipantOf(uint32_t n, const std::string& participant) const {
  auto it = peers_.find(n);
  return it != peers_.end() && it->second.seen && it->second.participant == participant;
}

const Peer* Membership::Find(uint32_t n) const {
  auto it = peers_.find(n);
  return it == peers_.end() ? nullptr : &it->second;
}

Peer* Membership::Find(uint32_t n) {
  auto it = peers_.find(n);
  return it == peers_.end() ? nullptr : &it->second;
}

}  // namespace dsim::ownership
