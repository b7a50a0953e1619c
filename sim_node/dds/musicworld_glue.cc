// The MusicWorld glue of the node (thesis 3.3-3.4): sticks bound to tracked sensors follow
// their predicted poses; strikes predicted into an instrument this node owns schedule SoundEvents,
// cancelled before their release, as musicworld::StrikePolicy decides.
#include <algorithm>
#include <cmath>

#include "common/check.h"
#include "common/realtime.h"
#include "sim_node/dds/sim_node_impl.h"
#include "wire/predictor_wire.h"

namespace dsim {

void SimNode::Impl::ConfigureMusic() {
  for (const auto& o : scene.objects) {
    if (o.instrument.empty()) continue;
    const uint32_t code = o.instrument == "snare"    ? INSTRUMENT_SNARE
                          : o.instrument == "tom"    ? INSTRUMENT_TOM
                          : o.instrument == "cymbal" ? INSTRUMENT_CYMBAL
                                                     : INSTRUMENT_BELL;
    instrument_of[world->IndexOf(o.description.id)] = code;
  }
  for (const auto& k : scene.sensors)
    stick_of[static_cast<uint32_t>(k.id)] = world->IndexOf(k.object);
}

bool SimNode::Impl::FinitePose(const PredictedPose& p) {
  bool ok = true;
  for (double x : p.position()) ok = ok && std::isfinite(x);
  for (double x : p.velocity()) ok = ok && std::isfinite(x);
  for (double x : p.orientation()) ok = ok && std::isfinite(x);
  const auto& q = p.orientation();
  if (p.has_orientation())
    ok =
        ok && std::abs(std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]) - 1) < 1e-3;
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
      CheckArrivals(p.sensor_id(), p);
      continue;
    }
    const double lead = p.lead_us() * 1e-6;
    auto nearer = [&](const PredictedPose& held, bool has, double target) {
      return !has || held.lead_us() == p.lead_us() ||
             std::abs(lead - target) < std::abs(held.lead_us() * 1e-6 - target);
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
    if (!info.valid_data) continue;
    const std::string why = wire::ValidatePredictionEvent(e);
    if (!why.empty()) {
      Reject("PredictionEvent.invalid", "sensor " + std::to_string(e.sensor_id()) + ": " + why);
      continue;
    }
    CheckCancellations(e);
  }
  // Released sounds can no longer be cancelled.
  for (uint64_t id : strike_policy.Release(RealtimeNowNs())) sounds_pending.erase(id);
}

// The instruments as the strike policy sees them: this node's world (inside where the
// inside-outside function is below 1, outward along its gradient).
bool SimNode::Impl::WorldInstruments::Inside(int body, const Eigen::Vector3d& x) const {
  return node->world->InsideOutsideAt(body, x) < 1.0;
}

Eigen::Vector3d SimNode::Impl::WorldInstruments::Outward(int body, const Eigen::Vector3d& x) const {
  Eigen::Vector3d grad;
  node->world->InsideOutsideAt(body, x, nullptr, &grad);
  return SimNode::Impl::Outward(grad);
}

musicworld::TipPose SimNode::Impl::TipOf(const PredictedPose& p) {
  musicworld::TipPose tip;
  tip.sample_t_ns = p.sample_t_ns();
  tip.target_t_ns = p.target_t_ns();
  tip.p_W = {p.position()[0], p.position()[1], p.position()[2]};
  tip.v_W = {p.velocity()[0], p.velocity()[1], p.velocity()[2]};
  tip.model = p.model();
  return tip;
}

