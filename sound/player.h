#pragma once
// What sound_node does with SoundEvents, apart from DDS and clocks (times are given): a
// scheduled sound is released kReleaseS before its time and then played into the timeline
// (t = 0 at the player's start); a cancellation that arrives before the release silences it,
// one that arrives later is too late (logged, the sound stays). Sounds
// scheduled before the player's start, or more than kMaxAheadS ahead, are refused. A real-time
// output learns where the timeline changed (TakeEarliestAdded) and says up to when it can no
// longer change what is heard (PlayNoEarlierThan): a sound released for an earlier time starts
// then instead, logged with how late it is.
#include <algorithm>
#include <cstdint>
#include <limits>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "sound/synth.h"

namespace dsim::sound {

struct SoundRequest {
  uint64_t event_id = 0;
  uint32_t sensor_id = 0, object_id = 0, node_id = 0;
  Instrument instrument = Instrument::kSnare;
  int64_t scheduled_ns = 0;  // CLOCK_REALTIME
  double strike_velocity = 0;
};

class Player {
 public:
  static constexpr double kReleaseS = 0.005;
  static constexpr double kMaxAheadS = 10.0;

  Player(int64_t start_ns, int rate_hz = 44100);
  // Returns "" or why the request is refused.
  std::string Schedule(const SoundRequest& r, int64_t now_ns);
  // A cancellation of event_id at now_ns; `evidence` (a JSON object: why the sound was
  // cancelled, e.g. the reason, the model and alarm and how many standard deviations) is
  // copied into its log entry.
  void Cancel(uint64_t event_id, int64_t now_ns,
              const nlohmann::json& evidence = nlohmann::json::object());
  // Releases and plays what is due by now_ns.
  void Advance(int64_t now_ns);
  // The timeline before t_s (s from the start) has been played: a sound released for an
  // earlier time starts at t_s.
  void PlayNoEarlierThan(double t_s) { floor_s_ = std::max(floor_s_, t_s); }
  // The earliest time (s from the start) at which a sound was put into the timeline since the
  // last call, +infinity if none: what a real-time output has to write again from.
  double TakeEarliestAdded() {
    const double t = earliest_added_s_;
    earliest_added_s_ = std::numeric_limits<double>::infinity();
    return t;
  }

  const Timeline& timeline() const { return timeline_; }
  Timeline& timeline() { return timeline_; }
  // One JSON object per played, cancelled or too-late event, in order.
  const std::vector<nlohmann::json>& log() const { return log_; }
  int played() const { return played_; }
  // Of the played sounds, those that started after their time (PlayNoEarlierThan).
  int played_late() const { return played_late_; }
  int cancelled() const { return cancelled_; }
  int too_late() const { return too_late_; }

 private:
  struct Pending {
    SoundRequest request;
    bool released = false;
  };
  int64_t start_ns_;
  double floor_s_ = 0;
  double earliest_added_s_ = std::numeric_limits<double>::infinity();
  Timeline timeline_;
  std::map<uint64_t, Pending> pending_;
  std::map<uint64_t, bool> done_;  // event id -> played (true) or cancelled (false)
  std::vector<nlohmann::json> log_;
  int played_ = 0, played_late_ = 0, cancelled_ = 0, too_late_ = 0;
};

}  // namespace dsim::sound
