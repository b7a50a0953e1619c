#include "predictor/predictors.h"

#include <Eigen/Cholesky>
#include <algorithm>
#include <array>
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
// eqs. 3.25-3.28), a manoeuvre member: a constant-velocity filter whose process noise is
// bank_maneuver_q_scale times the fitted one, for motion far faster than the noise model was
// fitted on (drum strokes against hand-held motion), and a hold member: the last sample.
//
// - Detection, at bank_detection_lead, among the thesis's three models: every sample innovates
//   each from its posterior of (at least) that lead ago, propagated to now (the lead-delayed
//   innovation of eq. 3.28, whose covariance is S; eq. 3.27 writes R); each scores the
//   log-likelihood of its innovation, decaying by `forgetting` per sample; the winner changes
//   when a challenger leads by `switch_margin` (a model-switch alarm), and an innovation of the
//   winner far outside S is an outlier alarm.
// - Prediction, at each of bank_score_leads: every sample's prediction of each member at that
//   lead is kept and scored, when the samples reach its time, against the trace there (linear
//   between the two samples about it, as predict-eval scores a predictor); each member's
//   squared error, decaying alike, is its recent error at that lead. A prediction at lead l
//   mixes the members with weights proportional to 1 / error^bank_error_power at the scored
//   lead nearest to l. Which model predicts best depends on how far ahead (section 3.3.1), and
//   the likelihood is a poor judge of it: a member with a wide S (the manoeuvre member) is
//   rarely surprised, yet its mean is not the most accurate.
// - Shrinkage: the mixture's step from the last sample, u = m - y, is scaled by the factor
//   beta in [0, 1] that minimises the recent squared error of y + beta u at that lead (least
//   squares over the scored predictions, decaying by bank_shrink_forgetting), one factor per
//   size class of the step (below 1, 2, 4 and above 4 times the recent steps' RMS: a step far
//   larger than the recent ones is as often a tracker glitch as a stroke). beta = 1 on motion
//   the members extrapolate well; on a tracker whose samples scatter so much that a velocity
//   taken from them is worse than none, beta falls towards 0 and the bank holds. Where the
//   shrunk predictions' recent squared error at the lead, times bank_hold_margin, exceeds the
//   last sample's, the bank holds (beta = 0) until it does not.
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
    if (!(c.bank_forgetting > 0 && c.bank_forgetting <= 1))
      throw std::invalid_argument("bank forgetting must be above 0 and at most 1");
    if (!(c.bank_shrink_forgetting > 0 && c.bank_shrink_forgetting <= 1))
      throw std::invalid_argument("bank shrink forgetting must be above 0 and at most 1");
    if (!(c.bank_hold_margin >= 1) || !std::isfinite(c.bank_hold_margin))
      throw std::invalid_argument("bank hold margin must be finite and at least 1");
    if (!(c.bank_score_max_gap_s > 0) || !std::isfinite(c.bank_score_max_gap_s))
      throw std::invalid_argument("bank score max gap must be positive and finite");
    members_.push_back(
        Member{KinematicFilter(1, c.noise.constant_position), kCodeBankConstantPosition, true});
    members_.push_back(
        Member{KinematicFilter(2, c.noise.constant_velocity), kCodeBankConstantVelocity, true});
    members_.push_back(Member{KinematicFilter(3, c.noise.constant_acceleration),
                              kCodeBankConstantAcceleration, true});
    if (!(c.bank_brake_sigmas > 0) || !std::isfinite(c.bank_brake_sigmas))
      throw std::invalid_argument("bank brake sigmas must be positive and finite; got " +
                                  std::to_string(c.bank_brake_sigmas));
    if (!(c.bank_brake_min_speed >= 0) || !std::isfinite(c.bank_brake_min_speed))
      throw std::invalid_argument("bank brake minimum speed must be >= 0 and finite");
    if (c.bank_maneuver_q_scale > 0) {
      KinematicNoise agile = c.noise.constant_velocity;
      agile.q *= c.bank_maneuver_q_scale;
      members_.push_back(Member{KinematicFilter(2, agile), kCodeBankManeuver, false});
    }
    n_ = members_.size() + (c.bank_hold_member ? 1 : 0);
    leads_ = c.bank_score_leads;
    if (leads_.empty()) leads_.push_back(c.bank_detection_lead);
    sq_error_.assign(leads_.size(), std::vector<double>(n_, 0.0));
    shrink_uu_.assign(leads_.size(), {});
    shrink_ud_.assign(leads_.size(), {});
    step_ms_.assign(leads_.size(), 0.0);
    step_w_.assign(leads_.size(), 0.0);
    shrunk_sq_.assign(leads_.size(), 0.0);
    hold_sq_.assign(leads_.size(), 0.0);
    scored_.assign(leads_.size(), 0);
    pending_.resize(leads_.size());
    Reset();
  }
  // A restart (a gap, a jump) clears the filters, the detection and the predictions not yet
  // scored, not the members' recent errors nor the shrinkage: which member predicts best at a
  // lead, and how far to trust its step, are properties of the tracker and the motion, not of
  // the segment, and a ranking started afresh would predict with the detection winner (the
  // constant-acceleration filter, a few samples old) for a lead's time after every restart.
  void Reset() override {
    for (auto& m : members_) {
      m.filter.Reset();
      m.history.clear();
      m.score = 0;
    }
    for (auto& p : pending_) p.clear();
    have_last_ = false;
    winner_ = 2;
    outlier_ = false;
    short_memory_.Reset();
  }
  void Add(double t, const Eigen::Vector3d& y, std::vector<Alarm>* alarms) override {
    if (have_last_) Score(t, y);
    bool detected = false;
    double winner_nis = 0;
    const double lead = config_.bank_detection_lead;
    for (size_t i = 0; i < members_.size(); ++i) {
      Member& m = members_[i];
      if (m.alarms) {
        if (const Snapshot* s = Before(m, t - lead)) {
          const Innovation in = m.filter.InnovateFrom(s->t, s->x, s->P, t, y);
          m.score = config_.bank_forgetting * m.score + in.log_likelihood;
          if (static_cast<int>(i) == winner_) winner_nis = in.nis;
          detected = true;
        }
      }
      m.filter.Update(t, y);
      if (!m.alarms) continue;
      m.history.push_back({m.filter.time(), m.filter.state(), m.filter.covariance()});
      // Keep what the next samples may need: everything newer than t - the lead, and one older.
      while (m.history.size() > 2 && m.history[1].t <= t - lead) m.history.pop_front();
    }
    last_t_ = t;
    last_y_ = y;
    have_last_ = true;
    // This sample's predictions, scored when the samples reach their times.
    for (size_t k = 0; k < leads_.size(); ++k) {
      Pending q;
      q.target = t + leads_[k];
      q.origin = y;
      q.member.resize(n_);
      for (size_t i = 0; i < n_; ++i) q.member[i] = MemberPrediction(i, leads_[k]).position;
      q.mix = Mix(k, leads_[k]).position;
      q.bin = Bin(k, q.mix - y);
      q.shrunk = y + Shrinkage(k, q.bin) * (q.mix - y);
      pending_[k].push_back(std::move(q));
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
    Prediction p = Mix(k, lead);
    if (!config_.bank_shrink) return p;
    // y + beta (m - y): a mixture of the hold (the last sample, with the constant-position
    // model's covariance) and the members' mixture, weighted beta and 1 - beta.
    const Eigen::Vector3d m = p.position;
    // Where the shrunk predictions have lately done worse than the last sample (by
    // bank_hold_margin in squared error), hold.
    const double beta = shrunk_sq_[k] * config_.bank_hold_margin > hold_sq_[k]
                            ? 0.0
                            : Shrinkage(k, Bin(k, m - last_y_));
    p.position = last_y_ + beta * (m - last_y_);
    p.velocity *= beta;
    const Eigen::Vector3d dm = m - p.position, dh = last_y_ - p.position;
    p.position_covariance =
        beta * (p.position_covariance + dm * dm.transpose()) +
        (1 - beta) * (members_[0].filter.Predict(lead).position_covariance + dh * dh.transpose());
    return p;
  }

 private:
  struct Snapshot {  // a member's posterior
    double t;
    KVector x;
    KMatrix P;
  };
  struct Member {
    Member(KinematicFilter f, uint32_t c, bool a) : filter(std::move(f)), code(c), alarms(a) {}
    KinematicFilter filter;
    uint32_t code = 0;
    bool alarms = false;  // one of the thesis's models, whose switches raise alarms
    std::deque<Snapshot> history;
    double score = 0;  // log-likelihood at the detection lead
  };
  struct Pending {           // one sample's predictions at one scored lead
    double target = 0;       // the time they are for
    Eigen::Vector3d origin;  // the sample they were made at
    std::vector<Eigen::Vector3d> member;
    Eigen::Vector3d mix;     // the members' mixture, before the shrinkage
    size_t bin = 0;          // its step's size class
    Eigen::Vector3d shrunk;  // the bank's prediction
  };
  // Member i's prediction `lead` after the latest sample; the hold member (the last index,
  // with bank_hold_member) is the last sample, with the constant-position model's covariance.
  KinematicPrediction MemberPrediction(size_t i, double lead) const {
    if (i < members_.size()) return members_[i].filter.Predict(lead);
    KinematicPrediction h;
    h.position = last_y_;
    h.position_covariance = members_[0].filter.Predict(lead).position_covariance;
    return h;
  }
  uint32_t MemberCode(size_t i) const {
    return i < members_.size() ? members_[i].code : kCodeBankHold;
  }
  // The predictions made a lead ago whose time the sample at t reaches, against the trace
  // there: linear between the previous sample and this one, none across a gap longer than
  // bank_score_max_gap_s.
  void Score(double t, const Eigen::Vector3d& y) {
    const bool truth = t - last_t_ <= config_.bank_score_max_gap_s;
    const double f = config_.bank_forgetting, fs = config_.bank_shrink_forgetting;
    for (size_t k = 0; k < leads_.size(); ++k) {
      auto& queue = pending_[k];
      while (!queue.empty() && queue.front().target <= t) {
        const Pending& q = queue.front();
        if (truth && q.target >= last_t_) {
          const double a = (q.target - last_t_) / (t - last_t_);
          const Eigen::Vector3d at = last_y_ + a * (y - last_y_);
          for (size_t i = 0; i < n_; ++i)
            sq_error_[k][i] = f * sq_error_[k][i] + (q.member[i] - at).squaredNorm();
          const Eigen::Vector3d u = q.mix - q.origin, d = at - q.origin;
          shrunk_sq_[k] = fs * shrunk_sq_[k] + (q.shrunk - at).squaredNorm();
          hold_sq_[k] = fs * hold_sq_[k] + d.squaredNorm();
          const size_t b = q.bin;
          for (size_t j = 0; j < kBins; ++j) {
            shrink_uu_[k][j] *= fs;
            shrink_ud_[k][j] *= fs;
          }
          shrink_uu_[k][b] += u.squaredNorm();
          shrink_ud_[k][b] += u.dot(d);
          step_ms_[k] = fs * step_ms_[k] + u.squaredNorm();
          step_w_[k] = fs * step_w_[k] + 1;
          ++scored_[k];
        }
        queue.pop_front();
      }
    }
  }
  // The size class of a step u at scored lead k: |u| below 1, 2, 4 or above 4 times the
  // recent steps' RMS. A step far larger than the recent ones is as often a tracker glitch
  // (extrapolated, it doubles the error) as a stroke, so each class has its own factor.
  size_t Bin(size_t k, const Eigen::Vector3d& u) const {
    if (!(step_w_[k] > 0) || !(step_ms_[k] > 0)) return 0;
    const double z = u.norm() / std::sqrt(step_ms_[k] / step_w_[k]);
    constexpr double kEdges[kBins - 1] = {1, 2, 4};
    size_t b = 0;
    while (b < kBins - 1 && z >= kEdges[b]) ++b;
    return b;
  }
  // The least-squares factor, in [0, 1], of the mixture's steps of class b at scored lead k; 1
  // before any step of that class was scored.
  double Shrinkage(size_t k, size_t b) const {
    const double uu = shrink_uu_[k][b], ud = shrink_ud_[k][b];
    if (!(uu > 0)) return 1.0;
    return std::clamp(ud / uu, 0.0, 1.0);
  }
  // The members mixed by their recent errors at scored lead k (or the one of least error
  // alone, without bank_mix).
  Prediction Mix(size_t k, double lead) const {
    size_t top = 0;
    const std::vector<double>& e = sq_error_[k];
    for (size_t i = 1; i < n_; ++i) {
      if (e[i] < e[top]) top = i;
    }
    if (!config_.bank_mix) {
      Prediction p = FromKinematic(MemberPrediction(top, lead), MemberCode(top));
      return p;
    }
    // Weights (e_top / e_i)^power: 1 for the best member, in (0, 1] for the others.
    constexpr double kTiny = 1e-300;  // errors of exactly zero (noise-free input) weigh alike
    double sum = 0;
    std::vector<double> w(n_);
    for (size_t i = 0; i < n_; ++i)
      sum += (w[i] = std::pow((e[top] + kTiny) / (e[i] + kTiny), config_.bank_error_power));
    Prediction p;
    p.model = MemberCode(top);
    std::vector<KinematicPrediction> kp(n_);
    for (size_t i = 0; i < n_; ++i) {
      kp[i] = MemberPrediction(i, lead);
      w[i] /= sum;
      p.position += w[i] * kp[i].position;
      p.velocity += w[i] * kp[i].velocity;
    }
    // Mixture covariance: the members' covariances plus the spread of their means.
    for (size_t i = 0; i < n_; ++i) {
      const Eigen::Vector3d d = kp[i].position - p.position;
      p.position_covariance += w[i] * (kp[i].position_covariance + d * d.transpose());
    }
    return p;
  }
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
  std::vector<Member> members_;  // the filters
  size_t n_ = 0;                 // the filters and the hold member
  std::vector<double> leads_;
  int winner_ = 2;
  bool outlier_ = false;
  bool have_last_ = false;
  double last_t_ = 0;
  Eigen::Vector3d last_y_ = Eigen::Vector3d::Zero();
  std::vector<std::vector<double>> sq_error_;  // [scored lead][member]
  static constexpr size_t kBins = 4;           // size classes of the mixture's step (Bin)
  // Per scored lead and step class: the decaying sums of u.u and u.d (u the mixture's step, d
  // the trace's).
  std::vector<std::array<double, kBins>> shrink_uu_, shrink_ud_;
  // Per scored lead: the decaying sum of |u|^2 and its weight (the recent steps' mean square),
  // and the recent squared errors of the shrunk prediction and of the last sample.
  std::vector<double> step_ms_, step_w_, shrunk_sq_, hold_sq_;
  std::vector<int64_t> scored_;               // per scored lead: predictions scored
  std::vector<std::deque<Pending>> pending_;  // per scored lead, oldest first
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
