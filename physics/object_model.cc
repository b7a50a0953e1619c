#include "physics/object_model.h"

#include <Eigen/Dense>
#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <string>

#include "common/check.h"
#include "physics/hex27_element.h"

namespace dsim {
namespace {

std::string Num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

void SplitClusters(const Eigen::Matrix3Xd& points, std::vector<int> indices,
                   std::vector<VertexCluster>* out) {
  if (static_cast<int>(indices.size()) <= ObjectModel::kMaxClusterSize) {
    VertexCluster c;
    for (int i : indices) c.center += points.col(i);
    c.center /= static_cast<double>(indices.size());
    for (int i : indices) c.radius = std::max(c.radius, (points.col(i) - c.center).norm());
    c.vertices = std::move(indices);
    out->push_back(std::move(c));
    return;
  }
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e300), hi = -lo;
  for (int i : indices) {
    lo = lo.cwiseMin(points.col(i));
    hi = hi.cwiseMax(points.col(i));
  }
  int axis;
  (hi - lo).maxCoeff(&axis);
  std::sort(indices.begin(), indices.end(), [&](int a, int b) {
    return points(axis, a) < points(axis, b) || (points(axis, a) == points(axis, b) && a < b);
  });
  const auto mid = indices.begin() + static_cast<long>(indices.size() / 2);
  SplitClusters(points, std::vector<int>(indices.begin(), mid), out);
  SplitClusters(points, std::vector<int>(mid, indices.end()), out);
}

}  // namespace

void ValidateObjectDescription(const ObjectDescription& d) {
  const auto& s = d.shape;
  for (int i = 0; i < 3; ++i) {
    DSIM_THROW_UNLESS(std::isfinite(s.size[i]) && s.size[i] > 0,
                      "shape.size[" + std::to_string(i) + "] must be > 0 m, got " + Num(s.size[i]));
  }
  for (double e : {s.e1, s.e2}) {
    DSIM_THROW_UNLESS(e >= SuperquadricShape::kMinExponent && e <= SuperquadricShape::kMaxExponent,
                      "shape.exponents must be in [" + Num(SuperquadricShape::kMinExponent) + ", " +
                          Num(SuperquadricShape::kMaxExponent) + "], got " + Num(e));
  }
  const auto& m = d.material;
  DSIM_THROW_UNLESS(std::isfinite(m.density) && m.density > 0,
                    "material.density must be > 0 kg/m^3, got " + Num(m.density));
  DSIM_THROW_UNLESS(std::isfinite(m.youngs_modulus) && m.youngs_modulus > 0,
                    "material.youngs_modulus must be > 0 Pa, got " + Num(m.youngs_modulus));
  DSIM_THROW_UNLESS(m.poisson_ratio >= 0 && m.poisson_ratio < 0.5,
                    "material.poisson_ratio must be in [0, 0.5), got " + Num(m.poisson_ratio));
  DSIM_THROW_UNLESS(std::isfinite(m.rayleigh_alpha) && m.rayleigh_alpha >= 0 &&
                        std::isfinite(m.rayleigh_beta) && m.rayleigh_beta >= 0,
                    "material.damping [alpha, beta] must be >= 0, got [" + Num(m.rayleigh_alpha) +
                        ", " + Num(m.rayleigh_beta) + "]");
  DSIM_THROW_UNLESS(d.modes >= 0 && d.modes <= ObjectDescription::kMaxModes,
                    "modes must be in 0.." + std::to_string(ObjectDescription::kMaxModes) +
                        " (one 27-node element has 75 deformation modes), got " +
                        std::to_string(d.modes));
  DSIM_THROW_UNLESS(d.mesh_vertices >= 8 && d.mesh_vertices <= 100000,
                    "mesh.vertices must be in 8..100000, got " + std::to_string(d.mesh_vertices));
  MeshResolutionFor(d.mesh_vertices);  // throws with its own message
  DSIM_THROW_UNLESS(
      d.spike_count >= 0 && d.spike_count <= d.mesh_vertices,
      "spikes.count must be in 0..mesh.vertices, got " + std::to_string(d.spike_count));
  DSIM_THROW_UNLESS(std::isfinite(d.spike_height) && d.spike_height >= 0 &&
                        d.spike_height <= 2.0 * s.size.maxCoeff(),
                    "spikes.height must be in [0, 2 max(size)] m, got " + Num(d.spike_height));
}

