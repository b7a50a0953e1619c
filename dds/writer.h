#pragma once
// Writer<T>: the one checked, counted write of every process, beside the Participant that
// creates it (Participant::CreateWriter<PubSubType>). Each call (write, dispose, unregister,
// waiting for acknowledgments) has its DDS return code checked here; a failure is counted by
// kind ("write.ModalState", "unregister.ModalState", "wait_for_acknowledgments.Ownership",
// ...) and logged the first time of its kind, never thrown: in a hot loop a sample that could
// not be written is counted, and the protocol recovers as from a lost one. Samples written
// and their bytes (CDR size plus the 4-byte encapsulation header) are counted per topic, into
// WriteCounters that a process reads for its metrics and summaries.
//
// Include only from .cc files: it includes Fast DDS.
#include <fastrtps/types/TypesBase.h>

#include <atomic>
#include <cstdint>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <utility>

namespace dsim::dds {

// What the writers given one WriteCounters wrote and failed to write. A process shares one
// among its writers (a sim_node keeps its counts across the participants it has, joining
// anew after a freeze). Thread-safe: writers of different threads may share one; a write
// costs two relaxed atomic additions, a failure takes a lock.
class WriteCounters {
 public:
  // `who` starts the log line of a first failure ("sim_node 3").
  explicit WriteCounters(std::string who) : who_(std::move(who)) {}
  WriteCounters(const WriteCounters&) = delete;
  WriteCounters& operator=(const WriteCounters&) = delete;

  // One topic's counts: samples written and their bytes.
  struct Topic {
    std::atomic<uint64_t> samples{0};
    std::atomic<uint64_t> bytes{0};
  };

  // Totals over every topic.
  uint64_t samples() const;
  uint64_t bytes() const;
  // Samples written by topic (topics with a writer, none written included).
  std::map<std::string, uint64_t> samples_by_topic() const;
  // Failures by "<operation>.<topic>"; empty when every call succeeded.
  std::map<std::string, int64_t> failures() const;
  // All failures, every kind.
  int64_t failed() const { return failed_.load(std::memory_order_relaxed); }

  // The counts of `topic` (created on first use; the address stays valid as long as this).
  Topic* ForTopic(const std::string& topic);
  // True if rc is OK; otherwise counts the failure of `operation` on `topic`, and logs the
  // first of its kind.
  bool Ok(eprosima::fastrtps::types::ReturnCode_t rc, const char* operation,
          const std::string& topic);

 private:
  const std::string who_;
  mutable std::mutex mu_;
  std::map<std::string, Topic> topics_;
  std::map<std::string, int64_t> failures_;
  std::atomic<int64_t> failed_{0};
};

// A DataWriter of samples of T (a generated IDL type) with every call checked and counted.
// A handle: the DataWriter belongs to the Participant that created it, and a Writer must not
// be used after that participant is gone (its counters may: they are shared) unless Reset()
// detached it first. A Writer without a DataWriter (default-constructed, or Reset()) fails
// every call with RETCODE_ALREADY_DELETED, counted where it has counters.
template <class T>
class Writer {
 public:
  Writer() = default;
  Writer(eprosima::fastdds::dds::DataWriter* w, std::shared_ptr<WriteCounters> counters)
      : w_(w),
        topic_(w ? w->get_topic()->get_name() : "none"),
        counters_(std::move(counters)),
        counts_(counters_ ? counters_->ForTopic(topic_) : nullptr) {}

  // Drops the DataWriter (before its participant goes) and keeps the topic and the counters:
  // later calls fail, counted.
  void Reset() { w_ = nullptr; }

  explicit operator bool() const { return w_ != nullptr; }
  // The DataWriter, for its statuses (matched readers, ...); null without one.
  eprosima::fastdds::dds::DataWriter* get() const { return w_; }
  const std::string& topic() const { return topic_; }
  // Null for a default-constructed Writer.
  const WriteCounters* counters() const { return counters_.get(); }

  // Writes `sample`; false (counted) if it was not written.
  bool Write(const T& sample) {
    // DataWriter::write(void*) answers a bool (false: not written, e.g. the history is full);
    // it does not change the sample.
    const ReturnCode_t rc = !w_                                  ? Missing()
                            : w_->write(const_cast<T*>(&sample)) ? ReturnCode_t::RETCODE_OK
                                                                 : ReturnCode_t::RETCODE_ERROR;
    if (!Ok(rc, "write")) return false;
    counts_->samples.fetch_add(1, std::memory_order_relaxed);
    counts_->bytes.fetch_add(4 + T::getCdrSerializedSize(sample), std::memory_order_relaxed);
    return true;
  }
  // Disposes the instance of `sample` (e.g. an object removed from the world).
  bool Dispose(const T& sample) {
    return Ok(
        w_ ? w_->dispose(const_cast<T*>(&sample), eprosima::fastdds::dds::HANDLE_NIL) : Missing(),
        "dispose");
  }
  // Unregisters the instance of `sample` (e.g. an object this process no longer publishes).
  bool Unregister(const T& sample) {
    return Ok(
        w_ ? w_->unregister_instance(const_cast<T*>(&sample), eprosima::fastdds::dds::HANDLE_NIL)
           : Missing(),
        "unregister");
  }
  // Waits up to `timeout_s` for every matched reliable reader to acknowledge the samples
  // written (a time-out is counted: readers that leave meanwhile never acknowledge).
  bool WaitForAcknowledgments(double timeout_s) {
    return Ok(
        w_ ? w_->wait_for_acknowledgments(eprosima::fastrtps::Duration_t(timeout_s)) : Missing(),
        "wait_for_acknowledgments");
  }

 private:
  using ReturnCode_t = eprosima::fastrtps::types::ReturnCode_t;
  static ReturnCode_t Missing() { return ReturnCode_t::RETCODE_ALREADY_DELETED; }
  bool Ok(ReturnCode_t rc, const char* operation) {
    if (rc == ReturnCode_t::RETCODE_OK) return true;
    if (counters_) counters_->Ok(rc, operation, topic_);
    return false;
  }

  eprosima::fastdds::dds::DataWriter* w_ = nullptr;
  std::string topic_ = "none";
  std::shared_ptr<WriteCounters> counters_;
  WriteCounters::Topic* counts_ = nullptr;  // in *counters_
};

}  // namespace dsim::dds
