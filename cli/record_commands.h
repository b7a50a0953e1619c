#pragma once
// dsim record --out run.db [--topics T,..] [--duration S]: stores every sample of the topics
//   (all of them by default) in a recording (cli/record_store.h), until --duration or SIGINT.
// dsim replay run.db [--rate X] [--topics T,..]: republishes them with their original timing
//   (X times as fast), each topic with its own QoS, so that render_node, dsim echo or any
//   subscriber can be pointed at a past run (on another domain than a live one).
// dsim info run.db [--json]: what a recording holds, per topic.
#include <atomic>
#include <string>
#include <vector>

#include "sim_node/dds/participant.h"

namespace dsim {

struct RecordOptions {
  std::string out;
  std::vector<std::string> topics;  // empty: every topic
  double duration_s = 0;            // 0: until stopped
  int domain = 0;
  std::string qos_file;
  dds::DiscoveryOptions discovery;
};

struct ReplayOptions {
  std::string file;
  std::vector<std::string> topics;
  double rate = 1.0;
  bool json = false;
  int domain = 0;
  std::string qos_file;
  dds::DiscoveryOptions discovery;
};

int RunRecord(const RecordOptions& options, const std::atomic<bool>& stop);
int RunReplay(const ReplayOptions& options, const std::atomic<bool>& stop);
int RunInfo(const std::string& file, bool json);

}  // namespace dsim
