#pragma once
// RemoteStates: what a sim_node holds of the objects other nodes simulate, and the admission
// of every ModalState it receives, without DDS. For each body of the node's world it keeps the
// latest accepted state of its owner; for objects the world does not have yet (added to a
// running world while this node was not there) their ObjectSpecs and latest states until both
// are known ("arrivals"); and the newest state of an owner not known yet, held until its
// NodeTiming comes ("held").
//
// Admission of a ModalState (Admit), in this order:
// - An object the world lacks: an arrival when it comes from a peer (in the name of another
//   node, from that node's participant where that node is known), else refused
//   (ModalState.unknown_object). At most kMaxArriving arrivals, so that a foreign participant
//   cannot grow them without end.
// - In this node's name: refused (ModalState.wrong_owner).
// - Ranked against the claims (ownership::ClaimTable::Rank, common/claim_order.h): a state
//   of an older claim is stale (dropped, counted: normal after an ownership change); a newer
//   epoch of an owner not known yet is held (the newest per object, for up to kHoldS); a
//   losing claimant of the epoch held is refused (ModalState.wrong_owner).
// - Validated against the body's model (wire::FromModalState; ModalState.invalid), and its
//   writer checked: a state in the name of a known owner from another participant, or one
//   that would move ownership with its owner not known, is refused
//   (ModalState.wrong_participant).
// - Accepted: a new claim (newer epoch, or a lower claimant of the epoch held) always; under
//   the claim held, only a later step (an older one is dropped silently).
// A state that moves the claim is returned as kNewClaim: the caller moves ownership (the
// claims, the world's owned flag, its migrations).
//
// Not thread-safe: the node's stepping thread owns it.
#include <ModalState.h>
#include <ObjectSpec.h>

#include <chrono>
#include <cstdint>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "ownership/claim_table.h"
#include "ownership/membership.h"
#include "physics/ballistic.h"
#include "physics/world.h"

namespace dsim {

// The latest accepted ModalState of a remote object.
struct RemoteState {
  bool valid = false;
  uint64_t step = 0;
  uint32_t epoch = 0;
  int64_t written_ns = 0;  // CLOCK_REALTIME when its owner wrote it (the sample's source time)
  ObjectState state;
};

// Where a sample came from: its source time and the writer's participant (GUID prefix text,
// as NodeTiming's writers are known by ownership::Membership).
struct StateSource {
  int64_t source_ns = 0;
  std::string participant;
};

// A received state kept for later: an arrival, or a state held for its owner.
struct KeptState {
  ModalState state;
  StateSource source;
  std::chrono::steady_clock::time_point first_seen;
};

struct Admission {
  enum Kind {
    kAccepted,  // the body's latest state now
    kNewClaim,  // the body's latest state now, and its claim moves to the state's owner
    kOlder,     // under the claim held, not later: dropped
    kStale,     // of an older claim: dropped, counted
    kHeld,      // of an owner not known yet: held (RetryHeld)
    kArriving,  // of an object the world lacks: kept until its spec and owner are known
    kRefused,   // refused: `kind` and `detail` for the node's RejectCounter
  };
  Kind kind = kRefused;
  int body = -1;
  std::string reject_kind, detail;
};

class RemoteStates {
 public:
  using Clock = std::chrono::steady_clock;
  static constexpr double kHoldS = 2.0;         // a held state waits this long for its owner
  static constexpr size_t kMaxArriving = 4096;  // arrivals and their specs, at most
  // An arrival waits this many leases for its spec and its owner's NodeTiming.
  static constexpr double kArrivalWaitLeases = 2.0;

  // The node `me`, its world, claims and membership (which outlive this).
  RemoteStates(uint32_t me, const World* world, const ownership::ClaimTable* claims,
               const ownership::Membership* members);

  // One entry per body of the world, none valid: call after every body added.
  void Resize(size_t bodies) { remote_.resize(bodies); }
  size_t size() const { return remote_.size(); }
  RemoteState& at(int i) { return remote_[static_cast<size_t>(i)]; }
  const RemoteState& at(int i) const { return remote_[static_cast<size_t>(i)]; }

  // A received ModalState. from_owner, where the caller knows it (the same for a batch's
  // states): whether src's participant is the owner's; else asked of the membership.
  Admission Admit(const ModalState& m, const StateSource& src, const bool* from_owner = nullptr);

