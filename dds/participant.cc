#include "dds/participant.h"

#include <fastrtps/utils/IPLocator.h>
#include <fastrtps/xmlparser/XMLProfileManager.h>
#include <unistd.h>

#include <cstdlib>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/log/Log.hpp>
#include <fastdds/dds/log/StdoutErrConsumer.hpp>
#include <filesystem>
#include <mutex>
#include <set>

#include "dds/fault_injection.h"

namespace dsim::dds {

using eprosima::fastdds::dds::DomainParticipantFactory;
using eprosima::fastrtps::types::ReturnCode_t;

namespace {
constexpr uint32_t kPeerParticipantIds =
    16;  // participants per host and domain reached via --peers
}  // namespace

void Check(ReturnCode_t rc, const std::string& what) {
  if (rc != ReturnCode_t::RETCODE_OK) {
    throw DdsError(what + " failed: DDS return code " + std::to_string(rc()));
  }
}

std::string ResolveQosFile(const std::string& path) {
  std::string chosen = path;
  if (chosen.empty()) {
    if (const char* env = std::getenv("DSIM_QOS_FILE"); env && *env) {
      chosen = env;
    } else if (std::filesystem::exists(DSIM_QOS_INSTALLED)) {
      chosen = DSIM_QOS_INSTALLED;
    } else {
      chosen = DSIM_QOS_SOURCE;
    }
  }
  if (!std::filesystem::exists(chosen))
    throw DdsError("QoS profiles file " + chosen + " does not exist");
  return chosen;
}

void ValidateDomain(int domain) {
  if (domain < 0 || domain > 232) {
    throw DdsError("--domain " + std::to_string(domain) +
                   " is out of range; DDS domain ids are 0..232");
  }
}

std::vector<std::string> ParsePeers(const std::string& text) {
  std::vector<std::string> out;
  size_t start = 0;
  while (start <= text.size() && !text.empty()) {
    const size_t comma = text.find(',', start);
    const std::string item =
        text.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
    if (!eprosima::fastrtps::rtps::IPLocator::isIPv4(item)) {
      throw DdsError("--peers: '" + item + "' is not an IPv4 address");
    }
    out.push_back(item);
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return out;
}

namespace {
constexpr const char* kIdentityFiles[] = {"cert.pem", "key.pem", "ca.pem", "governance.p7s",
                                          "permissions.p7s"};
}  // namespace

std::string IdentityDir(const std::string& security_dir, const std::string& role, int node_id) {
  const std::string name = node_id > 0 ? role + "_" + std::to_string(node_id) : role;
  const std::string dir = security_dir + "/" + name;
  for (const char* f : kIdentityFiles) {
    if (::access((dir + "/" + f).c_str(), R_OK) != 0) {
      throw DdsError("--security " + security_dir + ": no identity " + name + " (" + dir + "/" + f +
                     " missing; launch_scripts/make_certs.sh creates them)");
    }
  }
  return dir;
}

Participant::Participant(int domain, const std::string& name, const std::string& qos_file,
                         eprosima::fastdds::dds::DomainParticipantListener* listener,
                         const DiscoveryOptions& discovery, std::shared_ptr<FaultCounters> faults)
    : faults_(faults ? std::move(faults) : std::make_shared<FaultCounters>()) {
  ValidateDomain(domain);
  static std::once_flag log_once;
  std::call_once(log_once, [] {
    // Fast DDS logs to stdout by default; dsim's stdout is for data (JSON), logs go to stderr.
    using eprosima::fastdds::dds::Log;
    auto consumer = std::make_unique<eprosima::fastdds::dds::StdoutErrConsumer>();
    consumer->stderr_threshold(Log::Kind::Info);
    Log::ClearConsumers();
    Log::RegisterConsumer(std::move(consumer));
    // DSIM_DDS_LOG=warning|info shows more of Fast DDS's own log.
    const char* level = std::getenv("DSIM_DDS_LOG");
    const std::string l = level ? level : "";
    Log::SetVerbosity(l == "info"      ? Log::Kind::Info
                      : l == "warning" ? Log::Kind::Warning
                                       : Log::Kind::Error);
  });
  auto* factory = DomainParticipantFactory::get_instance();
  {
    static std::mutex mutex;
    static std::set<std::string> loaded;
    std::lock_guard<std::mutex> lock(mutex);
    if (!loaded.count(qos_file)) {
      if (factory->load_XML_profiles_file(qos_file) != ReturnCode_t::RETCODE_OK) {
        throw DdsError("cannot load QoS profiles from " + qos_file);
      }
      loaded.insert(qos_file);
    }
  }
  eprosima::fastdds::dds::DomainParticipantQos pqos;
  Check(factory->get_participant_qos_from_profile(qos::kParticipant, pqos),
        std::string("QoS profile ") + qos::kParticipant + " in " + qos_file);
  pqos.name(name);
  // Unicast initial peers: the metatraffic unicast ports of the first participants of each
  // peer host on this domain (RTPS port mapping).
  for (const auto& address : discovery.peers) {
    const auto& ports = pqos.wire_protocol().port;
    for (uint32_t id = 0; id < kPeerParticipantIds; ++id) {
      eprosima::fastrtps::rtps::Locator_t locator;
      eprosima::fastrtps::rtps::IPLocator::setIPv4(locator, address);
      locator.port = ports.getUnicastPort(static_cast<uint32_t>(domain), id);
      pqos.wire_protocol().builtin.initialPeersList.push_back(locator);
    }
  }
  if (!discovery.discovery_server.empty()) {
    // Fast DDS makes SIMPLE-discovery participants clients of the servers listed here.
    const auto colon = discovery.discovery_server.rfind(':');
    if (colon == std::string::npos ||
        !eprosima::fastrtps::rtps::IPLocator::isIPv4(discovery.discovery_server.substr(0, colon))) {
      throw DdsError("--discovery-server must be IP:PORT, got '" + discovery.discovery_server +
                     "'");
    }
    ::setenv("ROS_DISCOVERY_SERVER", discovery.discovery_server.c_str(), 1);
  }
  if (!discovery.identity_dir.empty()) {
    // Fast DDS's built-in security plugins (DDS Security 1.1): PKI-DH authentication against
    // the CA, access control by the signed governance and permissions, AES-GCM-GMAC crypto.
    const std::string d = "file://" + discovery.identity_dir + "/";
    auto& props = pqos.properties().properties();
    props.emplace_back("dds.sec.auth.plugin", "builtin.PKI-DH");
    props.emplace_back("dds.sec.auth.builtin.PKI-DH.identity_ca", d + "ca.pem");
    props.emplace_back("dds.sec.auth.builtin.PKI-DH.identity_certificate", d + "cert.pem");
    props.emplace_back("dds.sec.auth.builtin.PKI-DH.private_key", d + "key.pem");
    props.emplace_back("dds.sec.access.plugin", "builtin.Access-Permissions");
    props.emplace_back("dds.sec.access.builtin.Access-Permissions.permissions_ca", d + "ca.pem");
    props.emplace_back("dds.sec.access.builtin.Access-Permissions.governance",
                       d + "governance.p7s");
    props.emplace_back("dds.sec.access.builtin.Access-Permissions.permissions",
                       d + "permissions.p7s");
    props.emplace_back("dds.sec.crypto.plugin", "builtin.AES-GCM-GMAC");
  }
  const FaultInjection injection = FaultInjectionFromEnvironment();
  if (injection.active()) {
    // Every sample through the delaying UDP transport: no shared memory, no data sharing
    // (CreateWriter / CreateReader), no intra-process shortcut.
    static std::once_flag intraprocess_off;
    std::call_once(intraprocess_off, [] {
      eprosima::fastrtps::LibrarySettingsAttributes settings;
      settings.intraprocess_delivery = eprosima::fastrtps::INTRAPROCESS_OFF;
      eprosima::fastrtps::xmlparser::XMLProfileManager::library_settings(settings);
    });
    pqos.transport().use_builtin_transports = false;
    pqos.transport().user_transports = {MakeDelayTransport(injection, faults_)};
    injected_ = true;
  }
  // Owned from here on: a throw below deletes it (and whatever it contains) on the way out.
  participant_.reset(factory->create_participant(domain, pqos, listener,
                                                 eprosima::fastdds::dds::StatusMask::none()));
  if (!participant_)
    throw DdsError("creating the DDS participant on domain " + std::to_string(domain) + " failed");
  publisher_ = participant_->create_publisher(eprosima::fastdds::dds::PUBLISHER_QOS_DEFAULT);
  subscriber_ = participant_->create_subscriber(eprosima::fastdds::dds::SUBSCRIBER_QOS_DEFAULT);
  if (!publisher_ || !subscriber_) throw DdsError("creating the publisher or subscriber failed");
}

void ParticipantDeleter::operator()(eprosima::fastdds::dds::DomainParticipant* p) const {
  // Neither can fail for a participant this process created; a destructor cannot report it.
  p->delete_contained_entities();
  DomainParticipantFactory::get_instance()->delete_participant(p);
}

Participant::~Participant() = default;

eprosima::fastdds::dds::Topic* Participant::CreateTopic(const std::string& name,
                                                        eprosima::fastdds::dds::TypeSupport type) {
  Check(type.register_type(participant_.get()), "registering type " + type.get_type_name());
  auto* topic = participant_->create_topic(name, type.get_type_name(),
                                           eprosima::fastdds::dds::TOPIC_QOS_DEFAULT);
  if (!topic) throw DdsError("creating topic " + name + " failed");
  topics_[name] = topic;
  return topic;
}

std::shared_ptr<WriteCounters> Participant::Counters(
    std::shared_ptr<WriteCounters> counters) const {
  if (counters) return counters;
  return std::make_shared<WriteCounters>(participant_->get_qos().name().to_string());
}

eprosima::fastdds::dds::DataWriter* Participant::CreateWriter(
    eprosima::fastdds::dds::Topic* topic, const std::string& profile,
    eprosima::fastdds::dds::DataWriterListener* l) {
  eprosima::fastdds::dds::DataWriterQos qos = WriterQos(profile);
  if (injected_) qos.data_sharing().off();
  auto* w = publisher_->create_datawriter(topic, qos, l);
  if (!w)
    throw DdsError("creating a writer on " + topic->get_name() + " with QoS profile " + profile +
                   " failed");
  return w;
}

eprosima::fastdds::dds::DataWriterQos Participant::WriterQos(const std::string& profile) const {
  eprosima::fastdds::dds::DataWriterQos qos;
  Check(publisher_->get_datawriter_qos_from_profile(profile, qos),
        "reading QoS profile " + profile);
  return qos;
}

eprosima::fastdds::dds::DataWriter* Participant::CreateWriter(
    eprosima::fastdds::dds::Topic* topic, const eprosima::fastdds::dds::DataWriterQos& qos) {
  eprosima::fastdds::dds::DataWriterQos q = qos;
  if (injected_) q.data_sharing().off();
  auto* w = publisher_->create_datawriter(topic, q);
  if (!w) throw DdsError("creating a writer on " + topic->get_name() + " failed (QoS rejected)");
  return w;
}

eprosima::fastdds::dds::DataReader* Participant::CreateReader(
    eprosima::fastdds::dds::Topic* topic, const std::string& profile,
    eprosima::fastdds::dds::DataReaderListener* l) {
  eprosima::fastdds::dds::DataReaderQos qos = ReaderQos(profile);
  if (injected_) qos.data_sharing().off();
  auto* r = subscriber_->create_datareader(topic, qos, l);
  if (!r)
    throw DdsError("creating a reader on " + topic->get_name() + " with QoS profile " + profile +
                   " failed");
  return r;
}

eprosima::fastdds::dds::DataReaderQos Participant::ReaderQos(const std::string& profile) const {
  eprosima::fastdds::dds::DataReaderQos qos;
  Check(subscriber_->get_datareader_qos_from_profile(profile, qos),
        "reading QoS profile " + profile);
  return qos;
}

eprosima::fastdds::dds::DataReader* Participant::CreateReader(
    eprosima::fastdds::dds::Topic* topic, const eprosima::fastdds::dds::DataReaderQos& qos,
    eprosima::fastdds::dds::DataReaderListener* l) {
  eprosima::fastdds::dds::DataReaderQos q = qos;
  if (injected_) q.data_sharing().off();
  auto* r = subscriber_->create_datareader(topic, q, l);
  if (!r) throw DdsError("creating a reader on " + topic->get_name() + " failed (QoS rejected)");
  return r;
}

void Participant::DeleteReader(eprosima::fastdds::dds::DataReader* reader) {
  if (reader && subscriber_->delete_datareader(reader) != ReturnCode_t::RETCODE_OK)
    throw DdsError("deleting a reader on " + reader->get_topicdescription()->get_name() +
                   " failed");
}

}  // namespace dsim::dds
