// Physics benchmark (not a test): prints one JSON object on stdout.
//  - bench_25 (the thesis's 25-object experiment) for --steps steps, --repeats times: steps per
//    second (wall clock, and per second of the thread's CPU time, which other processes on the
//    core do not inflate) and the split dynamics / collision / constraints (medians over repeats).
//  - The partition ceiling: the physics speedup that sim_node's default split of bench_400
//    over 2, 3, 4 nodes allows (per-node physics time with remote states given, no DDS), for
//    the scene's own partition or, with --partition-kinds order space, each of them.
//  - Cost growth at constant density: 25, 100, 400 and 1000 objects (generated piles of the
//    bench's object, same spacing), time per object per step and steps per second.
// Pin it to one core for the figures docs/benchmarks.md quotes: taskset -c 0 physics_bench.
// Exits non-zero only when it cannot run (e.g. the scene is missing).

#include <CLI/CLI.hpp>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "common/cpu_clock.h"
#include "common/json_util.h"
#include "physics/partition.h"
#include "physics/scene.h"
#include "physics/world.h"

namespace {

using Clock = std::chrono::steady_clock;

double Median(std::vector<double> v) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  const size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

struct RunFigures {
  double steps_per_s = 0, cpu_steps_per_s = 0, dynamics_ms = 0, collision_ms = 0,
         constraints_ms = 0, contacts = 0, wall_s = 0;
};

RunFigures RunScene(const dsim::SceneConfig& scene, int steps) {
  dsim::World world(scene);
  std::vector<double> dyn, col, con;
  double contacts = 0;
  const auto t0 = Clock::now();
  const double cpu0 = dsim::ThreadCpuS();
  for (int i = 0; i < steps; ++i) {
    world.Step();
    const auto& s = world.last_stats();
    dyn.push_back(s.dynamics_s);
    col.push_back(s.collision_s);
    con.push_back(s.constraints_s);
    contacts += s.contact_pairs;
  }
  RunFigures f;
  f.wall_s = std::chrono::duration<double>(Clock::now() - t0).count();
  f.steps_per_s = steps / f.wall_s;
  f.cpu_steps_per_s = steps / (dsim::ThreadCpuS() - cpu0);
  double sd = 0, sc = 0, sk = 0;
  for (int i = 0; i < steps; ++i) {
    sd += dyn[i];
    sc += col[i];
    sk += con[i];
  }
  f.dynamics_ms = 1e3 * sd / steps;
  f.collision_ms = 1e3 * sc / steps;
  f.constraints_ms = 1e3 * sk / steps;
  f.contacts = contacts / steps;
  return f;
}

// n bench-like objects (radius 0.1, 12 modes, 182 vertices) in a pile two layers high on the
// floor: a square grid at 0.198 m (neighbours touch) and a second layer in the hollows, so that
// the number of neighbours per object, and hence the work per object, does not depend on n.
dsim::SceneConfig Pile(int n, const dsim::ObjectConfig& prototype) {
  dsim::SceneConfig s;
  s.source = "pile_" + std::to_string(n);
  s.has_floor = true;
  s.has_bounds = true;
  s.bounds_min = {-100, -100, -1};
  s.bounds_max = {100, 100, 10};
  const int base = (2 * n + 2) / 3;  // two thirds in the base layer
  const int side = static_cast<int>(std::ceil(std::sqrt(static_cast<double>(base))));
  const double spacing = 0.198, r = 0.1;
  int id = 1;
  for (int k = 0; k < base && id <= n; ++k, ++id) {
    dsim::ObjectConfig o = prototype;
    o.description.id = id;
    o.position = {spacing * (k % side), spacing * (k / side), r};
    s.objects.push_back(o);
  }
  for (int k = 0; id <= n; ++k, ++id) {
    dsim::ObjectConfig o = prototype;
    o.description.id = id;
    const int cols = std::max(side - 1, 1);
    o.position = {spacing * (k % cols + 0.5), spacing * (k / cols + 0.5), r + 0.16};
    o.velocity = {0, 0, -0.3};
    s.objects.push_back(o);
  }
  return s;
}

// The physics ceiling of splitting a scene over `nodes` nodes as sim_node's default partition
// does (InitialOwners, by the scene's `partition`): each node's world owns its share and, every
// step, takes the other objects' states from a reference run, as from the wire (no DDS here).
// Returns {reference ms/step, per-node ms/step, ceiling = reference / slowest node, the sum of
// the nodes' time over the reference's, the candidate pairs per step of the reference and of
// the nodes together and those with a remote body, with their time}.
nlohmann::json PartitionCeiling(const dsim::SceneConfig& scene, int nodes, int steps) {
  dsim::World reference(scene);
  std::vector<std::unique_ptr<dsim::World>> worlds;
  const int n = static_cast<int>(scene.objects.size());
  const std::vector<uint32_t> owner = dsim::InitialOwners(scene, nodes);
  for (int k = 1; k <= nodes; ++k) {
    worlds.push_back(std::make_unique<dsim::World>(scene));
    for (int i = 0; i < n; ++i)
      worlds.back()->SetOwned(i, owner[static_cast<size_t>(i)] == static_cast<uint32_t>(k));
  }
  double ref_s = 0;
  std::vector<double> node_s(nodes, 0.0), remote_pairs_s(nodes, 0.0), remote_pairs(nodes, 0.0),
      remote_near(nodes, 0.0), node_pairs(nodes, 0.0);
  double ref_pairs = 0;
  for (int step = 0; step < steps; ++step) {
    auto t0 = Clock::now();
    reference.Step();
    ref_s += std::chrono::duration<double>(Clock::now() - t0).count();
    ref_pairs += reference.last_stats().candidate_pairs;
    for (int k = 0; k < nodes; ++k) {
      dsim::World& w = *worlds[k];
      t0 = Clock::now();
      w.Predict();
      for (int i = 0; i < n; ++i) {
        if (!w.body(i).owned) w.SetState(i, reference.body(i).state);
      }
      w.Correct();
      node_s[k] += std::chrono::duration<double>(Clock::now() - t0).count();
      const dsim::StepStats& st = w.last_stats();
      remote_pairs_s[k] += st.remote_pairs_s;
      remote_pairs[k] += st.remote_pairs;
      remote_near[k] += st.remote_near;
      node_pairs[k] += st.candidate_pairs;
      // Keep the node's own objects on the reference trajectory too, so that every node
      // sees the same world as the reference at every step.
      for (int i = 0; i < n; ++i) {
        if (w.body(i).owned) w.SetState(i, reference.body(i).state);
      }
    }
  }
  nlohmann::json per_node = nlohmann::json::array(), per_node_remote = nlohmann::json::array();
  double slowest = 0, total = 0, total_remote_s = 0, total_pairs = 0, total_remote_pairs = 0;
  for (int k = 0; k < nodes; ++k) {
    per_node.push_back(1e3 * node_s[k] / steps);
    per_node_remote.push_back({{"remote_pairs_ms", 1e3 * remote_pairs_s[k] / steps},
                               {"remote_pairs", remote_pairs[k] / steps},
                               {"remote_near", remote_near[k] / steps}});
    slowest = std::max(slowest, node_s[k]);
    total += node_s[k];
    total_remote_s += remote_pairs_s[k];
    total_pairs += node_pairs[k];
    total_remote_pairs += remote_pairs[k];
  }
  return {{"scene", scene.source},
          {"partition", scene.partition == dsim::PartitionKind::kSpace ? "space" : "order"},
          {"nodes", nodes},
          {"steps", steps},
          {"reference_ms_per_step", 1e3 * ref_s / steps},
          {"node_ms_per_step", per_node},
          {"node_remote", per_node_remote},
          {"pairs_per_step",
           {{"reference", ref_pairs / steps},
            {"nodes", total_pairs / steps},
            {"with_a_remote_body", total_remote_pairs / steps}}},
          {"remote_pairs_ms_per_step", 1e3 * total_remote_s / steps},
          {"ceiling_speedup", ref_s / slowest},
          {"nodes_time_over_reference", total / ref_s}};
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"dsim physics benchmark: prints JSON"};
  std::string scene_path = std::string(DSIM_SOURCE_DIR) + "/scenes/bench_25.yaml";
  int steps = 500, repeats = 5, scaling_steps = 200;
  std::vector<int> sizes = {25, 100, 400, 1000};
  app.add_option("--scene", scene_path, "the benchmark scene")->check(CLI::ExistingFile);
  app.add_option("--steps", steps, "steps per run")->check(CLI::PositiveNumber);
  app.add_option("--repeats", repeats, "runs of the scene (medians are quoted)")
      ->check(CLI::PositiveNumber);
  app.add_option("--scaling-steps", scaling_steps, "steps per scaling run")
      ->check(CLI::PositiveNumber);
  app.add_option("--sizes", sizes, "object counts of the scaling runs");
  std::string partition_scene = std::string(DSIM_SOURCE_DIR) + "/scenes/bench_400.yaml";
  std::vector<int> partition_nodes = {2, 3, 4};
  int partition_steps = 100;
  app.add_option("--partition-scene", partition_scene, "scene of the partition ceiling")
      ->check(CLI::ExistingFile);
  app.add_option("--partition-nodes", partition_nodes, "node counts of the partition ceiling");
  app.add_option("--partition-steps", partition_steps, "steps of the partition ceiling")
      ->check(CLI::PositiveNumber);
  std::vector<std::string> partition_kinds = {"scene"};
  app.add_option("--partition-kinds", partition_kinds,
                 "partitions of the ceiling: scene (the scene's own), order, space")
      ->check(CLI::IsMember({"scene", "order", "space"}));
  CLI11_PARSE(app, argc, argv);
  try {
    const dsim::SceneConfig scene = dsim::LoadSceneFile(scene_path);
    std::vector<double> sps, cpu_sps, dyn, col, con, contacts;
    for (int r = 0; r < repeats; ++r) {
      const RunFigures f = RunScene(scene, steps);
      sps.push_back(f.steps_per_s);
      cpu_sps.push_back(f.cpu_steps_per_s);
      dyn.push_back(f.dynamics_ms);
      col.push_back(f.collision_ms);
      con.push_back(f.constraints_ms);
      contacts.push_back(f.contacts);
    }
    nlohmann::json out;
    out["bench_25"] = {
        {"scene", scene_path},
        {"objects", scene.objects.size()},
        {"steps", steps},
        {"repeats", repeats},
        {"steps_per_s_median", Median(sps)},
        {"steps_per_s_min", *std::min_element(sps.begin(), sps.end())},
        {"steps_per_s_max", *std::max_element(sps.begin(), sps.end())},
        {"steps_per_cpu_s_median", Median(cpu_sps)},
        {"ms_per_step_median",
         {{"dynamics", Median(dyn)}, {"collision", Median(col)}, {"constraints", Median(con)}}},
        {"contacting_pairs_per_step", Median(contacts)},
        {"target_steps_per_s", 5000}};
    dsim::ObjectConfig prototype = scene.objects.front();
    prototype.velocity.setZero();
    nlohmann::json scaling = nlohmann::json::array();
    double per_object_at_first = 0;
    for (int n : sizes) {
      const RunFigures f = RunScene(Pile(n, prototype), scaling_steps);
      const double us_per_object = 1e6 / (f.steps_per_s * n);
      if (per_object_at_first == 0) per_object_at_first = us_per_object;
      scaling.push_back({{"objects", n},
                         {"steps_per_s", f.steps_per_s},
                         {"steps_per_cpu_s", f.cpu_steps_per_s},
                         {"us_per_object_step", us_per_object},
                         {"ratio_to_smallest", us_per_object / per_object_at_first},
                         {"contacting_pairs_per_object", f.contacts / n},
                         {"ms_per_step",
                          {{"dynamics", f.dynamics_ms},
                           {"collision", f.collision_ms},
                           {"constraints", f.constraints_ms}}}});
    }
    out["scaling"] = scaling;
    out["targets"] = {{"ratio_at_1000_max", 2.0}, {"steps_per_s_at_1000_min", 120}};
    dsim::SceneConfig split_scene = dsim::LoadSceneFile(partition_scene);
    const dsim::PartitionKind own_kind = split_scene.partition;
    nlohmann::json partition = nlohmann::json::array();
    for (const std::string& kind : partition_kinds) {
      split_scene.partition = kind == "scene"   ? own_kind
                              : kind == "space" ? dsim::PartitionKind::kSpace
                                                : dsim::PartitionKind::kOrder;
      for (int nodes : partition_nodes)
        partition.push_back(PartitionCeiling(split_scene, nodes, partition_steps));
    }
    out["partition_ceiling"] = partition;
    std::cout << dsim::DumpJsonLine(out) << std::endl;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "physics_bench: %s\n", e.what());
    return 1;
  }
  return 0;
}
