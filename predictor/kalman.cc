#include "predictor/kalman.h"

#include <cmath>
#include <stdexcept>
#include <string>

#include <Eigen/Cholesky>
#include <Eigen/LU>

namespace dsim::predictor {
namespace {

double Factorial(int n) {
  double f = 1;
  for (int i = 2; i <= n; ++i) f *= i;
  return f;
}

constexpr double kLog2Pi = 1.8378770664093453;
// Initial spread of the unobserved derivatives: a tracked hand moves at up to a few m/s and
// accelerates at up to some tens of m/s^2.
constexpr double kInitialVelocitySigma = 3.0;       // m/s
constexpr double kInitialAccelerationSigma = 30.0;  // m/s^2

// The observed blocks of a covariance P (H picks each axis's position): S = H P H' + R and,
// if wanted, P H'.
void ObservedBlocks(const KMatrix& P, int order, const Eigen::Vector3d& r, Eigen::Matrix3d* S, KGain* PHt) {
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

}  // namespace

KinematicFilter::KinematicFilter(int order, const KinematicNoise& noise, CovarianceMode mode, double nominal_dt)
    : order_(order), noise_(noise), mode_(mode) {
  if (order < 1 || order > 3) throw std::invalid_argument("kinematic filter order must be 1, 2 or 3, not " + std::to_string(order));
  if (!(noise.q.array() > 0).all() || !(noise.r.array() > 0).all() || !noise.q.allFinite() || !noise.r.allFinite())
    throw std::invalid_argument("kinematic filter noise q and r must be positive and finite");
  if (mode == CovarianceMode::kSteadyState) {
    if (!(nominal_dt > 0) || !std::isfinite(nominal_dt)) throw std::invalid_argument("steady-state filter needs a nominal interval > 0");
    steady_ = SolveDare(order, noise, nominal_dt);
  }
  x_ = KVector::Zero(dim());
  P_ = KMatrix::Identity(dim(), dim());
}

KMatrix KinematicFilter::Transition(double dt) const {
  KMatrix F = KMatrix::Zero(dim(), dim());
  for (int a = 0; a < 3; ++a) {
    for (int i = 0; i < order_; ++i) {
      for (int j = i; j < order_; ++j) F(Index(a, i), Index(a, j)) = std::pow(dt, j - i) / Factorial(j - i);
    }
  }
  return F;
}

KMatrix KinematicFilter::ProcessNoise(double dt) const {
  // White noise of density q on derivative N-1 (N = order), integrated over dt:
  // Q_ij = q dt^(2N-1-i-j) / ((2N-1-i-j) (N-1-i)! (N-1-j)!).
  KMatrix Q = KMatrix::Zero(dim(), dim());
  const int N = order_;
  for (int a = 0; a < 3; ++a) {
    for (int i = 0; i < N; ++i) {
      for (int j = 0; j < N; ++j) {
        const int p = 2 * N - 1 - i - j;
        Q(Index(a, i), Index(a, j)) = noise_.q(a) * std::pow(dt, p) / (p * Factorial(N - 1 - i) * Factorial(N - 1 - j));
      }
    }
  }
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
    if (order_ > 2) P_(Index(a, 2), Index(a, 2)) = kInitialAccelerationSigma * kInitialAccelerationSigma;
  }
  if (mode_ == CovarianceMode::kSteadyState) P_ = steady_.posterior;
  initialized_ = true;
}

void KinematicFilter::Propagate(double t, KVector* x, KMatrix* P) const { PropagateFrom(t_, x_, P_, t, x, P); }

void KinematicFilter::PropagateFrom(double t_from, const KVector& x_from, const KMatrix& P_from, double t, KVector* x,
                                    KMatrix* P) const {
  const double dt = t - t_from;
  const KMatrix F = Transition(dt);
  *x = F * x_from;
  if (P) *P = F * P_from * F.transpose() + ProcessNoise(dt);
}

Innovation KinematicFilter::Innovate(double t, const Eigen::Vector3d& y) const { return InnovateFrom(t_, x_, P_, t, y); }

Innovation KinematicFilter::InnovateFrom(double t_from, const KVector& x_from, const KMatrix& P_from, double t,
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
  const KMatrix F = Transition(dt);
  const KVector x_prior = F * x_;
  Innovation in;
  for (int a = 0; a < 3; ++a) in.gamma(a) = y(a) - x_prior(Index(a, 0));
  if (mode_ == CovarianceMode::kSteadyState) {
    ObservedBlocks(steady_.prior, order_, noise_.r, &in.S, nullptr);
    x_ = x_prior + steady_.gain * in.gamma;
    P_ = steady_.posterior;
    Score(Eigen::LLT<Eigen::Matrix3d>(in.S), &in);
  } else {
    const KMatrix P = F * P_ * F.transpose() + ProcessNoise(dt);
    KGain PHt;  // P H'
    ObservedBlocks(P, order_, noise_.r, &in.S, &PHt);
    const Eigen::LLT<Eigen::Matrix3d> llt(in.S);
    const KGain K = llt.solve(PHt.transpose()).transpose();  // P H' S^-1
    x_ = x_prior + K * in.gamma;
    // Joseph form: (I - K H) P (I - K H)' + K R K', symmetric and positive by construction.
    KMatrix IKH = KMatrix::Identity(dim(), dim());
    for (int a = 0; a < 3; ++a) IKH.col(Index(a, 0)) -= K.col(a);
    P_ = IKH * P * IKH.transpose() + K * noise_.r.asDiagonal() * K.transpose();
    P_ = 0.5 * (P_ + P_.transpose());
    Score(llt, &in);
  }
  t_ = t;
  return in;
}

KinematicPrediction KinematicFilter::Predict(double lead) const {
  KinematicPrediction out;
  if (!initialized_) return out;
  KVector x;
  KMatrix P;
  Propagate(t_ + lead, &x, &P);
  for (int a = 0; a < 3; ++a) {
    out.position(a) = x(Index(a, 0));
    out.velocity(a) = order_ > 1 ? x(Index(a, 1)) : 0.0;
    for (int b = 0; b < 3; ++b) out.position_covariance(a, b) = P(Index(a, 0), Index(b, 0));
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
