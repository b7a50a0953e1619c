#pragma once
// OwnershipAgent: a sim_node's side of the ownership protocol, without DDS. It holds the
// protocol's state (the claims per body, the membership, migrations, the step gate, the freeze
// guard, the start-up claims, where the node is in its lifecycle) and makes the decisions that
// need nothing but that state: whether the node owns a body, whether it may step, what an
// Ownership message of another node does to the claims. The rules themselves are the classes
// of ownership/ (ClaimTable, Membership, Migration, StepGate, FreezeGuard, StartupClaims,
// AdoptionRule; docs/architecture.md "where each rule lives"); the node turns samples into
// their inputs and the agent's verdicts into integrated objects and published messages.
//
// Not thread-safe: the node's stepping thread owns it.
#include <Ownership.h>

#include <chrono>
#include <cstdint>
#include <map>
#include <memory>
#include <set>
#include <string>

#include "balancer/offload_rule.h"
#include "ownership/claim_table.h"
#include "ownership/freeze_guard.h"
#include "ownership/membership.h"
#include "ownership/migration.h"
#include "ownership/quorum_guard.h"
#include "ownership/startup_claims.h"
#include "ownership/step_gate.h"
#include "physics/world.h"
#include "sim_node/remote_states.h"

namespace dsim {

// What an Ownership message of kind HANDOVER or ADOPT does (OwnershipAgent::JudgeTransfer).
struct TransferVerdict {
  enum Kind {
    kIgnore,   // stale, known already, or a claim that loses to the one held
    kHistory,  // not from the owner, heard while starting or joining: the states tell instead
    kRefuse,   // not from the owner while running: Ownership.not_the_owner
    kToMe,     // a hand-over to this node: held until its step (HoldHandOver)
    kMoved,    // the object moved to another node (Take), at the message's step and state
  };
  Kind kind = kIgnore;
  std::string detail;  // for kRefuse
};

class OwnershipAgent {
 public:
  using Clock = std::chrono::steady_clock;

  // What the agent counts for the node's summary.
  struct Counts {
    int64_t adopted = 0;  // objects adopted from a dead node
    int64_t orphans_adopted = 0;
    int64_t handed_over = 0;    // objects handed over on leaving
    int64_t taken_over = 0;     // hand-overs installed
    int64_t skipped_steps = 0;  // steps a hand-over's state was moved on (the receiver was past it)
    int64_t released = 0;       // objects released to a newer claim
    int64_t rejoins = 0;        // of the freezes survived, times it joined anew (declared dead)
    int64_t history_skipped = 0;  // Ownership messages of the history, not acted on
    int64_t silenced_states = 0;  // owned states not published while silent after a freeze
    int64_t sync_timeouts = 0;    // lock-step waits that timed out (StepGate::kSyncTimeoutS)
    int64_t yield_go_ons = 0;     // yields ended with the objects kept (nobody adopted them)
    int64_t yield_rejoins = 0;    // yields ended by joining anew (declared dead meanwhile)
  };

  explicit OwnershipAgent(uint32_t me);
  // Load balancing (balancer/offload_rule.h, validated) and the step gate's bound (>= 1;
  // lock-step when sync).
  void Configure(const balancer::BalancerConfig& balance, int async_bound, bool sync);

  uint32_t me() const { return me_; }
  bool Owns(int i) const { return claims.Owns(i); }
  int OwnedCount() const;
  // Whether the node holds still: silent after a freeze, or yielded for want of a quorum.
  // It then simulates and publishes nothing of its objects.
  bool Held() const { return freeze.silent() || quorum.yielded(); }
  // Whether this node may compute `step` now: no peer of the world is more than the bound
  // behind it (StepGate).
  bool GateOpen(int64_t step, Clock::time_point now) const;
  // Whether an accepted hand-over to this node is due at `step` and has not come yet.
  bool AwaitingHandOver(int64_t step) const { return migration.AwaitingHandOver(step, claims); }

  // Body i's claim moves to `owner` under `epoch` (a state or an Ownership message of a newer
  // claim): true when this node held it and releases it now (the caller stops integrating it).
  bool Take(uint32_t owner, int i, uint32_t epoch);
  // This node owns body i under `epoch` from now on (a hand-over installed, an adoption).
  void Took(int i, uint32_t epoch);

  // An Ownership HANDOVER or ADOPT of body i from another participant (`participant`, the
  // writer's GUID prefix text): a hand-over comes from the object's current owner (or two or
  // more epochs ahead of the claim known: the claimant held the epoch in between) and an
  // adoption names known nodes, each written by the claimant's own participant.
  TransferVerdict JudgeTransfer(const Ownership& o, int i, const std::string& participant) const;
  // A hand-over to this node (kToMe), with its state: installed at its step (TakeDueHandOvers).
  void HoldHandOver(int i, uint64_t step, uint32_t epoch, const ObjectState& state);
  // The hand-overs due at `step`, with their states; removed.
  struct DueHandOver {
    int body = 0;
    ownership::HandOverHold hold;
    ObjectState state;
  };
  std::vector<DueHandOver> TakeDueHandOvers(int64_t step);
  // Forgets every migration and hand-over under way (joining anew after a freeze: the peers
  // that declared this node dead dropped them).
  void ForgetMigrations();

  // Whether initial claims count: this node starts with claims of its own. A claim heard
  // otherwise is history (counts.history_skipped): a claim never moves an object of a running
  // world.
  bool TakesClaims() const { return startup && !running; }
  // An initial claim (Ownership CLAIM) of body i while TakesClaims(), with its state: "" when it
  // counts (the state kept as the claimant's), else why it is refused.
  std::string OnClaim(const Ownership& o, int i, const std::string& participant,
                      const RemoteState& state);
  // The state a claimant's initial claim carried, if it was heard.
  const RemoteState* ClaimedState(int i, uint32_t claimant) const;
  // The start-up is over: the claims heard are forgotten.
  void EndStartup();

  // The protocol's state, read and driven by the node's glue (sim_node/dds/).
  ownership::ClaimTable claims;  // per body index
  ownership::Membership members;
  ownership::Migration migration;
  ownership::StepGate gate{1, false};
  ownership::FreezeGuard freeze;
  ownership::QuorumGuard quorum;
  bool rejoin_due = false;           // a yield ended with this node declared dead: it joins anew
  balancer::BalancerConfig balance;  // load balancing (thesis 2.4; balancer/offload_rule.h)
  // While a node with initial claims starts: the claims announced and heard, and for the
  // default partition the nodes whose blocks it waits for (named when they do not come).
  std::unique_ptr<ownership::StartupClaims> startup;
  std::set<uint32_t> partition_peers;
  bool running = false;                 // past start-up (joined the world's step)
  bool joining = false;                 // in JoinRunningWorld, or a joiner starting up
  Clock::time_point joined_at;          // when this node last became part of the world
  Clock::time_point orphan_watch_from;  // no orphan is judged before kOrphanS after this
  Counts counts;

 private:
  const uint32_t me_;
  std::map<int, ObjectState> hand_over_states_;  // the states of the claims' hand-over holds
  // The states the peers' initial claims carry: body index -> claimant -> state.
  std::map<int, std::map<uint32_t, RemoteState>> claimed_states_;
};

}  // namespace dsim
