#include "dds/fault_injection.h"

#include <fastdds/rtps/network/SenderResource.h>
#include <fastdds/rtps/transport/ChainingTransport.h>
#include <fastdds/rtps/transport/ChainingTransportDescriptor.h>
#include <fastdds/rtps/transport/UDPv4TransportDescriptor.h>

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdlib>
#include <fastdds/rtps/common/LocatorList.hpp>
#include <map>
#include <mutex>
#include <random>
#include <thread>
#include <vector>

#include "dds/participant.h"

namespace dsim::dds {
namespace {

namespace rtps = eprosima::fastdds::rtps;
using eprosima::fastrtps::rtps::Locator_t;
using eprosima::fastrtps::rtps::LocatorList_t;
using eprosima::fastrtps::rtps::Locators;
using eprosima::fastrtps::rtps::LocatorsIterator;
using eprosima::fastrtps::rtps::octet;
using eprosima::fastrtps::rtps::SenderResource;
using Clock = std::chrono::steady_clock;

std::atomic<uint64_t> g_delayed{0};
std::atomic<uint64_t> g_dropped{0};

class DelayTransport;

// Wraps a low-level sender resource: a send queues the message on the transport; the
// transport's thread sends it through the low-level resource when it is due. A resource that
// goes away first takes its queued messages with it.
class DelaySender : public SenderResource {
 public:
  DelaySender(DelayTransport* transport, std::unique_ptr<SenderResource> low);
  ~DelaySender() override;
  bool SendNow(const std::vector<octet>& data, const LocatorList_t& to);
  void add_locators_to_list(LocatorList_t& locators) const override {
    low_->add_locators_to_list(locators);
  }

 private:
  DelayTransport* transport_;
  std::unique_ptr<SenderResource> low_;
};

struct DelayDescriptor : public rtps::ChainingTransportDescriptor {
  DelayDescriptor(std::shared_ptr<rtps::TransportDescriptorInterface> low, const FaultInjection& f,
                  std::shared_ptr<FaultCounters> c)
      : rtps::ChainingTransportDescriptor(std::move(low)), injection(f), counters(std::move(c)) {}
  rtps::TransportInterface* create_transport() const override;
  FaultInjection injection;
  std::shared_ptr<FaultCounters> counters;
};

class DelayTransport : public rtps::ChainingTransport {
 public:
  explicit DelayTransport(const DelayDescriptor& d)
      : rtps::ChainingTransport(d),
        descriptor_(d),
        rng_(std::random_device{}()),
        thread_([this] { Run(); }) {}
  ~DelayTransport() override {
    {
      std::lock_guard<std::mutex> l(m_);
      stop_ = true;
    }
    cv_.notify_all();
    thread_.join();
  }

  rtps::TransportDescriptorInterface* get_configuration() override { return &descriptor_; }

  bool OpenOutputChannel(rtps::SendResourceList& list, const Locator_t& locator) override {
    const size_t first = list.size();
    if (!low_level_transport_->OpenOutputChannel(list, locator)) return false;
    for (size_t i = first; i < list.size(); ++i)
      list[i].reset(new DelaySender(this, std::move(list[i])));
    return true;
  }

  // Not used: every sender resource of this transport is a DelaySender.
  bool send(SenderResource* low, const octet* data, uint32_t size, LocatorsIterator* begin,
            LocatorsIterator* end, const Clock::time_point& timeout) override {
    return low->send(data, size, begin, end, timeout);
  }

  void receive(rtps::TransportReceiverInterface* next, const octet* data, uint32_t size,
               const Locator_t& local, const Locator_t& remote) override {
    next->OnDataReceived(data, size, local, remote);
  }

  bool Enqueue(DelaySender* sender, const octet* data, uint32_t size, LocatorsIterator* begin,
               LocatorsIterator* end) {
    Packet p;
    p.sender = sender;
    const FaultInjection& f = descriptor_.injection;
    if (f.loss > 0 && CarriesData(data, size)) {
      std::lock_guard<std::mutex> l(m_);
      if (std::uniform_real_distribution<double>(0, 1)(rng_) < f.loss) {
        ++g_dropped;
        ++descriptor_.counters->dropped;
        return true;  // lost on the way, as far as the sender can tell
      }
    }
    p.data.assign(data, data + size);
    for (; *begin != *end; ++(*begin)) p.to.push_back(**begin);
    {
      std::lock_guard<std::mutex> l(m_);
      std::uniform_real_distribution<double> u(f.delay_mean_s - f.delay_jitter_s,
                                               f.delay_mean_s + f.delay_jitter_s);
      const double delay = std::max(0.0, u(rng_));
      queue_.emplace(Clock::now() + std::chrono::duration_cast<Clock::duration>(
                                        std::chrono::duration<double>(delay)),
                     std::move(p));
    }
    ++g_delayed;
    ++descriptor_.counters->delayed;
    cv_.notify_one();
    return true;
  }

  void Forget(DelaySender* sender) {
    std::lock_guard<std::mutex> l(m_);
    for (auto it = queue_.begin(); it != queue_.end();)
      it = it->second.sender == sender ? queue_.erase(it) : std::next(it);
  }

 private:
  struct Packet {
    DelaySender* sender = nullptr;
    std::vector<octet> data;
    LocatorList_t to;
  };

