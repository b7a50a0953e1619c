#include "predictor/predictors.h"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <deque>
#include <limits>
#include <stdexcept>
#include <utility>

namespace dsim::predictor {
namespace {

// hold: the last sample.
class Hold : public TranslationPredictor {
 public:
  void Reset() override { n_ = 0; }
  void Add(double, const Eigen::Vector3d& y, std::vector<Alarm>*) override {
    last_ = y;
    ++n_;
  }
  bool ready() const override { return n_ > 0; }
  Prediction Predict(double) const override {
    Prediction p;
    p.position = last_;
    p.model = kCodeHold;
    return p;
  }

 private:
  Eigen::Vector3d last_ = Eigen::Vector3d::Zero();
  int n_ = 0;
};

// constant_velocity: the line through the last two samples.
class ConstantVelocity : public TranslationPredictor {
 public:
  void Reset() override { n_ = 0; }
  void Add(double t, const Eigen::Vector3d& y, std::vector<Alarm>*) override {
    if (n_ > 0) v_ = (y - y_) / (t - t_);
    t_ = t;
    y_ = y;
    ++n_;
  }
  bool ready() const override { return n_ > 0; }
  Prediction Predict(double lead) const override {
    Prediction p;
    p.velocity = n_ > 1 ? v_ : Eigen::Vector3d::Zero();
    p.position = y_ + lead * p.velocity;
    p.model = kCodeConstantVelocity;
    return p;
  }

 private:
  double t_ = 0;
  Eigen::Vector3d y_ = Eigen::Vector3d::Zero(), v_ = Eigen::Vector3d::Zero();
  int n_ = 0;
};

// smooth_velocity (the thesis's "commonly used" method): the least-squares line through the
// last `window` samples, evaluated at t + lead (their mean plus the line's velocity times the
// time from their mean time).
class SmoothVelocity : public TranslationPredictor {
 public:
  explicit SmoothVelocity(int window) : window_(window) {
    if (window < 2)
      throw std::invalid_argument("smooth_velocity needs a window of at least 2 samples");
  }
  void Reset() override { t_.clear(), y_.clear(); }
  void Add(double t, const Eigen::Vector3d& y, std::vector<Alarm>*) override {
    t_.push_back(t);
    y_.push_back(y);
    if (static_cast<int>(t_.size()) > window_) {
      t_.pop_front();
      y_.pop_front();
    }
  }
  bool ready() const override { return !t_.empty(); }
  Prediction Predict(double lead) const override {
    Prediction p;
    p.model = kCodeSmoothVelocity;
    const double n = static_cast<double>(t_.size());
    double tm = 0;
    Eigen::Vector3d ym = Eigen::Vector3d::Zero();
    for (size_t i = 0; i < t_.size(); ++i) {
      tm += t_[i] / n;
      ym += y_[i] / n;
    }
    double stt = 0;
    Eigen::Vector3d sty = Eigen::Vector3d::Zero();
    for (size_t i = 0; i < t_.size(); ++i) {
      stt += (t_[i] - tm) * (t_[i] - tm);
      sty += (t_[i] - tm) * (y_[i] - ym);
    }
    p.velocity = stt > 0 ? Eigen::Vector3d(sty / stt) : Eigen::Vector3d::Zero();
    p.position = ym + (t_.back() + lead - tm) * p.velocity;
    return p;
  }

 private:
  int window_;
  std::deque<double> t_;
  std::deque<Eigen::Vector3d> y_;
};

// desp: LaViola's double exponential smoothing predictor (2003). Sp = a y + (1-a) Sp',
// Sp2 = a Sp + (1-a) Sp2'; p(t + tau) = (2 + a tau/(1-a)) Sp - (1 + a tau/(1-a)) Sp2 with tau
// in sample periods (the running mean interval, for trackers that jitter).
class Desp : public TranslationPredictor {
 public:
  explicit Desp(double alpha) : a_(alpha) {
    if (!(alpha > 0 && alpha < 1)) throw std::invalid_argument("desp alpha must be in (0, 1)");
  }
  void Reset() override { n_ = 0; }
  void Add(double t, const Eigen::Vector3d& y, std::vector<Alarm>*) override {
    if (n_ == 0) {
      s1_ = s2_ = y;
    } else {
      const double dt = t - t_;
      period_ = n_ == 1 ? dt : 0.9 * period_ + 0.1 * dt;
      s1_ = a_ * y + (1 - a_) * s1_;
      s2_ = a_ * s1_ + (1 - a_) * s2_;
    }
    t_ = t;
    ++n_;
  }
  bool ready() const override { return n_ > 0; }
  Prediction Predict(double lead) const override {
    Prediction p;
    p.model = kCodeDesp;
    const double tau = n_ > 1 && period_ > 0 ? lead / period_ : 0.0;
    const double k = a_ * tau / (1 - a_);
    p.position = (2 + k) * s1_ - (1 + k) * s2_;
    p.velocity = n_ > 1 && period_ > 0 ? Eigen::Vector3d(a_ / (1 - a_) * (s1_ - s2_) / period_)
                                       : Eigen::Vector3d::Zero();
    return p;
  }

