// The metrics of a node: one JSON line per iteration and a summary at the end (--metrics).
#include <chrono>
#include <nlohmann/json.hpp>

#include "balancer/offload_rule.h"
#include "common/cpu_clock.h"
#include "common/json_util.h"
#include "dds/fault_injection.h"
#include "sim_node/dds/sim_node_impl.h"

namespace dsim {

// ---- metrics ---------------------------------------------------------------------------
// ---- metrics ---------------------------------------------------------------------------
void SimNode::Impl::WriteMetrics(int64_t step, double iter_s, double wait_s) {
  if (!metrics.is_open()) return;
  std::string line =
      "{\"node\":" + std::to_string(me) + ",\"step\":" + std::to_string(step) + ",\"wall_s\":";
  AppendJsonNumber(line, Since(start_time), 9);
  line += ",\"time_unix_s\":";
  AppendJsonNumber(line, completed_unix_s, 16);
  line += ",\"iter_s\":";
  AppendJsonNumber(line, iter_s, 6);
  line += ",\"smoothed_iter_s\":";
  AppendJsonNumber(line, meter.load().iteration_s(), 6);
  line += ",\"work_s\":";
  AppendJsonNumber(line, meter.load().work_s(), 6);
  line += ",\"speed_factor\":";
  AppendJsonNumber(line, meter.load().speed_factor(), 4);
  line += ",\"wait_s\":";
  AppendJsonNumber(line, wait_s, 6);
  line += ",\"objects\":" + std::to_string(OwnedCount());
  line += ",\"cost_s\":";
  AppendJsonNumber(line, OwnedCost(), 6);
  line += ",\"migrations_in\":" + std::to_string(agent.migration.counts().migrations_in);
  line += ",\"migrations_out\":" + std::to_string(agent.migration.counts().migrations_out);
  line += ",\"bytes_sent\":" + std::to_string(io.written->bytes());
  line += ",\"contacts\":" + std::to_string(world->last_stats().contact_pairs);
  // The cost of distribution, cumulative (sim_node_impl.h, CpuParts; tools/cpu_breakdown.py).
  const std::pair<const char*, double> cpu[] = {
      {"cpu_process_s", ProcessCpuS()},
      {"cpu_thread_s", ThreadCpuS()},
      {"cpu_receive_s", cpu_parts.receive},
      {"cpu_apply_remote_s", cpu_parts.apply_remote},
      {"cpu_predict_s", cpu_parts.predict},
      {"cpu_correct_s", cpu_parts.correct},
      {"cpu_publish_s", cpu_parts.publish},
      {"correct_wall_s", cpu_parts.correct_wall},
      {"broadphase_wall_s", cpu_parts.broadphase_wall},
      {"pairs_wall_s", cpu_parts.pairs_wall},
      {"remote_pairs_wall_s", cpu_parts.remote_pairs_wall}};
  for (const auto& [key, value] : cpu) {
    line += std::string(",\"") + key + "\":";
    AppendJsonNumber(line, value, 9);
  }
  line += ",\"remote_pairs\":" + std::to_string(cpu_parts.remote_pairs);
  line += ",\"remote_vertex_updates\":" + std::to_string(cpu_parts.remote_vertex_updates);
  // Running totals, so that the last record of a killed node still tells what it saw.
  int64_t rejected_total = 0;
  rejected_total += rejected.total();
  line += ",\"rejected_total\":" + std::to_string(rejected_total);
  line += ",\"dropped_messages\":" + std::to_string(io.faults->dropped.load());
  line += ",\"delayed_messages\":" + std::to_string(io.faults->delayed.load());
  line += ",\"freezes\":" + std::to_string(agent.freeze.freezes_survived());
  line += ",\"owned_ids\":[";
  bool first = true;
  for (int i = 0; i < world->body_count(); ++i) {
    if (!Owns(i)) continue;
    line += (first ? "" : ",") + std::to_string(world->body(i).id);
    first = false;
  }
  line += "]}\n";
  metrics << line;
  if (Since(last_metrics_flush) > 0.5) {
    metrics.flush();
    last_metrics_flush = Clock::now();
  }
}

// The objects this node owns, with their states (for the summary; taken before leaving).
nlohmann::json SimNode::Impl::OwnedStates() const {
  nlohmann::json states = nlohmann::json::array();
  for (int i = 0; i < world->body_count(); ++i) {
    if (!Owns(i)) continue;
    const auto& b = world->body(i);
    states.push_back({{"id", b.id},
                      {"position", {b.state.p_WB.x(), b.state.p_WB.y(), b.state.p_WB.z()}},
                      {"orientation",
                       {b.state.q_WB.w(), b.state.q_WB.x(), b.state.q_WB.y(), b.state.q_WB.z()}}});
  }
  return states;
}

void SimNode::Impl::WriteSummary(int64_t steps_done, double total_iter_s, double total_wait_s,
                                 const nlohmann::json& final_states) {
  if (!metrics.is_open()) return;
  nlohmann::json j;
  j["summary"] = true;
  j["node"] = me;
  j["steps"] = steps_done;
  j["final_step"] = world->step();
  j["wall_s"] = Since(start_time);
  j["mean_iter_s"] = steps_done ? total_iter_s / steps_done : 0.0;
  j["wait_fraction"] =
      (total_iter_s + total_wait_s) > 0 ? total_wait_s / (total_iter_s + total_wait_s) : 0.0;
  j["bytes_sent"] = io.written->bytes();
  j["samples_written"] = io.written->samples_by_topic();  // by topic, SoundEvent included
  j["rejected"] = rejected.counts();
  j["adopted"] = agent.counts.adopted;
  j["handed_over"] = agent.counts.handed_over;
  j["taken_over"] = agent.counts.taken_over;
  j["released"] = agent.counts.released;
  j["freezes"] = agent.freeze.freezes_survived();
  j["rejoins"] = agent.counts.rejoins;
  j["quorum_yields"] = agent.quorum.yields();
  j["yield_go_ons"] = agent.counts.yield_go_ons;
  j["yield_rejoins"] = agent.counts.yield_rejoins;
  j["orphans_adopted"] = agent.counts.orphans_adopted;
  j["silenced_states"] = agent.counts.silenced_states;
  j["skipped_steps"] = agent.counts.skipped_steps;
  j["migrations_in"] = agent.migration.counts().migrations_in;
  j["migrations_out"] = agent.migration.counts().migrations_out;
  j["offers_sent"] = agent.migration.counts().offers_sent;
  j["offers_refused"] =
      agent.migration.counts().offers_refused;  // by the receivers of this node's offers
  j["offers_declined"] =
      agent.migration.counts().offers_declined;  // offers to this node it did not take
  j["balance_rule"] = opt.balance ? balancer::RuleName(agent.balance.rule) : "off";
  j["sounds_scheduled"] = music->sounds_scheduled();
  j["sounds_cancelled"] = music->sounds_cancelled();
  j["commands_applied"] = commands.applied();
  int seen = 0;
  for (size_t i = 0; i < remote.size(); ++i) seen += remote.at(static_cast<int>(i)).valid;
  j["remote_states_held"] = seen;
  j["states_received"] = remote.states_received();
  j["stale_dropped"] = remote.stale_dropped();
  j["ownership_history_skipped"] = agent.counts.history_skipped;
  j["sync_timeouts"] = agent.counts.sync_timeouts;
  j["delayed_messages"] = io.faults->delayed.load();  // by DSIM_INJECT_DELAY, counted where delayed
  j["dropped_messages"] = io.faults->dropped.load();  // by DSIM_INJECT_LOSS, counted where dropped
  j["publish_failures"] = io.written->failures();     // by operation and topic (dds::Writer)
  j["final_states"] = final_states;
  metrics << DumpJsonLine(j) << "\n";
  metrics.flush();
}

}  // namespace dsim
