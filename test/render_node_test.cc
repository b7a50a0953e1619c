// render_node against real processes: a 2-node world rendered live (frames, stats, the
// partition visible by owner colour), tracked sensors drawn at their predicted poses with bad
// poses rejected, and `dsim render` of a reference run.
#include <PredictedPosePubSubTypes.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <thread>

#include "dds/participant.h"
#include "idl/topics.h"
#include "render_node/offline.h"
#include "render_node/renderer.h"
#include "test/support/process_util.h"

namespace dsim::test {
namespace {

using nlohmann::json;
namespace fs = std::filesystem;
const std::string kBench = Source("scenes/bench_25.yaml");

// Object colours of PaletteColor(0) (red: node 1) and PaletteColor(1) (blue: node 2) under
// any lighting: the channel ratios survive the shading; sky and floor have neither.
bool Reddish(const std::array<uint8_t, 4>& p) {
  return p[0] > 40 && p[0] > 2 * p[1] && p[0] > 2 * p[2];
}
bool Bluish(const std::array<uint8_t, 4>& p) {
  return p[2] > 40 && p[2] > 3 * p[0] && p[2] * 2 > 3 * p[1];
}
bool Yellowish(const std::array<uint8_t, 4>& p) {
  return p[0] > 60 && p[1] > 50 && p[0] > 3 * p[2] && p[1] > 3 * p[2];
}

TEST(RenderNode, RendersALiveWorldWithThePartitionVisible) {
  const std::string dir = TempDir("render_live");
  std::vector<std::unique_ptr<Child>> nodes;
  for (int k = 1; k <= 2; ++k) {
    nodes.push_back(std::make_unique<Child>(std::vector<std::string>{
        Bin("sim_node"), "--node-id", std::to_string(k), "--nodes", "2", "--scene", kBench,
        "--steps", "1500", "--rate", "150", "--domain", std::to_string(Domain()), "--metrics",
        dir + "/m" + std::to_string(k)}));
  }
  WaitForLines(dir + "/m1", 20);
  const auto r = RunProcess({Bin("render_node"), "--out", dir + "/frames", "--frames", "12",
                             "--fps", "10", "--domain", std::to_string(Domain()), "--camera-eye",
                             "1.5,-2.0,1.2", "--camera-target", "0,0,0.15"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  for (auto& n : nodes) n->Signal(SIGTERM);
  for (auto& n : nodes) n->Wait(30);
  const json stats = json::parse(ReadFile(dir + "/frames/stats.json"));
  EXPECT_EQ(stats["frames"], 12);
  EXPECT_EQ(stats["objects"], 25);
  EXPECT_EQ(stats["width"], 640);
  EXPECT_TRUE(stats["rejected"].empty()) << stats["rejected"].dump();
  EXPECT_GT(stats["states_received"].get<int>(), 25);
  EXPECT_GT(stats["frame_time_ms"]["p50"].get<double>(), 0.0);
  EXPECT_GE(stats["frame_time_ms"]["p99"].get<double>(),
            stats["frame_time_ms"]["p50"].get<double>());
  // Models are built once per distinct description, not once per object.
  EXPECT_LT(stats["meshes_uploaded"].get<int>(), 25);
  for (int k = 1; k <= 12; ++k)
    EXPECT_TRUE(fs::exists(dir + "/frames/" + render::FrameName(k))) << k;
  EXPECT_FALSE(fs::exists(dir + "/frames/" + render::FrameName(13)));
  // The last frame shows both nodes' objects in their colours.
  const render::Image img = render::ReadPng(dir + "/frames/" + render::FrameName(12));
  ASSERT_EQ(img.width, 640);
  ASSERT_EQ(img.height, 480);
  int red = 0, blue = 0;
  for (int y = 0; y < img.height; ++y) {
    for (int x = 0; x < img.width; ++x) {
      red += Reddish(img.at(x, y));
      blue += Bluish(img.at(x, y));
    }
  }
  EXPECT_GT(red, 2000);
  EXPECT_GT(blue, 2000);
}

TEST(RenderNode, DrawsSensorsAtTheirPredictedPoseAndRejectsBadPoses) {
  const std::string dir = TempDir("render_sensor");
  // Front orthographic view: x to the right, z up, 1.2 m over 480 px (400 px/m), no floor.
  Child renderer({Bin("render_node"), "--out", dir, "--frames", "40", "--fps", "20", "--no-floor",
                  "--lead", "0", "--camera-eye", "0,-5,0", "--camera-target", "0,0,0",
                  "--ortho-height", "1.2", "--domain", std::to_string(Domain())});
  {
    dds::Participant p(Domain(), "tracker", dds::ResolveQosFile(""));
    auto w =
        p.CreateWriter<PredictedPosePubSubType>(topics::kPredictedPose, dds::qos::kSensorStream);
    ASSERT_TRUE(WaitUntil(
        [&] {
          eprosima::fastdds::dds::PublicationMatchedStatus st;
          w.get()->get_publication_matched_status(st);
          return st.current_count > 0;
        },
        20))
        << "the render node's PredictedPose reader did not match within 20 s";
    for (int k = 0; k < 60; ++k) {
      const int64_t now = std::chrono::duration_cast<std::chrono::nanoseconds>(
                              std::chrono::system_clock::now().time_since_epoch())
                              .count();
      PredictedPose pose;
      pose.sensor_id(1);
      pose.lead_us(33333);
      pose.sample_t_ns(now - 33333000);
      pose.target_t_ns(now);  // at rest, so the drawn pose does not depend on the frame time
      pose.sample_number(static_cast<uint64_t>(k));
      pose.position({0.25, 0.0, -0.1});
      pose.velocity({0.0, 0.0, 0.0});
      pose.has_orientation(true);
      pose.orientation({1.0, 0.0, 0.0, 0.0});
      w.Write(pose);
      PredictedPose bad = pose;
      bad.sensor_id(2);
      bad.position({std::nan(""), 0.0, 0.0});
      w.Write(bad);
      // A tracker's stream at 40 Hz: the poses arrive over 1.5 s while frames are drawn (a
      // pace, not a wait for anything).
      std::this_thread::sleep_for(std::chrono::milliseconds(25));
    }
    const auto done = renderer.Wait(30);
    ASSERT_EQ(done.exit_code, 0) << done.err;
  }
  const json stats = json::parse(ReadFile(dir + "/stats.json"));
  EXPECT_GT(stats["rejected"]["PredictedPose.invalid"].get<int>(), 0) << stats.dump();
  EXPECT_GT(stats["poses_received"].get<int>(), 0);
  // The last frame drawn while poses arrived shows the stick (0.08 m x 0.016 m) centred on
  // (0.25, -0.1) m: pixel (320 + 100, 240 + 40).
  bool found = false;
  for (int k = 40; k >= 1 && !found; --k) {
    const render::Image img = render::ReadPng(dir + "/" + render::FrameName(k));
    double sx = 0, sy = 0;
    int n = 0, lo = 1 << 30, hi = -1;
    for (int y = 0; y < img.height; ++y) {
      for (int x = 0; x < img.width; ++x) {
        if (!Yellowish(img.at(x, y))) continue;
        sx += x + 0.5;
        sy += y + 0.5;
        ++n;
        lo = std::min(lo, x);
        hi = std::max(hi, x);
      }
    }
    if (n == 0) continue;
    found = true;
    EXPECT_NEAR(sx / n, 420, 1.0);
    EXPECT_NEAR(sy / n, 280, 1.0);
    EXPECT_NEAR(hi - lo + 1, 0.08 * 400, 1.5);
  }
  EXPECT_TRUE(found) << "no frame shows the sensor";
}

TEST(RenderNode, RejectsBadFlagsWithAReason) {
  const std::string dir = TempDir("render_flags");
  auto r = RunProcess({Bin("render_node"), "--out", dir, "--width", "0"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("--width"), std::string::npos) << r.err;
  r = RunProcess(
      {Bin("render_node"), "--out", dir, "--camera-eye", "0,0,0", "--camera-target", "0,0,0"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("eye is on the target"), std::string::npos) << r.err;
  r = RunProcess({Bin("render_node"), "--out", dir, "--bogus"});
  EXPECT_EQ(r.exit_code, 2);
}

TEST(DsimRender, RendersAReferenceRunOneFramePerPeriodOfSimTime) {
  const std::string dir = TempDir("render_offline");
  const std::string scene = Source("scenes/spiked_squash.yaml");
  auto run = RunProcess(
      {Bin("dsim"), "run", "--scene", scene, "--steps", "100", "--out", dir + "/states.jsonl"});
  ASSERT_EQ(run.exit_code, 0) << run.err;
  // 100 steps of 2 ms: 0.2 s; at 50 frames per second of sim time, frames at 0, 0.02, ..., 0.2.
  auto r = RunProcess({Bin("dsim"), "render", "--states", dir + "/states.jsonl", "--scene", scene,
                       "--out", dir + "/frames", "--fps", "50", "--json", "--width", "320",
                       "--height", "240"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json j = json::parse(r.out);
  EXPECT_EQ(j["frames"], 11);
  EXPECT_DOUBLE_EQ(j["last_t"].get<double>(), 0.2);
  EXPECT_TRUE(fs::exists(dir + "/frames/" + render::FrameName(11)));
  EXPECT_FALSE(fs::exists(dir + "/frames/" + render::FrameName(12)));
  EXPECT_EQ(render::ReadPng(dir + "/frames/" + render::FrameName(1)).width, 320);

  // Bad input: a malformed line names the file and line; nothing is rendered from it.
  const std::string bad = dir + "/bad.jsonl";
  {
    std::ofstream out(bad);
    out << ReadLines(dir + "/states.jsonl")[0] << "\n{\"t\": 0.002, \"objects\": [\n";
  }
  r = RunProcess({Bin("dsim"), "render", "--states", bad, "--scene", scene, "--out", dir + "/bad"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("bad.jsonl:2"), std::string::npos) << r.err;
  {
    std::ofstream out(bad);
    out << "{\"t\": 0, \"objects\": [{\"id\": 999, \"position\": [0,0,0], \"orientation\": "
           "[1,0,0,0]}]}\n";
  }
  r = RunProcess({Bin("dsim"), "render", "--states", bad, "--scene", scene, "--out", dir + "/bad"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_NE(r.err.find("object 999 is not in the scene"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace dsim::test
