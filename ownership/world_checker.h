#pragma once
// The invariants of a shared world as seen by an outside observer of its topics
// (`dsim check`, the soak test): every object has exactly one current owner, no object goes
// unpublished for longer than the adoption time, and no published state is NaN or outside the
// world's bounds. Pure logic, fed with what the observer received; no DDS here.
//
// Definitions (times in seconds of one clock, the observer's host):
//  - An object's current claim is the highest (epoch, owner) seen for it, on ModalState or
//    Ownership, in the order of claim_order.h: the highest epoch, and under one epoch claimed
//    by two nodes (a crash the survivors did not see alike), the lower node id. Readers order
//    states by (epoch, step).
//  - Duplicated: a node keeps publishing under a superseded claim, an older epoch or the
//    losing claim of the current one: a state whose source time is more than `stale_grace_s`
//    after the observer learned of the claim that superseded it (a state written before, and
//    delivered late by the network, is not a duplicate; nor is the losing claimant's state
//    written before it could hear the lower one).
//  - Claim conflicts: how often a second node claimed the current epoch (each one resolved
//    in the grace, or else also a duplicate).
//  - Lost: an object with no state received for more than `max_gap_s` while the world runs,
//    or none at all within `max_gap_s` of the start.
//  - Adoption time: for an adoption (Ownership ADOPT), the time from the last state received
//    from the previous owner to the first state under the adoption's epoch.
#include <Eigen/Core>
#include <cstdint>
#include <map>
#include <set>
#include <string>
#include <vector>

namespace dsim {

struct WorldCheckerConfig {
  double max_gap_s = 3.5;      // 2 leases (crash adoption) + 1 s (fixed objects' period) + 0.5 s
  double stale_grace_s = 0.5;  // in-flight allowance for states written under an old epoch
  Eigen::Vector3d bounds_min{-10, -10, -1};
  Eigen::Vector3d bounds_max{10, 10, 10};
};

struct ObservedState {
  uint32_t object_id = 0;
  uint32_t owner = 0;
  uint32_t epoch = 0;
  uint64_t step = 0;
  double source_t = 0;   // when the writer wrote it
  double receive_t = 0;  // when the observer got it
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  bool finite = true;  // every field of the sample is finite
};

struct WorldCheckReport {
  int64_t states_checked = 0;
  int64_t states_invalid = 0;          // NaN or out of bounds
  int64_t stale_states = 0;            // under a superseded epoch, within the grace (in flight)
  std::set<uint32_t> lost;             // object ids
  std::set<uint32_t> duplicated;       // object ids
  std::set<uint32_t> invalid_objects;  // object ids with an invalid state
  std::vector<double> adoption_s;      // one per adoption observed
  std::vector<std::string> findings;   // one line per lost, duplicated or invalid event (bounded)
  int64_t claim_conflicts = 0;         // two nodes claimed one object under one epoch
  std::vector<std::string> conflicts;  // one line per claim conflict (bounded)
};

class WorldChecker {
 public:
  // `objects`: the ids the world must hold; t0: when observation starts.
  WorldChecker(const WorldCheckerConfig& config, const std::vector<uint32_t>& objects, double t0);

  void OnState(const ObservedState& s);
  // kind: the Ownership kind (4 hand-over, 5 adoption; others are ignored).
  void OnOwnership(uint32_t object_id, uint32_t kind, uint32_t from, uint32_t to, uint32_t epoch,
                   double receive_t);
  // Checks the gaps up to time t (call periodically and once at the end).
  void Tick(double t);

  const WorldCheckReport& report() const { return report_; }

 private:
  struct Track {
    uint32_t epoch = 0;
    uint32_t owner = 0;
    double epoch_known_t = 0;       // when this observer learned of `epoch`
    double last_receive_t = -1;     // the latest state under the current epoch
    double prev_owner_last_t = -1;  // the latest state before `epoch` began
    double first_state_t = -1;      // the first state under `epoch`
    bool adoption = false;          // `epoch` was established by an adoption
    bool adoption_recorded = false;
    bool expected = false;  // in the world from the start: its gaps are checked
    bool in_gap = false;
  };
  void Finding(const std::string& line);
  static void NewEpoch(Track& tr, uint32_t epoch, uint32_t owner, double t);
  // A lower node claims the current epoch of the object: it holds it from t on.
  void LowerClaimant(Track& tr, uint32_t object_id, uint32_t owner, double t);
  // Makes (epoch, owner) the current claim if it supersedes the one known (a new epoch, or a
  // lower claimant of the current one); false if it does not.
  bool Advance(Track& tr, uint32_t object_id, uint32_t epoch, uint32_t owner, double t);
  void MaybeRecordAdoption(Track& tr);

  WorldCheckerConfig config_;
  double t0_;
  std::map<uint32_t, Track> tracks_;
  WorldCheckReport report_;
};

}  // namespace dsim
