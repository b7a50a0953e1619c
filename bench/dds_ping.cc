// Fast DDS round trip (not a test): the transport's own latency on the prediction pipeline's
// sample type and QoS, to set beside the pipeline's (pose_latency) and beside another vendor's
// (Cyclone DDS's ddsperf). `--role pong` echoes every SensorSample of topic
// dsim/bench/ping onto dsim/bench/pong, in its receive thread; `--role ping` writes COUNT
// samples at RATE Hz, stamped when written, and times each echo's return (CLOCK_REALTIME).
// Both use the profile of the sensor stream (dsim.sensor_stream: best effort, keep last).
// The ping prints one JSON object: {"samples", "rtt_p50_us", "rtt_p99_us", "rtt_max_us",
// "lost", "window_rtt_p50_us", "window_rtt_p99_us"}; the window figures are the medians over
// 1 s windows of each window's percentile, as ddsperf reports them (a window's p99 of 500
// samples leaves out its 5 slowest, so that median is below the whole run's p99). Used by
// launch_scripts/predictor_latency.sh --peers. Exits non-zero only if it cannot run.
#include <SensorSamplePubSubTypes.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <iostream>
#include <mutex>
#include <nlohmann/json.hpp>
#include <thread>
#include <vector>

#include "common/json_util.h"
#include "common/stats.h"
#include "dds/participant.h"
#include "dds/process_flags.h"
#include "dds/writer.h"
#include "wire/predictor_wire.h"

namespace {

using eprosima::fastrtps::types::ReturnCode_t;

std::atomic<bool> g_stop{false};
extern "C" void OnSignal(int) { g_stop = true; }

constexpr char kPingTopic[] = "dsim/bench/ping";
constexpr char kPongTopic[] = "dsim/bench/pong";

// Writes every sample it takes back on `echo`, unchanged.
class Echo : public eprosima::fastdds::dds::DataReaderListener {
 public:
  dsim::dds::Writer<dsim::SensorSample> echo;
  std::atomic<uint64_t> echoed{0};
  void on_data_available(eprosima::fastdds::dds::DataReader* r) override {
    dsim::SensorSample s;
    eprosima::fastdds::dds::SampleInfo info;
    while (r->take_next_sample(&s, &info) == ReturnCode_t::RETCODE_OK) {
      if (!info.valid_data) continue;
      echo.Write(s);
      ++echoed;
    }
  }
};

// Times the return of each sample the ping wrote.
class Return : public eprosima::fastdds::dds::DataReaderListener {
 public:
  explicit Return(size_t count) : count_(count) {}
  void on_data_available(eprosima::fastdds::dds::DataReader* r) override {
    dsim::SensorSample s;
    eprosima::fastdds::dds::SampleInfo info;
    while (r->take_next_sample(&s, &info) == ReturnCode_t::RETCODE_OK) {
      const int64_t now = dsim::wire::RealtimeNowNs();
      if (!info.valid_data) continue;
      std::lock_guard<std::mutex> lock(mu_);
      if (rtt_us_.size() >= count_) continue;
      rtt_us_.push_back(1e-3 * static_cast<double>(now - s.t_ns()));
    }
  }
  std::vector<double> rtt_us() const {
    std::lock_guard<std::mutex> lock(mu_);
    return rtt_us_;
  }
  size_t received() const {
    std::lock_guard<std::mutex> lock(mu_);
    return rtt_us_.size();
  }

