#include "bridge/server.h"

#include <atomic>
#include <chrono>
#include <deque>
#include <iostream>
#include <map>
#include <stdexcept>
#include <websocketpp/config/asio_no_tls.hpp>
#include <websocketpp/server.hpp>

#include "bridge/protocol.h"
#include "bridge/static_files.h"

namespace dsim::bridge {
namespace {

using WsServer = websocketpp::server<websocketpp::config::asio>;
using websocketpp::connection_hdl;

// RFC 6455 limits a close reason to 123 bytes.
std::string CloseReason(const std::string& reason) { return reason.substr(0, 123); }

// The frames websocketpp holds for one connection, oldest first, tracked from outside: it
// tells only its queue's bytes (get_buffered_amount), not the write in flight. A write takes
// the whole queue at once and the next one starts only after it completed, so when frames are
// seen to have left the queue, the batch that left it before has been written. Frames are
// counted held from Send until then: a batch is counted until the next one starts (an
// overestimate while the client keeps up; exact for a client that stopped reading, whose
// write never completes).
class SocketFrames {
 public:
  void Sent(size_t bytes) {
    sizes_.push_back(bytes);
    bytes_ += bytes;
    queued_bytes_ += bytes;
  }
  // The cost of the frames held, given the queue's bytes now.
  size_t Held(size_t queued_bytes, size_t overhead) {
    if (queued_bytes < queued_bytes_) {
      // Frames left the queue: a write began, so the one before it (the batch counted in
      // flight) is done.
      for (; in_flight_ > 0; --in_flight_) {
        bytes_ -= sizes_.front();
        sizes_.pop_front();
        ++written_;
      }
      // The queue is a suffix of what was sent: the frames from its old start up to the
      // bytes it holds now are in the write that began.
      size_t first_queued = sizes_.size() - QueuedFrames();
      while (queued_bytes_ > queued_bytes && first_queued < sizes_.size()) {
        queued_bytes_ -= sizes_[first_queued++];
        ++in_flight_;
      }
    }
    return bytes_ + sizes_.size() * overhead;
  }
  // Frames known written (as of the last Held).
  uint64_t written() const { return written_; }

 private:
  size_t QueuedFrames() const { return sizes_.size() - in_flight_; }
  std::deque<size_t> sizes_;  // the in-flight batch, then the queue
  size_t in_flight_ = 0;      // frames at the front of sizes_
  size_t bytes_ = 0;          // of sizes_
  size_t queued_bytes_ = 0;   // of the queue (sizes_ after in_flight_)
  uint64_t written_ = 0;
};

}  // namespace

struct Server::Impl {
  ServerOptions options;
  WsServer ws;
  Hub* hub = nullptr;
  std::map<ConnectionId, connection_hdl> connections;
  std::map<connection_hdl, ConnectionId, std::owner_less<connection_hdl>> ids;
  std::map<ConnectionId, SocketFrames> socket_frames;
  ConnectionId next_id = 1;
  std::unique_ptr<asio::steady_timer> pump_timer;
  std::atomic<uint64_t> http_requests{0};
  std::atomic<uint64_t> unauthorized{0};
  bool stopping = false;

  WsServer::connection_ptr Connection(ConnectionId id) {
    const auto it = connections.find(id);
    if (it == connections.end()) return nullptr;
    std::error_code ec;
    WsServer::connection_ptr con = ws.get_con_from_hdl(it->second, ec);
    return ec ? nullptr : con;
  }

  void SchedulePump() {
    pump_timer->expires_after(std::chrono::duration_cast<std::chrono::steady_clock::duration>(
        std::chrono::duration<double>(options.pump_interval_s)));
    pump_timer->async_wait([this](const std::error_code& ec) {
      if (ec || stopping) return;
      if (hub) hub->PumpAll();
      SchedulePump();
    });
  }

  // Whether the request presents the token (always, without one); the token it gave in its
  // query, if any, into *from_query.
  bool Authorized(const WsServer::connection_ptr& con, bool* from_query = nullptr) {
    if (options.token.empty()) return true;
    const std::string q = QueryValue(con->get_resource(), "token");
    if (!q.empty() && TokenMatches(options.token, q)) {
      if (from_query) *from_query = true;
      return true;
    }
    const std::string auth = con->get_request_header("Authorization");
    const std::string bearer = "Bearer ";
    if (auth.compare(0, bearer.size(), bearer) == 0 &&
        TokenMatches(options.token, auth.substr(bearer.size())))
      return true;
    const std::string cookies = con->get_request_header("Cookie");
    for (size_t at = 0; at < cookies.size();) {
      size_t end = cookies.find(';', at);
      if (end == std::string::npos) end = cookies.size();
      std::string c = cookies.substr(at, end - at);
      c.erase(0, c.find_first_not_of(' '));
      const std::string name = "dsim_token=";
      if (c.compare(0, name.size(), name) == 0 &&
          TokenMatches(options.token, c.substr(name.size())))
        return true;
      at = end + 1;
    }
    ++unauthorized;
    return false;
  }

