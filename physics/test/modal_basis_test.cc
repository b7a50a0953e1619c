#include "physics/modal_basis.h"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <Eigen/Eigenvalues>
#include <cmath>

#include "physics/hex27_element.h"
#include "physics/object_model.h"

namespace dsim {
namespace {

ObjectDescription Ellipsoid(double E = 2e5, double rho = 1000, double scale = 1.0) {
  ObjectDescription d;
  d.id = 1;
  d.shape.size = Eigen::Vector3d(0.1, 0.13, 0.2) * scale;
  d.material.youngs_modulus = E;
  d.material.density = rho;
  d.modes = 12;
  return d;
}

TEST(ModalBasis, MassOrthonormalAndStiffnessDiagonal) {
  const ObjectModel model(Ellipsoid());
  EXPECT_LT(model.basis().orthonormality_residual, 1e-9);
  EXPECT_LT(model.basis().stiffness_residual, 1e-9);
  EXPECT_EQ(model.basis().rigid_modes, 6);
  EXPECT_EQ(model.mode_count(), 12);
  // Deformation modes are ascending and strictly positive.
  for (int k = 0; k < model.mode_count(); ++k) {
    EXPECT_GT(model.omega()(k), 0.0);
    if (k) {
      EXPECT_GE(model.omega()(k), model.omega()(k - 1));
    }
  }
}

TEST(ModalBasis, ExactlySixRigidModes) {
  for (double nu : {0.0, 0.3, 0.45}) {
    const Hex27Element e(Eigen::Vector3d(0.2, 0.1, 0.05), 500, 1e6, nu);
    const ModalBasis b = ComputeModalBasis(e.mass(), e.stiffness());
    EXPECT_EQ(b.rigid_modes, 6) << "nu " << nu;
    EXPECT_GT(b.eigenvalues(6), 1e-3 * b.eigenvalues(7));
  }
}

// omega ~ sqrt(E / rho) / L: quadrupling E doubles every frequency, quadrupling rho halves it,
// doubling every length halves it.
TEST(ModalBasis, FrequenciesScaleWithSqrtEOverRhoOverLength) {
  const ObjectModel base(Ellipsoid());
  const ObjectModel stiff(Ellipsoid(8e5));
  const ObjectModel heavy(Ellipsoid(2e5, 4000));
  const ObjectModel big(Ellipsoid(2e5, 1000, 2.0));
  for (int k = 0; k < base.mode_count(); ++k) {
    const double w = base.omega()(k);
    EXPECT_NEAR(stiff.omega()(k), 2.0 * w, 1e-9 * w);
    EXPECT_NEAR(heavy.omega()(k), 0.5 * w, 1e-9 * w);
    EXPECT_NEAR(big.omega()(k), 0.5 * w, 1e-9 * w);
  }
}

TEST(ModalBasis, SymmetricShapesGiveRepeatedEigenvalues) {
  ObjectDescription sphere = Ellipsoid();
  sphere.shape.size = Eigen::Vector3d::Constant(0.1);
  const ObjectModel model(sphere);
  // Cubic symmetry of the fitted element: the lowest deformation frequency is a pair
  // (the unit cube reference: 2.14834 x2), followed by a triple.
  const Eigen::VectorXd& w = model.omega();
  EXPECT_NEAR(w(0), w(1), 1e-9 * w(0));
  EXPECT_GT(w(2) - w(1), 1e-3 * w(0));
  EXPECT_NEAR(w(2), w(3), 1e-9 * w(2));
  EXPECT_NEAR(w(3), w(4), 1e-9 * w(2));
  // An axisymmetric ellipsoid (a1 = a2) keeps x-y pairs.
  ObjectDescription axi = Ellipsoid();
  axi.shape.size = Eigen::Vector3d(0.1, 0.1, 0.2);
  const ObjectModel m2(axi);
  int pairs = 0;
  for (int k = 0; k + 1 < m2.mode_count(); ++k) {
    if (std::abs(m2.omega()(k + 1) - m2.omega()(k)) < 1e-9 * m2.omega()(k)) ++pairs;
  }
  EXPECT_GE(pairs, 3);
}

// The canonical basis depends only on the eigenspaces: any other eigenbasis (signs flipped,
// degenerate subspaces rotated) canonicalises to the same vectors.
TEST(ModalBasis, CanonicalBasisIsIndependentOfTheSolversChoice) {
  const Hex27Element e(Eigen::Vector3d::Constant(0.5), 1.0, 1.0, 0.3);
  Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> solver(e.stiffness(), e.mass());
  const ModalBasis reference = ComputeModalBasis(e.mass(), e.stiffness());
  Eigen::MatrixXd V = solver.eigenvectors();
  // Rotate each cluster of the reference clustering by a fixed orthogonal matrix.
  const Eigen::VectorXd& lambda = reference.eigenvalues;
  int begin = 0;
  int rotated_clusters = 0;
  while (begin < V.cols()) {
    int end = begin + 1;
    while (end < V.cols() &&
           std::abs(lambda(end) - lambda(begin)) <= 1e-7 * std::abs(lambda(begin)) + 1e-9)
      ++end;
    const int d = end - begin;
    Eigen::MatrixXd G = Eigen::MatrixXd::Random(d, d);
    Eigen::HouseholderQR<Eigen::MatrixXd> qr(G);
    Eigen::MatrixXd Q = qr.householderQ();
    V.middleCols(begin, d) = (V.middleCols(begin, d) * Q).eval();
    V.col(begin) *= -1.0;
    if (d > 1) ++rotated_clusters;
    begin = end;
  }
  EXPECT_GE(rotated_clusters, 6);
  const Eigen::MatrixXd canonical = CanonicalizeModes(lambda, V, e.mass());
  EXPECT_LT((canonical - reference.vectors).cwiseAbs().maxCoeff(), 1e-9);
}

}  // namespace
}  // namespace dsim
