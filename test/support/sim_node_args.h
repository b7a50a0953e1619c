// What the multi-process tests repeat about sim_node: its command line, its metrics summary
// line, and waiting for a group of them to end.
#pragma once

#include <cstdint>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "test/support/process_util.h"

namespace dsim::test {

// A sim_node command line: <bin>/sim_node --node-id ID --nodes N --scene S --domain D, then
// --metrics M when given, --steps K when K >= 0, then `extra` as it is.
struct SimNodeArgs {
  int id = 1;
  int nodes = 1;
  std::string scene;
  std::string domain;
  std::string metrics;  // empty: no --metrics
  int64_t steps = -1;   // < 0: no --steps
  std::vector<std::string> extra;

  std::vector<std::string> Argv() const;
};

// The `"summary": true` line of a node's metrics file, or null if it has none (yet).
nlohmann::json MetricsSummary(const std::string& metrics_path);

// Waits up to timeout_s for each child and expects exit code 0 of it.
void WaitAll(std::vector<std::unique_ptr<Child>>& children, double timeout_s = 60);

}  // namespace dsim::test
