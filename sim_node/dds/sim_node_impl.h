#pragma once
// SimNode::Impl, the node's state and its protocol steps, shared by the files that define its
// methods (sim_node.cc; the MusicWorld glue in musicworld_glue.cc). Private to sim_node/dds:
// it includes Fast DDS and the generated IDL types.
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <fstream>
#include <map>
#include <memory>
#include <mutex>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include <CommandPubSubTypes.h>
#include <ModalStatePubSubTypes.h>
#include <NodeTimingPubSubTypes.h>
#include <ObjectSpecPubSubTypes.h>
#include <OwnershipPubSubTypes.h>
#include <PredictedPosePubSubTypes.h>
#include <PredictionEventPubSubTypes.h>
#include <SoundEventPubSubTypes.h>
#include <Eigen/Dense>
#include <nlohmann/json.hpp>

#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>

#include "balancer/offload_rule.h"
#include "sim_node/claim_order.h"
#include "sim_node/dds/participant.h"
#include "sim_node/dds/sim_node.h"
#include "physics/scene.h"
#include "physics/world.h"
#include "musicworld/strike_policy.h"

namespace dsim {

struct SimNode::Impl {
  using Clock = std::chrono::steady_clock;
  using DataReader = eprosima::fastdds::dds::DataReader;
  using DataWriter = eprosima::fastdds::dds::DataWriter;
  using InstanceHandle_t = eprosima::fastdds::dds::InstanceHandle_t;
  using SampleInfo = eprosima::fastdds::dds::SampleInfo;
  using SampleInfoSeq = eprosima::fastdds::dds::SampleInfoSeq;
  using ReturnCode_t = eprosima::fastrtps::types::ReturnCode_t;

  static double Since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

  // Wakes the main loop when data or liveliness changes arrive; records lost writers.
  class Wake : public eprosima::fastdds::dds::DataReaderListener {
   public:
    void on_data_available(DataReader*) override { Notify(); }
    void on_liveliness_changed(DataReader*, const eprosima::fastdds::dds::LivelinessChangedStatus& s) override {
      {
        std::lock_guard<std::mutex> lock(mutex_);
        if (s.not_alive_count_change > 0) lost_.push_back(s.last_publication_handle);
      }
      Notify();
    }
    void on_subscription_matched(DataReader*, const eprosima::fastdds::dds::SubscriptionMatchedStatus& s) override {
      if (s.current_count_change < 0) {
        std::lock_guard<std::mutex> lock(mutex_);
        lost_.push_back(s.last_publication_handle);
      }
      Notify();
    }
    // Cheap when the main loop is busy: only a waiting loop is woken (a notify per sample of
    // hundreds of objects per step would cost milliseconds).
    void Notify() {
      dirty_.store(true);
      if (waiting_.load()) {
        std::lock_guard<std::mutex> lock(mutex_);
        cv_.notify_all();
      }
    }
    void WaitFor(double seconds) {
      std::unique_lock<std::mutex> lock(mutex_);
      waiting_.store(true);
      cv_.wait_for(lock, std::chrono::duration<double>(seconds), [&] { return dirty_.load(); });
      waiting_.store(false);
      dirty_.store(false);
    }
    std::vector<InstanceHandle_t> TakeLost() {
      std::lock_guard<std::mutex> lock(mutex_);
      std::vector<InstanceHandle_t> out;
      out.swap(lost_);
      return out;
    }

   private:
    std::mutex mutex_;
    std::condition_variable cv_;
    std::atomic<bool> dirty_{false}, waiting_{false};
    std::vector<InstanceHandle_t> lost_;
  };

  struct Peer {
    std::string participant;        // GUID prefix of the node's participant (from NodeTiming)
    Clock::time_point last_heard;   // last NodeTiming sample
    Clock::time_point first_heard;  // first NodeTiming since it (re)appeared: joined, restarted, revived
    bool suspect = false;           // DDS reported its liveliness lost
    uint64_t step = 0;
    double smoothed_iter_s = 0;
    uint32_t objects = 0;
    double cost_s = 0;              // measured cost of its objects per step
    bool alive = true;
    bool leaving = false;
    bool seen = false;
    bool live_states = false;       // a state of its has come through the live (best-effort) reader
    InstanceHandle_t writer;
    // After a freeze of this node: the step of the peer's latest NodeTiming written late enough
    // to tell whether it declared this node dead (-1: none yet; see MaybeEndSilence).
    int64_t step_after_wake = -1;
    bool heard_after_wake = true;   // a NodeTiming written after this node's last freeze came
  };

