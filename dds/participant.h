#pragma once
// The one seam between dsim and Fast DDS (as rclcpp's throw_from_rcl_error): a participant
// that owns every entity it creates (RAII), QoS taken from the XML profiles by intent name,
// and every null entity or failed return code turned into a DdsError with what failed.
// Include only from .cc files: Fast DDS headers stay out of the physics and hot headers.
#include <fastcdr/exceptions/Exception.h>

#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantListener.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/DataWriterListener.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>
#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "dds/discovery_options.h"
#include "dds/fault_injection.h"
#include "dds/wait_set.h"
#include "dds/writer.h"

namespace dsim::dds {

class DdsError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Throws DdsError("<what> failed: <code>") unless rc is OK.
void Check(eprosima::fastrtps::types::ReturnCode_t rc, const std::string& what);

// QoS profile names (idl/dsim_qos.xml), by intent.
namespace qos {
inline constexpr const char* kParticipant = "dsim.participant";
inline constexpr const char* kStateStream = "dsim.state_stream";  // ObjectSpec, ModalState
inline constexpr const char* kStateLive =
    "dsim.state_live";  // a ModalState reader of the live stream
inline constexpr const char* kStateBatch = "dsim.state_batch";  // ModalStateBatch
inline constexpr const char* kNodeTiming = "dsim.node_timing";
inline constexpr const char* kSensorStream = "dsim.sensor_stream";  // SensorSample, PredictedPose
inline constexpr const char* kEventLog = "dsim.event_log";          // Ownership
inline constexpr const char* kCommand = "dsim.command";
}  // namespace qos

// The profiles file to use: `path` if given, else $DSIM_QOS_FILE, else the installed file,
// else the source tree's. Throws DdsError if the chosen file does not exist.
std::string ResolveQosFile(const std::string& path);

// Valid DDS domain ids for the default port mapping: 0..232.
void ValidateDomain(int domain);

// The identity of a process of `role` under a --security directory: DIR/<role>_<node_id>/
// when node_id > 0, else DIR/<role>/. Throws DdsError naming what is missing.
std::string IdentityDir(const std::string& security_dir, const std::string& role, int node_id);

// Parses "10.0.0.1,10.0.0.2"; throws DdsError naming a bad address.
std::vector<std::string> ParsePeers(const std::string& text);

// The type support fastddsgen generates catches only a payload that is too short: one with a
// bad encapsulation header (or any other decoding error) throws out of the DataReader into the
// process. Every topic is registered through this guard, which turns any decoding error into
// a refused sample (found by test/fuzz/fuzz_wire).
template <class PubSubType>
class GuardedType : public PubSubType {
 public:
  bool deserialize(eprosima::fastrtps::rtps::SerializedPayload_t* payload, void* data) override {
    try {
      return PubSubType::deserialize(payload, data);
    } catch (const eprosima::fastcdr::exception::Exception&) {
      return false;
    }
  }
};

// Owns a DomainParticipant and everything it contains: deletes its contained entities, then
// the participant itself.
struct ParticipantDeleter {
  void operator()(eprosima::fastdds::dds::DomainParticipant* p) const;
};

class Participant {
 public:
  // Loads the profiles (once per file per process) and creates the participant on `domain`
  // with the participant profile; `name` identifies it to peers (e.g. "sim_node.2").
  // With fault injection on (DSIM_INJECT_DELAY / DSIM_INJECT_LOSS) its transport counts what
  // it delayed and dropped into `faults`: pass one FaultCounters to every participant of one
  // node (a node that joins anew gets a new participant), or none for counters of this
  // participant alone. Throws DdsError naming what failed; a throw leaves no DDS entity behind.
  Participant(int domain, const std::string& name, const std::string& qos_file,
              eprosima::fastdds::dds::DomainParticipantListener* listener = nullptr,
              const DiscoveryOptions& discovery = {},
              std::shared_ptr<FaultCounters> faults = nullptr);
  ~Participant();
  Participant(const Participant&) = delete;
  Participant& operator=(const Participant&) = delete;

  eprosima::fastdds::dds::DomainParticipant* get() const { return participant_.get(); }

