#pragma once
// What `dsim status` shows of a running world: one row per node from its latest NodeTiming,
// like a top for the world. Pure logic, fed with what the observer received; no DDS here.
//
// A node is live when its latest timing is at most `live_s` old (the NodeTiming lease) and
// it has not announced that it is leaving; only live nodes define the slowest step. A node's
// lag is how many steps it runs ahead of the slowest live node (0 for the slowest; bounded
// asynchrony keeps it at most the bound B); a node that is not live has no lag. A live node
// that yielded (no quorum of the world in sight) is shown so: its objects stand still.
#include <cstdint>
#include <nlohmann/json_fwd.hpp>
#include <string>
#include <vector>

namespace dsim {

struct NodeTimingSeen {
  uint32_t node = 0;
  uint64_t step = 0;
  double iter_s = 0, smoothed_iter_s = 0, wait_s = 0, cost_s = 0;
  uint32_t objects = 0;
  bool leaving = false;
  bool yielded = false;  // it sees no quorum of the world: it simulates none of its objects
  double age_s = 0;      // since the observer received it
};

struct NodeStatus {
  NodeTimingSeen timing;
  bool live = false;
  int64_t lag_steps = -1;  // -1 when not live
};

struct WorldStatus {
  std::vector<NodeStatus> nodes;  // in node id order
  int live_nodes = 0;
  uint64_t slowest_step = 0, fastest_step = 0;  // of the live nodes
  uint32_t objects = 0;                         // owned by the live nodes
};

WorldStatus SummarizeWorld(const std::vector<NodeTimingSeen>& latest, double live_s = 1.0);
std::string FormatWorldStatus(const WorldStatus& status);
nlohmann::json WorldStatusJson(const WorldStatus& status);

}  // namespace dsim
