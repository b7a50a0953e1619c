// MusicWorld live (thesis sections 3.3-3.4): sensor_source -> predictor_node (Kalman poses and
// the bank's alarms and short-memory estimates) -> sim_node (strikes scheduled 1/15 s ahead,
// cancelled before their release) -> sound_node, as separate processes on their own domain.
// A drummer that only feints toward the snare (stops 1-3 cm above its head) gets sounds
// scheduled by the Kalman filter's overshoot and cancelled; one that strikes it gets them played.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdint>
#include <fstream>
#include <nlohmann/json.hpp>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "test/support/process_util.h"

namespace dsim::test {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr int kStrokes = 10;

// 1.5 s at rest above the snare of scenes/musicworld.yaml (head at 0.8 m over (0, 0)), then
// kStrokes strokes of the synthetic drummer's sizes (sensor_source --synthetic drum: from
// 0.12-0.3 m, 0.22-0.45 s each, the upswing rising to the next stroke's height): hits (|cos|,
// the velocity reversed at the head) or feints (cos^2 down to 1-3 cm above it), at 120 Hz
// with 0.5 mm of noise; then 1 s at rest.
void WriteStrokes(const std::string& path, bool feints) {
  const double h = 0.8, rest = 1.5;
  std::mt19937_64 rng(feints ? 3 : 4);
  std::uniform_real_distribution<double> amp(0.12, 0.3), dur(0.22, 0.45), depth(0.01, 0.03);
  std::normal_distribution<double> noise(0, 0.0005);
  struct Stroke {
    double t0, T, from, to, d;
  };
  std::vector<Stroke> strokes;
  double t0 = rest, from = amp(rng);
  for (int n = 0; n < kStrokes; ++n) {
    const Stroke s{t0, dur(rng), from, amp(rng), feints ? depth(rng) : 0.0};
    strokes.push_back(s);
    t0 += s.T;
    from = s.to;
  }
  std::ofstream f(path);
  f << "t,x,y,z\n";
  f.precision(9);
  for (int k = 0; k / 120.0 < t0 + 1.0; ++k) {
    const double t = k / 120.0;
    double z = h + (t < rest ? strokes.front().from : strokes.back().to);
    for (const Stroke& s : strokes) {
      if (t < s.t0 || t >= s.t0 + s.T) continue;
      const double u = (t - s.t0) / s.T, a = u < 0.5 ? s.from : s.to;
      z = feints ? h + s.d + (a - s.d) * std::pow(std::cos(kPi * u), 2)
                 : h + a * std::abs(std::cos(kPi * u));
    }
    f << t << "," << noise(rng) << "," << noise(rng) << "," << z + noise(rng) << "\n";
  }
}

struct Sounds {
  int played = 0, cancelled = 0;
  int cancel_events = 0;  // SOUND_CANCELLED events echoed, each checked for its evidence
};

// PREDICTION_* (idl/PredictionEvent.idl) and PREDICTOR_MM_SHORT_MEMORY (idl/PredictedPose.idl).
constexpr uint32_t kModelSwitch = 1, kReset = 3, kBraking = 4, kShortMemory = 14;

// Every cancellation `dsim echo SoundEvent` printed names its evidence (idl/SoundEvent.idl):
// a reason, the alarm and model behind it and a sigma that fits the reason. Returns how many.
int CheckCancellationEvidence(const std::string& echoed) {
  int n = 0;
  std::istringstream in(echoed.substr(0, echoed.rfind('\n') + 1));
  for (std::string line; std::getline(in, line);) {
    if (line.empty()) continue;
    const auto j = nlohmann::json::parse(line);
    if (j["kind"] != "cancelled") {
      EXPECT_EQ(j["cancel_reason"], "none") << line;
      EXPECT_EQ(j["evidence_sigma"], 0.0) << line;
      continue;
    }
    ++n;
    const std::string reason = j["cancel_reason"];
    const double sigma = j["evidence_sigma"];
    const uint32_t alarm = j["evidence_alarm"], model = j["evidence_model"];
    if (reason == "braking") {
      EXPECT_EQ(alarm, kBraking) << line;
      EXPECT_EQ(model, kShortMemory) << line;
      EXPECT_GT(sigma, 2.5) << line;  // raised above PredictorConfig::bank_brake_sigmas
    } else if (reason == "late_arrival") {
      EXPECT_EQ(alarm, 0u) << line;
      EXPECT_EQ(model, kShortMemory) << line;
      EXPECT_GT(sigma, 1.0) << line;  // later than the tolerance
    } else {
      EXPECT_EQ(reason, "not_reaching") << line;
      EXPECT_TRUE(alarm >= kModelSwitch && alarm <= kReset) << line;
      EXPECT_GE(sigma, 0.0) << line;
    }
  }
  return n;
}

// The latest time a sound is scheduled for (ns of CLOCK_REALTIME) among the SoundEvents that
// `dsim echo SoundEvent` has printed in full so far; 0 before the first.
int64_t LatestScheduledNs(const std::string& echoed) {
  int64_t latest = 0;
  std::istringstream in(echoed.substr(0, echoed.rfind('\n') + 1));
  for (std::string line; std::getline(in, line);) {
    if (line.empty()) continue;
    const auto j = nlohmann::json::parse(line);
    if (j["kind"] == "scheduled") latest = std::max(latest, j["scheduled_t_ns"].get<int64_t>());
  }
  return latest;
}

int64_t RealtimeNowNs() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(
             std::chrono::system_clock::now().time_since_epoch())
      .count();
}