ObjectModel::ObjectModel(const ObjectDescription& d) : description_(d) {
  ValidateObjectDescription(d);
  const double volume = SuperquadricVolume(d.shape);
  mass_ = d.material.density * volume;
  inertia_ = SuperquadricPrincipalInertia(d.shape, d.material.density);
  mesh_ = SampleSuperquadric(d.shape, d.mesh_vertices, d.spike_count, d.spike_height);
  const int V = vertex_count();
  rest_vertices_.resize(3, V);
  for (int v = 0; v < V; ++v) rest_vertices_.col(v) = mesh_.vertices[v];
  half_extents_ = rest_vertices_.cwiseAbs().rowwise().maxCoeff().cwiseMax(d.shape.size);
  bounding_radius_ = rest_vertices_.colwise().norm().maxCoeff();
  if (d.shape.e1 >= 1.0 && d.shape.e2 >= 1.0) {
    implicit_radius_ = d.shape.size.maxCoeff();  // inside the ellipsoid of the same axes
  } else {
    // Boxy shapes: the farthest surface point, on a fine parametric grid, with the
    // grid's first-order error as margin; never beyond the box corner.
    double r = 0;
    const int n = 256;
    for (int i = 0; i <= n; ++i) {
      for (int j = 0; j < 2 * n; ++j) {
        const double eta = -M_PI / 2 + M_PI * i / n, omega = -M_PI + M_PI * j / n;
        r = std::max(r, SuperquadricSurfacePoint(d.shape, eta, omega).norm());
      }
    }
    implicit_radius_ = std::min(d.shape.size.norm(), r * (1.0 + 4.0 * M_PI / n));
  }
  std::vector<int> all(V);
  for (int v = 0; v < V; ++v) all[v] = v;
  SplitClusters(rest_vertices_, std::move(all), &clusters_);
  // Renumber the mesh in cluster order, each cluster's vertices in their order in it, so that a
  // cluster's samples are contiguous in memory (the contact tests visit them cluster by
  // cluster). Every loop over a cluster visits the same points in the same order as before.
  {
    std::vector<int> new_index(V);
    std::vector<Eigen::Vector3d> vertices(V), normals(V);
    int next = 0;
    for (VertexCluster& c : clusters_) {
      for (int& v : c.vertices) {
        new_index[v] = next;
        vertices[next] = mesh_.vertices[v];
        normals[next] = mesh_.normals[v];
        v = next++;
      }
    }
    mesh_.vertices = std::move(vertices);
    mesh_.normals = std::move(normals);
    for (auto& t : mesh_.triangles)
      for (int& v : t) v = new_index[v];
    for (int& v : mesh_.spike_vertices) v = new_index[v];
    for (int v = 0; v < V; ++v) rest_vertices_.col(v) = mesh_.vertices[v];
  }
  double area = 0;
  for (const auto& t : mesh_.triangles) {
    area += 0.5 * (mesh_.vertices[t[1]] - mesh_.vertices[t[0]])
                      .cross(mesh_.vertices[t[2]] - mesh_.vertices[t[0]])
                      .norm();
  }
  sample_spacing_ = std::sqrt(area / V);

  // The element spans the bounding box; its material is smeared so that its mass is the
  // superquadric's (density and modulus both scaled by the volume fraction, which keeps
  // the frequencies those of the material: omega ~ sqrt(E / rho) / L).
  const double fraction = volume / (8.0 * half_extents_.prod());
  const Hex27Element element(half_extents_, d.material.density * fraction,
                             d.material.youngs_modulus * fraction, d.material.poisson_ratio);
  for (int n = 0; n < 27; ++n)
    node_positions_.col(n) = Hex27Element::NodeNaturalCoordinates(n).cwiseProduct(half_extents_);
  basis_ = ComputeModalBasis(element.mass(), element.stiffness());
  DSIM_DEMAND(basis_.rigid_modes == 6);
  const int m = d.modes;
  node_modes_ = basis_.vectors.middleCols(6, m);
  mode_node_max_.resize(m);
  for (int k = 0; k < m; ++k) {
    double largest = 0;
    for (int n = 0; n < 27; ++n)
      largest = std::max(largest, node_modes_.col(k).segment<3>(3 * n).norm());
    mode_node_max_(k) = largest;
  }
  omega_ = basis_.eigenvalues.segment(6, m).cwiseMax(0.0).cwiseSqrt();
  damping_ =
      (d.material.rayleigh_alpha + d.material.rayleigh_beta * omega_.array().square()).matrix();

  vertex_modes_.resize(3 * V, m);
  vertex_modes_by_axis_.resize(3 * V, m);
  rest_vertices_by_axis_ = rest_vertices_.transpose();
  vertex_shape_.resize(27, V);
  double N[27];
  for (int v = 0; v < V; ++v) {
    Hex27Element::ShapeFunctions(rest_vertices_.col(v).cwiseQuotient(half_extents_), N);
    for (int n = 0; n < 27; ++n) vertex_shape_(n, v) = N[n];
    for (int k = 0; k < m; ++k) {
      for (int a = 0; a < 3; ++a) {
        double s = 0;
        for (int n = 0; n < 27; ++n) s += N[n] * node_modes_(3 * n + a, k);
        vertex_modes_(3 * v + a, k) = s;
        vertex_modes_by_axis_(v + V * a, k) = s;
      }
    }
  }

  vertex_modes_t_ = vertex_modes_.transpose();

  for (int v = 0; v < V; ++v) {
    surface_inverse_mass_ =
        std::max(surface_inverse_mass_, PointInverseMass(rest_vertices_.col(v)));
  }

  // Affine part of each mode: least squares of u_k(r) ~ A_k r + c_k over the element box
  // with 3x3x3 Gauss points (exact: u is triquadratic, u r_j at most cubic per axis).
  mode_affine_.setZero(9, m);
  mode_offset_.setZero(3, m);
  const double gp[3] = {-std::sqrt(0.6), 0.0, std::sqrt(0.6)};
  const double gw[3] = {5.0 / 9.0, 8.0 / 9.0, 5.0 / 9.0};
  Eigen::Vector3d r2 = Eigen::Vector3d::Zero();
  double wsum = 0;
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b)
      for (int c = 0; c < 3; ++c) {
        const Eigen::Vector3d xi(gp[a], gp[b], gp[c]);
        const Eigen::Vector3d r = xi.cwiseProduct(half_extents_);
        const double w = gw[a] * gw[b] * gw[c];
        Hex27Element::ShapeFunctions(xi, N);
        wsum += w;
        r2 += w * r.cwiseAbs2();
        for (int k = 0; k < m; ++k) {
          Eigen::Vector3d u = Eigen::Vector3d::Zero();
          for (int n = 0; n < 27; ++n) u += N[n] * node_modes_.block<3, 1>(3 * n, k);
          mode_offset_.col(k) += w * u;
          for (int j = 0; j < 3; ++j)
            for (int i = 0; i < 3; ++i) mode_affine_(i + 3 * j, k) += w * u(i) * r(j);
        }
      }
  for (int k = 0; k < m; ++k) {
    mode_offset_.col(k) /= wsum;
    for (int j = 0; j < 3; ++j)
      for (int i = 0; i < 3; ++i) mode_affine_(i + 3 * j, k) /= r2(j);
  }
}

