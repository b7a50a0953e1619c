#pragma once
// MusicWorldAgent: a node's part of MusicWorld (thesis 3.3-3.4), without DDS. Sticks bound to
// tracked sensors (the scene's `sensors`) follow their predicted poses; a stick tip predicted
// (lead ~1/15 s) to enter an instrument this node owns schedules a SoundEvent for the predicted
// time, cancelled before its release on a PredictionEvent or at the last estimates of now. The
// strikes, cancellations and re-arms are musicworld::StrikePolicy's (the rules, their
// tolerances and their reasons are in musicworld/strike_policy.h); the agent turns samples
// into the policy's inputs and its decisions into SoundEvents, and moves the sticks.
//
// The node hands it the samples it took (OnPose, OnAlarm) and calls Release and MoveSticks at
// its step; what the agent publishes goes to the sink it was given. Which instruments and
// sticks are this node's is asked of `owns` (the node's claims) each time.
#include <PredictedPose.h>
#include <PredictionEvent.h>
#include <SoundEvent.h>

#include <cstdint>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "musicworld/strike_policy.h"
#include "physics/scene.h"
#include "physics/world.h"

namespace dsim {

class MusicWorldAgent {
 public:
  using Sink = std::function<void(const SoundEvent&)>;
  using Owns = std::function<bool(int body)>;
  static constexpr double kRenderLeadS = 1.0 / 30, kSoundLeadS = 1.0 / 15;

  // The scene's instruments and sensor bindings, as bodies of `world` (which outlives the
  // agent). node_id: the high bits of this node's SoundEvent ids (the policy's sound ids 1, 2,
  // ... are the low 40).
  MusicWorldAgent(uint32_t node_id, const SceneConfig& scene, World* world, Owns owns, Sink sink);
  MusicWorldAgent(const MusicWorldAgent&) = delete;
  MusicWorldAgent& operator=(const MusicWorldAgent&) = delete;

  bool has_sticks() const { return !stick_of_.empty(); }
  bool has_instruments() const { return !instrument_of_.empty(); }
  bool BindsSensor(uint32_t sensor) const { return stick_of_.count(sensor) > 0; }
  bool IsStick(int body) const;

  // A predicted pose of any sensor, at `now_ns` (CLOCK_REALTIME). Returns "" or why it was
  // refused (non-finite numbers, an orientation that is not a unit quaternion); a pose of a
  // sensor bound to no stick is ignored. The pose nearest 1/30 s ahead moves the stick, the
  // one nearest 1/15 s may strike, the bank's estimate of now (lead 0) checks arrivals.
  std::string OnPose(const PredictedPose& p, int64_t now_ns);
  // An alarm of a predictor, validated by the caller (wire::ValidatePredictionEvent): the
  // policy's cancellations (a braking alarm away from the instrument, or another alarm with a
  // prediction that no longer reaches it).
  void OnAlarm(const PredictionEvent& e, int64_t now_ns);
  // Sounds released by now_ns can no longer be cancelled.
  void Release(int64_t now_ns);
  // Sticks this node owns follow their sensors' poses predicted for rendering, carried on to
  // now_ns by their velocity (at most 0.2 s): kinematic bodies whose state is set.
  void MoveSticks(int64_t now_ns);

  int64_t sounds_scheduled() const { return sounds_scheduled_; }
  int64_t sounds_cancelled() const { return sounds_cancelled_; }
  size_t sounds_pending() const { return sounds_pending_.size(); }

  // The SoundEvent code (CANCEL_*) of a cancellation's reason.
  static uint32_t CancelCode(musicworld::CancelReason r);

 private:
  struct SensorPoses {
    PredictedPose render, sound;  // leads nearest 1/30 s and 1/15 s
    bool has_render = false, has_sound = false;
  };
  // The instruments as the strike policy sees them: the world (inside where the inside-outside
  // function is below 1, outward along its gradient).
  struct WorldInstruments : musicworld::InstrumentGeometry {
    explicit WorldInstruments(const World* w) : world(w) {}
    bool Inside(int body, const Eigen::Vector3d& x) const override;
    Eigen::Vector3d Outward(int body, const Eigen::Vector3d& x) const override;
    const World* world;
  };

  void DetectStrikes(uint32_t sensor, const PredictedPose& p);
  // Publishes the cancellations of pending sounds that the policy decided, with their evidence.
  void CancelSounds(const musicworld::Decisions& d);

  const uint32_t me_;
  World* world_;
  Owns owns_;
  Sink sink_;
  std::map<uint32_t, int> stick_of_;       // sensor id -> stick body index
  std::map<int, uint32_t> instrument_of_;  // body index -> INSTRUMENT_*
  std::map<uint32_t, SensorPoses> poses_;
  WorldInstruments instruments_;
  musicworld::StrikePolicy policy_{instruments_};
  std::map<uint64_t, SoundEvent> sounds_pending_;  // by the policy's sound id, until released
  int64_t sounds_scheduled_ = 0, sounds_cancelled_ = 0;
};

}  // namespace dsim
