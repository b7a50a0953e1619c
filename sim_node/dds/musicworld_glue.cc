// The MusicWorld glue of the node (thesis 3.3-3.4): sticks bound to tracked sensors follow
// their predicted poses; strikes predicted into an instrument this node owns schedule SoundEvents,
// cancelled on a PredictionEvent before their release.
#include <algorithm>
#include <cmath>

#include "common/realtime.h"
#include "sim_node/dds/sim_node_impl.h"

namespace dsim {

void SimNode::Impl::ConfigureMusic() {
  for (const auto& o : scene.objects) {
    if (o.instrument.empty()) continue;
    const uint32_t code = o.instrument == "snare" ? INSTRUMENT_SNARE
                          : o.instrument == "tom" ? INSTRUMENT_TOM
                          : o.instrument == "cymbal" ? INSTRUMENT_CYMBAL
                                                     : INSTRUMENT_BELL;
    instrument_of[world->IndexOf(o.description.id)] = code;
  }
  for (const auto& k : scene.sensors) stick_of[static_cast<uint32_t>(k.id)] = world->IndexOf(k.object);
}

bool SimNode::Impl::FinitePose(const PredictedPose& p) {
  bool ok = true;
  for (double x : p.position()) ok = ok && std::isfinite(x);
  for (double x : p.velocity()) ok = ok && std::isfinite(x);
  for (double x : p.orientation()) ok = ok && std::isfinite(x);
  const auto& q = p.orientation();
  if (p.has_orientation()) ok = ok && std::abs(std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]) - 1) < 1e-3;
  return ok;
}

void SimNode::Impl::ProcessPoses() {
  if (!pose_r) return;
  PredictedPose p;
  SampleInfo info;
  while (pose_r->take_next_sample(&p, &info) == ReturnCode_t::RETCODE_OK) {
    if (!info.valid_data || !stick_of.count(p.sensor_id())) continue;
    if (!FinitePose(p)) {
      Reject("PredictedPose.invalid", "sensor " + std::to_string(p.sensor_id()));
      continue;
    }
    SensorPoses& s = poses[p.sensor_id()];
    if (p.lead_us() == 0 && p.model() == PREDICTOR_MM_SHORT_MEMORY) {
      CheckArrivals(p.sensor_id(), p, &s);
      continue;
    }
    const double lead = p.lead_us() * 1e-6;
    auto nearer = [&](const PredictedPose& held, bool has, double target) {
      return !has || held.lead_us() == p.lead_us() || std::abs(lead - target) < std::abs(held.lead_us() * 1e-6 - target);
    };
    if (nearer(s.render, s.has_render, kRenderLeadS)) {
      s.render = p;
      s.has_render = true;
    }
    if (nearer(s.sound, s.has_sound, kSoundLeadS)) {
      s.sound = p;
      s.has_sound = true;
      DetectStrikes(p.sensor_id(), p);
    }
  }
  if (!alarm_r) return;
  PredictionEvent e;
  while (alarm_r->take_next_sample(&e, &info) == ReturnCode_t::RETCODE_OK) {
    if (info.valid_data) CheckCancellations(e.sensor_id(), e.kind() == PREDICTION_BRAKING);
  }
  // Released sounds can no longer be cancelled.
  const int64_t now = RealtimeNowNs();
  for (auto it = sounds_pending.begin(); it != sounds_pending.end();) {
    if (now >= it->second.event.scheduled_t_ns() - static_cast<int64_t>(kSoundReleaseS * 1e9)) {
      it = sounds_pending.erase(it);
    } else {
      ++it;
    }
  }
}

