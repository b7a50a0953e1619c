#pragma once
// The Foxglove WebSocket protocol v1 (subprotocols foxglove.websocket.v1 and foxglove.sdk.v1),
// the part dsim's bridge speaks: the server's JSON messages (serverInfo, advertise, status),
// the binary MessageData and Time frames, the client's subscribe / unsubscribe, and client
// publishing (the clientPublish capability: the client's advertise / unadvertise and its binary
// Client Message Data). No sockets here (bridge/server.h carries the bytes); everything from a
// client is untrusted and parsed into a request or a reason it was refused.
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

// capabilities: e.g. "clientPublish", "time"; supported_encodings: the encodings a client may
// publish in (sent only with clientPublish).
std::string ServerInfoJson(const std::string& name, const std::string& session_id,
                           const std::vector<std::string>& capabilities = {},
                           const std::vector<std::string>& supported_encodings = {});
std::string AdvertiseJson(const std::vector<Channel>& channels);
// `id` (may be empty): a newer status with the same id replaces the older one in the client.
std::string StatusJson(StatusLevel level, const std::string& message, const std::string& id = "");

// The MessageData frame: 0x01 | u32 subscription id | u64 timestamp (ns) | payload, integers
// little-endian.
inline constexpr size_t kMessageDataHeaderBytes = 13;
std::string MessageDataFrame(uint32_t subscription_id, uint64_t timestamp_ns,
                             const std::string& payload);

// The Time frame: 0x02 | u64 timestamp (ns), little-endian (the time capability: the server's
// clock, the same one MessageData timestamps are on).
inline constexpr size_t kTimeFrameBytes = 9;
std::string TimeFrame(uint64_t timestamp_ns);

struct Subscription {
  uint32_t id = 0;  // chosen by the client
  uint32_t channel_id = 0;
};

// A channel a client advertises to publish on (the spec's Client Advertise entry).
struct ClientChannel {
  uint32_t id = 0;  // chosen by the client
  std::string topic;
  std::string encoding;
  std::string schema_name;  // may be empty
};

// A client's text message, parsed.
struct ClientRequest {
  enum class Op { kSubscribe, kUnsubscribe, kAdvertise, kUnadvertise };
  Op op = Op::kSubscribe;
  std::vector<Subscription> subscribe;   // kSubscribe
  std::vector<uint32_t> unsubscribe;     // kUnsubscribe: subscription ids; kUnadvertise: channels
  std::vector<ClientChannel> advertise;  // kAdvertise
};

// Parses a client's text message. Returns "" and fills *request, or the reason it is refused
// (not JSON, not an object, no "op", an op the bridge does not support, a missing or
// out-of-range field), fit for a status error.
std::string ParseClientText(const std::string& text, ClientRequest* request);

// A client's binary message as Client Message Data (0x01 | u32 channel id | payload). Returns ""
// and fills *channel_id and *payload_offset, or why it is refused (empty, another opcode, shorter
// than its 5-byte header).
inline constexpr size_t kClientMessageDataHeaderBytes = 5;
std::string ParseClientBinary(const std::string& bytes, uint32_t* channel_id,
                              size_t* payload_offset);

// Whether `given` equals `expected`, in time that depends on their lengths only, not on where
// they differ (a secret compared byte by byte leaks its prefix through the time it takes).
bool TokenMatches(const std::string& expected, const std::string& given);

// The value of `key` in a request target's query ("/?token=abc&x=1" -> "abc" for "token"),
// percent-decoded; "" when absent or malformed.
std::string QueryValue(const std::string& target, const std::string& key);

}  // namespace dsim::bridge
