#pragma once
// The agoric offload rule (thesis sections 2.0.3, 2.4, 2.5.2): no central scheduler; every
// node applies one local rule to the iteration times of all live nodes, which it observes on
// the NodeTiming topic, and decides alone what to give away. Pure: no DDS, no clocks.
//
// Thesis rule (eqs. 2.31, 2.32): a node i with T_i > T_avg offloads the fraction
//   W_i = (T_i - T_avg) / (T_i * max(N - 2, 1))
// of its work, only to the node with the lowest T. The divisor N - 2 keeps the many
// above-average nodes of a round from all piling onto the one below-average node ("do
// something simple now, and again later if need be").
//
// Spread rule (ours, `--balance-rule spread`): every node computes the same transport plan
// from the same timings. It balances to the level L: where every node's speed factor f is
// known, the time every node would have with the work spread in proportion to its speed,
// sum(T_i / f_i) / sum(1 / f_i) (the average where the speeds are equal), else the average.
// The excesses T_i - L of the nodes past the offer trigger are matched, largest first, to the
// rooms of the nodes below L (the deficit L - T_j), largest first, as work (time / f: a millisecond
// shed by a fast node takes longer on a slow one), so each sender may serve several receivers and
// each receiver several senders in one round, and no receiver is planned more than its room. Whole
// objects go, largest first, to the planned receiver with the most room left (in the receiver's
// time, CostOn), rounded to the nearest object (or up, while the receiver ends within half the dead
// band above the level), and only when the move leaves the two nearer each other than they were
// (the receiver may end a little above what the sender keeps). A sender
// sheds `spread_gain` of its planned amounts (all of them by default). A receiver's acceptance cap
// (AcceptCap) bounds what it takes per round whatever the senders planned. Where the N - 2 divisor
// makes the thesis rule take ~4N rounds, the plan balances in a few rounds at any N
// (bench/balance_sim).
//
// Spread rule: every move must lower the larger of the sender's and the receiver's times by
// move_margin dead bands even at cost_error times the estimate, so the nodes' sorted times decrease
// with every move and no assignment can recur. A sender whose plan moves nothing makes the one
// single-object move that lowers that pair's larger time the most (offload_rule.cc).
//
// The thesis rule then chooses the objects whose measured costs best match the amount
// (ChooseObjects). Both rules give first the objects that lie next to the receiver's and least
// among the sender's own (ObjectCost's locality gain, updated as objects go within a round): a
// pair of objects on two nodes is tested on both, and a choice by cost alone scattered a
// strip's objects over the nodes (bench_400 on 4 machines of 0.25 core, 600 steps: the pairs
// with a remote body took 1.49 ms of CPU per world step by cost alone, 1.14 with locality;
// docs/balancing.md). Parameters that keep it from oscillating are in BalancerConfig, each with
// its reason.
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace dsim::balancer {

enum class Rule { kThesis, kSpread };
Rule ParseRule(const std::string& name);  // "thesis" or "spread"; throws std::invalid_argument
const char* RuleName(Rule r);

struct BalancerConfig {
  Rule rule = Rule::kThesis;
  // The tolerance: the rule aims for every node within (1 + dead_band) T_avg, offers work only
  // from a node near or past it (offer_at) and receives only while T_j < T_avg (the spread
  // rule: below its level, see above). Smoothed timings on a shared machine still jitter by
  // several percent; without a dead band that noise alone would move objects back and forth. (It
  // stays below the 25 % balance target, so a balanced world is left alone.)
  double dead_band = 0.10;
  // A node offers from (1 + offer_at x dead_band) T_avg, somewhat inside the band: the band is
  // the tolerance the rule keeps, and a trigger on the band itself would leave a node that sits
  // just past it waiting until its timing noise happens to lift it (bench/balance_sim: nodes at
  // 1.100-1.11 x the average for 8-16 rounds). 0.8: two standard deviations of a smoothed
  // timing (1 % of T) below the band, so a node past the band offers in nearly every round and
  // one at the average almost never does.
  double offer_at = 0.8;
  // A careful move (see ReceiverMayTake) leaves the receiver, at the pessimistic cost, below
  // (1 + settle_at x dead_band) T_avg: a standard deviation of its timing below the offer
  // trigger, so that it does not become a sender.
  double settle_at = 0.7;
  // Every move of the spread rule lowers the larger of the two nodes' times by at least
  // move_margin x dead_band x T_avg at the pessimistic cost: the allowance for the noise of the
  // two smoothed timings the move is decided on (about 3 % of T for two of 1 % each).
  double move_margin = 0.3;
  // Steps a node waits after it sent or received objects before it offers or accepts again:
  // the smoothed iteration times must first show the move (sim_node restarts its average at a
  // migration; ten iterations make a mean that the scheduling noise of a shared machine does
  // not dominate), or the same excess is shed twice.
  int64_t cooldown_steps = 10;
  // Spread rule: fraction of the planned amount a sender sheds per round. All of it: the plan
  // fills each receiver to the level and no further, so shedding it whole overshoots only by
  // the estimate's error, and from all objects on one node one round balances
  // (bench/balance_sim, all on one node: one round of moves at every N to 64, at worst two). A gain
  // of 0.8 took two or three rounds (the live experiment's node 1 kept 15-17 of its 30 objects
  // where 12 was the balance). It once had rooms half a dead band past the level to make up
  // for: the whole plan then overfilled receivers and left a node just past the band that no
  // single move could bring back (89 of 18,600 all-on-one runs over 20 rounds).
  double spread_gain = 1.0;
  // Receiver cap: a node accepts per round at most (T_avg - T_j) * (1 + accept_slack) of
  // offered cost (and at least one object when it is below the average), so that several
  // senders picking the same receiver cannot overload it.
  double accept_slack = 0.25;
  // Spread rule: how many times its estimate (CostOn) an object may cost on its receiver. The
  // estimate scales by the two nodes' mean object costs, which mix their speeds with the
  // sizes of the objects they hold, and was seen off by up to 1.7x in the simulated
  // cluster. Every move must leave the receiver move_margin dead bands below the sender's
  // present time even at this many times the estimate, so that the larger of the two times goes
  // down whatever the error (no oscillation); a sender within 1.5 dead bands of the average
  // moves an object only if the receiver also stays below settle_at dead bands even then.
  double cost_error = 2.0;
  // The same where both nodes' speed factors are known: then the estimate scales by measured
  // speeds (exact on like processors) and errs only by their measurement noise, a few percent
  // (two smoothed speed factors of 1 % each: 1.1 is over 5 standard deviations of their ratio);
  // 2x, even 1.25, there kept a node just past the dead band from shedding any of its objects,
  // on every receiver near the average.
  double cost_error_speed_known = 1.1;
  // At most this many objects in one offer (a hand-over costs a reliable message each).
  int max_objects_per_offer = 64;

  // Throws std::invalid_argument naming the parameter.
  void Validate() const;
};

// A live node's load as every node sees it (from its NodeTiming).
struct NodeLoad {
  uint32_t node = 0;
  double iter_s = 0;        // smoothed iteration time T (s)
  int objects = 0;          // objects it owns
  bool can_receive = true;  // false while it is leaving
  // Its measured cost per owned object (s): with like objects, the ratio of two nodes' values
  // estimates their relative speed, so that an object that costs c on node i is expected to
  // cost c * mean_j / mean_i on node j. 0: unknown (taken as equal speed).
  double mean_object_cost_s = 0;
  // Its speed factor (LoadEstimator::speed_factor): seconds of iteration per second of CPU work,
  // 1 on a core of its own, 1 / q on a CPU quota q of a core, 2 sharing a core with a busy
  // process. 0: unknown.
  double speed_factor = 0;
};

// The expected cost on node `to` of an object that costs cost_s on node `from`: scaled by the
// two nodes' speed factors where both are known (exact on like processors: the object's CPU
// work is the same on both), else by their mean object costs, which mix the nodes' speeds with
// the sizes of the objects each holds (a node that shed its largest objects first keeps its
// smallest and looks up to 2x faster than it is).
double CostOn(const NodeLoad& from, const NodeLoad& to, double cost_s);

// One owned object, its measured cost per step (s) and where it lies: its neighbours (the
// objects its broadphase pairs of the last step join it to) that this node owns, by their ids in
// the same list, and how many of them each other node owns. Moving it to node r takes the pairs
// with r's neighbours off the two nodes that both test them and puts those with the neighbours
// left behind on both: its locality gain for r ranks first the objects next to r's, then by
// the first count less the second (offload_rule.cc). No neighbours given: every gain is 0, and
// the objects are chosen by cost alone.
struct ObjectCost {
  int id = 0;
  double cost_s = 0;
  std::vector<int> near_mine;
  std::vector<std::pair<uint32_t, int>> near_nodes;  // (node, neighbours it owns)
};

// An offer to make this round: these objects to node `to`.
struct Transfer {
  uint32_t to = 0;
  std::vector<int> objects;
  double cost_s = 0;    // their measured cost
  double target_s = 0;  // the amount the rule asked for
};

// Whether node `me`, owning `objects` objects, may make an offer this round under the rule: it
// is live, not alone, owns two or more and is past the offer trigger. Where it is false, Decide
// returns nothing, so a caller need not gather the objects' locality.
bool MayOffer(uint32_t me, const std::vector<NodeLoad>& nodes, size_t objects,
              const BalancerConfig& config);

// The offers node `me` makes this round under the rule (empty when it is within the dead band,
// alone, or owns nothing: MayOffer). `nodes` holds every live node including `me`.
std::vector<Transfer> Decide(uint32_t me, const std::vector<NodeLoad>& nodes,
                             const std::vector<ObjectCost>& mine, const BalancerConfig& config);

// The thesis's W_i (fraction of node i's work to shed), 0 when i is not above the average.
double ThesisFraction(double T_i, double T_avg, int n_nodes);

// The objects for node `to` whose summed cost best matches target_s: by locality gain for `to`
// (ObjectCost), then largest first, every object that still fits under the target, then the
// one object that brings the sum nearest the target; never all of `mine` (a node keeps at
// least one object), at most max_objects.
std::vector<int> ChooseObjects(const std::vector<ObjectCost>& mine, double target_s,
                               int max_objects, double* chosen_cost_s = nullptr, uint32_t to = 0);

// How much cost (s of node `me`'s own time, see CostOn) node `me` accepts this round: its
// deficit below the rule's level (T_avg for the thesis rule) times (1 + accept_slack), or the
// deficit and half the dead band of the level where that is more; 0 when it is not below the
// level.
double AcceptCap(uint32_t me, const std::vector<NodeLoad>& nodes, const BalancerConfig& config);

}  // namespace dsim::balancer
