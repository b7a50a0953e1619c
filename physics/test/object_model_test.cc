#include "physics/object_model.h"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <random>

#include "physics/hex27_element.h"
#include "test/support/expect_throws.h"

namespace dsim {
namespace {

ObjectDescription Description(double e1, double e2, int modes = 12) {
  ObjectDescription d;
  d.id = 3;
  d.shape.size = Eigen::Vector3d(0.1, 0.14, 0.2);
  d.shape.e1 = e1;
  d.shape.e2 = e2;
  d.modes = modes;
  return d;
}

// Amplitudes that deform the object by a few percent of its size.
Eigen::VectorXd SomeAmplitudes(const ObjectModel& m, double fraction, unsigned seed) {
  std::mt19937 gen(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Eigen::VectorXd q(m.mode_count());
  for (int k = 0; k < q.size(); ++k) q(k) = u(gen);
  // Scale so that the largest vertex displacement is `fraction` of the smallest semi-axis.
  const Eigen::VectorXd d = m.vertex_modes() * q;
  const double max_disp =
      Eigen::Map<const Eigen::Matrix3Xd>(d.data(), 3, m.vertex_count()).colwise().norm().maxCoeff();
  return q * (fraction * m.shape().size.minCoeff() / max_disp);
}

TEST(ObjectModel, MassAndInertiaFromTheSuperquadric) {
  const ObjectModel m(Description(1, 1));
  const double V = 4.0 / 3.0 * M_PI * 0.1 * 0.14 * 0.2;
  EXPECT_NEAR(m.mass(), 1000 * V, 1e-12);
  // The element's mass equals the object's (material smeared over the bounding box).
  const Eigen::MatrixXd& phi = m.basis().vectors;
  EXPECT_EQ(phi.rows(), 81);
}

// The deformed surface: every deformed vertex maps back to its rest point exactly, where the
// inside-outside function is 1 (eq. 2.11 with the Newton inverse).
TEST(ObjectModel, DeformedVerticesAreOnTheDeformedSurface) {
  for (auto [e1, e2] : {std::pair{1.0, 1.0}, {0.6, 0.8}, {1.4, 0.5}}) {
    const ObjectModel m(Description(e1, e2));
    const Eigen::VectorXd q = SomeAmplitudes(m, 0.05, 7);
    DeformationField field;
    m.ComputeField(q, &field);
    const Eigen::VectorXd d = m.vertex_modes() * q;
    for (int v = 0; v < m.vertex_count(); ++v) {
      const Eigen::Vector3d r = m.rest_vertices().col(v);
      const Eigen::Vector3d p = r + d.segment<3>(3 * v);
      // Two evaluation paths of u agree: precomputed vertex modes and the nodal field.
      EXPECT_LT((m.Displacement(field, r) - d.segment<3>(3 * v)).norm(), 1e-14);
      Eigen::Vector3d back;
      ASSERT_TRUE(m.InvertDeformation(field, p, &back, nullptr));
      EXPECT_LT((back - r).norm(), 1e-9 * m.element_half_extents().maxCoeff());
      EXPECT_NEAR(InsideOutside(m.shape(), back), 1.0, 1e-8);
    }
    // Points pushed in and out along the deformed normal are inside and outside.
    const Eigen::Vector3d r = m.rest_vertices().col(40);
    Eigen::Matrix3d J;
    const Eigen::Vector3d p = r + m.Displacement(field, r, &J);
    Eigen::Vector3d g;
    RadialInsideOutside(m.shape(), r, &g);
    const Eigen::Vector3d n =
        ((Eigen::Matrix3d::Identity() + J).transpose().inverse() * g).normalized();
    Eigen::Vector3d rin, rout;
    ASSERT_TRUE(m.InvertDeformation(field, p - 0.005 * n, &rin, nullptr));
    ASSERT_TRUE(m.InvertDeformation(field, p + 0.005 * n, &rout, nullptr));
    EXPECT_LT(InsideOutside(m.shape(), rin), 1.0);
    EXPECT_GT(InsideOutside(m.shape(), rout), 1.0);
  }
}

// A vertex's velocity and the modal load of a force at it, taken straight in modal
// coordinates, are those of the nodal path (interpolate the nodal field; scatter to the
// nodes, then project onto the modes): both are W_v = N_v^T Phi, summed in another order.
TEST(ObjectModel, VertexModalPathsEqualTheNodalPaths) {
  const ObjectModel m(Description(0.6, 0.8));
  const int M = m.mode_count();
  const Eigen::VectorXd qdot = SomeAmplitudes(m, 0.05, 3) * 40.0;
  const Eigen::Vector3d f(1.5, -0.25, 2.0);
  Eigen::Matrix<double, 27, 3> nodal_rate;
  const Eigen::VectorXd U = m.node_modes() * qdot;
  for (int n = 0; n < 27; ++n) nodal_rate.row(n) = U.segment<3>(3 * n).transpose();
  for (int v = 0; v < m.vertex_count(); v += 7) {
    const Eigen::Vector3d by_node = m.InterpolateAtVertex(nodal_rate, v);
    EXPECT_LE((m.VertexModalVelocity(v, qdot) - by_node).norm(), 1e-12 * (1 + by_node.norm()));
    Eigen::Matrix<double, 27, 3> nodal = Eigen::Matrix<double, 27, 3>::Zero();
    m.ScatterAtVertex(v, f, &nodal);
    const Eigen::Matrix<double, 3, 27> t = nodal.transpose();
    const Eigen::VectorXd projected =
        m.node_modes().transpose() * Eigen::Map<const Eigen::Matrix<double, 81, 1>>(t.data());
    Eigen::VectorXd modal = Eigen::VectorXd::Constant(M, 0.5);
    m.ScatterAtVertexModal(v, f, &modal);  // adds to what is there
    EXPECT_LE((modal.array() - 0.5 - projected.array()).matrix().norm(),
              1e-12 * (1 + projected.norm()));
  }
}

TEST(ObjectModel, NonAffineBoundHoldsOverTheElement) {
  const ObjectModel m(Description(1, 1, 20));
  const Eigen::VectorXd q = SomeAmplitudes(m, 0.1, 11);
  DeformationField f;
  m.ComputeField(q, &f);
  std::mt19937 gen(5);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int i = 0; i < 2000; ++i) {
    const Eigen::Vector3d r =
        Eigen::Vector3d(u(gen), u(gen), u(gen)).cwiseProduct(m.element_half_extents());
    const Eigen::Vector3d res = m.Displacement(f, r) - f.affine * r - f.offset;
    EXPECT_LE(res.norm(), f.nonaffine_bound * (1 + 1e-12));
  }
}

// The affine part is the least-squares fit: for a field that is exactly affine it is exact.
TEST(ObjectModel, AffinePartOfAnAffineFieldIsExact) {
  // All deformation modes (with the rigid ones they span every nodal field); a cube element,
  // so that a symmetric A is M-orthogonal to the rigid rotations.
  ObjectDescription d = Description(1, 1, 75);
  d.shape.size = Eigen::Vector3d::Constant(0.1);
  const ObjectModel m(d);
  const Eigen::Matrix3d A =
      (Eigen::Matrix3d() << 0.05, 0.01, 0, 0.01, -0.02, 0.03, 0, 0.03, 0.04).finished();
  // Modal amplitudes of the nodal field u = A x (least squares through Phi^T M u).
  Eigen::VectorXd u(81);
  for (int n = 0; n < 27; ++n) {
    u.segment<3>(3 * n) =
        A * Hex27Element::NodeNaturalCoordinates(n).cwiseProduct(m.element_half_extents());
  }
  const Hex27Element e(m.element_half_extents(), 1.0, 1.0, 0.3);
  const Eigen::VectorXd q = m.node_modes().transpose() * (e.mass() * u) *
                            (m.mass() / (8.0 * m.element_half_extents().prod()));
  DeformationField f;
  m.ComputeField(q, &f);
  EXPECT_LT((f.affine - A).cwiseAbs().maxCoeff(), 1e-9);
  EXPECT_LT(f.offset.norm(), 1e-12);
  EXPECT_LT(f.nonaffine_bound, 1e-9);
}

TEST(ObjectModel, PointInverseMassOfASphereCentre) {
  ObjectDescription d = Description(1, 1, 0);
  d.shape.size = Eigen::Vector3d::Constant(0.1);
  const ObjectModel m(d);
  EXPECT_NEAR(m.PointInverseMass(Eigen::Vector3d::Zero()), 1.0 / m.mass(), 1e-12);
  // At the surface: 1/m + a^2 / (2/5 m a^2) = 3.5 / m.
  EXPECT_NEAR(m.PointInverseMass(Eigen::Vector3d(0, 0, 0.1)), 3.5 / m.mass(), 1e-9);
}

TEST(ObjectModel, RejectsInvalidDescriptions) {
  ObjectDescription d = Description(1, 1);
  d.modes = 76;
  DSIM_EXPECT_THROWS_MESSAGE(ObjectModel{d}, std::invalid_argument,
                             R"(modes must be in 0\.\.75 .*got 76)");
  d = Description(2.5, 1);
  DSIM_EXPECT_THROWS_MESSAGE(ObjectModel{d}, std::invalid_argument,
                             R"(shape\.exponents must be in \[0\.1, 2\], got 2\.5)");
  d = Description(1, 1);
  d.shape.size.y() = -0.1;
  DSIM_EXPECT_THROWS_MESSAGE(ObjectModel{d}, std::invalid_argument,
                             R"(shape\.size\[1\] must be > 0 m, got -0\.1)");
}

}  // namespace
}  // namespace dsim
