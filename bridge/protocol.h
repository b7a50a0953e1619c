#pragma once
// The Foxglove WebSocket protocol v1 (subprotocols foxglove.websocket.v1 and foxglove.sdk.v1),
// the part dsim's bridge speaks: the server's JSON messages (serverInfo, advertise, status),
// the binary MessageData frame, and the client's subscribe / unsubscribe. No sockets here
// (bridge/server.h carries the bytes); everything from a client is untrusted and parsed into a
// request or a reason it was refused.
#include <cstdint>
#include <string>
#include <vector>

namespace dsim::bridge {

// The subprotocols the bridge accepts; it answers with the first one the client offered.
inline constexpr const char* kSubprotocolV1 = "foxglove.websocket.v1";
inline constexpr const char* kSubprotocolSdk = "foxglove.sdk.v1";
// The first of `offered` that the bridge speaks, or "" when none.
std::string ChooseSubprotocol(const std::vector<std::string>& offered);

// One advertised channel (the spec's "Advertise" entry).
struct Channel {
  uint32_t id = 0;
  std::string topic;
  std::string encoding;         // "cdr" or "json"
  std::string schema_name;      // "dsim::ModalState", "foxglove.SceneUpdate", ...
  std::string schema_encoding;  // "omgidl" or "jsonschema"
  std::string schema;
};

enum class StatusLevel { kInfo = 0, kWarning = 1, kError = 2 };

std::string ServerInfoJson(const std::string& name, const std::string& session_id);
std::string AdvertiseJson(const std::vector<Channel>& channels);
// `id` (may be empty): a newer status with the same id replaces the older one in the client.
std::string StatusJson(StatusLevel level, const std::string& message, const std::string& id = "");

// The MessageData frame: 0x01 | u32 subscription id | u64 timestamp (ns) | payload, integers
// little-endian.
inline constexpr size_t kMessageDataHeaderBytes = 13;
std::string MessageDataFrame(uint32_t subscription_id, uint64_t timestamp_ns,
                             const std::string& payload);

struct Subscription {
  uint32_t id = 0;  // chosen by the client
  uint32_t channel_id = 0;
};

// A client's text message, parsed.
struct ClientRequest {
  enum class Op { kSubscribe, kUnsubscribe };
  Op op = Op::kSubscribe;
  std::vector<Subscription> subscribe;  // kSubscribe
  std::vector<uint32_t> unsubscribe;    // kUnsubscribe: subscription ids
};

// Parses a client's text message. Returns "" and fills *request, or the reason it is refused
// (not JSON, not an object, no "op", an op the bridge does not support, a missing or
// out-of-range field), fit for a status error.
std::string ParseClientText(const std::string& text, ClientRequest* request);

}  // namespace dsim::bridge
