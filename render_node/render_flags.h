#pragma once
// The picture flags shared by render_node and `dsim render`: size, camera, floor. For the
// project's own mains (needs CLI11).
#include <CLI/CLI.hpp>
#include <string>
#include <vector>

#include "render_node/renderer.h"

namespace dsim::render {

struct PictureFlags {
  int width = 640;
  int height = 480;
  std::vector<double> eye, target;  // empty: framed automatically
  double fov_deg = 40;
  double ortho_height = 0;
  std::string path = "auto";

  void Add(CLI::App& app) {
    app.add_option("--width", width, "image width (pixels)")->check(CLI::Range(1, 8192));
    app.add_option("--height", height, "image height (pixels)")->check(CLI::Range(1, 8192));
    app.add_option("--camera-eye", eye, "camera position x,y,z (m); default: framed on the objects")
        ->delimiter(',')
        ->expected(3);
    app.add_option("--camera-target", target, "the point the camera looks at x,y,z (m)")
        ->delimiter(',')
        ->expected(3);
    app.add_option("--fov", fov_deg, "vertical field of view (degrees)")
        ->check(CLI::Range(1.0, 170.0));
    app.add_option("--ortho-height", ortho_height,
                   "orthographic view of this height (m) instead of perspective")
        ->check(CLI::NonNegativeNumber);
    app.add_option("--deform", path,
                   "higher modes: auto (per vertex where visible), matrix (affine only), vertex")
        ->check(CLI::IsMember({"auto", "matrix", "vertex"}));
  }

  bool camera_given() const { return !eye.empty() || !target.empty(); }

  // Fills size, camera and path; throws RenderError for an unusable camera.
  void Apply(RenderOptions* o) const {
    o->width = width;
    o->height = height;
    if (eye.size() == 3) o->camera.eye = {eye[0], eye[1], eye[2]};
    if (target.size() == 3) o->camera.target = {target[0], target[1], target[2]};
    o->camera.fov_y_deg = fov_deg;
    o->camera.ortho_height_m = ortho_height;
    o->path = path == "matrix"   ? DeformPath::kMatrix
              : path == "vertex" ? DeformPath::kPerVertex
                                 : DeformPath::kAuto;
    ValidateCamera(o->camera);
  }
};

}  // namespace dsim::render