  // States held for an owner: those whose owner is known now (to admit again) in `ready`,
  // those held past kHoldS in `expired`; both removed.
  void TakeHeld(Clock::time_point now, std::vector<KeptState>* ready,
                std::vector<KeptState>* expired);

  // An ObjectSpec of a peer, for an object the world lacks: "" and kept (the newest per
  // object, at most kMaxArriving), or why it is refused. A spec of a known object is ignored.
  std::string OnSpec(const ObjectSpec& spec);

  // The arrivals at a step boundary. An arrival whose object the world has meanwhile (added by
  // a command) goes to `admit_again`; one whose spec and owner are known and for which no
  // add command is due (`add_due`) goes to `ready` with its spec (removed from the specs);
  // one that waited past kArrivalWaitLeases leases without either goes to `expired`. All removed.
  struct Ready {
    KeptState kept;
    ObjectSpec spec;
  };
  template <typename AddDue>
  void TakeArrivals(Clock::time_point now, AddDue add_due, std::vector<KeptState>* admit_again,
                    std::vector<Ready>* ready, std::vector<KeptState>* expired);
  // An object that joined through its owner's state and spec (an add command of it later is
  // this object's, not a clash).
  void MarkArrived(uint32_t id) { arrived_.insert(id); }
  const std::set<uint32_t>& arrived() const { return arrived_; }
  size_t arriving() const { return arriving_.size(); }
  size_t held() const { return held_.size(); }

  // Every remote body with a state is set in `world` at that state moved on ballistically
  // (modes held) from its step to `step` (dt s per step).
  template <typename Owns>
  void ApplyTo(World* world, Owns owns, int64_t step, double dt);

  int64_t states_received() const { return states_received_; }
  int64_t stale_dropped() const { return stale_dropped_; }
  Clock::time_point last_state_heard() const { return last_state_heard_; }

 private:
  static Admission Refuse(const std::string& kind, const std::string& detail);
  bool WrittenByOwner(const ModalState& m, const StateSource& src, const bool* from_owner) const;

  uint32_t me_;
  const World* world_;
  const ownership::ClaimTable* claims_;
  const ownership::Membership* members_;
  std::vector<RemoteState> remote_;  // per body index
  RemoteState scratch_;              // a state being checked (its buffers reused)
  std::map<uint32_t, ObjectSpec> spec_of_;
  std::map<uint32_t, KeptState> arriving_;
  std::set<uint32_t> arrived_;
  std::map<int, KeptState> held_;  // body index -> newest state of an owner not known yet
  int64_t states_received_ = 0, stale_dropped_ = 0;
  Clock::time_point last_state_heard_;
};

template <typename AddDue>
void RemoteStates::TakeArrivals(Clock::time_point now, AddDue add_due,
                                std::vector<KeptState>* admit_again, std::vector<Ready>* ready,
                                std::vector<KeptState>* expired) {
  for (auto it = arriving_.begin(); it != arriving_.end();) {
    const uint32_t id = it->first;
    if (world_->IndexOf(static_cast<int>(id)) >= 0) {  // added meanwhile by a command
      admit_again->push_back(std::move(it->second));
      it = arriving_.erase(it);
      continue;
    }
    auto spec = spec_of_.find(id);
    if (spec == spec_of_.end() || !members_->Known(it->second.state.owner_node()) || add_due(id)) {
      if (std::chrono::duration<double>(now - it->second.first_seen).count() >
          kArrivalWaitLeases * ownership::Membership::kLeaseS) {
        expired->push_back(std::move(it->second));
        it = arriving_.erase(it);
      } else {
        ++it;
      }
      continue;
    }
    ready->push_back({std::move(it->second), std::move(spec->second)});
    spec_of_.erase(spec);
    it = arriving_.erase(it);
  }
}

template <typename Owns>
void RemoteStates::ApplyTo(World* world, Owns owns, int64_t step, double dt) {
  for (int i = 0; i < world->body_count(); ++i) {
    const RemoteState& r = remote_[static_cast<size_t>(i)];
    if (owns(i) || !r.valid) continue;
    ObjectState& s = scratch_.state;  // reused: no allocation per body
    s = r.state;
    MoveBallistically(&s, static_cast<double>(step - static_cast<int64_t>(r.step)) * dt);
    world->SetState(i, s);
  }
}

}  // namespace dsim
