#pragma once
// The sim_node process as a class (configure in the constructor, Run(), Stop()), so that
// tests can also run several nodes in one binary.
//
// Each node simulates the objects it owns and sees every other object as a moving obstacle
// from its latest ModalState, extrapolated to the node's step (thesis chapter 2). Per step:
//   1. bounded asynchrony gate (section 2.3): start step s+1 only while
//      s+1 - (slowest live peer's published step) <= B; sync mode is B = 1 plus states of
//      exactly step s+1 from every peer (lock-step);
//   2. World::Predict() (own objects to s+1) and publish their ModalState;
//   3. (sync) wait for every remote object's state at s+1; set remote states, extrapolated;
//   4. World::Correct() (contacts with everything, forces on own objects only); publish
//      NodeTiming and write the metrics record.
// Ownership: the initial partition is computed alike by every node; a node that leaves
// (SIGTERM, --steps reached) hands its objects to the live peers over Ownership with their
// full-precision state; a node whose NodeTiming liveliness lapses (1 s lease) or whose
// participant disappears is dead and its objects are adopted from their last ModalState by
// the rule every survivor computes alike (object o goes to survivors[o mod n], survivors in
// node-id order). Epochs order claims: a state or claim with a lower epoch than
// the known one is stale and rejected; a node that sees a higher epoch for an object it owns
// lets it go.
// Migration (--balance on): the sender offers objects (OFFER, with the hand-over step
// H = its step + B + 2 and their measured cost); the receiver accepts within its cap or
// refuses; an accepting receiver does not start step H + 1 before the hand-over has come; the
// sender hands over (HANDOVER, full-precision state) after completing step max(H, its step),
// and the receiver integrates the object from the next step: never two owners for a step,
// no step skipped. If either side dies meanwhile, crash adoption takes the object.
// MusicWorld (a scene with `sensors` and `instrument`s): the owner of a stick bound to a sensor
// moves it to the sensor's pose predicted 1/30 s ahead each step; the owner of an instrument
// publishes a SoundEvent when a stick tip predicted 1/15 s ahead enters it, and its
// cancellation when a PredictionEvent comes before the release and the prediction no longer
// reaches the instrument at the sound's time.
#include <atomic>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "balancer/offload_rule.h"
#include "dds/discovery_options.h"

namespace dsim {

struct SimNodeOptions {
  int node_id = 0;  // 1..255
  std::string scene_path;
  int nodes = 1;             // nodes of the initial partition
  std::string own;           // "" (even spread over 1..nodes), "all", "none", "1,4,7"
  bool sync = false;         // lock-step baseline
  int async_bound = 2;       // B
  int64_t steps = -1;        // stop after this many own steps (-1: until stopped)
  double dt = 0;             // 0: the scene's
  double rate_hz = 0;        // pace to this many steps per second (0: as fast as possible)
  std::string metrics_path;  // JSON lines, one per iteration and a summary
  int domain = 0;
  std::string qos_file;             // "" : the shipped profiles
  dds::DiscoveryOptions discovery;  // unicast peers, a discovery server, a Security identity
  double startup_timeout_s = 30;    // how long to wait for the expected peers
  // Agoric load balancing (balancer/offload_rule.h): from step balance_start on, every node
  // applies the rule to the NodeTimings it sees and migrates objects over Ownership.
  // The rule and its tolerances are the balancer's own (validated by BalancerConfig::Validate).
  bool balance = false;
  int64_t balance_start = 0;
  balancer::BalancerConfig balancer;
  // A node that sees no quorum of the world yields (ownership/quorum_guard.h); false: it never
  // does (a split brain while the network is cut, but a world of two nodes survives the crash
  // of the lower one).
  bool quorum = true;
};

class SimNode {
 public:
  // Loads and validates the scene and creates the DDS entities. Throws std::invalid_argument
  // (bad options), SceneError (bad scene) or dds::DdsError.
  explicit SimNode(const SimNodeOptions& options);
  ~SimNode();
  SimNode(const SimNode&) = delete;
  SimNode& operator=(const SimNode&) = delete;

  // Runs until --steps or Stop(), then leaves the world. Returns the process exit code.
  int Run();
  // Asks Run() to stop after the current step (thread- and signal-safe).
  void Stop();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// Parses --own: "", "all", "none" or a comma-separated list of ids. Throws
// std::invalid_argument naming the bad entry.
struct OwnSpec {
  enum Kind { kSpread, kAll, kNone, kList } kind = kSpread;
  std::vector<int> ids;
};
OwnSpec ParseOwn(const std::string& text);

}  // namespace dsim
