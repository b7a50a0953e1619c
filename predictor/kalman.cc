#include "predictor/kalman.h"

#include <Eigen/Cholesky>
#include <Eigen/LU>
#include <cmath>
#include <stdexcept>
#include <string>

namespace dsim::predictor {
namespace {

constexpr double kLog2Pi = 1.8378770664093453;
// Initial spread of the unobserved derivatives: a tracked hand moves at up to a few m/s and
// accelerates at up to some tens of m/s^2.
constexpr double kInitialVelocitySigma = 3.0;       // m/s
constexpr double kInitialAccelerationSigma = 30.0;  // m/s^2

// The observed blocks of a covariance P (H picks each axis's position): S = H P H' + R and,
// if wanted, P H'.
void ObservedBlocks(const KMatrix& P, int order, const Eigen::Vector3d& r, Eigen::Matrix3d* S,
                    KGain* PHt) {
  if (PHt) PHt->resize(P.rows(), 3);
  for (int a = 0; a < 3; ++a) {
    if (PHt) PHt->col(a) = P.col(a * order);
    for (int b = 0; b < 3; ++b) (*S)(a, b) = P(a * order, b * order);
    (*S)(a, a) += r(a);
  }
}

// The normalised innovation squared and the log-likelihood of in->gamma under in->S.
void Score(const Eigen::LLT<Eigen::Matrix3d>& llt, Innovation* in) {
  in->nis = in->gamma.dot(llt.solve(in->gamma));
  const Eigen::Matrix3d L = llt.matrixL();
  const double log_det = 2.0 * (std::log(L(0, 0)) + std::log(L(1, 1)) + std::log(L(2, 2)));
  in->log_likelihood = -0.5 * (in->nis + log_det + 3 * kLog2Pi);
}

// The filter's axes are independent (block-diagonal F and Q, diagonal R, a diagonal start), so
// its covariance stays block-diagonal, one order x order block per axis, and every step works
// on those blocks alone: a 9-state update is three 3-state ones.
using AxisMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, 3, 3>;

AxisMatrix AxisTransition(int order, double dt) {
  AxisMatrix F = AxisMatrix::Identity(order, order);
  if (order > 1) F(0, 1) = dt;
  if (order > 2) {
    F(1, 2) = dt;
    F(0, 2) = 0.5 * dt * dt;
  }
  return F;
}

// White noise of density q on derivative N-1 (N = order), integrated over dt:
// Q_ij = q dt^(2N-1-i-j) / ((2N-1-i-j) (N-1-i)! (N-1-j)!).
AxisMatrix AxisNoise(int N, double q, double dt) {
  double power[6] = {1, dt, dt * dt, 0, 0, 0};
  for (int k = 3; k < 6; ++k) power[k] = power[k - 1] * dt;
  static constexpr double kFactorial[3] = {1, 1, 2};
  AxisMatrix Q(N, N);
  for (int i = 0; i < N; ++i) {
    for (int j = 0; j < N; ++j) {
      const int p = 2 * N - 1 - i - j;
      Q(i, j) = q * power[p] / (p * kFactorial[N - 1 - i] * kFactorial[N - 1 - j]);
    }
  }
  return Q;
}

}  // namespace

KinematicFilter::KinematicFilter(int order, const KinematicNoise& noise, CovarianceMode mode,
                                 double nominal_dt)
    : order_(order), noise_(noise), mode_(mode) {
  if (order < 1 || order > 3)
    throw std::invalid_argument("kinematic filter order must be 1, 2 or 3, not " +
                                std::to_string(order));
  if (!(noise.q.array() > 0).all() || !(noise.r.array() > 0).all() || !noise.q.allFinite() ||
      !noise.r.allFinite())
    throw std::invalid_argument("kinematic filter noise q and r must be positive and finite");
  if (mode == CovarianceMode::kSteadyState) {
    if (!(nominal_dt > 0) || !std::isfinite(nominal_dt))
      throw std::invalid_argument("steady-state filter needs a nominal interval > 0");
    steady_ = SolveDare(order, noise, nominal_dt);
  }
  x_ = KVector::Zero(dim());
  P_ = KMatrix::Identity(dim(), dim());
}

KMatrix KinematicFilter::Transition(double dt) const {
  KMatrix F = KMatrix::Zero(dim(), dim());
  for (int a = 0; a < 3; ++a)
    F.block(Index(a, 0), Index(a, 0), order_, order_) = AxisTransition(order_, dt);
  return F;
}

KMatrix KinematicFilter::ProcessNoise(double dt) const {
  KMatrix Q = KMatrix::Zero(dim(), dim());
  for (int a = 0; a < 3; ++a)
    Q.block(Index(a, 0), Index(a, 0), order_, order_) = AxisNoise(order_, noise_.q(a), dt);
  return Q;
}

void KinematicFilter::Initialize(double t, const Eigen::Vector3d& y) {
  t_ = t;
  x_ = KVector::Zero(dim());
  P_ = KMatrix::Zero(dim(), dim());
  for (int a = 0; a < 3; ++a) {
    x_(Index(a, 0)) = y(a);
    P_(Index(a, 0), Index(a, 0)) = noise_.r(a);
    if (order_ > 1) P_(Index(a, 1), Index(a, 1)) = kInitialVelocitySigma * kInitialVelocitySigma;
    if (order_ > 2)
      P_(Index(a, 2), Index(a, 2)) = kInitialAccelerationSigma * kInitialAccelerationSigma;
  }
  if (mode_ == CovarianceMode::kSteadyState) P_ = steady_.posterior;
  initialized_ = true;
}

void KinematicFilter::Propagate(double t, KVector* x, KMatrix* P) const {
  PropagateFrom(t_, x_, P_, t, x, P);
}

void KinematicFilter::PropagateFrom(double t_from, const KVector& x_from, const KMatrix& P_from,
                                    double t, KVector* x, KMatrix* P) const {
  const double dt = t - t_from;
  const AxisMatrix F = AxisTransition(order_, dt);
  const int n = order_;
  x->resize(dim());
  if (P) P->setZero(dim(), dim());
  for (int a = 0; a < 3; ++a) {
    const int o = Index(a, 0);
    x->segment(o, n) = F * x_from.segment(o, n);
    if (P)
      P->block(o, o, n, n) =
          F * P_from.block(o, o, n, n) * F.transpose() + AxisNoise(n, noise_.q(a), dt);
  }
}

Innovation KinematicFilter::Innovate(double t, const Eigen::Vector3d& y) const {
  return InnovateFrom(t_, x_, P_, t, y);
}

Innovation KinematicFilter::InnovateFrom(double t_from, const KVector& x_from,
                                         const KMatrix& P_from, double t,
                                         const Eigen::Vector3d& y) const {
  KVector x;
  KMatrix P;
  PropagateFrom(t_from, x_from, P_from, t, &x, &P);
  Innovation in;
  for (int a = 0; a < 3; ++a) in.gamma(a) = y(a) - x(Index(a, 0));
  ObservedBlocks(P, order_, noise_.r, &in.S, nullptr);
  Score(Eigen::LLT<Eigen::Matrix3d>(in.S), &in);
  return in;
}

Innovation KinematicFilter::Update(double t, const Eigen::Vector3d& y) {
  if (!initialized_) {
    Initialize(t, y);
    return {};
  }
  const double dt = t - t_;
  const int n = order_;
  const AxisMatrix F = AxisTransition(n, dt);
  Innovation in;
  in.S.setZero();
  if (mode_ == CovarianceMode::kSteadyState) {
    KVector x_prior(dim());
    for (int a = 0; a < 3; ++a) x_prior.segment(Index(a, 0), n) = F * x_.segment(Index(a, 0), n);
    for (int a = 0; a < 3; ++a) in.gamma(a) = y(a) - x_prior(Index(a, 0));
    ObservedBlocks(steady_.prior, order_, noise_.r, &in.S, nullptr);
    x_ = x_prior + steady_.gain * in.gamma;
    P_ = steady_.posterior;
    Score(Eigen::LLT<Eigen::Matrix3d>(in.S), &in);
  } else {
    // Per axis: prior, scalar innovation variance, gain, and the Joseph form
    // (I - K H) P (I - K H)' + K r K', symmetric and positive by construction.
    for (int a = 0; a < 3; ++a) {
      const int o = Index(a, 0);
      const Eigen::Matrix<double, Eigen::Dynamic, 1, 0, 3, 1> xp = F * x_.segment(o, n);
      const AxisMatrix P = F * P_.block(o, o, n, n) * F.transpose() + AxisNoise(n, noise_.q(a), dt);
      const double S = P(0, 0) + noise_.r(a);
      const Eigen::Matrix<double, Eigen::Dynamic, 1, 0, 3, 1> K = P.col(0) / S;
      in.gamma(a) = y(a) - xp(0);
      in.S(a, a) = S;
      x_.segment(o, n) = xp + K * in.gamma(a);
      AxisMatrix IKH = AxisMatrix::Identity(n, n);
      IKH.col(0) -= K;
      AxisMatrix Pn = IKH * P * IKH.transpose() + noise_.r(a) * K * K.transpose();
      P_.block(o, o, n, n) = 0.5 * (Pn + Pn.transpose());
    }
    in.nis = 0;
    double log_det = 0;
    for (int a = 0; a < 3; ++a) {
      in.nis += in.gamma(a) * in.gamma(a) / in.S(a, a);
      log_det += std::log(in.S(a, a));
    }
    in.log_likelihood = -0.5 * (in.nis + log_det + 3 * kLog2Pi);
  }
  t_ = t;
  return in;
}

KinematicPrediction KinematicFilter::Predict(double lead) const {
  KinematicPrediction out;
  if (!initialized_) return out;
  // Position and velocity, and the position variance f0' P f0 + Q_00 (f0: F's first row).
  const AxisMatrix F = AxisTransition(order_, lead);
  const int n = order_;
  for (int a = 0; a < 3; ++a) {
    const int o = Index(a, 0);
    const auto xa = x_.segment(o, n);
    out.position(a) = F.row(0).dot(xa);
    out.velocity(a) = n > 1 ? F.row(1).dot(xa) : 0.0;
    out.position_covariance(a, a) = F.row(0) * P_.block(o, o, n, n) * F.row(0).transpose() +
                                    AxisNoise(n, noise_.q(a), lead)(0, 0);
  }
  return out;
}

void KinematicFilter::ShiftPosition(const Eigen::Vector3d& d) {
  for (int a = 0; a < 3; ++a) x_(Index(a, 0)) -= d(a);
}

SteadyState KinematicFilter::SolveDare(int order, const KinematicNoise& noise, double dt) {
  const KinematicFilter f(order, noise);
  const KMatrix F = f.Transition(dt), Q = f.ProcessNoise(dt);
  const int n = f.dim();
  KMatrix P = Q + KMatrix::Identity(n, n);
  SteadyState s;
  Eigen::Matrix3d S;
  KGain PHt;
  for (s.iterations = 1; s.iterations <= 1000000; ++s.iterations) {
    ObservedBlocks(P, order, noise.r, &S, &PHt);
    const KGain K = S.llt().solve(PHt.transpose()).transpose();
    KMatrix Pp = P - K * PHt.transpose();  // (I - K H) P
    Pp = 0.5 * (Pp + Pp.transpose());
    KMatrix next = F * Pp * F.transpose() + Q;
    next = 0.5 * (next + next.transpose());
    const double change = (next - P).norm() / std::max(P.norm(), 1e-300);
    P = next;
    if (change < 1e-14) break;
  }
  s.prior = P;
  ObservedBlocks(P, order, noise.r, &S, &PHt);
  s.gain = S.llt().solve(PHt.transpose()).transpose();
  s.posterior = P - s.gain * PHt.transpose();
  s.posterior = 0.5 * (s.posterior + s.posterior.transpose());
  return s;
}

}  // namespace dsim::predictor