 private:
  double a_;
  double t_ = 0, period_ = 0;
  Eigen::Vector3d s1_ = Eigen::Vector3d::Zero(), s2_ = Eigen::Vector3d::Zero();
  int64_t n_ = 0;
};

Prediction FromKinematic(const KinematicPrediction& k, uint32_t code) {
  Prediction p;
  p.position = k.position;
  p.velocity = k.velocity;
  p.position_covariance = k.position_covariance;
  p.model = code;
  return p;
}

// kalman: the constant-acceleration filter.
class Kalman : public TranslationPredictor {
 public:
  explicit Kalman(const KinematicNoise& noise) : f_(3, noise) {}
  void Reset() override { f_.Reset(); }
  void Add(double t, const Eigen::Vector3d& y, std::vector<Alarm>*) override { f_.Update(t, y); }
  bool ready() const override { return f_.initialized(); }
  Prediction Predict(double lead) const override {
    return FromKinematic(f_.Predict(lead), kCodeKalman);
  }

 private:
  KinematicFilter f_;
};

// multiple_model: constant position, velocity and acceleration filters in parallel (thesis
// eqs. 3.25-3.28), and a manoeuvre member: a constant-velocity filter whose process noise is
// bank_maneuver_q_scale times the fitted one, for motion far faster than the noise model was
// fitted on (drum strokes against hand-held motion).
//
// Every sample innovates each member from its posterior of (at least) a lead ago, propagated
// to now: the lead-delayed innovation of eq. 3.28, whose covariance is S (eq. 3.27 writes R).
// - Detection, at bank_detection_lead, among the thesis's three models: each scores the
//   log-likelihood of its innovation, decaying by `forgetting` per sample; the winner changes
//   when a challenger leads by `switch_margin` (a model-switch alarm), and an innovation of the
//   winner far outside S is an outlier alarm.
// - Prediction, at each of bank_score_leads: each member's squared innovation, decaying alike,
//   is its recent squared error at that lead; a prediction at lead l mixes all members with
//   weights proportional to 1 / error^bank_error_power at the scored lead nearest to l. Which
//   model predicts best depends on how far ahead (section 3.3.1), and the likelihood is a poor
//   judge of it: a member with a wide S (the manoeuvre member) is rarely surprised, yet its
//   mean is not the most accurate.
class Bank : public TranslationPredictor {
 public:
  explicit Bank(const PredictorConfig& c) : config_(c), short_memory_(c.bank_brake_samples) {
    for (double l : c.bank_score_leads) {
      if (!(l > 0) || !std::isfinite(l))
        throw std::invalid_argument("bank score leads must be positive and finite");
    }
    if (!(c.bank_detection_lead > 0) || !std::isfinite(c.bank_detection_lead))
      throw std::invalid_argument("bank detection lead must be positive and finite");
    if (!(c.bank_error_power > 0) || !std::isfinite(c.bank_error_power))
      throw std::invalid_argument("bank error power must be positive and finite");
    if (!(c.bank_maneuver_q_scale >= 0) || !std::isfinite(c.bank_maneuver_q_scale))
      throw std::invalid_argument("bank manoeuvre q scale must be >= 0 and finite");
    members_.push_back(Member{KinematicFilter(1, c.noise.constant_position),
                              kCodeBankConstantPosition,
                              true,
                              {},
                              0.0,
                              {}});
    members_.push_back(Member{KinematicFilter(2, c.noise.constant_velocity),
                              kCodeBankConstantVelocity,
                              true,
                              {},
                              0.0,
                              {}});
    members_.push_back(Member{KinematicFilter(3, c.noise.constant_acceleration),
                              kCodeBankConstantAcceleration,
                              true,
                              {},
                              0.0,
                              {}});
    if (!(c.bank_brake_sigmas > 0) || !std::isfinite(c.bank_brake_sigmas))
      throw std::invalid_argument("bank brake sigmas must be positive and finite; got " +
                                  std::to_string(c.bank_brake_sigmas));
    if (!(c.bank_brake_min_speed >= 0) || !std::isfinite(c.bank_brake_min_speed))
      throw std::invalid_argument("bank brake minimum speed must be >= 0 and finite");
    if (c.bank_maneuver_q_scale > 0) {
      KinematicNoise agile = c.noise.constant_velocity;
      agile.q *= c.bank_maneuver_q_scale;
      members_.push_back(Member{KinematicFilter(2, agile), kCodeBankManeuver, false, {}, 0.0, {}});
    }
    leads_ = c.bank_score_leads;
    if (leads_.empty()) leads_.push_back(c.bank_detection_lead);
    max_lead_ = std::max(c.bank_detection_lead, *std::max_element(leads_.begin(), leads_.end()));
    for (size_t k = 0; k < leads_.size(); ++k) {
      if (leads_[k] == c.bank_detection_lead) detection_k_ = static_cast<int>(k);
    }
    for (auto& m : members_) m.sq_error.assign(leads_.size(), 0.0);
    scored_.assign(leads_.size(), 0);
    Reset();
  }
  // A restart (a gap, a jump) clears the filters and the detection, not the members' recent
  // errors: which member predicts best at a lead is a property of the tracker and the motion,
  // not of the segment, and a ranking started afresh would predict with the detection winner
  // (the constant-acceleration filter, a few samples old) for a lead's time after every
  // restart.
  void Reset() override {
    for (auto& m : members_) {
      m.filter.Reset();
      m.history.clear();
      m.score = 0;
    }
    winner_ = 2;
    outlier_ = false;
    short_memory_.Reset();
  }
  void Add(double t, const Eigen::Vector3d& y, std::vector<Alarm>* alarms) override {
    bool detected = false;
    double winner_nis = 0;
    for (size_t i = 0; i < members_.size(); ++i) {
      Member& m = members_[i];
      auto detect = [&](const Innovation& in) {
        m.score = config_.bank_forgetting * m.score + in.log_likelihood;
        if (static_cast<int>(i) == winner_) winner_nis = in.nis;
        detected = true;
      };
      for (size_t k = 0; k < leads_.size(); ++k) {
        const Snapshot* s = Before(m, t - leads_[k]);
        if (!s) continue;
        const Innovation in = m.filter.InnovateFrom(s->t, s->x, s->P, t, y);
        m.sq_error[k] = config_.bank_forgetting * m.sq_error[k] + in.gamma.squaredNorm();
        if (i == 0) ++scored_[k];
        if (m.alarms && static_cast<int>(k) == detection_k_) detect(in);  // the same innovation
      }
      if (m.alarms && detection_k_ < 0) {
        if (const Snapshot* s = Before(m, t - config_.bank_detection_lead))
          detect(m.filter.InnovateFrom(s->t, s->x, s->P, t, y));
      }
      m.filter.Update(t, y);
      m.history.push_back({m.filter.time(), m.filter.state(), m.filter.covariance()});
      // Keep what the next samples may need: everything newer than t - the longest lead, and
      // one older.
      while (m.history.size() > 2 && m.history[1].t <= t - max_lead_) m.history.pop_front();
    }
    if (config_.bank_brake_samples > 0) {
      short_memory_.Add(t, y);
      // The deceleration in standard deviations of its noise (the position noise of the
      // constant-acceleration model, whose kind the short-memory fit is).
      const double sigma = short_memory_.braking_sigma(config_.noise.constant_acceleration.r);
      if (alarms && short_memory_.ready() && sigma > 0 &&
          short_memory_.velocity().norm() > config_.bank_brake_min_speed &&
          short_memory_.braking() > config_.bank_brake_sigmas * sigma) {
        const double z = short_memory_.braking() / sigma;
        alarms->push_back(
            {Alarm::kBraking, t, kCodeBankShortMemory, kCodeBankShortMemory, z * z, 0.0});
      }
    }
    if (!detected) return;
    int best = winner_;
    for (int i = 0; i < static_cast<int>(members_.size()); ++i) {
      if (members_[i].alarms && members_[i].score > members_[best].score) best = i;
    }
    if (best != winner_ &&
        members_[best].score > members_[winner_].score + config_.bank_switch_margin) {
      if (alarms)
        alarms->push_back({Alarm::kModelSwitch, t, members_[winner_].code, members_[best].code,
                           winner_nis, config_.bank_detection_lead});
      winner_ = best;
    }
    // One alarm per excursion: raised above bank_outlier_nis, re-armed below bank_rearm_nis.
    if (!outlier_ && winner_nis > config_.bank_outlier_nis) {
      if (alarms)
        alarms->push_back({Alarm::kInnovationOutlier, t, members_[winner_].code,
                           members_[winner_].code, winner_nis, config_.bank_detection_lead});
      outlier_ = true;
    } else if (outlier_ && winner_nis < config_.bank_rearm_nis) {
      outlier_ = false;
    }
  }
  bool ready() const override { return members_[0].filter.initialized(); }
  const ShortMemoryFit* short_memory() const override {
    return config_.bank_brake_samples > 0 ? &short_memory_ : nullptr;
  }
  // p.model: the member of least recent error at that lead (before any is scored, the
  // detection winner).
  Prediction Predict(double lead) const override {
    const size_t k = NearestLead(lead);
    if (scored_[k] == 0)
      return FromKinematic(members_[winner_].filter.Predict(lead), members_[winner_].code);
    size_t top = 0;
    for (size_t i = 1; i < members_.size(); ++i) {
      if (members_[i].sq_error[k] < members_[top].sq_error[k]) top = i;
    }
    if (!config_.bank_mix)
      return FromKinematic(members_[top].filter.Predict(lead), members_[top].code);
    // Weights (e_top / e_i)^power: 1 for the best member, in (0, 1] for the others.
    constexpr double kTiny = 1e-300;  // errors of exactly zero (noise-free input) weigh alike
    double sum = 0;
    std::vector<double> w(members_.size());
    for (size_t i = 0; i < members_.size(); ++i) {
      sum +=
          (w[i] = std::pow((members_[top].sq_error[k] + kTiny) / (members_[i].sq_error[k] + kTiny),
                           config_.bank_error_power));
    }
    Prediction p;
    p.model = members_[top].code;
    std::vector<KinematicPrediction> kp(members_.size());
    for (size_t i = 0; i < members_.size(); ++i) {
      kp[i] = members_[i].filter.Predict(lead);
      w[i] /= sum;
      p.position += w[i] * kp[i].position;
      p.velocity += w[i] * kp[i].velocity;
    }
    // Mixture covariance: the members' covariances plus the spread of their means.
    for (size_t i = 0; i < members_.size(); ++i) {
      const Eigen::Vector3d d = kp[i].position - p.position;
      p.position_covariance += w[i] * (kp[i].position_covariance + d * d.transpose());
    }
    return p;
  }

