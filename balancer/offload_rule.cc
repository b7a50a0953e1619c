#include "balancer/offload_rule.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>
#include <stdexcept>
#include <unordered_map>

namespace dsim::balancer {
namespace {

// The objects' locality (ObjectCost::near_*) as they go within one round: giving object k to
// node r puts it among r's objects for its neighbours that stay.
class Neighbourhood {
 public:
  explicit Neighbourhood(const std::vector<ObjectCost>& mine)
      : near_(mine.size()), on_(mine.size()), here_(mine.size(), 0), gone_(mine.size(), 0) {
    std::unordered_map<int, size_t> index;
    for (size_t k = 0; k < mine.size(); ++k) index.emplace(mine[k].id, k);
    for (size_t k = 0; k < mine.size(); ++k) {
      for (int id : mine[k].near_mine) {
        const auto it = index.find(id);
        if (it == index.end() || it->second == k) continue;
        near_[k].push_back(it->second);
      }
      here_[k] = static_cast<int>(near_[k].size());
      for (const auto& [node, count] : mine[k].near_nodes) on_[k][node] += count;
    }
  }
  // How good a move of object k to `to` is for locality, larger is better: first whether it
  // touches what `to` already has, then the pairs it takes off two nodes less those it puts on
  // two. Touching comes first: the pair count alone prefers a lone object anywhere (one pair
  // put on two nodes) to one on the edge next to the receiver (two neighbours there, four
  // here), and would scatter islands over the receiver; growing the receiver's side from its
  // edge keeps one boundary. A receiver that touches none of the objects here gets the
  // objects with the fewest neighbours here first, an end, and then grows from it.
  int Gain(size_t k, uint32_t to) const {
    const auto it = on_[k].find(to);
    const int there = it == on_[k].end() ? 0 : it->second;
    return (there > 0 ? kTouches : 0) + there - here_[k];
  }
  void Move(size_t k, uint32_t to) {
    gone_[k] = 1;
    for (size_t m : near_[k]) {
      if (gone_[m]) continue;
      --here_[m];
      ++on_[m][to];
    }
  }

