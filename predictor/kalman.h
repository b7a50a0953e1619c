// Kinematic Kalman filters of a 3-D point (thesis section 3.1): per axis the position and its
// first order-1 derivatives, driven by white noise on the highest one, observed in position.
// Order 3 is the thesis's 9-state constant-acceleration model X = (Px,Vx,Ax,Py,Vy,Ay,Pz,Vz,Az)
// with H = [I 0 0] per axis; orders 1 and 2 (constant position, constant velocity) are the
// other members of the multiple-model bank (section 3.3).
//
// The standard discrete filter, not a literal reading of the thesis's text: the observation
// is h(X) = H X at the sample's own time (eq. 3.13 adds a dt look-ahead), the transition is
// the exact Phi(dt) of the kinematic chain (eq. 3.11's I + F dt is its first-order part), the
// process noise is the exact discretisation of the white-noise spectral density q over the
// actual sample interval (trackers jitter and drop samples), the covariance follows eqs.
// 3.9-3.10 (in Joseph form), and the steady-state option is the solution of the *discrete*
// algebraic Riccati equation (eq. 3.7 is the continuous one).
#pragma once

#include <Eigen/Core>

namespace dsim::predictor {

// Per axis: q, the spectral density of the white noise on the highest derivative (order 3:
// jerk, m^2/s^5; order 2: acceleration, m^2/s^3; order 1: velocity, m^2/s), and r, the
// variance of a position measurement (m^2).
struct KinematicNoise {
  Eigen::Vector3d q = Eigen::Vector3d::Constant(1.0);
  Eigen::Vector3d r = Eigen::Vector3d::Constant(1e-6);
};

enum class CovarianceMode {
  kTimeVarying,  // P and K recomputed every sample from the actual interval (eqs. 3.9-3.11)
  kSteadyState,  // the gain of the discrete algebraic Riccati solution at the nominal interval
};

using KVector = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, 9, 1>;
using KMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, 9, 9>;
using KGain = Eigen::Matrix<double, Eigen::Dynamic, 3, 0, 9, 3>;

struct Innovation {
  Eigen::Vector3d gamma = Eigen::Vector3d::Zero();  // y - H x_prior (m)
  Eigen::Matrix3d S = Eigen::Matrix3d::Identity();  // its covariance H P H' + R (m^2)
  double nis = 0;                                   // gamma' S^-1 gamma
  double log_likelihood = 0;                        // log N(gamma; 0, S)
};

struct KinematicPrediction {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();
  Eigen::Matrix3d position_covariance = Eigen::Matrix3d::Zero();
};

struct SteadyState {
  KMatrix prior;  // P* solving the discrete algebraic Riccati equation
  KMatrix posterior;
  KGain gain;  // K = P* H' (H P* H' + R)^-1
  int iterations = 0;
};

class KinematicFilter {
 public:
  // order 1..3; nominal_dt is used by the steady-state mode only.
  KinematicFilter(int order, const KinematicNoise& noise,
                  CovarianceMode mode = CovarianceMode::kTimeVarying, double nominal_dt = 0.01);

  int order() const { return order_; }
  int dim() const { return 3 * order_; }
  const KinematicNoise& noise() const { return noise_; }
  bool initialized() const { return initialized_; }
  double time() const { return t_; }
  const KVector& state() const { return x_; }
  const KMatrix& covariance() const { return P_; }

  void Reset() { initialized_ = false; }
  // Starts at rest at y (position variance r, wide velocity and acceleration variances).
  void Initialize(double t, const Eigen::Vector3d& y);
  // The transition and process noise over dt (state order per axis: p, v, a).
  KMatrix Transition(double dt) const;
  KMatrix ProcessNoise(double dt) const;
  // The state and covariance propagated from the posterior to time t (t >= time()).
  void Propagate(double t, KVector* x, KMatrix* P) const;
  // The innovation of a measurement y at time t against the propagated posterior.
  Innovation Innovate(double t, const Eigen::Vector3d& y) const;
  // The same from an earlier posterior (x, P at t_from) of this filter, as the multiple-model
  // bank keeps them for its lead-delayed innovations.
  Innovation InnovateFrom(double t_from, const KVector& x, const KMatrix& P, double t,
                          const Eigen::Vector3d& y) const;
  // Propagates to t and corrects with y; returns the innovation (initialises on first use).
  Innovation Update(double t, const Eigen::Vector3d& y);
  // Prediction `lead` seconds after the latest sample, from the posterior.
  KinematicPrediction Predict(double lead) const;
  // Moves the position estimate by -d (the orientation filter re-linearises this way).
  void ShiftPosition(const Eigen::Vector3d& d);

  // Discrete algebraic Riccati solution for interval dt (by iteration of the Riccati
  // recursion to a fixed point).
  static SteadyState SolveDare(int order, const KinematicNoise& noise, double dt);

 private:
  int Index(int axis, int derivative) const { return axis * order_ + derivative; }
  void PropagateFrom(double t_from, const KVector& x_from, const KMatrix& P_from, double t,
                     KVector* x, KMatrix* P) const;

  int order_;
  KinematicNoise noise_;
  CovarianceMode mode_;
  SteadyState steady_;
  bool initialized_ = false;
  double t_ = 0;
  KVector x_;
  KMatrix P_;
};

}  // namespace dsim::predictor
