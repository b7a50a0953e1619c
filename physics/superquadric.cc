#include "physics/superquadric.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>
#include <stdexcept>
#include <string>

#include "common/check.h"

namespace dsim {
namespace {

constexpr double kPi = 3.14159265358979323846;

// |v|^p with the convention 0^p = 0 for p > 0.
// The exponents 2 and 1 (exponent 1 of a superquadric, and its sums) are multiplications: the
// same correctly rounded value as std::pow, at a fraction of its cost.
inline double AbsPow(double v, double p) {
  const double a = std::abs(v);
  if (p == 2.0) return a * a;
  if (p == 1.0) return a;
  return a == 0.0 ? 0.0 : std::pow(a, p);
}

// sign(v) |v|^p, the "signed power" of the parametric form.
inline double SignedPow(double v, double p) { return v < 0 ? -AbsPow(v, p) : AbsPow(v, p); }

double Beta(double x, double y) {
  return std::exp(std::lgamma(x) + std::lgamma(y) - std::lgamma(x + y));
}

}  // namespace

double InsideOutside(const SuperquadricShape& s, const Eigen::Vector3d& r) {
  const double x = r.x() / s.size.x();
  const double y = r.y() / s.size.y();
  const double z = r.z() / s.size.z();
  if (s.e1 == 1.0 && s.e2 == 1.0) return x * x + y * y + z * z;
  const double a = AbsPow(x, 2.0 / s.e2) + AbsPow(y, 2.0 / s.e2);
  return AbsPow(a, s.e2 / s.e1) + AbsPow(z, 2.0 / s.e1);
}

double RadialInsideOutside(const SuperquadricShape& s, const Eigen::Vector3d& r,
                           Eigen::Vector3d* grad_G) {
  const double x = r.x() / s.size.x();
  const double y = r.y() / s.size.y();
  const double z = r.z() / s.size.z();
  if (s.e1 == 1.0 && s.e2 == 1.0) {
    const double G = std::sqrt(x * x + y * y + z * z);
    if (grad_G) {
      if (G > 0) {
        *grad_G = Eigen::Vector3d(x / s.size.x(), y / s.size.y(), z / s.size.z()) / G;
      } else {
        *grad_G = Eigen::Vector3d(0, 0, 1.0 / s.size.z());
      }
    }
    return G;
  }
  const double px = 2.0 / s.e2;
  const double pz = 2.0 / s.e1;
  const double ax = AbsPow(x, px);
  const double ay = AbsPow(y, px);
  const double A = ax + ay;
  const double c = s.e2 / s.e1;
  const double Ae = s.e1 == s.e2 ? A : AbsPow(A, c);
  const double Z = AbsPow(z, pz);
  const double F = Ae + Z;
  // F^(e1/2) without a power where e1 allows (round ends: e1 = 1).
  const double G = s.e1 == 1.0 ? std::sqrt(F) : s.e1 == 2.0 ? F : AbsPow(F, s.e1 / 2.0);
  if (grad_G) {
    if (F <= 0) {
      *grad_G = Eigen::Vector3d(0, 0, 1.0 / s.size.z());
    } else {
      // dF/dx = (2/e1) A^(e2/e1 - 1) |x|^(2/e2 - 1) sign(x) / a1, similarly y;
      // dF/dz = (2/e1) |z|^(2/e1 - 1) sign(z) / a3;  dG = (e1/2) F^(e1/2 - 1) dF.
      // Each |u|^(p-1) sign(u) is |u|^p / u, from the powers above.
      const double dGdF = (s.e1 / 2.0) * G / F;
      const double Apow = A > 0 ? Ae / A : 0.0;               // A^(e2/e1 - 1)
      auto dcoord = [](double u, double p, double u_pow_p) {  // d|u|^p/du = p |u|^p / u
        return u == 0 ? 0.0 : p * u_pow_p / u;
      };
      const double dFdx = c * Apow * dcoord(x, px, ax) / s.size.x();
      const double dFdy = c * Apow * dcoord(y, px, ay) / s.size.y();
      const double dFdz = dcoord(z, pz, Z) / s.size.z();
      *grad_G = dGdF * Eigen::Vector3d(dFdx, dFdy, dFdz);
    }
  }
  return G;
}

double RadialInsideOutsideLipschitz(const SuperquadricShape& s) {
  return s.size.cwiseInverse().norm();
}

double SuperquadricVolume(const SuperquadricShape& s) {
  const double e1 = s.e1, e2 = s.e2;
  return 2.0 * s.size.prod() * e1 * e2 * Beta(e1 / 2.0 + 1.0, e1) * Beta(e2 / 2.0, e2 / 2.0);
}

Eigen::Vector3d SuperquadricPrincipalInertia(const SuperquadricShape& s, double density) {
  const double e1 = s.e1, e2 = s.e2;
  const double a1 = s.size.x(), a2 = s.size.y(), a3 = s.size.z();
  const double c = 0.5 * density * a1 * a2 * a3 * e1 * e2;
  const double bxy = Beta(1.5 * e2, 0.5 * e2) * Beta(0.5 * e1, 2.0 * e1 + 1.0);
  const double bz = 4.0 * Beta(0.5 * e2, 0.5 * e2 + 1.0) * Beta(1.5 * e1, e1 + 1.0);
  return {c * (a2 * a2 * bxy + a3 * a3 * bz), c * (a1 * a1 * bxy + a3 * a3 * bz),
          c * (a1 * a1 + a2 * a2) * bxy};
}

Eigen::Vector3d SuperquadricSurfacePoint(const SuperquadricShape& s, double eta, double omega) {
  const double ce = SignedPow(std::cos(eta), s.e1);
  return {s.size.x() * ce * SignedPow(std::cos(omega), s.e2),
          s.size.y() * ce * SignedPow(std::sin(omega), s.e2),
          s.size.z() * SignedPow(std::sin(eta), s.e1)};
}

std::array<int, 2> MeshResolutionFor(int vertex_count) {
  const int n = vertex_count - 2;
  std::array<int, 2> best{0, 0};
  double best_score = std::numeric_limits<double>::infinity();
  for (int rings = 2; rings <= n / 3; ++rings) {
    if (n % rings != 0) continue;
    const int segments = n / rings;
    const double score = std::abs(segments - 2.0 * (rings + 1));
    if (score < best_score) {
      best_score = score;
      best = {rings, segments};
    }
  }
  if (best[0] == 0) {
    throw std::invalid_argument(
        "mesh.vertices = " + std::to_string(vertex_count) +
        " cannot be sampled: vertices - 2 must be rings x segments with rings >= 2 and "
        "segments >= 3 (e.g. 26, 42, 102, 182, 402)");
  }
  return best;
}

SurfaceMesh SampleSuperquadric(const SuperquadricShape& s, int vertex_count, int spike_count,
                               double spike_height) {
  const std::array<int, 2> resolution = MeshResolutionFor(vertex_count);
  const int rings = resolution[0], segments = resolution[1];  // plain locals: lambdas capture them
  SurfaceMesh mesh;
  mesh.vertices.reserve(vertex_count);
  mesh.vertices.push_back(SuperquadricSurfacePoint(s, -kPi / 2, 0.0));  // south pole
  for (int i = 1; i <= rings; ++i) {
    const double eta = -kPi / 2 + kPi * i / (rings + 1);
    for (int j = 0; j < segments; ++j) {
      const double omega = -kPi + 2.0 * kPi * j / segments;
      mesh.vertices.push_back(SuperquadricSurfacePoint(s, eta, omega));
    }
  }
  mesh.vertices.push_back(SuperquadricSurfacePoint(s, kPi / 2, 0.0));  // north pole
  const int north = static_cast<int>(mesh.vertices.size()) - 1;
  auto ring_vertex = [&](int ring, int seg) { return 1 + (ring - 1) * segments + seg % segments; };
  for (int j = 0; j < segments; ++j) {
    mesh.triangles.push_back({0, ring_vertex(1, j + 1), ring_vertex(1, j)});
  }
  for (int i = 1; i < rings; ++i) {
    for (int j = 0; j < segments; ++j) {
      const int a = ring_vertex(i, j), b = ring_vertex(i, j + 1);
      const int c = ring_vertex(i + 1, j), d = ring_vertex(i + 1, j + 1);
      mesh.triangles.push_back({a, b, d});
      mesh.triangles.push_back({a, d, c});
    }
  }
  for (int j = 0; j < segments; ++j) {
    mesh.triangles.push_back({north, ring_vertex(rings, j), ring_vertex(rings, j + 1)});
  }
  mesh.normals.reserve(mesh.vertices.size());
  for (const auto& v : mesh.vertices) {
    Eigen::Vector3d g;
    RadialInsideOutside(s, v, &g);
    const double n = g.norm();
    mesh.normals.push_back(n > 0 ? Eigen::Vector3d(g / n) : Eigen::Vector3d(0, 0, 1));
  }
  if (spike_count > 0) {
    DSIM_THROW_UNLESS(spike_count <= vertex_count,
                      "spikes.count = " + std::to_string(spike_count) +
                          " exceeds mesh.vertices = " + std::to_string(vertex_count));
    // Fibonacci directions; each picks the nearest unused vertex by direction on the
    // normalised (unit-sphere) parametrisation.
    std::set<int> used;
    const double golden = kPi * (3.0 - std::sqrt(5.0));
    for (int k = 0; k < spike_count; ++k) {
      const double zk = 1.0 - (2.0 * k + 1.0) / spike_count;
      const double rk = std::sqrt(std::max(0.0, 1.0 - zk * zk));
      const Eigen::Vector3d dir(rk * std::cos(golden * k), rk * std::sin(golden * k), zk);
      int best = -1;
      double best_dot = -2.0;
      for (int v = 0; v < static_cast<int>(mesh.vertices.size()); ++v) {
        if (used.count(v)) continue;
        const Eigen::Vector3d u = mesh.vertices[v].cwiseQuotient(s.size).normalized();
        const double d = u.dot(dir);
        if (d > best_dot) {
          best_dot = d;
          best = v;
        }
      }
      used.insert(best);
    }
    for (int v : used) {
      mesh.vertices[v] += spike_height * mesh.normals[v];
      mesh.spike_vertices.push_back(v);
    }
  }
  return mesh;
}

}  // namespace dsim
