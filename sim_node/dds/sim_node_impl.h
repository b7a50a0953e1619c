#pragma once
// SimNode::Impl: the node composed of its components, and the glue between them and DDS. The
// components hold the state and make the decisions, each with its unit test:
//   OwnershipAgent (sim_node/ownership_agent.h)  claims, membership, migrations, the gate, freezes
//   RemoteStates (sim_node/remote_states.h)      what the node takes of the states it receives
//   CommandBook (sim_node/command_book.h)        operator commands
//   MusicWorldAgent (sim_node/music_agent.h)     sticks and sounds
//   balancer::LoadMeter (balancer/load_meter.h)  the node's T and the objects' costs
//   NodeEndpoints (sim_node/dds/endpoints.h)     the participant, readers and writers
// The Impl takes the samples from the readers, hands them to the components, and turns their
// verdicts into integrated objects and published samples:
//   sim_node.cc        configuration and the step loop
//   endpoints.cc       the participant, its readers and writers, who wrote a sample
//   publish.cc         what the node publishes (through its dds::Writers, checked and counted)
//   receive.cc         states, specs, timings and liveliness taken from the readers
//   ownership_glue.cc  claims, hand-overs, migration, crash and orphan adoption, freezes
//   commands.cc        operator commands
//   lifecycle.cc       start-up, joining a running world, leaving
//   metrics.cc         the metrics records and summary
//   musicworld_glue.cc the poses and alarms for the MusicWorld agent
// Private to sim_node/dds: it includes Fast DDS and the generated IDL types.
#include <CommandPubSubTypes.h>
#include <ModalStateBatchPubSubTypes.h>
#include <ModalStatePubSubTypes.h>
#include <NodeTimingPubSubTypes.h>
#include <ObjectSpecPubSubTypes.h>
#include <OwnershipPubSubTypes.h>
#include <PredictedPosePubSubTypes.h>
#include <PredictionEventPubSubTypes.h>
#include <SoundEventPubSubTypes.h>

#include <Eigen/Dense>
#include <atomic>
#include <chrono>
#include <cstdint>
#include <deque>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fstream>
#include <map>
#include <memory>
#include <nlohmann/json.hpp>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "balancer/load_meter.h"
#include "balancer/offload_rule.h"
#include "dds/reject_counter.h"
#include "ownership/adoption_rule.h"
#include "ownership/claim_table.h"
#include "ownership/freeze_guard.h"
#include "ownership/membership.h"
#include "ownership/migration.h"
#include "ownership/startup_claims.h"
#include "ownership/step_gate.h"
#include "physics/scene.h"
#include "physics/world.h"
#include "sim_node/command_book.h"
#include "sim_node/dds/endpoints.h"
#include "sim_node/dds/sim_node.h"
#include "sim_node/music_agent.h"
#include "sim_node/ownership_agent.h"
#include "sim_node/remote_states.h"

namespace dsim {

struct SimNode::Impl {
  using Clock = std::chrono::steady_clock;
  using DataReader = eprosima::fastdds::dds::DataReader;
  using DataWriter = eprosima::fastdds::dds::DataWriter;
  using InstanceHandle_t = eprosima::fastdds::dds::InstanceHandle_t;
  using SampleInfo = eprosima::fastdds::dds::SampleInfo;
  using SampleInfoSeq = eprosima::fastdds::dds::SampleInfoSeq;
  using ReturnCode_t = eprosima::fastrtps::types::ReturnCode_t;
  using Claim = ownership::Claim;

  static double Since(Clock::time_point t) {
    return std::chrono::duration<double>(Clock::now() - t).count();
  }

  // ---- configuration (sim_node.cc) --------------------------------------------------------
  SimNodeOptions opt;
  SceneConfig scene;
  std::unique_ptr<World> world;
  std::atomic<bool> stop{false};
  const uint32_t me;
  int fixed_publish_period = 1;

  // ---- endpoints (endpoints.h) -------------------------------------------------------------
  NodeEndpoints io{me};

  // ---- the ownership protocol (sim_node/ownership_agent.h; ownership_glue.cc, lifecycle.cc)
  OwnershipAgent agent{me};
  // Readers of the per-object ModalState at the last step (a reader more: every state is
  // published at once) and the states being published (reused: the step allocates nothing).
  int32_t state_readers = 0;
  std::vector<ModalState> step_states;
  ModalStateBatch batch;

