#pragma once
// Off-screen rendering of the shared world with OSMesa (thesis section 2.2.3).
//
// Each object's undeformed surface mesh is uploaded once per model (a static vertex buffer);
// per frame only its 4x4 matrix changes. The matrix draws the rigid motion and the affine part
// of the modal deformation together (eq. 2.12):
//   X = R_WB ((I + A) r + c) + p_WB,   M = [R_WB (I + A) | R_WB c + p_WB],
// where A, c are the least-squares affine fit of the modal displacement u(r) (ObjectModel).
// Higher modes that no 4x4 matrix expresses (bending, twisting) are applied per vertex on
// the CPU, X = R_WB (r + u(r)) + p_WB with normals recomputed from the deformed triangles,
// for the objects whose non-affine displacement would show (a fraction of a pixel at their
// distance): a bent object looks bent.
//
// Units: metres, world frame W (z up), quaternions w x y z. Images are RGBA, 8 bits per
// channel, top row first. The renderer owns an OSMesa context (llvmpipe on a machine
// without a GPU); all calls on one renderer come from one thread. Bad input (sizes, a
// degenerate camera) throws RenderError with a message that says what to change.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <cstdint>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace dsim {
class ObjectModel;
}

namespace dsim::render {

class RenderError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct Image {
  int width = 0;
  int height = 0;
  std::vector<uint8_t> rgba;  // width * height * 4, top row first

  std::array<uint8_t, 4> at(int x, int y) const {
    const size_t k = (static_cast<size_t>(y) * width + x) * 4;
    return {rgba[k], rgba[k + 1], rgba[k + 2], rgba[k + 3]};
  }
};

// PNG files through libpng. Throw RenderError naming the file on failure.
void WritePng(const Image& image, const std::string& path);
Image ReadPng(const std::string& path);

struct Camera {
  Eigen::Vector3d eye{2.2, -3.2, 1.8};    // m, W
  Eigen::Vector3d target{0.0, 0.0, 0.3};  // m, W: the point at the image centre
  Eigen::Vector3d up{0.0, 0.0, 1.0};      // W
  double fov_y_deg = 40.0;                // perspective: vertical field of view
  double ortho_height_m = 0.0;            // > 0: orthographic, the view's height (m)
  double near_m = 0.02, far_m = 200.0;

  // A camera that sees the boxes [lo, hi] whole from the default direction.
  static Camera Framing(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi, double aspect);
};

// Throws RenderError naming the field for a camera that cannot be rendered (eye on the
// target, up along the view, non-finite values, bad clip planes or field of view).
void ValidateCamera(const Camera& camera);

struct Color {
  float r = 0.8f, g = 0.8f, b = 0.8f;
};
// A palette of well-separated colours: for object ids or node ids.
Color PaletteColor(int k);

// Where higher modes are drawn: automatically per vertex where the non-affine part of the
// displacement exceeds RenderOptions::nonaffine_tolerance_px, always by the matrix alone
// (affine part only), or always per vertex.
enum class DeformPath { kAuto, kMatrix, kPerVertex };

struct RenderOptions {
  int width = 640;
  int height = 480;
  Camera camera;
  bool floor = true;
  double floor_height_m = 0.0;
  double floor_half_extent_m = 10.0;  // the floor is a checkerboard square of this half size
  DeformPath path = DeformPath::kAuto;
  // Non-affine displacement (an upper bound over the element) below which the matrix path
  // draws the object exactly enough, in pixels at the object's distance from the camera: a
  // quarter pixel cannot be seen, so the per-vertex work is spent only where it shows.
  double nonaffine_tolerance_px = 0.25;
  // The thesis's foil: every vertex of every object transformed on the CPU and uploaded each
  // frame instead of one matrix per object (for the benchmark that measures the difference).
  bool reupload_every_vertex = false;
};

// One object to draw: its model (uploaded on first sight, kept while the renderer lives) and
// its state.
struct DrawObject {
  std::shared_ptr<const ObjectModel> model;
  Eigen::Vector3d p_WB = Eigen::Vector3d::Zero();
  Eigen::Quaterniond q_WB = Eigen::Quaterniond::Identity();
  Eigen::VectorXd modes;  // size model->mode_count() (missing entries are 0)
  Color color;
};

// A tracked sensor at its predicted pose: a small stick along its x axis (a cube when it has
// no orientation).
struct Marker {
  Eigen::Vector3d p_W = Eigen::Vector3d::Zero();
  Eigen::Quaterniond q_W = Eigen::Quaterniond::Identity();
  bool has_orientation = false;
  double size_m = 0.04;
  Color color{1.0f, 0.85f, 0.1f};
};

struct Frame {
  std::vector<DrawObject> objects;
  std::vector<Marker> markers;
};

struct RenderStats {
  int64_t meshes_uploaded = 0;    // static meshes uploaded since construction
  int64_t vertices_uploaded = 0;  // vertices uploaded in the last frame
  int per_vertex_objects = 0;     // objects drawn per vertex in the last frame
};

// The colour the renderer clears to (the sky), and the floor's two checker colours before
// lighting: exposed so that tests can tell sky, floor and objects apart.
inline constexpr std::array<uint8_t, 3> kSkyRgb{153, 191, 235};

class Renderer {
 public:
  explicit Renderer(const RenderOptions& options);
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  const RenderOptions& options() const { return options_; }
  void SetCamera(const Camera& camera);
  void SetPath(DeformPath path) { options_.path = path; }
  void SetReuploadEveryVertex(bool on) { options_.reupload_every_vertex = on; }

  // Draws the frame into the off-screen buffer (finished when it returns).
  void Render(const Frame& frame);
  // The last rendered frame.
  Image Capture() const;
  const RenderStats& stats() const { return stats_; }

 private:
  struct Impl;
  RenderOptions options_;
  RenderStats stats_;
  std::unique_ptr<Impl> impl_;
};

// The display matrix of eq. 2.12 for a state (column-major 4x4, as OpenGL takes it): rigid
// motion times the affine part of the deformation. Exposed for tests.
Eigen::Matrix4d DisplayMatrix(const ObjectModel& model, const Eigen::Vector3d& p_WB,
                              const Eigen::Quaterniond& q_WB, const Eigen::VectorXd& modes,
                              double* nonaffine_bound_m = nullptr);

}  // namespace dsim::render