  bool OnValidate(connection_hdl h) {
    WsServer::connection_ptr con = ws.get_con_from_hdl(h);
    if (!Authorized(con)) {
      con->set_status(websocketpp::http::status_code::unauthorized);
      con->set_body("this bridge needs its token: ?token=... or Authorization: Bearer ...\n");
      return false;
    }
    const std::string chosen = ChooseSubprotocol(con->get_requested_subprotocols());
    if (hub && hub->Full()) {
      con->set_status(websocketpp::http::status_code::service_unavailable);
      con->set_body(
          "this bridge serves as many clients as its memory budget allows"
          " (--memory-budget / --send-buffer); try again later\n");
      return false;
    }
    if (chosen.empty()) {
      con->set_status(websocketpp::http::status_code::bad_request);
      con->set_body(std::string("offer the subprotocol ") + kSubprotocolV1 + " or " +
                    kSubprotocolSdk + "\n");
      return false;
    }
    con->select_subprotocol(chosen);
    return true;
  }

  void OnHttp(connection_hdl h) {
    ++http_requests;
    WsServer::connection_ptr con = ws.get_con_from_hdl(h);
    bool from_query = false;
    if (!Authorized(con, &from_query)) {
      con->set_status(websocketpp::http::status_code::unauthorized);
      con->append_header("Content-Type", "text/plain; charset=utf-8");
      con->set_body("this bridge needs its token: open the page as /?token=...\n");
      return;
    }
    if (from_query) {
      con->append_header("Set-Cookie",
                         "dsim_token=" + options.token + "; Path=/; HttpOnly; SameSite=Strict");
    }
    const std::string resource = con->get_resource();
    const auto g = options.generated.find(resource.substr(0, resource.find('?')));
    const std::string method = con->get_request().get_method();
    const StaticFile f =
        g != options.generated.end() && (method == "GET" || method == "HEAD") ? g->second
        : options.www_dir.empty()
            ? StaticFile{404, "text/plain; charset=utf-8", "this bridge serves no files (--www)\n"}
            : ServeStatic(options.www_dir, method, resource);
    con->set_status(static_cast<websocketpp::http::status_code::value>(f.status));
    con->append_header("Content-Type", f.content_type);
    con->append_header("X-Content-Type-Options", "nosniff");
    con->append_header("Cache-Control", "no-cache");
    con->set_body(f.body);
  }

  void OnOpen(connection_hdl h) {
    const ConnectionId id = next_id++;
    connections[id] = h;
    ids[h] = id;
    std::string remote = "?";
    std::error_code ec;
    if (WsServer::connection_ptr con = ws.get_con_from_hdl(h, ec); !ec)
      remote = con->get_remote_endpoint();
    if (hub) hub->Open(id, remote);
  }

  void OnGone(connection_hdl h) {
    const auto it = ids.find(h);
    if (it == ids.end()) return;
    const ConnectionId id = it->second;
    ids.erase(it);
    connections.erase(id);
    socket_frames.erase(id);
    if (hub) hub->Closed(id);
  }

