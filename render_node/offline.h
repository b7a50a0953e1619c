#pragma once
// `dsim render`: frames of a reference run (the states file of `dsim run --out`), one per
// 1/F s of sim time, drawn exactly as render_node draws a live world.
//
// Frame k shows the latest state at or before t_0 + k / F (t_0 the first state's time), for
// every k with t_0 + k / F <= the last state's time; frames are written as
// OUT/frame_000001.png, ... Objects are coloured by id (PaletteColor(id)).
#include <string>

#include "render_node/renderer.h"

namespace dsim::render {

struct OfflineOptions {
  std::string states_path;
  std::string scene_path;
  std::string out_dir;
  double fps = 30.0;              // frames per second of sim time
  RenderOptions render;           // size, camera, floor (the floor height is the scene's)
  bool camera_from_scene = true;  // frame the scene's objects with the default camera
};

struct OfflineResult {
  int frames = 0;
  double first_t = 0, last_t = 0;  // sim time of the states file (s)
  double wall_s = 0;
  double frame_time_p50_ms = 0, frame_time_p99_ms = 0;  // render + PNG write
};

// Throws std::invalid_argument (or SceneError) with the file and line for a bad
// scene, states file (malformed JSON, unknown object ids, wrong mode counts, non-finite
// values, time going backwards) or output directory, RenderError when rendering fails;
// frames already written stay.
OfflineResult RenderStatesFile(const OfflineOptions& options);

// The frame file name of docs/file_formats.md (render_node): frame_000001.png for k = 1.
std::string FrameName(int k);

}  // namespace dsim::render
