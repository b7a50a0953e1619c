#pragma once
// The render_node process as a class (configure in the constructor, Run(), Stop()).
//
// Subscribes to ObjectSpec (each object's model, built once per distinct description),
// ModalState (the latest state of every object, in claim order: wire::RemoteWorld) and
// PredictedPose (the tracked sensors), and renders the shared world as it will be when the
// frame is seen: each object's latest state extrapolated from its source timestamp to render
// time + lead (ballistic, modes held; at most kMaxExtrapolationS), each sensor's prediction
// closest to the lead, moved by its predicted velocity to the same instant. Frames are written
// as OUT/frame_000001.png, ... at --fps frames per second of wall-clock time; a frame that ends
// after the next one is due is late (counted; the schedule is kept); with sim_dt the frames
// are on sim time instead (RenderNodeOptions::sim_dt). At the end OUT/stats.json
// holds frames, fps, frame time p50/p99, late frames and what was rejected from the wire.
//
// Everything from the network is validated (wire::FromObjectSpec, FromModalState, finite and
// unit-quaternion PredictedPoses): a bad sample is dropped, counted per kind and logged once.
#include <cstdint>
#include <memory>
#include <string>

#include "render_node/renderer.h"

namespace dsim {

struct RenderNodeOptions {
  std::string out_dir;
  render::RenderOptions render;  // size, camera, floor
  bool camera_given = false;     // else the objects seen at the first frame are framed
  double lead_s = 1.0 / 30;      // render the world this far ahead of now
  int64_t frames = -1;           // stop after this many frames (-1: until stopped)
  double fps = 30;               // frames per second of wall-clock time (of sim time with sim_dt)
  // > 0: render on sim time, for replays (dsim replay) and reproducible pictures: frame n
  // shows the world at sim time (n - 1) / fps, i.e. step round((n - 1) / (fps * sim_dt)) of a
  // world whose step is sim_dt (its scene's dt), drawn once every object has been published
  // up to that step, each from its state of the greatest step not after it. The same states
  // then give the same frames however fast they came. Sensor markers stay on wall-clock time.
  double sim_dt = 0;
  bool color_by_owner = true;  // else by object id
  std::string video_path;      // assemble the frames with ffmpeg when it is present
  int domain = 0;
  std::string qos_file;
  std::vector<std::string> peers;
  std::string discovery_server;
  std::string identity_dir;  // DDS Security identity (dds::IdentityDir); empty: not secured
};

class RenderNode {
 public:
  // Validates the options, creates the output directory, the renderer and the DDS entities.
  // Throws std::invalid_argument, render::RenderError or dds::DdsError.
  explicit RenderNode(const RenderNodeOptions& options);
  ~RenderNode();
  RenderNode(const RenderNode&) = delete;
  RenderNode& operator=(const RenderNode&) = delete;

  // Renders until --frames or Stop(); writes stats.json (and the video). Returns the exit code.
  int Run();
  void Stop();  // thread- and signal-safe

  static constexpr double kMaxExtrapolationS = 0.5;
  // On sim time, the longest wait for every object to reach a frame's step; then the frame is
  // drawn with what there is (counted as incomplete: an owner died, or the stream ended).
  static constexpr double kSimWaitS = 2.0;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace dsim
