#include "musicworld/strike_policy.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace dsim::musicworld {
namespace {

void RequireFinite(const TipPose& p, const char* what, uint32_t sensor) {
  if (!p.p_W.allFinite() || !p.v_W.allFinite()) {
    throw std::invalid_argument(std::string("StrikePolicy::") + what + ": sensor " +
                                std::to_string(sensor) +
                                " has a non-finite position or velocity; validate poses before");
  }
}

}  // namespace

const char* CancelReasonName(CancelReason r) {
  switch (r) {
    case CancelReason::kBraking:
      return "braking";
    case CancelReason::kNotReaching:
      return "not_reaching";
    case CancelReason::kLateArrival:
      return "late_arrival";
  }
  return "?";
}

StrikePolicy::StrikePolicy(const InstrumentGeometry& geometry, const StrikePolicyOptions& options)
    : geometry_(geometry), options_(options) {
  const std::pair<const char*, double> values[] = {
      {"sound_tolerance_s", options.sound_tolerance_s},
      {"rearm_distance_m", options.rearm_distance_m},
      {"arrival_tolerance_s", options.arrival_tolerance_s},
      {"release_s", options.release_s}};
  for (const auto& [name, value] : values) {
    if (!std::isfinite(value) || value < 0) {
      throw std::invalid_argument(std::string("StrikePolicyOptions::") + name + " is " +
                                  std::to_string(value) + "; it must be a finite value >= 0");
    }
  }
  release_ns_ = static_cast<int64_t>(std::llround(options.release_s * 1e9));
}

bool StrikePolicy::Near(int instrument, const Eigen::Vector3d& x) const {
  if (geometry_.Inside(instrument, x)) return true;
  return geometry_.Inside(instrument,
                          x - options_.rearm_distance_m * geometry_.Outward(instrument, x));
}

Decisions StrikePolicy::OnSoundPose(uint32_t sensor, const TipPose& p,
                                    const std::vector<int>& instruments) {
  RequireFinite(p, "OnSoundPose", sensor);
  Stick& stick = sticks_[sensor];
  stick.sound_pose = p;
  stick.has_sound_pose = true;
  Decisions d;
  for (int instrument : instruments) {
    const Key key(sensor, instrument);
    const Eigen::Vector3d n = geometry_.Outward(instrument, p.p_W);
    auto entered = tip_inside_.find(key);
    if (geometry_.Inside(instrument, p.p_W)) {
      if (entered != tip_inside_.end()) continue;  // still inside since it entered
      tip_inside_.emplace(key, n);
      ScheduleSound s;
      s.sound_id = ++last_id_;
      s.sensor = sensor;
      s.instrument = instrument;
      s.t_ns = p.target_t_ns;
      s.strike_speed = std::max(0.0, -p.v_W.dot(n));
      // A strike scheduled again, the stick still coming: not checked again at its last
      // estimates (it may be checked after the stick has struck and rebounded).
      s.again = rearmed_inside_.erase(key) > 0;
      pending_[s.sound_id] = {s, s.t_ns - release_ns_};
      d.scheduled.push_back(s);
      continue;
    }
    rearmed_inside_.erase(key);  // left: a next entry is a strike of its own
    if (entered != tip_inside_.end() && n.dot(entered->second) > 0 && !Near(instrument, p.p_W)) {
      tip_inside_.erase(
          entered);  // left by rearm_distance_m where it entered: the next entry strikes
      d.rearmed.push_back({sensor, instrument, false});
    }
  }
  return d;
}

