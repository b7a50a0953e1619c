// DDS Security (launch_scripts/make_certs.sh, --security DIR): a secured world serves only
// participants with an identity of its CA, each role publishes only what its permissions
// grant, and nothing of it travels in clear on the wire.
#include <arpa/inet.h>
#include <gtest/gtest.h>
#include <linux/if_packet.h>
#include <net/ethernet.h>
#include <net/if.h>
#include <netinet/ip.h>
#include <netinet/udp.h>
#include <signal.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <thread>

#include "record/record_store.h"
#include "test/support/process_util.h"
#include "test/support/sim_node_args.h"

namespace dsim::test {
namespace {

using nlohmann::json;
const std::string kBench = Source("scenes/bench_25.yaml");

std::string MakeCerts(const std::string& dir, int nodes) {
  // The roles' topics come from this build's `dsim topics --roles`.
  const auto r = RunProcess(
      {"/usr/bin/env", std::string("DSIM_BUILD_DIR=") + DSIM_BINARY_DIR, "DSIM_SKIP_INSTALL=1",
       "/bin/bash", Source("launch_scripts/make_certs.sh"), dir, "--nodes", std::to_string(nodes)});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  return dir;
}

std::vector<std::string> SecuredNode(int id, int domain, const std::string& certs,
                                     const std::string& metrics, int64_t steps,
                                     const std::vector<std::string>& extra = {}) {
  std::vector<std::string> more = {"--rate", "200"};
  if (!certs.empty()) more.insert(more.end(), {"--security", certs});
  more.insert(more.end(), extra.begin(), extra.end());
  return SimNodeArgs{id, 2, kBench, std::to_string(domain), metrics, steps, more}.Argv();
}

TEST(Security, SecuredWorldServesOnlyParticipantsWithAnIdentityOfItsCa) {
  const std::string dir = TempDir("security");
  const std::string certs = MakeCerts(dir + "/certs", 2);
  const std::string other = MakeCerts(dir + "/other_ca", 2);  // valid files, another CA
  const std::string domain = std::to_string(Domain());
  std::vector<std::unique_ptr<Child>> nodes;
  for (int k = 1; k <= 2; ++k) {
    nodes.push_back(std::make_unique<Child>(
        SecuredNode(k, Domain(), certs, dir + "/m" + std::to_string(k), 1600)));
  }
  // The viewer identity subscribes to everything.
  const auto viewer = RunProcess({Bin("dsim"), "echo", "ModalState", "--count", "5", "--timeout",
                                  "20", "--domain", domain, "--security", certs});
  ASSERT_EQ(viewer.exit_code, 0) << viewer.err;
  int states = 0;
  size_t at = 0;
  while ((at = viewer.out.find("\"object_id\"", at)) != std::string::npos) {
    ++states;
    ++at;
  }
  EXPECT_EQ(states, 5) << viewer.out;
  // No identity, or one of another CA: nothing matches, nothing arrives.
  const auto plain = RunProcess(
      {Bin("dsim"), "echo", "ModalState", "--count", "1", "--timeout", "3", "--domain", domain});
  EXPECT_EQ(plain.exit_code, 1) << plain.out;
  EXPECT_TRUE(plain.out.empty()) << plain.out;
  const auto foreign = RunProcess({Bin("dsim"), "echo", "ModalState", "--count", "1", "--timeout",
                                   "3", "--domain", domain, "--security", other});
  EXPECT_EQ(foreign.exit_code, 1) << foreign.out;
  EXPECT_TRUE(foreign.out.empty()) << foreign.out;
  WaitAll(nodes);
  // The two secured nodes shared the world: each received the other's states all along.
  for (int k = 1; k <= 2; ++k) {
    const json s = MetricsSummary(dir + "/m" + std::to_string(k));
    EXPECT_GT(s["states_received"].get<int64_t>(), 12 * 1000) << s.dump();
    EXPECT_TRUE(s["rejected"].empty()) << s.dump();
  }
}

TEST(Security, OnlyTheOperatorIdentityMayPublishCommand) {
  const std::string dir = TempDir("security_cmd");
  const std::string certs = MakeCerts(dir + "/certs", 2);
  // A directory whose "operator" is the viewer's identity: its permissions grant no Command.
  const std::string fake = dir + "/fake";
  std::filesystem::copy(certs, fake, std::filesystem::copy_options::recursive);
  std::filesystem::remove_all(fake + "/operator");
  std::filesystem::copy(certs + "/viewer", fake + "/operator",
                        std::filesystem::copy_options::recursive);
  const std::string domain = std::to_string(Domain());
  std::vector<std::unique_ptr<Child>> nodes;
  for (int k = 1; k <= 2; ++k) {
    nodes.push_back(std::make_unique<Child>(
        SecuredNode(k, Domain(), certs, dir + "/m" + std::to_string(k), 1200)));
  }
  WaitForLines(dir + "/m1", 100, 60);
  const auto denied =
      RunProcess({Bin("dsim"), "command", "apply-force", "--object", "3", "--force", "0,0,5",
                  "--domain", domain, "--security", fake, "--timeout", "5"});
  EXPECT_NE(denied.exit_code, 0);
  EXPECT_NE(denied.err.find("creating a writer on Command"), std::string::npos) << denied.err;
  const auto allowed =
      RunProcess({Bin("dsim"), "command", "apply-force", "--object", "3", "--force", "0,0,5",
                  "--domain", domain, "--security", certs, "--timeout", "10"});
  EXPECT_EQ(allowed.exit_code, 0) << allowed.err;
  WaitAll(nodes);
  int applied = 0;
  for (int k = 1; k <= 2; ++k) {
    const json s = MetricsSummary(dir + "/m" + std::to_string(k));
    applied += s["commands_applied"].value("apply_force", 0);
  }
  EXPECT_EQ(applied, 2);  // the operator's one command, by each node; never the viewer's
}

// Captures the UDP payloads sent on the loopback interface to the ports of one DDS domain
// (RTPS port mapping: 7400 + 250 * domain + [0, 250)). Needs CAP_NET_RAW.
class LoopbackCapture {
 public:
  explicit LoopbackCapture(int domain) : base_(7400 + 250 * domain) {
    fd_ = ::socket(AF_PACKET, SOCK_DGRAM, htons(ETH_P_IP));
    if (fd_ < 0) return;
    sockaddr_ll addr{};
    addr.sll_family = AF_PACKET;
    addr.sll_protocol = htons(ETH_P_IP);
    addr.sll_ifindex = static_cast<int>(if_nametoindex("lo"));
    if (::bind(fd_, reinterpret_cast<sockaddr*>(&addr), sizeof addr) != 0) {
      ::close(fd_);
      fd_ = -1;
      return;
    }
    timeval tv{0, 100000};
    ::setsockopt(fd_, SOL_SOCKET, SO_RCVTIMEO, &tv, sizeof tv);
    // Room for bursts: each state of a step is its own datagram to each reader, thousands a
    // second, and this thread may not be scheduled for a while on a loaded machine. The kernel
    // drops what does not fit (dropped() counts it).
    const int buffer = 64 << 20;
    if (::setsockopt(fd_, SOL_SOCKET, SO_RCVBUFFORCE, &buffer, sizeof buffer) != 0)
      ::setsockopt(fd_, SOL_SOCKET, SO_RCVBUF, &buffer, sizeof buffer);
    thread_ = std::thread([this] { Run(); });
  }
  ~LoopbackCapture() { Stop(); }
  bool ok() const { return fd_ >= 0; }
  void Stop() {
    stop_ = true;
    if (thread_.joinable()) thread_.join();
    if (fd_ >= 0) ::close(fd_);
    fd_ = -1;
  }
  size_t packets() const { return packets_; }
  // Packets the kernel dropped for want of room in this socket's buffer, since the last call.
  unsigned dropped() const {
    tpacket_stats st{};
    socklen_t len = sizeof st;
    return ::getsockopt(fd_, SOL_PACKET, PACKET_STATISTICS, &st, &len) == 0 ? st.tp_drops : 0;
  }
  bool Contains(const std::string& text) const {
    return std::search(bytes_.begin(), bytes_.end(), text.begin(), text.end()) != bytes_.end();
  }