void ObjectModel::ModeMatrixAt(const Eigen::Vector3d& r, Eigen::Matrix3Xd* W) const {
  const int m = mode_count();
  W->setZero(3, m);
  if (m == 0) return;
  double N[27];
  Hex27Element::ShapeFunctions(r.cwiseQuotient(half_extents_), N);
  for (int n = 0; n < 27; ++n) {
    if (N[n] == 0.0) continue;
    *W += N[n] * node_modes_.middleRows<3>(3 * n);
  }
}

double ObjectModel::PointInverseMass(const Eigen::Vector3d& r) const {
  Eigen::Matrix3Xd W;
  ModeMatrixAt(r, &W);
  Eigen::Matrix3d S;
  S << 0, -r.z(), r.y(), r.z(), 0, -r.x(), -r.y(), r.x(), 0;
  Eigen::Matrix3d inv_mass = Eigen::Matrix3d::Identity() / mass_ +
                             S.transpose() * inertia_.cwiseInverse().asDiagonal() * S;
  if (W.cols() > 0) inv_mass += W * W.transpose();
  return Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(inv_mass, Eigen::EigenvaluesOnly)
      .eigenvalues()
      .maxCoeff();
}

double ObjectModel::DisplacementBound(const Eigen::VectorXd& q) const {
  if (mode_count() == 0) return 0.0;
  // The field's bound is computed with rounding; this one keeps a relative margin above it.
  return 1.953125 * (1.0 + 1e-9) * mode_node_max_.dot(q.cwiseAbs());
}

