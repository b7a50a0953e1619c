#pragma once
// Waiting for samples without polling: a reader listener that only wakes the loop that reads
// (on_data_available does no work in Fast DDS's receive thread; the loop calls Wait and then
// takes the samples itself, in its own thread). One DataAvailable may serve several readers.
// It must outlive every reader it is attached to: declare it before the Participant.
// A sample that comes while the loop is busy only sets a flag: the condition variable is
// notified only while the loop waits (a notify per sample of hundreds per step would cost
// milliseconds), and the flag makes the next Wait return at once.
#include <atomic>
#include <condition_variable>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <mutex>

namespace dsim::dds {

class DataAvailable : public eprosima::fastdds::dds::DataReaderListener {
 public:
  void on_data_available(eprosima::fastdds::dds::DataReader*) override { Notify(); }
  // Wakes the loop (for a derived listener's other events too).
  void Notify();
  // Returns as soon as data arrived since the last call (at once if it already had), or after
  // timeout_s. Returns whether data arrived.
  bool Wait(double timeout_s);

 private:
  std::mutex m_;
  std::condition_variable cv_;
  std::atomic<bool> ready_{false}, waiting_{false};
};

}  // namespace dsim::dds
