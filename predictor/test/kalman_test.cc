#include "predictor/kalman.h"

#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <Eigen/LU>
#include <cmath>
#include <random>

#include "test/support/expect_throws.h"

namespace dsim::predictor {
namespace {

KinematicNoise Noise(double q, double r) {
  KinematicNoise n;
  n.q.setConstant(q);
  n.r.setConstant(r);
  return n;
}

// A quadratic path is a trajectory of the constant-acceleration model without noise, so once
// the initial error has decayed the filter's state is the path's own: every lead is exact.
TEST(Kalman, NoiseFreeQuadraticMotionIsPredictedExactlyAtEveryLeadDespiteJitter) {
  const Eigen::Vector3d p0(0.1, -0.2, 1.0), v0(0.8, 0.3, -1.5), a(-4.0, 2.0, 9.0);
  auto path = [&](double t) -> Eigen::Vector3d { return p0 + v0 * t + 0.5 * a * t * t; };
  KinematicFilter f(3, Noise(50, 1e-6));
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> jitter(0.006, 0.014);  // a 100 Hz tracker that jitters
  double t = 0;
  for (int k = 0; k < 600; ++k) {
    f.Update(t, path(t));
    t += jitter(rng);
  }
  const double t_last = f.time();
  for (double lead : {0.0, 1.0 / 30, 1.0 / 15, 1.0 / 10, 0.5}) {
    const KinematicPrediction p = f.Predict(lead);
    EXPECT_LT((p.position - path(t_last + lead)).norm(), 1e-8) << "lead " << lead;
    EXPECT_LT((p.velocity - (v0 + a * (t_last + lead))).norm(), 1e-6) << "lead " << lead;
  }
}

// Consistency: on the filter's own model (white jerk of density q, noise r) the normalised
// estimation error squared e' P^-1 e of the 9-state, averaged over M independent runs, is
// chi-square with 9 M degrees of freedom divided by M.
TEST(Kalman, NormalisedEstimationErrorStaysInsideItsChiSquareBounds) {
  const double q = 20, r = 1e-6, dt = 0.01;
  const int runs = 50;
  const std::vector<int> checks = {50, 200, 800};
  std::vector<double> nees(checks.size(), 0.0);
  std::mt19937_64 rng(11);
  std::normal_distribution<double> n01(0, 1);
  KinematicFilter model(3, Noise(q, r));
  const KMatrix F = model.Transition(dt), Q = model.ProcessNoise(dt);
  const KMatrix LQ = Q.llt().matrixL();
  for (int run = 0; run < runs; ++run) {
    KinematicFilter f(3, Noise(q, r));
    // Truth starts where the filter's prior says it may (at rest in its uncertainty).
    KVector x = KVector::Zero(9);
    for (int a = 0; a < 3; ++a) {
      x(3 * a + 1) = 3.0 * n01(rng);
      x(3 * a + 2) = 30.0 * n01(rng);
    }
    size_t c = 0;
    for (int k = 0; k <= checks.back(); ++k) {
      Eigen::Vector3d y;
      for (int a = 0; a < 3; ++a) y(a) = x(3 * a) + std::sqrt(r) * n01(rng);
      if (k == 0) {
        f.Initialize(k * dt, y);
      } else {
        f.Update(k * dt, y);
      }
      if (c < checks.size() && k == checks[c]) {
        const KVector e = x - f.state();
        nees[c] += e.dot(f.covariance().ldlt().solve(e)) / runs;
        ++c;
      }
      KVector w(9);
      for (int i = 0; i < 9; ++i) w(i) = n01(rng);
      x = F * x + LQ * w;
    }
  }
  // 99 % two-sided bounds of chi2(9 M) / M, normal approximation (450 dof).
  const double dof = 9.0 * runs, half = 2.576 * std::sqrt(2 * dof);
  for (size_t c = 0; c < checks.size(); ++c) {
    EXPECT_GT(nees[c], (dof - half) / runs) << "sample " << checks[c];
    EXPECT_LT(nees[c], (dof + half) / runs) << "sample " << checks[c];
  }
}

TEST(Kalman, TimeVaryingGainConvergesToTheDiscreteRiccatiSolution) {
  const KinematicNoise noise = Noise(30, 4e-6);
  const double dt = 1.0 / 120;
  const SteadyState s = KinematicFilter::SolveDare(3, noise, dt);
  // The fixed point satisfies the discrete algebraic Riccati equation.
  KinematicFilter f(3, noise);
  const KMatrix F = f.Transition(dt), Q = f.ProcessNoise(dt);
  KMatrix H = KMatrix::Zero(3, 9);
  for (int a = 0; a < 3; ++a) H(a, 3 * a) = 1;
  const KMatrix& P = s.prior;
  const Eigen::Matrix3d S = H * P * H.transpose() + Eigen::Matrix3d(noise.r.asDiagonal());
  const KMatrix rhs = F * (P - P * H.transpose() * S.inverse() * H * P) * F.transpose() + Q;
  EXPECT_LT((rhs - P).norm() / P.norm(), 1e-10);
  // A time-varying filter at that interval ends with the same gain.
  for (int k = 0; k < 4000; ++k) f.Update(k * dt, Eigen::Vector3d::Zero());
  KVector x;
  KMatrix Pp;
  f.Propagate(f.time() + dt, &x, &Pp);
  const Eigen::Matrix3d Sp = H * Pp * H.transpose() + Eigen::Matrix3d(noise.r.asDiagonal());
  const KMatrix K = Pp * H.transpose() * Sp.inverse();
  EXPECT_LT((K - s.gain).norm() / s.gain.norm(), 1e-8);
  // And the steady-state mode uses it from the first sample on.
  KinematicFilter steady(3, noise, CovarianceMode::kSteadyState, dt);
  steady.Update(0, Eigen::Vector3d::Zero());
  steady.Update(dt, Eigen::Vector3d(1e-3, 0, 0));
  EXPECT_NEAR(steady.state()(0), s.gain(0, 0) * 1e-3, 1e-15);
  EXPECT_NEAR(steady.state()(1), s.gain(1, 0) * 1e-3, 1e-12);
}

TEST(Kalman, ProcessNoiseIsTheExactDiscretisationOfWhiteNoise) {
  // Q(dt1 + dt2) = F(dt2) Q(dt1) F(dt2)' + Q(dt2): the same noise however the interval is cut.
  for (int order = 1; order <= 3; ++order) {
    KinematicFilter f(order, Noise(7, 1e-6));
    const KMatrix lhs = f.ProcessNoise(0.03);
    const KMatrix rhs = f.Transition(0.02) * f.ProcessNoise(0.01) * f.Transition(0.02).transpose() +
                        f.ProcessNoise(0.02);
    EXPECT_LT((lhs - rhs).norm(), 1e-12 * lhs.norm()) << "order " << order;
  }
}

TEST(Kalman, RejectsBadNoiseAndOrders) {
  DSIM_EXPECT_THROWS_MESSAGE(KinematicFilter(4, Noise(1, 1)), std::invalid_argument,
                             "order must be 1, 2 or 3, not 4");
  DSIM_EXPECT_THROWS_MESSAGE(KinematicFilter(3, Noise(-1, 1)), std::invalid_argument,
                             "noise q and r must be positive and finite");
  DSIM_EXPECT_THROWS_MESSAGE(KinematicFilter(3, Noise(1, std::nan(""))), std::invalid_argument,
                             "noise q and r must be positive and finite");
}

}  // namespace
}  // namespace dsim::predictor