Decisions StrikePolicy::OnEstimateNow(uint32_t sensor, const TipPose& now_pose, int64_t now_ns) {
  RequireFinite(now_pose, "OnEstimateNow", sensor);
  Stick& stick = sticks_[sensor];
  const int64_t t = now_pose.sample_t_ns;
  // The interval before the latest estimate estimates the one to the next.
  if (stick.has_now && t > stick.now.sample_t_ns) stick.now_interval_ns = t - stick.now.sample_t_ns;
  stick.now = now_pose;
  stick.has_now = true;
  Decisions d;
  if (stick.now_interval_ns <= 0) return d;
  for (auto it = pending_.begin(); it != pending_.end();) {
    const ScheduleSound& s = it->second.sound;
    const int64_t release = it->second.release_ns;
    // Only at the last two estimates before the release (two: the last may be processed after
    // the release), and never for a sound scheduled again.
    if (s.sensor != sensor || s.again || now_ns >= release || t > release ||
        t + 2 * stick.now_interval_ns <= release) {
      ++it;
      continue;
    }
    // Along the path, at most kPathStep apart, up to the sound's time plus the tolerance.
    const double to_sound = (s.t_ns - t) * 1e-9;
    const double horizon = std::max(0.0, to_sound + options_.arrival_tolerance_s);
    if (FirstReach(s.instrument, now_pose, 0.0, horizon) >= 0) {
      ++it;
      continue;
    }
    // The evidence: how late, in tolerances, the stick comes at its velocity.
    CancelEvidence evidence;
    evidence.reason = CancelReason::kLateArrival;
    evidence.model = now_pose.model;
    evidence.alarm = 0;
    evidence.sigma = kMaxLateness;
    const double tol = options_.arrival_tolerance_s;
    if (tol > 0) {
      const double reach =
          FirstReach(s.instrument, now_pose, horizon, std::max(0.0, to_sound) + kMaxLateness * tol);
      if (reach >= 0) evidence.sigma = std::clamp((reach - to_sound) / tol, 1.0, kMaxLateness);
    }
    // Re-armed: while the predicted tip is still inside, the next pose schedules the strike
    // again, a lead later (the stick comes, later than the cancelled sound said).
    const Key key(sensor, s.instrument);
    tip_inside_.erase(key);
    rearmed_inside_.insert(key);
    d.cancelled.push_back({s.sound_id, sensor, s.instrument, evidence});
    d.rearmed.push_back({sensor, s.instrument, true});
    it = pending_.erase(it);
  }
  return d;
}

double StrikePolicy::FirstReach(int instrument, const TipPose& from, double t0, double t1) const {
  if (t1 < t0) return -1;
  const Eigen::Vector3d& x0 = from.p_W;
  const Eigen::Vector3d& v = from.v_W;
  const int n =
      std::clamp(static_cast<int>(std::ceil(v.norm() * (t1 - t0) / kPathStep)), 1, kMaxPathPoints);
  double before = t0;
  for (int k = 0; k <= n; ++k) {
    const double tk = t0 + (t1 - t0) * k / n;
    if (!geometry_.Inside(instrument, x0 + v * tk)) {
      before = tk;
      continue;
    }
    if (k == 0) return tk;
    // Between the last point outside and this one: the surface by bisection, to well under
    // a millisecond (the lateness is reported in tolerances of tens of milliseconds).
    double after = tk;
    for (int i = 0; i < kBisections; ++i) {
      const double mid = 0.5 * (before + after);
      if (geometry_.Inside(instrument, x0 + v * mid)) {
        after = mid;
      } else {
        before = mid;
      }
    }
    return after;
  }
  return -1;
}

Decisions StrikePolicy::OnAlarm(uint32_t sensor, const Alarm& alarm, int64_t now_ns) {
  if (!std::isfinite(alarm.sigma) || alarm.sigma < 0) {
    throw std::invalid_argument("StrikePolicy::OnAlarm: sensor " + std::to_string(sensor) +
                                " has an alarm of kind " + std::to_string(alarm.kind) +
                                " with sigma " + std::to_string(alarm.sigma) +
                                "; it must be a finite value >= 0 (validate alarms before)");
  }
  const bool braking = alarm.kind == kAlarmBraking;
  Decisions d;
  auto st = sticks_.find(sensor);
  if (!braking && (st == sticks_.end() || !st->second.has_sound_pose)) return d;
  for (auto it = pending_.begin(); it != pending_.end();) {
    const ScheduleSound& s = it->second.sound;
    if (s.sensor != sensor || now_ns >= it->second.release_ns) {
      ++it;
      continue;
    }
    bool cancel;
    if (braking) {
      // At the instrument (within rearm_distance_m, by the bank's estimate of now), the braking
      // is the strike's own rebound: nothing to cancel.
      cancel =
          !(st != sticks_.end() && st->second.has_now && Near(s.instrument, st->second.now.p_W));
    } else {
      // Kept when the stick is inside at the sound's time, or at one of the points after it up
      // to the tolerance (a thin instrument may be passed through between two).
      const TipPose& p = st->second.sound_pose;
      const double dt0 = (s.t_ns - p.target_t_ns) * 1e-9;
      cancel = true;
      for (int k = 0; k <= kRecheckPoints && cancel; ++k) {
        const double dt = dt0 + options_.sound_tolerance_s * k / kRecheckPoints;
        cancel = !geometry_.Inside(s.instrument, p.p_W + p.v_W * dt);
      }
    }
    if (!cancel) {
      ++it;
      continue;
    }
    CancelEvidence evidence;
    evidence.reason = braking ? CancelReason::kBraking : CancelReason::kNotReaching;
    evidence.model = alarm.model;
    evidence.alarm = alarm.kind;
    evidence.sigma = alarm.sigma;
    d.cancelled.push_back({s.sound_id, sensor, s.instrument, evidence});
    it = pending_.erase(it);
  }
  return d;
}

