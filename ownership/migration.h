#pragma once
// Migration: the offers, acceptances and hand-overs by which load balancing moves objects
// between live nodes (thesis 2.4; balancer/offload_rule.h decides what to offer).
//
// The sender offers objects (OFFER, with the hand-over step H = its step + B + 2 and their
// measured cost); the receiver accepts within its cap (balancer::AcceptCap: what it takes in
// one cool-down window, in its own time) or refuses; an accepting receiver does not start step
// H + 1 before the hand-over has come (AwaitingHandOver); the sender hands over after
// completing step max(H, its step), and the receiver integrates the object from the next step:
// never two owners for a step, no step skipped. An offer unanswered for kOfferTimeoutS is
// forgotten; an accepted hand-over that has not come kHandOverWaitS after its step stops
// holding the receiver, as does one whose sender died (crash adoption then takes the object).
// Both sides start a cool-down of BalancerConfig::cooldown_steps after a migration.
//
// Objects are world indices; offers are checked like claims (from the object's owner, its
// participant, for the epoch known) by the caller's flags. No DDS here.
#include <cstdint>
#include <functional>
#include <map>
#include <vector>

#include "balancer/offload_rule.h"
#include "ownership/claim_table.h"
#include "ownership/membership.h"

namespace dsim::ownership {

// An OFFER message as received.
struct OfferIn {
  uint32_t from = 0;
  uint32_t to = 0;
  uint32_t epoch = 0;
  uint64_t step = 0;  // hand-over after this step of the sender
  double cost_s = 0;
};

enum class OfferVerdict {
  kIgnore,   // not for this node, or an old offer from a joining node's history
  kDecline,  // refused without error (an epoch this node does not know, or no room): answer REFUSE
  kReject,   // not from the object's owner, or malformed: count it, answer nothing
  kAccept,   // answer ACCEPT; the hand-over is expected
};

struct MigrationCounts {
  int64_t migrations_in = 0, migrations_out = 0, offers_sent = 0, offers_refused = 0,
          offers_declined = 0;
};

class Migration {
 public:
  // The longest a node waits at the hand-over step for an accepted hand-over: the sender
  // hands over at that step, and one that is gone is declared so within two leases.
  static constexpr double kHandOverWaitS = 2.0;
  static constexpr double kOfferTimeoutS = 2.0;

  struct OfferOut {
    uint32_t to = 0;
    uint64_t step = 0;  // hand-over after this step (or later, if this node is behind)
    Time sent;
    bool accepted = false;
  };
  struct ExpectedIn {
    uint32_t from = 0;
    uint64_t step = 0;
    Time since;
    Time due_since;  // when this node reached the hand-over step (unset before)
  };
  // A hand-over the sender performs now (Tick).
  struct HandOverDue {
    int object = -1;
    uint32_t to = 0;
  };
  // An accepted hand-over that did not come in time (Tick), for the log.
  struct Overdue {
    int object = -1;
    uint32_t from = 0;
    uint64_t step = 0;
  };

  Migration(uint32_t me, const balancer::BalancerConfig& config) : me_(me), config_(config) {}

  // The hand-over step H of an offer made at `step` (completed) under the bound B in force
  // (StepGate::bound()): H = step + B + 2. A receiver is at most B steps ahead of the sender
  // when the offer is made, so it has not passed H when the offer arrives, with one step for
  // the offer on the wire and one for the answer.
  static uint64_t HandOverStep(int64_t step, int64_t bound) {
    return static_cast<uint64_t>(step + bound + 2);
  }

  bool InCooldown(int64_t step) const { return step < cooldown_until_; }
  // Whether the rule may offer at `step`: outside the cool-down and with no migration under way
  // (none offered, none expected, no hand-over waiting for its step).
  bool MayOffer(int64_t step, bool hand_over_waiting) const {
    return !InCooldown(step) && offers_out_.empty() && expected_in_.empty() && !hand_over_waiting;
  }
  // This node offered object i to `to` for after step `step`.
  void Offered(int i, uint32_t to, uint64_t step, Time now);

  // An offer to this node for object i. `known`: the claim known on i; `from_sender`: it came
  // from the participant of o.from; `open`: this node takes offers now (running, not joining);
  // `willing`: balancing is on and this node neither stops nor is silent; `loads`: the node
  // loads (this node first) for the receiver's cap, asked only when needed.
  OfferVerdict OnOffer(int i, const OfferIn& o, const Claim& known, bool from_sender, bool open,
                       bool willing, int64_t step, Time now,
                       const std::function<std::vector<balancer::NodeLoad>()>& loads);
  // The receiver's answer to this node's offer of object i (`from_receiver`: from the
  // participant of `to`).
  void OnAnswer(int i, bool accepted, uint32_t from, uint32_t to, bool from_receiver);

  // Between steps, at `step`: forgets offers of objects no longer owned, to receivers no longer
  // live, or unanswered for too long; returns the accepted hand-overs due now (counted and
  // forgotten: the caller hands them over); forgets expected hand-overs whose sender is gone,
  // whose object moved elsewhere, or that are overdue (those from a live sender are returned
  // in `overdue`).
  std::vector<HandOverDue> Tick(int64_t step, Time now, const ClaimTable& claims,
                                const Membership& members, std::vector<Overdue>* overdue);
  // Whether an accepted hand-over due at `step` has not come yet (it holds this node at its
  // step, so the object is never without an integrating node).
  bool AwaitingHandOver(int64_t step, const ClaimTable& claims) const;
  // A hand-over to this node was installed at `step`; a migration if it was expected.
  void Installed(int i, int64_t step);
  // Object i is this node's now (installed or adopted): no longer expected.
  void Taken(int i) { expected_in_.erase(i); }
  // Object i left this node: its offer, if any, is void.
  void Released(int i) { offers_out_.erase(i); }
  // After a freeze: offers are void (the receivers may have declared this node dead).
  void DropOffers() { offers_out_.clear(); }
  // Joining anew: every migration under way is void.
  void Clear();

  const std::map<int, OfferOut>& offers_out() const { return offers_out_; }
  const std::map<int, ExpectedIn>& expected_in() const { return expected_in_; }
  double accepted_cost_s() const { return accepted_cost_s_; }
  const MigrationCounts& counts() const { return counts_; }
  const balancer::BalancerConfig& config() const { return config_; }

 private:
  uint32_t me_;
  balancer::BalancerConfig config_;
  std::map<int, OfferOut> offers_out_;     // object index -> this node's offer
  std::map<int, ExpectedIn> expected_in_;  // object index -> accepted; its hand-over is due
  int64_t cooldown_until_ = 0;             // no offers or accepts before this step
  double accepted_cost_s_ = 0;             // accepted since the cool-down ended (receiver cap)
  MigrationCounts counts_;
};

}  // namespace dsim::ownership