  // The ownership of one object as this node knows it.
  struct Claim {
    uint32_t owner = 0;
    uint32_t epoch = 0;
  };

  // The latest accepted ModalState of a remote object.
  struct RemoteState {
    bool valid = false;
    uint64_t step = 0;
    uint32_t epoch = 0;
    int64_t written_ns = 0;  // CLOCK_REALTIME when its owner wrote it (the sample's source time)
    ObjectState state;
  };

  // The latest state of an object this node does not have yet (added to the running world
  // while this node was not there), held until its ObjectSpec is known.
  struct Arrival {
    ModalState state;
    SampleInfo info;
    Clock::time_point first_seen;
  };

  // A hand-over to this node whose state is ahead of this node's step.
  struct Pending {
    uint64_t step;
    uint32_t epoch;
    ObjectState state;
  };

  SimNodeOptions opt;
  SceneConfig scene;
  std::unique_ptr<World> world;
  std::atomic<bool> stop{false};
  const uint32_t me;

  std::unique_ptr<dds::Participant> participant;
  Wake wake;
  DataWriter* spec_w = nullptr;
  DataWriter* state_w = nullptr;
  DataWriter* timing_w = nullptr;
  DataWriter* own_w = nullptr;
  DataReader* spec_r = nullptr;   // reliable, transient-local: objects added to a running world
  DataReader* state_r = nullptr;  // reliable, transient-local: joining; deleted once running
  DataReader* live_r = nullptr;   // best-effort: the running node's state stream
  DataReader* timing_r = nullptr;
  DataReader* own_r = nullptr;
  DataReader* cmd_r = nullptr;
  bool paused = false;
  std::vector<Command> pending_adds;  // add-object commands due, applied at the step boundary
  std::map<std::string, int64_t> commands_applied;
  std::set<std::pair<std::string, uint64_t>> seen_commands;  // (writer, command_id)
  std::vector<Command> scheduled;                              // commands for a later step