Decisions StrikePolicy::OnContactForecast(uint32_t sensor, int instrument, const ContactForecast& f,
                                          const ContactRule& rule, int64_t next_interval_ns) {
  const std::pair<const char*, double> values[] = {{"sigma_s", f.sigma_s},
                                                   {"speed", f.speed},
                                                   {"clearance_sigmas", f.clearance_sigmas},
                                                   {"rule.lead_s", rule.lead_s},
                                                   {"rule.max_sigma_s", rule.max_sigma_s},
                                                   {"rule.cancel_sigmas", rule.cancel_sigmas}};
  for (const auto& [name, value] : values) {
    if (!std::isfinite(value) || value < 0) {
      throw std::invalid_argument("StrikePolicy::OnContactForecast: sensor " +
                                  std::to_string(sensor) + " has " + name + " " +
                                  std::to_string(value) + "; it must be a finite value >= 0");
    }
  }
  Decisions d;
  const Key key(sensor, instrument);
  ContactKey& k = contact_[key];
  const int64_t lead_ns = static_cast<int64_t>(std::llround(rule.lead_s * 1e9));
  const int64_t now = f.sample_t_ns;
  // A later forecast against the pending sound.
  auto pending = k.sound_id ? pending_.find(k.sound_id) : pending_.end();
  if (pending != pending_.end() && now >= pending->second.release_ns) pending = pending_.end();
  if (rule.cancel_sigmas > 0 && pending != pending_.end()) {
    const ScheduleSound& s = pending->second.sound;
    double sigma = 0;
    if (!f.contact) {
      sigma = f.clearance_sigmas;
    } else {
      const double late = (f.contact_t_ns - s.t_ns) * 1e-9 - options_.arrival_tolerance_s;
      sigma = late > 0 ? late / std::max(f.sigma_s, 1e-6) : 0.0;
    }
    if (sigma > rule.cancel_sigmas) {
      CancelEvidence evidence;
      evidence.reason = CancelReason::kNotReaching;
      evidence.model = f.model;
      evidence.alarm = 0;
      evidence.sigma = sigma;
      d.cancelled.push_back({s.sound_id, sensor, instrument, evidence});
      pending_.erase(pending);
      k.sound_id = 0;
      k.armed = true;
      d.rearmed.push_back({sensor, instrument, false});
    }
  }
  const bool imminent = f.contact && f.contact_t_ns - now <= lead_ns + next_interval_ns;
  if (!k.armed && now >= k.sound_t_ns && !imminent) {
    k.armed = true;
    d.rearmed.push_back({sensor, instrument, false});
  }
  if (k.armed && imminent && f.sigma_s <= rule.max_sigma_s) {
    ScheduleSound s;
    s.sound_id = ++last_id_;
    s.sensor = sensor;
    s.instrument = instrument;
    s.t_ns = std::max(f.contact_t_ns, now + lead_ns);
    s.strike_speed = f.speed;
    pending_[s.sound_id] = {s, s.t_ns - release_ns_};
    d.scheduled.push_back(s);
    k.armed = false;
    k.sound_t_ns = s.t_ns;
    k.sound_id = s.sound_id;
  }
  return d;
}

std::vector<uint64_t> StrikePolicy::Release(int64_t now_ns) {
  std::vector<uint64_t> released;
  for (auto it = pending_.begin(); it != pending_.end();) {
    if (now_ns >= it->second.release_ns) {
      released.push_back(it->first);
      it = pending_.erase(it);
    } else {
      ++it;
    }
  }
  return released;
}

}  // namespace dsim::musicworld