// The tip predicted at p (position at p.target_t_ns) against the instruments this node owns.
void SimNode::Impl::DetectStrikes(uint32_t sensor, const PredictedPose& p) {
  if (!sound_w) return;
  const Eigen::Vector3d tip(p.position()[0], p.position()[1], p.position()[2]);
  const Eigen::Vector3d v(p.velocity()[0], p.velocity()[1], p.velocity()[2]);
  for (const auto& [body, code] : instrument_of) {
    if (!Owns(body)) continue;
    Eigen::Vector3d grad;
    const double G = world->InsideOutsideAt(body, tip, nullptr, &grad);
    const auto key = std::make_pair(sensor, body);
    const Eigen::Vector3d n = Outward(grad);
    auto entered = tip_inside.find(key);
    if (G < 1.0) {
      if (entered != tip_inside.end()) continue;  // still inside since it entered
      tip_inside.emplace(key, n);
      SoundEvent e;
      e.event_id((static_cast<uint64_t>(me) << 40) | ++sound_seq);
      e.kind(SOUND_SCHEDULED);
      e.node_id(me);
      e.sensor_id(sensor);
      e.object_id(static_cast<uint32_t>(world->body(body).id));
      e.instrument(code);
      e.scheduled_t_ns(p.target_t_ns());
      e.strike_velocity(std::max(0.0, -v.dot(n)));
      sound_w->write(&e);
      // A strike scheduled again, the stick still coming: not checked again at its last
      // samples (it may be checked after the stick has struck and rebounded).
      sounds_pending[e.event_id()] = {e, body, rearmed_inside.erase(key) > 0};
      ++sounds_scheduled;
      continue;
    }
    rearmed_inside.erase(key);  // left: a next entry is a strike of its own
    if (entered != tip_inside.end() && n.dot(entered->second) > 0 && !Near(body, tip)) {
      tip_inside.erase(entered);  // left by kRearmDistance where it entered: the next entry strikes
    }
  }
}

// An alarm of the predictor for `sensor`. Braking: every unreleased sound of its stick is
// cancelled (the hand is stopping the stick; the prediction that scheduled the sound carried
// the motion on), unless the stick is at the instrument. Another alarm: an unreleased sound
// is cancelled when the stick, by the latest prediction moved on to the sound's time plus
// kSoundToleranceS, still does not reach its instrument (a sound scheduled a little early
// for a strike that comes is kept).
void SimNode::Impl::CheckCancellations(uint32_t sensor, bool braking) {
  auto ps = poses.find(sensor);
  if (!braking && (ps == poses.end() || !ps->second.has_sound)) return;
  const int64_t now = RealtimeNowNs();
  for (auto it = sounds_pending.begin(); it != sounds_pending.end();) {
    SoundEvent& e = it->second.event;
    if (e.sensor_id() != sensor || now >= e.scheduled_t_ns() - static_cast<int64_t>(kSoundReleaseS * 1e9)) {
      ++it;
      continue;
    }
    bool cancel;
    if (braking) {
      // At the instrument (within kRearmDistance, by the bank's estimate of now), the
      // braking is the strike's own rebound: nothing to cancel.
      cancel = !(ps != poses.end() && ps->second.now_sample_ns != 0 && Near(it->second.body, ps->second.now_position));
    } else {
      // Kept when the stick is inside at the sound's time, or at one of the points after it
      // up to the tolerance (a thin instrument may be passed through between two).
      const PredictedPose& p = ps->second.sound;
      const double dt0 = (e.scheduled_t_ns() - p.target_t_ns()) * 1e-9;
      cancel = true;
      for (int k = 0; k <= 4 && cancel; ++k) {
        const double dt = dt0 + kSoundToleranceS * k / 4;
        const Eigen::Vector3d at(p.position()[0] + p.velocity()[0] * dt, p.position()[1] + p.velocity()[1] * dt,
                                 p.position()[2] + p.velocity()[2] * dt);
        cancel = world->InsideOutsideAt(it->second.body, at) > 1.0;
      }
    }
    it = cancel ? CancelSound(it) : std::next(it);
  }
}

// Whether x is inside instrument `body` or within kRearmDistance of it.
bool SimNode::Impl::Near(int body, const Eigen::Vector3d& x) const {
  Eigen::Vector3d grad;
  if (world->InsideOutsideAt(body, x, nullptr, &grad) < 1.0) return true;
  return world->InsideOutsideAt(body, x - kRearmDistance * Outward(grad)) < 1.0;
}

// The unit outward normal from an inside-outside gradient (up where it vanishes).
Eigen::Vector3d SimNode::Impl::Outward(const Eigen::Vector3d& grad) {
  return grad.norm() > 0 ? Eigen::Vector3d(grad.normalized()) : Eigen::Vector3d::UnitZ();
}

