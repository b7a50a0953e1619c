#pragma once
// QuorumGuard: no object simulated by two nodes at once while the network is cut.
//
// The members of the world, as this node sees them (Members): itself and every peer it has not
// declared dead and that is not leaving. The membership changes only by a join (a peer heard),
// a leave (its NodeTiming says so) and a death declared by a node that holds a quorum; a node
// that yields declares no one dead, so its members stay those of the last agreement.
//
// A quorum (IsQuorum) is more than half of the members connected to each other, or exactly
// half when it holds the lowest member id (so in an even split exactly one side has it, and
// each side can tell alone). Connected: this node and the peer hear each other's NodeTiming
// (Membership::Connected, within Membership::kHearS; each NodeTiming lists what its node hears).
//
// A running node without a quorum yields: within kHearS of the cut it stops simulating and
// publishing its objects (it keeps publishing its NodeTiming, `yielded`) and judges no one.
// So does a node that is cut from a lower member which its connected peers still hear (a
// one-way or single-link cut) for kCutPersistS: the higher of the two yields, so that two nodes
// that cannot hear each other never both simulate. The side with a quorum declares a silent node
// dead after its lease (Membership::JudgeDeaths: at least kLeaseS > kHearS of silence, and no
// connected peer still hears it) or a yielded one after kYieldAdoptS, and adopts its objects.
//
// A node that has just started to run, joined or gone on after a freeze is not listed in its
// peers' NodeTimings yet (Defer): until then it holds while it hears a quorum of its members
// (their NodeTimings come within kHearS), whether or not they list it, and yields as soon as it
// does not (a join that ends in a cut). A node that is not part of the world (joining) runs no
// check and yields nothing, but declares no peer dead unless it hears a quorum (MayJudge): a
// join that falls in a cut must not shrink its members to the nodes on its side, which would
// then be a quorum of what is left.
//
// A yielded node that sees a quorum again (and no such lower member) ends its yield: if a
// running connected peer declared it dead (its members leave this node out), it joins anew
// with no objects; else nobody adopted its objects (every node was yielded, or the cut healed
// before the lease) and it goes on with them. (How far the peers ran meanwhile tells nothing:
// the step gate waits only for peers heard within a lease.) A connected peer hears it, so none
// declares it dead by silence from then on. Times: the caller's steady clock. No DDS here.
#include <algorithm>
#include <cstdint>
#include <vector>

#include "ownership/membership.h"

namespace dsim::ownership {

enum class QuorumVerdict {
  kHold,      // running with a quorum
  kYield,     // lost it: yields now
  kStay,      // yielded, no quorum yet
  kGoOn,      // yielded, quorum back, nobody adopted its objects: goes on with them
  kRejoin,    // yielded, quorum back, declared dead meanwhile: joins anew with no objects
  kDisabled,  // --quorum off
};

struct QuorumView {
  std::vector<uint32_t> members;    // node-id order, this node included
  std::vector<uint32_t> connected;  // the members connected to this node, itself included
  bool quorum = false;
  bool hears_quorum = false;    // a quorum of the members this node hears (listed by them or not)
  uint32_t cut_from_lower = 0;  // a lower member cut from this node that its peers hear (0: none)
};

class QuorumGuard {
 public:
  // How long a lower member must look cut from this node, and heard by its peers, before it
  // yields for that: a peer that died or froze drops out of the others' NodeTimings within
  // their period (0.1 s) and a delivery; a cut persists.
  static constexpr double kCutPersistS = 0.3;

  // Whether `connected` (a subset of `members`, both in node-id order, not empty) is a quorum.
  static bool IsQuorum(const std::vector<uint32_t>& members,
                       const std::vector<uint32_t>& connected);
  // This node's members (Membership::LiveNodes with itself: yielded peers count until they
  // are declared dead).
  static std::vector<uint32_t> Members(const Membership& m) { return m.LiveNodes(m.me(), true); }
  // Whether this node hears a quorum of its members at `now` (Membership::Hears, itself
  // included), whether or not their NodeTimings list it.
  static bool HearsQuorum(const Membership& m, Time now);
  // What this node sees at `now`.
  static QuorumView Look(const Membership& m, Time now);

  // off: a node never yields (a world of two nodes that must survive the lower one's crash,
  // at the price of a split brain while the network is cut).
  void Enable(bool on) { enabled_ = on; }
  bool enabled() const { return enabled_; }
  // Once per liveliness check while the node runs (not starting, joining, leaving or silent
  // after a freeze). After kRejoin the node stays yielded until Reset().
  QuorumVerdict Check(Membership* m, Time now);
  // Until `until`, the node holds while it hears a quorum, listed by its peers or not (it has
  // just started to run, joined or gone on after a freeze: their NodeTimings do not list it
  // yet); it yields as soon as it hears none.
  void Defer(Time until) { defer_until_ = std::max(defer_until_, until); }
  // Whether a node that is not part of the world (joining: it runs no Check) may declare a
  // peer dead at `now`: only while it hears a quorum of its members (always when off).
  bool MayJudge(const Membership& m, Time now) const { return !enabled_ || HearsQuorum(m, now); }
  // Forgets a yield (the node joins anew).
  void Reset() { yielded_ = false; }

  bool yielded() const { return yielded_; }
  const QuorumView& last_view() const { return view_; }
  int64_t yields() const { return yields_; }

 private:
  bool enabled_ = true;
  bool yielded_ = false;
  Time defer_until_;
  Time cut_since_;  // since when a lower member looks cut (Time() when none does)
  QuorumView view_;
  int64_t yields_ = 0;
};

}  // namespace dsim::ownership
