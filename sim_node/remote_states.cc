#include "sim_node/remote_states.h"

#include <utility>

#include "wire/wire.h"

namespace dsim {

RemoteStates::RemoteStates(uint32_t me, const World* world, const ownership::ClaimTable* claims,
                           const ownership::Membership* members)
    : me_(me), world_(world), claims_(claims), members_(members) {}

Admission RemoteStates::Refuse(const std::string& kind, const std::string& detail) {
  Admission a;
  a.kind = Admission::kRefused;
  a.reject_kind = kind;
  a.detail = detail;
  return a;
}

bool RemoteStates::WrittenByOwner(const ModalState& m, const StateSource& src,
                                  const bool* from_owner) const {
  return from_owner ? *from_owner : members_->IsParticipantOf(m.owner_node(), src.participant);
}

Admission RemoteStates::Admit(const ModalState& m, const StateSource& src, const bool* from_owner) {
  Admission out;
  const int i = world_->IndexOf(static_cast<int>(m.object_id()));
  out.body = i;
  if (i < 0) {
    // An object of a live peer that this node does not have: one added to the running world
    // before this node joined. It joins at a step boundary once its spec is known.
    const bool owner_known = members_->Known(m.owner_node());
    const bool from_peer =
        m.owner_node() != me_ && (!owner_known || WrittenByOwner(m, src, from_owner));
    auto a = arriving_.find(m.object_id());
    if (!from_peer || (a == arriving_.end() && arriving_.size() >= kMaxArriving))
      return Refuse("ModalState.unknown_object", "object " + std::to_string(m.object_id()));
    if (a == arriving_.end()) {
      arriving_.emplace(m.object_id(), KeptState{m, src, Clock::now()});
    } else if (m.step() >= a->second.state.step()) {
      a->second.state = m;
      a->second.source = src;
    }
    out.kind = Admission::kArriving;
    return out;
  }
  if (m.owner_node() == me_)
    return Refuse("ModalState.wrong_owner", "a state in this node's name from another participant");
  const ownership::ClaimRank rank = claims_->Rank(i, m.epoch(), m.owner_node());
  if (rank == ownership::ClaimRank::kStale) {
    ++stale_dropped_;  // a state sent before an ownership change we already know: normal
    out.kind = Admission::kStale;
    return out;
  }
  if (rank == ownership::ClaimRank::kNewerEpoch && !members_->Known(m.owner_node())) {
    // A node whose NodeTiming has not come yet (discovery matches the topics at different
    // times; a joining node gets the states' history at once). The newest such state per
    // object waits for it a while (TakeHeld): a transient-local history is sent once.
    auto h = held_.find(i);
    if (h == held_.end()) {
      held_.emplace(i, KeptState{m, src, Clock::now()});
    } else if (std::make_pair(m.epoch(), m.step()) >=
               std::make_pair(h->second.state.epoch(), h->second.state.step())) {
      h->second.state = m;
      h->second.source = src;
    }
    out.kind = Admission::kHeld;
    return out;
  }
  // Two nodes claiming one object under one epoch: the lower node id keeps it, on every
  // node alike (claim_order.h). A node that loses its claim so releases the object.
  if (rank == ownership::ClaimRank::kLosingClaimant) {
    return Refuse("ModalState.wrong_owner", "object " + std::to_string(m.object_id()) +
                                                " from node " + std::to_string(m.owner_node()));
  }
  const bool new_claim =
      rank == ownership::ClaimRank::kNewerEpoch || rank == ownership::ClaimRank::kLowerClaimant;
  ++states_received_;
  RemoteState& candidate = scratch_;  // its buffers reused: no allocation per state
  // FromModalState sets the pose, the velocities, the first kWireModes amplitudes and zero
  // rates; the amplitudes the wire does not carry stay the body's.
  const Eigen::VectorXd& body_modes = world_->body(i).state.modes;
  const Eigen::Index n = body_modes.size();
  candidate.state.modes.resize(n);
  if (n > wire::kWireModes)
    candidate.state.modes.tail(n - wire::kWireModes) = body_modes.tail(n - wire::kWireModes);
  const std::string why =
      wire::FromModalState(m, world_->body(i).model->mode_count(), &candidate.state);
  if (!why.empty()) return Refuse("ModalState.invalid", why);
  // The owner's participant is known from its NodeTiming (its very first states may come
  // before that): a state from another participant in its name is refused, and a state
  // that would move ownership needs the owner to be known.
  const bool owner_known = members_->Known(m.owner_node());
  if ((owner_known && !WrittenByOwner(m, src, from_owner)) || (new_claim && !owner_known)) {
    return Refuse("ModalState.wrong_participant",
                  "object " + std::to_string(m.object_id()) + " in the name of node " +
                      std::to_string(m.owner_node()) + " from another participant");
  }
  RemoteState& r = remote_[static_cast<size_t>(i)];
  // (A lower claimant's state replaces the other claimant's of the same epoch, step or not.)
  if (!new_claim && r.valid &&
      (m.epoch() < r.epoch || (m.epoch() == r.epoch && m.step() <= r.step))) {
    out.kind = Admission::kOlder;
    return out;
  }
  // The fixed-size parts copied, the amplitudes' buffers exchanged (no allocation).
  r.valid = true;
  r.step = m.step();
  r.epoch = m.epoch();
  r.written_ns = src.source_ns;
  r.state.p_WB = candidate.state.p_WB;
  r.state.q_WB = candidate.state.q_WB;
  r.state.v_WB = candidate.state.v_WB;
  r.state.w_WB = candidate.state.w_WB;
  r.state.modes.swap(candidate.state.modes);
  r.state.mode_rates.swap(candidate.state.mode_rates);
  last_state_heard_ = Clock::now();
  out.kind = new_claim ? Admission::kNewClaim : Admission::kAccepted;
  return out;
}

void RemoteStates::TakeHeld(Clock::time_point now, std::vector<KeptState>* ready,
                            std::vector<KeptState>* expired) {
  for (auto it = held_.begin(); it != held_.end();) {
    if (members_->Known(it->second.state.owner_node())) {
      ready->push_back(std::move(it->second));
      it = held_.erase(it);
    } else if (std::chrono::duration<double>(now - it->second.first_seen).count() > kHoldS) {
      expired->push_back(std::move(it->second));
      it = held_.erase(it);
    } else {
      ++it;
    }
  }
}

std::string RemoteStates::OnSpec(const ObjectSpec& spec) {
  if (world_->IndexOf(static_cast<int>(spec.object_id())) >= 0) return "";  // known
  ObjectDescription d;
  const std::string why = wire::FromObjectSpec(spec, &d);
  if (!why.empty()) return why;
  if (spec_of_.size() >= kMaxArriving && !spec_of_.count(spec.object_id()))
    return "more than " + std::to_string(kMaxArriving) + " objects arriving";
  spec_of_[spec.object_id()] = spec;
  return "";
}

}  // namespace dsim
