#pragma once
// dsim echo TOPIC [--count N] [--timeout S]: subscribes to a topic and prints its samples as
// JSON lines on stdout (late joiners get the transient-local history at once).
#include <atomic>
#include <string>
#include <vector>

#include "dds/participant.h"

namespace dsim {

struct EchoOptions {
  std::string topic;
  int64_t count = 0;     // stop after this many samples (0: until stopped)
  double timeout_s = 0;  // give up after this long (0: never); exit 1 if --count not reached
  int domain = 0;
  std::string qos_file;
  dds::DiscoveryOptions discovery;
};

const std::vector<std::string>& EchoTopics();
int RunEcho(const EchoOptions& options, const std::atomic<bool>& stop);

}  // namespace dsim
