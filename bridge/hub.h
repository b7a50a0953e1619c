#pragma once
// The bridge's protocol state, apart from the socket: the channel table, each client's
// subscriptions and send queue (bridge/send_queue.h), and the latest message of every
// instance of the cached channels, which a client gets when it subscribes (a late joiner sees
// every object's model and latest state at once, as a transient-local DDS reader does).
//
// Client publishing (the clientPublish capability), where HubOptions names client topics: a
// client advertises a channel on one of those topics (its encoding and schema name as the
// topic's), and each Client Message Data on it is handed to the ClientSink, which validates it
// like any received sample and writes it to DDS or says why not. Every message is counted:
// accepted, rejected by kind (a foreign channel, a malformed or out-of-range payload), or dropped
// by the connection's rate limit (a token bucket of client_rate_hz, client_burst deep); the
// client is told of rejections and of the limit in status messages, at most once a second
// each. Nothing is buffered: a message is taken or dropped when it arrives.
//
// Single-threaded: every call comes from the server's event loop. The socket is behind
// Transport, which the server implements with websocketpp. Whatever else a client sends is
// answered with a status message (or, past the send limit, a close).
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "bridge/protocol.h"
#include "bridge/send_queue.h"

namespace dsim::bridge {

using ConnectionId = uint64_t;

class Transport {
 public:
  virtual ~Transport() = default;
  // Bytes in the connection's socket queue, not yet in a write (the hand-off rule's input).
  virtual size_t Buffered(ConnectionId id) = 0;
  // Heap cost (bytes plus SendQueue's per-frame overhead) of every frame the socket holds:
  // its queue and the write in flight (the send budget's input).
  virtual size_t Held(ConnectionId id) = 0;
  // Frames of the connection known to be written to the client's socket so far (monotonic).
  virtual uint64_t Written(ConnectionId id) = 0;
  virtual void Send(ConnectionId id, const Frame& frame) = 0;
  virtual void Close(ConnectionId id, uint16_t code, const std::string& reason) = 0;
};

// A topic clients may publish on.
struct ClientTopic {
  std::string topic;        // "SensorSample"
  std::string schema_name;  // "dsim::SensorSample": what a client's advertise must name
  std::string encoding = "cdr";
};

// What the sink made of a client's message: kind "" taken, else the rejection's kind (counted
// per kind: "malformed", "foreign_sensor", "out_of_range", ...) and a sentence for the client.
struct ClientVerdict {
  std::string kind;
  std::string detail;
};

// Where client messages go (the bridge's DDS writers). Event loop only.
class ClientSink {
 public:
  virtual ~ClientSink() = default;
  // A message on a channel the connection advertised on a client topic.
  virtual ClientVerdict Take(ConnectionId id, const ClientChannel& channel, const char* payload,
                             size_t size) = 0;
  // The connection is gone: forget what was kept for it.
  virtual void Closed(ConnectionId id) = 0;
};

struct HubOptions {
  std::string server_name = "dsim bridge";
  std::string session_id;
  size_t send_limit_bytes = size_t{8} << 20;  // heap cost per connection (bridge/send_queue.h)
  size_t frame_overhead_bytes = kFrameOverheadBytes;
  // Connections served at once; a client past it is refused (Full()). 0: no limit.
  size_t max_connections = 0;
  double drop_notice_interval_s = 1.0;  // at most one "dropped" warning per this
  std::function<double()> clock;        // seconds, monotonic; default steady_clock
  // Client publishing: none without topics and a sink.
  std::vector<ClientTopic> client_topics;
  ClientSink* client_sink = nullptr;
  double client_rate_hz = 1000;    // messages per second per connection, sustained
  double client_burst = 250;       // and in one burst
  size_t max_client_channels = 8;  // advertised at once per connection
  bool time_capability = true;     // "time": PublishTime frames
};

// Client messages over the hub's life.
struct ClientCounts {
  uint64_t accepted = 0;
  uint64_t rate_limited = 0;
  std::map<std::string, uint64_t> rejected;  // by kind
};

struct ConnectionStats {
  std::string remote;
  uint64_t forwarded = 0;  // data messages handed to the socket
  uint64_t forwarded_bytes = 0;
  uint64_t dropped = 0;  // data messages dropped by the send limit
  uint64_t dropped_bytes = 0;
  uint64_t refused = 0;              // client messages answered with a status error
  uint64_t client_accepted = 0;      // client-published messages taken
  uint64_t client_rejected = 0;      // refused: foreign channel, malformed, out of range
  uint64_t client_rate_limited = 0;  // dropped by the rate limit
  size_t peak_held_bytes = 0;        // the most its queue and socket held at once (heap cost)
  bool open = true;
};

class Hub {
 public:
  // Channel ids must be unique and non-zero; throws std::invalid_argument otherwise.
  Hub(std::vector<Channel> channels, HubOptions options, Transport* transport);

