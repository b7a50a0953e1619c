// bridge_bench_client: a Foxglove WebSocket client (websocketpp) that subscribes to one
// channel of a running `dsim bridge` and measures, per message, the latency from the DDS
// sample's source timestamp (the MessageData timestamp: when the writer wrote it) to its
// arrival here, on the same host's clock. Prints one JSON object.
// With --bridge-pid it also reports the bridge's CPU time (user + system) over the measured
// window, per 1,000 messages received.
// Usage: bridge_bench_client --port P [--topic ModalState] [--warmup S] [--duration S]
// [--bridge-pid PID]
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <thread>
#include <vector>
#include <websocketpp/client.hpp>
#include <websocketpp/config/asio_no_tls_client.hpp>

#include "common/realtime.h"
#include "common/stats.h"

namespace {

using Client = websocketpp::client<websocketpp::config::asio_client>;

// CPU seconds (user + system) of process pid, from /proc/PID/stat; -1 if unreadable.
double CpuSeconds(int pid) {
  std::ifstream in("/proc/" + std::to_string(pid) + "/stat");
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const size_t close = text.rfind(')');
  if (close == std::string::npos) return -1;
  std::istringstream fields(text.substr(close + 2));
  std::string f;
  double utime = 0, stime = 0;
  for (int k = 3; k <= 15 && fields >> f; ++k) {  // field 3 is the state; 14 utime, 15 stime
    if (k == 14) utime = std::stod(f);
    if (k == 15) stime = std::stod(f);
  }
  return (utime + stime) / static_cast<double>(::sysconf(_SC_CLK_TCK));
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"latency of a dsim bridge channel: DDS source timestamp -> WebSocket client"};
  int port = 8765;
  std::string topic = "ModalState";
  double warmup_s = 2, duration_s = 10;
  app.add_option("--port", port, "bridge port")->check(CLI::Range(1, 65535));
  app.add_option("--topic", topic, "channel topic");
  app.add_option("--warmup", warmup_s, "seconds of messages not counted")
      ->check(CLI::NonNegativeNumber);
  app.add_option("--duration", duration_s, "seconds measured")->check(CLI::PositiveNumber);
  int bridge_pid = 0;
  app.add_option("--bridge-pid", bridge_pid,
                 "the bridge's process id: report its CPU time in the window");
  CLI11_PARSE(app, argc, argv);

