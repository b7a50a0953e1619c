#pragma once
// Free vibration modes of a finite element (thesis eq. 2.5): the generalized eigenproblem
// K phi = omega^2 M phi with Phi^T M Phi = I and Phi^T K Phi = Omega^2.
//
// Canonical basis: eigenvectors are unique only up to sign, and within a repeated
// eigenvalue only up to a rotation of the subspace, so two processes (or two Eigen builds)
// could disagree. Every cluster of (nearly) equal eigenvalues is therefore replaced by the
// M-orthonormal basis obtained by projecting fixed, seeded probe vectors onto the cluster's
// subspace (an operation that depends on the subspace only, not on the basis the solver
// returned) followed by M-Gram-Schmidt. Signs follow from the probes.
#include <Eigen/Core>

namespace dsim {

struct ModalBasis {
  Eigen::VectorXd eigenvalues;         // omega^2 (rad^2/s^2), ascending; the rigid ones are ~0
  Eigen::MatrixXd vectors;             // columns: mass-normalised mode shapes (1/sqrt(kg))
  int rigid_modes = 0;                 // eigenvalues below kRigidTolerance * max eigenvalue
  double orthonormality_residual = 0;  // max |Phi^T M Phi - I|
  double stiffness_residual = 0;       // max |Phi^T K Phi - Omega^2| / max eigenvalue

  static constexpr double kRigidTolerance = 1e-9;
  // Relative gap below which neighbouring eigenvalues are treated as one repeated value.
  static constexpr double kClusterTolerance = 1e-7;
};

// Solves the eigenproblem of symmetric K (positive semi-definite) and M (positive definite)
// and canonicalises the basis.
ModalBasis ComputeModalBasis(const Eigen::MatrixXd& mass, const Eigen::MatrixXd& stiffness);

// The canonicalisation step alone: `vectors` are M-orthonormal eigenvectors for ascending
// `eigenvalues`; returns the canonical basis of the same subspaces.
Eigen::MatrixXd CanonicalizeModes(const Eigen::VectorXd& eigenvalues,
                                  const Eigen::MatrixXd& vectors, const Eigen::MatrixXd& mass);

}  // namespace dsim
