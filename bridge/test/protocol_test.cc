#include "bridge/protocol.h"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

namespace dsim::bridge {
namespace {

using nlohmann::json;

TEST(Protocol, ChoosesTheFirstOfferedSubprotocolItSpeaks) {
  EXPECT_EQ(ChooseSubprotocol({"foxglove.sdk.v1", "foxglove.websocket.v1"}), "foxglove.sdk.v1");
  EXPECT_EQ(ChooseSubprotocol({"chat", "foxglove.websocket.v1"}), "foxglove.websocket.v1");
  EXPECT_EQ(ChooseSubprotocol({"chat"}), "");
  EXPECT_EQ(ChooseSubprotocol({}), "");
}

TEST(Protocol, MessageDataIsOpcodeSubscriptionTimestampPayloadLittleEndian) {
  const std::string f =
      MessageDataFrame(0x04030201u, 0x0c0b0a0908070605ull, std::string("\x00\x01xyz", 5));
  ASSERT_EQ(f.size(), kMessageDataHeaderBytes + 5);
  const std::string expected("\x01\x01\x02\x03\x04\x05\x06\x07\x08\x09\x0a\x0b\x0c\x00\x01xyz", 18);
  EXPECT_EQ(f, expected);
}

TEST(Protocol, ServerMessagesAreTheSpecsJson) {
  const json info = json::parse(ServerInfoJson("n", "42"));
  EXPECT_EQ(info["op"], "serverInfo");
  EXPECT_EQ(info["name"], "n");
  EXPECT_TRUE(info["capabilities"].is_array());
  EXPECT_EQ(info["sessionId"], "42");

  const json adv = json::parse(
      AdvertiseJson({{7, "ModalState", "cdr", "dsim::ModalState", "omgidl", "module dsim {};"}}));
  EXPECT_EQ(adv["op"], "advertise");
  ASSERT_EQ(adv["channels"].size(), 1u);
  EXPECT_EQ(adv["channels"][0]["id"], 7);
  EXPECT_EQ(adv["channels"][0]["topic"], "ModalState");
  EXPECT_EQ(adv["channels"][0]["encoding"], "cdr");
  EXPECT_EQ(adv["channels"][0]["schemaName"], "dsim::ModalState");
  EXPECT_EQ(adv["channels"][0]["schemaEncoding"], "omgidl");
  EXPECT_EQ(adv["channels"][0]["schema"], "module dsim {};");

  const json st = json::parse(StatusJson(StatusLevel::kWarning, "slow", "x"));
  EXPECT_EQ(st["op"], "status");
  EXPECT_EQ(st["level"], 1);
  EXPECT_EQ(st["message"], "slow");
  EXPECT_EQ(st["id"], "x");
  EXPECT_FALSE(json::parse(StatusJson(StatusLevel::kError, "e")).contains("id"));
  // Invalid UTF-8 in a message is replaced, not thrown.
  EXPECT_NO_THROW(json::parse(StatusJson(StatusLevel::kError, std::string("bad \xff byte"))));
}

TEST(Protocol, ParsesSubscribeAndUnsubscribe) {
  ClientRequest r;
  ASSERT_EQ(
      ParseClientText(
          R"({"op":"subscribe","subscriptions":[{"id":0,"channelId":3},{"id":1,"channelId":5}]})",
          &r),
      "");
  EXPECT_EQ(r.op, ClientRequest::Op::kSubscribe);
  ASSERT_EQ(r.subscribe.size(), 2u);
  EXPECT_EQ(r.subscribe[1].id, 1u);
  EXPECT_EQ(r.subscribe[1].channel_id, 5u);
  ASSERT_EQ(ParseClientText(R"({"op":"unsubscribe","subscriptionIds":[0,4294967295]})", &r), "");
  EXPECT_EQ(r.op, ClientRequest::Op::kUnsubscribe);
  EXPECT_EQ(r.unsubscribe, (std::vector<uint32_t>{0, 4294967295u}));
}

TEST(Protocol, ParsesClientAdvertiseAndMessageData) {
  ClientRequest r;
  ASSERT_EQ(ParseClientText(R"({"op":"advertise","channels":[{"id":3,"topic":"SensorSample",)"
                            R"("encoding":"cdr","schemaName":"dsim::SensorSample"}]})",
                            &r),
            "");
  EXPECT_EQ(r.op, ClientRequest::Op::kAdvertise);
  ASSERT_EQ(r.advertise.size(), 1u);
  EXPECT_EQ(r.advertise[0].id, 3u);
  EXPECT_EQ(r.advertise[0].topic, "SensorSample");
  EXPECT_EQ(r.advertise[0].schema_name, "dsim::SensorSample");
  ASSERT_EQ(ParseClientText(R"({"op":"unadvertise","channelIds":[3]})", &r), "");
  EXPECT_EQ(r.op, ClientRequest::Op::kUnadvertise);
  uint32_t channel = 0;
  size_t offset = 0;
  EXPECT_EQ(ParseClientBinary(std::string("\x01\x03\x01\0\0abc", 8), &channel, &offset), "");
  EXPECT_EQ(channel, 259u);
  EXPECT_EQ(offset, 5u);
  EXPECT_NE(ParseClientBinary("\x02xxxx", &channel, &offset).find("opcode 2"), std::string::npos);
  EXPECT_NE(ParseClientBinary("\x01xx", &channel, &offset).find("5-byte header"),
            std::string::npos);
  EXPECT_NE(ParseClientBinary("", &channel, &offset), "");
  EXPECT_EQ(TimeFrame(0x0102).substr(0, 3), std::string("\x02\x02\x01", 3));
}

TEST(Protocol, TokensAndQueries) {
  EXPECT_TRUE(TokenMatches("0123456789abcdef", "0123456789abcdef"));
  EXPECT_FALSE(TokenMatches("0123456789abcdef", "0123456789abcdeF"));
  EXPECT_FALSE(TokenMatches("0123456789abcdef", "0123456789abcde"));
  EXPECT_FALSE(TokenMatches("0123456789abcdef", "0123456789abcdef0"));
  EXPECT_FALSE(TokenMatches("", ""));
  EXPECT_EQ(QueryValue("/?token=abc&x=1", "token"), "abc");
  EXPECT_EQ(QueryValue("/?x=1&token=a%2Db", "token"), "a-b");
  EXPECT_EQ(QueryValue("/index.html", "token"), "");
  EXPECT_EQ(QueryValue("/?token=a%zz", "token"), "");
  EXPECT_EQ(QueryValue("/?tokens=abc", "token"), "");
}

TEST(Protocol, RefusesBadClientTextWithAReason) {
  ClientRequest r;
  EXPECT_EQ(ParseClientText("{not json", &r), "message is not valid JSON");
  EXPECT_EQ(ParseClientText("[1,2]", &r), "message is not a JSON object");
  EXPECT_EQ(ParseClientText(R"({"subscriptions":[]})", &r), "message has no string \"op\"");
  EXPECT_NE(ParseClientText(R"({"op":"advertise","channels":[{"id":1,"encoding":"cdr"}]})", &r)
                .find("has no \"topic\""),
            std::string::npos);
  EXPECT_NE(ParseClientText(R"({"op":"unadvertise","channelIds":[-1]})", &r).find("integers"),
            std::string::npos);
  EXPECT_NE(ParseClientText(R"({"op":"getParameters"})", &r).find("not supported"),
            std::string::npos);
  EXPECT_NE(ParseClientText(R"({"op":"subscribe"})", &r).find("must be an array"),
            std::string::npos);
  EXPECT_NE(
      ParseClientText(R"({"op":"subscribe","subscriptions":[{"id":1}]})", &r).find("channelId"),
      std::string::npos);
  EXPECT_NE(ParseClientText(R"({"op":"subscribe","subscriptions":[{"id":-1,"channelId":1}]})", &r)
                .find("0..4294967295"),
            std::string::npos);
  EXPECT_NE(
      ParseClientText(R"({"op":"subscribe","subscriptions":[{"id":4294967296,"channelId":1}]})", &r)
          .find("0..4294967295"),
      std::string::npos);
  EXPECT_NE(ParseClientText(R"({"op":"subscribe","subscriptions":[{"id":1.5,"channelId":1}]})", &r)
                .find("integer"),
            std::string::npos);
  EXPECT_NE(ParseClientText(R"({"op":"unsubscribe","subscriptionIds":["a"]})", &r).find("integers"),
            std::string::npos);
  EXPECT_NE(ParseClientText(std::string("\xff\xfe", 2), &r), "");
}

}  // namespace
}  // namespace dsim::bridge