 private:
  void Run() {
    std::vector<uint8_t> buf(65536);
    while (!stop_) {
      const ssize_t n = ::recv(fd_, buf.data(), buf.size(), 0);
      if (n < static_cast<ssize_t>(sizeof(iphdr))) continue;
      const auto* ip = reinterpret_cast<const iphdr*>(buf.data());
      const size_t ihl = ip->ihl * 4u;
      if (ip->protocol != IPPROTO_UDP || static_cast<size_t>(n) < ihl + sizeof(udphdr)) continue;
      const auto* udp = reinterpret_cast<const udphdr*>(buf.data() + ihl);
      const int port = ntohs(udp->dest);
      if (port < base_ || port >= base_ + 250) continue;
      ++packets_;
      bytes_.insert(bytes_.end(), buf.begin() + static_cast<std::ptrdiff_t>(ihl + sizeof(udphdr)),
                    buf.begin() + n);
    }
  }

  int base_;
  int fd_ = -1;
  std::atomic<bool> stop_{false};
  std::thread thread_;
  std::atomic<size_t> packets_{0};
  std::vector<uint8_t> bytes_;
};

// A short 2-node run over UDP only (no shared memory), captured on loopback, and recorded by
// `dsim record` (a viewer when secured). Returns the first bytes of recorded ModalState
// payloads after the encapsulation header: object id, owner, epoch and step, unique per
// sample, as they would appear on the wire in clear.
std::vector<std::string> CaptureRun(const std::string& dir, const std::string& certs, int domain,
                                    LoopbackCapture* capture) {
  const std::vector<std::string> udp = {"--qos",
                                        std::string(DSIM_BINARY_DIR) + "/share/dsim_qos_udp.xml"};
  std::filesystem::create_directories(dir);
  std::vector<std::string> rec_args = {
      Bin("dsim"),  "record",     "--out",    dir + "/rec.db",
      "--topics",   "ModalState", "--domain", std::to_string(domain),
      "--duration", "6",          udp[0],     udp[1]};
  if (!certs.empty()) rec_args.insert(rec_args.end(), {"--security", certs});
  Child rec(rec_args);
  std::vector<std::unique_ptr<Child>> nodes;
  for (int k = 1; k <= 2; ++k) {
    nodes.push_back(std::make_unique<Child>(
        SecuredNode(k, domain, certs, dir + "/m" + std::to_string(k), 400, udp)));
  }
  WaitAll(nodes);
  EXPECT_EQ(rec.Wait(30).exit_code, 0);
  EXPECT_EQ(capture->dropped(), 0u) << "the capture lost packets: what it finds is incomplete";
  capture->Stop();
  std::vector<std::string> fields;
  dsim::RecordReader(dir + "/rec.db").ForEach({"ModalState"}, [&](const dsim::RecordedMessage& m) {
    if (m.data.size() >= 24) fields.emplace_back(m.data.begin() + 4, m.data.begin() + 24);
    return fields.size() < 200;
  });
  return fields;
}

int CountFound(const LoopbackCapture& c, const std::vector<std::string>& fields) {
  return static_cast<int>(std::count_if(fields.begin(), fields.end(),
                                        [&](const std::string& f) { return c.Contains(f); }));
}

TEST(Security, NothingOfASecuredWorldTravelsInClear) {
  const std::string dir = TempDir("security_wire");
  const std::string certs = MakeCerts(dir + "/certs", 2);
  // The same run without security shows what the capture finds in clear: the type names of
  // discovery and the states themselves.
  {
    LoopbackCapture plain(Domain());
    if (!plain.ok()) GTEST_SKIP() << "capturing on loopback needs CAP_NET_RAW";
    const std::vector<std::string> fields = CaptureRun(dir + "/plain", "", Domain(), &plain);
    ASSERT_GT(plain.packets(), 100u);
    ASSERT_EQ(fields.size(), 200u);
    EXPECT_TRUE(plain.Contains("dsim::ModalState"));
    EXPECT_TRUE(plain.Contains("dsim::NodeTiming"));
    EXPECT_GE(CountFound(plain, fields), 190);  // all but a few sent before the capture began
  }
  LoopbackCapture secured(Domain());
  ASSERT_TRUE(secured.ok());
  const std::vector<std::string> fields = CaptureRun(dir + "/secured", certs, Domain(), &secured);
  ASSERT_GT(secured.packets(), 100u);
  ASSERT_EQ(fields.size(), 200u);  // the viewer received them, decrypted
  // Discovery (type names) and data are encrypted. Topic names do travel in clear: in the
  // permissions document each participant sends during authentication, as DDS Security has it.
  EXPECT_FALSE(secured.Contains("dsim::ModalState"));
  EXPECT_FALSE(secured.Contains("dsim::NodeTiming"));
  EXPECT_EQ(CountFound(secured, fields), 0);
}

}  // namespace
}  // namespace dsim::test
