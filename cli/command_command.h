#pragma once
// dsim command KIND ...: publishes one Command (the operator's tool) and waits until the
// running nodes have acknowledged it.
#include <array>
#include <string>
#include <vector>

#include "dds/participant.h"

namespace dsim {

struct CommandOptions {
  std::string kind;  // apply-force, delete-constraint, pause, resume, remove-object, add-object
  int object = 0;
  int constraint = -1;
  std::vector<double> force{0, 0, 0};
  std::vector<double> point{0, 0, 0};
  double duration_s = 0.1;
  int64_t step = 0;
  std::string scene;  // add-object: a scene file that describes the object (--object ID)
  int owner = 0;      // add-object: the node that simulates it (0: the lowest live node id)
  double timeout_s = 10;
  int domain = 0;
  std::string qos_file;
  dds::DiscoveryOptions discovery;
};

const std::vector<std::string>& CommandKinds();
int RunCommand(const CommandOptions& options);

}  // namespace dsim
