#include "sim_node/music_agent.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include "common/check.h"
#include "wire/predictor_wire.h"

namespace dsim {

namespace {

musicworld::TipPose TipOf(const PredictedPose& p) {
  musicworld::TipPose tip;
  tip.sample_t_ns = p.sample_t_ns();
  tip.target_t_ns = p.target_t_ns();
  tip.p_W = {p.position()[0], p.position()[1], p.position()[2]};
  tip.v_W = {p.velocity()[0], p.velocity()[1], p.velocity()[2]};
  tip.model = p.model();
  return tip;
}

uint32_t InstrumentCode(const std::string& name) {
  return name == "snare"    ? INSTRUMENT_SNARE
         : name == "tom"    ? INSTRUMENT_TOM
         : name == "cymbal" ? INSTRUMENT_CYMBAL
                            : INSTRUMENT_BELL;
}

}  // namespace

static_assert(PREDICTION_MODEL_SWITCH == musicworld::kAlarmModelSwitch &&
                  PREDICTION_INNOVATION_OUTLIER == musicworld::kAlarmInnovationOutlier &&
                  PREDICTION_RESET == musicworld::kAlarmReset &&
                  PREDICTION_BRAKING == musicworld::kAlarmBraking,
              "the policy's alarm kinds are PredictionEvent's");

MusicWorldAgent::MusicWorldAgent(uint32_t node_id, const SceneConfig& scene, World* world,
                                 Owns owns, Sink sink)
    : me_(node_id),
      world_(world),
      owns_(std::move(owns)),
      sink_(std::move(sink)),
      instruments_(world) {
  for (const auto& o : scene.objects) {
    if (!o.instrument.empty())
      instrument_of_[world->IndexOf(o.description.id)] = InstrumentCode(o.instrument);
  }
  for (const auto& k : scene.sensors)
    stick_of_[static_cast<uint32_t>(k.id)] = world->IndexOf(k.object);
}

bool MusicWorldAgent::IsStick(int body) const {
  return std::any_of(stick_of_.begin(), stick_of_.end(),
                     [body](const auto& s) { return s.second == body; });
}

bool MusicWorldAgent::WorldInstruments::Inside(int body, const Eigen::Vector3d& x) const {
  return world->InsideOutsideAt(body, x) < 1.0;
}

Eigen::Vector3d MusicWorldAgent::WorldInstruments::Outward(int body,
                                                           const Eigen::Vector3d& x) const {
  Eigen::Vector3d grad;
  world->InsideOutsideAt(body, x, nullptr, &grad);
  return grad.norm() > 0 ? Eigen::Vector3d(grad.normalized()) : Eigen::Vector3d::UnitZ();
}

std::string MusicWorldAgent::OnPose(const PredictedPose& p, int64_t now_ns) {
  if (!BindsSensor(p.sensor_id())) return "";
  const std::string why = wire::ValidatePredictedPose(p);
  if (!why.empty()) return why;
  if (p.lead_us() == 0 && p.model() == PREDICTOR_MM_SHORT_MEMORY) {
    // The bank's estimate of where the sensor is now and how fast it moves: the policy's check
    // at the last two estimates before a sound's release.
    CancelSounds(policy_.OnEstimateNow(p.sensor_id(), TipOf(p), now_ns));
    return "";
  }
  SensorPoses& s = poses_[p.sensor_id()];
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
  return "";
}

// The tip predicted at p (position at p.target_t_ns) against the instruments this node owns:
// each strike the policy decides is published as a SoundEvent for its time.
void MusicWorldAgent::DetectStrikes(uint32_t sensor, const PredictedPose& p) {
  if (instrument_of_.empty()) return;
  std::vector<int> owned;
  for (const auto& [body, code] : instrument_of_) {
    if (owns_(body)) owned.push_back(body);
  }
  for (const musicworld::ScheduleSound& s :
       policy_.OnSoundPose(sensor, TipOf(p), owned).scheduled) {
    SoundEvent e;
    e.event_id((static_cast<uint64_t>(me_) << 40) | s.sound_id);
    e.kind(SOUND_SCHEDULED);
    e.node_id(me_);
    e.sensor_id(sensor);
    e.object_id(static_cast<uint32_t>(world_->body(s.instrument).id));
    e.instrument(instrument_of_.at(s.instrument));
    e.scheduled_t_ns(s.t_ns);
    e.strike_velocity(s.strike_speed);
    sink_(e);
    sounds_pending_[s.sound_id] = e;
    ++sounds_scheduled_;
  }
}

void MusicWorldAgent::OnAlarm(const PredictionEvent& e, int64_t now_ns) {
  const musicworld::Alarm alarm{e.kind(), e.from_model(), std::sqrt(e.nis())};
  CancelSounds(policy_.OnAlarm(e.sensor_id(), alarm, now_ns));
}

void MusicWorldAgent::Release(int64_t now_ns) {
  for (uint64_t id : policy_.Release(now_ns)) sounds_pending_.erase(id);
}

uint32_t MusicWorldAgent::CancelCode(musicworld::CancelReason r) {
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

void MusicWorldAgent::CancelSounds(const musicworld::Decisions& d) {
  for (const musicworld::CancelSound& c : d.cancelled) {
    auto it = sounds_pending_.find(c.sound_id);
    // The policy's unreleased sounds are the ones published.
    DSIM_DEMAND(it != sounds_pending_.end());
    it->second.kind(SOUND_CANCELLED);
    it->second.cancel_reason(CancelCode(c.evidence.reason));
    it->second.evidence_model(c.evidence.model);
    it->second.evidence_alarm(c.evidence.alarm);
    it->second.evidence_sigma(c.evidence.sigma);
    sink_(it->second);
    ++sounds_cancelled_;
    sounds_pending_.erase(it);
  }
}

void MusicWorldAgent::MoveSticks(int64_t now_ns) {
  for (const auto& [sensor, body] : stick_of_) {
    auto ps = poses_.find(sensor);
    if (!owns_(body) || ps == poses_.end() || !ps->second.has_render) continue;
    const PredictedPose& p = ps->second.render;
    const double dt = std::clamp((now_ns - p.target_t_ns()) * 1e-9, -0.2, 0.2);
    ObjectState st = world_->body(body).state;
    st.p_WB = {p.position()[0] + p.velocity()[0] * dt, p.position()[1] + p.velocity()[1] * dt,
               p.position()[2] + p.velocity()[2] * dt};
    st.v_WB = {p.velocity()[0], p.velocity()[1], p.velocity()[2]};
    if (p.has_orientation()) {
      st.q_WB = Eigen::Quaterniond(p.orientation()[0], p.orientation()[1], p.orientation()[2],
                                   p.orientation()[3])
                    .normalized();
    }
    world_->SetState(body, st);
  }
}

}  // namespace dsim
