// sensor_source -> predictor_node -> dsim echo, as separate processes on their own domain, and
// the command-line checks of the trace tools.
#include <gtest/gtest.h>

#include <cmath>
#include <csignal>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "test/support/process_util.h"

namespace dsim::test {
namespace {

using nlohmann::json;

TEST(PredictorPipeline, PredictedPosesOfACircleArriveAtEveryLeadNearTheTruth) {
  const std::string d = std::to_string(Domain());
  Child predictor({Bin("predictor_node"), "--sensor-id", "3", "--leads", "0.0333,0.0667", "--model",
                   "kalman", "--domain", d});
  Child echo(
      {Bin("dsim"), "echo", "PredictedPose", "--count", "200", "--timeout", "30", "--domain", d});
  // Another sensor on the same topic, which the predictor must ignore.
  Child other({Bin("sensor_source"), "--sensor-id", "4", "--synthetic", "circle", "--duration", "6",
               "--wait-subscribers", "1", "--domain", d});
  const auto source =
      RunProcess({Bin("sensor_source"), "--sensor-id", "3", "--synthetic", "circle", "--duration",
                  "6", "--noise", "0", "--wait-subscribers", "1", "--domain", d});
  ASSERT_EQ(source.exit_code, 0) << source.err;
  const auto out = echo.Wait(40);
  ASSERT_EQ(out.exit_code, 0) << out.err;
  std::istringstream lines(out.out);
  std::string line;
  int n = 0, near = 0;
  std::set<int> leads;
  while (std::getline(lines, line)) {
    const json j = json::parse(line);
    EXPECT_EQ(j["sensor_id"], 3);
    leads.insert(j["lead_us"].get<int>());
    // Lead 0: the bank's short-memory estimate of the sensor now, beside the Kalman poses.
    if (j["lead_us"] == 0) EXPECT_EQ(j["model"], 14) << line;
    EXPECT_EQ(j["target_t_ns"].get<int64_t>() - j["sample_t_ns"].get<int64_t>(),
              j["lead_us"].get<int64_t>() * 1000);
    // The circle of sensor_source --synthetic circle: radius 0.2 m at 1 Hz about the origin,
    // z = 1 +- 0.05 m: a prediction lies near it once the filter has converged.
    const double x = j["position"][0], y = j["position"][1], z = j["position"][2];
    near += std::abs(std::hypot(x, y) - 0.2) < 0.02 && std::abs(z - 1.0) < 0.07;
    ++n;
  }
  EXPECT_EQ(n, 200);
  EXPECT_EQ(leads, (std::set<int>{0, 33300, 66700}));
  EXPECT_GT(near, 180);
  predictor.Signal(SIGTERM);
  const auto p = predictor.Wait(10);
  EXPECT_EQ(p.exit_code, 0) << p.err;
  other.Wait(30);
}

TEST(PredictorTools, MalformedTracesAreRefusedWithFileLineAndReason) {
  const std::string dir = TempDir("traces");
  const std::string bad = dir + "/bad.csv";
  std::ofstream(bad) << "t,x,y,z\n0,0,0,0\n0.01,0,0,0\n0.005,0,0,0\n";
  for (const auto& cmd : std::vector<std::vector<std::string>>{
           {Bin("dsim"), "predict-eval", "--trace", bad, "--json"},
           {Bin("dsim"), "calibrate", "--trace", bad},
           {Bin("sensor_source"), "--sensor-id", "1", "--trace", bad, "--domain",
            std::to_string(Domain())}}) {
    const auto r = RunProcess(cmd);
    EXPECT_EQ(r.exit_code, 2) << cmd[0];
    EXPECT_NE(r.err.find(bad + ":4: t = 0.005 does not increase (previous 0.01)"),
              std::string::npos)
        << r.err;
  }
  const auto unknown = RunProcess({Bin("predictor_node"), "--sensor-id", "1", "--model", "oracle"});
  EXPECT_EQ(unknown.exit_code, 2);
  EXPECT_NE(unknown.err.find("unknown model 'oracle'"), std::string::npos) << unknown.err;
}

TEST(PredictorTools, PredictEvalScoresEveryModelAndDumpsPredictions) {
  const std::string dir = TempDir("eval");
  const auto r =
      RunProcess({Bin("dsim"), "predict-eval", "--trace", Source("test/data/synthetic_circle.csv"),
                  "--leads", "0.0333,0.0667", "--json", "--dump", dir});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json j = json::parse(r.out);
  for (const char* m :
       {"kalman", "multiple_model", "hold", "constant_velocity", "smooth_velocity", "desp"}) {
    ASSERT_TRUE(j["models"].contains(m)) << m;
    ASSERT_EQ(j["models"][m]["rms_m"].size(), 2u);
    std::ifstream dump(dir + "/" + m + ".csv");
    std::string header;
    std::getline(dump, header);
    EXPECT_EQ(header, "t,lead,x,y,z") << m;
  }
  // hold on the 1 Hz, 0.2 m circle: about the chord 2 r sin(pi lead) (plus the small z wave).
  EXPECT_NEAR(j["models"]["hold"]["rms_m"][0].get<double>(), 2 * 0.2 * std::sin(M_PI * 0.0333),
              0.003);
}

}  // namespace
}  // namespace dsim::test