 private:
  struct Snapshot {  // a member's posterior
    double t;
    KVector x;
    KMatrix P;
  };
  struct Member {
    KinematicFilter filter;
    uint32_t code = 0;
    bool alarms = false;  // one of the thesis's models, whose switches raise alarms
    std::deque<Snapshot> history;
    double score = 0;              // log-likelihood at the detection lead
    std::vector<double> sq_error;  // per scored lead
  };
  // The newest posterior of m at or before t.
  static const Snapshot* Before(const Member& m, double t) {
    for (auto it = m.history.rbegin(); it != m.history.rend(); ++it) {
      if (it->t <= t) return &*it;
    }
    return nullptr;
  }
  // The scored lead nearest to `lead` by ratio (leads at or below 0 take the shortest).
  size_t NearestLead(double lead) const {
    size_t best = 0;
    double best_d = std::numeric_limits<double>::infinity();
    for (size_t k = 0; k < leads_.size(); ++k) {
      const double d = lead > 0 ? std::abs(std::log(lead / leads_[k])) : leads_[k];
      if (d < best_d) {
        best_d = d;
        best = k;
      }
    }
    return best;
  }
  PredictorConfig config_;
  std::vector<Member> members_;
  std::vector<double> leads_;
  double max_lead_ = 0;
  int detection_k_ = -1;  // the scored lead that is the detection lead, if one is
  int winner_ = 2;
  bool outlier_ = false;
  std::vector<int64_t> scored_;  // per scored lead: samples scored since the reset
  ShortMemoryFit short_memory_;
};

}  // namespace

const char* ModelName(Model m) {
  switch (m) {
    case Model::kHold:
      return "hold";
    case Model::kConstantVelocity:
      return "constant_velocity";
    case Model::kSmoothVelocity:
      return "smooth_velocity";
    case Model::kDesp:
      return "desp";
    case Model::kKalman:
      return "kalman";
    case Model::kMultipleModel:
      return "multiple_model";
  }
  return "?";
}

const std::vector<Model>& AllModels() {
  static const std::vector<Model> all = {Model::kKalman,         Model::kMultipleModel,
                                         Model::kHold,           Model::kConstantVelocity,
                                         Model::kSmoothVelocity, Model::kDesp};
  return all;
}

Model ParseModel(const std::string& name) {
  for (Model m : AllModels()) {
    if (name == ModelName(m)) return m;
  }
  throw std::invalid_argument(
      "unknown model '" + name +
      "' (kalman, multiple_model, constant_velocity, smooth_velocity, desp, hold)");
}

std::unique_ptr<TranslationPredictor> MakeTranslationPredictor(Model model,
                                                               const PredictorConfig& c) {
  switch (model) {
    case Model::kHold:
      return std::make_unique<Hold>();
    case Model::kConstantVelocity:
      return std::make_unique<ConstantVelocity>();
    case Model::kSmoothVelocity:
      return std::make_unique<SmoothVelocity>(c.smooth_window);
    case Model::kDesp:
      return std::make_unique<Desp>(c.desp_alpha);
    case Model::kKalman:
      return std::make_unique<Kalman>(c.noise.constant_acceleration);
    case Model::kMultipleModel:
      return std::make_unique<Bank>(c);
  }
  throw std::invalid_argument("unknown model");
}

// ---- orientation --------------------------------------------------------------------------

Eigen::Quaterniond QuaternionExp(const Eigen::Vector3d& v) {
  const double angle = v.norm();
  if (angle < 1e-12)
    return Eigen::Quaterniond(1.0, 0.5 * v.x(), 0.5 * v.y(), 0.5 * v.z()).normalized();
  const Eigen::Vector3d axis = v / angle;
  const double s = std::sin(0.5 * angle);
  return Eigen::Quaterniond(std::cos(0.5 * angle), s * axis.x(), s * axis.y(), s * axis.z());
}

Eigen::Vector3d QuaternionLog(const Eigen::Quaterniond& q_in) {
  Eigen::Quaterniond q = q_in.normalized();
  if (q.w() < 0) q.coeffs() = -q.coeffs();  // the shorter way round
  const Eigen::Vector3d u = q.vec();
  const double s = u.norm();
  if (s < 1e-12) return 2.0 * u;
  return 2.0 * std::atan2(s, q.w()) * u / s;
}

OrientationFilter::OrientationFilter(const KinematicNoise& noise) : filter_(3, noise) {}

void OrientationFilter::Update(double t, const Eigen::Quaterniond& q) {
  if (!filter_.initialized()) {
    reference_ = q.normalized();
    filter_.Initialize(t, Eigen::Vector3d::Zero());
    return;
  }
  // The measurement: the body-frame rotation from the reference to q.
  filter_.Update(t, QuaternionLog(reference_.conjugate() * q));
  // Re-linearise: fold the estimated rotation into the reference.
  const KinematicPrediction now = filter_.Predict(0.0);
  reference_ = (reference_ * QuaternionExp(now.position)).normalized();
  filter_.ShiftPosition(now.position);
}

Eigen::Quaterniond OrientationFilter::Predict(double lead) const {
  if (!filter_.initialized()) return reference_;
  return (reference_ * QuaternionExp(filter_.Predict(lead).position)).normalized();
}

Eigen::Vector3d OrientationFilter::angular_velocity() const {
  return filter_.Predict(0.0).velocity;
}

// ---- the sensor front end -----------------------------------------------------------------

ShortMemoryFit::ShortMemoryFit(int samples) : samples_(samples) {
  if (samples != 0 && samples < 4)
    throw std::invalid_argument(
        "a short-memory fit needs at least 4 samples (bank brake samples: 0 for none)");
}

void ShortMemoryFit::Reset() {
  recent_.clear();
  ready_ = false;
}

// y(s) = p + v s + a s^2 / 2, s = time before the latest sample, per axis by least squares.
void ShortMemoryFit::Add(double t, const Eigen::Vector3d& y) {
  if (samples_ == 0) return;
  recent_.emplace_back(t, y);
  while (static_cast<int>(recent_.size()) > samples_) recent_.pop_front();
  ready_ = false;
  if (static_cast<int>(recent_.size()) < samples_) return;
  Eigen::Matrix3d AtA = Eigen::Matrix3d::Zero();
  Eigen::Matrix3d AtB = Eigen::Matrix3d::Zero();  // rows: p, v, a; columns: axes
  for (const auto& [ti, yi] : recent_) {
    const double d = ti - t;
    const Eigen::Vector3d row(1.0, d, 0.5 * d * d);
    AtA += row * row.transpose();
    AtB += row * yi.transpose();
  }
  const Eigen::LDLT<Eigen::Matrix3d> ldlt(AtA);
  if (ldlt.info() != Eigen::Success || !ldlt.isPositive()) return;
  const Eigen::Matrix3d x = ldlt.solve(AtB);
  if (!x.allFinite()) return;
  // The acceleration is the third unknown, so its variance per unit of position variance is
  // the (2, 2) entry of (A^T A)^-1.
  const double factor = ldlt.solve(Eigen::Vector3d::UnitZ())(2);
  if (!std::isfinite(factor) || factor <= 0) return;
  p_ = x.row(0).transpose();
  v_ = x.row(1).transpose();
  a_ = x.row(2).transpose();
  a_variance_factor_ = factor;
  ready_ = true;
}

double ShortMemoryFit::braking() const {
  const double speed = v_.norm();
  return speed > 0 ? -a_.dot(v_) / speed : 0.0;
}

double ShortMemoryFit::braking_sigma(const Eigen::Vector3d& r_m2) const {
  const double speed = v_.norm();
  if (!ready_ || !(speed > 0)) return 0.0;
  const Eigen::Vector3d u = v_ / speed;
  return std::sqrt(a_variance_factor_ * u.cwiseProduct(u).dot(r_m2));
}

double ShortMemoryFit::AccelerationSigmaFactor(int n) {
  if (n < 3)
    throw std::invalid_argument("a quadratic fit needs at least 3 samples; got " +
                                std::to_string(n));
  const double m = n;
  return std::sqrt(720.0 / (m * (m * m - 1) * (m * m - 4)));
}

SensorPredictor::SensorPredictor(Model model, const PredictorConfig& config)
    : model_(model),
      translation_(MakeTranslationPredictor(model, config)),
      orientation_(config.noise.orientation) {}

void SensorPredictor::Restart(double t, std::vector<Alarm>* alarms) {
  translation_->Reset();
  orientation_.Reset();
  if (alarms) alarms->push_back({Alarm::kReset, t, 0, 0, 0, 0});
}

bool SensorPredictor::Add(double t, const Eigen::Vector3d& p, const Eigen::Quaterniond* q,
                          std::vector<Alarm>* alarms) {
  if (!std::isfinite(t) || !p.allFinite() || (q && !q->coeffs().allFinite())) {
    ++stats_.non_finite;
    return false;
  }
  if (have_sample_ && t <= last_t_) {
    ++stats_.non_increasing;
    return false;
  }
  if (have_sample_) {
    const double dt = t - last_t_;
    if (dt > max_gap_s) {
      ++stats_.gaps;
      Restart(t, alarms);
    } else if ((p - last_p_).norm() > max_speed * dt) {
      ++stats_.jumps;
      Restart(t, alarms);
    }
  }
  translation_->Add(t, p, alarms);
  if (q) {
    const double n = q->norm();
    if (std::abs(n - 1.0) > 1e-2) {
      ++stats_.bad_quaternion;
    } else {
      last_q_ = q->normalized();
      if (model_ == Model::kHold) {
        if (!orientation_.initialized()) orientation_.Update(t, last_q_);
      } else {
        orientation_.Update(t, last_q_);
      }
    }
  }
  have_sample_ = true;
  last_t_ = t;
  last_p_ = p;
  ++stats_.accepted;
  return true;
}

Prediction SensorPredictor::Predict(double lead) const {
  Prediction p = translation_->Predict(lead);
  // A filter driven far off by input it could not reject still never emits NaN: fall back
  // to the last sample.
  if (!p.position.allFinite() || !p.velocity.allFinite() || !p.position_covariance.allFinite()) {
    p.position = last_p_;
    p.velocity.setZero();
    p.position_covariance.setZero();
  }
  return p;
}

Eigen::Quaterniond SensorPredictor::PredictOrientation(double lead) const {
  if (model_ == Model::kHold || !orientation_.initialized()) return last_q_;
  const Eigen::Quaterniond q = orientation_.Predict(lead);
  return q.coeffs().allFinite() ? q : last_q_;
}

}  // namespace dsim::predictor
