#include "dds/writer.h"

#include <spdlog/spdlog.h>

namespace dsim::dds {

uint64_t WriteCounters::samples() const {
  std::lock_guard<std::mutex> lock(mu_);
  uint64_t n = 0;
  for (const auto& [name, t] : topics_) n += t.samples.load(std::memory_order_relaxed);
  return n;
}

uint64_t WriteCounters::bytes() const {
  std::lock_guard<std::mutex> lock(mu_);
  uint64_t n = 0;
  for (const auto& [name, t] : topics_) n += t.bytes.load(std::memory_order_relaxed);
  return n;
}

std::map<std::string, uint64_t> WriteCounters::samples_by_topic() const {
  std::lock_guard<std::mutex> lock(mu_);
  std::map<std::string, uint64_t> out;
  for (const auto& [name, t] : topics_) out[name] = t.samples.load(std::memory_order_relaxed);
  return out;
}

std::map<std::string, int64_t> WriteCounters::failures() const {
  std::lock_guard<std::mutex> lock(mu_);
  return failures_;
}

WriteCounters::Topic* WriteCounters::ForTopic(const std::string& topic) {
  std::lock_guard<std::mutex> lock(mu_);
  return &topics_[topic];  // std::map: the address outlives later insertions
}

bool WriteCounters::Ok(eprosima::fastrtps::types::ReturnCode_t rc, const char* operation,
                       const std::string& topic) {
  if (rc == eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK) return true;
  failed_.fetch_add(1, std::memory_order_relaxed);
  const std::string kind = std::string(operation) + "." + topic;
  bool first = false;
  {
    std::lock_guard<std::mutex> lock(mu_);
    first = failures_[kind]++ == 0;
  }
  if (first) {
    spdlog::warn("{}: {} failed (return code {}); further failures are counted", who_, kind, rc());
  }
  return false;
}

}  // namespace dsim::dds