void ObjectModel::ComputeField(const Eigen::VectorXd& q, DeformationField* f) const {
  const int m = mode_count();
  DSIM_DEMAND(q.size() == m);
  f->zero = (m == 0) || q.isZero(0.0);
  if (f->zero) {
    f->nodal.setZero();
    f->nodal_by_node.setZero();
    f->affine.setZero();
    f->offset.setZero();
    f->affine_inverse.setIdentity();
    f->nonaffine_bound = 0;
    f->displacement_bound = 0;
    return;
  }
  Eigen::Matrix<double, 81, 1> U;
  U.noalias() = node_modes_ * q;
  for (int n = 0; n < 27; ++n) {
    f->nodal.row(n) = U.segment<3>(3 * n).transpose();
    f->nodal_by_node.col(n).head<3>() = U.segment<3>(3 * n);
  }
  Eigen::Matrix<double, 9, 1> A;
  A.noalias() = mode_affine_ * q;
  f->affine = Eigen::Map<const Eigen::Matrix3d>(A.data());
  f->offset.noalias() = mode_offset_ * q;
  f->affine_inverse = (Eigen::Matrix3d::Identity() + f->affine).inverse();
  // The non-affine residual is the triquadratic interpolant of its nodal values; the
  // Lebesgue constant of 3-point Lagrange interpolation is 1.25 per axis, 1.25^3 in 3D.
  double max_residual = 0;
  for (int n = 0; n < 27; ++n) {
    const Eigen::Vector3d res =
        f->nodal.row(n).transpose() - f->affine * node_positions_.col(n) - f->offset;
    max_residual = std::max(max_residual, res.norm());
  }
  f->nonaffine_bound = 1.953125 * max_residual;
  f->displacement_bound = 1.953125 * f->nodal.rowwise().norm().maxCoeff();
}

namespace {

// 1D quadratic Lagrange values and derivatives at x (natural) with derivative scale 1/h.
inline void Lagrange(double x, double inv_h, double L[3], double dL[3]) {
  L[0] = 0.5 * x * (x - 1.0);
  L[1] = 1.0 - x * x;
  L[2] = 0.5 * x * (x + 1.0);
  dL[0] = (x - 0.5) * inv_h;
  dL[1] = -2.0 * x * inv_h;
  dL[2] = (x + 0.5) * inv_h;
}

}  // namespace

