#include "physics/hex27_element.h"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <vector>

#include "test/support/expect_throws.h"

namespace dsim {
namespace {

// Unit cube (half extents 0.5), E = 1, nu = 0.3, rho = 1: the reference spectrum of one
// 27-node element with consistent mass, computed independently (6 significant digits).
TEST(Hex27Element, UnitCubeReferenceFrequencies) {
  const Hex27Element e(Eigen::Vector3d::Constant(0.5), 1.0, 1.0, 0.3);
  Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> solver(e.stiffness(), e.mass(),
                                                                   Eigen::EigenvaluesOnly);
  const Eigen::VectorXd lambda = solver.eigenvalues();
  for (int i = 0; i < 6; ++i) EXPECT_NEAR(lambda(i), 0.0, 1e-10) << i;
  EXPECT_GT(lambda(6), 1.0);
  const std::vector<std::pair<double, int>> expected = {{2.14834, 2}, {2.67511, 3}, {3.03822, 6},
                                                        {3.31565, 3}, {3.39683, 3}, {4.24009, 3}};
  int k = 6;
  for (const auto& [omega, multiplicity] : expected) {
    for (int m = 0; m < multiplicity; ++m, ++k) {
      EXPECT_NEAR(std::sqrt(lambda(k)), omega, 5e-6) << "eigenvalue " << k;
    }
  }
}

TEST(Hex27Element, MassMatrixCarriesTheTotalMass) {
  const Eigen::Vector3d h(0.1, 0.2, 0.3);
  const double rho = 750.0;
  const Hex27Element e(h, rho, 1e5, 0.25);
  const double mass = rho * 8.0 * h.prod();
  for (int axis = 0; axis < 3; ++axis) {
    Eigen::VectorXd u = Eigen::VectorXd::Zero(81);
    for (int n = 0; n < 27; ++n) u(3 * n + axis) = 1.0;  // unit rigid translation
    EXPECT_NEAR(u.dot(e.mass() * u), mass, 1e-12 * mass);
  }
  EXPECT_TRUE(e.mass().isApprox(e.mass().transpose(), 0.0));
}

TEST(Hex27Element, RigidMotionsCostNoStrainEnergy) {
  const Eigen::Vector3d h(0.1, 0.2, 0.3);
  const Hex27Element e(h, 1000, 2e5, 0.3);
  const double scale = e.stiffness().cwiseAbs().maxCoeff() * h.maxCoeff();
  for (int mode = 0; mode < 6; ++mode) {
    Eigen::VectorXd u(81);
    for (int n = 0; n < 27; ++n) {
      const Eigen::Vector3d x = Hex27Element::NodeNaturalCoordinates(n).cwiseProduct(h);
      Eigen::Vector3d d = Eigen::Vector3d::Zero();
      if (mode < 3) {
        d(mode) = 1.0;
      } else {
        d = Eigen::Vector3d::Unit(mode - 3).cross(x);  // infinitesimal rotation
      }
      u.segment<3>(3 * n) = d;
    }
    EXPECT_LT((e.stiffness() * u).norm(), 1e-10 * scale) << "rigid mode " << mode;
  }
}

// Linear fields are represented and integrated exactly by the element, so their Rayleigh
// quotients are those of continuum elasticity: a deviatoric field (x, -y, 0) gives
// omega^2 = 24 mu / (rho L^2), the dilatation (x, y, z) gives omega^2 = 36 K / (rho L^2).
TEST(Hex27Element, LinearFieldsHaveContinuumRayleighQuotients) {
  const double L = 1.0, E = 1.0, nu = 0.3, rho = 1.0;
  const Hex27Element e(Eigen::Vector3d::Constant(L / 2), rho, E, nu);
  const double mu = E / (2 * (1 + nu));
  const double K = E / (3 * (1 - 2 * nu));
  auto rayleigh = [&](auto field) {
    Eigen::VectorXd u(81);
    for (int n = 0; n < 27; ++n) {
      u.segment<3>(3 * n) = field(Hex27Element::NodeNaturalCoordinates(n) * (L / 2));
    }
    return u.dot(e.stiffness() * u) / u.dot(e.mass() * u);
  };
  EXPECT_NEAR(rayleigh([](const Eigen::Vector3d& x) { return Eigen::Vector3d(x.x(), -x.y(), 0); }),
              24 * mu / (rho * L * L), 1e-12);
  EXPECT_NEAR(rayleigh([](const Eigen::Vector3d& x) { return Eigen::Vector3d(x.y(), x.x(), 0); }),
              24 * mu / (rho * L * L), 1e-12);
  EXPECT_NEAR(rayleigh([](const Eigen::Vector3d& x) { return x; }), 36 * K / (rho * L * L), 1e-12);
}

TEST(Hex27Element, ShapeFunctionsInterpolateAndSumToOne) {
  double N[27];
  for (int n = 0; n < 27; ++n) {
    Hex27Element::ShapeFunctions(Hex27Element::NodeNaturalCoordinates(n), N);
    for (int m = 0; m < 27; ++m) EXPECT_DOUBLE_EQ(N[m], m == n ? 1.0 : 0.0);
  }
  Hex27Element::ShapeFunctions(Eigen::Vector3d(0.3, -0.7, 0.11), N);
  double sum = 0;
  for (double v : N) sum += v;
  EXPECT_NEAR(sum, 1.0, 1e-15);
}

TEST(Hex27Element, RejectsInvalidMaterial) {
  DSIM_EXPECT_THROWS_MESSAGE(Hex27Element(Eigen::Vector3d(1, 1, -1), 1, 1, 0.3),
                             std::invalid_argument, "half extents must be > 0");
  DSIM_EXPECT_THROWS_MESSAGE(Hex27Element(Eigen::Vector3d(1, 1, 1), 1, 1, 0.5),
                             std::invalid_argument,
                             R"(poisson_ratio must be in \[0, 0\.5\), got 0\.5)");
  DSIM_EXPECT_THROWS_MESSAGE(Hex27Element(Eigen::Vector3d(1, 1, 1), 0, 1, 0.3),
                             std::invalid_argument, "density must be > 0");
}

}  // namespace
}  // namespace dsim
