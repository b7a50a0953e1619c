// render_bench [--scene scenes/bench_25.yaml] [--frames N] [--rounds R] [--width W --height H]
//              [--settle STEPS] [--png]
// Frames per second of the OSMesa renderer (llvmpipe without a GPU) on a scene, side by side:
//   matrix:   meshes preloaded once, one display matrix per object per frame (eq. 2.12);
//   auto:     as render_node draws: the matrix, and per vertex where the higher modes show;
//   reupload: every vertex transformed on the CPU and uploaded each frame (the thesis's foil).
// The two run in alternating rounds of N frames on the same scene state; the figures are the
// medians over the rounds and their ratio. With --png, the time to encode and write a frame
// as PNG is measured too. Prints one JSON object; exits non-zero only when it cannot run.
#include <CLI/CLI.hpp>
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <nlohmann/json.hpp>
#include <vector>

#include "physics/scene.h"
#include "physics/world.h"
#include "render_node/offline.h"
#include "render_node/renderer.h"

namespace {
using Clock = std::chrono::steady_clock;
double Median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0 : v[v.size() / 2];
}
}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "render_bench: frames per second of the off-screen renderer, preloaded meshes vs per-frame "
      "upload"};
  std::string scene_path = std::string(DSIM_SOURCE_DIR) + "/scenes/bench_25.yaml";
  int frames = 60, rounds = 5, width = 640, height = 480, settle = 200;
  bool png = false;
  app.add_option("--scene", scene_path, "scene file")->check(CLI::ExistingFile);
  app.add_option("--frames", frames, "frames per round")->check(CLI::PositiveNumber);
  app.add_option("--rounds", rounds, "alternating rounds per path")->check(CLI::PositiveNumber);
  app.add_option("--width", width, "image width")->check(CLI::Range(1, 8192));
  app.add_option("--height", height, "image height")->check(CLI::Range(1, 8192));
  app.add_option("--settle", settle,
                 "physics steps before rendering (objects in contact, deformed)")
      ->check(CLI::NonNegativeNumber);
  app.add_flag("--png", png, "also time PNG encoding and writing");
  CLI11_PARSE(app, argc, argv);
  try {
    namespace r = dsim::render;
    const dsim::SceneConfig scene = dsim::LoadSceneFile(scene_path);
    dsim::World world(scene);
    for (int k = 0; k < settle; ++k) world.Step();
    r::Frame frame;
    Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e300), hi = Eigen::Vector3d::Constant(-1e300);
    int triangles = 0;
    for (int i = 0; i < world.body_count(); ++i) {
      const dsim::Body& b = world.body(i);
      r::DrawObject d;
      d.model = b.model;
      d.p_WB = b.state.p_WB;
      d.q_WB = b.state.q_WB;
      d.modes = b.state.modes;
      d.color = r::PaletteColor(b.id);
      frame.objects.push_back(d);
      triangles += static_cast<int>(b.model->mesh().triangles.size());
      lo = lo.cwiseMin(b.state.p_WB - Eigen::Vector3d::Constant(b.model->bounding_radius()));
      hi = hi.cwiseMax(b.state.p_WB + Eigen::Vector3d::Constant(b.model->bounding_radius()));
    }
    r::RenderOptions o;
    o.width = width;
    o.height = height;
    o.floor = scene.has_floor;
    o.floor_height_m = scene.floor_height;
    o.camera = r::Camera::Framing(lo, hi, static_cast<double>(width) / height);
    r::Renderer renderer(o);
    // Three ways: the display matrix alone (meshes preloaded), the automatic choice that
    // render_node makes (per vertex only where the higher modes would show), every vertex
    // uploaded each frame. Warmed up first (llvmpipe compiles its shaders on first use).
    enum Way { kMatrix, kAuto, kReupload };
    auto set = [&](Way w) {
      renderer.SetReuploadEveryVertex(w == kReupload);
      renderer.SetPath(w == kMatrix ? r::DeformPath::kMatrix : r::DeformPath::kAuto);
    };
    for (Way w : {kMatrix, kAuto, kReupload}) {
      set(w);
      for (int f = 0; f < 10; ++f) renderer.Render(frame);
    }
    std::vector<double> fps[3];
    int per_vertex_objects = 0;
    for (int round = 0; round < rounds; ++round) {
      for (Way w : {kMatrix, kAuto, kReupload}) {
        set(w);
        const auto t0 = Clock::now();
        for (int f = 0; f < frames; ++f) renderer.Render(frame);
        const double s = std::chrono::duration<double>(Clock::now() - t0).count();
        fps[w].push_back(frames / s);
        if (w == kAuto) per_vertex_objects = renderer.stats().per_vertex_objects;
      }
    }
    const auto& matrix_fps = fps[kMatrix];
    const auto& reupload_fps = fps[kReupload];
    nlohmann::json j = {{"scene", scene_path},
                        {"objects", world.body_count()},
                        {"triangles", triangles},
                        {"width", width},
                        {"height", height},
                        {"frames_per_round", frames},
                        {"rounds", rounds},
                        {"matrix_fps_median", Median(matrix_fps)},
                        {"reupload_fps_median", Median(reupload_fps)},
                        {"auto_fps_median", Median(fps[kAuto])},
                        {"matrix_over_reupload", Median(matrix_fps) / Median(reupload_fps)},
                        {"matrix_fps", matrix_fps},
                        {"reupload_fps", reupload_fps},
                        {"per_vertex_objects_auto", per_vertex_objects}};
    if (png) {
      const std::string path =
          (std::filesystem::temp_directory_path() / "render_bench_frame.png").string();
      std::vector<double> ms;
      for (int f = 0; f < std::min(frames, 20); ++f) {
        const r::Image img = renderer.Capture();
        const auto t0 = Clock::now();
        r::WritePng(img, path);
        ms.push_back(std::chrono::duration<double, std::milli>(Clock::now() - t0).count());
      }
      std::filesystem::remove(path);
      j["png_write_ms_median"] = Median(ms);
    }
    std::cout << j.dump() << std::endl;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "render_bench: %s\n", e.what());
    return 1;
  }
  return 0;
}