 private:
  size_t count_;
  mutable std::mutex mu_;
  std::vector<double> rtt_us_;
};

bool WaitMatched(const dsim::dds::Writer<dsim::SensorSample>& w, double timeout_s) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  eprosima::fastdds::dds::PublicationMatchedStatus st;
  while (!g_stop && std::chrono::steady_clock::now() < deadline) {
    w.get()->get_publication_matched_status(st);
    if (st.current_count > 0) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return false;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"dds_ping: Fast DDS round trip of a SensorSample, ping and pong processes"};
  std::string role;
  double rate = 500, timeout = 60;
  size_t count = 5000;
  dsim::dds::ProcessFlags flags;
  app.add_option("--role", role, "ping (writes and times) or pong (echoes)")
      ->required()
      ->check(CLI::IsMember({"ping", "pong"}));
  app.add_option("--rate", rate, "samples per second (ping)")->check(CLI::Range(1.0, 20000.0));
  app.add_option("--count", count, "round trips to time (ping)")->check(CLI::PositiveNumber);
  app.add_option("--timeout", timeout, "give up after this long (s)")->check(CLI::PositiveNumber);
  dsim::dds::AddProcessFlags(app, flags);
  CLI11_PARSE(app, argc, argv);
  std::signal(SIGINT, OnSignal);
  std::signal(SIGTERM, OnSignal);
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout);
  try {
    dsim::dds::Participant p(flags.domain, "dds_ping." + role, dsim::dds::ResolveQosFile(flags.qos),
                             nullptr, flags.discovery());
    auto* ping = p.GetTopic<dsim::SensorSamplePubSubType>(kPingTopic);
    auto* pong = p.GetTopic<dsim::SensorSamplePubSubType>(kPongTopic);
    if (role == "pong") {
      Echo echo;
      echo.echo =
          p.CreateWriter<dsim::SensorSamplePubSubType>(kPongTopic, dsim::dds::qos::kSensorStream);
      p.CreateReader(ping, dsim::dds::qos::kSensorStream, &echo);
      std::fprintf(stderr, "dds_ping: pong ready\n");
      while (!g_stop && std::chrono::steady_clock::now() < deadline)
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
      std::fprintf(stderr, "dds_ping: echoed %llu\n",
                   static_cast<unsigned long long>(echo.echoed.load()));
      return 0;
    }
    Return ret(count);
    auto w =
        p.CreateWriter<dsim::SensorSamplePubSubType>(kPingTopic, dsim::dds::qos::kSensorStream);
    auto* r = p.CreateReader(pong, dsim::dds::qos::kSensorStream, &ret);
    if (!WaitMatched(w, timeout)) {
      std::fprintf(stderr, "dds_ping: no pong matched within %.0f s\n", timeout);
      return 1;
    }
    // The pong's writer must have matched this reader too before the first sample counts.
    eprosima::fastdds::dds::SubscriptionMatchedStatus sm;
    while (!g_stop && std::chrono::steady_clock::now() < deadline) {
      r->get_subscription_matched_status(sm);
      if (sm.current_count > 0) break;
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
    dsim::SensorSample s;
    s.sensor_id(1);
    const auto period = std::chrono::duration_cast<std::chrono::steady_clock::duration>(
        std::chrono::duration<double>(1.0 / rate));
    auto next = std::chrono::steady_clock::now();
    uint64_t sent = 0;
    while (!g_stop && sent < count && std::chrono::steady_clock::now() < deadline) {
      next += period;
      std::this_thread::sleep_until(next);
      s.sample_number(++sent);
      s.t_ns(dsim::wire::RealtimeNowNs());
      w.Write(s);
    }
    // The last echoes: a round trip is well under a second.
    const auto drain = std::chrono::steady_clock::now() + std::chrono::seconds(1);
    while (!g_stop && ret.received() < sent && std::chrono::steady_clock::now() < drain)
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    std::vector<double> v = ret.rtt_us();
    p.DeleteReader(r);
    const size_t window = std::max<size_t>(1, static_cast<size_t>(rate));
    std::vector<double> w50, w99;
    for (size_t b = 0; b + window <= v.size(); b += window) {
      const std::vector<double> win(v.begin() + static_cast<std::ptrdiff_t>(b),
                                    v.begin() + static_cast<std::ptrdiff_t>(b + window));
      w50.push_back(dsim::Percentile(win, 50));
      w99.push_back(dsim::Percentile(win, 99));
    }
    if (v.empty()) {
      std::fprintf(stderr, "dds_ping: no echo came back\n");
      return 1;
    }
    nlohmann::json out = {{"samples", v.size()},
                          {"rtt_p50_us", dsim::Percentile(v, 50)},
                          {"rtt_p99_us", dsim::Percentile(v, 99)},
                          {"rtt_max_us", *std::max_element(v.begin(), v.end())},
                          {"lost", sent - v.size()},
                          {"rate_hz", rate},
                          {"windows", w50.size()}};
    if (!w50.empty()) {
      out["window_rtt_p50_us"] = dsim::Percentile(w50, 50);
      out["window_rtt_p99_us"] = dsim::Percentile(w99, 50);
    }
    std::cout << dsim::DumpJsonLine(out) << std::endl;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "dds_ping: %s\n", e.what());
    return 1;
  }
  return 0;
}
