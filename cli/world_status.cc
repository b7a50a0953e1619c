#include "cli/world_status.h"

#include <algorithm>
#include <cstdio>
#include <nlohmann/json.hpp>

namespace dsim {

WorldStatus SummarizeWorld(const std::vector<NodeTimingSeen>& latest, double live_s) {
  WorldStatus w;
  for (const NodeTimingSeen& t : latest) {
    NodeStatus n;
    n.timing = t;
    n.live = !t.leaving && t.age_s <= live_s;
    w.nodes.push_back(n);
  }
  std::sort(w.nodes.begin(), w.nodes.end(),
            [](const NodeStatus& a, const NodeStatus& b) { return a.timing.node < b.timing.node; });
  bool first = true;
  for (const NodeStatus& n : w.nodes) {
    if (!n.live) continue;
    ++w.live_nodes;
    w.objects += n.timing.objects;
    w.slowest_step = first ? n.timing.step : std::min(w.slowest_step, n.timing.step);
    w.fastest_step = first ? n.timing.step : std::max(w.fastest_step, n.timing.step);
    first = false;
  }
  for (NodeStatus& n : w.nodes) {
    if (n.live) n.lag_steps = static_cast<int64_t>(n.timing.step - w.slowest_step);
  }
  return w;
}

std::string FormatWorldStatus(const WorldStatus& w) {
  std::string out;
  char line[256];
  std::snprintf(line, sizeof line, "%d live nodes, %u objects, steps %llu..%llu\n", w.live_nodes,
                w.objects, static_cast<unsigned long long>(w.slowest_step),
                static_cast<unsigned long long>(w.fastest_step));
  out += line;
  std::snprintf(line, sizeof line, "%6s %10s %5s %9s %9s %9s %8s %9s  %s\n", "node", "step", "lag",
                "iter_ms", "smooth_ms", "wait_ms", "objects", "cost_ms", "state");
  out += line;
  for (const NodeStatus& n : w.nodes) {
    const NodeTimingSeen& t = n.timing;
    const std::string lag = n.live ? std::to_string(n.lag_steps) : "-";
    const char* state = t.leaving ? "leaving" : !n.live ? "silent" : t.yielded ? "yielded" : "live";
    std::snprintf(line, sizeof line, "%6u %10llu %5s %9.3f %9.3f %9.3f %8u %9.3f  %s", t.node,
                  static_cast<unsigned long long>(t.step), lag.c_str(), t.iter_s * 1e3,
                  t.smoothed_iter_s * 1e3, t.wait_s * 1e3, t.objects, t.cost_s * 1e3, state);
    out += line;
    if (!n.live && !t.leaving) {
      std::snprintf(line, sizeof line, " (%.1f s)", t.age_s);
      out += line;
    }
    out += '\n';
  }
  return out;
}

nlohmann::json WorldStatusJson(const WorldStatus& w) {
  nlohmann::json nodes = nlohmann::json::array();
  for (const NodeStatus& n : w.nodes) {
    const NodeTimingSeen& t = n.timing;
    nodes.push_back({{"node", t.node},
                     {"step", t.step},
                     {"lag_steps", n.live ? nlohmann::json(n.lag_steps) : nlohmann::json()},
                     {"iter_s", t.iter_s},
                     {"smoothed_iter_s", t.smoothed_iter_s},
                     {"wait_s", t.wait_s},
                     {"objects", t.objects},
                     {"cost_s", t.cost_s},
                     {"live", n.live},
                     {"leaving", t.leaving},
                     {"yielded", t.yielded},
                     {"age_s", t.age_s}});
  }
  return {{"live_nodes", w.live_nodes},
          {"objects", w.objects},
          {"slowest_step", w.slowest_step},
          {"fastest_step", w.fastest_step},
          {"nodes", nodes}};
}

}  // namespace dsim
