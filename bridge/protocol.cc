#include "bridge/protocol.h"

#include <algorithm>
#include <cctype>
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

std::string ServerInfoJson(const std::string& name, const std::string& session_id,
                           const std::vector<std::string>& capabilities,
                           const std::vector<std::string>& supported_encodings) {
  json j = {{"op", "serverInfo"},
            {"name", name},
            {"capabilities", capabilities},
            {"metadata", json::object()},
            {"sessionId", session_id}};
  if (std::find(capabilities.begin(), capabilities.end(), "clientPublish") != capabilities.end())
    j["supportedEncodings"] = supported_encodings;
  return j.dump();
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

std::string TimeFrame(uint64_t timestamp_ns) {
  std::string out;
  out.reserve(kTimeFrameBytes);
  out.push_back('\x02');
  AppendLe(out, timestamp_ns, 8);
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
  } else if (name == "advertise") {
    r.op = ClientRequest::Op::kAdvertise;
    const auto chs = j.find("channels");
    if (chs == j.end() || !chs->is_array()) return "advertise: \"channels\" must be an array";
    for (const json& c : *chs) {
      if (!c.is_object())
        return "advertise: each channel must be an object {\"id\", \"topic\", \"encoding\", "
               "\"schemaName\"}";
      ClientChannel ch;
      if (std::string e = ReadU32(c, "id", "advertise", &ch.id); !e.empty()) return e;
      for (auto [field, out] : {std::pair<const char*, std::string*>{"topic", &ch.topic},
                                {"encoding", &ch.encoding},
                                {"schemaName", &ch.schema_name}}) {
        const auto f = c.find(field);
        if (f == c.end()) {
          if (std::string(field) == "schemaName") continue;
          return std::string("advertise: channel ") + std::to_string(ch.id) + " has no \"" + field +
                 "\"";
        }
        if (!f->is_string())
          return std::string("advertise: \"") + field + "\" of channel " + std::to_string(ch.id) +
                 " must be a string";
        *out = f->get<std::string>();
      }
      r.advertise.push_back(std::move(ch));
    }
  } else if (name == "unadvertise") {
    r.op = ClientRequest::Op::kUnadvertise;
    const auto ids = j.find("channelIds");
    if (ids == j.end() || !ids->is_array()) return "unadvertise: \"channelIds\" must be an array";
    for (const json& id : *ids) {
      if (!id.is_number_unsigned() || id.get<uint64_t>() > std::numeric_limits<uint32_t>::max())
        return "unadvertise: channel ids must be integers in 0..4294967295, got " + id.dump();
      r.unsubscribe.push_back(static_cast<uint32_t>(id.get<uint64_t>()));
    }
  } else {
    // parameters, services, connection graph, assets: this server declares none of those
    // capabilities.
    return "op \"" + name +
           "\" is not supported: this server streams and takes client publishing only; use "
           "subscribe, unsubscribe, advertise or unadvertise";
  }
  *request = std::move(r);
  return "";
}

}  // namespace dsim::bridge

namespace dsim::bridge {

std::string ParseClientBinary(const std::string& bytes, uint32_t* channel_id,
                              size_t* payload_offset) {
  if (bytes.empty()) return "empty binary message";
  if (bytes[0] != '\x01') {
    return "binary message with opcode " + std::to_string(static_cast<uint8_t>(bytes[0])) +
           " refused: this server takes Client Message Data (0x01) only (no services)";
  }
  if (bytes.size() < kClientMessageDataHeaderBytes) {
    return "Client Message Data of " + std::to_string(bytes.size()) +
           " bytes is shorter than its 5-byte header";
  }
  uint32_t id = 0;
  for (int i = 0; i < 4; ++i)
    id |= static_cast<uint32_t>(static_cast<uint8_t>(bytes[1 + i])) << (8 * i);
  *channel_id = id;
  *payload_offset = kClientMessageDataHeaderBytes;
  return "";
}

bool TokenMatches(const std::string& expected, const std::string& given) {
  // Every byte of the longer one is visited whatever the contents.
  const size_t n = std::max(expected.size(), given.size());
  unsigned diff = expected.size() == given.size() ? 0u : 1u;
  for (size_t i = 0; i < n; ++i) {
    const unsigned a = i < expected.size() ? static_cast<uint8_t>(expected[i]) : 0u;
    const unsigned b = i < given.size() ? static_cast<uint8_t>(given[i]) : 0u;
    diff |= a ^ b;
  }
  return diff == 0 && !expected.empty();
}

std::string QueryValue(const std::string& target, const std::string& key) {
  const size_t q = target.find('?');
  if (q == std::string::npos) return "";
  size_t at = q + 1;
  while (at <= target.size()) {
    size_t end = target.find('&', at);
    if (end == std::string::npos) end = target.size();
    const std::string pair = target.substr(at, end - at);
    const size_t eq = pair.find('=');
    if (eq != std::string::npos && pair.substr(0, eq) == key) {
      std::string out;
      const std::string raw = pair.substr(eq + 1);
      for (size_t i = 0; i < raw.size(); ++i) {
        if (raw[i] == '%' && i + 2 < raw.size()) {
          const std::string hex = raw.substr(i + 1, 2);
          if (!std::isxdigit(static_cast<unsigned char>(hex[0])) ||
              !std::isxdigit(static_cast<unsigned char>(hex[1])))
            return "";
          out.push_back(static_cast<char>(std::stoi(hex, nullptr, 16)));
          i += 2;
        } else if (raw[i] == '%') {
          return "";
        } else {
          out.push_back(raw[i] == '+' ? ' ' : raw[i]);
        }
      }
      return out;
    }
    at = end + 1;
  }
  return "";
}

}  // namespace dsim::bridge
