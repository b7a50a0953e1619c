#pragma once
// The 27-node triquadratic isoparametric hexahedral element of the thesis (section 2.2.1,
// fig. 2-3), fitted to an axis-aligned box [-h, h] (h = half extents, m).
//
// Nodes sit at natural coordinates xi in {-1, 0, 1}^3, node n = i + 3 j + 9 k for
// xi = (i - 1, j - 1, k - 1); degrees of freedom are ordered (node, axis): dof 3 n + d.
// Shape functions are products of the 1D quadratic Lagrange polynomials
// L0 = xi (xi - 1) / 2, L1 = 1 - xi^2, L2 = xi (xi + 1) / 2.
// The consistent mass M = int rho N^T N dV and the linear-elastic stiffness
// K = int B^T D B dV (isotropic D from E and nu) are integrated with full 3x3x3 Gauss
// quadrature: exact for M and K of this element (2x2x2 would under-integrate K and add
// zero-energy hourglass modes).
#include <Eigen/Core>

namespace dsim {

class Hex27Element {
 public:
  static constexpr int kNodes = 27;
  static constexpr int kDofs = 81;

  // Throws std::invalid_argument for non-positive extents, density or modulus, or a
  // Poisson ratio outside [0, 0.5).
  Hex27Element(const Eigen::Vector3d& half_extents, double density, double youngs_modulus,
               double poisson_ratio);

  const Eigen::Vector3d& half_extents() const { return half_extents_; }
  const Eigen::MatrixXd& mass() const { return mass_; }            // 81 x 81 (kg)
  const Eigen::MatrixXd& stiffness() const { return stiffness_; }  // 81 x 81 (N/m)

  // Natural coordinates of node n.
  static Eigen::Vector3d NodeNaturalCoordinates(int node);

  // N_n(xi) for all 27 nodes.
  static void ShapeFunctions(const Eigen::Vector3d& xi, double N[kNodes]);

  // N_n(xi) and dN_n/dxi (27 x 3).
  static void ShapeFunctionsAndDerivatives(const Eigen::Vector3d& xi, double N[kNodes],
                                           double dN_dxi[kNodes][3]);

 private:
  Eigen::Vector3d half_extents_;
  Eigen::MatrixXd mass_;
  Eigen::MatrixXd stiffness_;
};

}  // namespace dsim
