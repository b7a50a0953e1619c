// balance_sim [--nodes 3,4,5,...,64] [--per-node 10] [--seeds 20] [--rounds 400]
// Both offload rules on the simulated cluster (balancer/cluster_sim.h) for every N and both
// scenarios of the many-node study: (a) objects assigned at random, (b) all on one node.
// Prints one JSON object: per rule, scenario and N, the median over seeds of the rounds until
// the slowest node stays within 10 % of the average, the objects moved, the objects moved
// after balance and how many of those went back to a node that held them before (the
// oscillation), and the objects displaced (final owner not the first: the fewest moves that
// reach the run's final assignment); the worst seed and its rounds; and under "targets", per
// rule and scenario, whether every seed at every N balanced within the target rounds (10 at
// random, as the thesis's 5-10 iterations; 20 from all on one node, where one node must first
// shed nearly all its objects) and the N that did not. Exits non-zero only when it cannot run.
#include <CLI/CLI.hpp>
#include <algorithm>
#include <cstdio>
#include <iostream>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>

#include "balancer/cluster_sim.h"

int main(int argc, char** argv) {
  CLI::App app{"balance_sim: the offload rules on a simulated cluster of N nodes"};
  std::vector<int> sizes;  // every N from 3 to 64
  for (int n = 3; n <= 64; ++n) sizes.push_back(n);
  int per_node = 10, seeds = 20, rounds = 400;
  app.add_option("--nodes", sizes, "cluster sizes")->delimiter(',')->check(CLI::Range(2, 4096));
  app.add_option("--per-node", per_node, "objects per node")->check(CLI::PositiveNumber);
  app.add_option("--seeds", seeds, "scenarios per size (medians are reported)")
      ->check(CLI::PositiveNumber);
  app.add_option("--rounds", rounds, "rounds per run")->check(CLI::PositiveNumber);
  namespace b = dsim::balancer;
  b::BalancerConfig base;  // the rule's parameters as sim_node has them, unless given
  app.add_option("--dead-band", base.dead_band, "BalancerConfig::dead_band");
  app.add_option("--spread-gain", base.spread_gain, "BalancerConfig::spread_gain");
  app.add_option("--accept-slack", base.accept_slack, "BalancerConfig::accept_slack");
  app.add_option("--cost-error", base.cost_error, "BalancerConfig::cost_error");
  app.add_option("--cost-error-speed-known", base.cost_error_speed_known,
                 "BalancerConfig::cost_error_speed_known");
  std::vector<std::string> rules = {"thesis", "spread"};
  app.add_option("--rules", rules, "rules to run")->delimiter(',');
  CLI11_PARSE(app, argc, argv);
  try {
    base.Validate();
    for (const auto& name : rules) b::ParseRule(name);
  } catch (const std::invalid_argument& e) {
    std::cerr << "balance_sim: " << e.what() << "\n";
    return 2;
  }
  nlohmann::json out = nlohmann::json::object();
  // Never (-1) sorts after every number of rounds.
  auto key = [](int x) { return x < 0 ? 1 << 30 : x; };
  auto median = [&](std::vector<int> v) {
    std::sort(v.begin(), v.end(), [&](int x, int y) { return key(x) < key(y); });
    return v[v.size() / 2];
  };
  for (const auto& name : rules) {
    const b::Rule rule = b::ParseRule(name);
    b::BalancerConfig config = base;
    config.rule = rule;
    for (const char* scenario : {"random", "all_on_one"}) {
      const int target = std::string(scenario) == "random" ? 10 : 20;
      nlohmann::json missed = nlohmann::json::array();
      for (int n : sizes) {
        std::vector<int> to_balance, moved, after, returned, displaced;
        for (int seed = 1; seed <= seeds; ++seed) {
          b::ClusterScenario s = std::string(scenario) == "random"
                                     ? b::ClusterScenario::Random(n, per_node, seed)
                                     : b::ClusterScenario::AllOnOne(n, per_node, seed);
          s.rounds = rounds;
          const b::ClusterResult r = b::SimulateCluster(s, config);
          to_balance.push_back(r.rounds_to_balance);
          moved.push_back(r.objects_moved);
          after.push_back(r.moved_after_balance);
          returned.push_back(r.returned_after_balance);
          displaced.push_back(r.objects_displaced);
        }
        const size_t worst =
            static_cast<size_t>(std::max_element(to_balance.begin(), to_balance.end(),
                                                 [&](int x, int y) { return key(x) < key(y); }) -
                                to_balance.begin());
        if (key(to_balance[worst]) > target) missed.push_back(n);
        out[b::RuleName(rule)][scenario][std::to_string(n)] = {
            {"rounds_to_balance", median(to_balance)},
            {"objects_moved", median(moved)},
            {"moved_after_balance", median(after)},
            {"returned_after_balance", median(returned)},
            {"objects_displaced", median(displaced)},
            {"worst_seed", worst + 1},
            {"worst_rounds_to_balance", to_balance[worst]},
            {"max_moved_after_balance", *std::max_element(after.begin(), after.end())},
            {"max_returned_after_balance", *std::max_element(returned.begin(), returned.end())},
            {"rounds_to_balance_all", to_balance}};
      }
      out["targets"][b::RuleName(rule)][scenario] = {
          {"max_rounds", target}, {"every_seed_met", missed.empty()}, {"missed_at_n", missed}};
    }
  }
  out["seeds"] = seeds;
  out["note"] = "rounds_to_balance -1: not within 10 % by the end of the run";
  std::cout << out.dump() << std::endl;
  return 0;
}