  // ---- what the node hears (receive.cc) -----------------------------------------------------
  // The remote objects' latest states, arrivals and held states, and the admission of every
  // state received (sim_node/remote_states.h).
  RemoteStates remote{me, nullptr, &agent.claims, &agent.members};  // of `world` once configured
  dds::RejectCounter rejected;  // "sim_node <id>: rejected <kind> (...)", then counted

  // ---- commands (commands.cc) ---------------------------------------------------------------
  CommandBook commands;  // sim_node/command_book.h

  // ---- load measurement (balancer/load_meter.h) and metrics (metrics.cc) -------------------
  balancer::LoadMeter meter;  // the balancer's T = work_s x speed_factor, the objects' costs
  double last_iter_s = 0, last_wait_s = 0;
  // The cost of distribution: the stepping thread's CPU time by part, cumulative (s; the
  // metrics' cpu_*_s): taking and checking the readers' samples (receive), moving the remote
  // states on to the step and into the world (apply_remote), the owned bodies' drift
  // (predict), the loads (correct: broadphase, pairs, floor, constraints, second kick) and
  // the writes (publish); and the world's wall time in the pairs with a remote body against
  // all its pairs' (the pairs' CPU time is correct's, split in this proportion by the tools).
  struct CpuParts {
    double receive = 0, apply_remote = 0, predict = 0, correct = 0, publish = 0;
    double correct_wall = 0, broadphase_wall = 0, pairs_wall = 0, remote_pairs_wall = 0;
    int64_t remote_pairs = 0, remote_vertex_updates = 0;
  };
  CpuParts cpu_parts;
  int64_t completed_step = 0;  // the last step whose Correct() is done
  // The host's clock when it was done (s since the epoch; the metrics' time_unix_s), read
  // before anything at the step's end is published: a peer that goes on once it hears of this
  // step completes its own later steps after this time.
  double completed_unix_s = 0;
  std::ofstream metrics;
  Clock::time_point last_metrics_flush;
  Clock::time_point start_time;
  Clock::time_point last_timing_publish;
  // NodeTiming's cadence (publish.cc, MaybePublishTiming): a running node's batches tell its
  // peers its progress (a batch of step s: step s - 1 completed), so its NodeTiming goes out
  // at the end of a step only where they do not: no batch at that step, something else in it
  // changed, lock-step, before a wait its batch did not announce, or kTimingPeriodS since the
  // last one.
  static constexpr double kTimingPeriodS = 0.05;
  int64_t batch_step = -1;  // the step of the latest ModalStateBatch written
  NodeTiming last_timing;   // the latest NodeTiming written (its step: completed then)
  bool timing_written = false;

  explicit Impl(const SimNodeOptions& o)
      : opt(o),
        me(static_cast<uint32_t>(o.node_id)),
        rejected("sim_node " + std::to_string(o.node_id)),
        meter("sim_node " + std::to_string(o.node_id)) {}

  // sim_node.cc
  void Configure();
  int Run();

  // endpoints.cc
  void OpenDds();
  // Whether the sample was written by the participant that publishes node n's NodeTiming.
  bool FromNode(const SampleInfo& info, uint32_t n) const {
    return agent.members.IsParticipantOf(n, NodeEndpoints::ParticipantOf(info));
  }
  void MaybeDropJoinReader();
  void WaitStep(double* waited, double timeout_s = 0.002);
  // Whether a peer may be waiting at its gate for the step this node completed (WaitStep), as
  // far as the peers were told by its NodeTiming and, with trust_batch, its latest batch.
  bool PeerMayWaitForMe(bool trust_batch = true) const;
  // Publishes NodeTiming before a wait, its CPU time counted as publishing.
  void TellStep();
  // Bounded asynchrony's gate, with the step's batch out: waits until it opens.
  void WaitAtGate(double* waited);
  static constexpr double kRetellS = 0.01;  // two quota periods of machines.sh's machines