  // The messages this participant's transport delayed and dropped (zero without injection),
  // with those of every other participant sharing its counters.
  const FaultCounters& faults() const { return *faults_; }

  // The topic `name` of type T (a fastddsgen PubSubType), created on first use.
  template <class PubSubType>
  eprosima::fastdds::dds::Topic* GetTopic(const std::string& name) {
    auto it = topics_.find(name);
    if (it != topics_.end()) return it->second;
    eprosima::fastdds::dds::TypeSupport type(new GuardedType<PubSubType>());
    return CreateTopic(name, type);
  }

  // A checked, counted writer (dds/writer.h) of the topic `name` of PubSubType's samples,
  // with the QoS of `profile`. Its counts go to `counters`, shared with other writers (a
  // process's, for its metrics), or, without, to counters of its own named after this
  // participant. Throws DdsError naming what failed.
  template <class PubSubType>
  Writer<typename PubSubType::type> CreateWriter(
      const std::string& name, const std::string& profile,
      std::shared_ptr<WriteCounters> counters = nullptr,
      eprosima::fastdds::dds::DataWriterListener* l = nullptr) {
    return {CreateWriter(GetTopic<PubSubType>(name), profile, l), Counters(std::move(counters))};
  }
  // The same with QoS adjusted from a profile's (WriterQos).
  template <class PubSubType>
  Writer<typename PubSubType::type> CreateWriter(
      const std::string& name, const eprosima::fastdds::dds::DataWriterQos& qos,
      std::shared_ptr<WriteCounters> counters = nullptr) {
    return {CreateWriter(GetTopic<PubSubType>(name), qos), Counters(std::move(counters))};
  }

  // The raw DataWriter, unchecked and uncounted. Processes write through a Writer<T>.
  eprosima::fastdds::dds::DataWriter* CreateWriter(
      eprosima::fastdds::dds::Topic* topic, const std::string& profile,
      eprosima::fastdds::dds::DataWriterListener* l = nullptr);
  // A profile's writer QoS, to adjust before CreateWriter(topic, qos).
  eprosima::fastdds::dds::DataWriterQos WriterQos(const std::string& profile) const;
  eprosima::fastdds::dds::DataWriter* CreateWriter(
      eprosima::fastdds::dds::Topic* topic, const eprosima::fastdds::dds::DataWriterQos& qos);
  eprosima::fastdds::dds::DataReader* CreateReader(
      eprosima::fastdds::dds::Topic* topic, const std::string& profile,
      eprosima::fastdds::dds::DataReaderListener* l = nullptr);
  // A profile's reader QoS, to adjust before CreateReader(topic, qos).
  eprosima::fastdds::dds::DataReaderQos ReaderQos(const std::string& profile) const;
  eprosima::fastdds::dds::DataReader* CreateReader(
      eprosima::fastdds::dds::Topic* topic, const eprosima::fastdds::dds::DataReaderQos& qos,
      eprosima::fastdds::dds::DataReaderListener* l = nullptr);
  // Deletes a reader made by CreateReader (its unread samples are lost).
  void DeleteReader(eprosima::fastdds::dds::DataReader* reader);

 private:
  eprosima::fastdds::dds::Topic* CreateTopic(const std::string& name,
                                             eprosima::fastdds::dds::TypeSupport type);
  // `counters`, or new ones named after this participant.
  std::shared_ptr<WriteCounters> Counters(std::shared_ptr<WriteCounters> counters) const;

  std::shared_ptr<FaultCounters> faults_;
  std::unique_ptr<eprosima::fastdds::dds::DomainParticipant, ParticipantDeleter> participant_;
  // Contained in participant_ (deleted with it).
  eprosima::fastdds::dds::Publisher* publisher_ = nullptr;
  eprosima::fastdds::dds::Subscriber* subscriber_ = nullptr;
  std::map<std::string, eprosima::fastdds::dds::Topic*> topics_;
  bool injected_ = false;  // fault injection (DSIM_INJECT_DELAY) is on: no data sharing
};

}  // namespace dsim::dds
