// The participant seam: the entities it creates go with it, on every path out of its
// constructor as well.
#include "dds/participant.h"

#include <SensorSamplePubSubTypes.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <filesystem>
#include <fstream>
#include <string>

#include "idl/topics.h"

namespace dsim::dds {
namespace {

namespace fs = std::filesystem;
using eprosima::fastdds::dds::DomainParticipantFactory;

int Domain() { return 10 + static_cast<int>(::getpid() % 211); }

bool AnyParticipantOn(int domain) {
  return DomainParticipantFactory::get_instance()->lookup_participant(domain) != nullptr;
}

// An identity directory whose five files exist but hold no certificate: IdentityDir accepts
// it, the security plugins refuse it when the participant is created.
std::string BrokenIdentity() {
  const fs::path dir = fs::path(DSIM_BINARY_DIR) / "test_tmp" /
                       ("dds_broken_identity_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  for (const char* f : {"cert.pem", "key.pem", "ca.pem", "governance.p7s", "permissions.p7s"}) {
    std::ofstream(dir / f) << "not a certificate\n";
  }
  return dir.string();
}

TEST(Participant, OwnsItsDomainParticipantAndDeletesItWhenItGoes) {
  const int domain = Domain();
  ASSERT_FALSE(AnyParticipantOn(domain));
  {
    Participant p(domain, "dds_test.owner", ResolveQosFile(""));
    EXPECT_EQ(DomainParticipantFactory::get_instance()->lookup_participant(domain), p.get());
    p.CreateWriter(p.GetTopic<SensorSamplePubSubType>(topics::kSensorSample), qos::kSensorStream);
    p.CreateReader(p.GetTopic<SensorSamplePubSubType>(topics::kSensorSample), qos::kSensorStream);
  }
  EXPECT_FALSE(AnyParticipantOn(domain));
}

TEST(Participant, AConstructorThatThrowsLeavesNoEntityBehind) {
  const int domain = Domain();
  DiscoveryOptions d;
  d.identity_dir = BrokenIdentity();
  try {
    Participant p(domain, "dds_test.broken", ResolveQosFile(""), nullptr, d);
    FAIL() << "a participant with an identity that holds no certificate was created";
  } catch (const DdsError& e) {
    EXPECT_EQ(std::string(e.what()),
              "creating the DDS participant on domain " + std::to_string(domain) + " failed");
  }
  EXPECT_FALSE(AnyParticipantOn(domain));
  EXPECT_THROW(Participant(domain, "dds_test.bad_server", ResolveQosFile(""), nullptr,
                           {{}, "localhost:11811", ""}),
               DdsError);
  EXPECT_FALSE(AnyParticipantOn(domain));
  // And the domain is as it was: the next participant on it is created.
  Participant next(domain, "dds_test.next", ResolveQosFile(""));
  EXPECT_TRUE(AnyParticipantOn(domain));
}

TEST(Participant, RefusesWhatCannotWorkWithAMessageSayingWhy) {
  try {
    Participant p(233, "dds_test.domain", ResolveQosFile(""));
    FAIL();
  } catch (const DdsError& e) {
    EXPECT_EQ(std::string(e.what()), "--domain 233 is out of range; DDS domain ids are 0..232");
  }
  EXPECT_THROW(ResolveQosFile("/nonexistent/dsim_qos.xml"), DdsError);
  try {
    ParsePeers("10.0.0.1,10.0.0");
    FAIL();
  } catch (const DdsError& e) {
    EXPECT_EQ(std::string(e.what()), "--peers: '10.0.0' is not an IPv4 address");
  }
  EXPECT_EQ(ParsePeers("10.0.0.1,127.0.0.1"), (std::vector<std::string>{"10.0.0.1", "127.0.0.1"}));
}

}  // namespace
}  // namespace dsim::dds
