// Pipeline latency (not a test): subscribes to PredictedPose and measures, for each pose of
// one sensor and lead, receipt time minus the time of the sensor sample it was predicted from
// (both CLOCK_REALTIME): sensor_source -> predictor_node -> this subscriber. Prints one JSON
// object: {"samples", "p50_us", "p99_us", "max_us", "lost"} (lost: gaps in sample numbers).
// Used by launch_scripts/predictor_latency.sh. Exits non-zero only if it cannot run.
#include <PredictedPosePubSubTypes.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <iostream>
#include <nlohmann/json.hpp>
#include <thread>
#include <vector>

#include "common/json_util.h"
#include "common/stats.h"
#include "dds/process_flags.h"
#include "idl/topics.h"
#include "wire/predictor_wire.h"

namespace {

std::atomic<bool> g_stop{false};
extern "C" void OnSignal(int) { g_stop = true; }

// Stamps each pose as it arrives, in Fast DDS's receive thread.
class Stamp : public eprosima::fastdds::dds::DataReaderListener {
 public:
  Stamp(uint32_t sensor, uint32_t lead_us, size_t count)
      : sensor_(sensor), lead_us_(lead_us), count_(count) {}
  void on_data_available(eprosima::fastdds::dds::DataReader* r) override {
    dsim::PredictedPose p;
    eprosima::fastdds::dds::SampleInfo info;
    while (r->take_next_sample(&p, &info) == eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK) {
      const int64_t now = dsim::wire::RealtimeNowNs();
      if (!info.valid_data || p.sensor_id() != sensor_ || p.lead_us() != lead_us_ ||
          latencies_us.size() >= count_)
        continue;
      if (last_ && p.sample_number() > last_ + 1) lost += p.sample_number() - last_ - 1;
      last_ = p.sample_number();
      latencies_us.push_back(1e-3 * static_cast<double>(now - p.sample_t_ns()));
    }
  }
  bool done() const { return latencies_us.size() >= count_; }
  std::vector<double> latencies_us;
  uint64_t lost = 0;

 private:
  uint32_t sensor_, lead_us_;
  size_t count_;
  uint64_t last_ = 0;
};

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "pose_latency: sample-to-prediction latency of predictor_node, as a subscriber sees it"};
  uint32_t sensor = 1;
  double lead = 1.0 / 30, timeout = 60;
  size_t count = 10000;
  dsim::dds::ProcessFlags flags;
  app.add_option("--sensor-id", sensor, "sensor");
  app.add_option("--lead", lead, "lead whose poses are timed (s)");
  app.add_option("--count", count, "poses to time")->check(CLI::PositiveNumber);
  app.add_option("--timeout", timeout, "give up after this long (s)")->check(CLI::PositiveNumber);
  dsim::dds::AddProcessFlags(app, flags);
  CLI11_PARSE(app, argc, argv);
  std::signal(SIGINT, OnSignal);
  std::signal(SIGTERM, OnSignal);
  try {
    Stamp stamp(sensor, static_cast<uint32_t>(std::lround(lead * 1e6)), count);
    {
      dsim::dds::Participant p(flags.domain, "pose_latency", dsim::dds::ResolveQosFile(flags.qos),
                               nullptr, flags.discovery());
      p.CreateReader(p.GetTopic<dsim::PredictedPosePubSubType>(dsim::topics::kPredictedPose),
                     dsim::dds::qos::kSensorStream, &stamp);
      std::fprintf(stderr, "pose_latency: ready\n");
      const auto deadline =
          std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout);
      while (!g_stop && !stamp.done() && std::chrono::steady_clock::now() < deadline)
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }  // the participant (and its receive thread) is gone before the figures are read
    const std::vector<double>& v = stamp.latencies_us;
    if (v.empty()) {
      std::fprintf(stderr, "pose_latency: no poses of sensor %u within %.0f s\n", sensor, timeout);
      return 1;
    }
    std::cout << dsim::DumpJsonLine({{"samples", v.size()},
                                     {"p50_us", dsim::Percentile(v, 50)},
                                     {"p99_us", dsim::Percentile(v, 99)},
                                     {"max_us", *std::max_element(v.begin(), v.end())},
                                     {"lost", stamp.lost},
                                     {"target_p99_us", 300}})
              << std::endl;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "pose_latency: %s\n", e.what());
    return 1;
  }
  return 0;
}
