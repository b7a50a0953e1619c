#include "sim_node/dds/fault_injection.h"

#include <cstdint>
#include <vector>

#include <gtest/gtest.h>

#include "sim_node/dds/participant.h"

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
                               0, 0, 16, 0,               // extraFlags, octetsToInlineQos
                               0, 0, 0, 0,                // readerId
                               0, 0, 1, writer_kind,      // writerId
                               0, 0, 0, 0, 1, 0, 0, 0,    // sequence number
                               0, 0, 0, 0};               // (payload)
  m.insert(m.end(), data.begin(), data.end());
  return m;
}

TEST(FaultInjection, DataOfUserWritersIsDataAndDiscoveryIsNot) {
  for (uint8_t sub : {uint8_t{0x15}, uint8_t{0x16}}) {  // DATA, DATA_FRAG
    auto user = Message(sub, 0x02);                       // a user writer with a key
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

}  // namespace
}  // namespace dsim::dds