  std::map<uint32_t, Peer> peers;
  std::map<InstanceHandle_t, uint32_t> writer_to_node;
  std::vector<Claim> claims;           // per body index
  std::vector<RemoteState> remote;     // per body index
  std::map<int, Pending> pending;      // body index -> hand-over to apply later
  std::map<std::string, int64_t> rejected;
  // Load balancing (thesis 2.4; balancer/offload_rule.h) and migration over Ownership.
  balancer::BalancerConfig balance;
  struct OfferOut {
    uint32_t to = 0;
    uint64_t step = 0;  // hand-over after this step (or later, if this node is behind)
    Clock::time_point sent;
    bool accepted = false;
  };
  struct ExpectedIn {
    uint32_t from = 0;
    uint64_t step = 0;
    Clock::time_point since;
    Clock::time_point due_since;  // when this node reached the hand-over step (unset before)
  };
  // The longest a node waits at the hand-over step for an accepted hand-over: the sender
  // hands over at that step, and one that is gone is declared so within two leases.
  static constexpr double kHandOverWaitS = 2.0;
  std::map<int, OfferOut> offers_out;    // body index -> this node's offer
  std::map<int, ExpectedIn> expected_in;  // body index -> accepted; its hand-over is due
  int64_t cooldown_until = 0;            // no offers or accepts before this step
  bool running = false;                  // past start-up (joined the world's step)
  double accepted_cost_s = 0;            // accepted since the cool-down ended (receiver cap)
  std::vector<double> cost_ema;          // per body index: smoothed measured cost (s)
  bool restart_smoothing = false;        // the owned set changed: restart smoothed_iter_s
  std::deque<double> recent_iter_s;      // CPU times of the iterations smoothed_iter_s is made of
  static constexpr size_t kTimingWindow = 9;
  // This node's share of its core: the wall time over the CPU time of the last kShareWindow
  // iterations' compute (1 on a core of its own, 2 sharing it with one busy process).
  std::deque<std::pair<double, double>> recent_share;  // (wall, cpu) per iteration
  static constexpr size_t kShareWindow = 16;
  int64_t migrations_in = 0, migrations_out = 0, offers_sent = 0, offers_refused = 0, offers_declined = 0;
  static constexpr double kOfferTimeoutS = 2.0;
  // Objects added to the world while this node was not there: their specs (from their
  // owners, transient-local) and latest states, joined at a step boundary. Bounded, so that
  // a foreign participant cannot grow them without end.
  std::map<uint32_t, ObjectSpec> spec_of;
  std::map<uint32_t, Arrival> arriving;
  std::set<uint32_t> arrived_ids;      // objects that joined through their owner's state and spec
  std::map<int, Arrival> held_states;  // body index -> newest state of an owner not known yet
  static constexpr double kHoldS = 2.0;
  static constexpr size_t kMaxArriving = 4096;
  int64_t states_received = 0, stale_dropped = 0, sync_timeouts = 0, ownership_history_skipped = 0;
  static constexpr double kSyncTimeoutS = 3.0;  // far beyond a step; only a lost sample waits this long
  static constexpr double kLeaseS = 1.0;  // the NodeTiming liveliness lease of the profiles
  int64_t adopted = 0, handed_over = 0, taken_over = 0, skipped_steps = 0, released = 0;
  int64_t freezes_survived = 0;                  // times this process found it had not run for a lease
  int64_t rejoins = 0;                           // of them, times it joined anew (declared dead)
  int64_t orphans_adopted = 0;
  static constexpr double kAdoptEvidenceS = 3.0;  // a crash adoption needs a state this close to the end
  static constexpr double kEstablishedS = 1.0;    // a node this long in the world adopts (Survivors)
  Clock::time_point joined_at;                    // when this node last became part of the world
  static constexpr double kOrphanS = 2.5;         // > two leases: the crash adoption comes first
  static constexpr int64_t kOrphanSteps = 50;
  static constexpr uint32_t kOrphanEpochJump = 1024;
  // An adopter starts from the last state moved ballistically for at most this long: over a
  // longer gap a straight line (no gravity, no contacts) ends up inside other objects.
  static constexpr double kMaxExtrapolationS = 0.25;
  Clock::time_point orphan_watch_from;            // no orphan is judged before kOrphanS after this
  Clock::time_point last_state_heard;             // the last remote state accepted
  Clock::time_point last_ran;                    // the last time this process saw itself running
  Clock::time_point wake_grace_until;            // no peer is judged before this, after a freeze
  static constexpr double kWakeGraceS = 5.0;
  // After a freeze this node publishes nothing (it is silent) until its peers have declared
  // it dead and adopted its objects (DESIGN.md: epochs), then it joins the running world anew.
  bool silent = false;
  bool joining = false;                          // in JoinRunningWorld, or a joiner starting up
  Clock::time_point silence_deadline;            // give up waiting for the adoptions
  Clock::time_point woke_at;                     // the end of the last freeze
  int64_t decide_after_ns = 0;                   // CLOCK_REALTIME: peers' timings from then on decide
  int64_t woke_ns = 0;                           // CLOCK_REALTIME of woke_at
  static constexpr double kSilenceUnheardS = 10;  // longest silence while no peer is heard again
  int64_t silenced_states = 0;                   // owned states not published while silent

  uint64_t bytes_sent = 0;
  Clock::time_point last_metrics_flush;
  double smoothed_iter_s = 0;
  double last_iter_s = 0, last_wait_s = 0;
  int64_t completed_step = 0;  // the last step whose Correct() is done
  int fixed_publish_period = 1;
  std::ofstream metrics;
  Clock::time_point start_time;
  Clock::time_point last_timing_publish;

  explicit Impl(const SimNodeOptions& o) : opt(o), me(static_cast<uint32_t>(o.node_id)) {}
  // The participant (and its readers, whose listener is `wake`) goes first: DDS threads may
  // still call the listener while peers leave at the same moment.
  ~Impl() { participant.reset(); }

  // ---- configuration --------------------------------------------------------------------
  void Configure();

  // The participant and every reader and writer of this node. Called again, with a new
  // participant, when the node joins anew after a freeze (RejoinAfterFreeze).
  void OpenDds();


  bool Owns(int i) const { return claims[i].owner == me; }

