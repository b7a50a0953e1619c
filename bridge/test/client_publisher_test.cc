#include "bridge/client_publisher.h"

#include <Command.h>
#include <CommandPubSubTypes.h>
#include <SensorSample.h>
#include <SensorSamplePubSubTypes.h>
#include <fastdds/rtps/common/SerializedPayload.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <map>
#include <string>

#include "dds/participant.h"
#include "dds/writer.h"
#include "idl/topics.h"

namespace dsim {
namespace {

constexpr int64_t kNow = 1'700'000'000'000'000'000;

SensorSample Sample(uint32_t sensor, int64_t t_ns, uint64_t n, double z = 1.0) {
  SensorSample s;
  s.sensor_id(sensor);
  s.t_ns(t_ns);
  s.sample_number(n);
  s.position({0.1, 0.2, z});
  s.has_orientation(false);
  s.orientation({1, 0, 0, 0});
  return s;
}

template <class PubSubType, class T>
std::string CdrOf(T s) {
  PubSubType type;
  eprosima::fastrtps::rtps::SerializedPayload_t p(type.getSerializedSizeProvider(&s)());
  EXPECT_TRUE(type.serialize(&s, &p));
  return std::string(reinterpret_cast<const char*>(p.data), p.length);
}

std::string Cdr(SensorSample s) { return CdrOf<SensorSamplePubSubType>(std::move(s)); }

// A domain of this test process alone (as Fast DDS's blackbox tests choose theirs).
int Domain() { return 10 + static_cast<int>(::getpid() % 211); }

ClientPublishOptions Options() {
  ClientPublishOptions o;
  o.sensors = {3};
  o.has_bounds = true;
  o.bounds_min = {-5, -5, -1};
  o.bounds_max = {5, 5, 5};
  return o;
}

const bridge::ClientChannel kSensorChannel{1, "SensorSample", "cdr", "dsim::SensorSample"};

TEST(ClientPublisher, TakesAValidSampleAndRefusesEveryBadOneByKind) {
  ClientPublisher p(Options(), nullptr, nullptr, [] { return kNow; });
  auto take = [&](const std::string& bytes) {
    return p.Take(1, kSensorChannel, bytes.data(), bytes.size()).kind;
  };
  EXPECT_EQ(take(Cdr(Sample(3, kNow, 1))), "");
  EXPECT_EQ(take(Cdr(Sample(3, kNow + 1000, 2))), "");
  // Foreign sensor, non-finite, outside the bounds, too far from the bridge's clock.
  EXPECT_EQ(take(Cdr(Sample(1, kNow + 2000, 3))), "foreign_sensor");
  EXPECT_EQ(take(Cdr(Sample(3, kNow + 2000, 3, std::nan("")))), "invalid");
  EXPECT_EQ(take(Cdr(Sample(3, kNow + 2000, 3, 7.0))), "out_of_range");
  EXPECT_EQ(take(Cdr(Sample(3, kNow + 2'000'000'000, 3))), "out_of_range");
  // Not after the last one, in time or in number.
  EXPECT_EQ(take(Cdr(Sample(3, kNow + 1000, 3))), "out_of_order");
  EXPECT_EQ(take(Cdr(Sample(3, kNow + 5000, 2))), "out_of_order");
  // Malformed: cut short, trailing bytes of another type, a bad header, a bad boolean.
  const std::string good = Cdr(Sample(3, kNow + 9000, 9));
  EXPECT_EQ(take(good.substr(0, good.size() - 9)), "malformed");
  EXPECT_EQ(take(good + std::string(16, '\0')), "malformed");
  EXPECT_EQ(take("\x07\x07\0\0" + good.substr(4)), "malformed");
  std::string bad_bool = good;
  bad_bool[4 + 48] = 2;  // has_orientation, after u32 + pad + i64 + u64 + 3 doubles
  EXPECT_EQ(take(bad_bool), "malformed");
  EXPECT_EQ(take(""), "malformed");
  EXPECT_EQ(take(good), "");
}

TEST(ClientPublisher, ASensorStaysWithTheConnectionThatPublishesIt) {
  ClientPublisher p(Options(), nullptr, nullptr, [] { return kNow; });
  EXPECT_EQ(p.Check(1, Sample(3, kNow, 1), kNow).kind, "");
  EXPECT_EQ(p.Check(2, Sample(3, kNow + 10, 5), kNow + 10).kind, "sensor_in_use");
  // A second of silence frees it; so does the first connection's close.
  EXPECT_EQ(p.Check(2, Sample(3, kNow + 1'100'000'000, 6), kNow + 1'100'000'000).kind, "");
  p.Closed(2);
  EXPECT_EQ(p.Check(1, Sample(3, kNow + 1'200'000'000, 2), kNow + 1'200'000'000).kind, "");
}

TEST(ClientPublisher, OffersCommandOnlyWhenAskedAndChecksItsKind) {
  ClientPublisher plain(Options(), nullptr, nullptr, [] { return kNow; });
  ASSERT_EQ(plain.topics().size(), 1u);
  EXPECT_EQ(plain.topics()[0].topic, "SensorSample");
  const bridge::ClientChannel command{2, "Command", "cdr", "dsim::Command"};
  EXPECT_EQ(plain.Take(1, command, "\0\x01\0\0", 4).kind, "foreign_channel");
  ClientPublishOptions o = Options();
  o.command = true;
  ClientPublisher with(o, nullptr, nullptr, [] { return kNow; });
  EXPECT_EQ(with.topics().size(), 2u);
  EXPECT_EQ(with.Take(1, command, "\0\x01\0\0", 4).kind, "malformed");
}

TEST(ClientPublisher, WritesWhatItTakesThroughCountedWriters) {
  dds::Participant participant(Domain(), "client_publisher_test", dds::ResolveQosFile(""));
  ClientPublishOptions o = Options();
  o.command = true;
  ClientPublisher p(o, &participant, &participant, [] { return kNow; });
  auto take = [&](const bridge::ClientChannel& channel, const std::string& bytes) {
    return p.Take(1, channel, bytes.data(), bytes.size()).kind;
  };
  EXPECT_EQ(take(kSensorChannel, Cdr(Sample(3, kNow, 1))), "");
  EXPECT_EQ(take(kSensorChannel, Cdr(Sample(3, kNow + 1000, 2))), "");
  // Refused samples are not written.
  EXPECT_EQ(take(kSensorChannel, Cdr(Sample(1, kNow + 2000, 3))), "foreign_sensor");
  EXPECT_EQ(take(kSensorChannel, Cdr(Sample(3, kNow + 2000, 3, 7.0))), "out_of_range");
  Command c;
  c.command_id(1);
  c.kind(COMMAND_PAUSE);
  const bridge::ClientChannel command{2, "Command", "cdr", "dsim::Command"};
  EXPECT_EQ(take(command, CdrOf<CommandPubSubType>(c)), "");
  c.kind(99);
  EXPECT_EQ(take(command, CdrOf<CommandPubSubType>(c)), "invalid");

  EXPECT_EQ(p.written(), 3u);
  EXPECT_EQ(p.write_failures(), 0u);
  EXPECT_EQ(
      p.write_counters().samples_by_topic(),
      (std::map<std::string, uint64_t>{{topics::kCommandTopic, 1}, {topics::kSensorSample, 2}}));
  EXPECT_TRUE(p.write_counters().failures().empty());
  EXPECT_GT(p.write_counters().bytes(), 0u);
}

TEST(ClientPublisher, WithoutParticipantsWritesNothing) {
  ClientPublisher p(Options(), nullptr, nullptr, [] { return kNow; });
  EXPECT_EQ(
      p.Take(1, kSensorChannel, Cdr(Sample(3, kNow, 1)).data(), Cdr(Sample(3, kNow, 1)).size())
          .kind,
      "");
  EXPECT_EQ(p.written(), 0u);
  EXPECT_EQ(p.write_failures(), 0u);
  EXPECT_TRUE(p.write_counters().samples_by_topic().empty());
}

}  // namespace
}  // namespace dsim