 private:
  std::vector<std::vector<size_t>> near_;    // the neighbours among the objects here
  std::vector<std::map<uint32_t, int>> on_;  // neighbours on each other node
  std::vector<int> here_;                    // neighbours still here
  std::vector<char> gone_;
  static constexpr int kTouches = 1 << 20;  // more than any count of neighbours
};

// Largest first; the order a round considers objects in at equal locality gain.
void SortByCost(std::vector<ObjectCost>* objects) {
  std::sort(objects->begin(), objects->end(), [](const ObjectCost& a, const ObjectCost& b) {
    return a.cost_s != b.cost_s ? a.cost_s > b.cost_s : a.id < b.id;
  });
}

double Average(const std::vector<NodeLoad>& nodes) {
  double sum = 0;
  for (const auto& n : nodes) sum += n.iter_s;
  return nodes.empty() ? 0 : sum / static_cast<double>(nodes.size());
}

// Whether every node's speed factor is known (> 0).
bool SpeedsKnown(const std::vector<NodeLoad>& nodes) {
  return !nodes.empty() && std::all_of(nodes.begin(), nodes.end(), [](const NodeLoad& n) {
    return n.speed_factor > 0 && std::isfinite(n.speed_factor);
  });
}

// The time the rule balances the nodes to. The thesis rule: the average T (eq. 2.31). The
// spread rule, where every node's speed factor is known: the time every node would have with
// the work spread in proportion to its speed, sum(T_i / f_i) / sum(1 / f_i) (work T_i / f_i,
// speed 1 / f_i), which is the average where the speeds are equal. Work that leaves a fast node
// for slower ones takes longer there: the plain average of the present T's lies below the
// balanced time by as much as the speeds differ (30 objects on a 0.6-core node, two empty
// 0.45-core nodes: 3.8 ms against 4.5 ms), and a plan to the average asks too little of the
// fast node.
double Level(const std::vector<NodeLoad>& nodes, Rule rule) {
  if (rule != Rule::kSpread || !SpeedsKnown(nodes)) return Average(nodes);
  double work = 0, speed = 0;
  for (const auto& n : nodes) {
    work += n.iter_s / n.speed_factor;
    speed += 1 / n.speed_factor;
  }
  return work / speed;
}

const NodeLoad* Find(const std::vector<NodeLoad>& nodes, uint32_t id) {
  for (const auto& n : nodes) {
    if (n.node == id) return &n;
  }
  return nullptr;
}

// Costs with unmeasured (zero) entries replaced by the mean of the measured ones.
std::vector<ObjectCost> Filled(const std::vector<ObjectCost>& mine) {
  double sum = 0;
  int measured = 0;
  for (const auto& o : mine) {
    if (o.cost_s > 0 && std::isfinite(o.cost_s)) {
      sum += o.cost_s;
      ++measured;
    }
  }
  const double mean = measured ? sum / measured : 1.0;
  std::vector<ObjectCost> out = mine;
  for (auto& o : out) {
    if (!(o.cost_s > 0) || !std::isfinite(o.cost_s)) o.cost_s = mean;
  }
  return out;
}

// How many times CostOn's estimate an object may cost on `to` (BalancerConfig::cost_error).
double CostError(const NodeLoad& from, const NodeLoad& to, const BalancerConfig& config) {
  return from.speed_factor > 0 && to.speed_factor > 0 ? config.cost_error_speed_known
                                                      : config.cost_error;
}

// Whether a receiver may take an object of the spread rule's sender (Decide), from the sender's
// present time T_S and the receiver's time after the move with the other senders' planned
// shares: `after` at the cost estimate (CostOn), `after_pessimistic` at cost_error times it.
//
// Always: the receiver ends, even at the pessimistic cost, at least move_margin dead bands below
// the sender's present time. Then every move strictly lowers the larger of the two nodes' times by
// a margin, whatever the estimate's error up to cost_error, so that the nodes' times sorted
// from the largest down decrease (lexicographically) with every move: no sequence of moves can
// come back to an earlier assignment (no oscillation, no object swapped back and forth). The
// margin is the allowance for the noise of the two timings the decision is made on.
//
// `careful` (a sender close to the band, whose excess timing noise alone can make, or the
// rule's fallback move of one object): the receiver also ends below settle_at dead bands above
// the average at the pessimistic cost, under the offer trigger by a standard deviation of its
// timing, so that it is no sender even then. This bound was once half the dead band at the
// estimate and the whole band at the pessimistic cost: with the trigger at the band, a slow
// node past it holding few objects (each a fifth of a fast receiver's time) had no receiver
// near the average that could end below half the band, and stayed past the tolerance for
// tens of rounds (bench/balance_sim, all objects on one node).
bool ReceiverMayTake(double T_S, double T_avg, double after_pessimistic, bool careful,
                     const BalancerConfig& config) {
  if (after_pessimistic > T_S - config.move_margin * config.dead_band * T_avg) return false;
  return !careful || after_pessimistic <= (1 + config.settle_at * config.dead_band) * T_avg;
}

// Whether a node with iteration time T offers work (Decide: itself and every sender of the plan).
bool Offers(double T, double T_avg, const BalancerConfig& config) {
  return T > (1 + config.offer_at * config.dead_band) * T_avg;
}

}  // namespace

Rule ParseRule(const std::string& name) {
  if (name == "thesis") return Rule::kThesis;
  if (name == "spread") return Rule::kSpread;
  throw std::invalid_argument("--balance-rule must be thesis or spread, got '" + name + "'");
}

const char* RuleName(Rule r) { return r == Rule::kThesis ? "thesis" : "spread"; }

void BalancerConfig::Validate() const {
  if (!(dead_band >= 0 && dead_band < 1))
    throw std::invalid_argument("balancer dead_band must be in [0, 1)");
  if (cooldown_steps < 0) throw std::invalid_argument("balancer cooldown_steps must be >= 0");
  if (!(spread_gain > 0 && spread_gain <= 1))
    throw std::invalid_argument("balancer spread_gain must be in (0, 1]");
  if (!(accept_slack >= 0)) throw std::invalid_argument("balancer accept_slack must be >= 0");
  if (!(cost_error >= 1)) throw std::invalid_argument("balancer cost_error must be >= 1");
  if (!(cost_error_speed_known >= 1))
    throw std::invalid_argument("balancer cost_error_speed_known must be >= 1");
  if (!(offer_at > 0 && offer_at <= 1))
    throw std::invalid_argument("balancer offer_at must be in (0, 1]");
  if (!(settle_at > 0 && settle_at <= offer_at))
    throw std::invalid_argument("balancer settle_at must be in (0, offer_at]");
  if (!(move_margin > 0 && move_margin <= 1))
    throw std::invalid_argument("balancer move_margin must be in (0, 1]");
  if (max_objects_per_offer < 1)
    throw std::invalid_argument("balancer max_objects_per_offer must be >= 1");
}

double ThesisFraction(double T_i, double T_avg, int n_nodes) {
  if (!(T_i > T_avg) || !(T_i > 0)) return 0;
  return (T_i - T_avg) / (T_i * std::max(n_nodes - 2, 1));
}

std::vector<int> ChooseObjects(const std::vector<ObjectCost>& mine, double target_s,
                               int max_objects, double* chosen_cost_s, uint32_t to) {
  std::vector<ObjectCost> sorted = mine;
  SortByCost(&sorted);
  Neighbourhood hood(sorted);
  const size_t limit =
      std::min(mine.empty() ? 0 : mine.size() - 1, static_cast<size_t>(std::max(0, max_objects)));
  std::vector<int> out;
  std::vector<bool> taken(sorted.size(), false);
  double sum = 0;
  // By locality gain, then largest first, every object that still fits under the target ...
  while (out.size() < limit) {
    int best = -1;
    for (size_t k = 0; k < sorted.size(); ++k) {
      if (taken[k] || sum + sorted[k].cost_s > target_s) continue;
      if (best < 0 || hood.Gain(k, to) > hood.Gain(static_cast<size_t>(best), to))
        best = static_cast<int>(k);
    }
    if (best < 0) break;
    const auto k = static_cast<size_t>(best);
    out.push_back(sorted[k].id);
    sum += sorted[k].cost_s;
    taken[k] = true;
    hood.Move(k, to);
  }
  // ... then the one object that brings the sum nearest the target, if any does (at equal
  // gaps, the larger locality gain).
  int best = -1;
  for (size_t k = 0; k < sorted.size() && out.size() < limit; ++k) {
    if (taken[k]) continue;
    const double gap = std::abs(sum + sorted[k].cost_s - target_s);
    if (!(gap < std::abs(sum - target_s))) continue;
    const auto b = static_cast<size_t>(best);
    const double best_gap = best < 0 ? 0 : std::abs(sum + sorted[b].cost_s - target_s);
    if (best < 0 || gap < best_gap || (gap == best_gap && hood.Gain(k, to) > hood.Gain(b, to)))
      best = static_cast<int>(k);
  }
  if (best >= 0) {
    out.push_back(sorted[static_cast<size_t>(best)].id);
    sum += sorted[static_cast<size_t>(best)].cost_s;
  }
  if (chosen_cost_s) *chosen_cost_s = sum;
  return out;
}

double CostOn(const NodeLoad& from, const NodeLoad& to, double cost_s) {
  if (from.speed_factor > 0 && to.speed_factor > 0)
    return cost_s * to.speed_factor / from.speed_factor;
  if (from.mean_object_cost_s > 0 && to.mean_object_cost_s > 0)
    return cost_s * to.mean_object_cost_s / from.mean_object_cost_s;
  return cost_s;
}

double AcceptCap(uint32_t me, const std::vector<NodeLoad>& nodes, const BalancerConfig& config) {
  const NodeLoad* self = Find(nodes, me);
  if (!self) return 0;
  const double level = Level(nodes, config.rule);
  const double deficit = level - self->iter_s;
  if (!(deficit > 0)) return 0;
  // What the sender may plan (Decide): the deficit with slack, or up to half the dead band
  // above the level.
  return std::max(deficit * (1 + config.accept_slack), deficit + 0.5 * config.dead_band * level);
}

bool MayOffer(uint32_t me, const std::vector<NodeLoad>& nodes, size_t objects,
              const BalancerConfig& config) {
  const NodeLoad* self = Find(nodes, me);
  return self && nodes.size() >= 2 && objects >= 2 && Offers(self->iter_s, Average(nodes), config);
}

std::vector<Transfer> Decide(uint32_t me, const std::vector<NodeLoad>& nodes,
                             const std::vector<ObjectCost>& mine_in, const BalancerConfig& config) {
  std::vector<Transfer> out;
  if (!MayOffer(me, nodes, mine_in.size(), config)) return out;
  const NodeLoad* self = Find(nodes, me);
  const double T_avg = Average(nodes);
  const std::vector<ObjectCost> mine = Filled(mine_in);
  const double total_cost = std::accumulate(
      mine.begin(), mine.end(), 0.0, [](double s, const ObjectCost& o) { return s + o.cost_s; });

  if (config.rule == Rule::kThesis) {
    const NodeLoad* lowest = nullptr;
    for (const auto& n : nodes) {
      if (n.node == me || !n.can_receive) continue;
      if (!lowest || n.iter_s < lowest->iter_s ||
          (n.iter_s == lowest->iter_s && n.node < lowest->node))
        lowest = &n;
    }
    if (!lowest || !(lowest->iter_s < T_avg)) return out;
    Transfer t;
    t.to = lowest->node;
    t.target_s = ThesisFraction(self->iter_s, T_avg, static_cast<int>(nodes.size())) * total_cost;
    t.objects = ChooseObjects(mine, t.target_s, config.max_objects_per_offer, &t.cost_s, t.to);
    if (!t.objects.empty()) out.push_back(std::move(t));
    return out;
  }

  // Spread: the transport plan every node computes alike.
  struct Side {
    uint32_t node;
    double amount;
  };
  // Excesses and rooms are matched as work, in seconds of a node's time over its speed factor
  // where the level is speed-weighted (Level): a second shed by a fast node takes longer than a
  // second on a slower receiver. Otherwise in seconds of time, as if the speeds were equal.
  const bool by_work = SpeedsKnown(nodes);
  auto work_per_s = [&](const NodeLoad& n) { return by_work ? 1 / n.speed_factor : 1.0; };
  const double level = Level(nodes, config.rule);
  std::vector<Side> senders, receivers;
  for (const auto& n : nodes) {
    if (Offers(n.iter_s, T_avg, config) && n.iter_s > level)
      senders.push_back({n.node, (n.iter_s - level) * work_per_s(n)});
    // A receiver's room: its deficit below the level. (It was the deficit and half the dead
    // band: receivers planned past the level, and with the whole plan shed, a node just past
    // the band that no single move could bring back; the rounding to whole objects below lets a
    // deficit of half an object take one.)
    if (n.can_receive && n.iter_s < level)
      receivers.push_back({n.node, (level - n.iter_s) * work_per_s(n)});
  }
  auto larger = [](const Side& a, const Side& b) {
    return a.amount != b.amount ? a.amount > b.amount : a.node < b.node;
  };
  std::sort(senders.begin(), senders.end(), larger);
  std::sort(receivers.begin(), receivers.end(), larger);
  std::vector<Side> plan;                // this node's (receiver, seconds of its own time)
  std::map<uint32_t, double> others_to;  // what the other senders are planned to send there
  size_t j = 0;
  for (auto& s : senders) {
    while (s.amount > 0 && j < receivers.size()) {
      const double a = std::min(s.amount, receivers[j].amount);
      const double there = a / work_per_s(*Find(nodes, receivers[j].node));  // receiver's time
      if (s.node == me)
        plan.push_back({receivers[j].node, there});
      else
        others_to[receivers[j].node] += there * config.spread_gain;
      s.amount -= a;
      receivers[j].amount -= a;
      if (receivers[j].amount <= 0) ++j;
    }
  }
  // Seconds of this node's iteration to cost of its objects (the rest is overhead that does
  // not move with them).
  const double cost_per_s = self->iter_s > 0 ? std::min(1.0, total_cost / self->iter_s) : 1.0;
  for (auto& p : plan) p.amount *= config.spread_gain;  // seconds of the receiver's time
  // Whole objects: the move with the largest locality gain (ObjectCost) first, at equal gain the
  // largest object first, each to the planned receiver with the most room left among those
  // that can take it: the room is at least half the object (rounding to the nearest object,
  // not down), or at least a quarter of it and the receiver, with the other senders' shares,
  // ends no more than half the dead band above the level. Objects are coarse (on a slow node
  // one object can be a fifth of its time): rounding down would leave a heavily loaded sender
  // shedding one object a round, and half the dead band keeps the receiver from becoming a
  // sender. A move must also leave the pair nearer each other. (A move that cannot be made
  // stays impossible as the round's moves fill the receivers and empty the sender, so with no
  // locality given this is the largest-first pass over the objects.)
  std::vector<ObjectCost> sorted = mine;
  SortByCost(&sorted);
  Neighbourhood hood(sorted);
  std::map<uint32_t, Transfer> by_receiver;
  std::map<uint32_t, double> receiver_T;  // expected after the objects planned so far
  for (const auto& p : plan) receiver_T[p.node] = Find(nodes, p.node)->iter_s;
  const double near_limit = (1 + 0.5 * config.dead_band) * level;
  const bool marginal = self->iter_s < (1 + 1.5 * config.dead_band) * T_avg;
  double my_T = self->iter_s;
  size_t given = 0;
  std::vector<char> moved(sorted.size(), 0);
  // Whether object o may go to receiver p now, and its cost there.
  auto may_move = [&](const ObjectCost& o, const Side& p, double* there_out) {
    const double here = o.cost_s / cost_per_s;  // with its share of the overhead
    const double there = CostOn(*self, *Find(nodes, p.node), o.cost_s);
    const double after = receiver_T[p.node] + there;
    const double after_all = after + others_to[p.node];  // with the other senders' shares
    const bool rounds_to_it = p.amount >= 0.5 * there;
    const bool stays_near = p.amount >= 0.25 * there && after_all <= near_limit;
    if (!rounds_to_it && !stays_near) return false;
    // The move must lower the pair's larger time even at cost_error times the estimate, and
    // a sender barely past the dead band (timing noise can put it there) moves only what
    // keeps the receiver from becoming a sender (ReceiverMayTake): otherwise the noise alone
    // makes receivers into senders.
    const double pessimistic =
        after_all + (CostError(*self, *Find(nodes, p.node), config) - 1) * there;
    if (!ReceiverMayTake(self->iter_s, T_avg, pessimistic, marginal, config)) return false;
    // The move must leave the pair nearer each other than it was: the receiver may end
    // a little above what the sender keeps (the nearest whole object), never as far above as
    // it was below. Requiring it to end below the sender kept the last object of a round:
    // from 30 like objects on a 0.6-core node and two empty 0.45-core ones, 14 / 8 / 8
    // (1.2 apart at the estimate) where 12 / 9 / 9 was 1.07. A marginal sender, whose excess
    // may be its timing noise, still leaves the receiver below what it keeps: nearer is not
    // enough there (bench/balance_sim, seeds 21-300: a balanced run of 35 nodes sent a
    // receiver past the band 176 rounds on).
    const bool nearer = marginal ? after < my_T - here
                                 : std::abs(after - (my_T - here)) < my_T - receiver_T[p.node];
    if (!nearer) return false;
    const auto planned = by_receiver.find(p.node);
    if (planned != by_receiver.end() &&
        static_cast<int>(planned->second.objects.size()) >= config.max_objects_per_offer)
      return false;
    *there_out = there;
    return true;
  };
  while (given + 1 < mine.size() && !plan.empty()) {  // a node keeps at least one object
    int best_k = -1;
    Side* best = nullptr;
    double best_there = 0;
    int best_gain = 0;
    for (size_t k = 0; k < sorted.size(); ++k) {
      if (moved[k]) continue;
      for (auto& p : plan) {
        double there = 0;
        if (!may_move(sorted[k], p, &there)) continue;
        const int gain = hood.Gain(k, p.node);
        // Larger gain, then the larger object (k ascending), then the most room, then the
        // lower node id.
        const bool better =
            !best || gain > best_gain ||
            (gain == best_gain && static_cast<int>(k) == best_k &&
             (p.amount > best->amount || (p.amount == best->amount && p.node < best->node)));
        if (better) {
          best_k = static_cast<int>(k);
          best = &p;
          best_there = there;
          best_gain = gain;
        }
      }
    }
    if (!best) break;
    const auto k = static_cast<size_t>(best_k);
    const ObjectCost& o = sorted[k];
    Transfer& t = by_receiver[best->node];
    t.to = best->node;
    t.objects.push_back(o.id);
    t.cost_s += o.cost_s;
    best->amount -= best_there;
    receiver_T[best->node] += best_there;
    my_T -= o.cost_s / cost_per_s;
    moved[k] = 1;
    hood.Move(k, best->node);
    ++given;
  }
  // Nothing fits the plan: the plan matches amounts of time, not objects, and may have given
  // this sender only receivers on which each of its objects is too coarse (a slow receiver, or
  // one other senders fill), or each of its objects may be so large (a slow node holding few)
  // that the receiver would end above what the sender keeps. A sender past the offer trigger
  // then moves the one object to the one below-average receiver that lowers the larger of the
  // two nodes' times the most, at cost_error times the estimate, among the moves
  // ReceiverMayTake allows as careful: the receiver, with the other senders' shares, stays
  // below settle_at dead bands above the average at the pessimistic cost (no sender even then),
  // and ends move_margin dead bands below the sender's present time. It may end
  // above what the sender keeps: the larger of the two times still goes down, so no object can
  // come back. Without it a node just past the dead band stayed there for hundreds of rounds
  // (bench/balance_sim, nodes at random). Choosing the best move, not the largest object that
  // fits, leaves the sender and the receiver nearest each other (fewer random-start seeds of
  // bench/balance_sim past 10 rounds). Ties: the larger locality gain, then the larger object,
  // then the receiver that comes first in `nodes`.
  if (given == 0 && mine.size() > 1) {
    const ObjectCost* best_object = nullptr;
    const NodeLoad* best_receiver = nullptr;
    double best_max = 0;  // the pair's larger time after the move, pessimistic
    int best_gain = 0;
    for (size_t k = 0; k < sorted.size(); ++k) {
      const ObjectCost& o = sorted[k];
      const double here = o.cost_s / cost_per_s;
      for (const auto& n : nodes) {
        if (n.node == me || !n.can_receive || !(n.iter_s < T_avg)) continue;
        const double there = CostOn(*self, n, o.cost_s);
        const double after_all = n.iter_s + there + others_to[n.node];
        const double pessimistic = after_all + (CostError(*self, n, config) - 1) * there;
        if (!ReceiverMayTake(self->iter_s, T_avg, pessimistic, true, config)) continue;
        const double pair_max = std::max(pessimistic, self->iter_s - here);
        const int gain = hood.Gain(k, n.node);
        if (!best_object || pair_max < best_max || (pair_max == best_max && gain > best_gain)) {
          best_object = &o;
          best_receiver = &n;
          best_max = pair_max;
          best_gain = gain;
        }
      }
    }
    if (best_object) {
      Transfer t;
      t.to = best_receiver->node;
      t.objects.push_back(best_object->id);
      t.cost_s = t.target_s = best_object->cost_s;
      out.push_back(std::move(t));
      return out;
    }
  }
  for (auto& [node, t] : by_receiver) {
    for (const auto& p : plan) {
      if (p.node == node) t.target_s = t.cost_s + p.amount;
    }
    out.push_back(std::move(t));
  }
  return out;
}

}  // namespace dsim::balancer
