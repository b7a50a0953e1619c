// render_node --out DIR [--width W --height H] [--lead S] [--frames N] [--fps F] [--video F.mp4]
//             [--color-by owner|object] [--floor-height H | --no-floor] [camera flags] [--domain N]
// Renders the shared world off-screen (OSMesa) as it will be `--lead` seconds from now and
// writes numbered PNG frames and stats.json to DIR.
#include <CLI/CLI.hpp>
#include <string>

#include "dds/participant.h"
#include "dds/process.h"
#include "render_node/dds/render_node.h"
#include "render_node/render_flags.h"

int main(int argc, char** argv) {
  dsim::dds::Process process(
      "render_node", "render_node: off-screen rendering of the shared world at the predicted time");
  CLI::App& app = process.app();
  dsim::RenderNodeOptions o;
  dsim::render::PictureFlags picture;
  std::string color_by = "owner";
  bool no_floor = false;
  app.add_option("--out", o.out_dir, "directory for frame_000001.png, ... and stats.json")
      ->required();
  app.add_option("--lead", o.lead_s, "render the world this far ahead of now (s)")
      ->check(CLI::Range(0.0, 1.0));
  app.add_option("--frames", o.frames, "stop after this many frames")->check(CLI::PositiveNumber);
  app.add_option("--fps", o.fps, "frames per second of wall-clock time (of sim time with --sim-dt)")
      ->check(CLI::Range(0.001, 1000.0));
  app.add_option("--sim-dt", o.sim_dt,
                 "render on sim time: the world's step (its scene's dt, s); for replays")
      ->check(CLI::Range(1e-6, 10.0));
  app.add_option("--video", o.video_path,
                 "assemble the frames into this video with ffmpeg (when installed)");
  app.add_option("--color-by", color_by, "colour objects by owning node or by object id")
      ->check(CLI::IsMember({"owner", "object"}));
  app.add_option("--floor-height", o.render.floor_height_m, "height of the floor (m)");
  app.add_flag("--no-floor", no_floor, "draw no floor");
  picture.Add(app);
  if (const auto rc = process.Parse(argc, argv, "render_node")) return *rc;
  return process.Run(
      [&] {
        picture.Apply(&o.render);
        o.camera_given = picture.camera_given();
        o.render.floor = !no_floor;
        o.color_by_owner = color_by == "owner";
        o.domain = process.flags().domain;
        o.qos_file = process.flags().qos;
        const dsim::dds::DiscoveryOptions discovery = process.flags().discovery();
        o.peers = discovery.peers;
        o.discovery_server = discovery.discovery_server;
        o.identity_dir = discovery.identity_dir;
        dsim::RenderNode node(o);
        const dsim::dds::StopSignals signals;  // from here until Run returns, as the node can stop
        const dsim::dds::StopForwarder forward([&] { node.Stop(); });
        return node.Run();
      },
      dsim::dds::FailureIf<dsim::dds::DdsError>);
}
