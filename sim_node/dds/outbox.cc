#include "sim_node/dds/outbox.h"

#include <spdlog/spdlog.h>

namespace dsim {

bool Outbox::WaitForAcknowledgments(eprosima::fastdds::dds::DataWriter* w, int timeout_s,
                                    const char* topic) {
  return Ok(
      w ? w->wait_for_acknowledgments(eprosima::fastrtps::Duration_t(timeout_s, 0)) : Missing(),
      "wait_for_acknowledgments", topic);
}

bool Outbox::Ok(ReturnCode_t rc, const char* operation, const char* topic) {
  if (rc == ReturnCode_t::RETCODE_OK) return true;
  const std::string kind = std::string(operation) + "." + topic;
  if (failures_[kind]++ == 0) {
    spdlog::warn("{}: {} failed (return code {}); further failures are counted", who_, kind, rc());
  }
  return false;
}

}  // namespace dsim
