#include "bridge/protocol.h"

#include <limits>
#include <nlohmann/json.hpp>

namespace dsim::bridge {
namespace {

using nlohmann::json;

// A JSON number that is an unsigned 32-bit integer (the spec's ids), else an error.
std::string ReadU32(const json& j, const char* field, const char* where, uint32_t* out) {
  const auto it = j.find(field);
  if (it == j.end()) return std::string(where) + " has no \"" + field + "\"";
  if (it->is_number_unsigned() && it->get<uint64_t>() <= std::numeric_limits<uint32_t>::max()) {
    *out = static_cast<uint32_t>(it->get<uint64_t>());
    return "";
  }
  return std::string(where) + ": \"" + field + "\" must be an integer in 0..4294967295, got " +
         it->dump();
}

void AppendLe(std::string& out, uint64_t v, int bytes) {
  for (int i = 0; i < bytes; ++i) out.push_back(static_cast<char>((v >> (8 * i)) & 0xff));
}

}  // namespace

std::string ChooseSubprotocol(const std::vector<std::string>& offered) {
  for (const std::string& p : offered) {
    if (p == kSubprotocolV1 || p == kSubprotocolSdk) return p;
  }
  return "";
}

std::string ServerInfoJson(const std::string& name, const std::string& session_id) {
  return json{{"op", "serverInfo"},
              {"name", name},
              {"capabilities", json::array()},
              {"metadata", json::object()},
              {"sessionId", session_id}}
      .dump();
}

std::string AdvertiseJson(const std::vector<Channel>& channels) {
  json list = json::array();
  for (const Channel& c : channels) {
    list.push_back({{"id", c.id},
                    {"topic", c.topic},
                    {"encoding", c.encoding},
                    {"schemaName", c.schema_name},
                    {"schemaEncoding", c.schema_encoding},
                    {"schema", c.schema}});
  }
  return json{{"op", "advertise"}, {"channels", list}}.dump();
}

std::string StatusJson(StatusLevel level, const std::string& message, const std::string& id) {
  json j = {{"op", "status"}, {"level", static_cast<int>(level)}, {"message", message}};
  if (!id.empty()) j["id"] = id;
  // A client's bytes quoted in a message may be invalid UTF-8: replace, never throw.
  return j.dump(-1, ' ', false, json::error_handler_t::replace);
}

std::string MessageDataFrame(uint32_t subscription_id, uint64_t timestamp_ns,
                             const std::string& payload) {
  std::string out;
  out.reserve(kMessageDataHeaderBytes + payload.size());
  out.push_back('\x01');
  AppendLe(out, subscription_id, 4);
  AppendLe(out, timestamp_ns, 8);
  out += payload;
  return out;
}

std::string ParseClientText(const std::string& text, ClientRequest* request) {
  const json j = json::parse(text, nullptr, /*allow_exceptions=*/false);
  if (j.is_discarded()) return "message is not valid JSON";
  if (!j.is_object()) return "message is not a JSON object";
  const auto op = j.find("op");
  if (op == j.end() || !op->is_string()) return "message has no string \"op\"";
  const std::string name = op->get<std::string>();
  ClientRequest r;
  if (name == "subscribe") {
    r.op = ClientRequest::Op::kSubscribe;
    const auto subs = j.find("subscriptions");
    if (subs == j.end() || !subs->is_array())
      return "subscribe: \"subscriptions\" must be an array";
    for (const json& s : *subs) {
      if (!s.is_object())
        return "subscribe: each subscription must be an object {\"id\", \"channelId\"}";
      Subscription sub;
      if (std::string e = ReadU32(s, "id", "subscribe", &sub.id); !e.empty()) return e;
      if (std::string e = ReadU32(s, "channelId", "subscribe", &sub.channel_id); !e.empty())
        return e;
      r.subscribe.push_back(sub);
    }
  } else if (name == "unsubscribe") {
    r.op = ClientRequest::Op::kUnsubscribe;
    const auto ids = j.find("subscriptionIds");
    if (ids == j.end() || !ids->is_array())
      return "unsubscribe: \"subscriptionIds\" must be an array";
    for (const json& id : *ids) {
      if (!id.is_number_unsigned() || id.get<uint64_t>() > std::numeric_limits<uint32_t>::max()) {
        return "unsubscribe: subscription ids must be integers in 0..4294967295, got " + id.dump();
      }
      r.unsubscribe.push_back(static_cast<uint32_t>(id.get<uint64_t>()));
    }
  } else {
    // advertise (client publishing), parameters, services, connection graph, assets: this
    // server declares none of those capabilities, and nothing from a client reaches DDS.
    return "op \"" + name +
           "\" is not supported: this server only streams (no capabilities); use subscribe or "
           "unsubscribe";
  }
  *request = std::move(r);
  return "";
}

}  // namespace dsim::bridge
