// Lead-time predictors of a tracked sensor (thesis chapter 3) behind one interface: the
// Kalman filter, the multiple-model bank (section 3.3) and the baselines the thesis compares
// against (fig. 3-3) plus LaViola's double exponential smoothing predictor (2003).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <deque>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "predictor/kalman.h"
#include "predictor/noise_model.h"

namespace dsim::predictor {

enum class Model { kHold, kConstantVelocity, kSmoothVelocity, kDesp, kKalman, kMultipleModel };

// "hold", "constant_velocity", "smooth_velocity", "desp", "kalman", "multiple_model".
const char* ModelName(Model m);
// Throws std::invalid_argument naming the choices.
Model ParseModel(const std::string& name);
const std::vector<Model>& AllModels();

// Codes of the models on the wire (PredictedPose.model; idl/PredictedPose.idl).
enum ModelCode : uint32_t {
  kCodeHold = 0,
  kCodeConstantVelocity = 1,
  kCodeSmoothVelocity = 2,
  kCodeDesp = 3,
  kCodeKalman = 4,
  kCodeBankConstantPosition = 10,
  kCodeBankConstantVelocity = 11,
  kCodeBankConstantAcceleration = 12,
  kCodeBankManeuver = 13,
  kCodeBankShortMemory = 14,
  kCodeBankHold = 15,  // the bank's hold member: the last sample
  kCodeContact = 16,   // a time-to-contact forecast (predictor/contact.h)
};

struct Prediction {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();
  Eigen::Matrix3d position_covariance = Eigen::Matrix3d::Zero();  // zero where a model has none
  uint32_t model = 0;                                             // ModelCode
};

// The predictor's alarms (PredictionEvent kinds).
struct Alarm {
  enum Kind : uint32_t { kModelSwitch = 1, kInnovationOutlier = 2, kReset = 3, kBraking = 4 };
  Kind kind = kReset;
  double t = 0;             // sample time that raised it (s)
  uint32_t from_model = 0;  // ModelCode
  uint32_t to_model = 0;
  double nis = 0;
  double lead = 0;
};

// Parameters of the fixed baselines and the bank. Defaults are those of `dsim predict-eval`
// (docs/file_formats.md, "Traces and noise models"): smooth_velocity over 4 samples, DESP alpha
// 0.5.
struct PredictorConfig {
  NoiseModel noise;  // the Kalman filter and the bank members
  int smooth_window = 4;
  double desp_alpha = 0.5;
  // Multiple-model bank (section 3.3.2).
  double bank_detection_lead =
      1.0 / 15.0;  // s: the lead whose delayed innovation raises alarms (3.28)
  // s: the leads at which each member's recent squared error is kept; a prediction mixes the
  // members by their errors at the nearest of these (rendering 1/30 s, sound 1/15 s, 1/10 s).
  std::vector<double> bank_score_leads = {1.0 / 30.0, 1.0 / 15.0, 1.0 / 10.0};
  // Mixing weights proportional to 1 / error^power. 1 is Bates and Granger's inverse-MSE
  // combination; 2 leans harder on the best member, which on drum strokes and on hand-held
  // motion alike (predict-eval) lowers the error at every lead.
  double bank_error_power = 2.0;
  // Process noise of the manoeuvre member: the fitted constant-velocity q times this (0: no
  // such member). Hand-held motion fits q ~ 0.06 m^2/s^3, a velocity change of ~0.02 m/s per
  // sample at 120 Hz; a drum stroke changes velocity by ~0.5-1 m/s per sample near the head,
  // which q x 1000 (sqrt(q dt) ~ 0.7 m/s) covers.
  double bank_maneuver_q_scale = 1000;
  double bank_forgetting =
      0.97;  // per sample: score = f * score + log-likelihood (and errors alike)
  double bank_switch_margin = 2.0;  // nats a challenger must lead by to take over
  double bank_outlier_nis = 16.27;  // chi-square 3 dof, 99.9 %: an innovation outlier
  double bank_rearm_nis = 2.37;     // chi-square 3 dof, 50 %: the next outlier may alarm again
  bool bank_mix = true;  // mix members by weight (else the one of least recent error alone)
  // A member that holds the last sample (a velocity taken from a tracker's samples can be
  // worse than none).
  bool bank_hold_member = true;
  // Scale the mixture's step from the last sample by the least-squares factor in [0, 1] of its
  // recent scored predictions at the lead, per size class of the step, and hold where that has
  // lately done worse than the last sample (predictors.cc, class Bank). The sums decay by
  // bank_shrink_forgetting per scored prediction: 0.99, about the last 100 (1.4 s at 72 Hz),
  // for a factor known to about 1 / sqrt(100) = 10 % (0.97, the members' window, lets a few
  // glitches swing it).
  bool bank_shrink = true;
  double bank_shrink_forgetting = 0.99;
  // The bank holds unless its shrunk predictions' recent squared error (the same sums) is below
  // the last sample's divided by this: 1 holds only where they have lately been worse; 3 asks
  // them to have been 1.7 times better in RMS (`prediction_bench --hold-margin`).
  double bank_hold_margin = 1.0;
  // s: no scoring of a prediction whose time falls in a longer gap between samples (as
  // EvalOptions::max_truth_gap_s).
  double bank_score_max_gap_s = 0.1;
  // Braking (the feint of section 3.3.1: a stick stopped just short of the head). The bank's
  // short-memory model is a constant acceleration fitted to the last bank_brake_samples
  // samples by least squares: unlike the filters, whose acceleration lags a stroke by tens of
  // milliseconds, it follows the hand that stops the stick within a few samples. A sample
  // whose fitted deceleration along the motion exceeds bank_brake_sigmas standard deviations
  // of that deceleration under the noise model (ShortMemoryFit::braking_sigma: the position
  // noise of noise.constant_acceleration.r along the motion, through the fit at the samples'
  // own times), at a speed above bank_brake_min_speed, raises a braking alarm: predictions that
  // carried the motion on are wrong. A stroke that hits is not braked (it is at its fastest at
  // the head); a feint stopping 1-3 cm above it brakes at 10-120 m/s^2 over its last
  // centimetres.
  // - 5 samples (33 ms at 120 Hz): with the default noise model (0.31-0.45 mm per axis) the
  //   fit's deceleration has a standard deviation of 2.4-3.4 m/s^2 at 120 Hz (c_5 = 0.53 times
  //   sigma_p / dt^2); a longer window lags the braking, a shorter one is noisier (both cancel
  //   fewer feints or more hits on the drummer's traces).
  // - 2.5 sigma: a false braking alarm on one sample in 160 of steady motion (one-sided normal
  //   tail), each cancelling only the sounds then pending (the last lead before a strike) of a
  //   stick not at its instrument. With the default noise model that is 8.6 m/s^2 for a vertical
  //   stroke (5.9-6.8 m/s^2 along x and y), about the constant 8 m/s^2 it replaces, and below
  //   the gentlest feints' braking. 3 sigma (10.3 m/s^2 vertically, one false alarm in 740
  //   samples) lets the gentlest feints sound: on 9 generated drummers (docs/musicworld.md)
  //   the cancellation leaves 16 false hits where 2.5 sigma leaves 9; 2 sigma cancels hits
  //   (4 missed of 675 where 2.5 and 3 sigma miss 2, as the Kalman schedule alone does).
  int bank_brake_samples = 5;         // 0: no braking alarms
  double bank_brake_sigmas = 2.5;     // standard deviations of the fitted deceleration
  double bank_brake_min_speed = 0.2;  // m/s
};

// The bank's short-memory model: a constant acceleration fitted by least squares to the last
// `samples` samples (no memory beyond them), evaluated at the latest one. Where the filters'
// acceleration lags a drum stroke by tens of milliseconds, it follows the hand within a few
// samples, at the price of more noise.
//
// Its noise: with independent position noise of variance r per axis, the fitted acceleration
// of an axis has variance r [(A^T A)^-1]_aa (A the fit's design matrix at the samples' times,
// acceleration_variance_factor()). For n equally spaced samples dt apart that is
// (c_n sigma_p / dt^2)^2 with c_n = sqrt(720 / (n (n^2 - 1) (n^2 - 4))) (AccelerationSigmaFactor):
// about the middle sample, the quadratic coefficient of a least-squares fit is
// sum_k (u_k^2 - mean u^2) y_k / sum_k (u_k^2 - mean u^2)^2 (u_k = k - (n-1)/2, orthogonal to
// 1 and u), whose variance is sigma_p^2 / (dt^4 S) with S = n (n^2 - 1) (n^2 - 4) / 180, and the
// acceleration is twice that coefficient: c_n = 2 / sqrt(S) (n = 5: S = 14, c_5 = 0.5345).
class ShortMemoryFit {
 public:
  explicit ShortMemoryFit(int samples);
  void Reset();
  void Add(double t, const Eigen::Vector3d& y);
  bool ready() const { return ready_; }  // `samples` samples and a well-posed fit
  double time() const { return recent_.empty() ? 0.0 : recent_.back().first; }
  const Eigen::Vector3d& position() const { return p_; }
  const Eigen::Vector3d& velocity() const { return v_; }
  const Eigen::Vector3d& acceleration() const { return a_; }
  // The deceleration along the motion (m/s^2; negative while speeding up); 0 at rest.
  double braking() const;
  // [(A^T A)^-1] of the acceleration (s^-4): an axis's acceleration variance per unit of its
  // position noise variance, at the fitted samples' times; 0 until ready.
  double acceleration_variance_factor() const { return a_variance_factor_; }
  // The standard deviation of braking() (m/s^2) under independent position noise of variance
  // r_m2 per axis (m^2): sqrt(factor * u^T diag(r) u), u the direction of the motion (the
  // direction taken as given). 0 until ready or at rest.
  double braking_sigma(const Eigen::Vector3d& r_m2) const;

