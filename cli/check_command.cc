#include "cli/check_command.h"

#include <ModalStatePubSubTypes.h>
#include <NodeTimingPubSubTypes.h>
#include <OwnershipPubSubTypes.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <iostream>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "cli/history_log.h"
#include "common/json_util.h"
#include "common/realtime.h"
#include "common/stats.h"
#include "idl/topics.h"
#include "ownership/world_checker.h"
#include "physics/scene.h"
#include "wire/wire.h"

namespace dsim {
namespace {

using eprosima::fastdds::dds::SampleInfo;
using eprosima::fastrtps::types::ReturnCode_t;

double Seconds(int64_t ns) { return static_cast<double>(ns) * 1e-9; }

std::string GuidPrefixText(const SampleInfo& info) {
  std::ostringstream out;
  out << info.sample_identity.writer_guid().guidPrefix;
  return out.str();
}

}  // namespace

int RunCheck(const CheckOptions& o, const std::atomic<bool>& stop) {
  const SceneConfig scene = LoadSceneFile(o.scene);
  WorldCheckerConfig cfg;
  cfg.max_gap_s = o.max_gap_s;
  cfg.stale_grace_s = o.stale_grace_s;
  cfg.bounds_min = scene.bounds_min;
  cfg.bounds_max = scene.bounds_max;
  std::vector<uint32_t> ids;
  std::map<uint32_t, int> modes_of;
  for (const auto& obj : scene.objects) {
    ids.push_back(static_cast<uint32_t>(obj.description.id));
    modes_of[static_cast<uint32_t>(obj.description.id)] = obj.description.modes;
  }

  std::unique_ptr<HistoryLog> history;  // opened first: a bad path fails before DDS starts
  if (!o.history.empty()) history = std::make_unique<HistoryLog>(o.history);

  dds::DataAvailable notify;  // outlives the participant whose readers call it
  dds::Participant p(o.domain, "dsim.check", dds::ResolveQosFile(o.qos_file), nullptr, o.discovery);
  auto* state_r = p.CreateReader(p.GetTopic<ModalStatePubSubType>(topics::kModalState),
                                 dds::qos::kStateStream, &notify);
  auto* own_r = p.CreateReader(p.GetTopic<OwnershipPubSubType>(topics::kOwnership),
                               dds::qos::kEventLog, &notify);
  auto* timing_r = p.CreateReader(p.GetTopic<NodeTimingPubSubType>(topics::kNodeTimingTopic),
                                  dds::qos::kNodeTiming, &notify);

  std::unique_ptr<WorldChecker> checker;    // starts with the first state: the world is running
  std::map<std::string, int64_t> rejected;  // samples that do not validate, by reason
  std::set<uint32_t> nodes_seen;
  const double started = Seconds(RealtimeNowNs());
  double first_state_t = -1, last_tick = 0, last_progress = started;
  ModalState m;
  Ownership own;
  NodeTiming timing;
  SampleInfo info;
  while (!stop) {
    const double now = Seconds(RealtimeNowNs());
    if (o.duration_s > 0 && now - started > o.duration_s) break;
    if (!checker && now - started > o.start_timeout_s) {
      std::fprintf(stderr, "dsim check: no ModalState within %.0f s on domain %d\n",
                   o.start_timeout_s, o.domain);
      return 1;
    }
    notify.Wait(0.02);
    while (state_r->take_next_sample(&m, &info) == ReturnCode_t::RETCODE_OK) {
      if (!info.valid_data) continue;
      const double t = Seconds(RealtimeNowNs());
      if (!checker) {
        checker = std::make_unique<WorldChecker>(cfg, ids, t);
        first_state_t = t;
      }
      ObservedState s;
      s.object_id = m.object_id();
      s.owner = m.owner_node();
      s.epoch = m.epoch();
      s.step = m.step();
      s.source_t = Seconds(info.source_timestamp.to_ns());
      s.receive_t = t;
      s.position = {m.p_WB()[0], m.p_WB()[1], m.p_WB()[2]};
      auto mc = modes_of.find(m.object_id());
      ObjectState state;
      const int modes = mc == modes_of.end() ? 0 : mc->second;
      state.modes = Eigen::VectorXd::Zero(modes);
      state.mode_rates = Eigen::VectorXd::Zero(modes);
      const std::string why = wire::FromModalState(m, modes, &state);
      s.finite = why.empty();
      if (!why.empty()) ++rejected["ModalState: " + why];
      checker->OnState(s);
      if (history) {
        history->Write(HistoryState{t, s.source_t, s.object_id, s.owner, s.epoch, s.step});
      }
    }
    while (own_r->take_next_sample(&own, &info) == ReturnCode_t::RETCODE_OK) {
      if (!info.valid_data) continue;
      const double t = Seconds(RealtimeNowNs());
      if (history) {
        history->Write(HistoryOwnership{t, Seconds(info.source_timestamp.to_ns()), own.kind(),
                                        own.object_id(), own.from_node(), own.to_node(),
                                        own.epoch(), own.step()});
      }
      if (!checker) continue;
      checker->OnOwnership(own.object_id(), own.kind(), own.from_node(), own.to_node(), own.epoch(),
                           t);
    }
    while (timing_r->take_next_sample(&timing, &info) == ReturnCode_t::RETCODE_OK) {
      if (!info.valid_data) continue;
      const std::string why = wire::ValidateNodeTiming(timing);
      if (why.empty()) nodes_seen.insert(timing.node_id());
      if (history) {
        HistoryTiming h;
        h.recv_t = Seconds(RealtimeNowNs());
        h.src_t = Seconds(info.source_timestamp.to_ns());
        h.node = timing.node_id();
        h.step = timing.step();
        h.objects = timing.objects();
        h.leaving = timing.leaving();
        h.yielded = timing.yielded();
        h.hears = timing.hears();
        h.members = timing.members();
        h.guid = GuidPrefixText(info);
        h.invalid = why;
        history->Write(h);
      }
    }
    if (history) history->MaybeFlush(now);
    if (checker && now - last_tick > 0.05) {
      checker->Tick(now);
      last_tick = now;
    }
    if (checker && now - last_progress >= 10) {  // a long watch shows that it is alive
      last_progress = now;
      const WorldCheckReport& r = checker->report();
      std::fprintf(
          stderr,
          "dsim check: %.0f s, %lld states from %zu nodes, %zu lost, %zu duplicated so far\n",
          now - started, static_cast<long long>(r.states_checked), nodes_seen.size(), r.lost.size(),
          r.duplicated.size());
    }
  }
  if (history) history->Flush();
  if (!checker) {
    std::fprintf(stderr, "dsim check: stopped before any ModalState arrived\n");
    return 1;
  }
  const double end = Seconds(RealtimeNowNs());
  checker->Tick(end);
  const WorldCheckReport& r = checker->report();
  nlohmann::json j;
  j["duration_s"] = end - first_state_t;
  j["nodes_seen"] = nodes_seen.size();
  j["states_checked"] = r.states_checked;
  j["states_invalid"] = r.states_invalid;
  j["stale_states"] = r.stale_states;
  j["objects_lost"] = r.lost.size();
  j["objects_duplicated"] = r.duplicated.size();
  j["lost_ids"] = r.lost;
  j["duplicated_ids"] = r.duplicated;
  j["invalid_ids"] = r.invalid_objects;
  j["adoption_s"] = {{"count", r.adoption_s.size()},
                     {"p50", r.adoption_s.empty() ? 0.0 : Percentile(r.adoption_s, 50)},
                     {"max", r.adoption_s.empty() ? 0.0 : Percentile(r.adoption_s, 100)}};
  j["rejected"] = rejected;
  j["findings"] = r.findings;
  j["claim_conflicts"] = r.claim_conflicts;
  j["conflicts"] = r.conflicts;
  if (history) {
    j["history"] = {{"file", history->path()}, {"lines", history->lines()}};
    if (!history->error().empty()) j["history"]["error"] = history->error();
  }
  if (o.json) {
    std::cout << DumpJsonLine(j) << std::endl;
  } else {
    std::fprintf(stderr,
                 "dsim check: %lld states over %.1f s from %zu nodes: %zu lost, %zu duplicated, "
                 "%lld invalid\n",
                 static_cast<long long>(r.states_checked), end - first_state_t, nodes_seen.size(),
                 r.lost.size(), r.duplicated.size(), static_cast<long long>(r.states_invalid));
    for (const auto& f : r.findings) std::fprintf(stderr, "  %s\n", f.c_str());
    for (const auto& f : r.conflicts) std::fprintf(stderr, "  resolved: %s\n", f.c_str());
  }
  if (history && !history->error().empty()) {
    std::fprintf(stderr, "dsim check: the history is incomplete: %s\n", history->error().c_str());
  }
  const bool clean = r.lost.empty() && r.duplicated.empty() && r.states_invalid == 0 &&
                     (!history || history->error().empty());
  return clean ? 0 : 1;
}

}  // namespace dsim
