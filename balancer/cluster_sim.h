#pragma once
// An in-process simulated cluster on the same rule code as sim_node (Decide, AcceptCap):
// N nodes of unequal speed, objects of unequal work, timing noise, an outside load that comes
// and goes, and the one-round delay with which a node sees the others' timings. Used to
// compare rules at many more nodes than this machine can run as processes (bench/balance_sim)
// and by the rule's tests.
//
// A round: every node measures its iteration time T_n = (sum of its objects' work) / speed_n
// x (1 + load_n) x (1 + noise) and publishes it smoothed over the rounds since its objects
// last changed (smoothing_rounds); every node decides from the timings published in the
// previous round (they travel on NodeTiming), except while in its cool-down; every receiver accepts
// offers in sender order while the accepted cost stays within its AcceptCap (at least one object
// when it is below the average); accepted objects move before the next round.
#include <cstdint>
#include <vector>

#include "balancer/offload_rule.h"

namespace dsim::balancer {

struct ClusterScenario {
  int nodes = 3;
  std::vector<double> speed;  // per node (default 1)
  std::vector<double> work;   // per object: seconds per step at speed 1
  std::vector<int> owner;     // per object: node index 0..nodes-1
  double noise = 0.02;        // relative timing noise (standard deviation)
  // The nodes are like processors given unequal shares (CPU quotas): each measures its speed
  // factor 1 / speed (x (1 + load) under the outside load, with the same noise), which every
  // node sees beside its T (NodeLoad::speed_factor). false: unlike processors whose speeds are
  // known only through their timings (CostOn falls back on the mean object costs).
  bool speed_factor_known = true;
  int loaded_node = -1;               // an outside load on this node ...
  double load = 0;                    // ... slowing it by this factor (T x (1 + load)) ...
  int load_from = 0, load_until = 0;  // ... in rounds [from, until)
  int rounds = 400;
  int cooldown_rounds = 1;  // rounds a node waits after sending or receiving
  // What a node publishes: the mean of its last smoothing_rounds measured timings since its
  // objects last changed (sim_node's LoadEstimator restarts its work window at a migration), and
  // the mean of its last smoothing_rounds measured speed factors (not restarted: the machine
  // did not change). 4 rounds: 2 % noise per round becomes 1 %.
  int smoothing_rounds = 4;
  uint64_t seed = 1;

  // (a) of the many-node study: `per_node` objects per node on average assigned at random,
  // speeds uniform in [0.5, 1.5], object work uniform in [0.5, 1.5] ms, 2 % noise.
  static ClusterScenario Random(int nodes, int per_node, uint64_t seed);
  // (b): the same objects and speeds, all objects on node 0.
  static ClusterScenario AllOnOne(int nodes, int per_node, uint64_t seed);
};

struct ClusterResult {
  int rounds_to_balance = -1;   // first round from which the slowest node stays within `tolerance`
                                // of the average; -1: never
  int objects_moved = 0;        // over the whole run
  int moved_after_balance = 0;  // objects moved after rounds_to_balance
  // Of those, the moves of an object back to a node that held it before in the run: the
  // oscillation (the other moves after balance go on to new nodes, refining the balance).
  int returned_after_balance = 0;
  // Objects whose final owner is not their first: the fewest moves any rule needs to reach
  // this run's final assignment.
  int objects_displaced = 0;
  double final_spread = 0;                         // max T / avg T - 1 at the end (noise-free)
  std::vector<double> spread;                      // per round (noise-free)
  std::vector<std::vector<int>> objects_per_node;  // per round
};

ClusterResult SimulateCluster(const ClusterScenario& s, const BalancerConfig& config,
                              double tolerance = 0.10);

}  // namespace dsim::balancer
