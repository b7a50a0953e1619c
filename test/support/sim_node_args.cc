#include "test/support/sim_node_args.h"

#include <gtest/gtest.h>

namespace dsim::test {

std::vector<std::string> SimNodeArgs::Argv() const {
  std::vector<std::string> a = {
      Bin("sim_node"), "--node-id", std::to_string(id), "--nodes", std::to_string(nodes),
      "--scene",       scene,       "--domain",         domain};
  if (!metrics.empty()) {
    a.push_back("--metrics");
    a.push_back(metrics);
  }
  if (steps >= 0) {
    a.push_back("--steps");
    a.push_back(std::to_string(steps));
  }
  a.insert(a.end(), extra.begin(), extra.end());
  return a;
}

nlohmann::json MetricsSummary(const std::string& metrics_path) {
  for (const auto& line : ReadLines(metrics_path)) {
    const nlohmann::json j = nlohmann::json::parse(line, nullptr, false);
    if (j.is_object() && j.value("summary", false)) return j;
  }
  return {};
}

void WaitAll(std::vector<std::unique_ptr<Child>>& children, double timeout_s) {
  for (auto& c : children) {
    const ProcessResult r = c->Wait(timeout_s);
    EXPECT_EQ(r.exit_code, 0) << r.err;
  }
}

}  // namespace dsim::test