// Publishes the cancellation of a pending sound; returns the next one.
auto SimNode::Impl::CancelSound(std::map<uint64_t, PendingSound>::iterator it) -> std::map<uint64_t, PendingSound>::iterator {
  it->second.event.kind(SOUND_CANCELLED);
  sound_w->write(&it->second.event);
  ++sounds_cancelled;
  return sounds_pending.erase(it);
}

// The bank's estimate of where the sensor is now and how fast it moves (p, at lead 0). At
// the last two samples before an unreleased sound's release (two: the last may be processed
// after the release), the stick must reach the sound's instrument, moving on at that
// velocity, by the sound's time plus kSoundArrivalToleranceS, or the sound is cancelled (it
// was scheduled by an overshoot whose braking has not shown, or too early for the strike
// that comes) and the strike re-armed.
void SimNode::Impl::CheckArrivals(uint32_t sensor, const PredictedPose& p, SensorPoses* s) {
  const int64_t t = p.sample_t_ns();
  if (s->now_sample_ns != 0 && t > s->now_sample_ns) s->now_interval_ns = t - s->now_sample_ns;
  s->now_sample_ns = t;
  const Eigen::Vector3d at0(p.position()[0], p.position()[1], p.position()[2]);
  s->now_position = at0;
  if (s->now_interval_ns <= 0) return;
  const Eigen::Vector3d v(p.velocity()[0], p.velocity()[1], p.velocity()[2]);
  const int64_t now = RealtimeNowNs();
  for (auto it = sounds_pending.begin(); it != sounds_pending.end();) {
    SoundEvent& e = it->second.event;
    const int64_t release = e.scheduled_t_ns() - static_cast<int64_t>(kSoundReleaseS * 1e9);
    if (e.sensor_id() != sensor || it->second.again || now >= release || t > release ||
        t + 2 * s->now_interval_ns <= release) {
      ++it;
      continue;
    }
    // Along the path, at most 5 mm apart, up to the sound's time plus the tolerance.
    const double horizon = std::max(0.0, (e.scheduled_t_ns() - t) * 1e-9 + kSoundArrivalToleranceS);
    const int n = std::clamp(static_cast<int>(std::ceil(v.norm() * horizon / 0.005)), 1, 64);
    bool reaches = false;
    for (int k = 0; k <= n && !reaches; ++k) {
      reaches = world->InsideOutsideAt(it->second.body, at0 + v * (horizon * k / n)) < 1.0;
    }
    if (reaches) {
      ++it;
      continue;
    }
    // Re-armed: while the predicted tip is still inside, the next pose schedules the strike
    // again, a lead later (the stick comes, later than the cancelled sound said).
    tip_inside.erase({sensor, it->second.body});
    rearmed_inside.insert({sensor, it->second.body});
    it = CancelSound(it);
  }
}

// Sticks this node owns follow their sensors' poses predicted for rendering (kinematic:
// fixed bodies whose state is set, not integrated).
void SimNode::Impl::MoveSticks() {
  const int64_t now = RealtimeNowNs();
  for (const auto& [sensor, body] : stick_of) {
    auto ps = poses.find(sensor);
    if (!Owns(body) || ps == poses.end() || !ps->second.has_render) continue;
    const PredictedPose& p = ps->second.render;
    const double dt = std::clamp((now - p.target_t_ns()) * 1e-9, -0.2, 0.2);
    ObjectState st = world->body(body).state;
    st.p_WB = {p.position()[0] + p.velocity()[0] * dt, p.position()[1] + p.velocity()[1] * dt,
               p.position()[2] + p.velocity()[2] * dt};
    st.v_WB = {p.velocity()[0], p.velocity()[1], p.velocity()[2]};
    if (p.has_orientation()) {
      st.q_WB = Eigen::Quaterniond(p.orientation()[0], p.orientation()[1], p.orientation()[2], p.orientation()[3]).normalized();
    }
    world->SetState(body, st);
  }
}

}  // namespace dsim
