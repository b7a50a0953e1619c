#pragma once
// dsim status [--duration S] [--watch] [--json]: the live nodes of a running world with their
// step, iteration time, object count and lag behind the slowest node (cli/world_status.h),
// from their NodeTiming. Without --watch it listens for --duration seconds (default 1.5) and
// prints once; with --watch it prints every --interval seconds until stopped (or for
// --duration seconds when given). Exits 1 when no node was heard.
#include <atomic>
#include <string>

#include "dds/participant.h"

namespace dsim {

struct StatusOptions {
  double duration_s = -1;  // < 0: 1.5 s once, or until stopped with --watch
  double interval_s = 1.0;
  bool watch = false;
  bool json = false;
  int domain = 0;
  std::string qos_file;
  dds::DiscoveryOptions discovery;
};

int RunStatus(const StatusOptions& options, const std::atomic<bool>& stop);

}  // namespace dsim