  // c_n: the standard deviation of the acceleration fitted to n equally spaced samples, in units
  // of sigma_p / dt^2 (n >= 3). Throws std::invalid_argument for n < 3.
  static double AccelerationSigmaFactor(int n);

 private:
  int samples_;
  std::deque<std::pair<double, Eigen::Vector3d>> recent_;
  bool ready_ = false;
  Eigen::Vector3d p_ = Eigen::Vector3d::Zero(), v_ = Eigen::Vector3d::Zero(),
                  a_ = Eigen::Vector3d::Zero();
  double a_variance_factor_ = 0;
};

// A position predictor fed with valid samples (finite, time increasing).
class TranslationPredictor {
 public:
  virtual ~TranslationPredictor() = default;
  virtual void Reset() = 0;
  virtual void Add(double t, const Eigen::Vector3d& y, std::vector<Alarm>* alarms) = 0;
  virtual bool ready() const = 0;
  // The position at (latest sample time + lead).
  virtual Prediction Predict(double lead) const = 0;
  // The bank's short-memory model; null for the other predictors.
  virtual const ShortMemoryFit* short_memory() const { return nullptr; }
};

std::unique_ptr<TranslationPredictor> MakeTranslationPredictor(Model model,
                                                               const PredictorConfig& config);

// Orientation (section 3.2): a unit quaternion reference and a constant-acceleration filter of
// the body-frame rotation vector relative to it (rotation vector, angular velocity, angular
// acceleration), re-linearised after every sample: the reference absorbs the estimated
// rotation and the filter's rotation vector restarts at zero. Quaternions here are Eigen's
// (w, x, y, z) with the standard exp map q = (cos(|v|/2), sin(|v|/2) v/|v|); the thesis's
// eqs. 3.21-3.22 swap sin and cos.
class OrientationFilter {
 public:
  explicit OrientationFilter(const KinematicNoise& noise);
  void Reset() { filter_.Reset(); }
  bool initialized() const { return filter_.initialized(); }
  void Update(double t, const Eigen::Quaterniond& q);
  Eigen::Quaterniond Predict(double lead) const;
  Eigen::Vector3d angular_velocity() const;  // body frame, rad/s

