// Smoke tests of the launch scripts that make figures: each runs to completion in a short form
// and writes what it promises.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "predictor/synthetic.h"
#include "render_node/renderer.h"
#include "sound/synth.h"
#include "test/support/process_util.h"

namespace dsim::test {
namespace {

std::string Env() {
  return "DSIM_SKIP_INSTALL=1 DSIM_BUILD_DIR=" + std::string(DSIM_BINARY_DIR) + " ";
}

TEST(BalanceExperiment, RunsShortAndReportsTheInvariantsAndPlots) {
  const std::string dir = TempDir("balance_experiment");
  const std::string cmd = Env() + "bash " + Source("launch_scripts/balance_experiment.sh") +
                          " --steps 120 --start 20 --load-from 60 --load-until 90 --out " + dir +
                          " --domain " + std::to_string(10 + ::getpid() % 211) + " > " + dir +
                          "/out.json 2> " + dir + "/log";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << ReadFile(dir + "/log");
  const auto j = nlohmann::json::parse(ReadFile(dir + "/out.json"));
  EXPECT_EQ(j["nodes"], 3);
  EXPECT_EQ(j["rule"], "thesis");
  EXPECT_EQ(j["objects_per_step"]["min"], 30);
  EXPECT_EQ(j["objects_per_step"]["max"], 30);
  EXPECT_EQ(j["objects_duplicated"], 0);
  EXPECT_EQ(j["objects_missing"], 0);
  EXPECT_GT(j["migrations"].get<int>(), 0);
  ASSERT_TRUE(j.contains("load"));
  // The load counts from node 1's step when it really started: never before --load-from (the
  // script starts it once node 1's metrics show that step), and before it stopped.
  EXPECT_GE(j["load"]["from"].get<int>(), 60);
  EXPECT_LE(j["load"]["from"].get<int>(), j["load"]["until"].get<int>());
  EXPECT_GE(j["steps"].get<int>(), 100);
  if (std::system("command -v gnuplot > /dev/null") == 0) {
    EXPECT_EQ(render::ReadPng(dir + "/objects.png").width, 900);
    EXPECT_EQ(render::ReadPng(dir + "/iter.png").width, 900);
  }
}

TEST(BalanceExperiment, StaticBaselineKeepsTheEvenSplitAndMovesNothing) {
  const std::string dir = TempDir("balance_static");
  const std::string cmd = Env() + "bash " + Source("launch_scripts/balance_experiment.sh") +
                          " --rule static --steps 80 --start 20 --no-load --out " + dir +
                          " --domain " + std::to_string(10 + (::getpid() + 97) % 211) + " > " +
                          dir + "/out.json 2> " + dir + "/log";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << ReadFile(dir + "/log");
  const auto j = nlohmann::json::parse(ReadFile(dir + "/out.json"));
  EXPECT_EQ(j["rule"], "static");
  EXPECT_EQ(j["migrations"], 0);
  EXPECT_EQ(j["objects_per_step"]["min"], 30);
  EXPECT_EQ(j["objects_per_step"]["max"], 30);
  EXPECT_EQ(j["objects_duplicated"], 0);
  EXPECT_EQ(j["objects_missing"], 0);
  // The default partition: ten objects on each node at every step.
  for (const auto& line : ReadLines(dir + "/series.dat")) {
    if (line.empty() || line[0] == '#') continue;
    int step = 0, a = 0, b = 0, c = 0;
    ASSERT_EQ(std::sscanf(line.c_str(), "%d %d %d %d", &step, &a, &b, &c), 4) << line;
    EXPECT_EQ(a, 10) << line;
    EXPECT_EQ(b, 10) << line;
    EXPECT_EQ(c, 10) << line;
  }
}

TEST(BalanceExperiment, NoiseFloorTimesFixedWorkAloneAndOnEveryMachineAtOnce) {
  const std::string dir = TempDir("balance_noise");
  const std::string cmd = Env() + "bash " + Source("launch_scripts/balance_experiment.sh") +
                          " --noise-floor --out " + dir + " > " + dir + "/out.json 2> " + dir +
                          "/log";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << ReadFile(dir + "/log");
  const auto j = nlohmann::json::parse(ReadFile(dir + "/out.json"));
  ASSERT_EQ(j["together"].size(), 3u);
  auto check = [](const nlohmann::json& r) {
    EXPECT_EQ(r["chunks"], 600);
    EXPECT_GT(r["p10_ms"].get<double>(), 0);
    EXPECT_LE(r["p10_ms"].get<double>(), r["p50_ms"].get<double>());
    EXPECT_LE(r["p50_ms"].get<double>(), r["p90_ms"].get<double>());
    EXPECT_DOUBLE_EQ(r["p90_over_p10"].get<double>(),
                     r["p90_ms"].get<double>() / r["p10_ms"].get<double>());
  };
  check(j["alone"]);
  for (const auto& r : j["together"]) check(r);
  EXPECT_EQ(j["together"][0]["label"], "machine1");
}

TEST(BalanceCeiling, RunsASplitAndReportsEveryNodesWaitAndShareOfItsQuota) {
  const std::string dir = TempDir("balance_ceiling");
  const std::string cmd = Env() + "bash " + Source("launch_scripts/balance_ceiling.sh") +
                          " --splits 12,9,9 --rounds 1 --out " + dir + " > " + dir +
                          "/out.json 2> " + dir + "/log";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << ReadFile(dir + "/log");
  const auto j = nlohmann::json::parse(ReadFile(dir + "/out.json"));
  EXPECT_EQ(j["rounds"], 1);
  EXPECT_EQ(j["best_by_waits"], "12,9,9");
  const auto& s = j["splits"]["12,9,9"];
  EXPECT_EQ(s["objects_lost_or_duplicated"], 0);
  EXPECT_GT(s["steps_per_s"].get<double>(), 0);
  EXPECT_GE(s["wait_balanced_share"].get<double>(), 0);
  EXPECT_LE(s["wait_balanced_share"].get<double>(), 1);
  ASSERT_EQ(s["nodes"].size(), 3u);
  for (const auto& n : s["nodes"]) {
    EXPECT_GE(n["wait_fraction"].get<double>(), 0);
    EXPECT_LE(n["wait_fraction"].get<double>(), 1);
    EXPECT_GT(n["cpu_ms_per_step"].get<double>(), 0);
    // Every node steps at the world's rate: the slowest's wall time per step, within the
    // bound of the asynchrony over the window.
    EXPECT_NEAR(n["wall_ms_per_step"].get<double>(), 1e3 / s["steps_per_s"].get<double>(),
                0.1 * 1e3 / s["steps_per_s"].get<double>());
  }
  // The largest wait in the median step is one of the nodes' waits there, so at most 1.
  EXPECT_LE(s["wait_fraction_max"].get<double>(), 1);
  // Bad input: a split that is not A,B,C.
  const std::string bad = Env() + "bash " + Source("launch_scripts/balance_ceiling.sh") +
                          " --splits 12,9 --out " + dir + "/bad > /dev/null 2> " + dir + "/bad.log";
  EXPECT_NE(std::system(bad.c_str()), 0);
  EXPECT_NE(ReadFile(dir + "/bad.log").find("a split is A,B,C"), std::string::npos);
}

// Whether launch_scripts/machines_cgroup.sh finds a CPU cgroup tree it may write (root, and a
// /sys that shows it: `ip netns exec` mounts a sysfs of its own without the cgroups).
bool CpuCgroupsWritable() {
  if (::access("/sys/fs/cgroup/cpu/cpu.cfs_quota_us", F_OK) == 0)
    return ::access("/sys/fs/cgroup/cpu", W_OK) == 0;
  return ::access("/sys/fs/cgroup/cgroup.controllers", F_OK) == 0 &&
         ReadFile("/sys/fs/cgroup/cgroup.controllers").find("cpu") != std::string::npos &&
         ::access("/sys/fs/cgroup", W_OK) == 0;
}

// Each node in a CPU cgroup of its own (root): the 1- and 2-machine runs of bench_25 report
// every object owned once at every step and the speedup over one machine.
TEST(MachinesScript, RunsEachNodeInAMachineOfItsOwnAndReportsTheSpeedup) {
  if (!CpuCgroupsWritable()) GTEST_SKIP() << "no writable CPU cgroup here";
  const std::string dir = TempDir("machines");
  const std::string cmd =
      Env() + "bash " + Source("launch_scripts/machines.sh") +
      " --nodes '1 2' --modes async --scenes " + Source("scenes/bench_25.yaml") +
      " --runs 1 --steps 150 --from-step 30 --quota 0.5 --out " + dir + " --domain " +
      std::to_string(10 + (::getpid() + 41) % 211) + " > " + dir + "/out.jsonl 2> " + dir + "/log";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << ReadFile(dir + "/log");
  const auto lines = ReadLines(dir + "/out.jsonl");
  ASSERT_FALSE(lines.empty());
  const auto summary = nlohmann::json::parse(lines.back())["summary"];
  ASSERT_EQ(summary.size(), 2u);
  for (const auto& s : summary) {
    EXPECT_TRUE(s["objects_ok"].get<bool>()) << s.dump();
    EXPECT_GT(s["steps_per_s"].get<double>(), 0) << s.dump();
  }
  EXPECT_EQ(summary[0]["nodes"], 1);
  EXPECT_DOUBLE_EQ(summary[0]["speedup"].get<double>(), 1.0);
  EXPECT_DOUBLE_EQ(summary[1]["speedup"].get<double>(),
                   std::round(1000 * summary[1]["steps_per_s"].get<double>() /
                              summary[0]["steps_per_s"].get<double>()) /
                       1000);
}

// The transport alone on the same machines: every node receives its peers' states of every
// step (the other nodes' shares of the objects) and spins its share of the work.
TEST(DataPlaneScript, RunsTheMeshOnMachinesAndCountsItsWork) {
  if (!CpuCgroupsWritable()) GTEST_SKIP() << "no writable CPU cgroup here";
  const std::string dir = TempDir("data_plane");
  const std::string cmd = Env() + "bash " + Source("launch_scripts/data_plane.sh") +
                          " --nodes '1 3' --objects 30 --work-ms 0.6 --steps 300 --from-step 50"
                          " --runs 1 --quota 0.5 --domain " +
                          std::to_string(10 + (::getpid() + 83) % 211) + " > " + dir +
                          "/out.jsonl 2> " + dir + "/log";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << ReadFile(dir + "/log");
  const auto lines = ReadLines(dir + "/out.jsonl");
  ASSERT_EQ(lines.size(), 3u) << ReadFile(dir + "/out.jsonl");
  for (size_t i = 0; i < 2; ++i) {
    const auto run = nlohmann::json::parse(lines[i]);
    EXPECT_EQ(run["states"], 30);
    EXPECT_NEAR(run["work_ms_per_world_step"].get<double>(), 0.6, 1e-9);
    // The spun work is CPU time of the nodes' stepping threads, all of it counted.
    EXPECT_GE(run["cpu_ms_per_world_step"]["process"].get<double>(), 0.6);
    EXPECT_EQ(run["wait_fraction"].size(), run["nodes"].get<size_t>());
    // Each node hears the others' shares at every step: (N - 1) x 30 states in all (a batch
    // or two of the counted stretch's ends may fall outside it).
    const double expected = 30.0 * (run["nodes"].get<double>() - 1);
    EXPECT_NEAR(run["states_received_per_step"].get<double>(), expected, 0.03 * expected + 1e-9);
  }
  const auto summary = nlohmann::json::parse(lines.back())["summary"];
  ASSERT_EQ(summary.size(), 2u);
  EXPECT_EQ(summary[1]["nodes"], 3);
  EXPECT_GT(summary[1]["speedup"].get<double>(), 0);
}

TEST(MusicWorldEval, ScoresTheDrummerAndARealTakeAndWritesTheSummary) {
  const std::string dir = TempDir("musicworld_eval");
  std::string cmd = Env() + "bash " + Source("launch_scripts/musicworld_eval.sh") +
                    " --json --out " + dir + "/drummer > " + dir + "/drummer.json 2> " + dir +
                    "/log";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << ReadFile(dir + "/log");
  auto j = nlohmann::json::parse(ReadFile(dir + "/drummer.json"));
  EXPECT_EQ(j["methods"].size(), 4u);
  EXPECT_GT(j["methods"]["kalman"]["hits_true"].get<int>(), 0);
  EXPECT_EQ(nlohmann::json::parse(ReadFile(dir + "/drummer/summary.json")), j);
  const std::string take = Source("test/data/ardrum_3_4_");
  cmd = Env() + "bash " + Source("launch_scripts/musicworld_eval.sh") + " --trace " + take +
        "left.csv --trace " + take + "right.csv --hits " + take +
        "hits.csv --units-per-m 3.3 --json --out " + dir + "/take > " + dir + "/take.json 2> " +
        dir + "/log";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << ReadFile(dir + "/log");
  j = nlohmann::json::parse(ReadFile(dir + "/take.json"));
  EXPECT_EQ(j["hits_by_hand"], 14);
  EXPECT_EQ(j["methods"]["ceiling"]["hits_true"], 14);
}

TEST(RenderExamples, MakesThePicturesOfTheThesisExamples) {
  const std::string dir = TempDir("render_examples");
  const std::string cmd = Env() + "bash " + Source("launch_scripts/render_examples.sh") +
                          " --out " + dir + " > " + dir + "/log 2>&1";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << ReadFile(dir + "/log");
  for (const char* name : {"human_figure", "lattice_5x5", "spiked_squash"}) {
    const render::Image img = render::ReadPng(dir + "/" + name + ".png");
    EXPECT_EQ(img.width, 480) << name;
    EXPECT_EQ(img.height, 360) << name;
  }
}

TEST(DemoScript, RunsMusicWorldAndPrintsWhereEverythingIs) {
  // Two synthetic drummers for 4 s through predictor_node, two sim_nodes, render_node and
  // sound_node: the drums sound for most of the drummers' true hits.
  const std::string dir = TempDir("demo");
  const int seconds = 4;
  const std::string cmd = Env() + "DSIM_DEMO_OUT=" + dir + " bash " +
                          Source("launch_scripts/demo.sh") + " --seconds " +
                          std::to_string(seconds) + " --domain " +
                          std::to_string(10 + ::getpid() % 211) + " > " + dir + "/log 2>&1";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << ReadFile(dir + "/log");
  const std::string log = ReadFile(dir + "/log");
  EXPECT_NE(log.find("demo: audio " + dir + "/drums.wav"), std::string::npos) << log;
  EXPECT_NE(log.find("frames in " + dir + "/frames"), std::string::npos) << log;
  int hits = 0;
  for (int k = 1; k <= 2; ++k) {
    predictor::SyntheticOptions o;
    o.seed = static_cast<uint64_t>(k * 3 - 1);  // as demo.sh starts them
    o.duration_s = seconds;
    hits += static_cast<int>(predictor::MakeSynthetic(o).hit_times.size());
  }
  int played = 0;
  for (const auto& line : ReadLines(dir + "/sounds.jsonl")) {
    const auto j = nlohmann::json::parse(line);
    if (j["event"] != "played") continue;
    ++played;
    EXPECT_GE(j["strike_velocity"].get<double>(), 0.0);
    EXPECT_TRUE(j["sensor_id"] == 1 || j["sensor_id"] == 2);
  }
  EXPECT_GE(played, hits / 2) << "true hits " << hits;
  EXPECT_LE(played, 2 * hits);
  const sound::Timeline wav = sound::ReadWav(dir + "/drums.wav");
  EXPECT_GE(wav.duration(), seconds);
  EXPECT_GT(wav.Rms(0, wav.duration()), 0.0);
  const auto stats = nlohmann::json::parse(ReadFile(dir + "/frames/stats.json"));
  EXPECT_EQ(stats["frames"], seconds * 30);
  EXPECT_EQ(stats["objects"], 6);
  EXPECT_EQ(stats["sensors"], 2);
}

TEST(LiveScript, PlaysTheDrummersOnTheNullAudioDeviceAndPrintsThePagesUrl) {
  // The live world with the synthetic drummers for 5 s, sound_node on alsa-lib's null device
  // (a machine without a sound card): the page's URL is printed, the drums are played on the
  // device as they come and no WAV is kept.
  const std::string dir = TempDir("live");
  const std::string cmd =
      Env() + "DSIM_LIVE_OUT=" + dir + " bash " + Source("launch_scripts/live.sh") +
      " --drummers --play null --seconds 5 --port 0 --domain " +
      std::to_string(10 + (::getpid() + 53) % 211) + " > " + dir + "/out.json 2> " + dir + "/log";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << ReadFile(dir + "/log");
  const auto j = nlohmann::json::parse(ReadFile(dir + "/out.json"));
  EXPECT_EQ(j["event"], "live");
  EXPECT_EQ(j["url"].get<std::string>().rfind("http://127.0.0.1:", 0), 0u) << j;
  EXPECT_FALSE(std::filesystem::exists(dir + "/drums.wav"));
  int played = 0;
  for (const auto& line : ReadLines(dir + "/sounds.jsonl"))
    played += nlohmann::json::parse(line)["event"] == "played";
  // Two drummers at 2-4 strokes a second each, from 1.5 s on.
  EXPECT_GE(played, 4);
  const std::string log = ReadFile(dir + "/sound_node.log");
  EXPECT_NE(log.find("\"device\":\"null\""), std::string::npos) << log;
}

}  // namespace
}  // namespace dsim::test
