#include "physics/hex27_element.h"

#include <Eigen/Dense>
#include <cmath>
#include <string>

#include "common/check.h"

namespace dsim {
namespace {

inline void Lagrange1D(double x, double L[3], double dL[3]) {
  L[0] = 0.5 * x * (x - 1.0);
  L[1] = 1.0 - x * x;
  L[2] = 0.5 * x * (x + 1.0);
  dL[0] = x - 0.5;
  dL[1] = -2.0 * x;
  dL[2] = x + 0.5;
}

}  // namespace

Eigen::Vector3d Hex27Element::NodeNaturalCoordinates(int node) {
  DSIM_DEMAND(node >= 0 && node < kNodes);
  return {static_cast<double>(node % 3 - 1), static_cast<double>((node / 3) % 3 - 1),
          static_cast<double>(node / 9 - 1)};
}

void Hex27Element::ShapeFunctions(const Eigen::Vector3d& xi, double N[kNodes]) {
  double Lx[3], Ly[3], Lz[3], d[3];
  Lagrange1D(xi.x(), Lx, d);
  Lagrange1D(xi.y(), Ly, d);
  Lagrange1D(xi.z(), Lz, d);
  for (int k = 0; k < 3; ++k)
    for (int j = 0; j < 3; ++j)
      for (int i = 0; i < 3; ++i) N[i + 3 * j + 9 * k] = Lx[i] * Ly[j] * Lz[k];
}

void Hex27Element::ShapeFunctionsAndDerivatives(const Eigen::Vector3d& xi, double N[kNodes],
                                                double dN[kNodes][3]) {
  double Lx[3], Ly[3], Lz[3], dx[3], dy[3], dz[3];
  Lagrange1D(xi.x(), Lx, dx);
  Lagrange1D(xi.y(), Ly, dy);
  Lagrange1D(xi.z(), Lz, dz);
  for (int k = 0; k < 3; ++k)
    for (int j = 0; j < 3; ++j)
      for (int i = 0; i < 3; ++i) {
        const int n = i + 3 * j + 9 * k;
        N[n] = Lx[i] * Ly[j] * Lz[k];
        dN[n][0] = dx[i] * Ly[j] * Lz[k];
        dN[n][1] = Lx[i] * dy[j] * Lz[k];
        dN[n][2] = Lx[i] * Ly[j] * dz[k];
      }
}

Hex27Element::Hex27Element(const Eigen::Vector3d& h, double rho, double E, double nu)
    : half_extents_(h),
      mass_(Eigen::MatrixXd::Zero(kDofs, kDofs)),
      stiffness_(Eigen::MatrixXd::Zero(kDofs, kDofs)) {
  DSIM_THROW_UNLESS(h.minCoeff() > 0 && h.allFinite(), "element half extents must be > 0");
  DSIM_THROW_UNLESS(rho > 0 && std::isfinite(rho), "density must be > 0");
  DSIM_THROW_UNLESS(E > 0 && std::isfinite(E), "youngs_modulus must be > 0");
  DSIM_THROW_UNLESS(nu >= 0 && nu < 0.5,
                    "poisson_ratio must be in [0, 0.5), got " + std::to_string(nu));
  // Isotropic elasticity in Voigt order (xx, yy, zz, yz, zx, xy), engineering shear.
  const double lambda = E * nu / ((1 + nu) * (1 - 2 * nu));
  const double mu = E / (2 * (1 + nu));
  Eigen::Matrix<double, 6, 6> D = Eigen::Matrix<double, 6, 6>::Zero();
  D.topLeftCorner<3, 3>().setConstant(lambda);
  D.topLeftCorner<3, 3>().diagonal().array() += 2 * mu;
  D.bottomRightCorner<3, 3>().diagonal().setConstant(mu);

  const double gp[3] = {-std::sqrt(0.6), 0.0, std::sqrt(0.6)};
  const double gw[3] = {5.0 / 9.0, 8.0 / 9.0, 5.0 / 9.0};
  const double detJ = h.prod();
  double N[kNodes], dN[kNodes][3];
  Eigen::Matrix<double, 6, kDofs> B;
  Eigen::Matrix<double, kNodes, 1> Nv;
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b)
      for (int c = 0; c < 3; ++c) {
        const double w = gw[a] * gw[b] * gw[c] * detJ;
        ShapeFunctionsAndDerivatives({gp[a], gp[b], gp[c]}, N, dN);
        B.setZero();
        for (int n = 0; n < kNodes; ++n) {
          Nv(n) = N[n];
          const double dx = dN[n][0] / h.x(), dy = dN[n][1] / h.y(), dz = dN[n][2] / h.z();
          B(0, 3 * n + 0) = dx;
          B(1, 3 * n + 1) = dy;
          B(2, 3 * n + 2) = dz;
          B(3, 3 * n + 1) = dz;
          B(3, 3 * n + 2) = dy;
          B(4, 3 * n + 0) = dz;
          B(4, 3 * n + 2) = dx;
          B(5, 3 * n + 0) = dy;
          B(5, 3 * n + 1) = dx;
        }
        stiffness_.noalias() += w * B.transpose() * D * B;
        const Eigen::Matrix<double, kNodes, kNodes> NN = rho * w * Nv * Nv.transpose();
        for (int i = 0; i < kNodes; ++i)
          for (int j = 0; j < kNodes; ++j)
            for (int d = 0; d < 3; ++d) mass_(3 * i + d, 3 * j + d) += NN(i, j);
      }
  // Exact symmetry (quadrature sums are symmetric up to rounding).
  stiffness_ = 0.5 * (stiffness_ + stiffness_.transpose()).eval();
  mass_ = 0.5 * (mass_ + mass_.transpose()).eval();
}

}  // namespace dsim