  void OnMessage(connection_hdl h, WsServer::message_ptr msg) {
    const auto it = ids.find(h);
    if (it == ids.end() || !hub) return;
    if (msg->get_opcode() == websocketpp::frame::opcode::text) {
      hub->OnText(it->second, msg->get_payload());
    } else {
      hub->OnBinary(it->second, msg->get_payload());
    }
  }
};

Server::Server(const ServerOptions& options) : impl_(std::make_unique<Impl>()) {
  impl_->options = options;
  WsServer& ws = impl_->ws;
  ws.clear_access_channels(websocketpp::log::alevel::all);
  ws.clear_error_channels(websocketpp::log::elevel::all);
  ws.set_error_channels(websocketpp::log::elevel::fatal);
  ws.get_alog().set_ostream(&std::cerr);
  ws.get_elog().set_ostream(&std::cerr);
  ws.init_asio();
  ws.set_reuse_addr(true);
  ws.set_max_message_size(options.max_message_bytes);
  ws.set_max_http_body_size(64 * 1024);
  // Latency: no Nagle delay on small frames, else a frame sent while the previous one is not
  // yet acknowledged waits for the client's delayed ACK (up to 40 ms). Set after the accept
  // (the socket-init handler runs before it, on a socket not yet open, where it does nothing).
  ws.set_tcp_post_init_handler([this](connection_hdl h) {
    std::error_code ec;
    WsServer::connection_ptr con = impl_->ws.get_con_from_hdl(h, ec);
    if (!ec) con->get_raw_socket().set_option(asio::ip::tcp::no_delay(true), ec);
  });
  ws.set_validate_handler([this](connection_hdl h) { return impl_->OnValidate(h); });
  ws.set_http_handler([this](connection_hdl h) { impl_->OnHttp(h); });
  ws.set_open_handler([this](connection_hdl h) { impl_->OnOpen(h); });
  ws.set_close_handler([this](connection_hdl h) { impl_->OnGone(h); });
  ws.set_fail_handler([this](connection_hdl h) { impl_->OnGone(h); });
  ws.set_message_handler(
      [this](connection_hdl h, WsServer::message_ptr m) { impl_->OnMessage(h, m); });
  std::error_code ec;
  const asio::ip::address addr = asio::ip::make_address(options.address, ec);
  if (ec)
    throw std::runtime_error("bridge: --address " + options.address + " is not an IP address");
  ws.listen(asio::ip::tcp::endpoint(addr, options.port), ec);
  if (ec) {
    throw std::runtime_error("bridge: cannot listen on " + options.address + ":" +
                             std::to_string(options.port) + ": " + ec.message());
  }
  ws.start_accept(ec);
  if (ec)
    throw std::runtime_error("bridge: cannot accept on " + options.address + ": " + ec.message());
  impl_->pump_timer = std::make_unique<asio::steady_timer>(ws.get_io_service());
}

Server::~Server() = default;

void Server::SetHub(Hub* hub) { impl_->hub = hub; }

uint16_t Server::port() const {
  std::error_code ec;
  const auto ep = impl_->ws.get_local_endpoint(ec);
  return ec ? 0 : ep.port();
}

void Server::Run() {
  impl_->SchedulePump();
  impl_->ws.run();
}

void Server::Post(std::function<void()> f) { asio::post(impl_->ws.get_io_service(), std::move(f)); }

void Server::Stop() {
  Post([this] {
    Impl& m = *impl_;
    if (m.stopping) return;
    m.stopping = true;
    m.pump_timer->cancel();
    std::error_code ec;
    m.ws.stop_listening(ec);
    for (const auto& [id, h] : std::map<ConnectionId, connection_hdl>(m.connections)) {
      m.ws.close(h, websocketpp::close::status::going_away, "bridge stopping", ec);
    }
    // Connections that do not finish the closing handshake do not hold the loop for long.
    auto deadline =
        std::make_shared<asio::steady_timer>(m.ws.get_io_service(), std::chrono::seconds(1));
    deadline->async_wait([this, deadline](const std::error_code&) { impl_->ws.stop(); });
  });
}

size_t Server::Buffered(ConnectionId id) {
  WsServer::connection_ptr con = impl_->Connection(id);
  return con ? con->get_buffered_amount() : 0;
}

size_t Server::Held(ConnectionId id) {
  WsServer::connection_ptr con = impl_->Connection(id);
  if (!con) return 0;
  return impl_->socket_frames[id].Held(con->get_buffered_amount(),
                                       impl_->options.frame_overhead_bytes);
}

uint64_t Server::Written(ConnectionId id) {
  Held(id);  // brings the count up to date
  const auto it = impl_->socket_frames.find(id);
  return it == impl_->socket_frames.end() ? 0 : it->second.written();
}

void Server::Send(ConnectionId id, const Frame& frame) {
  WsServer::connection_ptr con = impl_->Connection(id);
  if (!con) return;
  // An error here is a connection on its way out: its close handler tells the hub.
  // Counted before the send: websocketpp may begin the write inside it.
  impl_->socket_frames[id].Sent(frame.bytes.size());
  con->send(frame.bytes,
            frame.binary ? websocketpp::frame::opcode::binary : websocketpp::frame::opcode::text);
}

void Server::Close(ConnectionId id, uint16_t code, const std::string& reason) {
  WsServer::connection_ptr con = impl_->Connection(id);
  if (!con) return;
  std::error_code ec;
  con->close(code, CloseReason(reason), ec);
}

uint64_t Server::http_requests() const { return impl_->http_requests; }

uint64_t Server::unauthorized() const { return impl_->unauthorized; }

}  // namespace dsim::bridge
