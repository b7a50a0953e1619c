#pragma once
// dsim record --out run.db|run.mcap [--topics T,..] [--duration S] [--compression C]: stores
//   every sample of the topics (all of them by default) in a recording (record/recording.h),
//   SQLite or MCAP by the file's extension, until --duration or SIGINT.
// dsim replay run.db|run.mcap [--rate X] [--topics T,..]: republishes them with their original
//   timing (X times as fast), each topic with its own QoS, so that render_node, dsim echo or
//   any subscriber can be pointed at a past run (on another domain than a live one).
// dsim info run.db|run.mcap [--json]: what a recording holds, per topic.
#include <atomic>
#include <string>
#include <vector>

#include "dds/participant.h"

namespace dsim {

struct RecordOptions {
  std::string out;
  std::vector<std::string> topics;  // empty: every topic
  double duration_s = 0;            // 0: until stopped
  std::string compression;          // MCAP chunks: zstd (default), lz4 or none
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
