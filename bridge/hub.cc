#include "bridge/hub.h"

#include <algorithm>
#include <chrono>
#include <set>
#include <stdexcept>

namespace dsim::bridge {
namespace {

// WebSocket close codes (RFC 6455 section 7.4.1).
constexpr uint16_t kClosePolicyViolation = 1008;

double SteadySeconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

}  // namespace

Hub::Hub(std::vector<Channel> channels, HubOptions options, Transport* transport)
    : channels_(std::move(channels)), options_(std::move(options)), transport_(transport) {
  std::set<uint32_t> ids;
  for (const Channel& c : channels_) {
    if (c.id == 0 || !ids.insert(c.id).second) {
      throw std::invalid_argument("channel ids must be unique and non-zero; " +
                                  std::to_string(c.id) + " (" + c.topic + ") is not");
    }
  }
  if (!options_.clock) options_.clock = SteadySeconds;
  if (transport_ == nullptr) throw std::invalid_argument("Hub needs a transport");
}

const Channel* Hub::FindChannel(uint32_t id) const {
  for (const Channel& c : channels_) {
    if (c.id == id) return &c;
  }
  return nullptr;
}

void Hub::Open(ConnectionId id, const std::string& remote) {
  auto [it, inserted] =
      sessions_.try_emplace(id, options_.send_limit_bytes, options_.frame_overhead_bytes);
  if (!inserted) throw std::logic_error("connection " + std::to_string(id) + " opened twice");
  it->second.stats_index = stats_.size();
  stats_.push_back(ConnectionStats{remote});
  std::vector<std::string> capabilities, encodings;
  if (client_publishing()) {
    capabilities.push_back("clientPublish");
    for (const ClientTopic& t : options_.client_topics) {
      if (std::find(encodings.begin(), encodings.end(), t.encoding) == encodings.end())
        encodings.push_back(t.encoding);
    }
  }
  if (options_.time_capability) capabilities.push_back("time");
  it->second.tokens = options_.client_burst;
  it->second.tokens_at_s = options_.clock();
  if (!Enqueue(id, it->second,
               Frame{false, false,
                     ServerInfoJson(options_.server_name, options_.session_id, capabilities,
                                    encodings)}))
    return;
  Enqueue(id, it->second, Frame{false, false, AdvertiseJson(channels_)});
}

bool Hub::Full() const {
  return options_.max_connections > 0 && sessions_.size() >= options_.max_connections;
}

void Hub::Closed(ConnectionId id) {
  auto it = sessions_.find(id);
  if (it == sessions_.end()) return;
  ConnectionStats& st = stats_[it->second.stats_index];
  st.open = false;
  st.dropped = it->second.queue.dropped_frames();
  st.dropped_bytes = it->second.queue.dropped_bytes();
  sessions_.erase(it);
  if (options_.client_sink) options_.client_sink->Closed(id);
}

void Hub::OnText(ConnectionId id, const std::string& text) {
  auto it = sessions_.find(id);
  if (it == sessions_.end() || it->second.closing) return;
  ClientRequest r;
  if (const std::string why = ParseClientText(text, &r); !why.empty()) {
    Refuse(id, it->second, why);
    return;
  }
  switch (r.op) {
    case ClientRequest::Op::kSubscribe:
      Subscribe(id, it->second, r.subscribe);
      break;
    case ClientRequest::Op::kUnsubscribe:
      Unsubscribe(id, it->second, r.unsubscribe);
      break;
    case ClientRequest::Op::kAdvertise:
      Advertise(id, it->second, r.advertise);
      break;
    case ClientRequest::Op::kUnadvertise:
      Unadvertise(id, it->second, r.unsubscribe);
      break;
  }
}

void Hub::Advertise(ConnectionId id, Session& s, const std::vector<ClientChannel>& channels) {
  for (const ClientChannel& c : channels) {
    if (s.closing) return;
    if (!client_publishing()) {
      Refuse(id, s,
             "advertise: this server takes no client publishing (dsim bridge --client-sensors "
             "enables it)");
      return;
    }
    const ClientTopic* topic = nullptr;
    std::string offered;
    for (const ClientTopic& t : options_.client_topics) {
      offered += (offered.empty() ? "" : ", ") + t.topic;
      if (t.topic == c.topic) topic = &t;
    }
    if (topic == nullptr) {
      Refuse(id, s,
             "advertise: clients may not publish on topic \"" + c.topic + "\"; they may on " +
                 offered);
      continue;
    }
    if (c.encoding != topic->encoding ||
        (!c.schema_name.empty() && c.schema_name != topic->schema_name)) {
      Refuse(id, s,
             "advertise: channel " + std::to_string(c.id) + " on " + c.topic +
                 " must have encoding \"" + topic->encoding + "\" and schemaName \"" +
                 topic->schema_name + "\" (got \"" + c.encoding + "\", \"" + c.schema_name + "\")");
      continue;
    }
    if (s.client_channels.count(c.id)) {
      Refuse(id, s,
             "advertise: channel id " + std::to_string(c.id) +
                 " is already advertised; unadvertise it first");
      continue;
    }
    if (s.client_channels.size() >= options_.max_client_channels) {
      Refuse(id, s,
             "advertise: at most " + std::to_string(options_.max_client_channels) +
                 " client channels per connection");
      continue;
    }
    s.client_channels[c.id] = c;
  }
}

void Hub::Unadvertise(ConnectionId id, Session& s, const std::vector<uint32_t>& ids) {
  for (uint32_t c : ids) {
    if (s.closing) return;
    if (s.client_channels.erase(c) == 0)
      Refuse(id, s, "unadvertise: no client channel " + std::to_string(c));
  }
}

bool Hub::TakeToken(Session& s) {
  const double now = options_.clock();
  s.tokens = std::min(options_.client_burst,
                      s.tokens + std::max(0.0, now - s.tokens_at_s) * options_.client_rate_hz);
  s.tokens_at_s = now;
  if (s.tokens < 1) return false;
  s.tokens -= 1;
  return true;
}

void Hub::RejectClient(ConnectionId id, Session& s, const std::string& kind,
                       const std::string& why) {
  ++client_counts_.rejected[kind];
  ++stats_[s.stats_index].client_rejected;
  ++s.rejected_unnoticed;
  const double now = options_.clock();
  if (now - s.reject_notice_s < options_.drop_notice_interval_s) return;
  s.reject_notice_s = now;
  const std::string msg = "client publish: " + std::to_string(s.rejected_unnoticed) +
                          " message(s) refused since the last notice; the latest: " + why;
  s.rejected_unnoticed = 0;
  Enqueue(id, s, Frame{false, false, StatusJson(StatusLevel::kError, msg, "dsim.client_publish")});
}

void Hub::OnBinary(ConnectionId id, const std::string& bytes) {
  auto it = sessions_.find(id);
  if (it == sessions_.end() || it->second.closing) return;
  Session& s = it->second;
  uint32_t channel = 0;
  size_t offset = 0;
  if (std::string why = ParseClientBinary(bytes, &channel, &offset); !why.empty()) {
    RejectClient(id, s, "malformed", why);
    return;
  }
  const auto ch = s.client_channels.find(channel);
  if (ch == s.client_channels.end()) {
    RejectClient(id, s, "foreign_channel",
                 "message on channel " + std::to_string(channel) +
                     ", which this connection has not advertised" +
                     (client_publishing() ? "" : " (this server takes no client publishing)"));
    return;
  }
  if (!TakeToken(s)) {
    ++client_counts_.rate_limited;
    ++stats_[s.stats_index].client_rate_limited;
    ++s.limited_unnoticed;
    const double now = options_.clock();
    if (now - s.limit_notice_s >= options_.drop_notice_interval_s) {
      s.limit_notice_s = now;
      const std::string msg = "client publish: " + std::to_string(s.limited_unnoticed) +
                              " message(s) dropped past the rate limit of " +
                              std::to_string(static_cast<int>(options_.client_rate_hz)) +
                              " per second (burst " +
                              std::to_string(static_cast<int>(options_.client_burst)) + ")";
      s.limited_unnoticed = 0;
      Enqueue(id, s,
              Frame{false, false, StatusJson(StatusLevel::kWarning, msg, "dsim.client_rate")});
    }
    return;
  }
  const ClientVerdict v =
      options_.client_sink->Take(id, ch->second, bytes.data() + offset, bytes.size() - offset);
  if (!v.kind.empty()) {
    RejectClient(id, s, v.kind, v.detail);
    return;
  }
  ++client_counts_.accepted;
  ++stats_[s.stats_index].client_accepted;
}

void Hub::PublishTime(uint64_t timestamp_ns) {
  if (!options_.time_capability) return;
  const std::string frame = TimeFrame(timestamp_ns);
  for (auto& [id, s] : sessions_) Enqueue(id, s, Frame{true, true, frame});
}

void Hub::Refuse(ConnectionId id, Session& s, const std::string& why) {
  ++stats_[s.stats_index].refused;
  Enqueue(id, s, Frame{false, false, StatusJson(StatusLevel::kError, why)});
}

void Hub::Subscribe(ConnectionId id, Session& s, const std::vector<Subscription>& subs) {
  for (const Subscription& sub : subs) {
    if (s.closing) return;
    if (FindChannel(sub.channel_id) == nullptr) {
      Refuse(id, s,
             "subscribe: no channel " + std::to_string(sub.channel_id) + " (subscription " +
                 std::to_string(sub.id) + ")");
      continue;
    }
    if (s.channel_of.count(sub.id)) {
      Refuse(id, s,
             "subscribe: subscription id " + std::to_string(sub.id) +
                 " is already in use; unsubscribe it first");
      continue;
    }
    if (s.subscription_of.count(sub.channel_id)) {
      Refuse(id, s,
             "subscribe: channel " + std::to_string(sub.channel_id) +
                 " is already subscribed as subscription " +
                 std::to_string(s.subscription_of[sub.channel_id]));
      continue;
    }
    s.channel_of[sub.id] = sub.channel_id;
    s.subscription_of[sub.channel_id] = sub.id;
    // The late joiner's history: the latest message of every instance.
    const auto c = cache_.find(sub.channel_id);
    if (c == cache_.end()) continue;
    for (const auto& [instance, m] : c->second) {
      if (s.closing) return;
      SendData(id, s, sub.id, m.timestamp_ns, m.payload);
    }
  }
}

void Hub::Unsubscribe(ConnectionId id, Session& s, const std::vector<uint32_t>& ids) {
  for (uint32_t sub : ids) {
    const auto it = s.channel_of.find(sub);
    if (it == s.channel_of.end()) {
      Refuse(id, s, "unsubscribe: no subscription " + std::to_string(sub));
      if (s.closing) return;
      continue;
    }
    s.subscription_of.erase(it->second);
    s.channel_of.erase(it);
  }
}

bool Hub::Enqueue(ConnectionId id, Session& s, Frame frame) {
  if (s.closing) return false;
  const size_t held = transport_->Held(id);
  if (!s.queue.Push(std::move(frame), held)) {
    s.closing = true;
    transport_->Close(id, kClosePolicyViolation,
                      "more than " + std::to_string(s.queue.limit()) +
                          " bytes of unread replies; the client does not read");
    return false;
  }
  ConnectionStats& st = stats_[s.stats_index];
  st.peak_held_bytes = std::max(st.peak_held_bytes, s.queue.waiting_cost() + held);
  // Drops since the last warning: tell the client, at most once per interval, and only once
  // it has read since the last warning (a client that does not read gets one warning, not one
  // a second piling up in its socket).
  const uint64_t dropped = s.queue.dropped_frames();
  const double now = options_.clock();
  if (dropped > s.noticed_drops && now - s.last_notice_s >= options_.drop_notice_interval_s &&
      (s.noticed_drops == 0 || transport_->Written(id) > s.written_at_notice)) {
    s.last_notice_s = now;
    s.noticed_drops = dropped;
    s.written_at_notice = transport_->Written(id);
    const std::string msg =
        "send buffer full (" + std::to_string(s.queue.limit()) + " bytes): dropped " +
        std::to_string(dropped) + " messages (" + std::to_string(s.queue.dropped_bytes()) +
        " bytes) for this client so far, oldest first; it reads slower than the data comes";
    if (!s.queue.Push(
            Frame{false, false, StatusJson(StatusLevel::kWarning, msg, "dsim.send_buffer")},
            held)) {  // nothing was sent since: the socket holds what it did
      s.closing = true;
      transport_->Close(id, kClosePolicyViolation, "send buffer limit reached by replies");
      return false;
    }
  }
  Pump(id, s);
  return !s.closing;
}

void Hub::SendData(ConnectionId id, Session& s, uint32_t subscription, uint64_t timestamp_ns,
                   const std::string& payload) {
  Enqueue(id, s, Frame{true, true, MessageDataFrame(subscription, timestamp_ns, payload)});
}

void Hub::Pump(ConnectionId id, Session& s) {
  if (s.closing) return;
  ConnectionStats& st = stats_[s.stats_index];
  s.queue.Pump([&] { return transport_->Buffered(id); },
               [&](const Frame& f) {
                 if (f.droppable) {
                   ++st.forwarded;
                   st.forwarded_bytes += f.bytes.size();
                 }
                 transport_->Send(id, f);
               });
  st.dropped = s.queue.dropped_frames();
  st.dropped_bytes = s.queue.dropped_bytes();
}

void Hub::Publish(uint32_t channel, uint64_t timestamp_ns, const std::string& payload,
                  const std::string& instance) {
  if (!instance.empty()) Remember(channel, timestamp_ns, payload, instance);
  ++published_[channel];
  for (auto& [id, s] : sessions_) {
    const auto sub = s.subscription_of.find(channel);
    if (sub != s.subscription_of.end()) SendData(id, s, sub->second, timestamp_ns, payload);
  }
}

void Hub::Remember(uint32_t channel, uint64_t timestamp_ns, const std::string& payload,
                   const std::string& instance) {
  if (FindChannel(channel) == nullptr)
    throw std::logic_error("Remember on unknown channel " + std::to_string(channel));
  cache_[channel][instance] = Cached{timestamp_ns, payload};
}

size_t Hub::cached(uint32_t channel) const {
  const auto it = cache_.find(channel);
  return it == cache_.end() ? 0 : it->second.size();
}

void Hub::PumpAll() {
  for (auto& [id, s] : sessions_) {
    if (s.queue.waiting_frames() > 0) Pump(id, s);
  }
}

int Hub::subscribers(uint32_t channel) const {
  int n = 0;
  for (const auto& [id, s] : sessions_) n += s.subscription_of.count(channel) ? 1 : 0;
  return n;
}

uint64_t Hub::published(uint32_t channel) const {
  const auto it = published_.find(channel);
  return it == published_.end() ? 0 : it->second;
}

std::vector<ConnectionStats> Hub::Stats() const { return stats_; }

size_t Hub::HeldBytes() const {
  size_t total = 0;
  for (const auto& [id, s] : sessions_) total += s.queue.waiting_cost() + transport_->Held(id);
  return total;
}

size_t Hub::waiting_bytes(ConnectionId id) const {
  const auto it = sessions_.find(id);
  return it == sessions_.end() ? 0 : it->second.queue.waiting_bytes();
}

}  // namespace dsim::bridge
