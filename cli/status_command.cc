#include "cli/status_command.h"

#include <NodeTimingPubSubTypes.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <iostream>
#include <map>
#include <nlohmann/json.hpp>

#include "cli/world_status.h"
#include "common/json_util.h"
#include "idl/topics.h"
#include "wire/wire.h"

namespace dsim {
namespace {

using Clock = std::chrono::steady_clock;

struct Latest {
  NodeTiming timing;
  Clock::time_point received;
};

std::vector<NodeTimingSeen> Snapshot(const std::map<uint32_t, Latest>& latest) {
  std::vector<NodeTimingSeen> out;
  const auto now = Clock::now();
  for (const auto& [id, l] : latest) {
    const NodeTiming& t = l.timing;
    out.push_back({id, t.step(), t.iter_s(), t.smoothed_iter_s(), t.wait_s(), t.cost_s(),
                   t.objects(), t.leaving(), t.yielded(),
                   std::chrono::duration<double>(now - l.received).count()});
  }
  return out;
}

void Print(const WorldStatus& w, const StatusOptions& o, bool tty) {
  if (o.json) {
    std::cout << DumpJsonLine(WorldStatusJson(w)) << std::endl;
    return;
  }
  if (o.watch && tty) std::cout << "\x1b[H\x1b[2J";  // a top-like refresh in a terminal
  std::cout << FormatWorldStatus(w);
  if (o.watch && !tty) std::cout << '\n';
  std::cout.flush();
}

}  // namespace

int RunStatus(const StatusOptions& o, const std::atomic<bool>& stop) {
  if (!(o.interval_s > 0)) throw std::invalid_argument("--interval must be > 0");
  const double duration = o.duration_s >= 0 ? o.duration_s : (o.watch ? 0.0 : 1.5);
  dds::DataAvailable
      notify;  // declared first: it must outlive the participant whose reader calls it
  dds::Participant p(o.domain, "dsim.status", dds::ResolveQosFile(o.qos_file), nullptr,
                     o.discovery);
  auto* reader = p.CreateReader(p.GetTopic<NodeTimingPubSubType>(topics::kNodeTimingTopic),
                                dds::qos::kNodeTiming, &notify);
  std::map<uint32_t, Latest> latest;
  int64_t refused = 0;
  const bool tty = isatty(STDOUT_FILENO) != 0;
  const auto start = Clock::now();
  auto next_print = start + std::chrono::duration_cast<Clock::duration>(
                                std::chrono::duration<double>(o.interval_s));
  auto elapsed = [&] { return std::chrono::duration<double>(Clock::now() - start).count(); };
  NodeTiming t;
  eprosima::fastdds::dds::SampleInfo info;
  while (!stop && (duration <= 0 || elapsed() < duration)) {
    notify.Wait(0.05);
    while (reader->take_next_sample(&t, &info) ==
           eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK) {
      if (!info.valid_data) continue;
      if (!wire::ValidateNodeTiming(t).empty()) {
        ++refused;
        continue;
      }
      latest[t.node_id()] = {t, Clock::now()};
    }
    if (o.watch && Clock::now() >= next_print) {
      Print(SummarizeWorld(Snapshot(latest)), o, tty);
      next_print +=
          std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(o.interval_s));
    }
  }
  if (refused > 0)
    std::fprintf(stderr, "dsim status: refused %lld invalid NodeTiming samples\n",
                 static_cast<long long>(refused));
  if (!o.watch) Print(SummarizeWorld(Snapshot(latest)), o, tty);
  if (latest.empty()) {
    std::fprintf(stderr, "dsim status: no node heard on domain %d in %.1f s\n", o.domain,
                 elapsed());
    return 1;
  }
  return 0;
}

}  // namespace dsim
