#include "predictor/hit_eval.h"

#include "common/stats.h"

#include <algorithm>
#include <cmath>
#include <deque>
#include <limits>

namespace dsim::predictor {
namespace {

// Time at which the segment (t0, z0) -> (t1, z1) crosses h (z0 > h >= z1).
double Crossing(double t0, double z0, double t1, double z1, double h) {
  return z0 == z1 ? t1 : t0 + (t1 - t0) * (z0 - h) / (z0 - z1);
}

// The apex of the V that the lines through (a, b) and (c, d) make: where a stroke's fall and
// its rebound meet, the contact, which no sample need catch at 120 Hz (a stick at 2 m/s moves
// 17 mm between samples). False when the lines do not fall then rise.
bool VApex(const TraceSample& a, const TraceSample& b, const TraceSample& c, const TraceSample& d, double* t,
           double* z) {
  const double s1 = (b.position.z() - a.position.z()) / (b.t - a.t);
  const double s2 = (d.position.z() - c.position.z()) / (d.t - c.t);
  if (!(s1 < 0 && s2 > 0)) return false;
  // z = b.z + s1 (t - b.t) = c.z + s2 (t - c.t)
  *t = (c.position.z() - b.position.z() + s1 * b.t - s2 * c.t) / (s1 - s2);
  *z = b.position.z() + s1 * (*t - b.t);
  return *t >= b.t - 1e-12 && *t <= c.t + 1e-12;
}

}  // namespace

const char* HitMethodName(HitMethod m) {
  switch (m) {
    case HitMethod::kRaw: return "raw";
    case HitMethod::kSmoothVelocity: return "smooth_velocity";
    case HitMethod::kKalman: return "kalman";
    case HitMethod::kKalmanCancel: return "kalman_cancel";
  }
  return "?";
}

const std::vector<HitMethod>& AllHitMethods() {
  static const std::vector<HitMethod> all = {HitMethod::kRaw, HitMethod::kSmoothVelocity, HitMethod::kKalman,
                                             HitMethod::kKalmanCancel};
  return all;
}

std::vector<double> TrueHits(const Trace& trace, double h) {
  std::vector<double> hits;
  const auto& S = trace.samples;
  for (size_t k = 2; k + 2 < S.size(); ++k) {
    const double z = S[k].position.z();
    if (!(z <= S[k - 1].position.z() && z < S[k + 1].position.z())) continue;  // not a lowest sample
    if (z > h + HitEvalOptions::kSearchHeight) continue;
    double t = 0, apex = 0;
    if (VApex(S[k - 2], S[k - 1], S[k + 1], S[k + 2], &t, &apex) && apex <= h + HitEvalOptions::kContactTolerance) {
      hits.push_back(t);
    }
  }
  return hits;
}

std::vector<ScheduledSound> ScheduleSounds(const Trace& trace, HitMethod method, const PredictorConfig& config,
                                           const HitEvalOptions& o) {
  std::vector<ScheduledSound> sounds;
  const double h = o.drum_height, L = o.lead_s;
  const Model model = method == HitMethod::kSmoothVelocity ? Model::kSmoothVelocity : Model::kKalman;
  SensorPredictor predictor(model, config);
  std::unique_ptr<SensorPredictor> bank;
  if (method == HitMethod::kKalmanCancel) bank = std::make_unique<SensorPredictor>(Model::kMultipleModel, config);
  bool armed = true, have_previous = false;
  // Set when the last-samples check cancels a sound: the next prediction still in the head
  // schedules the stroke's sound again, a lead later (the stick comes, later than it said).
  bool rearmed_inside = false;
  double previous_t = 0, previous_z = 0;
  std::vector<Alarm> alarms, bank_alarms;
  // The interval to the next sample, estimated by the last one (live, the next is not known);
  // 0 until two samples have come.
  double previous_sample_t = std::numeric_limits<double>::quiet_NaN(), sample_interval = 0;
  std::deque<TraceSample> raw;
  for (const TraceSample& s : trace.samples) {
    alarms.clear();
    bank_alarms.clear();
    double t_eff = 0, z = 0, vz = 0;
    // The samples themselves: a contact is seen once the rebound has begun, two samples after
    // the lowest one (the V of TrueHits).
    raw.push_back(s);
    if (raw.size() > 5) raw.pop_front();
    bool contact_seen = false;
    if (raw.size() == 5) {
      const double zl = raw[2].position.z();
      double t = 0, apex = 0;
      contact_seen = zl <= raw[1].position.z() && zl < raw[3].position.z() && zl <= h + HitEvalOptions::kSearchHeight &&
                     VApex(raw[0], raw[1], raw[3], raw[4], &t, &apex) && apex <= h + HitEvalOptions::kContactTolerance;
    }
    if (method == HitMethod::kRaw) {
      // Sounds a pipeline delay after the contact is seen.
      if (contact_seen) {
        ScheduledSound snd;
        snd.decided_t = s.t;
        snd.t = s.t + L;
        snd.velocity = std::max(0.0, -(raw[1].position.z() - raw[0].position.z()) / (raw[1].t - raw[0].t));
        sounds.push_back(snd);
      }
      continue;
    } else {
      if (!predictor.Add(s.t, s.position, nullptr, &alarms) || !predictor.ready()) continue;
      const Prediction p = predictor.Predict(L);
      t_eff = s.t + L;
      z = p.position.z();
      vz = p.velocity.z();
    }
    if (have_previous) {
      if (armed && z <= h && (previous_z > h || rearmed_inside)) {
        ScheduledSound snd;
        snd.again = previous_z <= h;
        snd.decided_t = s.t;
        const double crossing = method == HitMethod::kRaw ? s.t : Crossing(previous_t, previous_z, t_eff, z, h);
        snd.t = std::max(crossing + (method == HitMethod::kRaw ? L : 0.0), s.t + L);
        snd.velocity = std::max(0.0, -vz);
        sounds.push_back(snd);
        armed = false;
      } else if (!armed && z > h + HitEvalOptions::kRearmHeight) {
        armed = true;
      }
      if (z > h) rearmed_inside = false;
    }
    // Then, as sim_node does (the poses of a sample arrive before its alarms), the bank.
    const bool bank_took = bank && bank->Add(s.t, s.position, nullptr, &bank_alarms);
    // The last two samples before a sound's release (two, so that one still arrives in time
    // live): where the short-memory model puts the stick now and how fast it moves, it must
    // reach the head by the sound's time plus arrival_tolerance_s, or the sound is cancelled
    // (scheduled by an overshoot whose braking has not shown yet, or too early for the strike
    // that comes), and the schedule re-armed.
    const ShortMemoryFit* now = bank_took ? bank->short_memory() : nullptr;
    if (now && now->ready() && sample_interval > 0) {
      for (ScheduledSound& snd : sounds) {
        const double release = snd.t - o.release_s;
        if (snd.cancelled || snd.again || s.t > release || s.t + 2 * sample_interval <= release) continue;
        if (now->position().z() + now->velocity().z() * (snd.t + o.arrival_tolerance_s - s.t) > h) {
          snd.cancelled = true;
          snd.cancelled_t = s.t;
          armed = rearmed_inside = true;
        }
      }
    }
    // On a braking alarm of the bank, every unreleased sound is cancelled (the stick is being
    // stopped: the prediction that scheduled it carried the motion on), unless the stick is
    // within kRearmHeight of the head, where the braking is the strike's own rebound; on
    // another alarm, an unreleased sound is cancelled when the latest prediction (for t +
    // lead), moved on by its velocity, does not reach the head even by the sound's time plus
    // the match window (a sound scheduled early for a hit that comes is kept).
    if (bank_took && !bank_alarms.empty()) {
      bool braking = false;
      for (const Alarm& a : bank_alarms) braking = braking || a.kind == Alarm::kBraking;
      const bool at_head = now && now->ready() && now->position().z() <= h + HitEvalOptions::kRearmHeight;
      for (ScheduledSound& snd : sounds) {
        if (snd.cancelled || s.t > snd.t - o.release_s) continue;
        if (braking ? !at_head : z + vz * (snd.t + o.match_window_s - t_eff) > h) {
          snd.cancelled = true;
          snd.cancelled_t = s.t;
        }
      }
    }
    previous_t = t_eff;
    previous_z = z;
    have_previous = true;
    if (!std::isnan(previous_sample_t)) sample_interval = s.t - previous_sample_t;
    previous_sample_t = s.t;
  }
  return sounds;
}

HitScore ScoreSounds(const std::vector<ScheduledSound>& sounds, const std::vector<double>& true_hits,
                     const HitEvalOptions& o) {
  HitScore r;
  r.hits_true = static_cast<int>(true_hits.size());
  std::vector<const ScheduledSound*> live;
  for (const auto& s : sounds) {
    if (s.cancelled) {
      ++r.cancelled;
    } else {
      live.push_back(&s);
    }
  }
  r.sounds = static_cast<int>(live.size());
  std::sort(live.begin(), live.end(), [](const ScheduledSound* a, const ScheduledSound* b) { return a->t < b->t; });
  std::vector<bool> used(live.size(), false);
  std::vector<double> errors_ms;
  for (double hit : true_hits) {
    bool matched = false;
    for (size_t k = 0; k < live.size(); ++k) {
      if (used[k] || std::abs(live[k]->t - hit) > o.match_window_s) continue;
      used[k] = true;
      matched = true;
      const double e = std::abs(live[k]->t - hit);
      errors_ms.push_back(e * 1e3);
      if (e <= o.on_time_s) ++r.hits_on_time;
      break;
    }
    if (!matched) ++r.missed;
  }
  for (bool u : used) r.false_hits += !u;
  if (!errors_ms.empty()) {
    double sum = 0;
    for (double e : errors_ms) sum += e;
    r.timing_error_ms_mean = sum / static_cast<double>(errors_ms.size());
    r.timing_error_ms_p95 = Percentile(errors_ms, 95);
  }
  return r;
}

}  // namespace dsim::predictor
