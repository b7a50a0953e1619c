#pragma once
// The MusicWorld strike policy (thesis sections 3.3-3.4, figs. 3-4 to 3-6): when a stick's
// predicted tip enters an instrument, schedule the instrument's sound for the predicted time;
// before the sound's release, cancel it when the prediction proves wrong. One policy for the
// live node (sim_node, over DDS) and the offline evaluator (`dsim musicworld-eval`): plain
// poses and alarms in, decisions out; time is injected (int64 ns on any one clock), and the
// instruments are seen only through InstrumentGeometry.
//
// The rules (docs/musicworld.md):
// - Strike: a pose at the sound lead (OnSoundPose) whose tip is inside an instrument that the
//   tip was not already inside schedules a sound at the pose's target time. The strike re-arms
//   once the predicted tip has left by rearm_distance_m (5 mm) on the side it entered (a prediction
//   that overshoots through an instrument and comes back does not strike it again from below).
// - Release: a sound is released release_s (5 ms) before its time; from then on nothing cancels
//   it (Release drops it).
// - Braking alarm (OnAlarm, an alarm of kind kAlarmBraking): every unreleased sound of the
//   stick is cancelled (the hand is stopping the stick; the prediction that scheduled the sound
//   carried the motion on), unless the bank's estimate of now (OnEstimateNow) puts the stick
//   within rearm_distance_m of the sound's instrument (there the braking is the strike's own
//   rebound).
// - Other alarm: an unreleased sound is cancelled when the latest sound-lead pose, moved on by
//   its velocity to the sound's time and up to sound_tolerance_s (50 ms) past it, does not reach
//   the instrument (a sound scheduled a little early for a strike that comes is kept).
// - Arrival: at the last two estimates of now before a sound's release, the stick, moving on
//   from the estimate at its velocity, must reach the instrument by the sound's time plus
//   arrival_tolerance_s (30 ms), or the sound is cancelled (an overshoot whose braking has not
//   shown yet, or a sound too early for the strike that comes) and the strike re-armed: while
//   the predicted tip is still inside, the next sound-lead pose schedules it again, a lead
//   later, and that sound is not checked so again (by its last samples the stick may have
//   struck and rebounded).
// - Contact forecast (OnContactForecast, the time-to-contact schedule): a forecast that the
//   stick meets an instrument at a time t_c (with standard deviation sigma) schedules the sound
//   for t_c once the contact is within the lead (t_c - sample <= lead + the interval to the
//   next sample, so that the next sample would be too late) and sigma <= max_sigma_s; a sound
//   is never due before sample + lead (the pipeline's delay). One sound per stroke: the key
//   re-arms once its sound's time has passed and no contact is imminent. With cancel_sigmas > 0
//   a pending sound is cancelled (kNotReaching, no alarm) when a later forecast says the
//   contact comes later than the sound's time plus arrival_tolerance_s by more than
//   cancel_sigmas of its standard deviation, or that no contact lies ahead and the stick is
//   cancel_sigmas standard deviations of the stream's noise clear of the instrument; the key is
//   then re-armed (the next imminent forecast schedules again, a lead later).
// Every cancellation names its evidence (CancelEvidence): the rule, the predictor model and
// alarm kind behind it, and how many standard deviations of its noise the evidence was out.
//
// Bad input: poses with non-finite numbers and alarms whose sigma is negative or not finite
// are refused with std::invalid_argument (the caller validates messages before; this is the
// policy's own guard). Instruments are the caller's integer ids; the policy keeps no list of
// them: OnSoundPose is told which instruments the caller schedules for now (a node schedules
// only for the instruments it owns).
#include <Eigen/Core>
#include <cstdint>
#include <map>
#include <set>
#include <utility>
#include <vector>

