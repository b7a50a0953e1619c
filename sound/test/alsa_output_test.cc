// AlsaOutput on alsa-lib's own devices, which every machine has without a sound card: "null"
// (takes every frame, plays nothing) and "file:'PATH',raw" (the same, the frames also written to
// PATH), so that what reached the device can be read back.
#include "sound/alsa_output.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <stdexcept>
#include <thread>
#include <vector>

namespace dsim::sound {
namespace {

constexpr int kRate = 44100;

std::string TmpPath(const std::string& name) {
  const std::string dir =
      std::string(DSIM_BINARY_DIR) + "/test_tmp/alsa_output_" + std::to_string(::getpid());
  std::filesystem::create_directories(dir);
  return dir + "/" + name;
}

std::vector<int16_t> ReadRaw(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::vector<int16_t> out(bytes.size() / 2);
  std::memcpy(out.data(), bytes.data(), out.size() * 2);
  return out;
}

Timeline TwoStrikes() {
  Timeline t(kRate);
  t.AddStrike(0.01, Instrument::kSnare, kFullStrikeSpeed);
  t.AddStrike(1.1, Instrument::kBell, 0.5 * kFullStrikeSpeed);
  return t;
}

TEST(AlsaOutput, WritesTheFramesDueALatencyAheadAndAtTheEndTheRest) {
  const std::string raw = TmpPath("all.raw");
  const Timeline t = TwoStrikes();
  {
    AlsaOutput out("file:'" + raw + "',raw", kRate, 0.02);
    // At t = 0 the frames of the first latency are due; 10 ms later 441 more.
    out.Pump(t, 0.0);
    EXPECT_EQ(out.next_frame(), 882);
    out.Pump(t, 0.01);
    EXPECT_EQ(out.next_frame(), 882 + 441);
    out.Finish(t);
    EXPECT_EQ(out.next_frame(), static_cast<int64_t>(t.end_frame()));
    EXPECT_EQ(out.frames_written(), static_cast<int64_t>(t.end_frame()));
    EXPECT_EQ(out.frames_dropped(), 0);
    EXPECT_EQ(out.underruns(), 0);
  }
  // The device got the timeline, sample for sample, as the WAV has it.
  const std::vector<int16_t> got = ReadRaw(raw);
  ASSERT_EQ(got.size(), t.end_frame());
  for (size_t k = 0; k < got.size(); ++k) ASSERT_EQ(got[k], Pcm16(t.At(k))) << "frame " << k;
}

TEST(AlsaOutput, DropsWhatIsMoreThanTwoLatenciesLateSoThatTheRestPlaysOnTime) {
  const std::string raw = TmpPath("dropped.raw");
  const Timeline t = TwoStrikes();
  {
    AlsaOutput out("file:'" + raw + "',raw", kRate, 0.02);
    out.Pump(t, 0.0);  // frames 0 .. 881
    // A second with nothing written (the process not scheduled): the frames due by 1.02 s are
    // 44982; more than 2 latencies (1764 frames) behind, the writer skips to one latency
    // (882 frames) before them and writes on from there.
    out.Pump(t, 1.0);
    EXPECT_EQ(out.frames_dropped(), 44982 - 882 - 882);
    EXPECT_EQ(out.next_frame(), 44982);
    out.Finish(t);
  }
  const std::vector<int16_t> got = ReadRaw(raw);
  ASSERT_EQ(got.size(), t.end_frame() - (44982 - 882 - 882));
  for (size_t k = 0; k < 882; ++k) ASSERT_EQ(got[k], Pcm16(t.At(k))) << "frame " << k;
  // From frame 44100 on, at its own place in time: the bell at 1.1 s is where it belongs.
  for (size_t k = 882; k < got.size(); ++k)
    ASSERT_EQ(got[k], Pcm16(t.At(k - 882 + 44100))) << "frame " << k;
}

TEST(AlsaOutput, TakesBackFramesNotYetPlayedSoThatALateAdditionSoundsInTime) {
  const std::string raw = TmpPath("rewound.raw");
  Timeline t(kRate);
  t.ExtendTo(0.05);
  {
    AlsaOutput out("file:'" + raw + "',raw", kRate, 0.02);
    out.Pump(t, 0.0);  // frames 0 .. 881: silence
    EXPECT_EQ(out.next_frame(), 882);
    // A strike at 10 ms (frame 441), added after its frames went out: taken back from there.
    EXPECT_LE(out.ChangeableFrom(), 441);
    t.AddStrike(0.01, Instrument::kSnare, kFullStrikeSpeed);
    EXPECT_EQ(out.Rewind(441), 441);
    EXPECT_EQ(out.frames_rewound(), 441);
    out.Pump(t, 0.0);  // frames 441 .. 881 again, now with the strike
    EXPECT_EQ(out.next_frame(), 882);
    // Nothing later than what was written is taken back.
    EXPECT_EQ(out.Rewind(5000), 882);
    out.Finish(t);
  }
  const std::vector<int16_t> got = ReadRaw(raw);
  ASSERT_EQ(got.size(), t.end_frame());
  for (size_t k = 0; k < got.size(); ++k) ASSERT_EQ(got[k], Pcm16(t.At(k))) << "frame " << k;
  EXPECT_EQ(got[440], 0);
  EXPECT_NE(got[441 + 20], 0);
}

TEST(AlsaOutput, FollowsTheWallClockOnTheNullDevice) {
  const Timeline t = TwoStrikes();
  AlsaOutput out("null", kRate, 0.02);
  const auto t0 = std::chrono::steady_clock::now();
  double now_s = 0;
  while (now_s < 0.3) {
    now_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    out.Pump(t, now_s);
    // Never more than a latency ahead of the clock (a frame is written when it is due).
    ASSERT_LE(out.next_frame(), std::floor((now_s + 0.02) * kRate));
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  // The null device never fills up: everything due was written, nothing waits.
  EXPECT_GE(out.next_frame(), std::floor((0.3 + 0.02) * kRate) - 0.04 * kRate);
  EXPECT_EQ(out.underruns(), 0);
}

TEST(AlsaOutput, RefusesADeviceItCannotOpenAndALatencyOutOfRange) {
  try {
    AlsaOutput out("hw:97", kRate, 0.02);
    FAIL() << "opened hw:97";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("audio device 'hw:97': cannot open it for playback"),
              std::string::npos)
        << e.what();
  }
  EXPECT_THROW(AlsaOutput("null", kRate, 0.001), std::invalid_argument);
  EXPECT_THROW(AlsaOutput("null", kRate, std::nan("")), std::invalid_argument);
  EXPECT_THROW(AlsaOutput("", kRate, 0.02), std::invalid_argument);
}

}  // namespace
}  // namespace dsim::sound