  // The claim on body i as this node knows it, a hand-over to it that waits for its step
  // included (claim_order.h orders claims).
  Claim Current(int i) const;
  // Whether a hand-over to this node supersedes the claim c.
  bool HandOverHolds(const Pending& h, const Claim& c) const { return ClaimSupersedes(h.epoch, me, c.epoch, c.owner); }

  // Samples of this participant's own writers also reach its readers; skip them.
  bool FromMe(const SampleInfo& info) const;

  static std::string ParticipantOf(const SampleInfo& info);

  // Whether the sample was written by the participant that publishes node n's NodeTiming.
  bool FromNode(const SampleInfo& info, uint32_t n) const;

  // ---- publishing -----------------------------------------------------------------------
  void PublishSpec(int i);

  void PublishState(int i);

  void PublishOwnedStates(bool all);

  // The measured cost of the owned objects per step (s), as the balancer weighs them.
  double OwnedCost() const;

  bool IsStick(int i) const;

  int OwnedCount() const;

  void PublishTiming(bool leaving = false);

  void PublishOwnership(int i, uint32_t kind, uint32_t from, uint32_t to, uint32_t epoch);

  void Reject(const std::string& kind, const std::string& detail);

  // The state this node handed over is the latest the world has of the object until its new
  // owner publishes: if that owner dies at once, it is what the adopter starts from (and the
  // evidence that the object lived there).
  void RememberHandedOver(int i, uint32_t epoch);

  // ---- receiving ------------------------------------------------------------------------
  void Take(uint32_t object_owner_new, int i, uint32_t epoch);

  // Once the node runs it reads states best-effort only (see dsim.state_live in the profiles):
  // the joining reader goes once every live peer that owns objects has been heard through the
  // live reader (discovery matches the two readers at different times, through a discovery
  // server hundreds of milliseconds apart; until then the joining reader carries the states).
  void MaybeDropJoinReader();

  void ProcessStates();

  // States held for an owner not known yet: handled once it is, refused after kHoldS.
  void RetryHeldStates();

  void ProcessStates(DataReader* reader);

  void HandleState(const ModalState& m, const SampleInfo& info);

  void ProcessTimings();

  void ApplyHandOver(int i, const Pending& h);

  // This node owns body i from now on, with state s: it integrates it, stops treating it as
  // remote and announces its model and state under the new epoch.
  void TakeOwnership(int i, const ObjectState& s, uint32_t epoch);

  // ---- migration ------------------------------------------------------------------------
  void PublishNegotiation(int i, uint32_t kind, uint32_t from, uint32_t to, uint64_t step, double cost_s);

  std::vector<balancer::NodeLoad> Loads() const;

  bool InCooldown() const { return world->step() < cooldown_until; }


  // An offer to this node, or the answer to one of ours. Offers are checked like claims: from
  // the object's owner (its participant), for the epoch we know.
  void HandleNegotiation(const Ownership& o, const SampleInfo& info, int i);

  // Between steps: hand over the accepted objects whose hand-over step has come; forget
  // offers that went unanswered and expectations whose sender is gone.
  void ApplyMigrations();

  // An accepted hand-over due after step H holds this node at H until it has come (or the
  // sender is gone), so the object is never without an integrating node for a step.
  bool AwaitingHandOver() const;

  // Once per step from --balance-start on, outside the cool-down and with no migration under
  // way: the rule's offers.
  void MaybeOffer();

  void UpdateCosts();

  void ProcessOwnership();

  // Commands: validated, then applied at their step (0: at once) by every node; object
  // commands act where the object is owned.
  void ProcessCommands();

  std::string ValidateCommand(const Command& c) const;

  // Objects join between steps, never between a step's two halves.
  void ApplyPendingAdds();

  // Every node adds the object alike; its owner (named, or the lowest live node id) simulates
  // it from this step on and publishes its spec and states.
  bool AddObject(const Command& c);

  void ApplyCommand(const Command& c);

  // Whether this node is silent after a freeze. Called before anything is published (and on
  // every liveliness check), so that a node that has not run for more than a lease notices
  // it before it writes a single sample: its peers may have declared it dead meanwhile.
  bool Frozen();

