#pragma once
// The bridge's socket: one TCP port that speaks WebSocket (websocketpp on standalone asio)
// for Foxglove clients and HTTP GET for the static files of the browser viewer
// (bridge/static_files.h). One event-loop thread runs Run(); every Hub call happens on it.
// Other threads hand work to it with Post(). websocketpp stays out of this header.
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <string>

#include "bridge/hub.h"
#include "bridge/static_files.h"

namespace dsim::bridge {

struct ServerOptions {
  std::string address = "127.0.0.1";
  uint16_t port = 8765;  // 0: any free port (port() tells which)
  std::string www_dir;   // static files; empty: no HTTP files (404)
  size_t max_message_bytes = size_t{1}
                             << 20;  // a larger client message closes the connection (1009)
  double pump_interval_s = 0.005;    // how often slow clients' queues are retried
  // Per frame in the socket's cost (Transport::Held): bytes + this.
  size_t frame_overhead_bytes = kFrameOverheadBytes;
  // Non-empty: every request (the WebSocket handshake and every HTTP GET) must present it, as
  // `?token=` in its target, an `Authorization: Bearer` header or the cookie dsim_token (set by
  // the answer to a GET that gave a valid `?token=`, so that a page's own requests carry it);
  // else it is answered 401 and nothing else. Compared in constant time (TokenMatches).
  std::string token;
  // Files made in memory, by exact path ("/sounds/snare.wav"), served before --www's.
  std::map<std::string, StaticFile> generated;
};

class Server : public Transport {
 public:
  // Binds and listens; throws std::runtime_error naming the address when it cannot.
  explicit Server(const ServerOptions& options);
  ~Server() override;
  Server(const Server&) = delete;
  Server& operator=(const Server&) = delete;

  // The hub that handles connections; set before Run().
  void SetHub(Hub* hub);
  uint16_t port() const;

  // Runs the event loop until Stop(). Call from one thread.
  void Run();
  // Thread-safe: runs f on the event loop.
  void Post(std::function<void()> f);
  // Thread-safe: closes every connection (1001 going away) and ends Run().
  void Stop();

  // Transport, for the hub (event loop only).
  size_t Buffered(ConnectionId id) override;
  size_t Held(ConnectionId id) override;
  uint64_t Written(ConnectionId id) override;
  void Send(ConnectionId id, const Frame& frame) override;
  void Close(ConnectionId id, uint16_t code, const std::string& reason) override;

  uint64_t http_requests() const;
  // Requests answered 401 for want of the token (handshakes and HTTP GETs).
  uint64_t unauthorized() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace dsim::bridge