Eigen::Vector3d ObjectModel::Displacement(const DeformationField& f, const Eigen::Vector3d& r,
                                          Eigen::Matrix3d* J) const {
  if (f.zero) {
    if (J) J->setZero();
    return Eigen::Vector3d::Zero();
  }
  // Separable contraction over i (x), then j (y), then k (z): node n = i + 3 j + 9 k.
  double Lx[3], Ly[3], Lz[3], dx[3], dy[3], dz[3];
  Lagrange(r.x() / half_extents_.x(), 1.0 / half_extents_.x(), Lx, dx);
  Lagrange(r.y() / half_extents_.y(), 1.0 / half_extents_.y(), Ly, dy);
  Lagrange(r.z() / half_extents_.z(), 1.0 / half_extents_.z(), Lz, dz);
  // The three components in the lanes of one array, each summed in the order of the scalar
  // contraction.
  using Lanes = Eigen::Array4d;
  const double* U = f.nodal_by_node.data();  // node n at U + 4 n
  Lanes u = Lanes::Zero(), ux = Lanes::Zero(), uy = Lanes::Zero(), uz = Lanes::Zero();
  for (int k = 0; k < 3; ++k) {
    Lanes t2 = Lanes::Zero(), d2x = Lanes::Zero(), d2y = Lanes::Zero();
    for (int j = 0; j < 3; ++j) {
      const double* c = U + 4 * (3 * j + 9 * k);
      const Eigen::Map<const Lanes, Eigen::Aligned16> c0(c), c1(c + 4), c2(c + 8);
      const Lanes t1 = Lx[0] * c0 + Lx[1] * c1 + Lx[2] * c2;
      const Lanes d1 = dx[0] * c0 + dx[1] * c1 + dx[2] * c2;
      t2 += Ly[j] * t1;
      d2x += Ly[j] * d1;
      d2y += dy[j] * t1;
    }
    u += Lz[k] * t2;
    ux += Lz[k] * d2x;
    uy += Lz[k] * d2y;
    uz += dz[k] * t2;
  }
  if (J) {
    *J << ux[0], uy[0], uz[0], ux[1], uy[1], uz[1], ux[2], uy[2], uz[2];
  }
  return {u[0], u[1], u[2]};
}

Eigen::Vector3d ObjectModel::Interpolate(const Eigen::Matrix<double, 27, 3>& values,
                                         const Eigen::Vector3d& r) const {
  double N[27];
  Hex27Element::ShapeFunctions(r.cwiseQuotient(half_extents_), N);
  const Eigen::Map<const Eigen::Matrix<double, 27, 1>> Nv(N);
  return values.transpose() * Nv;
}

void ObjectModel::Scatter(const Eigen::Vector3d& r, const Eigen::Vector3d& f,
                          Eigen::Matrix<double, 27, 3>* nodal) const {
  double N[27];
  Hex27Element::ShapeFunctions(r.cwiseQuotient(half_extents_), N);
  const Eigen::Map<const Eigen::Matrix<double, 27, 1>> Nv(N);
  nodal->noalias() += Nv * f.transpose();
}

bool ObjectModel::InvertDeformation(const DeformationField& f, const Eigen::Vector3d& p,
                                    Eigen::Vector3d* r, Eigen::Matrix3d* jacobian) const {
  if (f.zero) {
    *r = p;
    if (jacobian) jacobian->setIdentity();
    return true;
  }
  *r = f.affine_inverse * (p - f.offset);
  const double size = half_extents_.maxCoeff();
  const double tol = kInverseTolerance * size;
  // After a Newton step s the residual is the Taylor remainder (1/2) s^T u'' s, and u'' is
  // that of the non-affine part alone, bounded by B = nonaffine_bound over the element. By
  // Markov's inequality (|p'| <= 4 max|p| / h for a quadratic on [-h, h]) each second
  // derivative of a triquadratic is at most 16 B / h_min^2, so the next residual is at most
  // 24 B |s|^2 / h_min^2 (32 here, a margin for iterates just outside the element). A step
  // with that below tol has converged: the evaluation that would confirm it is skipped.
  const double h_min = half_extents_.minCoeff();
  const double converged_step2 = tol * h_min * h_min / (32.0 * f.nonaffine_bound + 1e-300);
  Eigen::Matrix3d J;
  for (int it = 0; it < kMaxNewtonIterations; ++it) {
    const Eigen::Vector3d u = Displacement(f, *r, &J);
    J.diagonal().array() += 1.0;
    const Eigen::Vector3d residual = *r + u - p;
    if (residual.norm() <= tol) {
      if (jacobian) *jacobian = J;
      return true;
    }
    const Eigen::Vector3d step = J.inverse() * residual;
    *r -= step;
    // Converged by the bound above, or by the fixed step kQuadraticStep for any field
    // smaller than the element.
    if (step.squaredNorm() <= converged_step2 ||
        (step.norm() <= kQuadraticStep * size && f.nonaffine_bound <= size)) {
      if (jacobian) *jacobian = J;
      return true;
    }
  }
  Displacement(f, *r, &J);
  J.diagonal().array() += 1.0;
  if (jacobian) *jacobian = J;
  return (*r + Displacement(f, *r) - p).norm() <= 1e3 * tol;
}

}  // namespace dsim