  // This process did not run from froze_at to now (SIGSTOP, a stalled machine). Its peers
  // stopped hearing it: after two leases of silence each declares it dead and adopts its
  // objects under a new epoch. The node stays silent (publishes no state, timing or
  // ownership) until it knows whether that happened (MaybeEndSilence): if so it joins the
  // running world as a new joiner, else it goes on. So it never simulates an object adopted
  // while it slept, and never publishes a duplicate as current. Its peers rediscover it meanwhile, with liveliness lost and
  // regained on the way: no peer is judged until kWakeGraceS have passed.
  void OnWake(Clock::time_point froze_at, Clock::time_point now);

  // Ends the silence after a freeze. Its objects were adopted when a newer epoch of each has
  // come, or when a peer's late timing shows it ran ahead (it declared this node dead, and
  // the survivors adopt all of a dead node's objects): then this node gives up what it owned
  // and joins anew. When every peer's late timing shows it waited instead, nobody declared
  // it dead and it goes on with its objects. A node that hears no late timing (its peers all
  // gone, or not rediscovered) goes on after kSilenceUnheardS.
  void MaybeEndSilence();

  // Joins anew after a freeze its peers took for a death, with a new participant. The peers
  // removed the old one when its lease ran out, and an endpoint of a participant that comes
  // back under the same GUID is not always matched again: the side that did not expire the
  // other keeps what it had acknowledged, the other never gets it again, and states of some
  // peers stopped coming for good. A new participant is a new node to every peer, as a
  // restarted process is. Migrations under way before the freeze are void: the peers that
  // declared this node dead dropped them (an accepted hand-over would hold it back forever).
  void RejoinAfterFreeze();

  // A peer is dead when DDS reports its liveliness lost (1 s lease) and it has indeed not
  // been heard from for a lease, or when it has been silent for two leases (it publishes its
  // NodeTiming at least every 100 ms while alive). The cross-check keeps a misattributed or
  // spurious event from killing a live peer.
  void ProcessLiveliness();

  void ProcessSpecs();

  bool AddCommandDue(uint32_t id) const;

  // Between steps: objects of live peers that this node did not have join the world, as
  // remote objects at their owner's latest state. A state whose spec never comes is rejected.
  void ApplyArrivals();

  void ProcessIncoming();










  // Hand-overs carry the state after the sender's step h; the receiver integrates the object
  // from step h+1 on. Called between steps only. A receiver already past h extrapolates the
  // state to its step (counted as skipped steps); one still before h waits.
  void ApplyPendingHandOvers();

  std::vector<uint32_t> LiveNodes(bool include_me) const;

  // The survivors of `dead` that adopt its objects: the live nodes that were already part of
  // the world kEstablishedS before `dead` was last heard. Every survivor must compute the
  // same list, and the moment each declares the death differs by up to a lease (liveliness
  // lost, or two leases of silence); a node that joined in between would be counted by some
  // and not by others, and two of them would adopt one object under one epoch. What each
  // heard of the dead node last, and when it first heard a node that joined a running world,
  // differ by the network's delay only; the nodes a node found when it started count as there
  // from the beginning (so do the nodes of the initial partition for each other). Falls back
  // to every live node when none qualifies.
  std::vector<uint32_t> Survivors(uint32_t dead) const;

  // Crash adoption: the adopter of object o is survivors[o mod n], survivors in node-id
  // order. It depends only on the object and the survivor set, not on the order in which a
  // survivor learns of the others' adoptions, so every survivor computes the same.
  void AdoptFrom(uint32_t dead);

  // An object that nobody has published for kOrphanS while this node advanced well past its
  // last state (so the world is not stalled, and a live owner would be within the asynchrony
  // bound): its owner died in a way the survivors did not agree on (a hand-over to a node that
  // died at once, a node that joined in the middle of an adoption). The lowest live node
  // adopts it, under an epoch kOrphanEpochJump ahead of any it knows, so that the adoption
  // supersedes claims it may not have heard of; its states then make every node agree.
  void AdoptOrphans();

  // Ballistic extrapolation of a remote state over dt_s seconds (modes held).
  static void Extrapolate(ObjectState* s, double dt_s);

  void ApplyRemoteStates();

  // ---- pacing ----------------------------------------------------------------------------
  // The slowest live peer's step. A peer not heard for a lease holds no one back: its step is
  // stale (it is dead and about to be declared so, or this node, just woken from a freeze,
  // has not rediscovered it yet), and waiting on it would stall every node that waits on
  // this one.
  uint64_t SlowestPeerStep() const;

