#include "ownership/world_checker.h"

#include <cmath>
#include <cstdio>

#include "common/claim_order.h"

namespace dsim {

namespace {
constexpr size_t kMaxFindings = 200;
constexpr uint32_t kHandOver = 4;  // idl/Ownership.idl
constexpr uint32_t kAdopt = 5;
}  // namespace

WorldChecker::WorldChecker(const WorldCheckerConfig& config, const std::vector<uint32_t>& objects,
                           double t0)
    : config_(config), t0_(t0) {
  for (uint32_t id : objects) tracks_[id].expected = true;
}

void WorldChecker::Finding(const std::string& line) {
  if (report_.findings.size() < kMaxFindings) report_.findings.push_back(line);
}

void WorldChecker::NewEpoch(Track& tr, uint32_t epoch, uint32_t owner, double t) {
  if (tr.last_receive_t >= 0) tr.prev_owner_last_t = tr.last_receive_t;
  tr.epoch = epoch;
  tr.owner = owner;
  tr.epoch_known_t = t;
  tr.first_state_t = -1;
  tr.adoption = false;
  tr.adoption_recorded = false;
}

void WorldChecker::LowerClaimant(Track& tr, uint32_t object_id, uint32_t owner, double t) {
  ++report_.claim_conflicts;
  char line[160];
  std::snprintf(line, sizeof line,
                "object %u: epoch %u claimed by nodes %u and %u; node %u holds it", object_id,
                tr.epoch, tr.owner, owner, owner);
  if (report_.conflicts.size() < kMaxFindings) report_.conflicts.push_back(line);
  // From now on the other claimant's states are superseded: in flight within the grace. The
  // adoption, if the epoch is one, is still timed from the previous owner's last state.
  tr.owner = owner;
  tr.epoch_known_t = t;
}

bool WorldChecker::Advance(Track& tr, uint32_t object_id, uint32_t epoch, uint32_t owner,
                           double t) {
  if (!ClaimSupersedes(epoch, owner, tr.epoch, tr.owner)) return false;
  if (epoch == tr.epoch) {
    LowerClaimant(tr, object_id, owner, t);
  } else {
    NewEpoch(tr, epoch, owner, t);
  }
  return true;
}

void WorldChecker::MaybeRecordAdoption(Track& tr) {
  if (!tr.adoption || tr.adoption_recorded || tr.first_state_t < 0 || tr.prev_owner_last_t < 0)
    return;
  report_.adoption_s.push_back(tr.first_state_t - tr.prev_owner_last_t);
  tr.adoption_recorded = true;
}

void WorldChecker::OnOwnership(uint32_t object_id, uint32_t kind, uint32_t /*from*/, uint32_t to,
                               uint32_t epoch, double receive_t) {
  if (kind != kHandOver && kind != kAdopt) return;  // offers, accepts and refusals move nothing
  Track& tr = tracks_[object_id];
  if (!Advance(tr, object_id, epoch, to, receive_t) && (epoch != tr.epoch || to != tr.owner)) {
    return;  // superseded: an older epoch, or a higher node's claim under the current one
  }
  if (kind == kAdopt) tr.adoption = true;
  MaybeRecordAdoption(tr);
}

void WorldChecker::OnState(const ObservedState& s) {
  ++report_.states_checked;
  const bool in_bounds = s.position.allFinite() &&
                         (s.position.array() >= config_.bounds_min.array()).all() &&
                         (s.position.array() <= config_.bounds_max.array()).all();
  if (!s.finite || !in_bounds) {
    ++report_.states_invalid;
    if (report_.invalid_objects.insert(s.object_id).second) {
      char line[200];
      std::snprintf(line, sizeof line, "object %u: %s state at step %llu from node %u", s.object_id,
                    s.finite ? "out-of-bounds" : "non-finite",
                    static_cast<unsigned long long>(s.step), s.owner);
      Finding(line);
    }
  }
  Track& tr = tracks_[s.object_id];
  Advance(tr, s.object_id, s.epoch, s.owner, s.receive_t);
  if (s.epoch != tr.epoch || s.owner != tr.owner) {
    // Superseded: an older epoch, or the claimant of the current one that lost to a lower node.
    if (s.source_t > tr.epoch_known_t + config_.stale_grace_s) {
      // Written well after the world moved the object on: its old owner still simulates it.
      if (report_.duplicated.insert(s.object_id).second) {
        char line[240];
        std::snprintf(line, sizeof line,
                      "object %u: node %u still publishes epoch %u (step %llu) %.3f s after epoch "
                      "%u of node %u "
                      "superseded it",
                      s.object_id, s.owner, s.epoch, static_cast<unsigned long long>(s.step),
                      s.source_t - tr.epoch_known_t, tr.epoch, tr.owner);
        Finding(line);
      }
    } else {
      ++report_.stale_states;
    }
    return;
  }
  if (tr.first_state_t < 0) tr.first_state_t = s.receive_t;
  tr.last_receive_t = s.receive_t;
  tr.in_gap = false;
  MaybeRecordAdoption(tr);
}

void WorldChecker::Tick(double t) {
  for (auto& [id, tr] : tracks_) {
    if (!tr.expected) continue;
    const double last = tr.last_receive_t >= 0 ? tr.last_receive_t : t0_;
    if (t - last > config_.max_gap_s && !tr.in_gap) {
      tr.in_gap = true;
      report_.lost.insert(id);
      char line[160];
      std::snprintf(line, sizeof line, "object %u: no state for %.2f s (owner %u, epoch %u)", id,
                    t - last, tr.owner, tr.epoch);
      Finding(line);
    }
  }
}

}  // namespace dsim
