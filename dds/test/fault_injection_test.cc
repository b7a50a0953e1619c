#include "dds/fault_injection.h"

#include <SensorSamplePubSubTypes.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cstdint>
#include <cstdlib>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <string>
#include <thread>
#include <vector>

#include "dds/participant.h"
#include "idl/topics.h"

namespace dsim::dds {
namespace {

// An RTPS message: the 20-byte header, an INFO_TS submessage, then a DATA submessage whose
// writer entity id ends in `writer_kind`.
std::vector<uint8_t> Message(uint8_t submessage, uint8_t writer_kind) {
  std::vector<uint8_t> m = {'R', 'T', 'P', 'S', 2, 3, 1, 15};
  m.resize(20, 0);
  const std::vector<uint8_t> info_ts = {0x09, 0x01, 8, 0, 1, 2, 3, 4, 5, 6, 7, 8};
  m.insert(m.end(), info_ts.begin(), info_ts.end());
  std::vector<uint8_t> data = {submessage, 0x01, 24, 0,  // header, little endian, 24 bytes
                               0,          0,    16, 0,  // extraFlags, octetsToInlineQos
                               0,          0,    0,  0,  // readerId
                               0,          0,    1,  writer_kind,  // writerId
                               0,          0,    0,  0,
                               1,          0,    0,  0,   // sequence number
                               0,          0,    0,  0};  // (payload)
  m.insert(m.end(), data.begin(), data.end());
  return m;
}

TEST(FaultInjection, DataOfUserWritersIsDataAndDiscoveryIsNot) {
  for (uint8_t sub : {uint8_t{0x15}, uint8_t{0x16}}) {  // DATA, DATA_FRAG
    auto user = Message(sub, 0x02);                     // a user writer with a key
    EXPECT_TRUE(CarriesData(user.data(), static_cast<uint32_t>(user.size())));
    auto unkeyed = Message(sub, 0x03);
    EXPECT_TRUE(CarriesData(unkeyed.data(), static_cast<uint32_t>(unkeyed.size())));
    auto spdp = Message(sub, 0xc2);  // built-in participant / endpoint discovery writers
    EXPECT_FALSE(CarriesData(spdp.data(), static_cast<uint32_t>(spdp.size())));
  }
  auto heartbeat = Message(0x07, 0x02);  // not a DATA submessage
  EXPECT_FALSE(CarriesData(heartbeat.data(), static_cast<uint32_t>(heartbeat.size())));
  auto cut = Message(0x15, 0x02);
  cut.resize(20 + 12 + 10);  // cut inside the submessage's ids
  EXPECT_FALSE(CarriesData(cut.data(), static_cast<uint32_t>(cut.size())));
}

TEST(FaultInjection, ParsesTheEnvironmentFormatsAndRefusesOthers) {
  const FaultInjection f = ParseFaultInjection("2,1", "10");
  EXPECT_DOUBLE_EQ(f.delay_mean_s, 0.002);
  EXPECT_DOUBLE_EQ(f.delay_jitter_s, 0.001);
  EXPECT_DOUBLE_EQ(f.loss, 0.10);
  EXPECT_TRUE(f.active());
  EXPECT_FALSE(ParseFaultInjection("", "").active());
  EXPECT_THROW(ParseFaultInjection("", "100"), DdsError);
  EXPECT_THROW(ParseFaultInjection("", "ten"), DdsError);
  EXPECT_THROW(ParseFaultInjection("2;1", ""), DdsError);
}

int Domain() { return 10 + static_cast<int>(::getpid() % 211); }

// Sets an environment variable while it lives.
class ScopedEnv {
 public:
  ScopedEnv(const char* name, const char* value) : name_(name) { ::setenv(name, value, 1); }
  ~ScopedEnv() { ::unsetenv(name_); }

