#include "bridge/hub.h"

#include <gtest/gtest.h>

#include <cstring>
#include <nlohmann/json.hpp>

namespace dsim::bridge {
namespace {

using nlohmann::json;

// The socket's side, recorded: what the hub sent, how much the socket holds, closes.
struct RecordingTransport : Transport {
  struct Sent {
    ConnectionId id;
    Frame frame;
  };
  std::vector<Sent> sent;
  std::map<ConnectionId, size_t> buffered;  // fixed per connection: a client that does not read
  std::vector<std::pair<ConnectionId, uint16_t>> closed;
  size_t Buffered(ConnectionId id) override { return buffered[id]; }
  size_t Held(ConnectionId id) override { return buffered[id]; }
  uint64_t Written(ConnectionId id) override { return written[id]; }
  // The client read: the socket wrote everything it was given.
  void Drain(ConnectionId id) {
    buffered[id] = 0;
    written[id] = 0;
    for (const auto& s : sent) written[id] += s.id == id;
  }
  std::map<ConnectionId, uint64_t> written;
  void Send(ConnectionId id, const Frame& f) override { sent.push_back({id, f}); }
  void Close(ConnectionId id, uint16_t code, const std::string&) override {
    closed.emplace_back(id, code);
  }

  std::vector<json> Json(ConnectionId id) const {
    std::vector<json> out;
    for (const auto& s : sent) {
      if (s.id == id && !s.frame.binary) out.push_back(json::parse(s.frame.bytes));
    }
    return out;
  }
  struct Data {
    uint32_t subscription;
    uint64_t timestamp;
    std::string payload;
  };
  std::vector<Data> MessageData(ConnectionId id) const {
    std::vector<Data> out;
    for (const auto& s : sent) {
      if (s.id != id || !s.frame.binary) continue;
      const std::string& b = s.frame.bytes;
      EXPECT_EQ(b[0], '\x01');
      Data d{};
      std::memcpy(&d.subscription, b.data() + 1, 4);  // little-endian host
      std::memcpy(&d.timestamp, b.data() + 5, 8);
      d.payload = b.substr(13);
      out.push_back(d);
    }
    return out;
  }
};

std::vector<Channel> TwoChannels() {
  return {{1, "ModalState", "cdr", "dsim::ModalState", "omgidl", "module dsim {};"},
          {2, "/dsim/tf", "json", "foxglove.FrameTransforms", "jsonschema", "{}"}};
}

class HubTest : public ::testing::Test {
 protected:
  HubOptions Options() {
    HubOptions o;
    o.clock = [this] { return now_s; };
    return o;
  }
  double now_s = 0;
  RecordingTransport t;
};

TEST_F(HubTest, SendsServerInfoThenAdvertiseOfEveryChannel) {
  Hub hub(TwoChannels(), Options(), &t);
  hub.Open(1, "127.0.0.1:5000");
  const auto msgs = t.Json(1);
  ASSERT_EQ(msgs.size(), 2u);
  EXPECT_EQ(msgs[0]["op"], "serverInfo");
  EXPECT_EQ(msgs[1]["op"], "advertise");
  ASSERT_EQ(msgs[1]["channels"].size(), 2u);
  EXPECT_EQ(msgs[1]["channels"][1]["topic"], "/dsim/tf");
}

TEST_F(HubTest, ForwardsToSubscribersOnlyUnderTheirSubscriptionId) {
  Hub hub(TwoChannels(), Options(), &t);
  hub.Open(1, "a");
  hub.Open(2, "b");
  hub.OnText(1, R"({"op":"subscribe","subscriptions":[{"id":40,"channelId":1}]})");
  hub.OnText(2, R"({"op":"subscribe","subscriptions":[{"id":7,"channelId":2}]})");
  hub.Publish(1, 123456789012345ull, "cdr-bytes");
  hub.Publish(2, 5, "{}");
  const auto d1 = t.MessageData(1), d2 = t.MessageData(2);
  ASSERT_EQ(d1.size(), 1u);
  EXPECT_EQ(d1[0].subscription, 40u);
  EXPECT_EQ(d1[0].timestamp, 123456789012345ull);
  EXPECT_EQ(d1[0].payload, "cdr-bytes");
  ASSERT_EQ(d2.size(), 1u);
  EXPECT_EQ(d2[0].subscription, 7u);
  hub.OnText(1, R"({"op":"unsubscribe","subscriptionIds":[40]})");
  hub.Publish(1, 1, "again");
  EXPECT_EQ(t.MessageData(1).size(), 1u);
  EXPECT_EQ(hub.Stats()[0].forwarded, 1u);
  EXPECT_EQ(hub.published(1), 2u);
}

TEST_F(HubTest, ALateSubscriberGetsTheLatestMessageOfEveryInstance) {
  Hub hub(TwoChannels(), Options(), &t);
  hub.Publish(1, 1, "object 1 at step 1", "1");
  hub.Publish(1, 2, "object 2 at step 1", "2");
  hub.Publish(1, 3, "object 1 at step 2", "1");
  hub.Publish(1, 4, "uncached", "");
  EXPECT_EQ(hub.cached(1), 2u);
  hub.Open(9, "late");
  hub.OnText(9, R"({"op":"subscribe","subscriptions":[{"id":0,"channelId":1}]})");
  const auto d = t.MessageData(9);
  ASSERT_EQ(d.size(), 2u);
  std::set<std::string> got = {d[0].payload, d[1].payload};
  EXPECT_EQ(got, (std::set<std::string>{"object 1 at step 2", "object 2 at step 1"}));
  // Remember caches without sending.
  hub.Remember(1, 5, "object 3", "3");
  EXPECT_EQ(t.MessageData(9).size(), 2u);
  EXPECT_EQ(hub.cached(1), 3u);
}

TEST_F(HubTest, BadRequestsGetStatusErrorsAndChangeNothing) {
  Hub hub(TwoChannels(), Options(), &t);
  hub.Open(1, "a");
  const size_t before = t.Json(1).size();
  hub.OnText(1, "{oops");
  hub.OnText(1, R"({"op":"fly"})");
  hub.OnText(1, R"({"op":"subscribe","subscriptions":[{"id":1,"channelId":99}]})");
  hub.OnText(1, R"({"op":"subscribe","subscriptions":[{"id":1,"channelId":1}]})");
  hub.OnText(1, R"({"op":"subscribe","subscriptions":[{"id":1,"channelId":2}]})");  // id reused
  hub.OnText(1, R"({"op":"subscribe","subscriptions":[{"id":2,"channelId":1}]})");  // channel twice
  hub.OnText(1, R"({"op":"unsubscribe","subscriptionIds":[77]})");
  hub.OnBinary(1, std::string(17, '\x07'));
  const auto msgs = t.Json(1);
  ASSERT_EQ(msgs.size(), before + 7);
  for (size_t i = before; i < msgs.size(); ++i) {
    EXPECT_EQ(msgs[i]["op"], "status");
    EXPECT_EQ(msgs[i]["level"], 2);
  }
  EXPECT_NE(msgs[before + 2]["message"].get<std::string>().find("no channel 99"),
            std::string::npos);
  EXPECT_NE(msgs[before + 3]["message"].get<std::string>().find("already in use"),
            std::string::npos);
  EXPECT_NE(msgs[before + 6]["message"].get<std::string>().find("binary"), std::string::npos);
  EXPECT_EQ(hub.Stats()[0].refused, 6u);
  EXPECT_EQ(hub.Stats()[0].client_rejected, 1u);
  EXPECT_EQ(hub.client_counts().rejected.at("malformed"), 1u);
  EXPECT_EQ(hub.subscribers(1), 1);
  EXPECT_EQ(hub.subscribers(2), 0);
  EXPECT_TRUE(t.closed.empty());
}

TEST_F(HubTest, ASlowClientLosesTheOldestDataAndIsWarnedOncePerInterval) {
  HubOptions o = Options();
  o.send_limit_bytes = 10000;
  Hub hub(TwoChannels(), o, &t);
  hub.Open(1, "slow");
  hub.Open(2, "fast");
  for (ConnectionId c : {1, 2})
    hub.OnText(c, R"({"op":"subscribe","subscriptions":[{"id":0,"channelId":1}]})");
  const std::string payload(124, 'm');
  int warnings = 0;
  auto count_warnings = [&] {
    for (const json& m : t.Json(1)) {
      if (m["op"] == "status") {
        EXPECT_EQ(m["level"], 1);
        EXPECT_EQ(m["id"], "dsim.send_buffer");
        ++warnings;
      }
    }
  };
  // The slow client's socket is full and stays so, but for a moment each second when it reads.
  for (int i = 0; i < 1000; ++i) {
    now_s = i * 0.01;  // 10 s in all
    t.buffered[1] = 2500;
    hub.Publish(1, i, payload);
    if (i % 100 == 99) t.Drain(1), hub.PumpAll(), t.Drain(1);
    EXPECT_LE(hub.Stats()[0].peak_held_bytes, o.send_limit_bytes + 512);
  }
  EXPECT_EQ(t.MessageData(2).size(), 1000u);  // the fast one loses nothing
  const auto st = hub.Stats();
  EXPECT_GT(st[0].dropped, 800u);
  EXPECT_EQ(st[1].dropped, 0u);
  EXPECT_LE(hub.waiting_bytes(1) + t.buffered[1], o.send_limit_bytes);
  // One warning per second of drops, each handed over when the client read.
  count_warnings();
  EXPECT_GE(warnings, 9);
  EXPECT_LE(warnings, 11);
}

TEST_F(HubTest, AClientThatNeverReadsGetsOneWarningNotOneASecond) {
  HubOptions o = Options();
  o.send_limit_bytes = 10000;
  Hub hub(TwoChannels(), o, &t);
  hub.Open(1, "stalled");
  hub.OnText(1, R"({"op":"subscribe","subscriptions":[{"id":0,"channelId":1}]})");
  t.buffered[1] = 2500;
  const std::string payload(124, 'm');
  for (int i = 0; i < 100000; ++i) {
    now_s = i * 0.01;  // 1,000 s
    hub.Publish(1, i, payload);
  }
  // The queue ends with data, one warning and nothing else: within the limit and one warning.
  EXPECT_LE(hub.Stats()[0].peak_held_bytes, o.send_limit_bytes + 512);
  EXPECT_TRUE(t.closed.empty());
  t.buffered[1] = 0;
  for (int i = 0; i < 200; ++i) hub.PumpAll(), t.buffered[1] = 0;
  int warnings = 0;
  for (const json& m : t.Json(1)) warnings += m["op"] == "status";
  EXPECT_EQ(warnings, 1);
}

TEST_F(HubTest, AClientThatFloodsRequestsAndNeverReadsIsClosed) {
  HubOptions o = Options();
  o.send_limit_bytes = 4096;
  Hub hub(TwoChannels(), o, &t);
  hub.Open(1, "flood");
  t.buffered[1] = 1 << 20;
  for (int i = 0; i < 1000 && t.closed.empty(); ++i) hub.OnText(1, "not json");
  ASSERT_EQ(t.closed.size(), 1u);
  EXPECT_EQ(t.closed[0].second, 1008);
  hub.OnText(1, "more");  // after the close: ignored
  EXPECT_EQ(t.closed.size(), 1u);
  hub.Closed(1);
  EXPECT_FALSE(hub.Stats()[0].open);
}

// A sink that records what it was given and refuses payloads that start with 'x'.
struct RecordingSink : ClientSink {
  std::vector<std::pair<ConnectionId, std::string>> taken;
  std::vector<ConnectionId> closed;
  ClientVerdict Take(ConnectionId id, const ClientChannel&, const char* p, size_t n) override {
    if (n > 0 && p[0] == 'x') return {"malformed", "starts with x"};
    taken.emplace_back(id, std::string(p, n));
    return {};
  }
  void Closed(ConnectionId id) override { closed.push_back(id); }
};

std::string ClientData(uint32_t channel, const std::string& payload) {
  std::string b = "\x01";
  for (int i = 0; i < 4; ++i) b.push_back(static_cast<char>((channel >> (8 * i)) & 0xff));
  return b + payload;
}

TEST_F(HubTest, ClientPublishingOnlyOnOfferedTopicsAndAdvertisedChannels) {
  RecordingSink sink;
  HubOptions o = Options();
  o.client_topics = {{"SensorSample", "dsim::SensorSample", "cdr"}};
  o.client_sink = &sink;
  Hub hub(TwoChannels(), o, &t);
  hub.Open(1, "a");
  const json info = t.Json(1)[0];
  EXPECT_EQ(info["capabilities"], json({"clientPublish", "time"}));
  EXPECT_EQ(info["supportedEncodings"], json({"cdr"}));
  const size_t before = t.Json(1).size();
  hub.OnText(
      1,
      R"({"op":"advertise","channels":[{"id":5,"topic":"Command","encoding":"cdr","schemaName":"dsim::Command"}]})");
  hub.OnText(
      1,
      R"({"op":"advertise","channels":[{"id":6,"topic":"SensorSample","encoding":"json","schemaName":"dsim::SensorSample"}]})");
  hub.OnText(
      1,
      R"({"op":"advertise","channels":[{"id":7,"topic":"SensorSample","encoding":"cdr","schemaName":"dsim::SensorSample"}]})");
  auto msgs = t.Json(1);
  ASSERT_EQ(msgs.size(), before + 2);
  EXPECT_NE(msgs[before]["message"].get<std::string>().find("may not publish on topic \"Command\""),
            std::string::npos);
  EXPECT_NE(msgs[before + 1]["message"].get<std::string>().find("encoding \"cdr\""),
            std::string::npos);
  hub.OnBinary(1, ClientData(7, "good"));
  hub.OnBinary(1, ClientData(5, "on a refused channel"));
  hub.OnBinary(1, ClientData(7, "xbad"));
  hub.OnBinary(1, "\x01\x07");  // shorter than the header
  ASSERT_EQ(sink.taken.size(), 1u);
  EXPECT_EQ(sink.taken[0].second, "good");
  EXPECT_EQ(hub.client_counts().accepted, 1u);
  EXPECT_EQ(hub.client_counts().rejected.at("foreign_channel"), 1u);
  EXPECT_EQ(hub.client_counts().rejected.at("malformed"), 2u);
  EXPECT_EQ(hub.Stats()[0].client_rejected, 3u);
  // One notice of the refusals within the interval, not one per message.
  msgs = t.Json(1);
  ASSERT_EQ(msgs.size(), before + 3);
  EXPECT_EQ(msgs.back()["id"], "dsim.client_publish");
  // Unadvertised, the channel takes nothing more.
  hub.OnText(1, R"({"op":"unadvertise","channelIds":[7]})");
  hub.OnBinary(1, ClientData(7, "late"));
  EXPECT_EQ(sink.taken.size(), 1u);
  hub.Closed(1);
  EXPECT_EQ(sink.closed, std::vector<ConnectionId>{1});
}

TEST_F(HubTest, ClientPublishingIsRateLimitedPerConnection) {
  RecordingSink sink;
  HubOptions o = Options();
  o.client_topics = {{"SensorSample", "dsim::SensorSample", "cdr"}};
  o.client_sink = &sink;
  o.client_rate_hz = 100;
  o.client_burst = 10;
  Hub hub(TwoChannels(), o, &t);
  for (ConnectionId c : {1, 2}) {
    hub.Open(c, "a");
    hub.OnText(
        c, R"({"op":"advertise","channels":[{"id":1,"topic":"SensorSample","encoding":"cdr"}]})");
  }
  for (int i = 0; i < 30; ++i) hub.OnBinary(1, ClientData(1, "s"));
  EXPECT_EQ(sink.taken.size(), 10u);  // the burst
  EXPECT_EQ(hub.Stats()[0].client_rate_limited, 20u);
  hub.OnBinary(2, ClientData(1, "s"));  // another connection has its own bucket
  EXPECT_EQ(sink.taken.size(), 11u);
  now_s += 0.05;  // 5 tokens later
  for (int i = 0; i < 30; ++i) hub.OnBinary(1, ClientData(1, "s"));
  EXPECT_EQ(sink.taken.size(), 16u);
  EXPECT_EQ(hub.client_counts().rate_limited, 45u);
  EXPECT_EQ(t.Json(1).back()["id"], "dsim.client_rate");
}

TEST_F(HubTest, WithoutClientTopicsAdvertisingIsRefused) {
  Hub hub(TwoChannels(), Options(), &t);
  hub.Open(1, "a");
  EXPECT_EQ(t.Json(1)[0]["capabilities"], json({"time"}));
  hub.OnText(1,
             R"({"op":"advertise","channels":[{"id":1,"topic":"SensorSample","encoding":"cdr"}]})");
  EXPECT_NE(t.Json(1).back()["message"].get<std::string>().find("no client publishing"),
            std::string::npos);
  hub.OnBinary(1, ClientData(1, "s"));
  EXPECT_EQ(hub.client_counts().rejected.at("foreign_channel"), 1u);
}

TEST_F(HubTest, IsFullAtItsConnectionLimit) {
  HubOptions o = Options();
  o.max_connections = 2;
  Hub hub(TwoChannels(), o, &t);
  hub.Open(1, "a");
  EXPECT_FALSE(hub.Full());
  hub.Open(2, "b");
  EXPECT_TRUE(hub.Full());
  hub.Closed(1);
  EXPECT_FALSE(hub.Full());
}

TEST_F(HubTest, RefusesDuplicateOrZeroChannelIds) {
  auto c = TwoChannels();
  c[1].id = 1;
  EXPECT_THROW(Hub(c, Options(), &t), std::invalid_argument);
  c[1].id = 0;
  EXPECT_THROW(Hub(c, Options(), &t), std::invalid_argument);
}

}  // namespace
}  // namespace dsim::bridge