  Client c;
  c.clear_access_channels(websocketpp::log::alevel::all);
  c.clear_error_channels(websocketpp::log::elevel::all);
  c.init_asio();
  c.set_tcp_post_init_handler([&c](websocketpp::connection_hdl h) {  // once connected
    std::error_code ec;
    Client::connection_ptr con = c.get_con_from_hdl(h, ec);
    if (!ec) con->get_raw_socket().set_option(asio::ip::tcp::no_delay(true), ec);
  });
  uint32_t channel = 0;
  const uint32_t kSubscription = 1;
  std::vector<double> latency_ms;
  std::atomic<int64_t> messages{0};  // read by the floor probe too
  int64_t bytes = 0;
  std::string failure;
  std::chrono::steady_clock::time_point first, end;
  double cpu_start = -1, cpu_end = -1;
  c.set_message_handler([&](websocketpp::connection_hdl h, Client::message_ptr m) {
    const std::string& p = m->get_payload();
    if (m->get_opcode() == websocketpp::frame::opcode::text) {
      const nlohmann::json j = nlohmann::json::parse(p, nullptr, false);
      if (j.is_discarded() || j.value("op", "") != "advertise" || channel != 0) return;
      for (const auto& ch : j["channels"]) {
        if (ch.value("topic", "") == topic) channel = ch["id"].get<uint32_t>();
      }
      if (channel == 0) {
        failure = "no channel " + topic;
        c.stop();
        return;
      }
      const nlohmann::json sub = {
          {"op", "subscribe"},
          {"subscriptions", {{{"id", kSubscription}, {"channelId", channel}}}}};
      c.send(h, sub.dump(), websocketpp::frame::opcode::text);
      return;
    }
    const int64_t now_ns = dsim::RealtimeNowNs();
    if (p.size() < 13 || p[0] != '\x01') return;
    uint32_t sub = 0;
    uint64_t ts = 0;
    std::memcpy(&sub, p.data() + 1, 4);  // little-endian host
    std::memcpy(&ts, p.data() + 5, 8);
    if (sub != kSubscription) return;
    const auto t = std::chrono::steady_clock::now();
    if (first == std::chrono::steady_clock::time_point()) {
      first = t;
      end = first + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                        std::chrono::duration<double>(warmup_s + duration_s));
    }
    if (t < first + std::chrono::duration<double>(warmup_s)) return;
    if (t > end) {
      if (bridge_pid > 0) cpu_end = CpuSeconds(bridge_pid);
      c.stop();
      return;
    }
    if (messages == 0 && bridge_pid > 0) cpu_start = CpuSeconds(bridge_pid);
    ++messages;
    bytes += static_cast<int64_t>(p.size());
    latency_ms.push_back(static_cast<double>(now_ns - static_cast<int64_t>(ts)) * 1e-6);
  });
  std::error_code ec;
  Client::connection_ptr con = c.get_connection("ws://127.0.0.1:" + std::to_string(port), ec);
  if (ec) {
    std::fprintf(stderr, "bridge_bench_client: %s\n", ec.message().c_str());
    return 2;
  }
  con->add_subprotocol("foxglove.websocket.v1");
  c.connect(con);
  // The machine's noise floor, side by side with the measurement: how late a thread that
  // sleeps 1 ms at a time wakes up while the world, the bridge and this client run. Each hop
  // of a sample (writer, DDS receive thread, bridge, socket, client) is such a wake-up.
  std::atomic<bool> done{false};
  std::vector<double> wake_late_ms;
  std::thread floor_probe([&] {
    auto next = std::chrono::steady_clock::now();
    while (!done) {
      next += std::chrono::milliseconds(1);
      std::this_thread::sleep_until(next);
      const auto late = std::chrono::steady_clock::now() - next;
      if (messages > 0)
        wake_late_ms.push_back(std::chrono::duration<double, std::milli>(late).count());
      if (late > std::chrono::milliseconds(1)) next = std::chrono::steady_clock::now();
    }
  });
  c.run();
  done = true;
  floor_probe.join();
  if (!failure.empty() || latency_ms.empty()) {
    std::fprintf(stderr, "bridge_bench_client: %s\n",
                 failure.empty() ? "no messages" : failure.c_str());
    return 1;
  }
  const nlohmann::json out = {{"topic", topic},
                              {"messages", messages.load()},
                              {"duration_s", duration_s},
                              {"rate_hz", static_cast<double>(messages.load()) / duration_s},
                              {"bytes", bytes},
                              {"latency_ms",
                               {{"p50", dsim::Percentile(latency_ms, 50)},
                                {"p90", dsim::Percentile(latency_ms, 90)},
                                {"p99", dsim::Percentile(latency_ms, 99)},
                                {"max", *std::max_element(latency_ms.begin(), latency_ms.end())}}}};
  nlohmann::json j = out;
  if (!wake_late_ms.empty()) {
    j["sleep_1ms_lateness_ms"] = {{"samples", wake_late_ms.size()},
                                  {"p50", dsim::Percentile(wake_late_ms, 50)},
                                  {"p99", dsim::Percentile(wake_late_ms, 99)}};
  }
  if (bridge_pid > 0 && cpu_start >= 0 && cpu_end >= 0) {
    j["bridge_cpu_s"] = cpu_end - cpu_start;
    j["bridge_cpu_ms_per_1000_messages"] =
        (cpu_end - cpu_start) * 1e3 / (static_cast<double>(messages.load()) / 1000.0);
  }
  std::cout << j.dump() << std::endl;
  return 0;
}
