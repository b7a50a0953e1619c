#include "physics/superquadric.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <set>
#include <utility>

#include "test/support/expect_throws.h"

namespace dsim {
namespace {

constexpr double kPi = 3.14159265358979323846;

std::vector<SuperquadricShape> Shapes() {
  std::vector<SuperquadricShape> out;
  for (auto [e1, e2] : {std::pair{1.0, 1.0},
                        {0.5, 0.5},
                        {0.3, 1.0},
                        {1.0, 0.3},
                        {1.5, 1.8},
                        {2.0, 2.0},
                        {0.1, 0.1}}) {
    SuperquadricShape s;
    s.size = Eigen::Vector3d(0.1, 0.15, 0.22);
    s.e1 = e1;
    s.e2 = e2;
    out.push_back(s);
  }
  return out;
}

TEST(Superquadric, InsideOutsideOnSurfaceInsideAndOutside) {
  for (const auto& s : Shapes()) {
    const SurfaceMesh mesh = SampleSuperquadric(s, 182);
    for (const auto& v : mesh.vertices) {
      EXPECT_NEAR(InsideOutside(s, v), 1.0, 1e-12) << s.e1 << " " << s.e2;
      EXPECT_LT(InsideOutside(s, 0.9 * v), 1.0);
      EXPECT_GT(InsideOutside(s, 1.1 * v), 1.0);
      EXPECT_NEAR(RadialInsideOutside(s, 0.7 * v, nullptr), 0.7, 1e-12);  // degree-1 homogeneous
    }
  }
}

TEST(Superquadric, GradientMatchesFiniteDifferences) {
  for (const auto& s : Shapes()) {
    if (s.e1 < 0.3 || s.e2 < 0.3) continue;  // very boxy shapes have kinks near edges
    const Eigen::Vector3d r(0.031, -0.047, 0.09);
    Eigen::Vector3d g;
    RadialInsideOutside(s, r, &g);
    const double h = 1e-7;
    for (int i = 0; i < 3; ++i) {
      const Eigen::Vector3d d = Eigen::Vector3d::Unit(i) * h;
      const double fd =
          (RadialInsideOutside(s, r + d, nullptr) - RadialInsideOutside(s, r - d, nullptr)) /
          (2 * h);
      EXPECT_NEAR(g(i), fd, 1e-6 * g.norm()) << s.e1 << " " << s.e2 << " axis " << i;
    }
  }
}

TEST(Superquadric, LipschitzBoundHolds) {
  for (const auto& s : Shapes()) {
    const double L = RadialInsideOutsideLipschitz(s);
    const SurfaceMesh mesh = SampleSuperquadric(s, 402);
    for (const auto& v : mesh.vertices) {
      Eigen::Vector3d g;
      RadialInsideOutside(s, v, &g);
      EXPECT_LE(g.norm(), L * (1 + 1e-9));
    }
  }
}

TEST(Superquadric, VolumeAndInertiaOfEllipsoidAreClosedForm) {
  SuperquadricShape s;
  s.size = Eigen::Vector3d(0.1, 0.2, 0.3);
  const double V = 4.0 / 3.0 * kPi * 0.1 * 0.2 * 0.3;
  EXPECT_NEAR(SuperquadricVolume(s), V, 1e-14);
  const double rho = 800, m = rho * V;
  const Eigen::Vector3d I = SuperquadricPrincipalInertia(s, rho);
  EXPECT_NEAR(I.x(), m / 5 * (0.04 + 0.09), 1e-14);
  EXPECT_NEAR(I.y(), m / 5 * (0.01 + 0.09), 1e-14);
  EXPECT_NEAR(I.z(), m / 5 * (0.01 + 0.04), 1e-14);
}

// Other exponents: the closed forms against a midpoint-rule quadrature of the indicator of
// F <= 1 (grid error ~ surface/cell count, below 1% at 120^3 cells).
TEST(Superquadric, VolumeAndInertiaMatchQuadrature) {
  for (const auto& s : Shapes()) {
    if (s.e1 == 1.0 && s.e2 == 1.0) continue;
    const int n = 120;
    const Eigen::Vector3d a = s.size;
    const Eigen::Vector3d cell = 2.0 * a / n;
    double vol = 0, ixx = 0, izz = 0;
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j)
        for (int k = 0; k < n; ++k) {
          const Eigen::Vector3d r =
              -a + cell.cwiseProduct(Eigen::Vector3d(i + 0.5, j + 0.5, k + 0.5));
          if (InsideOutside(s, r) <= 1.0) {
            vol += 1;
            ixx += r.y() * r.y() + r.z() * r.z();
            izz += r.x() * r.x() + r.y() * r.y();
          }
        }
    const double dv = cell.prod();
    EXPECT_NEAR(vol * dv, SuperquadricVolume(s), 0.01 * SuperquadricVolume(s))
        << s.e1 << " " << s.e2;
    const Eigen::Vector3d I = SuperquadricPrincipalInertia(s, 1.0);
    EXPECT_NEAR(ixx * dv, I.x(), 0.015 * I.x()) << s.e1 << " " << s.e2;
    EXPECT_NEAR(izz * dv, I.z(), 0.015 * I.z()) << s.e1 << " " << s.e2;
  }
}

TEST(Superquadric, ThesisMeshIs182VerticesAnd360Triangles) {
  SuperquadricShape s;
  const SurfaceMesh mesh = SampleSuperquadric(s, 182);
  EXPECT_EQ(mesh.vertices.size(), 182u);
  EXPECT_EQ(mesh.triangles.size(), 360u);
  // Closed, orientable surface: every edge in exactly two triangles, Euler characteristic 2.
  std::set<std::pair<int, int>> edges;
  for (const auto& t : mesh.triangles) {
    for (int k = 0; k < 3; ++k) {
      const std::pair<int, int> e{t[k], t[(k + 1) % 3]};
      EXPECT_TRUE(edges.insert(e).second) << "edge used twice in one direction";
    }
  }
  for (const auto& e : edges) EXPECT_TRUE(edges.count({e.second, e.first}));
  EXPECT_EQ(static_cast<int>(mesh.vertices.size()) - static_cast<int>(edges.size() / 2) +
                static_cast<int>(mesh.triangles.size()),
            2);
  // Outward orientation: triangle normals point away from the centre.
  for (const auto& t : mesh.triangles) {
    const Eigen::Vector3d n = (mesh.vertices[t[1]] - mesh.vertices[t[0]])
                                  .cross(mesh.vertices[t[2]] - mesh.vertices[t[0]]);
    EXPECT_GT(n.dot(mesh.vertices[t[0]] + mesh.vertices[t[1]] + mesh.vertices[t[2]]), 0.0);
  }
  EXPECT_EQ(SampleSuperquadric(s, 26).triangles.size(), 48u);
  DSIM_EXPECT_THROWS_MESSAGE(
      MeshResolutionFor(7), std::invalid_argument,
      "vertices - 2 must be rings x segments with rings >= 2 and segments >= 3");
  DSIM_EXPECT_THROWS_MESSAGE(
      MeshResolutionFor(13), std::invalid_argument,  // 11 is prime
      R"(mesh\.vertices = 13 cannot be sampled: .*\(e\.g\. 26, 42, 102, 182, 402\))");
}

TEST(Superquadric, SpikesDisplaceDistinctVerticesAlongTheNormal) {
  SuperquadricShape s;
  s.size = Eigen::Vector3d::Constant(0.15);
  const SurfaceMesh plain = SampleSuperquadric(s, 122);
  const SurfaceMesh spiked = SampleSuperquadric(s, 122, 32, 0.05);
  ASSERT_EQ(spiked.spike_vertices.size(), 32u);
  std::set<int> unique(spiked.spike_vertices.begin(), spiked.spike_vertices.end());
  EXPECT_EQ(unique.size(), 32u);
  for (int v : spiked.spike_vertices) {
    EXPECT_NEAR((spiked.vertices[v] - plain.vertices[v]).norm(), 0.05, 1e-12);
    EXPECT_NEAR((spiked.vertices[v] - plain.vertices[v]).normalized().dot(plain.normals[v]), 1.0,
                1e-12);
    EXPECT_GT(InsideOutside(s, spiked.vertices[v]), 1.0);
  }
}

}  // namespace
}  // namespace dsim
