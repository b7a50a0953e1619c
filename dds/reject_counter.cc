#include "dds/reject_counter.h"

#include <spdlog/spdlog.h>

namespace dsim::dds {

void RejectCounter::Reject(const std::string& kind, const std::string& detail) {
  if (counts_[kind]++ > 0) return;
  if (detail.empty()) {
    spdlog::warn("{}: rejected {}; further ones are counted", who_, kind);
  } else {
    spdlog::warn("{}: rejected {} ({}); further ones are counted", who_, kind, detail);
  }
}

int64_t RejectCounter::count(const std::string& kind) const {
  const auto it = counts_.find(kind);
  return it == counts_.end() ? 0 : it->second;
}

int64_t RejectCounter::total() const {
  int64_t n = 0;
  for (const auto& [kind, k] : counts_) n += k;
  return n;
}

}  // namespace dsim::dds