  void Run() {
    std::unique_lock<std::mutex> l(m_);
    while (!stop_) {
      if (queue_.empty()) {
        cv_.wait(l);
        continue;
      }
      const auto due = queue_.begin()->first;
      if (Clock::now() < due) {
        cv_.wait_until(l, due);
        continue;
      }
      // Sent under the lock, so that a sender resource cannot go away meanwhile (Forget).
      Packet p = std::move(queue_.begin()->second);
      queue_.erase(queue_.begin());
      p.sender->SendNow(p.data, p.to);
    }
  }

  DelayDescriptor descriptor_;
  std::mutex m_;
  std::condition_variable cv_;
  std::multimap<Clock::time_point, Packet> queue_;
  std::mt19937_64 rng_;
  bool stop_ = false;
  std::thread thread_;
};

DelaySender::DelaySender(DelayTransport* transport, std::unique_ptr<SenderResource> low)
    : SenderResource(low->kind()), transport_(transport), low_(std::move(low)) {
  send_lambda_ = [this](const octet* data, uint32_t size, LocatorsIterator* begin,
                        LocatorsIterator* end, const Clock::time_point&) {
    return transport_->Enqueue(this, data, size, begin, end);
  };
}

DelaySender::~DelaySender() { transport_->Forget(this); }

bool DelaySender::SendNow(const std::vector<octet>& data, const LocatorList_t& to) {
  Locators begin(to.begin()), end(to.end());
  return low_->send(data.data(), static_cast<uint32_t>(data.size()), &begin, &end,
                    Clock::now() + std::chrono::milliseconds(100));
}

rtps::TransportInterface* DelayDescriptor::create_transport() const {
  return new DelayTransport(*this);
}

}  // namespace

bool CarriesData(const uint8_t* m, uint32_t size) {
  // RTPS header (20 bytes), then submessages: id, flags (bit 0: little endian), length. A
  // DATA or DATA_FRAG submessage has extraFlags and octetsToInlineQos (4 bytes), readerId (4)
  // and writerId (4) after its header; the last byte of an entity id is its kind, and the
  // kinds with both top bits set are the built-in (discovery) endpoints.
  constexpr uint8_t kData = 0x15, kDataFrag = 0x16;
  uint32_t at = 20;
  while (at + 4 <= size) {
    const uint8_t id = m[at];
    const bool little = m[at + 1] & 1;
    const uint32_t length =
        little ? (m[at + 2] | (m[at + 3] << 8)) : ((m[at + 2] << 8) | m[at + 3]);
    if ((id == kData || id == kDataFrag) && at + 16 <= size) {
      const uint8_t writer_kind = m[at + 15];
      if ((writer_kind & 0xc0) != 0xc0) return true;
    }
    if (length == 0) return false;  // the last submessage runs to the end
    at += 4 + length;
  }
  return false;
}

FaultInjection ParseFaultInjection(const std::string& delay, const std::string& loss) {
  FaultInjection f;
  if (!loss.empty()) {
    try {
      size_t used = 0;
      f.loss = 0.01 * std::stod(loss, &used);
      if (used != loss.size()) throw std::invalid_argument(loss);
    } catch (const std::exception&) {
      throw DdsError("DSIM_INJECT_LOSS must be a percentage, got '" + loss + "'");
    }
    if (!(f.loss >= 0 && f.loss < 1))
      throw DdsError("DSIM_INJECT_LOSS must be in [0, 100), got '" + loss + "'");
  }
  if (delay.empty()) return f;
  const auto comma = delay.find(',');
  try {
    size_t used = 0;
    const std::string mean = delay.substr(0, comma);
    f.delay_mean_s = 1e-3 * std::stod(mean, &used);
    if (used != mean.size()) throw std::invalid_argument(mean);
    if (comma != std::string::npos) {
      const std::string jitter = delay.substr(comma + 1);
      f.delay_jitter_s = 1e-3 * std::stod(jitter, &used);
      if (used != jitter.size()) throw std::invalid_argument(jitter);
    }
  } catch (const std::exception&) {
    throw DdsError("DSIM_INJECT_DELAY must be MEAN_MS[,JITTER_MS], got '" + delay + "'");
  }
  if (!(f.delay_mean_s >= 0 && f.delay_jitter_s >= 0 && f.delay_jitter_s <= f.delay_mean_s &&
        f.delay_mean_s <= 10.0))
    throw DdsError("DSIM_INJECT_DELAY: need 0 <= JITTER <= MEAN <= 10000 ms, got '" + delay + "'");
  return f;
}

FaultInjection FaultInjectionFromEnvironment() {
  const char* delay = std::getenv("DSIM_INJECT_DELAY");
  const char* loss = std::getenv("DSIM_INJECT_LOSS");
  return ParseFaultInjection(delay ? delay : "", loss ? loss : "");
}

std::shared_ptr<rtps::TransportDescriptorInterface> MakeDelayTransport(
    const FaultInjection& f, std::shared_ptr<FaultCounters> counters) {
  if (!counters) throw DdsError("MakeDelayTransport: no counters");
  return std::make_shared<DelayDescriptor>(std::make_shared<rtps::UDPv4TransportDescriptor>(), f,
                                           std::move(counters));
}

uint64_t DelayedMessages() { return g_delayed.load(); }
uint64_t DroppedMessages() { return g_dropped.load(); }

}  // namespace dsim::dds