// The tip predicted at p (position at p.target_t_ns) against the instruments this node owns:
// each strike the policy decides is published as a SoundEvent for its time.
void SimNode::Impl::DetectStrikes(uint32_t sensor, const PredictedPose& p) {
  if (!sound_w) return;
  std::vector<int> owned;
  for (const auto& [body, code] : instrument_of) {
    if (Owns(body)) owned.push_back(body);
  }
  for (const musicworld::ScheduleSound& s :
       strike_policy.OnSoundPose(sensor, TipOf(p), owned).scheduled) {
    SoundEvent e;
    e.event_id((static_cast<uint64_t>(me) << 40) | s.sound_id);
    e.kind(SOUND_SCHEDULED);
    e.node_id(me);
    e.sensor_id(sensor);
    e.object_id(static_cast<uint32_t>(world->body(s.instrument).id));
    e.instrument(instrument_of.at(s.instrument));
    e.scheduled_t_ns(s.t_ns);
    e.strike_velocity(s.strike_speed);
    sound_w.Write(e);
    sounds_pending[s.sound_id] = e;
    ++sounds_scheduled;
  }
}

// An alarm of the predictor (validated): the policy's cancellations (a braking alarm away from
// the instrument, or another alarm with a prediction that no longer reaches it), with the
// alarm's evidence: its kind, the model whose statistic raised it, sqrt(nis) sigmas.
static_assert(PREDICTION_MODEL_SWITCH == musicworld::kAlarmModelSwitch &&
                  PREDICTION_INNOVATION_OUTLIER == musicworld::kAlarmInnovationOutlier &&
                  PREDICTION_RESET == musicworld::kAlarmReset &&
                  PREDICTION_BRAKING == musicworld::kAlarmBraking,
              "the policy's alarm kinds are PredictionEvent's");
void SimNode::Impl::CheckCancellations(const PredictionEvent& e) {
  const musicworld::Alarm alarm{e.kind(), e.from_model(), std::sqrt(e.nis())};
  CancelSounds(strike_policy.OnAlarm(e.sensor_id(), alarm, RealtimeNowNs()));
}

// The unit outward normal from an inside-outside gradient (up where it vanishes).
Eigen::Vector3d SimNode::Impl::Outward(const Eigen::Vector3d& grad) {
  return grad.norm() > 0 ? Eigen::Vector3d(grad.normalized()) : Eigen::Vector3d::UnitZ();
}

// CANCEL_* of a reason.
uint32_t SimNode::Impl::CancelCode(musicworld::CancelReason r) {
  switch (r) {
    case musicworld::CancelReason::kBraking:
      return CANCEL_BRAKING;
    case musicworld::CancelReason::kNotReaching:
      return CANCEL_NOT_REACHING;
    case musicworld::CancelReason::kLateArrival:
      return CANCEL_LATE_ARRIVAL;
  }
  DSIM_DEMAND(false);  // every reason has its code
  return 0;
}

// Publishes the cancellations the policy decided, each with its evidence.
void SimNode::Impl::CancelSounds(const musicworld::Decisions& d) {
  for (const musicworld::CancelSound& c : d.cancelled) {
    auto it = sounds_pending.find(c.sound_id);
    DSIM_DEMAND(it !=
                sounds_pending.end());  // the policy's unreleased sounds are the ones published
    it->second.kind(SOUND_CANCELLED);
    it->second.cancel_reason(CancelCode(c.evidence.reason));
    it->second.evidence_model(c.evidence.model);
    it->second.evidence_alarm(c.evidence.alarm);
    it->second.evidence_sigma(c.evidence.sigma);
    sound_w.Write(it->second);
    ++sounds_cancelled;
    sounds_pending.erase(it);
  }
}

// The bank's estimate of where the sensor is now and how fast it moves (p, at lead 0): the
// policy's check at the last two estimates before each unreleased sound's release.
void SimNode::Impl::CheckArrivals(uint32_t sensor, const PredictedPose& p) {
  CancelSounds(strike_policy.OnEstimateNow(sensor, TipOf(p), RealtimeNowNs()));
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
      st.q_WB = Eigen::Quaterniond(p.orientation()[0], p.orientation()[1], p.orientation()[2],
                                   p.orientation()[3])
                    .normalized();
    }
    world->SetState(body, st);
  }
}

}  // namespace dsim
