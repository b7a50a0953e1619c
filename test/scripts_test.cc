// Smoke tests of the launch scripts that make figures: each runs to completion in a short form
// and writes what it promises.
#include <unistd.h>

#include <cstdlib>
#include <filesystem>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "render_node/renderer.h"
#include "test/process_util.h"

namespace dsim::test {
namespace {

std::string Env() {
  return "DSIM_SKIP_INSTALL=1 DSIM_BUILD_DIR=" + std::string(DSIM_BINARY_DIR) + " ";
}

TEST(BalanceExperiment, RunsShortAndReportsTheInvariantsAndPlots) {
  const std::string dir = TempDir("balance_experiment");
  const std::string cmd = Env() + "bash " + Source("launch_scripts/balance_experiment.sh") +
                          " --steps 120 --start 20 --load-from 60 --load-until 90 --out " + dir + " --domain " +
                          std::to_string(10 + ::getpid() % 211) + " > " + dir + "/out.json 2> " + dir + "/log";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << ReadFile(dir + "/log");
  const auto j = nlohmann::json::parse(ReadFile(dir + "/out.json"));
  EXPECT_EQ(j["nodes"], 3);
  EXPECT_EQ(j["rule"], "thesis");
  EXPECT_EQ(j["objects_per_step"]["min"], 30);
  EXPECT_EQ(j["objects_per_step"]["max"], 30);
  EXPECT_EQ(j["objects_duplicated"], 0);
  EXPECT_EQ(j["objects_missing"], 0);
  EXPECT_GT(j["migrations"].get<int>(), 0);
  EXPECT_TRUE(j.contains("load"));
  EXPECT_GE(j["steps"].get<int>(), 100);
  if (std::system("command -v gnuplot > /dev/null") == 0) {
    EXPECT_EQ(render::ReadPng(dir + "/objects.png").width, 900);
    EXPECT_EQ(render::ReadPng(dir + "/iter.png").width, 900);
  }
}

TEST(RenderExamples, MakesThePicturesOfTheThesisExamples) {
  const std::string dir = TempDir("render_examples");
  const std::string cmd = Env() + "bash " + Source("launch_scripts/render_examples.sh") + " --out " + dir + " > " +
                          dir + "/log 2>&1";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << ReadFile(dir + "/log");
  for (const char* name : {"human_figure", "lattice_5x5", "spiked_squash"}) {
    const render::Image img = render::ReadPng(dir + "/" + name + ".png");
    EXPECT_EQ(img.width, 480) << name;
    EXPECT_EQ(img.height, 360) << name;
  }
}

}  // namespace
}  // namespace dsim::test
