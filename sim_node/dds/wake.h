#pragma once
// The listener of a node's event readers (timings, ownership, commands, poses): it wakes the
// main loop when data or liveliness changes arrive (dds::DataAvailable: only a waiting loop is
// notified) and records the writers lost. Private to sim_node/dds: it includes Fast DDS.
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <mutex>
#include <vector>

#include "dds/wait_set.h"

namespace dsim {

class WakeListener : public dds::DataAvailable {
 public:
  void on_liveliness_changed(eprosima::fastdds::dds::DataReader*,
                             const eprosima::fastdds::dds::LivelinessChangedStatus& s) override {
    {
      std::lock_guard<std::mutex> lock(lost_mutex_);
      if (s.not_alive_count_change > 0) lost_.push_back(s.last_publication_handle);
    }
    Notify();
  }
  void on_subscription_matched(
      eprosima::fastdds::dds::DataReader*,
      const eprosima::fastdds::dds::SubscriptionMatchedStatus& s) override {
    if (s.current_count_change < 0) {
      std::lock_guard<std::mutex> lock(lost_mutex_);
      lost_.push_back(s.last_publication_handle);
    }
    Notify();
  }
  std::vector<eprosima::fastdds::dds::InstanceHandle_t> TakeLost() {
    std::lock_guard<std::mutex> lock(lost_mutex_);
    std::vector<eprosima::fastdds::dds::InstanceHandle_t> out;
    out.swap(lost_);
    return out;
  }

 private:
  std::mutex lost_mutex_;
  std::vector<eprosima::fastdds::dds::InstanceHandle_t> lost_;
};

}  // namespace dsim
