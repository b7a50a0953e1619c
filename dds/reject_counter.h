#pragma once
// What a process refuses from the network, counted by kind: the first rejection of each kind
// is logged (a warning naming the kind and what was wrong), every further one only counted,
// so that a flood of bad samples costs a map lookup each and no log line. The counts, by kind,
// go into the process's metrics ("rejected": {"ModalState.invalid": 3, ...}).
//
// Not synchronised: one thread rejects; the counts are read by that thread, or once it has
// stopped (after the participant whose listener rejects is gone).
#include <cstdint>
#include <map>
#include <string>

namespace dsim::dds {

class RejectCounter {
 public:
  // `who` starts the log line: the process and, where several may run, its instance
  // ("sim_node 3", "predictor_node 2", "render_node").
  explicit RejectCounter(std::string who) : who_(std::move(who)) {}

  // Counts one rejection of `kind` (the metrics key); the first of each kind logs
  // "<who>: rejected <kind> (<detail>); further ones are counted" (without the parenthesis when
  // detail is empty).
  void Reject(const std::string& kind, const std::string& detail = "");

  const std::map<std::string, int64_t>& counts() const { return counts_; }
  int64_t count(const std::string& kind) const;
  int64_t total() const;

 private:
  std::string who_;
  std::map<std::string, int64_t> counts_;
};

}  // namespace dsim::dds