 private:
  const char* name_;
};

class CountSamples : public eprosima::fastdds::dds::DataReaderListener {
 public:
  void on_data_available(eprosima::fastdds::dds::DataReader* reader) override {
    SensorSample s;
    eprosima::fastdds::dds::SampleInfo info;
    while (reader->take_next_sample(&s, &info) ==
           eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK) {
      if (info.valid_data) ++received;
    }
  }
  std::atomic<uint64_t> received{0};
};

template <class Condition>
bool WaitFor(Condition done, double timeout_s) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  while (!done()) {
    if (std::chrono::steady_clock::now() > deadline) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return true;
}

// Two participants in one process, as two nodes in one test binary: each counts what its
// own transport delayed and dropped. Only the writer's participant sends data of a topic, so
// it alone drops; both delay (discovery, heartbeats, acknowledgements all go through the
// delay queue).
TEST(FaultInjection, EachParticipantCountsWhatItsOwnTransportDelayedAndDropped) {
  ScopedEnv delay("DSIM_INJECT_DELAY", "1,1");
  ScopedEnv loss("DSIM_INJECT_LOSS", "50");
  const uint64_t process_delayed = DelayedMessages(), process_dropped = DroppedMessages();
  constexpr int kSamples = 200;
  CountSamples counter;  // outlives the participant whose reader calls it
  uint64_t writer_dropped = 0;
  {
    Participant writer_side(Domain(), "dds_test.writer", ResolveQosFile(""));
    Participant reader_side(Domain(), "dds_test.reader", ResolveQosFile(""));
    auto* w = writer_side.CreateWriter(
        writer_side.GetTopic<SensorSamplePubSubType>(topics::kSensorSample), qos::kSensorStream);
    auto* r = reader_side.CreateReader(
        reader_side.GetTopic<SensorSamplePubSubType>(topics::kSensorSample), qos::kSensorStream,
        &counter);
    ASSERT_TRUE(WaitFor(
        [&] {  // both ways: a reader drops the data of a writer it has not matched yet
          eprosima::fastdds::dds::PublicationMatchedStatus pub;
          eprosima::fastdds::dds::SubscriptionMatchedStatus sub;
          w->get_publication_matched_status(pub);
          r->get_subscription_matched_status(sub);
          return pub.current_count == 1 && sub.current_count == 1;
        },
        10));
    SensorSample s;
    s.sensor_id(1);
    for (int k = 1; k <= kSamples; ++k) {
      s.sample_number(static_cast<uint64_t>(k));
      s.t_ns(k);
      w->write(&s);
    }
    // Publishing is synchronous (dsim.sensor_stream): every drop has happened by now. A
    // sample goes out once per locator of the reader, so it is lost only where every copy
    // is dropped; with 50 % loss some copies of some of 200 samples arrive.
    writer_dropped = writer_side.faults().dropped;
    EXPECT_EQ(reader_side.faults().dropped, 0u);
    EXPECT_GT(writer_dropped,
              0u);  // 50 % of 200 or more messages: none dropped has a chance of 2^-200
    EXPECT_TRUE(WaitFor([&] { return counter.received > 0; }, 10));
    EXPECT_LE(counter.received, static_cast<uint64_t>(kSamples));
    EXPECT_GT(writer_side.faults().delayed, 0u);
    EXPECT_GT(reader_side.faults().delayed, 0u);
    // The process totals are the sum over its participants.
    EXPECT_EQ(DroppedMessages() - process_dropped, writer_dropped);
  }
  EXPECT_GT(DelayedMessages() - process_delayed, 0u);
}

// The participants of one node share one set of counters (a node that joins anew gets a new
// participant and keeps counting).
TEST(FaultInjection, ParticipantsGivenOneCountersCountTogether) {
  ScopedEnv delay("DSIM_INJECT_DELAY", "1,0");
  auto node = std::make_shared<FaultCounters>();
  uint64_t first = 0;
  {
    Participant p(Domain(), "dds_test.first", ResolveQosFile(""), nullptr, {}, node);
    EXPECT_EQ(&p.faults(), node.get());
    // Its participant announcements go through the delay queue.
    ASSERT_TRUE(WaitFor([&] { return node->delayed > 0; }, 10));
    first = node->delayed;
  }
  Participant again(Domain(), "dds_test.again", ResolveQosFile(""), nullptr, {}, node);
  ASSERT_TRUE(WaitFor([&] { return node->delayed > first; }, 10));
  Participant own(Domain(), "dds_test.own", ResolveQosFile(""));
  EXPECT_NE(&own.faults(), node.get());
}

}  // namespace
}  // namespace dsim::dds
