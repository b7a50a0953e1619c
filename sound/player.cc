#include "sound/player.h"

#include <cmath>

namespace dsim::sound {

Player::Player(int64_t start_ns, int rate_hz) : start_ns_(start_ns), timeline_(rate_hz) {}

std::string Player::Schedule(const SoundRequest& r, int64_t now_ns) {
  if (pending_.count(r.event_id) || done_.count(r.event_id)) return "";  // a repeat: already known
  if (!std::isfinite(r.strike_velocity) || r.strike_velocity < 0 || r.strike_velocity > 100)
    return "strike velocity out of range";
  if (r.scheduled_ns < start_ns_) return "scheduled before the player started";
  if ((r.scheduled_ns - now_ns) * 1e-9 > kMaxAheadS) return "scheduled more than 10 s ahead";
  pending_[r.event_id] = {r, false};
  return "";
}

void Player::Cancel(uint64_t event_id, int64_t now_ns, const nlohmann::json& evidence) {
  auto it = pending_.find(event_id);
  if (it == pending_.end()) {
    auto d = done_.find(event_id);
    if (d != done_.end() && d->second) {
      ++too_late_;
      nlohmann::json entry = {
          {"event", "cancel_too_late"}, {"event_id", event_id}, {"t_ns", now_ns}};
      if (evidence.is_object()) entry.update(evidence);
      log_.push_back(std::move(entry));
    }
    return;
  }
  const SoundRequest& r = it->second.request;
  ++cancelled_;
  nlohmann::json entry = {{"event", "cancelled"},
                          {"event_id", event_id},
                          {"sensor_id", r.sensor_id},
                          {"object_id", r.object_id},
                          {"instrument", InstrumentName(r.instrument)},
                          {"scheduled_t_ns", r.scheduled_ns},
                          {"t_ns", now_ns},
                          {"before_s", (r.scheduled_ns - now_ns) * 1e-9}};
  if (evidence.is_object()) entry.update(evidence);
  log_.push_back(std::move(entry));
  done_[event_id] = false;
  pending_.erase(it);
}

void Player::Advance(int64_t now_ns) {
  for (auto it = pending_.begin(); it != pending_.end();) {
    const SoundRequest& r = it->second.request;
    if (now_ns < r.scheduled_ns - static_cast<int64_t>(std::llround(kReleaseS * 1e9))) {
      ++it;
      continue;
    }
    const double scheduled_t = (r.scheduled_ns - start_ns_) * 1e-9;
    const double t = std::max(scheduled_t, floor_s_);
    timeline_.AddStrike(t, r.instrument, r.strike_velocity);
    earliest_added_s_ = std::min(earliest_added_s_, t);
    ++played_;
    if (t > scheduled_t) ++played_late_;
    log_.push_back({{"event", "played"},
                    {"event_id", r.event_id},
                    {"sensor_id", r.sensor_id},
                    {"object_id", r.object_id},
                    {"node_id", r.node_id},
                    {"instrument", InstrumentName(r.instrument)},
                    {"scheduled_t_ns", r.scheduled_ns},
                    {"released_t_ns", now_ns},
                    {"t_s", t},
                    {"late_s", t - scheduled_t},
                    {"strike_velocity", r.strike_velocity}});
    done_[r.event_id] = true;
    it = pending_.erase(it);
  }
}

}  // namespace dsim::sound
