// render_node --out DIR [--width W --height H] [--lead S] [--frames N] [--fps F] [--video F.mp4]
//             [--color-by owner|object] [--floor-height H | --no-floor] [camera flags] [--domain N]
// Renders the shared world off-screen (OSMesa) as it will be `--lead` seconds from now and
// writes numbered PNG frames and stats.json to DIR.
#include <csignal>
#include <cstdio>

#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

#include "render_node/dds/render_node.h"
#include "render_node/render_flags.h"
#include "sim_node/dds/process_flags.h"

namespace {
dsim::RenderNode* g_node = nullptr;
extern "C" void OnSignal(int) {
  if (g_node) g_node->Stop();
}
}  // namespace

int main(int argc, char** argv) {
  spdlog::set_default_logger(spdlog::stderr_color_mt("render_node"));
  CLI::App app{"render_node: off-screen rendering of the shared world at the predicted time"};
  dsim::RenderNodeOptions o;
  dsim::render::PictureFlags picture;
  std::string color_by = "owner";
  bool no_floor = false;
  app.add_option("--out", o.out_dir, "directory for frame_000001.png, ... and stats.json")->required();
  app.add_option("--lead", o.lead_s, "render the world this far ahead of now (s)")->check(CLI::Range(0.0, 1.0));
  app.add_option("--frames", o.frames, "stop after this many frames")->check(CLI::PositiveNumber);
  app.add_option("--fps", o.fps, "frames per second of wall-clock time (of sim time with --sim-dt)")
      ->check(CLI::Range(0.001, 1000.0));
  app.add_option("--sim-dt", o.sim_dt, "render on sim time: the world's step (its scene's dt, s); for replays")
      ->check(CLI::Range(1e-6, 10.0));
  app.add_option("--video", o.video_path, "assemble the frames into this video with ffmpeg (when installed)");
  app.add_option("--color-by", color_by, "colour objects by owning node or by object id")
      ->check(CLI::IsMember({"owner", "object"}));
  app.add_option("--floor-height", o.render.floor_height_m, "height of the floor (m)");
  app.add_flag("--no-floor", no_floor, "draw no floor");
  picture.Add(app);
  dsim::dds::ProcessFlags dds_flags;
  dsim::dds::AddProcessFlags(app, dds_flags);
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::fprintf(stderr, "render_node: %s (see --help)\n", e.what());
    return 2;
  }
  if (const std::string refusal = dsim::dds::UseSecurity(dds_flags, "render_node", "render_node"); !refusal.empty()) {
    std::fprintf(stderr, "%s\n", refusal.c_str());
    return 2;
  }
  try {
    picture.Apply(&o.render);
    o.camera_given = picture.camera_given();
    o.render.floor = !no_floor;
    o.color_by_owner = color_by == "owner";
    o.domain = dds_flags.domain;
    o.qos_file = dds_flags.qos;
    const auto discovery = dds_flags.discovery();
    o.peers = discovery.peers;
    o.discovery_server = discovery.discovery_server;
    o.identity_dir = discovery.identity_dir;
    dsim::RenderNode node(o);
    g_node = &node;
    std::signal(SIGINT, OnSignal);
    std::signal(SIGTERM, OnSignal);
    const int rc = node.Run();
    std::signal(SIGINT, SIG_DFL);
    std::signal(SIGTERM, SIG_DFL);
    g_node = nullptr;
    return rc;
  } catch (const dsim::dds::DdsError& e) {
    std::fprintf(stderr, "render_node: %s\n", e.what());
    return 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "render_node: %s\n", e.what());
    return 2;
  }
}
