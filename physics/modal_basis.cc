#include "physics/modal_basis.h"

#include <Eigen/Dense>
#include <Eigen/Eigenvalues>
#include <cmath>
#include <cstdint>

#include "common/check.h"

namespace dsim {
namespace {

// splitmix64: a fixed, portable sequence, so every platform builds the same probes.
double ProbeValue(uint64_t index) {
  uint64_t z = index * 0x9E3779B97F4A7C15ULL + 0x632BE59BD9B4E019ULL;
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  z = z ^ (z >> 31);
  return static_cast<double>(z >> 11) * (2.0 / 9007199254740992.0) - 1.0;
}

}  // namespace

Eigen::MatrixXd CanonicalizeModes(const Eigen::VectorXd& lambda, const Eigen::MatrixXd& V,
                                  const Eigen::MatrixXd& M) {
  const int n = static_cast<int>(V.rows());
  const int m = static_cast<int>(V.cols());
  DSIM_DEMAND(lambda.size() == m && M.rows() == n && M.cols() == n);
  const double scale = std::max(std::abs(lambda.maxCoeff()), 1e-300);
  Eigen::MatrixXd out(n, m);
  int begin = 0;
  while (begin < m) {
    int end = begin + 1;
    while (end < m && lambda(end) - lambda(end - 1) <=
                          ModalBasis::kClusterTolerance * std::abs(lambda(end - 1)) +
                              ModalBasis::kRigidTolerance * scale) {
      ++end;
    }
    const int d = end - begin;
    const Eigen::MatrixXd Vc = V.middleCols(begin, d);
    const Eigen::MatrixXd MVc = M * Vc;
    for (int j = 0; j < d; ++j) {
      Eigen::VectorXd g(n);
      for (int i = 0; i < n; ++i) g(i) = ProbeValue(static_cast<uint64_t>((begin + j) * n + i));
      Eigen::VectorXd w = Vc * (MVc.transpose() * g);  // M-orthogonal projection onto span
      for (int pass = 0; pass < 2; ++pass) {
        for (int i = 0; i < j; ++i) {
          const auto wi = out.col(begin + i);
          w -= (wi.dot(M * w)) * wi;
        }
      }
      const double norm = std::sqrt(w.dot(M * w));
      DSIM_DEMAND(norm > 1e-12);
      out.col(begin + j) = w / norm;
    }
    begin = end;
  }
  return out;
}

ModalBasis ComputeModalBasis(const Eigen::MatrixXd& M, const Eigen::MatrixXd& K) {
  Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> solver(K, M,
                                                                   Eigen::ComputeEigenvectors);
  DSIM_THROW_UNLESS(solver.info() == Eigen::Success,
                    "modal analysis failed: the mass matrix is not positive definite");
  ModalBasis basis;
  basis.eigenvalues = solver.eigenvalues();
  const double max_lambda = basis.eigenvalues.maxCoeff();
  basis.rigid_modes = 0;
  for (int i = 0; i < basis.eigenvalues.size(); ++i) {
    if (std::abs(basis.eigenvalues(i)) < ModalBasis::kRigidTolerance * max_lambda) {
      basis.eigenvalues(i) = 0.0;
      ++basis.rigid_modes;
    }
  }
  basis.vectors = CanonicalizeModes(basis.eigenvalues, solver.eigenvectors(), M);
  const Eigen::MatrixXd PtMP = basis.vectors.transpose() * M * basis.vectors;
  const Eigen::MatrixXd PtKP = basis.vectors.transpose() * K * basis.vectors;
  basis.orthonormality_residual =
      (PtMP - Eigen::MatrixXd::Identity(PtMP.rows(), PtMP.cols())).cwiseAbs().maxCoeff();
  Eigen::MatrixXd Omega2 = basis.eigenvalues.asDiagonal();
  basis.stiffness_residual = (PtKP - Omega2).cwiseAbs().maxCoeff() / max_lambda;
  return basis;
}

}  // namespace dsim