namespace dsim::musicworld {

// The shapes of the instruments, as the policy needs them. Positions in the world frame, m.
class InstrumentGeometry {
 public:
  virtual ~InstrumentGeometry() = default;
  // Whether x lies inside instrument `instrument`.
  virtual bool Inside(int instrument, const Eigen::Vector3d& x_W) const = 0;
  // The unit outward normal of the instrument's surface for x (its gradient direction; up,
  // +z, where it has none).
  virtual Eigen::Vector3d Outward(int instrument, const Eigen::Vector3d& x_W) const = 0;
};

// A pose of a stick's tip (the sensor's position), predicted at sample_t_ns for target_t_ns.
struct TipPose {
  int64_t sample_t_ns = 0;  // time of the latest sensor sample the prediction used
  int64_t target_t_ns = 0;  // time the pose is predicted for (sample + lead)
  Eigen::Vector3d p_W = Eigen::Vector3d::Zero();  // m
  Eigen::Vector3d v_W = Eigen::Vector3d::Zero();  // m/s
  uint32_t model = 0;  // the predictor model that made it (PREDICTOR_*, idl/PredictedPose.idl)
};

// The alarm kinds, as PredictionEvent numbers them (PREDICTION_*, idl/PredictionEvent.idl).
enum AlarmKind : uint32_t {
  kAlarmModelSwitch = 1,
  kAlarmInnovationOutlier = 2,
  kAlarmReset = 3,
  kAlarmBraking = 4,
};

// An alarm of a stick's predictor, with what raised it.
struct Alarm {
  uint32_t kind = kAlarmReset;  // AlarmKind
  uint32_t model = 0;           // PREDICTOR_*: the model whose statistic raised it
  // How far outside its noise the statistic was, in standard deviations (>= 0): sqrt(nis) of
  // an innovation (model switch, innovation outlier), the deceleration along the motion over
  // its standard deviation (braking), 0 for a reset.
  double sigma = 0;
};

enum class CancelReason {
  kBraking,      // a braking alarm, the stick away from the instrument
  kNotReaching,  // another alarm, and the latest prediction does not reach the instrument
  kLateArrival,  // at the last estimates before the release, the stick comes too late
};
inline constexpr int kCancelReasons = 3;  // CancelReason's values, 0 .. kCancelReasons - 1
const char* CancelReasonName(CancelReason r);

struct ScheduleSound {
  uint64_t sound_id = 0;  // 1, 2, ... in the order scheduled
  uint32_t sensor = 0;
  int instrument = 0;
  int64_t t_ns = 0;         // when it sounds (the pose's target time)
  double strike_speed = 0;  // tip speed into the instrument along its inward normal (m/s, >= 0)
  bool again = false;  // scheduled again after a kLateArrival cancellation; not checked so again
};

// Why a sound was cancelled (SoundEvent's cancel_reason and evidence_* fields).
struct CancelEvidence {
  CancelReason reason = CancelReason::kBraking;
  // PREDICTOR_*: the model of the alarm (kBraking, kNotReaching), or of the estimate of now
  // that came too late (kLateArrival; the bank's short-memory model in sim_node).
  uint32_t model = 0;
  uint32_t alarm = 0;  // AlarmKind of the alarm; 0 for kLateArrival (no alarm)
  // Standard deviations outside the noise: the alarm's sigma (kBraking, kNotReaching); for
  // kLateArrival the lateness in units of arrival_tolerance_s (> 1; see OnEstimateNow).
  double sigma = 0;
};

struct CancelSound {
  uint64_t sound_id = 0;
  uint32_t sensor = 0;
  int instrument = 0;
  CancelEvidence evidence;
};

// A strike of (sensor, instrument) armed again: the next entry of the predicted tip schedules.
struct Rearm {
  uint32_t sensor = 0;
  int instrument = 0;
  bool inside = false;  // re-armed by a kLateArrival cancellation while the predicted tip is inside
};

// A forecast of a stick's contact with one instrument (time to contact), made at sample_t_ns.
struct ContactForecast {
  int64_t sample_t_ns = 0;   // the latest sample's time
  bool contact = false;      // a contact lies ahead (or the stick is inside now)
  int64_t contact_t_ns = 0;  // when (the sound's time if scheduled); >= sample_t_ns - lead
  double sigma_s = 0;        // its standard deviation (s, >= 0)
  double speed = 0;          // m/s into the instrument (>= 0)
  // Without a contact ahead: how far the stick is clear of the instrument, in standard
  // deviations of the stream's noise (>= 0; the evidence of a kNotReaching cancellation).
  double clearance_sigmas = 0;
  uint32_t model = 0;  // PREDICTOR_*: the model that made it
};

// How contact forecasts schedule and cancel.
struct ContactRule {
  double lead_s = 1.0 / 15;  // a sound is decided at least this long before its time
  double max_sigma_s = 1.0;  // schedule only forecasts at least this certain (s)
  double cancel_sigmas = 0;  // 0: no cancellation by later forecasts
};

struct Decisions {
  std::vector<ScheduleSound> scheduled;
  std::vector<CancelSound> cancelled;
  std::vector<Rearm> rearmed;
  bool empty() const { return scheduled.empty() && cancelled.empty() && rearmed.empty(); }
};

// The policy's tolerances. The defaults are the ones sim_node runs with and
// `dsim musicworld-eval` reports; each has its reason beside it.
struct StrikePolicyOptions {
  // How far a sound may fall from its strike and still be heard as it: the match window of
  // `dsim musicworld-eval` (HitEvalOptions::match_window_s). The recheck on an alarm other
  // than braking keeps a sound the stick reaches this long after its time.
  double sound_tolerance_s = 0.05;
  // How far out of an instrument a predicted tip must go, on the side it entered, before its
  // next entry is a new strike: noise about the surface does not strike twice. Also how near
  // the instrument a braking stick is at the strike's own rebound.
  double rearm_distance_m = 0.005;
  // How late after its sound's time a stick may reach the instrument at the last two
  // estimates before the release (HitEvalOptions::arrival_tolerance_s): between the on-time
  // tolerance (10 ms) and the match window; on the drummer's hits the estimate is within 15 ms
  // of the sound's time 95 % of the time, and for the feints the filter schedules early it is
  // 25-100 ms late.
  double arrival_tolerance_s = 0.03;
  // A sound is released this long before its time (the sound node must hold it to play it on
  // time); from then on it is no longer cancelled.
  double release_s = 0.005;
};

class StrikePolicy {
 public:
  // The arrival check follows the path at points at most this far apart (m), at most
  // kMaxPathPoints + 1 of them: an instrument thicker than that is not stepped over.
  static constexpr double kPathStep = 0.005;
  static constexpr int kMaxPathPoints = 64;
  // The recheck on an alarm other than braking tries the sound's time and this many points
  // more, evenly up to sound_tolerance_s after it (a thin instrument may be passed through
  // between two).
  static constexpr int kRecheckPoints = 4;
  // The lateness a kLateArrival cancellation reports is looked for up to this many
  // arrival tolerances after the sound's time (and is this where the stick does not come).
  static constexpr double kMaxLateness = 10;