  // publish.cc
  void PublishSpec(int i);
  // Publishes body i's state now (on ModalStateBatch, and on ModalState when it has readers).
  void PublishState(int i);
  void PublishOwnedStates(bool all);
  // Publishes step_states: one ModalState per state when that topic has `readers` (> 0), and
  // ModalStateBatch chunks of at most MODAL_STATE_BATCH_MAX states.
  void PublishStepStates(int32_t readers);
  void PublishTiming(bool leaving = false);
  // At the end of a step: PublishTiming where the step's batch did not carry the news.
  void MaybePublishTiming();
  void PublishOwnership(int i, uint32_t kind, uint32_t from, uint32_t to, uint32_t epoch);
  void PublishNegotiation(int i, uint32_t kind, uint32_t from, uint32_t to, uint64_t step,
                          double cost_s);
  // Stops publishing body i's state (it left this node) under `epoch`.
  void UnregisterState(int i, uint32_t epoch);
  bool Owns(int i) const { return agent.Owns(i); }
  int OwnedCount() const { return agent.OwnedCount(); }
  // The measured cost of the owned objects per step (s), as the balancer weighs them.
  double OwnedCost() const;
  // The work NodeTiming.cost_s carries: 0 where it tells nothing of the node's speed.
  double PublishedWork() const;
  std::vector<balancer::NodeLoad> Loads() const;
  void Reject(const std::string& kind, const std::string& detail);

  // receive.cc
  void ProcessIncoming();
  void ProcessStates();
  void ProcessStates(DataReader* reader);  // per-object ModalState (the joining reader)
  void ProcessBatches();
  // States held for an owner not known yet: handled once it is, refused after kHoldS.
  void RetryHeldStates();
  // `from_owner`, where the caller knows it: whether info's writer is m's owner's participant
  // (FromNode), the same for every state of a batch.
  void HandleState(const ModalState& m, const StateSource& source,
                   const bool* from_owner = nullptr);
  // Where a sample came from, as RemoteStates and the membership know writers.
  static StateSource Source(const SampleInfo& info);
  void ProcessTimings();
  void ProcessSpecs();
  void ProcessLiveliness();
  // Between steps: objects of live peers that this node did not have join the world, as
  // remote objects at their owner's latest state. A state whose spec never comes is rejected.
  void ApplyArrivals();
  void ApplyRemoteStates();

  // ownership_glue.cc
  // Ownership of body i moved to `owner` under `epoch` (a state or an Ownership message).
  void Take(uint32_t owner, int i, uint32_t epoch);
  // This node owns body i from now on, with state s: it integrates it, stops treating it as
  // remote and announces its model and state under the new epoch.
  void TakeOwnership(int i, const ObjectState& s, uint32_t epoch);
  void RememberHandedOver(int i, uint32_t epoch);
  void ProcessOwnership();
  // An offer to this node, or the answer to one of ours.
  void HandleNegotiation(const Ownership& o, const SampleInfo& info, int i);
  void ApplyMigrations();
  bool AwaitingHandOver() const { return agent.AwaitingHandOver(world->step()); }
  void MaybeOffer();
  void ApplyPendingHandOvers();
  void ApplyHandOver(int i, const ownership::HandOverHold& h, const ObjectState& state);
  bool CheckQuorum(Clock::time_point now);
  void AdoptFrom(uint32_t dead);
  void AdoptOrphans();
  bool GateOpen() const;
  bool HaveAllRemoteStates() const;
  bool Frozen();
  // Frozen, or yielded for want of a quorum: nothing of its objects goes out.
  bool Quiet() { return Frozen() || agent.quorum.yielded(); }
  void OnWake(Clock::time_point froze_at, Clock::time_point now);
  void MaybeEndSilence();
  void RejoinAnew();
  void NewParticipant();

  // commands.cc
  void ProcessCommands();
  void ApplyPendingAdds();
  bool AddObject(const Command& c);
  void ApplyCommand(const Command& c);

  // lifecycle.cc
  void StartUp();
  // A node with initial claims: announces them, waits for the world's (StartupClaims), then
  // runs with the owners they give, yields to a running world, or stops on a lost claim.
  void StartWithClaims();
  // An initial claim (Ownership CLAIM) of a peer, while this node starts.
  void HandleClaim(const Ownership& o, const SampleInfo& info, int i);
  // Installs the owners of a StartupDecision of kRun and announces the adopted objects.
  void InstallStartupOwners(const ownership::StartupDecision& d);
  void JoinRunningWorld();
  void Leave();

  // metrics.cc
  void WriteMetrics(int64_t step, double iter_s, double wait_s);
  // The objects this node owns, with their states (for the summary; taken before leaving).
  nlohmann::json OwnedStates() const;
  void WriteSummary(int64_t steps_done, double total_iter_s, double total_wait_s,
                    const nlohmann::json& final_states);

  // ---- MusicWorld (sim_node/music_agent.h; its samples taken in musicworld_glue.cc) -------
  std::unique_ptr<MusicWorldAgent> music;
  // The poses and alarms taken from the readers, handed to `music`.
  void ProcessPoses();
};

}  // namespace dsim
