#pragma once
// Outbox: every sample a node publishes goes through here. It writes, disposes or unregisters
// on the node's writers, checks each return code, counts the bytes sent (CDR size plus the
// 4-byte encapsulation header, of the samples written) and counts the failures by kind
// ("write.ModalState", "unregister.ModalState", "wait_for_acknowledgments.Ownership", ...) for
// the metrics summary. A failure is logged once per kind and never thrown: in the step loop a
// sample that could not be written is counted, and the protocol recovers as from a lost one
// (the next state, the peers' time-outs).
//
// Private to sim_node/dds: it includes Fast DDS.
#include <fastrtps/types/TypesBase.h>

#include <cstdint>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <map>
#include <string>

namespace dsim {

class Outbox {
 public:
  // `who` starts the log line of a first failure ("sim_node 3").
  explicit Outbox(std::string who) : who_(std::move(who)) {}

  // Writes `sample` (a generated IDL type T) on w; `topic` names it in the counts.
  template <class T>
  bool Write(eprosima::fastdds::dds::DataWriter* w, T& sample, const char* topic) {
    // DataWriter::write(void*) answers a bool (false: not written, e.g. the history is full).
    const ReturnCode_t rc = !w                  ? Missing()
                            : w->write(&sample) ? ReturnCode_t::RETCODE_OK
                                                : ReturnCode_t::RETCODE_ERROR;
    if (!Ok(rc, "write", topic)) return false;
    bytes_sent_ += 4 + T::getCdrSerializedSize(sample);
    return true;
  }
  // Disposes the instance of `sample` (an object removed from the world).
  template <class T>
  bool Dispose(eprosima::fastdds::dds::DataWriter* w, T& sample, const char* topic) {
    return Ok(w ? w->dispose(&sample, eprosima::fastdds::dds::HANDLE_NIL) : Missing(), "dispose",
              topic);
  }
  // Unregisters the instance of `sample` (an object this node no longer publishes).
  template <class T>
  bool Unregister(eprosima::fastdds::dds::DataWriter* w, T& sample, const char* topic) {
    return Ok(w ? w->unregister_instance(&sample, eprosima::fastdds::dds::HANDLE_NIL) : Missing(),
              "unregister", topic);
  }
  // Waits up to `timeout_s` for every matched reliable reader to acknowledge w's samples (a
  // time-out is counted: readers that leave meanwhile never acknowledge).
  bool WaitForAcknowledgments(eprosima::fastdds::dds::DataWriter* w, int timeout_s,
                              const char* topic);

  uint64_t bytes_sent() const { return bytes_sent_; }
  // Failures by "<operation>.<topic>"; empty when every call succeeded.
  const std::map<std::string, int64_t>& failures() const { return failures_; }

 private:
  using ReturnCode_t = eprosima::fastrtps::types::ReturnCode_t;
  static ReturnCode_t Missing() { return ReturnCode_t::RETCODE_ALREADY_DELETED; }
  bool Ok(ReturnCode_t rc, const char* operation, const char* topic);

  std::string who_;
  uint64_t bytes_sent_ = 0;
  std::map<std::string, int64_t> failures_;
};

}  // namespace dsim
