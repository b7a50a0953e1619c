// Writer<T>: every call checked and counted against a real participant, a failing write
// counted and logged once, never thrown.
#include "dds/writer.h"

#include <SensorSamplePubSubTypes.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <memory>
#include <string>

#include "dds/participant.h"
#include "idl/topics.h"

namespace dsim::dds {
namespace {

// A domain of this test process alone (as Fast DDS's blackbox tests choose theirs).
int Domain() { return 10 + static_cast<int>(::getpid() % 211); }

SensorSample Sample(uint32_t sensor_id) {
  SensorSample s;
  s.sensor_id(sensor_id);
  s.t_ns(1000);
  s.position({0.1, 0.2, 0.3});
  s.orientation({1.0, 0.0, 0.0, 0.0});
  return s;
}

TEST(Writer, CountsTheSamplesAndBytesItWritesPerTopic) {
  Participant p(Domain(), "writer_test.counts", ResolveQosFile(""));
  auto counters = std::make_shared<WriteCounters>("writer_test");
  Writer<SensorSample> w =
      p.CreateWriter<SensorSamplePubSubType>(topics::kSensorSample, qos::kSensorStream, counters);
  ASSERT_TRUE(w);
  EXPECT_EQ(w.topic(), topics::kSensorSample);
  const SensorSample s = Sample(1);
  ASSERT_TRUE(w.Write(s));
  ASSERT_TRUE(w.Write(Sample(2)));
  EXPECT_EQ(counters->samples(), 2u);
  // CDR size plus the 4-byte encapsulation header, per sample.
  EXPECT_EQ(counters->bytes(), 2 * (4 + SensorSample::getCdrSerializedSize(s)));
  EXPECT_EQ(counters->samples_by_topic().at(topics::kSensorSample), 2u);
  EXPECT_TRUE(counters->failures().empty());
  EXPECT_EQ(counters->failed(), 0);
}

TEST(Writer, WithoutCountersGivenCountsIntoItsOwn) {
  Participant p(Domain(), "writer_test.own", ResolveQosFile(""));
  Writer<SensorSample> w =
      p.CreateWriter<SensorSamplePubSubType>(topics::kSensorSample, qos::kSensorStream);
  ASSERT_NE(w.counters(), nullptr);
  ASSERT_TRUE(w.Write(Sample(1)));
  EXPECT_EQ(w.counters()->samples(), 1u);
}

TEST(Writer, AFailingWriteIsCountedByKindAndNotThrown) {
  Participant p(Domain(), "writer_test.failing", ResolveQosFile(""));
  auto counters = std::make_shared<WriteCounters>("writer_test");
  // Room for one instance only: a sample of a second sensor cannot be written while the
  // first one's sample is held.
  eprosima::fastdds::dds::DataWriterQos q = p.WriterQos(qos::kSensorStream);
  q.resource_limits().max_instances = 1;
  q.resource_limits().max_samples = 1;
  q.resource_limits().max_samples_per_instance = 1;
  Writer<SensorSample> w =
      p.CreateWriter<SensorSamplePubSubType>(topics::kSensorSample, q, counters);
  ASSERT_TRUE(w.Write(Sample(1)));
  bool written = true;
  EXPECT_NO_THROW(written = w.Write(Sample(2)));
  EXPECT_FALSE(written);
  EXPECT_FALSE(w.Write(Sample(3)));
  EXPECT_EQ(counters->samples(), 1u);
  EXPECT_EQ(counters->bytes(), 4 + SensorSample::getCdrSerializedSize(Sample(1)));
  EXPECT_EQ(counters->failed(), 2);
  EXPECT_EQ(counters->failures(),
            (std::map<std::string, int64_t>{{std::string("write.") + topics::kSensorSample, 2}}));
}

TEST(Writer, CountsFailedUnregistersAndCallsAfterReset) {
  Participant p(Domain(), "writer_test.reset", ResolveQosFile(""));
  auto counters = std::make_shared<WriteCounters>("writer_test");
  Writer<SensorSample> w =
      p.CreateWriter<SensorSamplePubSubType>(topics::kSensorSample, qos::kSensorStream, counters);
  // An instance this writer never wrote cannot be unregistered.
  EXPECT_FALSE(w.Unregister(Sample(7)));
  ASSERT_TRUE(w.Write(Sample(7)));
  EXPECT_TRUE(w.Unregister(Sample(7)));
  w.Reset();  // as before its participant goes: the calls fail, counted, and nothing crashes
  EXPECT_FALSE(w);
  EXPECT_FALSE(w.Write(Sample(7)));
  EXPECT_FALSE(w.Dispose(Sample(7)));
  EXPECT_FALSE(w.WaitForAcknowledgments(0.1));
  const std::string t = topics::kSensorSample;
  EXPECT_EQ(counters->failures(),
            (std::map<std::string, int64_t>{{"unregister." + t, 1},
                                            {"write." + t, 1},
                                            {"dispose." + t, 1},
                                            {"wait_for_acknowledgments." + t, 1}}));
  EXPECT_EQ(counters->samples(), 1u);
}

TEST(Writer, WritersSharingCountersAddUp) {
  auto counters = std::make_shared<WriteCounters>("writer_test");
  {
    Participant p(Domain(), "writer_test.first", ResolveQosFile(""));
    auto w =
        p.CreateWriter<SensorSamplePubSubType>(topics::kSensorSample, qos::kSensorStream, counters);
    ASSERT_TRUE(w.Write(Sample(1)));
  }
  // A new participant (a node that joins anew) keeps counting into the same counters.
  Participant p(Domain(), "writer_test.second", ResolveQosFile(""));
  auto w =
      p.CreateWriter<SensorSamplePubSubType>(topics::kSensorSample, qos::kSensorStream, counters);
  ASSERT_TRUE(w.Write(Sample(1)));
  EXPECT_EQ(counters->samples(), 2u);
}

TEST(Writer, DefaultConstructedFailsEveryCallUncounted) {
  Writer<SensorSample> w;
  EXPECT_FALSE(w);
  EXPECT_EQ(w.counters(), nullptr);
  EXPECT_FALSE(w.Write(Sample(1)));
  EXPECT_FALSE(w.WaitForAcknowledgments(0.1));
}

}  // namespace
}  // namespace dsim::dds
