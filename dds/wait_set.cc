#include "dds/wait_set.h"

#include <chrono>

namespace dsim::dds {

void DataAvailable::on_data_available(eprosima::fastdds::dds::DataReader*) {
  {
    std::lock_guard<std::mutex> l(m_);
    ready_ = true;
  }
  cv_.notify_all();
}

bool DataAvailable::Wait(double timeout_s) {
  std::unique_lock<std::mutex> l(m_);
  const bool ready =
      cv_.wait_for(l, std::chrono::duration<double>(timeout_s), [&] { return ready_; });
  ready_ = false;
  return ready;
}

}  // namespace dsim::dds