  bool GateOpen() const;

  // Sync: every remote moving object has its state of exactly this step (or its owner is
  // gone, leaving or unknown).
  bool HaveAllRemoteStates() const;

  void WaitStep(double* waited, double timeout_s = 0.002);

  void StartUp();

  void JoinRunningWorld();

  // ---- leaving ---------------------------------------------------------------------------
  void Leave();

  // ---- metrics ---------------------------------------------------------------------------
  void WriteMetrics(int64_t step, double iter_s, double wait_s);

  // The objects this node owns, with their states (for the summary; taken before leaving).
  nlohmann::json OwnedStates() const;

  void WriteSummary(int64_t steps_done, double total_iter_s, double total_wait_s, const nlohmann::json& final_states);

  // ---- the loop --------------------------------------------------------------------------
  int Run();

  // ---- MusicWorld (musicworld_glue.cc) ------------------------------------------------------
  // The fields and methods below are the MusicWorld glue; they stay together in this block.
  // MusicWorld (thesis 3.3-3.4): sticks bound to tracked sensors follow their predicted poses;
  // the strikes, cancellations and re-arms are musicworld::StrikePolicy's (the rules, their
  // tolerances and their reasons are in musicworld/strike_policy.h): a stick tip predicted
  // (lead ~1/15 s) to enter an instrument this node owns schedules a SoundEvent for the
  // predicted time, cancelled before its release on a PredictionEvent (CheckCancellations) or
  // at the last estimates of now (CheckArrivals).
  struct SensorPoses {
    PredictedPose render, sound;  // leads nearest 1/30 s and 1/15 s
    bool has_render = false, has_sound = false;
  };
  // The instruments as the strike policy sees them: this node's world.
  struct WorldInstruments : musicworld::InstrumentGeometry {
    explicit WorldInstruments(const Impl* n) : node(n) {}
    bool Inside(int body, const Eigen::Vector3d& x) const override;
    Eigen::Vector3d Outward(int body, const Eigen::Vector3d& x) const override;
    const Impl* node;
  };
  std::map<uint32_t, int> stick_of;          // sensor id -> stick body index
  std::map<int, uint32_t> instrument_of;     // body index -> INSTRUMENT_*
  std::map<uint32_t, SensorPoses> poses;
  WorldInstruments instruments_seen{this};
  // Its sound ids 1, 2, ... are the low bits of this node's SoundEvent ids.
  musicworld::StrikePolicy strike_policy{instruments_seen};
  std::map<uint64_t, SoundEvent> sounds_pending;  // by the policy's sound id, until their release
  int64_t sounds_scheduled = 0, sounds_cancelled = 0;
  DataReader* pose_r = nullptr;
  DataReader* alarm_r = nullptr;
  DataWriter* sound_w = nullptr;
  static constexpr double kRenderLeadS = 1.0 / 30, kSoundLeadS = 1.0 / 15;

  void ConfigureMusic();
  static bool FinitePose(const PredictedPose& p);
  void ProcessPoses();
  static musicworld::TipPose TipOf(const PredictedPose& p);
  // The tip predicted at p (position at p.target_t_ns) against the instruments this node owns.
  void DetectStrikes(uint32_t sensor, const PredictedPose& p);
  // An alarm of the predictor for `sensor`: the policy's cancellations (StrikePolicy::OnAlarm).
  void CheckCancellations(uint32_t sensor, bool braking);
  // The unit outward normal from an inside-outside gradient (up where it vanishes).
  static Eigen::Vector3d Outward(const Eigen::Vector3d& grad);
  // Publishes the cancellations of pending sounds that the policy decided.
  void CancelSounds(const musicworld::Decisions& d);
  // The bank's estimate of where the sensor is now and how fast it moves (p, at lead 0): the
  // policy's check at the last two estimates before a sound's release
  // (StrikePolicy::OnEstimateNow).
  void CheckArrivals(uint32_t sensor, const PredictedPose& p);
  // Sticks this node owns follow their sensors' poses predicted for rendering (kinematic:
  // fixed bodies whose state is set, not integrated).
  void MoveSticks();
};

}  // namespace dsim
