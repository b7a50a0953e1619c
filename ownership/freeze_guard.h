#pragma once
// FreezeGuard: what a node does when it finds that it did not run for more than a lease
// (SIGSTOP, a stalled machine).
//
// Its peers stopped hearing it: after two leases of silence each declares it dead and adopts
// its objects under a new epoch. The node stays silent (publishes no state, timing or
// ownership) until it knows whether that happened (EndSilence): if so it joins the running
// world as a new joiner, else it goes on. So it never simulates an object adopted while it
// slept, and never publishes a duplicate as current. Its peers rediscover it meanwhile, with
// liveliness lost and regained on the way: no peer is judged until kWakeGraceS have passed
// (unless it rejoins on a new participant), and a node that has heard no peer again since the
// freeze is the one cut off: it judges no one until it hears someone (or kSilenceUnheardS have
// passed).
//
// Times: the caller's steady clock, and CLOCK_REALTIME nanoseconds where they are compared
// with a sample's source time. No DDS here.
#include <cstdint>

#include "ownership/membership.h"
#include "ownership/step_gate.h"

namespace dsim::ownership {

enum class WakeOutcome {
  kStarting,  // not running yet: discovery and the joining wait may block for a while
  kNoPeers,   // no peer to adopt its objects: it goes on
  kSilent,    // silent until it knows whether its objects were adopted
};

enum class SilenceEnd {
  kNotSilent,
  kStay,         // still waiting for the peers' late timings
  kRejoin,       // its objects were adopted: it gives up what it owned and joins anew
  kGoOn,         // every peer waited for it (or enough did, by the deadline): it goes on
  kGoOnUnheard,  // no late timing came for kSilenceUnheardS: it goes on
};

class FreezeGuard {
 public:
  static constexpr double kLeaseS = Membership::kLeaseS;
  static constexpr double kWakeGraceS = 5.0;
  static constexpr double kSilenceUnheardS = 10;  // longest silence while no peer is heard again
  // A silent node that has heard no peer again this long after its freeze asks for a new
  // participant (ShouldRediscover): three leases, past the two in which every peer declares it
  // dead and drops its participant.
  static constexpr double kRediscoverS = 3 * kLeaseS;

  // This process sees itself running at `now`. Returns true, with *froze_at, when it had not
  // run for more than a lease before (call OnWake then).
  bool Ran(Time now, Time* froze_at);
  // The freeze from froze_at to now (now_ns: CLOCK_REALTIME of now). Resets what the peers
  // were last heard (they were not heard because this node did not run).
  WakeOutcome OnWake(Time froze_at, Time now, int64_t now_ns, bool running, Membership* members);
  // A peer's NodeTiming written at written_ns (its source time) for `step`.
  void OnPeerTiming(Peer* p, int64_t written_ns, uint64_t step) const;
  // Ends the silence after a freeze. Its objects were adopted when a newer epoch of each has
  // come (`owned` is 0), or when a peer's late timing shows it ran ahead (it declared this
  // node dead, and the survivors adopt all of a dead node's objects). When every peer's late
  // timing shows it waited instead, nobody declared it dead and it goes on with its objects.
  // A node that hears no late timing (its peers all gone, or not rediscovered) goes on after
  // kSilenceUnheardS.
  SilenceEnd EndSilence(const Membership& members, int owned, int64_t completed_step,
                        const StepGate& gate, Time now);

  // Whether a silent node should open a new participant now: true once per freeze, when no
  // peer has been heard since the wake kRediscoverS after it. The peers dropped the old
  // participant when its lease ran out; one that comes back under the same GUID is not always
  // matched again (the side that did not expire the other keeps what it had acknowledged), and
  // the node would hear no one until kSilenceUnheardS and then go on alone. A new participant
  // is a new one to every peer; the node stays silent and decides as before (EndSilence).
  bool ShouldRediscover(const Membership& members, Time now);

  // Whether this node judges peers at all now (it has heard a peer since its last freeze, or
  // the freeze is long past).
  bool MayJudge(const Membership& members, Time now) const;
  bool InWakeGrace(Time now) const { return now < wake_grace_until_; }
  // A peer not heard since the freeze is spared this long after it.
  bool SparesUnheard(Time now) const { return SecondsBetween(woke_at_, now) < kSilenceUnheardS; }

  bool silent() const { return silent_; }
  Time woke_at() const { return woke_at_; }
  int64_t freezes_survived() const { return freezes_survived_; }

 private:
  // A peer heard since the last wake (a timing written after it), or no freeze yet.
  bool HeardSinceWake(const Membership& members) const;

  Time last_ran_;  // the last time this process saw itself running
  bool silent_ = false;
  bool rediscovered_ = false;     // a new participant was asked for since the last wake
  Time wake_grace_until_;         // no peer is judged before this, after a freeze
  Time woke_at_;                  // the end of the last freeze
  Time silence_deadline_;         // give up waiting for the adoptions
  int64_t decide_after_ns_ = 0;   // CLOCK_REALTIME: peers' timings from then on decide
  int64_t woke_ns_ = 0;           // CLOCK_REALTIME of woke_at
  int64_t freezes_survived_ = 0;  // times this process found it had not run for a lease
};

}  // namespace dsim::ownership