Sounds RunDrummer(bool feints) {
  const std::string dir = TempDir(feints ? "musicworld_feints" : "musicworld_hits");
  const std::string trace = dir + "/strokes.csv", log = dir + "/sounds.jsonl";
  WriteStrokes(trace, feints);
  const std::string d = std::to_string(Domain(101) + (feints ? 0 : 1));
  Child sound({Bin("sound_node"), "--out", dir + "/drums.wav", "--log", log, "--domain", d});
  Child events({Bin("dsim"), "echo", "SoundEvent", "--domain", d});  // what the sound node is sent
  Child sim({Bin("sim_node"), "--node-id", "1", "--nodes", "1", "--scene",
             Source("scenes/musicworld.yaml"), "--rate", "250", "--domain", d});
  Child predictor({Bin("predictor_node"), "--sensor-id", "1", "--model", "kalman", "--leads",
                   "0.0333,0.0667", "--domain", d});
  const auto source = RunProcess({Bin("sensor_source"), "--sensor-id", "1", "--trace", trace,
                                  "--wait-subscribers", "1", "--domain", d});
  EXPECT_EQ(source.exit_code, 0) << source.err;
  // Until the time of every sound scheduled so far has come: the sound node has released each
  // (kReleaseS before its time) or, stopping, plays what has come due. The trace ends at rest,
  // 1 s after the last stroke, so no strike is scheduled after the source's last sample.
  EXPECT_TRUE(WaitUntil(
      [&] { return RealtimeNowNs() > LatestScheduledNs(ReadFile(events.out_path())); }, 10))
      << ReadFile(events.out_path());
  for (Child* c : {&predictor, &sim, &sound, &events}) c->Signal(SIGTERM);
  for (Child* c : {&predictor, &sim, &sound, &events}) EXPECT_EQ(c->Wait(20).exit_code, 0);
  Sounds r;
  for (const auto& line : ReadLines(log)) {
    const auto j = nlohmann::json::parse(line);
    EXPECT_EQ(j["instrument"], "snare") << line;
    r.played += j["event"] == "played";
    r.cancelled += j["event"] == "cancelled";
  }
  r.cancel_events = CheckCancellationEvidence(ReadFile(events.out_path()));
  return r;
}

TEST(MusicWorld, FeintsAreCancelledBeforeTheirReleaseAndHitsPlayed) {
  const Sounds feints = RunDrummer(true);
  // The filter overshoots toward the head on most feints: sounds are scheduled, and the bank
  // cancels them before their release (`dsim musicworld-eval` on the same trace: 10 false
  // hits by the Kalman filter alone, none with the cancellation).
  EXPECT_GE(feints.played + feints.cancelled, kStrokes / 2);
  EXPECT_LE(feints.played, 2) << "cancelled " << feints.cancelled;
  EXPECT_GE(feints.cancel_events, feints.cancelled);  // each named its evidence
  const Sounds hits = RunDrummer(false);
  EXPECT_GE(hits.played, kStrokes - 1) << "cancelled " << hits.cancelled;
  EXPECT_LE(hits.played, kStrokes);
}

}  // namespace
}  // namespace dsim::test
