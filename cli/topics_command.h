// dsim topics: the topic table of idl/topics.h, for people and for scripts.
//   dsim topics [--json]          one line per topic: name, type, QoS profile, writers, readers
//   dsim topics --schema NAME     the topic's IDL schema, flattened into one text
//   dsim topics --roles           per role of launch_scripts/make_certs.sh: the topics it
//                                 publishes and subscribes to ("ROLE publish|subscribe T ..")
#pragma once

#include <ostream>
#include <string>

namespace dsim {

struct TopicsOptions {
  bool json = false;
  bool roles = false;
  std::string schema;  // a topic name: print its schema
};

// Writes the table to `out`; throws std::invalid_argument for an unknown --schema topic.
void RunTopics(const TopicsOptions& o, std::ostream& out);

}  // namespace dsim