  const std::vector<Channel>& channels() const { return channels_; }
  const Channel* FindChannel(uint32_t id) const;

  // A new connection: sends serverInfo, then one advertise of every channel.
  void Open(ConnectionId id, const std::string& remote);
  // True when a new connection would pass max_connections (the server refuses it).
  bool Full() const;
  // The connection is gone (closed by either side).
  void Closed(ConnectionId id);
  void OnText(ConnectionId id, const std::string& text);
  // Client Message Data on an advertised client channel goes to the sink; anything else is
  // refused and counted.
  void OnBinary(ConnectionId id, const std::string& bytes);
  // The server's time (ns) to every connection (the time capability), as a droppable frame.
  void PublishTime(uint64_t timestamp_ns);
  bool client_publishing() const {
    return options_.client_sink != nullptr && !options_.client_topics.empty();
  }
  const ClientCounts& client_counts() const { return client_counts_; }

  // A message on `channel` to every subscriber, timestamp in ns. With `instance` non-empty
  // it also becomes that instance's cached message (Remember).
  void Publish(uint32_t channel, uint64_t timestamp_ns, const std::string& payload,
               const std::string& instance = "");
  // Only caches: the message a new subscriber of `channel` gets for `instance`.
  void Remember(uint32_t channel, uint64_t timestamp_ns, const std::string& payload,
                const std::string& instance);
  size_t cached(uint32_t channel) const;

  // Feeds the sockets that have room again (the server calls it periodically).
  void PumpAll();

  int subscribers(uint32_t channel) const;
  uint64_t published(uint32_t channel) const;
  // Every connection seen, in the order they opened.
  std::vector<ConnectionStats> Stats() const;
  size_t waiting_bytes(ConnectionId id) const;
  // Heap cost of what every open connection's queue and socket hold now.
  size_t HeldBytes() const;
  size_t connections() const { return sessions_.size(); }

 private:
  struct Session {
    Session(size_t limit, size_t overhead) : queue(limit, overhead) {}
    SendQueue queue;
    std::map<uint32_t, uint32_t> channel_of;       // subscription id -> channel
    std::map<uint32_t, uint32_t> subscription_of;  // channel -> subscription id
    size_t stats_index = 0;
    uint64_t noticed_drops = 0;
    uint64_t written_at_notice = 0;  // Written() when the last warning was queued
    double last_notice_s = -1e300;
    bool closing = false;  // closed for the send limit; Closed() follows from the server
    std::map<uint32_t, ClientChannel> client_channels;  // advertised by the client
    double tokens = 0;                                  // the rate limit's bucket
    double tokens_at_s = 0;
    uint64_t rejected_unnoticed = 0, limited_unnoticed = 0;
    double reject_notice_s = -1e300, limit_notice_s = -1e300;
  };
  struct Cached {
    uint64_t timestamp_ns = 0;
    std::string payload;
  };

  void Subscribe(ConnectionId id, Session& s, const std::vector<Subscription>& subs);
  void Unsubscribe(ConnectionId id, Session& s, const std::vector<uint32_t>& ids);
  void Refuse(ConnectionId id, Session& s, const std::string& why);
  void Advertise(ConnectionId id, Session& s, const std::vector<ClientChannel>& channels);
  void Unadvertise(ConnectionId id, Session& s, const std::vector<uint32_t>& ids);
  // A client message refused (counted under `kind`); the client hears of it at most once a second.
  void RejectClient(ConnectionId id, Session& s, const std::string& kind, const std::string& why);
  bool TakeToken(Session& s);
  // Queues a frame and feeds the socket; closes the connection past the limit. Returns false
  // when the connection was closed.
  bool Enqueue(ConnectionId id, Session& s, Frame frame);
  void SendData(ConnectionId id, Session& s, uint32_t subscription, uint64_t timestamp_ns,
                const std::string& payload);
  void Pump(ConnectionId id, Session& s);

  std::vector<Channel> channels_;
  HubOptions options_;
  Transport* transport_;
  std::map<ConnectionId, Session> sessions_;
  std::vector<ConnectionStats> stats_;
  std::map<uint32_t, std::map<std::string, Cached>> cache_;
  std::map<uint32_t, uint64_t> published_;
  ClientCounts client_counts_;
};

}  // namespace dsim::bridge
