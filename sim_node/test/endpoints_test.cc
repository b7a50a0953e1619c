// NodeEndpoints on a domain of this test's own: the endpoints a node opens, which samples are
// its own, who wrote a sample, and writes after Close counted as failed, not thrown.
#include "sim_node/dds/endpoints.h"

#include <gtest/gtest.h>

#include <regex>

#include "test/support/process_util.h"

namespace dsim {
namespace {

using eprosima::fastdds::dds::SampleInfo;
using eprosima::fastrtps::types::ReturnCode_t;

EndpointsConfig Config(uint32_t node, bool music) {
  EndpointsConfig c;
  c.node_id = node;
  c.domain = test::Domain(7);
  c.poses = music;
  c.sounds = music;
  return c;
}

NodeTiming Timing(uint32_t node, uint64_t step) {
  NodeTiming t;
  t.node_id(node);
  t.step(step);
  return t;
}

// A NodeTiming on `e`'s reader within 10 s, `writer` writing one every 20 ms meanwhile (until
// the two have discovered each other a sample goes nowhere).
bool TakeTiming(NodeEndpoints& writer, NodeEndpoints& e, NodeTiming* t, SampleInfo* info) {
  uint64_t step = 0;
  return test::WaitUntil(
      [&] {
        writer.timing_w.Write(Timing(1, ++step));
        while (e.timing_r->take_next_sample(t, info) == ReturnCode_t::RETCODE_OK) {
          if (info->valid_data) return true;
        }
        return false;
      },
      10.0);
}

TEST(NodeEndpoints, OpensTheNodesEndpointsAndTheMusicOnesOnlyWhenAsked) {
  NodeEndpoints plain(1), music(2);
  EXPECT_FALSE(plain.open());
  plain.Open(Config(1, false));
  music.Open(Config(2, true));
  EXPECT_TRUE(plain.open());
  for (NodeEndpoints* e : {&plain, &music}) {
    EXPECT_TRUE(e->spec_w && e->state_w && e->batch_w && e->timing_w && e->own_w);
    EXPECT_TRUE(e->spec_r && e->state_r && e->batch_r && e->timing_r && e->own_r && e->cmd_r);
  }
  EXPECT_FALSE(plain.pose_r || plain.alarm_r || plain.sound_w);
  EXPECT_TRUE(music.pose_r && music.alarm_r && music.sound_w);
  // The keyed readers get the key hash with every sample (no decoding to find the key).
  for (auto* r : {plain.spec_r, plain.state_r, plain.batch_r, plain.timing_r, plain.own_r})
    EXPECT_TRUE(r->get_qos().expects_inline_qos()) << r->get_topicdescription()->get_name();
  plain.DropJoinReader();
  EXPECT_EQ(plain.state_r, nullptr);
}

TEST(NodeEndpoints, TellsItsOwnSamplesFromAPeersAndNamesTheWritersParticipant) {
  NodeEndpoints a(1), b(2);
  a.Open(Config(1, false));
  b.Open(Config(2, false));
  NodeTiming t;
  SampleInfo info;
  ASSERT_TRUE(TakeTiming(a, b, &t, &info));
  EXPECT_EQ(t.node_id(), 1u);
  EXPECT_FALSE(b.FromMe(info));
  const std::string who = NodeEndpoints::ParticipantOf(info);
  EXPECT_TRUE(std::regex_match(who, std::regex("([0-9a-f]{2}\\.){11}[0-9a-f]{2}"))) << who;
  // The same participant's sample on its own reader is its own, and names the same writer.
  SampleInfo own;
  ASSERT_TRUE(TakeTiming(a, a, &t, &own));
  EXPECT_TRUE(a.FromMe(own));
  EXPECT_EQ(NodeEndpoints::ParticipantOf(own), who);
  // Every write counted, none failed.
  EXPECT_GE(a.written->samples_by_topic().at("NodeTiming"), t.step());
  EXPECT_TRUE(a.written->failures().empty());
}

TEST(NodeEndpoints, AWriteAfterCloseIsCountedAsFailedAndAReopenedNodeWritesAgain) {
  NodeEndpoints a(3);
  a.Open(Config(3, false));
  ASSERT_TRUE(a.timing_w.Write(Timing(3, 1)));
  a.Close();
  EXPECT_FALSE(a.open());
  EXPECT_FALSE(a.timing_w.Write(Timing(3, 2)));
  int64_t failed = 0;
  for (const auto& [kind, n] : a.written->failures()) failed += n;
  EXPECT_EQ(failed, 1);
  a.Open(Config(3, false));
  EXPECT_TRUE(a.timing_w.Write(Timing(3, 3)));
  EXPECT_EQ(a.written->samples_by_topic().at("NodeTiming"), 2u);
}

}  // namespace
}  // namespace dsim