  // Throws std::invalid_argument when a tolerance is negative or not finite.
  explicit StrikePolicy(const InstrumentGeometry& geometry,
                        const StrikePolicyOptions& options = {});

  const StrikePolicyOptions& options() const { return options_; }

  // A pose of `sensor`'s tip at the sound lead: strikes into `instruments` (the ones the caller
  // schedules for now). The pose is also the latest prediction that OnAlarm rechecks against.
  Decisions OnSoundPose(uint32_t sensor, const TipPose& p, const std::vector<int>& instruments);
  // The bank's estimate of `sensor` now (lead 0: target = sample time), received at now_ns:
  // the arrival check of the sounds whose release is due within two estimates. A sound
  // cancelled so carries its lateness: the time after the sound's time at which the stick,
  // from the estimate at its velocity, first reaches the instrument, over arrival_tolerance_s
  // (so > 1), kMaxLateness where it does not reach it within that many tolerances (moving
  // away, or too slow).
  Decisions OnEstimateNow(uint32_t sensor, const TipPose& now_pose, int64_t now_ns);
  // An alarm of `sensor`'s predictor at now_ns (braking or another kind). Throws
  // std::invalid_argument when the alarm's sigma is negative or not finite.
  Decisions OnAlarm(uint32_t sensor, const Alarm& alarm, int64_t now_ns);
  // A contact forecast of `sensor` with `instrument` (OnContactForecast in the rules above);
  // next_interval_ns: the expected interval to the next forecast (the last sample interval).
  // Throws std::invalid_argument on a negative or non-finite sigma, speed or clearance, or a
  // rule with a negative or non-finite value.
  Decisions OnContactForecast(uint32_t sensor, int instrument, const ContactForecast& f,
                              const ContactRule& rule, int64_t next_interval_ns);
  // Drops the sounds released by now_ns (no longer cancellable); returns their ids.
  std::vector<uint64_t> Release(int64_t now_ns);

  // Whether x is inside `instrument` or within rearm_distance_m of it.
  bool Near(int instrument, const Eigen::Vector3d& x_W) const;

  size_t pending() const { return pending_.size(); }

 private:
  struct Pending {
    ScheduleSound sound;
    int64_t release_ns = 0;
  };
  struct Stick {
    bool has_sound_pose = false;
    TipPose sound_pose;
    bool has_now = false;
    TipPose now;
    int64_t now_interval_ns = 0;  // between the last two estimates of now; 0 until two came
  };
  using Key = std::pair<uint32_t, int>;  // (sensor, instrument)
  static constexpr int kBisections = 12;

  // The first time in [t0, t1] (s after `from`) at which `from`, moved on at its velocity, is
  // inside `instrument` (points at most kPathStep apart, at most kMaxPathPoints + 1, the
  // crossing refined by bisection); -1 where it is not.
  double FirstReach(int instrument, const TipPose& from, double t0, double t1) const;

  const InstrumentGeometry& geometry_;
  StrikePolicyOptions options_;
  int64_t release_ns_ = 0;
  std::map<uint32_t, Stick> sticks_;
  // The outward normal where the tip entered, until it leaves by rearm_distance_m on that side.
  std::map<Key, Eigen::Vector3d> tip_inside_;
  // Strikes a kLateArrival cancellation re-armed while the predicted tip was still inside.
  std::set<Key> rearmed_inside_;
  std::map<uint64_t, Pending> pending_;  // unreleased sounds, by id
  struct ContactKey {
    bool armed = true;
    int64_t sound_t_ns = 0;  // the last sound's time
    uint64_t sound_id = 0;   // the last sound, while pending
  };
  std::map<Key, ContactKey> contact_;
  uint64_t last_id_ = 0;
};

}  // namespace dsim::musicworld
