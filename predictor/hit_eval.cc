#include "predictor/hit_eval.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <deque>
#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <utility>

#include "common/stats.h"
#include "musicworld/strike_policy.h"

namespace dsim::predictor {
namespace {

// A forecast that withdraws its contact (ScheduleContactSounds: a pending sound re-decided in
// another's place, or a stroke whose templates no longer end in a hit): none ahead, and the
// hand clear of the head by more than the no-contact rule's kWithdrawRuleSigmas, so that the
// policy cancels the pending sound under that rule.
constexpr double kWithdrawRuleSigmas = 1.0;
void Withdraw(musicworld::ContactForecast* f) {
  f->contact = false;
  f->clearance_sigmas = 2.0;
}

// The flat drum head at height h, z up: inside at or below it.
class DrumHead : public musicworld::InstrumentGeometry {
 public:
  explicit DrumHead(double h) : h_(h) {}
  bool Inside(int, const Eigen::Vector3d& x_W) const override { return x_W.z() <= h_; }
  Eigen::Vector3d Outward(int, const Eigen::Vector3d&) const override {
    return Eigen::Vector3d::UnitZ();
  }
  // A head learned as the stream goes: its height as known now.
  void set_height(double h) { h_ = h; }

 private:
  double h_;
};
constexpr int kHead = 0;            // the one instrument
constexpr double kNoHeadYet = 1e9;  // m: a head below anything, before one is known
constexpr uint32_t kSensor = 1;     // the trace's one sensor

// Trace time (s) on the policy's clock (ns).
int64_t Ns(double t) { return static_cast<int64_t>(std::llround(t * 1e9)); }

// An alarm of the bank as the policy weighs it (as sim_node reads a PredictionEvent): the
// model whose statistic raised it and sqrt(nis) standard deviations.
static_assert(static_cast<uint32_t>(Alarm::kBraking) == musicworld::kAlarmBraking &&
                  static_cast<uint32_t>(Alarm::kModelSwitch) == musicworld::kAlarmModelSwitch &&
                  static_cast<uint32_t>(Alarm::kInnovationOutlier) ==
                      musicworld::kAlarmInnovationOutlier &&
                  static_cast<uint32_t>(Alarm::kReset) == musicworld::kAlarmReset,
              "the bank's alarm kinds are the policy's");
musicworld::Alarm PolicyAlarm(const Alarm& a) {
  return {a.kind, a.from_model, std::sqrt(std::max(0.0, a.nis))};
}

void SummariseErrors(HitScore* r) {
  r->timing_error_ms_mean = r->timing_error_ms_p95 = 0;
  if (r->errors_ms.empty()) return;
  double sum = 0;
  for (double e : r->errors_ms) sum += e;
  r->timing_error_ms_mean = sum / static_cast<double>(r->errors_ms.size());
  r->timing_error_ms_p95 = Percentile(r->errors_ms, 95);
}

}  // namespace

bool VApex(const TraceSample& a, const TraceSample& b, const TraceSample& c, const TraceSample& d,
           double* t, double* z) {
  const double s1 = (b.position.z() - a.position.z()) / (b.t - a.t);
  const double s2 = (d.position.z() - c.position.z()) / (d.t - c.t);
  if (!(s1 < 0 && s2 > 0)) return false;
  // z = b.z + s1 (t - b.t) = c.z + s2 (t - c.t)
  *t = (c.position.z() - b.position.z() + s1 * b.t - s2 * c.t) / (s1 - s2);
  *z = b.position.z() + s1 * (*t - b.t);
  return *t >= b.t - 1e-12 && *t <= c.t + 1e-12;
}

const char* HitMethodName(HitMethod m) {
  switch (m) {
    case HitMethod::kRaw:
      return "raw";
    case HitMethod::kSmoothVelocity:
      return "smooth_velocity";
    case HitMethod::kKalman:
      return "kalman";
    case HitMethod::kKalmanCancel:
      return "kalman_cancel";
  }
  return "?";
}

const std::vector<HitMethod>& AllHitMethods() {
  static const std::vector<HitMethod> all = {HitMethod::kRaw, HitMethod::kSmoothVelocity,
                                             HitMethod::kKalman, HitMethod::kKalmanCancel};
  return all;
}

std::vector<double> TrueHits(const Trace& trace, double h) {
  std::vector<double> hits;
  const auto& S = trace.samples;
  for (size_t k = 2; k + 2 < S.size(); ++k) {
    const double z = S[k].position.z();
    if (!(z <= S[k - 1].position.z() && z < S[k + 1].position.z()))
      continue;  // not a lowest sample
    if (z > h + HitEvalOptions::kSearchHeight) continue;
    double t = 0, apex = 0;
    if (VApex(S[k - 2], S[k - 1], S[k + 1], S[k + 2], &t, &apex) &&
        apex <= h + HitEvalOptions::kContactTolerance) {
      hits.push_back(t);
    }
  }
  return hits;
}

std::vector<ScheduledSound> ScheduleSounds(const Trace& trace, HitMethod method,
                                           const PredictorConfig& config, const HitEvalOptions& o) {
  std::vector<ScheduledSound> sounds;
  const double L = o.lead_s;
  const Model model =
      method == HitMethod::kSmoothVelocity ? Model::kSmoothVelocity : Model::kKalman;
  SensorPredictor predictor(model, config);
  std::unique_ptr<SensorPredictor> bank;
  if (method == HitMethod::kKalmanCancel)
    bank = std::make_unique<SensorPredictor>(Model::kMultipleModel, config);
  // The strikes, cancellations and re-arms: the policy sim_node runs live, against the head.
  DrumHead head(o.drum_height);
  musicworld::StrikePolicyOptions policy_options;
  policy_options.sound_tolerance_s = o.match_window_s;
  policy_options.rearm_distance_m = HitEvalOptions::kRearmHeight;
  policy_options.arrival_tolerance_s = o.arrival_tolerance_s;
  policy_options.release_s = o.release_s;
  musicworld::StrikePolicy policy(head, policy_options);
  const std::vector<int> instruments = {kHead};
  std::map<uint64_t, size_t> sound_of;  // the policy's sound id -> index in sounds
  const auto cancel = [&](const musicworld::Decisions& d, double t) {
    for (const auto& c : d.cancelled) {
      ScheduledSound& snd = sounds[sound_of.at(c.sound_id)];
      snd.cancelled = true;
      snd.cancelled_t = t;
      snd.evidence = c.evidence;
    }
  };
  std::vector<Alarm> alarms, bank_alarms;
  std::deque<TraceSample> raw;
  for (const TraceSample& s : trace.samples) {
    alarms.clear();
    bank_alarms.clear();
    if (o.head_at) {
      const double known = o.head_at(s.t);
      head.set_height(std::isfinite(known) ? known : -kNoHeadYet);
    }
    const double h = o.head_at ? o.head_at(s.t) : o.drum_height;
    if (method == HitMethod::kRaw) {
      // The samples themselves: a contact is seen once the rebound has begun, two samples
      // after the lowest one (the V of TrueHits), and sounds a pipeline delay after.
      raw.push_back(s);
      if (raw.size() > 5) raw.pop_front();
      if (raw.size() < 5) continue;
      const double zl = raw[2].position.z();
      double t = 0, apex = 0;
      if (zl <= raw[1].position.z() && zl < raw[3].position.z() &&
          zl <= h + HitEvalOptions::kSearchHeight &&
          VApex(raw[0], raw[1], raw[3], raw[4], &t, &apex) &&
          apex <= h + HitEvalOptions::kContactTolerance) {
        ScheduledSound snd;
        snd.decided_t = s.t;
        snd.t = s.t + L;
        snd.velocity =
            std::max(0.0, -(raw[1].position.z() - raw[0].position.z()) / (raw[1].t - raw[0].t));
        sounds.push_back(snd);
      }
      continue;
    }
    if (!predictor.Add(s.t, s.position, nullptr, &alarms) || !predictor.ready()) continue;
    const Prediction p = predictor.Predict(L);
    const double t_eff = s.t + L;
    const int64_t now_ns = Ns(s.t);
    musicworld::TipPose pose;
    pose.sample_t_ns = now_ns;
    pose.target_t_ns = Ns(t_eff);
    pose.p_W = p.position;
    pose.v_W = p.velocity;
    for (const auto& d : policy.OnSoundPose(kSensor, pose, instruments).scheduled) {
      ScheduledSound snd;
      snd.decided_t = s.t;
      snd.t = t_eff;  // the pose's target time, as the trace's seconds
      snd.velocity = d.strike_speed;
      snd.again = d.again;
      sound_of[d.sound_id] = sounds.size();
      sounds.push_back(snd);
    }
    // Then, as sim_node does (the poses of a sample arrive before its alarms), the bank: its
    // short-memory estimate of now (the lead-0 pose predictor_node publishes), then its alarms.
    if (!bank || !bank->Add(s.t, s.position, nullptr, &bank_alarms)) continue;
    const ShortMemoryFit* now = bank->short_memory();
    if (now && now->ready()) {
      musicworld::TipPose estimate;
      estimate.sample_t_ns = estimate.target_t_ns = now_ns;
      estimate.p_W = now->position();
      estimate.v_W = now->velocity();
      estimate.model = kCodeBankShortMemory;
      cancel(policy.OnEstimateNow(kSensor, estimate, now_ns), s.t);
    }
    for (const Alarm& a : bank_alarms) cancel(policy.OnAlarm(kSensor, PolicyAlarm(a), now_ns), s.t);
    policy.Release(now_ns);
  }
  return sounds;
}

const char* ContactMethodName(ContactMethod m) {
  switch (m) {
    case ContactMethod::kContact:
      return "contact";
    case ContactMethod::kRhythm:
      return "rhythm";
    case ContactMethod::kFused:
      return "contact_rhythm";
    case ContactMethod::kFusedCancel:
      return "contact_rhythm_cancel";
    case ContactMethod::kRhythmBank:
      return "rhythm_bank";
    case ContactMethod::kContactBank:
      return "contact_bank";
    case ContactMethod::kTemplate:
      return "contact_template";
    case ContactMethod::kTemplateRhythm:
      return "contact_template_rhythm";
  }
  return "?";
}

const std::vector<ContactMethod>& AllContactMethods() {
  static const std::vector<ContactMethod> all = {
      ContactMethod::kContact,     ContactMethod::kRhythm,        ContactMethod::kFused,
      ContactMethod::kFusedCancel, ContactMethod::kRhythmBank,    ContactMethod::kContactBank,
      ContactMethod::kTemplate,    ContactMethod::kTemplateRhythm};
  return all;
}

std::vector<ScheduledSound> ScheduleContactSounds(const Trace& hand,
                                                  const std::function<double(double)>& head_at,
                                                  const std::function<double(double)>& lag_at,
                                                  std::vector<KitHit> kit_hits, int limb,
                                                  ContactMethod method,
                                                  const ContactScheduleOptions& o) {
  std::sort(kit_hits.begin(), kit_hits.end(),
            [](const KitHit& a, const KitHit& b) { return a.known_t < b.known_t; });
  std::vector<ScheduledSound> sounds;
  ContactPredictor kin(o.fit);
  RhythmPrior rhythm(o.rhythm);
  RhythmBankOptions bo = o.bank;
  bo.lead_s = o.lead_s;
  RhythmBank bank(bo);
  const DrumHead head(0);  // the policy's geometry is unused by contact forecasts
  musicworld::StrikePolicyOptions po;
  po.release_s = o.release_s;
  po.arrival_tolerance_s = o.arrival_tolerance_s;
  musicworld::StrikePolicy policy(head, po);
  musicworld::ContactRule rule;
  rule.lead_s = o.lead_s;
  const bool banked = method == ContactMethod::kRhythmBank || method == ContactMethod::kContactBank;
  rule.max_sigma_s = method == ContactMethod::kRhythm || banked ? 1.0 : o.max_sigma_s;
  rule.cancel_sigmas = method == ContactMethod::kFusedCancel ? o.cancel_sigmas : 0.0;
  std::map<uint64_t, size_t> sound_of;
  size_t next_hit = 0;
  // kTemplateRhythm: the templates' forecast, timed by the bank's candidates.
  const bool timed_by_bank = method == ContactMethod::kTemplateRhythm;
  const bool templated = method == ContactMethod::kTemplate || timed_by_bank;
  if (timed_by_bank &&
      (!(o.template_rhythm_gate_s >= 0) || !std::isfinite(o.template_rhythm_gate_s) ||
       !std::isfinite(o.template_rhythm_min_p) || std::isnan(o.template_rhythm_min_score) ||
       std::isnan(o.template_alone_p) || std::isnan(o.template_cancel_p) ||
       std::isnan(o.template_retime_s)))
    throw std::invalid_argument(
        "ScheduleContactSounds: template_rhythm_gate_s " +
        std::to_string(o.template_rhythm_gate_s) + ", template_rhythm_min_p " +
        std::to_string(o.template_rhythm_min_p) + ", template_rhythm_min_score " +
        std::to_string(o.template_rhythm_min_score) + ", template_alone_p " +
        std::to_string(o.template_alone_p) + ", template_cancel_p " +
        std::to_string(o.template_cancel_p) + ", template_retime_s " +
        std::to_string(o.template_retime_s) +
        "; the gate must be finite and >= 0, the shares and the score not NaN");
  if (templated && !o.templates) return sounds;
  if (templated) rule.max_sigma_s = 1.0;
  StrokeFeatures shape(templated ? o.templates->options() : TemplateOptions{});
  std::vector<KnownHitTimes> known;  // the kit's hits known so far (the rhythm features)
  constexpr size_t kRecentIntervals = 8;
  std::deque<double> intervals;  // kTemplate: the recent sample intervals (s)
  double longest = 0;
  std::vector<double> features;
  const bool uses_kin =
      method != ContactMethod::kRhythm && method != ContactMethod::kRhythmBank && !templated;
  const bool uses_rhythm = method != ContactMethod::kContact && !banked && !templated;
  constexpr size_t kNone = static_cast<size_t>(-1);
  size_t pending = kNone;  // the latest sound scheduled, until released or cancelled
  // The policy's cancellations at time t, on the sounds (retimed: for a sound re-decided in
  // their place); a cancellation ends the pending sound.
  auto mark_cancelled = [&](const musicworld::Decisions& d, double t, bool retimed) {
    for (const auto& c : d.cancelled) {
      ScheduledSound& snd = sounds[sound_of.at(c.sound_id)];
      snd.cancelled = true;
      snd.cancelled_t = t;
      snd.evidence = c.evidence;
      if (retimed) snd.retimed = true;
      pending = kNone;
    }
  };
  for (const TraceSample& s : hand.samples) {
    while (next_hit < kit_hits.size() && kit_hits[next_hit].known_t <= s.t) {
      rhythm.AddHit(kit_hits[next_hit].t, kit_hits[next_hit].limb);
      if (templated)
        known.push_back(
            {kit_hits[next_hit].t, kit_hits[next_hit].limb, kit_hits[next_hit].known_t});
      if (banked || timed_by_bank)
        bank.AddHit(kit_hits[next_hit].t, kit_hits[next_hit].limb, kit_hits[next_hit].known_t);
      ++next_hit;
    }
    kin.Add(s.t, s.position.z());
    const double h = head_at(s.t);
    const double lag = lag_at(s.t);
    musicworld::ContactForecast f;
    f.sample_t_ns = Ns(s.t);
    f.model = kCodeContact;
    double t_c = 0, var = 0;
    bool have = false;
    ContactForecastFit k;
    bool withdraw = false;  // the templates' share fell below template_cancel_p
    if (templated) {
      // The next sample may come as late as the longest of the recent intervals: a hit due
      // within the lead and that interval is decided now (the next sample would be too late).
      if (&s != &hand.samples.front()) intervals.push_back(s.t - (&s - 1)->t);
      if (intervals.size() > kRecentIntervals) intervals.pop_front();
      longest = intervals.empty() ? 0.0 : *std::max_element(intervals.begin(), intervals.end());
      shape.Add(s.t, s.position.z());
      const RhythmFeatures rf = o.templates->options().rhythm_weight > 0
                                    ? RhythmFeaturesAt(known, limb, s.t, s.t - lag)
                                    : RhythmFeatures{};
      if (shape.Features(h, rf, &features)) {
        // A hit within the lead, the interval to the next sample and the lag (the templates'
        // times are from the sample's time on the kit's clock).
        const double window = o.lead_s + longest + std::max(0.0, lag);
        const TemplateForecast tf = o.templates->Forecast(features, o.exclude_take, window);
        withdraw = timed_by_bank && tf.valid && tf.p < o.template_cancel_p;
        const double t_tpl = s.t - lag + tf.dt;
        if (!timed_by_bank && tf.valid && tf.p >= o.template_min_p && std::isfinite(tf.dt)) {
          have = true;
          t_c = t_tpl;
          var = tf.sigma * tf.sigma;
        } else if (timed_by_bank && tf.valid && tf.p >= o.template_rhythm_min_p &&
                   std::isfinite(tf.dt)) {
          const double gate = o.template_rhythm_gate_s;
          std::vector<RhythmBankForecast> all = bank.All(limb, t_tpl - gate);
          const RhythmBankForecast* near = nullptr;
          for (const RhythmBankForecast& c : all)
            if (c.score >= o.template_rhythm_min_score &&
                (!near || std::abs(c.t - t_tpl) < std::abs(near->t - t_tpl)))
              near = &c;
          if (near && std::abs(near->t - t_tpl) <= gate) {
            have = true;
            t_c = near->t;
            var = near->sigma * near->sigma;
          } else if (tf.p >= o.template_alone_p) {
            have = true;
            t_c = t_tpl;
            var = tf.sigma * tf.sigma;
          }
        }
      }
    }
    if (uses_kin && kin.ready() && std::isfinite(h)) {
      k = kin.Forecast(h);
      if (k.crossing || k.inside) {
        have = true;
        t_c = k.t - lag;
        var = k.sigma_t * k.sigma_t;
        f.speed = std::max(0.0, k.speed);
      } else {
        const double noise = std::max(kin.noise_sigma(), 1e-6);
        f.clearance_sigmas = k.velocity >= 0 ? std::max(0.0, k.height) / noise : 0.0;
      }
    }
    if (uses_rhythm) {
      const RhythmForecast r = rhythm.Next(limb, s.t);
      if (r.valid && !uses_kin) {
        have = true;
        t_c = r.t;
        var = r.sigma * r.sigma;
      } else if (r.valid && have && !k.inside) {
        const double vr = r.sigma * r.sigma;
        if (std::abs(r.t - t_c) <= o.fuse_gate_sigmas * std::sqrt(var + vr)) {
          t_c = (t_c * vr + r.t * var) / (var + vr);
          var = var * vr / (var + vr);
        }
      }
    }
    if (banked) {
      const RhythmBankForecast b = bank.Next(limb, s.t);
      const bool speaks = b.valid && b.score >= o.bank_min_score;
      if (method == ContactMethod::kRhythmBank) {
        have = speaks;
        t_c = b.t;
        var = b.sigma * b.sigma;
      } else if (have) {
        const RhythmBankForecast* near = nullptr;
        const std::vector<RhythmBankForecast> all = bank.All(limb, s.t - o.bank_gate_s);
        for (const RhythmBankForecast& c : all)
          if (c.score >= o.contact_bank_min_score &&
              (!near || std::abs(c.t - t_c) < std::abs(near->t - t_c)))
            near = &c;
        if (near && std::abs(near->t - t_c) <= o.bank_gate_s) {
          t_c = near->t;
          var = near->sigma * near->sigma;
        } else if (o.bank_veto || k.sigma_t > o.max_sigma_s) {
          have = false;
        }
      }
    }
    f.contact = have;
    f.contact_t_ns = Ns(t_c);
    f.sigma_s = std::sqrt(var);
    const int64_t next = Ns(templated ? longest : kin.last_interval());
    // The pending sound re-decided from this sample (template_retime_s > 0): where this
    // sample's forecast, scheduled now (no earlier than a lead from now), would lie nearer to
    // the forecast time by more than template_retime_s than the pending sound does, the pending
    // one is cancelled and the new one scheduled in its place.
    if (pending != kNone && s.t >= sounds[pending].t - o.release_s) pending = kNone;  // released
    if (timed_by_bank && o.template_retime_s > 0 && pending != kNone && have && !withdraw &&
        f.contact_t_ns - f.sample_t_ns <= Ns(o.lead_s) + next) {
      const double moved = std::max(t_c, s.t + o.lead_s);
      if (std::abs(moved - t_c) + o.template_retime_s < std::abs(sounds[pending].t - t_c)) {
        musicworld::ContactForecast none = f;
        Withdraw(&none);
        musicworld::ContactRule cancel_rule = rule;
        cancel_rule.cancel_sigmas = kWithdrawRuleSigmas;
        mark_cancelled(policy.OnContactForecast(kSensor, kHead, none, cancel_rule, next), s.t,
                       true);
        pending = kNone;
      }
    }
    musicworld::ContactRule sample_rule = rule;
    if (timed_by_bank) {
      // A pending sound is cancelled (the policy's no-contact rule) where the share fell below
      // template_cancel_p, and only there.
      sample_rule.cancel_sigmas = withdraw ? kWithdrawRuleSigmas : 0.0;
      if (withdraw) Withdraw(&f);
    }
    const musicworld::Decisions d = policy.OnContactForecast(kSensor, kHead, f, sample_rule, next);
    mark_cancelled(d, s.t, false);
    for (const auto& sc : d.scheduled) {
      ScheduledSound snd;
      snd.decided_t = s.t;
      snd.t = sc.t_ns * 1e-9;
      snd.velocity = sc.strike_speed;
      sound_of[sc.sound_id] = sounds.size();
      pending = sounds.size();
      sounds.push_back(snd);
    }
    policy.Release(f.sample_t_ns);
  }
  return sounds;
}

HitScore ScoreSounds(const std::vector<ScheduledSound>& sounds,
                     const std::vector<double>& true_hits, const HitEvalOptions& o) {
  HitScore r;
  r.hits_true = static_cast<int>(true_hits.size());
  std::vector<const ScheduledSound*> live;
  for (const auto& s : sounds) {
    if (s.cancelled) {
      ++r.cancelled;
      r.retimed += s.retimed;
      r.cancel_sigmas[static_cast<size_t>(s.evidence.reason)].push_back(s.evidence.sigma);
    } else {
      live.push_back(&s);
    }
  }
  r.sounds = static_cast<int>(live.size());
  std::sort(live.begin(), live.end(),
            [](const ScheduledSound* a, const ScheduledSound* b) { return a->t < b->t; });
  std::vector<bool> used(live.size(), false);
  std::vector<bool> hit_matched;  // per true hit: a sound matched it
  std::vector<double> errors_ms;
  for (double hit : true_hits) {
    size_t best = live.size();
    for (size_t k = 0; k < live.size(); ++k) {
      if (used[k] || std::abs(live[k]->t - hit) > o.match_window_s) continue;
      if (best == live.size() || std::abs(live[k]->t - hit) < std::abs(live[best]->t - hit))
        best = k;
    }
    hit_matched.push_back(best != live.size());
    if (best == live.size()) {
      ++r.missed;
      continue;
    }
    used[best] = true;
    const double e = std::abs(live[best]->t - hit);
    errors_ms.push_back(e * 1e3);
    if (e <= o.on_time_s) ++r.hits_on_time;
  }
  for (size_t k = 0; k < live.size(); ++k) {
    if (used[k]) continue;
    ++r.false_hits;
    // The nearest true hit within kFalseNearS, and whether a sound matched it.
    double nearest = HitScore::kFalseNearS;
    int near_hit = -1;
    for (size_t h = 0; h < true_hits.size(); ++h) {
      const double d = std::abs(live[k]->t - true_hits[h]);
      if (d <= nearest) {
        nearest = d;
        near_hit = static_cast<int>(h);
      }
    }
    if (near_hit < 0)
      ++r.false_phantom;
    else if (hit_matched[static_cast<size_t>(near_hit)])
      ++r.false_second;
    else
      ++r.false_mistimed;
  }
  r.errors_ms = std::move(errors_ms);
  SummariseErrors(&r);
  return r;
}

CancelSummary SummariseCancellations(const std::vector<double>& sigmas) {
  CancelSummary c;
  c.count = static_cast<int>(sigmas.size());
  if (sigmas.empty()) return c;
  c.sigma_min = *std::min_element(sigmas.begin(), sigmas.end());
  c.sigma_max = *std::max_element(sigmas.begin(), sigmas.end());
  c.sigma_median = Percentile(sigmas, 50);
  c.sigma_p90 = Percentile(sigmas, 90);
  return c;
}

HitScore MergeScores(const HitScore& a, const HitScore& b) {
  HitScore r;
  r.hits_true = a.hits_true + b.hits_true;
  r.hits_on_time = a.hits_on_time + b.hits_on_time;
  r.false_hits = a.false_hits + b.false_hits;
  r.false_second = a.false_second + b.false_second;
  r.false_mistimed = a.false_mistimed + b.false_mistimed;
  r.false_phantom = a.false_phantom + b.false_phantom;
  r.missed = a.missed + b.missed;
  r.sounds = a.sounds + b.sounds;
  r.cancelled = a.cancelled + b.cancelled;
  r.retimed = a.retimed + b.retimed;
  r.errors_ms = a.errors_ms;
  r.errors_ms.insert(r.errors_ms.end(), b.errors_ms.begin(), b.errors_ms.end());
  for (size_t k = 0; k < r.cancel_sigmas.size(); ++k) {
    r.cancel_sigmas[k] = a.cancel_sigmas[k];
    r.cancel_sigmas[k].insert(r.cancel_sigmas[k].end(), b.cancel_sigmas[k].begin(),
                              b.cancel_sigmas[k].end());
  }
  SummariseErrors(&r);
  return r;
}

}  // namespace dsim::predictor
