#include "balancer/cluster_sim.h"

#include <algorithm>
#include <deque>
#include <map>
#include <random>
#include <set>
#include <stdexcept>

namespace dsim::balancer {

ClusterScenario ClusterScenario::Random(int nodes, int per_node, uint64_t seed) {
  ClusterScenario s;
  s.nodes = nodes;
  s.seed = seed;
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.5, 1.5);
  std::uniform_int_distribution<int> pick(0, nodes - 1);
  for (int n = 0; n < nodes; ++n) s.speed.push_back(u(rng));
  for (int o = 0; o < nodes * per_node; ++o) {
    s.work.push_back(1e-3 * u(rng));
    s.owner.push_back(pick(rng));
  }
  return s;
}

ClusterScenario ClusterScenario::AllOnOne(int nodes, int per_node, uint64_t seed) {
  ClusterScenario s = Random(nodes, per_node, seed);
  std::fill(s.owner.begin(), s.owner.end(), 0);
  return s;
}

ClusterResult SimulateCluster(const ClusterScenario& s, const BalancerConfig& config,
                              double tolerance) {
  config.Validate();
  const int N = s.nodes;
  if (N < 1 || s.owner.size() != s.work.size())
    throw std::invalid_argument("cluster scenario: bad sizes");
  std::vector<double> speed = s.speed;
  speed.resize(static_cast<size_t>(N), 1.0);
  std::vector<int> owner = s.owner;
  std::mt19937_64 rng(s.seed * 7919 + 17);
  std::normal_distribution<double> noise(0.0, s.noise);
  std::vector<int> cooldown(static_cast<size_t>(N), 0);
  std::vector<double> observed(static_cast<size_t>(N), 0);  // the timings of the previous round
  // ... and the speed factors 1 / speed (LoadEstimator::speed_factor) with the same noise.
  std::vector<double> observed_speed_factor(static_cast<size_t>(N), 0);
  // Per node: its measured timings since its objects last changed and its measured speed
  // factors, the last smoothing_rounds of each (ClusterScenario::smoothing_rounds).
  std::vector<std::deque<double>> measured(static_cast<size_t>(N)), measured_f(measured);
  // Per node: its objects changed in the previous round (the next measurement restarts).
  std::vector<bool> touched(static_cast<size_t>(N), false), restart(touched);
  auto push_mean = [&](std::deque<double>& window, double x) {
    window.push_back(x);
    while (window.size() > static_cast<size_t>(std::max(1, s.smoothing_rounds))) window.pop_front();
    double sum = 0;
    for (double v : window) sum += v;
    return sum / static_cast<double>(window.size());
  };
  ClusterResult r;
  std::vector<int> moved_in_round, returned_in_round;
  std::vector<std::set<int>> held(owner.size());  // per object: the nodes that held it
  for (size_t o = 0; o < owner.size(); ++o) held[o].insert(owner[o]);

  auto true_times = [&](int round) {
    std::vector<double> T(static_cast<size_t>(N), 0);
    for (size_t o = 0; o < owner.size(); ++o) T[static_cast<size_t>(owner[o])] += s.work[o];
    for (int n = 0; n < N; ++n) {
      T[static_cast<size_t>(n)] /= speed[static_cast<size_t>(n)];
      if (n == s.loaded_node && round >= s.load_from && round < s.load_until)
        T[static_cast<size_t>(n)] *= 1 + s.load;
    }
    return T;
  };

  for (int round = 0; round < s.rounds; ++round) {
    const std::vector<double> T = true_times(round);
    double avg = 0, mx = 0;
    for (double t : T) {
      avg += t / N;
      mx = std::max(mx, t);
    }
    r.spread.push_back(avg > 0 ? mx / avg - 1 : 0);
    std::vector<int> counts(static_cast<size_t>(N), 0);
    for (int o : owner) ++counts[static_cast<size_t>(o)];
    r.objects_per_node.push_back(counts);

    // Decisions from the previous round's timings (none in round 0).
    int moved = 0, returned = 0;
    if (round > 0) {
      std::vector<NodeLoad> loads;
      for (int n = 0; n < N; ++n) {
        const int k = counts[static_cast<size_t>(n)];
        // A node in its cool-down neither offers nor receives: the others still see its
        // timing from before the move.
        loads.push_back({static_cast<uint32_t>(n + 1), observed[static_cast<size_t>(n)], k,
                         cooldown[static_cast<size_t>(n)] == 0,
                         k > 0 ? observed[static_cast<size_t>(n)] / k : 0.0,
                         observed_speed_factor[static_cast<size_t>(n)]});
      }
      std::map<int, std::vector<Transfer>> offers_to;  // receiver index -> offers in sender order
      for (int n = 0; n < N; ++n) {
        if (cooldown[static_cast<size_t>(n)] > 0) continue;
        std::vector<ObjectCost> mine;
        for (size_t o = 0; o < owner.size(); ++o) {
          if (owner[o] == n)
            mine.push_back(
                {static_cast<int>(o), s.work[o] / speed[static_cast<size_t>(n)], {}, {}});
        }
        for (auto& t : Decide(static_cast<uint32_t>(n + 1), loads, mine, config)) {
          offers_to[static_cast<int>(t.to) - 1].push_back(std::move(t));
        }
      }
      std::fill(touched.begin(), touched.end(), false);
      for (auto& [to, offers] : offers_to) {
        double cap = AcceptCap(static_cast<uint32_t>(to + 1), loads, config), taken = 0;
        for (const Transfer& t : offers) {
          const int from = owner[static_cast<size_t>(t.objects.front())];
          for (int o : t.objects) {
            const double c =
                CostOn(loads[static_cast<size_t>(from)], loads[static_cast<size_t>(to)],
                       s.work[static_cast<size_t>(o)] / speed[static_cast<size_t>(from)]);
            if (taken + c > cap && (taken > 0 || c > 1.5 * cap)) continue;  // refused: over the cap
            owner[static_cast<size_t>(o)] = to;
            taken += c;
            ++moved;
            if (!held[static_cast<size_t>(o)].insert(to).second) ++returned;
            touched[static_cast<size_t>(to)] = touched[static_cast<size_t>(from)] = true;
          }
        }
      }
      for (int n = 0; n < N; ++n) {
        if (cooldown[static_cast<size_t>(n)] > 0) --cooldown[static_cast<size_t>(n)];
        if (touched[static_cast<size_t>(n)]) cooldown[static_cast<size_t>(n)] = s.cooldown_rounds;
      }
    }
    r.objects_moved += moved;
    moved_in_round.push_back(moved);
    returned_in_round.push_back(returned);
    // What the nodes will see next round: this round's timings with noise, smoothed. This
    // round's T is of the objects held at its start; those moved in it count from the next.
    for (int n = 0; n < N; ++n) {
      const size_t k = static_cast<size_t>(n);
      if (restart[k]) measured[k].clear();
      restart[k] = touched[k];
      observed[k] = push_mean(measured[k], T[k] * (1 + noise(rng)));
      if (s.speed_factor_known) {
        double f = 1 / speed[k];
        if (n == s.loaded_node && round >= s.load_from && round < s.load_until) f *= 1 + s.load;
        observed_speed_factor[k] = push_mean(measured_f[k], f * (1 + noise(rng)));
      }
    }
  }
  const std::vector<double> T = true_times(s.rounds);
  double avg = 0, mx = 0;
  for (double t : T) {
    avg += t / N;
    mx = std::max(mx, t);
  }
  r.final_spread = avg > 0 ? mx / avg - 1 : 0;
  // Balanced from the first round after which the spread stays within the tolerance (up to
  // an outside load, which unbalances on purpose).
  const int end_round = s.loaded_node >= 0 ? std::min(s.rounds, s.load_from) : s.rounds;
  r.rounds_to_balance = 0;
  for (int k = end_round - 1; k >= 0; --k) {
    if (r.spread[static_cast<size_t>(k)] > tolerance) {
      r.rounds_to_balance = k + 1 < end_round ? k + 1 : -1;
      break;
    }
  }
  if (r.rounds_to_balance >= 0) {
    for (size_t k = static_cast<size_t>(r.rounds_to_balance); k < moved_in_round.size(); ++k) {
      r.moved_after_balance += moved_in_round[k];
      r.returned_after_balance += returned_in_round[k];
    }
  }
  for (size_t o = 0; o < owner.size(); ++o) r.objects_displaced += owner[o] != s.owner[o];
  return r;
}

}  // namespace dsim::balancer
