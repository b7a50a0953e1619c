#include "ownership/freeze_guard.h"

#include <algorithm>

namespace dsim::ownership {

bool FreezeGuard::Ran(Time now, Time* froze_at) {
  const bool froze = last_ran_ != Time() && SecondsBetween(last_ran_, now) > kLeaseS;
  if (froze) *froze_at = last_ran_;
  last_ran_ = now;
  return froze;
}

WakeOutcome FreezeGuard::OnWake(Time froze_at, Time now, int64_t now_ns, bool running,
                                Membership* members) {
  if (!running) return WakeOutcome::kStarting;
  ++freezes_survived_;
  bool have_peers = false;
  for (auto& [id, p] : members->peers()) {
    p.last_heard = now;
    p.suspect = false;
    p.heard_after_wake = false;
    have_peers = have_peers || (p.seen && p.alive && !p.leaving);
  }
  wake_grace_until_ = After(now, kWakeGraceS);
  woke_at_ = now;
  rediscovered_ = false;
  woke_ns_ = now_ns;
  if (!have_peers) return WakeOutcome::kNoPeers;
  silent_ = true;
  // Every peer that hears nothing declares this node dead within two leases counted from
  // froze_at. A peer's NodeTiming written half a second after that tells which it did: a
  // peer that declared it dead runs ahead of it, one that did not waits for it (bounded
  // asynchrony). Timings that waited in the socket while this process was stopped are older.
  const Time declared_by = After(froze_at, 2 * kLeaseS + 0.5);
  const Time decide_after = std::max(now, declared_by);
  decide_after_ns_ =
      now_ns + std::chrono::duration_cast<std::chrono::nanoseconds>(decide_after - now).count();
  for (auto& [id, p] : members->peers()) p.step_after_wake = -1;
  silence_deadline_ = decide_after + std::chrono::seconds(2);
  return WakeOutcome::kSilent;
}

void FreezeGuard::OnPeerTiming(Peer* p, int64_t written_ns, uint64_t step) const {
  if (silent_ && written_ns >= decide_after_ns_) p->step_after_wake = static_cast<int64_t>(step);
  if (written_ns >= woke_ns_) p->heard_after_wake = true;  // not one that waited in the socket
}

SilenceEnd FreezeGuard::EndSilence(const Membership& members, int owned, int64_t completed_step,
                                   const StepGate& gate, Time now) {
  if (!silent_) return SilenceEnd::kNotSilent;
  bool declared_dead = owned == 0, all_waited = true, any_heard = false;
  for (const auto& [id, p] : members.peers()) {
    if (!p.seen || p.leaving) continue;
    if (p.step_after_wake < 0) {
      all_waited = false;
      continue;
    }
    any_heard = true;
    if (gate.RanAhead(p.step_after_wake, completed_step)) declared_dead = true;
  }
  if (declared_dead) {
    silent_ = false;
    // It joins anew on a new participant, whose matches are fresh: the churn of the old one's
    // rediscovery is not its own, and its peers count it among the adopters of the next node to
    // die as soon as it has been in the world kEstablishedS (AdoptionRule::Survivors). A grace
    // would keep it from judging that death, and the objects it is to adopt would wait for it.
    wake_grace_until_ = now;
    return SilenceEnd::kRejoin;
  }
  const bool heard_enough = any_heard && (all_waited || now > silence_deadline_);
  if (!heard_enough && SecondsBetween(woke_at_, now) < kSilenceUnheardS) return SilenceEnd::kStay;
  silent_ = false;
  return heard_enough ? SilenceEnd::kGoOn : SilenceEnd::kGoOnUnheard;
}

bool FreezeGuard::HeardSinceWake(const Membership& members) const {
  if (woke_at_ == Time()) return true;  // never frozen
  for (const auto& [id, p] : members.peers()) {
    if (p.seen && p.heard_after_wake) return true;
  }
  return false;
}

bool FreezeGuard::ShouldRediscover(const Membership& members, Time now) {
  if (!silent_ || rediscovered_ || SecondsBetween(woke_at_, now) < kRediscoverS ||
      HeardSinceWake(members))
    return false;
  rediscovered_ = true;
  return true;
}

bool FreezeGuard::MayJudge(const Membership& members, Time now) const {
  return HeardSinceWake(members) || SecondsBetween(woke_at_, now) >= kSilenceUnheardS;
}

}  // namespace dsim::ownership
