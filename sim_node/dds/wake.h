#pragma once
// The listener of a node's event readers (timings, ownership, commands, poses): it wakes the
// main loop when data or liveliness changes arrive and records the writers lost. Private to
// sim_node/dds: it includes Fast DDS.
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <mutex>
#include <vector>

namespace dsim {

// Wakes the main loop when data or liveliness changes arrive; records lost writers.
class WakeListener : public eprosima::fastdds::dds::DataReaderListener {
 public:
  void on_data_available(eprosima::fastdds::dds::DataReader*) override { Notify(); }
  void on_liveliness_changed(eprosima::fastdds::dds::DataReader*,
                             const eprosima::fastdds::dds::LivelinessChangedStatus& s) override {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      if (s.not_alive_count_change > 0) lost_.push_back(s.last_publication_handle);
    }
    Notify();
  }
  void on_subscription_matched(
      eprosima::fastdds::dds::DataReader*,
      const eprosima::fastdds::dds::SubscriptionMatchedStatus& s) override {
    if (s.current_count_change < 0) {
      std::lock_guard<std::mutex> lock(mutex_);
      lost_.push_back(s.last_publication_handle);
    }
    Notify();
  }
  // Cheap when the main loop is busy: only a waiting loop is woken (a notify per sample of
  // hundreds of objects per step would cost milliseconds).
  void Notify() {
    dirty_.store(true);
    if (waiting_.load()) {
      std::lock_guard<std::mutex> lock(mutex_);
      cv_.notify_all();
    }
  }
  void WaitFor(double seconds) {
    std::unique_lock<std::mutex> lock(mutex_);
    waiting_.store(true);
    cv_.wait_for(lock, std::chrono::duration<double>(seconds), [&] { return dirty_.load(); });
    waiting_.store(false);
    dirty_.store(false);
  }
  std::vector<eprosima::fastdds::dds::InstanceHandle_t> TakeLost() {
    std::lock_guard<std::mutex> lock(mutex_);
    std::vector<eprosima::fastdds::dds::InstanceHandle_t> out;
    out.swap(lost_);
    return out;
  }

 private:
  std::mutex mutex_;
  std::condition_variable cv_;
  std::atomic<bool> dirty_{false}, waiting_{false};
  std::vector<eprosima::fastdds::dds::InstanceHandle_t> lost_;
};

}  // namespace dsim
