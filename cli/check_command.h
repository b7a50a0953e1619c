#pragma once
// dsim check --scene F [--duration S] [--json]: watches a running world's ModalState,
// Ownership and NodeTiming topics and checks its invariants (sim_node/world_checker.h): each
// object has exactly one current owner, none goes unpublished for longer than the adoption
// time, no state is NaN or out of the scene's bounds. Prints the report at the end (on
// --duration or SIGINT/SIGTERM); exits 1 if an object was lost or duplicated or a state was
// invalid. With --history FILE it also writes every state, Ownership message and NodeTiming it
// takes to FILE, one JSON line each (cli/history_log.h), for an analysis after the run.
#include <atomic>
#include <string>

#include "dds/participant.h"

namespace dsim {

struct CheckOptions {
  std::string scene;
  double duration_s = 0;   // 0: until stopped
  double max_gap_s = 3.5;  // see WorldCheckerConfig
  double stale_grace_s = 0.5;
  double start_timeout_s = 30;  // fail if no state arrives within this
  bool json = false;
  std::string history;  // --history FILE: the observations as JSON lines; empty: none
  int domain = 0;
  std::string qos_file;
  dds::DiscoveryOptions discovery;
};

int RunCheck(const CheckOptions& options, const std::atomic<bool>& stop);

}  // namespace dsim