 private:
  KinematicFilter filter_;
  Eigen::Quaterniond reference_ = Eigen::Quaterniond::Identity();
};

Eigen::Quaterniond QuaternionExp(const Eigen::Vector3d& v);
Eigen::Vector3d QuaternionLog(const Eigen::Quaterniond& q);  // rotation vector of |angle| <= pi

// Counts of what a SensorPredictor made of its input.
struct InputStats {
  int64_t accepted = 0;
  int64_t non_finite = 0;      // NaN or infinite time, position or orientation: dropped
  int64_t non_increasing = 0;  // time not after the previous sample: dropped
  int64_t bad_quaternion = 0;  // orientation far from unit norm: orientation dropped
  int64_t gaps = 0;            // interval above max_gap_s: the predictor restarted
  int64_t jumps = 0;           // speed above max_speed: the predictor restarted at the new place
};

// The front end of one sensor: validates samples, restarts on gaps and jumps, and predicts
// position (by the chosen model) and orientation. Never returns a non-finite prediction.
class SensorPredictor {
 public:
  SensorPredictor(Model model, const PredictorConfig& config);
  double max_gap_s = 0.25;  // a longer drop-out restarts the filters (s)
  double max_speed = 30.0;  // a faster apparent motion is a jump, not motion (m/s)

  // False if the sample was dropped (counted in stats()).
  bool Add(double t, const Eigen::Vector3d& position, const Eigen::Quaterniond* orientation,
           std::vector<Alarm>* alarms);
  bool ready() const { return have_sample_ && translation_->ready(); }
  Prediction Predict(double lead) const;
  bool has_orientation() const { return orientation_.initialized(); }
  // The bank's short-memory model, ready or not; null unless the model is multiple_model (with
  // bank_brake_samples > 0).
  const ShortMemoryFit* short_memory() const { return translation_->short_memory(); }
  Eigen::Quaterniond PredictOrientation(double lead) const;
  double last_time() const { return last_t_; }
  const InputStats& stats() const { return stats_; }
  Model model() const { return model_; }

 private:
  void Restart(double t, std::vector<Alarm>* alarms);

  Model model_;
  std::unique_ptr<TranslationPredictor> translation_;
  OrientationFilter orientation_;
  bool have_sample_ = false;
  double last_t_ = 0;
  Eigen::Vector3d last_p_ = Eigen::Vector3d::Zero();
  Eigen::Quaterniond last_q_ = Eigen::Quaterniond::Identity();
  InputStats stats_;
};

}  // namespace dsim::predictor
