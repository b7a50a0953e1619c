#include "cli/topics_command.h"

#include <map>
#include <nlohmann/json.hpp>
#include <sstream>
#include <vector>

#include "idl/topics.h"

namespace dsim {
namespace {

std::vector<std::string> Words(const char* text) {
  std::vector<std::string> words;
  std::istringstream in(text);
  for (std::string w; in >> w;) words.push_back(w);
  return words;
}

}  // namespace

void RunTopics(const TopicsOptions& o, std::ostream& out) {
  if (!o.schema.empty()) {
    out << topics::Get(o.schema).schema_idl;
    return;
  }
  if (o.roles) {
    // Role -> topics, in the table's order; a role with none prints an empty list.
    std::map<std::string, std::pair<std::vector<std::string>, std::vector<std::string>>> roles;
    for (const auto& t : topics::All()) {
      for (const auto& r : Words(t.publishers)) roles[r].first.push_back(t.name);
      for (const auto& r : Words(t.subscribers)) roles[r].second.push_back(t.name);
    }
    for (const auto& [role, lists] : roles) {
      for (int k = 0; k < 2; ++k) {
        out << role << (k == 0 ? " publish" : " subscribe");
        for (const auto& t : k == 0 ? lists.first : lists.second) out << ' ' << t;
        out << '\n';
      }
    }
    return;
  }
  if (o.json) {
    nlohmann::json all = nlohmann::json::array();
    for (const auto& t : topics::All()) {
      all.push_back({{"name", t.name},
                     {"type", std::string("dsim::") + t.type},
                     {"qos_profile", t.qos_profile},
                     {"publishers", Words(t.publishers)},
                     {"subscribers", Words(t.subscribers)}});
    }
    out << all.dump() << '\n';
    return;
  }
  for (const auto& t : topics::All()) {
    out << t.name << "  dsim::" << t.type << "  " << t.qos_profile << "  writers: " << t.publishers
        << "  readers: " << t.subscribers << '\n';
  }
}

}  // namespace dsim
