#include "dds/wait_set.h"

#include <chrono>

namespace dsim::dds {

// Both flags are sequentially consistent: either Notify sees the loop waiting and notifies it
// under the lock, or the loop's check of ready_, after it set waiting_, sees the sample.
void DataAvailable::Notify() {
  ready_.store(true);
  if (waiting_.load()) {
    std::lock_guard<std::mutex> l(m_);
    cv_.notify_all();
  }
}

bool DataAvailable::Wait(double timeout_s) {
  std::unique_lock<std::mutex> l(m_);
  waiting_.store(true);
  const bool ready =
      cv_.wait_for(l, std::chrono::duration<double>(timeout_s), [&] { return ready_.load(); });
  waiting_.store(false);
  ready_.store(false);
  return ready;
}

}  // namespace dsim::dds
