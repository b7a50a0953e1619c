// mcap_bench: how fast `dsim record` can store ModalState samples, and how large its files
// are, in MCAP (each chunk compression) against the SQLite store. Prints one JSON object.
//
// The samples are real ModalState payloads (serialized by the generated type support, XCDR1
// with the encapsulation header, 124 bytes) of `--objects` objects over consecutive steps,
// moving on smooth trajectories (a world at rest would compress better than any real run,
// random floats worse). Each format writes them through the recording interface
// (record/recording.h), as the recorder does: one RecordedMessage per sample, the file
// flushed every 0.5 s of the world's time (the recorder's flush period), closed at the end.
// Figures are the median of `--runs` runs: messages/s and payload MB/s of writing (close
// included), and the file's bytes per object-step.
#include <ModalState.h>
#include <ModalStatePubSubTypes.h>
#include <fastdds/rtps/common/SerializedPayload.h>
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "idl/topics.h"
#include "record/recording.h"

namespace {

double Median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

std::vector<uint8_t> Serialize(const dsim::ModalState& s) {
  dsim::ModalStatePubSubType type;
  dsim::ModalState copy = s;
  eprosima::fastrtps::rtps::SerializedPayload_t payload(type.getSerializedSizeProvider(&copy)());
  if (!type.serialize(&copy, &payload)) throw std::runtime_error("ModalState does not serialize");
  return std::vector<uint8_t>(payload.data, payload.data + payload.length);
}

// Object k at step n: a body falling and spinning slowly, its modes ringing.
dsim::ModalState State(int object, int64_t step, double dt) {
  const double t = static_cast<double>(step) * dt;
  dsim::ModalState s;
  s.object_id(static_cast<uint32_t>(object));
  s.owner_node(static_cast<uint32_t>(1 + object % 2));
  s.step(static_cast<uint64_t>(step));
  s.epoch(1);
  const double x0 = 0.3 * (object % 5), y0 = 0.3 * (object / 5);
  s.p_WB({static_cast<float>(x0 + 0.01 * t), static_cast<float>(y0),
          static_cast<float>(1.0 + std::cos(t) * 0.2)});
  const double a = 0.5 * t + object;
  s.q_WB({static_cast<float>(std::cos(a / 2)), 0.f, 0.f, static_cast<float>(std::sin(a / 2))});
  s.v_WB({0.01f, 0.f, static_cast<float>(-0.2 * std::sin(t))});
  s.w_WB({0.f, 0.f, 0.5f});
  std::array<float, 12> modes{};
  for (int k = 0; k < 12; ++k)
    modes[k] = static_cast<float>(1e-4 * std::sin((10 + k) * t + object) * std::exp(-0.1 * t));
  s.modes(modes);
  return s;
}

struct Run {
  double seconds;
  int64_t file_bytes;
};

int64_t FileBytes(const std::string& path) {
  FILE* f = std::fopen(path.c_str(), "rb");
  if (!f) return -1;
  std::fseek(f, 0, SEEK_END);
  const long n = std::ftell(f);
  std::fclose(f);
  return n;
}

Run WriteOnce(const std::string& path, const dsim::RecordingOptions& options,
              const std::vector<dsim::RecordedMessage>& msgs, int flush_every) {
  const dsim::topics::TopicInfo& info = dsim::topics::Get("ModalState");
  const auto start = std::chrono::steady_clock::now();
  {
    auto w = dsim::CreateRecording(path, {{"domain", "0"}}, options);
    w->AddTopic(
        {"ModalState", std::string("dsim::") + info.type, info.qos_profile, info.schema_idl});
    for (size_t k = 0; k < msgs.size(); ++k) {
      w->Append(msgs[k]);
      if ((k + 1) % static_cast<size_t>(flush_every) == 0) w->Flush();
    }
    w->Close();
  }
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return {s, FileBytes(path)};
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"MCAP and SQLite write throughput and file size of ModalState recordings"};
  int objects = 25, runs = 5;
  int64_t steps = 10000;
  double dt = 0.002;
  std::string dir = "/tmp";
  app.add_option("--objects", objects, "objects per step (default 25)")->check(CLI::Range(1, 4096));
  app.add_option("--steps", steps, "steps (default 10000: 250,000 samples of 25 objects)")
      ->check(CLI::PositiveNumber);
  app.add_option("--runs", runs, "runs per format; the median is reported (default 5)")
      ->check(CLI::Range(1, 101));
  app.add_option("--dt", dt,
                 "step of the world, s: the recorder flushes every 0.5 s of it (default 0.002)")
      ->check(CLI::PositiveNumber);
  app.add_option("--dir", dir, "where the files are written (and removed)");
  CLI11_PARSE(app, argc, argv);

  std::vector<dsim::RecordedMessage> msgs;
  msgs.reserve(static_cast<size_t>(objects * steps));
  const int64_t t0 = 1'700'000'000'000'000'000;
  for (int64_t n = 0; n < steps; ++n) {
    for (int k = 1; k <= objects; ++k) {
      dsim::RecordedMessage m;
      m.topic = "ModalState";
      m.timestamp_ns = t0 + static_cast<int64_t>(static_cast<double>(n) * dt * 1e9) + 200'000 + k;
      m.source_timestamp_ns = t0 + static_cast<int64_t>(static_cast<double>(n) * dt * 1e9);
      m.writer = k % 2 ? "01.0f.00.00.01.00.00.00.00.00.00.00|0.0.1.3"
                       : "01.0f.00.00.02.00.00.00.00.00.00.00|0.0.1.3";
      m.data = Serialize(State(k, n, dt));
      msgs.push_back(std::move(m));
    }
  }
  const double payload_mb = static_cast<double>(msgs.size() * msgs.front().data.size()) / 1e6;
  const int flush_every = std::max(1, static_cast<int>(0.5 / dt) * objects);

  struct Format {
    const char* name;
    const char* ext;
    dsim::RecordingOptions options;
  };
  const std::vector<Format> formats = {
      {"mcap_zstd", ".mcap", {dsim::McapCompression::kZstd, 1 << 20}},
      {"mcap_lz4", ".mcap", {dsim::McapCompression::kLz4, 1 << 20}},
      {"mcap_none", ".mcap", {dsim::McapCompression::kNone, 1 << 20}},
      {"sqlite", ".db", {}},
  };
  nlohmann::json out = {{"messages", msgs.size()},
                        {"objects", objects},
                        {"steps", steps},
                        {"payload_bytes", msgs.front().data.size()},
                        {"runs", runs},
                        {"formats", nlohmann::json::object()}};
  for (const Format& f : formats) {
    const std::string path =
        dir + "/mcap_bench_" + std::to_string(::getpid()) + "_" + f.name + f.ext;
    std::vector<double> rate, mbps;
    int64_t bytes = 0;
    for (int r = 0; r < runs; ++r) {
      const Run run = WriteOnce(path, f.options, msgs, flush_every);
      rate.push_back(static_cast<double>(msgs.size()) / run.seconds);
      mbps.push_back(payload_mb / run.seconds);
      bytes = run.file_bytes;
      for (const char* suffix : {"", "-wal", "-shm"}) std::remove((path + suffix).c_str());
    }
    out["formats"][f.name] = {
        {"messages_per_s", Median(rate)},
        {"payload_mb_per_s", Median(mbps)},
        {"messages_per_s_min", *std::min_element(rate.begin(), rate.end())},
        {"file_bytes", bytes},
        {"bytes_per_object_step", static_cast<double>(bytes) / static_cast<double>(msgs.size())}};
  }
  std::cout << out.dump() << std::endl;
  return 0;
}
