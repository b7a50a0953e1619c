// The dsim tool as a user runs it: real processes, files and exit codes.
#include <gtest/gtest.h>
#include <signal.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "test/support/process_util.h"

namespace dsim::test {
namespace {

const std::string kBench = Source("scenes/bench_25.yaml");

int Lines(const std::string& s) { return static_cast<int>(std::count(s.begin(), s.end(), '\n')); }

TEST(DsimCli, RunWritesOneStateLinePerStepInTheDocumentedFormat) {
  const std::string dir = TempDir("cli_run");
  const auto r = RunProcess({Bin("dsim"), "run", "--scene", kBench, "--steps", "20", "--out",
                             dir + "/s.jsonl", "--json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto summary = nlohmann::json::parse(r.out);  // stdout holds only the JSON
  EXPECT_EQ(summary["steps"], 20);
  EXPECT_EQ(summary["objects"], 25);
  EXPECT_GE(summary["contacts_per_step"]["mean"].get<double>(), 20.0);
  const auto lines = ReadLines(dir + "/s.jsonl");
  ASSERT_EQ(lines.size(), 21u);  // the initial state and 20 steps
  for (size_t s = 0; s < lines.size(); ++s) {
    const auto j = nlohmann::json::parse(lines[s]);
    EXPECT_EQ(j["step"].get<int>(), static_cast<int>(s));
    EXPECT_NEAR(j["t"].get<double>(), 0.002 * s, 1e-15);
    ASSERT_EQ(j["objects"].size(), 25u);
    for (const auto& o : j["objects"]) {
      EXPECT_EQ(o["position"].size(), 3u);
      ASSERT_EQ(o["orientation"].size(), 4u);
      double n2 = 0;
      for (double q : o["orientation"]) n2 += q * q;
      EXPECT_NEAR(n2, 1.0, 1e-12);
      EXPECT_EQ(o["modes"].size(), 12u);
    }
    EXPECT_TRUE(j["contacts"].is_number_integer());
  }
}

TEST(DsimCli, TwoRunsOfOneSceneAreIdentical) {
  const std::string dir = TempDir("cli_det");
  for (const char* name : {"/a.jsonl", "/b.jsonl"}) {
    ASSERT_EQ(RunProcess({Bin("dsim"), "run", "--scene", kBench, "--steps", "50", "--out",
                          dir + name, "--json"})
                  .exit_code,
              0);
  }
  EXPECT_EQ(ReadFile(dir + "/a.jsonl"), ReadFile(dir + "/b.jsonl"));
}

TEST(DsimCli, ModesJsonListsRigidModesFirst) {
  const auto r = RunProcess({Bin("dsim"), "modes", "--scene", kBench, "--object", "1", "--json"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["object"], 1);
  EXPECT_EQ(j["rigid_modes"], 6);
  const auto& f = j["frequencies_hz"];
  ASSERT_EQ(f.size(), 18u);
  for (int k = 0; k < 6; ++k) EXPECT_LT(f[k].get<double>(), 1e-3 * f[6].get<double>());
  for (int k = 7; k < 18; ++k) EXPECT_GE(f[k].get<double>(), f[k - 1].get<double>());
  EXPECT_LT(j["orthonormality_residual"].get<double>(), 1e-9);
}

TEST(DsimCli, BadInputExitsNonZeroWithOneLine) {
  const std::string dir = TempDir("cli_bad");
  {
    std::ofstream(dir + "/bad.yaml") << "objects:\n  - id: 1\n    shape: {size: [0.1, -1, 0.1], "
                                        "exponents: [1, 1]}\n    position: [0, 0, 1]\n";
  }
  const std::vector<std::vector<std::string>> cases = {
      {Bin("dsim"), "run", "--scene", dir + "/bad.yaml", "--steps", "5"},
      {Bin("dsim"), "run", "--scene", dir + "/missing.yaml", "--steps", "5"},
      {Bin("dsim"), "run", "--scene", kBench, "--steps", "-3"},
      {Bin("dsim"), "run", "--scene", kBench, "--steps", "5", "--no-such-flag"},
      {Bin("dsim"), "modes", "--scene", kBench, "--object", "99"},
      {Bin("dsim"), "frobnicate"},
      {Bin("dsim"), "frobnicate", "--help"},
      {Bin("dsim"), "--domain", "5", "frobnicate", "--scene", kBench},
      {Bin("dsim"), "run", "--scene", kBench, "--steps", "5", "--domain", "999"},
      {Bin("dsim"), "check", "--scene", kBench, "--duration", "1", "--history",
       dir + "/no_such_dir/history.jsonl"},
  };
  for (const auto& argv : cases) {
    const auto r = RunProcess(argv);
    EXPECT_EQ(r.exit_code, 2) << argv[1] << " " << argv.back() << ": " << r.err;
    EXPECT_EQ(Lines(r.err), 1) << r.err;
    EXPECT_EQ(r.signal, 0);
  }
  const auto u = RunProcess({Bin("dsim"), "frobnicate", "--help"});
  EXPECT_NE(u.err.find("unknown subcommand 'frobnicate'; the subcommands are run, "),
            std::string::npos)
      << u.err;
  EXPECT_EQ(u.out, "");
  const auto h = RunProcess({Bin("dsim"), "check", "--scene", kBench, "--duration", "1",
                             "--history", dir + "/no_such_dir/history.jsonl"});
  EXPECT_NE(h.err.find("--history " + dir +
                       "/no_such_dir/history.jsonl: cannot open for writing (No such file or "
                       "directory)"),
            std::string::npos)
      << h.err;
  const auto r = RunProcess({Bin("dsim"), "run", "--scene", dir + "/bad.yaml", "--steps", "5"});
  EXPECT_NE(r.err.find("bad.yaml: objects[0] (id 1): shape.size[1] must be > 0 m, got -1"),
            std::string::npos)
      << r.err;
}

TEST(DsimCli, MusicWorldEvalScoresARealTakeAgainstTheKitsHits) {
  const std::string take = Source("test/data/ardrum_3_4_");
  const std::vector<std::string> argv = {Bin("dsim"),     "musicworld-eval",
                                         "--trace",       take + "left.csv",
                                         "--trace",       take + "right.csv",
                                         "--hits",        take + "hits.csv",
                                         "--units-per-m", "3.3",
                                         "--json"};
  auto r = RunProcess(argv);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  auto j = nlohmann::json::parse(r.out);
  EXPECT_EQ(j["hits_by_hand"], 14);
  EXPECT_TRUE(j["lag_fitted"].get<bool>());
  for (const char* m : {"raw", "smooth_velocity", "kalman", "kalman_cancel", "ceiling"})
    EXPECT_EQ(j["methods"][m]["hits_true"], 14) << m;
  EXPECT_EQ(j["on_time_s"], 0.02);
  auto given = argv;
  given.insert(given.end(), {"--lag", "0.025"});
  r = RunProcess(given);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  j = nlohmann::json::parse(r.out);
  EXPECT_FALSE(j["lag_fitted"].get<bool>());
  EXPECT_DOUBLE_EQ(j["lag_s"].get<double>(), 0.025);
  // A malformed hits file and a take with one hand: exit 2, one line that says why.
  const std::string dir = TempDir("cli_hits");
  std::ofstream(dir + "/bad_hits.csv") << "t,instrument,velocity,limb\n0.1,snareDrum,7,lefthand\n";
  r = RunProcess({Bin("dsim"), "musicworld-eval", "--trace", take + "left.csv", "--trace",
                  take + "right.csv", "--hits", dir + "/bad_hits.csv"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("bad_hits.csv:2: velocity 7 is outside 0..1"), std::string::npos) << r.err;
  EXPECT_EQ(Lines(r.err), 1) << r.err;
  r = RunProcess(
      {Bin("dsim"), "musicworld-eval", "--trace", take + "left.csv", "--hits", take + "hits.csv"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--hits needs two traces"), std::string::npos) << r.err;
}

TEST(DsimCli, CommonFlagsAreAcceptedAfterTheSubcommand) {
  const auto r = RunProcess(
      {Bin("dsim"), "run", "--scene", kBench, "--steps", "2", "--domain", "7", "--json"});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  const auto h = RunProcess({Bin("dsim"), "--help"});
  EXPECT_EQ(h.exit_code, 0);
  EXPECT_NE(h.out.find("run"), std::string::npos);
  // An option's value before the subcommand is not taken for a subcommand.
  const auto s = RunProcess({Bin("dsim"), "--domain", "7", "status", "--help"});
  EXPECT_EQ(s.exit_code, 0) << s.err;
}

TEST(DsimCli, SigtermStopsARunCleanlyWithItsSummary) {
  const std::string dir = TempDir("cli_term");
  Child child({Bin("dsim"), "run", "--scene", kBench, "--steps", "100000000", "--out",
               dir + "/s.jsonl", "--json"});
  // Until the run has written 100 kB of states: well into its steps, so SIGTERM stops a
  // running world and not one still starting up.
  const std::string states = dir + "/s.jsonl";
  ASSERT_TRUE(WaitUntil(
      [&] {
        std::error_code ec;
        return std::filesystem::file_size(states, ec) >= 100000 && !ec;
      },
      30))
      << "dsim run wrote " << ReadFile(states).size() << " bytes of states in 30 s";
  child.Signal(SIGTERM);
  const auto r = child.Wait(30);
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto j = nlohmann::json::parse(r.out);
  EXPECT_TRUE(j["interrupted"].get<bool>());
  const auto lines = ReadLines(dir + "/s.jsonl");
  EXPECT_EQ(static_cast<int64_t>(lines.size()), j["steps"].get<int64_t>() + 1);
  EXPECT_NO_THROW(nlohmann::json::parse(lines.back()));  // the last line is complete
}

}  // namespace
}  // namespace dsim::test
