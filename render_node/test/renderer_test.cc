// What a rendered image must show, not exact pixels: silhouettes where the camera model puts
// them, deformations and rotations visible in their shape, floor and sky only in an empty world.
#include "render_node/renderer.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <Eigen/QR>
#include <cmath>
#include <filesystem>
#include <set>

#include "physics/hex27_element.h"
#include "physics/object_model.h"
#include "test/support/expect_throws.h"

namespace dsim::render {
namespace {

constexpr double kPi = 3.14159265358979323846;

std::shared_ptr<const ObjectModel> Model(Eigen::Vector3d size, double e = 1.0, int modes = 75,
                                         int vertices = 482) {
  ObjectDescription d;
  d.id = 1;
  d.shape.size = size;
  d.shape.e1 = e;
  d.shape.e2 = e;
  d.modes = modes;
  d.mesh_vertices = vertices;
  return std::make_shared<ObjectModel>(d);
}

// Modal amplitudes whose nodal displacements are U_n = f(x_n) at the element's nodes x_n
// (least squares over all kept modes; exact when every non-rigid mode is kept and f has no
// rigid part).
template <typename F>
Eigen::VectorXd AmplitudesFor(const ObjectModel& m, F f) {
  Eigen::VectorXd U(81);
  for (int n = 0; n < Hex27Element::kNodes; ++n) {
    const Eigen::Vector3d x =
        Hex27Element::NodeNaturalCoordinates(n).cwiseProduct(m.element_half_extents());
    U.segment<3>(3 * n) = f(x);
  }
  return m.node_modes().colPivHouseholderQr().solve(U);
}

// Orthographic view along +y (x to the right, z up), `height_m` of world in the image height.
Camera FrontOrtho(double height_m) {
  Camera c;
  c.eye = {0, -5, 0};
  c.target = {0, 0, 0};
  c.up = {0, 0, 1};
  c.ortho_height_m = height_m;
  return c;
}

RenderOptions NoFloor(const Camera& c) {
  RenderOptions o;
  o.camera = c;
  o.floor = false;
  return o;
}

bool IsSky(const std::array<uint8_t, 4>& p) {
  return std::abs(p[0] - kSkyRgb[0]) <= 1 && std::abs(p[1] - kSkyRgb[1]) <= 1 &&
         std::abs(p[2] - kSkyRgb[2]) <= 1;
}

struct Silhouette {
  int count = 0;
  int min_x = 1 << 30, max_x = -1, min_y = 1 << 30, max_y = -1;
  double cx = 0, cy = 0;  // centroid (pixels)
  double principal_angle_deg =
      0;  // of the pixel distribution, from the image x axis, counter-clockwise
  std::vector<bool> mask;
  int width() const { return max_x - min_x + 1; }
  int height() const { return max_y - min_y + 1; }
};

Silhouette Measure(const Image& img) {
  Silhouette s;
  s.mask.assign(static_cast<size_t>(img.width) * img.height, false);
  double sxx = 0, syy = 0, sxy = 0;
  for (int y = 0; y < img.height; ++y) {
    for (int x = 0; x < img.width; ++x) {
      if (IsSky(img.at(x, y))) continue;
      s.mask[static_cast<size_t>(y) * img.width + x] = true;
      ++s.count;
      s.min_x = std::min(s.min_x, x);
      s.max_x = std::max(s.max_x, x);
      s.min_y = std::min(s.min_y, y);
      s.max_y = std::max(s.max_y, y);
      s.cx += x + 0.5;
      s.cy += y + 0.5;
    }
  }
  if (s.count == 0) return s;
  s.cx /= s.count;
  s.cy /= s.count;
  for (int y = 0; y < img.height; ++y) {
    for (int x = 0; x < img.width; ++x) {
      if (!s.mask[static_cast<size_t>(y) * img.width + x]) continue;
      const double dx = x + 0.5 - s.cx, dy = -(y + 0.5 - s.cy);  // image y grows downwards
      sxx += dx * dx;
      syy += dy * dy;
      sxy += dx * dy;
    }
  }
  s.principal_angle_deg = 0.5 * std::atan2(2 * sxy, sxx - syy) * 180 / kPi;
  return s;
}

Image Draw(const RenderOptions& o, const std::vector<DrawObject>& objects,
           RenderStats* stats = nullptr) {
  Renderer r(o);
  Frame f;
  f.objects = objects;
  r.Render(f);
  if (stats) *stats = r.stats();
  return r.Capture();
}

DrawObject At(std::shared_ptr<const ObjectModel> m, Eigen::Vector3d p,
              Eigen::Quaterniond q = Eigen::Quaterniond::Identity()) {
  DrawObject d;
  d.model = std::move(m);
  d.p_WB = p;
  d.q_WB = q;
  d.modes = Eigen::VectorXd::Zero(d.model->mode_count());
  return d;
}

// 480 px for 1.2 m: 400 px per metre.
constexpr double kPxPerM = 480 / 1.2;

TEST(Renderer, ObjectInFrontOfTheCameraCoversTheExpectedRegion) {
  const auto ball = Model({0.2, 0.2, 0.2});
  const Silhouette s = Measure(Draw(NoFloor(FrontOrtho(1.2)), {At(ball, {0, 0, 0})}));
  // Centred, 2 r across: the mesh's polygon lies inside the sphere by at most r (1 - cos(pi / 20)).
  EXPECT_NEAR(s.cx, 320, 0.5);
  EXPECT_NEAR(s.cy, 240, 0.5);
  EXPECT_LE(s.width(), 2 * 0.2 * kPxPerM + 1);
  EXPECT_GE(s.width(), 2 * 0.2 * kPxPerM * std::cos(kPi / 20) - 1);
  EXPECT_NEAR(s.count, kPi * std::pow(0.2 * kPxPerM, 2), 0.03 * s.count);

  // Perspective: an object at x = 0.5 m, 3 m in front of the eye, appears f * 0.5 / 3 pixels
  // right of the centre, f = (h / 2) / tan(fov / 2).
  Camera c;
  c.eye = {0, -3, 0};
  c.target = {0, 0, 0};
  c.fov_y_deg = 40;
  const Silhouette p = Measure(Draw(NoFloor(c), {At(Model({0.05, 0.05, 0.05}), {0.5, 0, 0.2})}));
  const double f = 240 / std::tan(20 * kPi / 180);
  EXPECT_NEAR(p.cx, 320 + f * 0.5 / 3, 1.0);
  EXPECT_NEAR(p.cy, 240 - f * 0.2 / 3, 1.0);
}

TEST(Renderer, StretchThroughModalAmplitudesWidensTheSilhouette1Point5Times) {
  const auto ball = Model({0.2, 0.2, 0.2});
  DrawObject rest = At(ball, {0, 0, 0});
  DrawObject stretched = rest;
  stretched.modes = AmplitudesFor(
      *ball, [](const Eigen::Vector3d& x) { return Eigen::Vector3d(0.5 * x.x(), 0, 0); });
  double nonaffine = 1;
  const Eigen::Matrix4d M =
      DisplayMatrix(*ball, stretched.p_WB, stretched.q_WB, stretched.modes, &nonaffine);
  EXPECT_NEAR(M(0, 0), 1.5, 1e-9);
  EXPECT_NEAR(M(1, 1), 1.0, 1e-9);
  EXPECT_LT(nonaffine, 1e-9);
  const Silhouette a = Measure(Draw(NoFloor(FrontOrtho(1.2)), {rest}));
  const Silhouette b = Measure(Draw(NoFloor(FrontOrtho(1.2)), {stretched}));
  EXPECT_NEAR(b.width(), 1.5 * a.width(), 1.0);
  EXPECT_NEAR(b.height(), a.height(), 1.0);
}

TEST(Renderer, RotatedObjectsSilhouetteRotates) {
  const auto rod = Model({0.3, 0.06, 0.06}, 0.5, 12);
  const Silhouette flat = Measure(Draw(NoFloor(FrontOrtho(1.2)), {At(rod, {0, 0, 0})}));
  EXPECT_NEAR(flat.principal_angle_deg, 0, 0.5);
  EXPECT_GT(flat.width(), 3 * flat.height());
  for (double deg : {30.0, 90.0}) {
    // A rotation by -deg about +y (the view direction) turns x towards +z: counter-clockwise.
    const Eigen::Quaterniond q(Eigen::AngleAxisd(-deg * kPi / 180, Eigen::Vector3d::UnitY()));
    const Silhouette s = Measure(Draw(NoFloor(FrontOrtho(1.2)), {At(rod, {0, 0, 0}, q)}));
    const double angle =
        s.principal_angle_deg < -45 ? s.principal_angle_deg + 180 : s.principal_angle_deg;
    EXPECT_NEAR(angle, deg, 1.0) << deg;
    EXPECT_NEAR(s.count, flat.count, 0.02 * flat.count) << deg;
  }
}

TEST(Renderer, EmptySceneRendersOnlyFloorAndSky) {
  RenderOptions o;  // default camera, floor on
  const Image img = Draw(o, {});
  std::set<std::array<uint8_t, 3>> colours;
  int sky_top = 0, sky_bottom = 0;
  for (int y = 0; y < img.height; ++y) {
    for (int x = 0; x < img.width; ++x) {
      const auto p = img.at(x, y);
      colours.insert({p[0], p[1], p[2]});
      if (IsSky(p)) (y < img.height / 2 ? sky_top : sky_bottom)++;
    }
  }
  // The sky and the floor's two checker colours (flat, lit alike), nothing else.
  EXPECT_EQ(colours.size(), 3u);
  EXPECT_GT(sky_top, 0);
  EXPECT_EQ(sky_bottom, 0);  // looking down at the floor, the lower half is all floor
}

TEST(Renderer, MatrixAndPerVertexPathsAgreeForAffineDeformations) {
  const auto ball = Model({0.2, 0.15, 0.25});
  DrawObject d =
      At(ball, {0.05, 0, -0.02},
         Eigen::Quaterniond(Eigen::AngleAxisd(0.4, Eigen::Vector3d(1, 2, 3).normalized())));
  // Stretches along the body axes (the body is rotated): a field the kept modes hold exactly.
  d.modes = AmplitudesFor(*ball, [](const Eigen::Vector3d& x) {
    return Eigen::Vector3d(0.3 * x.x(), -0.1 * x.y(), 0.15 * x.z());
  });
  double nonaffine = 1;
  DisplayMatrix(*ball, d.p_WB, d.q_WB, d.modes, &nonaffine);
  ASSERT_LT(nonaffine, 1e-9);
  RenderOptions o = NoFloor(FrontOrtho(1.2));
  o.path = DeformPath::kMatrix;
  RenderStats matrix_stats, vertex_stats;
  const Silhouette a = Measure(Draw(o, {d}, &matrix_stats));
  o.path = DeformPath::kPerVertex;
  const Silhouette b = Measure(Draw(o, {d}, &vertex_stats));
  EXPECT_EQ(matrix_stats.per_vertex_objects, 0);
  EXPECT_EQ(vertex_stats.per_vertex_objects, 1);
  int differ = 0;
  for (size_t k = 0; k < a.mask.size(); ++k) differ += a.mask[k] != b.mask[k];
  // Only pixels whose centre lies within rounding of an edge may differ.
  EXPECT_LE(differ, 0.002 * a.count) << differ << " of " << a.count;
  EXPECT_GT(a.count, 10000);
}

TEST(Renderer, BentObjectIsDrawnBentPerVertex) {
  // A bar along z (the axis the surface mesh resolves in rings), bent in x: u_x = kappa z^2.
  const auto bar = Model({0.08, 0.08, 0.3}, 1.0, 75);
  const double kappa = 1.5;  // 1/m
  DrawObject d = At(bar, {0, 0, 0});
  d.modes = AmplitudesFor(
      *bar, [&](const Eigen::Vector3d& x) { return Eigen::Vector3d(kappa * x.z() * x.z(), 0, 0); });
  double nonaffine = 0;
  DisplayMatrix(*bar, d.p_WB, d.q_WB, d.modes, &nonaffine);
  ASSERT_GT(nonaffine, 0.01);
  RenderStats stats;
  const Image bent = Draw(NoFloor(FrontOrtho(1.2)), {d}, &stats);
  EXPECT_EQ(stats.per_vertex_objects, 1);  // the automatic path
  RenderOptions o = NoFloor(FrontOrtho(1.2));
  o.path = DeformPath::kMatrix;
  const Image flat = Draw(o, {d});
  // Horizontal centre of the silhouette in the image row of height z (m).
  auto row_centre = [](const Image& im, double z_m) {
    const int y = static_cast<int>(std::lround(240 - z_m * kPxPerM));
    int lo = -1, hi = -1;
    for (int x = 0; x < im.width; ++x) {
      if (IsSky(im.at(x, y))) continue;
      if (lo < 0) lo = x;
      hi = x;
    }
    return 0.5 * (lo + hi);
  };
  // A row's centre is the mean of its left and right edges, the surface points (-+w(z), 0, z)
  // moved by the model's own displacement field (the amplitudes hold the bending up to its
  // rigid part, so it is not exactly kappa z^2): the rows at z = +-0.2 m are shifted from
  // the one at z = 0 by the difference of those means.
  DeformationField field;
  bar->ComputeField(d.modes, &field);
  const auto centre_m = [&](double z) {
    const double w = 0.08 * std::sqrt(1 - (z / 0.3) * (z / 0.3));
    return 0.5 * (bar->Displacement(field, Eigen::Vector3d(-w, 0, z)).x() +
                  bar->Displacement(field, Eigen::Vector3d(w, 0, z)).x());
  };
  const double expected_px = (0.5 * (centre_m(0.2) + centre_m(-0.2)) - centre_m(0)) * kPxPerM;
  ASSERT_GT(expected_px, 10);
  const double shift_px =
      0.5 * (row_centre(bent, 0.2) + row_centre(bent, -0.2)) - row_centre(bent, 0.0);
  EXPECT_NEAR(shift_px, expected_px, 2.0);
  // The matrix alone (the affine part) cannot show it: there the rows stay aligned.
  const double flat_shift_px =
      0.5 * (row_centre(flat, 0.2) + row_centre(flat, -0.2)) - row_centre(flat, 0.0);
  EXPECT_NEAR(flat_shift_px, 0.0, 1.0);
}

TEST(Renderer, MarkerAppearsAtItsPose) {
  Renderer r(NoFloor(FrontOrtho(1.2)));
  Frame f;
  Marker m;
  m.p_W = {-0.3, 0, 0.2};
  m.size_m = 0.05;
  m.has_orientation = true;
  f.markers.push_back(m);
  r.Render(f);
  const Silhouette s = Measure(r.Capture());
  EXPECT_NEAR(s.cx, 320 - 0.3 * kPxPerM, 1.0);
  EXPECT_NEAR(s.cy, 240 - 0.2 * kPxPerM, 1.0);
  EXPECT_NEAR(s.width(), 2 * 0.05 * kPxPerM, 1.5);  // a stick along its x axis
  EXPECT_NEAR(s.height(), 2 * 0.01 * kPxPerM, 1.5);
}

TEST(Renderer, MeshesAreUploadedOncePerModel) {
  const auto a = Model({0.1, 0.1, 0.1}, 1.0, 12, 182);
  Renderer r(NoFloor(FrontOrtho(1.2)));
  Frame f;
  f.objects = {At(a, {-0.2, 0, 0}), At(a, {0.2, 0, 0})};
  for (int k = 0; k < 3; ++k) r.Render(f);
  EXPECT_EQ(r.stats().meshes_uploaded, 1);
  EXPECT_EQ(r.stats().vertices_uploaded, 0);
  r.SetReuploadEveryVertex(true);
  r.Render(f);
  EXPECT_EQ(r.stats().vertices_uploaded, 2 * a->vertex_count());
}

TEST(Renderer, RejectsBadSizesCamerasAndModeCounts) {
  RenderOptions o;
  o.width = 0;
  DSIM_EXPECT_THROWS_MESSAGE(
      Renderer{o}, RenderError,
      R"(image size 0x\d+ is out of range; width and height must be in 1\.\.8192)");
  Camera c;
  c.eye = c.target;
  DSIM_EXPECT_THROWS_MESSAGE(ValidateCamera(c), RenderError,
                             "the eye is on the target; move one of them");
  c = Camera();
  c.up = (c.target - c.eye);
  DSIM_EXPECT_THROWS_MESSAGE(ValidateCamera(c), RenderError,
                             "up must not be zero or along the view direction");
  Renderer r(NoFloor(FrontOrtho(1.2)));
  Frame f;
  f.objects.push_back(At(Model({0.1, 0.1, 0.1}, 1.0, 12, 182), {0, 0, 0}));
  f.objects[0].modes = Eigen::VectorXd::Zero(5);
  DSIM_EXPECT_THROWS_MESSAGE(r.Render(f), RenderError, "5 modal amplitudes has 12 modes");
}

TEST(Png, RoundTripsAndNamesTheFileOnError) {
  Image img;
  img.width = 3;
  img.height = 2;
  for (int k = 0; k < 24; ++k) img.rgba.push_back(static_cast<uint8_t>(k * 10));
  const std::string path =
      (std::filesystem::temp_directory_path() / ("dsim_png_" + std::to_string(getpid()) + ".png"))
          .string();
  WritePng(img, path);
  const Image back = ReadPng(path);
  EXPECT_EQ(back.width, 3);
  EXPECT_EQ(back.height, 2);
  EXPECT_EQ(back.rgba, img.rgba);
  std::filesystem::remove(path);
  DSIM_EXPECT_THROWS_MESSAGE(WritePng(img, "/nonexistent/dir/x.png"), RenderError,
                             R"(^cannot write /nonexistent/dir/x\.png: )");
  DSIM_EXPECT_THROWS_MESSAGE(ReadPng(path), RenderError,
                             R"(^cannot read .*dsim_png_[0-9]+\.png: )");
}

}  // namespace
}  // namespace dsim::render
