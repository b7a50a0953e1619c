#pragma once
// Superquadric geometry (Barr 1981; thesis section 2.2.2).
//
// In body coordinates r = (x, y, z) (metres), the inside-outside function is
//   F(r) = ( |x/a1|^(2/e2) + |y/a2|^(2/e2) )^(e2/e1) + |z/a3|^(2/e1)
// F < 1 inside, F = 1 on the surface, F > 1 outside (eq. 2.6 uses f = F - 1). F is
// homogeneous of degree 2/e1 along rays from the centre, so G = F^(e1/2) is homogeneous of
// degree 1: G(s r) = s G(r). G is what contact uses: 1 - G is the relative radial depth and
// (1 - G) / |grad G| the first-order distance to the surface (exact for a sphere).
#include <Eigen/Core>
#include <array>
#include <vector>

namespace dsim {

struct SuperquadricShape {
  Eigen::Vector3d size{0.1, 0.1, 0.1};  // semi-axes a1, a2, a3 (m), each > 0
  double e1 = 1.0;                      // north-south (z) exponent, in [kMinExponent, kMaxExponent]
  double e2 = 1.0;                      // east-west (x-y) exponent, same range

  static constexpr double kMinExponent = 0.1;
  static constexpr double kMaxExponent = 2.0;
};

// F(r) of the header comment.
double InsideOutside(const SuperquadricShape& shape, const Eigen::Vector3d& r);

// G(r) = F(r)^(e1/2) and its gradient dG/dr (1/m). Returns G.
double RadialInsideOutside(const SuperquadricShape& shape, const Eigen::Vector3d& r,
                           Eigen::Vector3d* grad_G);

// Lipschitz constant of G (1/m): |G(x) - G(y)| <= L |x - y|. For exponents <= 2 the solid is
// convex and contains the octahedron |x|/a1 + |y|/a2 + |z|/a3 <= 1, whose inradius is
// 1 / sqrt(sum 1/a_i^2); G is its gauge function, so L = sqrt(sum 1/a_i^2).
double RadialInsideOutsideLipschitz(const SuperquadricShape& shape);

// Volume (m^3) and principal moments of inertia about the centre of mass for a solid of
// uniform `density` (kg m^2), in closed form with beta functions (Jaklic, Leonardis and
// Solina, "Segmentation and Recovery of Superquadrics", 2000, sec. 2.5).
double SuperquadricVolume(const SuperquadricShape& shape);
Eigen::Vector3d SuperquadricPrincipalInertia(const SuperquadricShape& shape, double density);

// Outward surface point of the parametric form at latitude eta in [-pi/2, pi/2] and
// longitude omega in [-pi, pi).
Eigen::Vector3d SuperquadricSurfacePoint(const SuperquadricShape& shape, double eta, double omega);

// A closed triangle mesh sampled on the surface: `rings` latitude rings between the two
// poles, `segments` vertices per ring, so vertices = 2 + rings * segments and
// triangles = 2 * (vertices - 2). The thesis's 182 vertices / 360 triangles are 9 x 20.
struct SurfaceMesh {
  std::vector<Eigen::Vector3d> vertices;  // body frame (m)
  std::vector<Eigen::Vector3d> normals;   // unit outward normals of the undisplaced surface
  std::vector<std::array<int, 3>> triangles;
  std::vector<int> spike_vertices;  // indices of the displaced vertices
};

// Chooses rings x segments for `vertex_count` (segments close to twice the band count, the
// proportion of 9 x 20). Throws std::invalid_argument when vertex_count - 2 has no
// factorisation with at least 2 rings and 3 segments.
std::array<int, 2> MeshResolutionFor(int vertex_count);

// Samples the surface. `spike_count` vertices, spread evenly over the sphere of directions
// (Fibonacci lattice) and never two on one vertex, are moved `spike_height` metres along
// their normal (the spiked model of fig. 2-10).
SurfaceMesh SampleSuperquadric(const SuperquadricShape& shape, int vertex_count,
                               int spike_count = 0, double spike_height = 0.0);

}  // namespace dsim
