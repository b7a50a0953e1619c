// An in-process SoundNode given SoundEvents by a writer of the test: what it plays into the
// WAV, what it silences and what it refuses.
#include "sound/dds/sound_node.h"

#include <PredictedPose.h>
#include <PredictionEvent.h>
#include <SoundEventPubSubTypes.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <thread>
#include <vector>

#include "common/realtime.h"
#include "dds/participant.h"
#include "idl/topics.h"
#include "sound/player.h"

namespace dsim {
namespace {

int Domain() { return 10 + static_cast<int>(::getpid() % 211); }
constexpr int64_t kS = 1000000000;

SoundEvent Event(uint64_t id, uint32_t kind, uint32_t instrument, int64_t t_ns, double velocity) {
  SoundEvent e;
  e.event_id(id);
  e.kind(kind);
  e.node_id(1);
  e.sensor_id(3);
  e.object_id(20);
  e.instrument(instrument);
  e.scheduled_t_ns(t_ns);
  e.strike_velocity(velocity);
  return e;
}

// The node's Run() on a thread of the test, stopped and joined however the test ends.
class Running {
 public:
  explicit Running(SoundNode& node) : node_(node), thread_([&node] { EXPECT_EQ(node.Run(), 0); }) {}
  ~Running() {
    node_.Stop();
    Join();
  }
  void Join() {
    if (thread_.joinable()) thread_.join();
  }

 private:
  SoundNode& node_;
  std::thread thread_;
};

// Whether the writer matched a reader (the node's) within timeout_s.
template <class W>
bool MatchedWithin(W& w, double timeout_s) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  eprosima::fastdds::dds::PublicationMatchedStatus matched;
  while (w.get()->get_publication_matched_status(matched), matched.current_count < 1) {
    if (std::chrono::steady_clock::now() > deadline) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return true;
}

TEST(SoundNode, PlaysScheduledSoundsSilencesCancelledOnesAndRefusesBadEvents) {
  const std::string dir =
      std::string(DSIM_BINARY_DIR) + "/test_tmp/sound_node_" + std::to_string(::getpid());
  std::filesystem::create_directories(dir);
  SoundNodeOptions o;
  o.out_wav = dir + "/out.wav";
  o.log_path = dir + "/log.jsonl";
  o.duration_s = 1.5;
  o.domain = Domain();
  const int64_t before_ns = RealtimeNowNs();
  SoundNode node(o);
  const int64_t after_ns = RealtimeNowNs();  // the timeline's t = 0 is in [before, after]
  Running run(node);

  {
    // Reliable and transient-local (dsim.event_log): what is written before the node's reader
    // matches reaches it all the same.
    dds::Participant p(Domain(), "sound_node_test", dds::ResolveQosFile(""));
    auto w = p.CreateWriter<SoundEventPubSubType>(topics::kSoundEvent, dds::qos::kEventLog);
    const int64_t hit = after_ns + 6 * kS / 10, feint = after_ns + 9 * kS / 10;
    SoundEvent a = Event(1, SOUND_SCHEDULED, INSTRUMENT_SNARE, hit, sound::kFullStrikeSpeed);
    SoundEvent b = Event(2, SOUND_SCHEDULED, INSTRUMENT_SNARE, feint, sound::kFullStrikeSpeed);
    SoundEvent b_cancel =
        Event(2, SOUND_CANCELLED, INSTRUMENT_SNARE, feint, sound::kFullStrikeSpeed);
    b_cancel.cancel_reason(CANCEL_BRAKING);
    b_cancel.evidence_model(PREDICTOR_MM_SHORT_MEMORY);
    b_cancel.evidence_alarm(PREDICTION_BRAKING);
    b_cancel.evidence_sigma(3.25);
    // Cancellations of the hit with malformed evidence: refused, so the hit still plays.
    SoundEvent a_cancel_no_reason =
        Event(1, SOUND_CANCELLED, INSTRUMENT_SNARE, hit, sound::kFullStrikeSpeed);
    SoundEvent a_cancel_nan = a_cancel_no_reason;
    a_cancel_nan.cancel_reason(CANCEL_LATE_ARRIVAL);
    a_cancel_nan.evidence_sigma(std::nan(""));
    SoundEvent odd_kind = Event(3, 9, INSTRUMENT_SNARE, hit, sound::kFullStrikeSpeed);
    SoundEvent odd_instrument = Event(4, SOUND_SCHEDULED, 42, hit, sound::kFullStrikeSpeed);
    SoundEvent too_early =
        Event(5, SOUND_SCHEDULED, INSTRUMENT_TOM, before_ns - kS, sound::kFullStrikeSpeed);
    ASSERT_TRUE(MatchedWithin(w, 10)) << "the node's reader did not match";
    for (SoundEvent* e : {&a, &b, &b_cancel, &a_cancel_no_reason, &a_cancel_nan, &odd_kind,
                          &odd_instrument, &too_early})
      w.Write(*e);
    // Until every event is acknowledged by the node (its reader is the only one on the domain).
    ASSERT_TRUE(w.WaitForAcknowledgments(1));
  }
  run.Join();

  const nlohmann::json s = node.summary();
  EXPECT_EQ(s["played"], 1);
  EXPECT_EQ(s["cancelled"], 1);
  EXPECT_EQ(s["cancel_too_late"], 0);
  EXPECT_EQ(s["rejected"],
            (nlohmann::json{{"unknown kind 9", 1},
                            {"unknown instrument 42", 1},
                            {"scheduled before the player started", 1},
                            {"cancellation with unknown reason 0", 1},
                            {"cancellation with evidence_sigma not finite and >= 0", 1}}));
  // The WAV lasts the duration at least (and a strike's whole note).
  const sound::Timeline wav = sound::ReadWav(o.out_wav);
  EXPECT_GE(wav.duration(), o.duration_s);
  EXPECT_DOUBLE_EQ(s["wav_s"].get<double>(), wav.duration());
  std::ifstream log(o.log_path);
  std::vector<nlohmann::json> lines;
  for (std::string line; std::getline(log, line);) lines.push_back(nlohmann::json::parse(line));
  ASSERT_EQ(lines.size(), 2u);
  EXPECT_EQ(lines[0]["event"], "cancelled");
  EXPECT_EQ(lines[0]["event_id"], 2);
  // Its evidence, as the cancellation gave it.
  EXPECT_EQ(lines[0]["cancel_reason"], "braking");
  EXPECT_EQ(lines[0]["evidence_model"], PREDICTOR_MM_SHORT_MEMORY);
  EXPECT_EQ(lines[0]["evidence_alarm"], PREDICTION_BRAKING);
  EXPECT_DOUBLE_EQ(lines[0]["evidence_sigma"].get<double>(), 3.25);
  EXPECT_EQ(lines[1]["event"], "played");
  EXPECT_EQ(lines[1]["event_id"], 1);
  // The hit is on the timeline at its scheduled time from the node's start, which lies
  // between the clock readings before and after its construction.
  const double hit_s = lines[1]["t_s"];
  EXPECT_GE(hit_s, 0.6 - 1e-9);
  EXPECT_LE(hit_s, 0.6 + (after_ns - before_ns) * 1e-9 + 1e-9);
  EXPECT_EQ(wav.Rms(0.0, hit_s - 0.001), 0.0);  // silence before the hit
  const double loud = wav.Rms(hit_s, hit_s + 0.1);
  EXPECT_GT(loud, 0.05);
  // The cancelled feint made no sound: only the hit's tail (tau 80 ms, 0.3 s on) is there.
  EXPECT_LT(wav.Rms(hit_s + 0.3, hit_s + 0.4), 0.2 * loud);
}

// With an audio device (alsa-lib's file device: the null sink, its frames also written to a
// file) the device plays what goes into the WAV, as it goes, sample for sample: a sound released
// 5 ms before its time, whose frames went out a latency (here 0.25 s) ahead, has them taken back
// and written again, so it starts on time; the cancelled one makes no sound.
TEST(SoundNode, PlaysOnAnAudioDeviceWhatItWritesIntoTheWav) {
  const std::string dir =
      std::string(DSIM_BINARY_DIR) + "/test_tmp/sound_node_play_" + std::to_string(::getpid());
  std::filesystem::create_directories(dir);
  SoundNodeOptions o;
  o.out_wav = dir + "/out.wav";
  o.log_path = dir + "/log.jsonl";
  o.play_device = "file:'" + dir + "/out.raw',raw";
  // A long buffer: the node would drop frames only if it stalled for two of them (0.5 s); the
  // hit's frames have gone out when it is released.
  o.play_latency_s = 0.25;
  o.duration_s = 1.5;
  o.domain = Domain() + 1;
  SoundNode node(o);
  const int64_t after_ns = RealtimeNowNs();
  Running run(node);
  {
    dds::Participant p(o.domain, "sound_node_test", dds::ResolveQosFile(""));
    auto w = p.CreateWriter<SoundEventPubSubType>(topics::kSoundEvent, dds::qos::kEventLog);
    const int64_t hit = after_ns + 9 * kS / 10, feint = after_ns + 12 * kS / 10;
    SoundEvent cancel = Event(2, SOUND_CANCELLED, INSTRUMENT_BELL, feint, sound::kFullStrikeSpeed);
    cancel.cancel_reason(CANCEL_BRAKING);
    cancel.evidence_model(PREDICTOR_MM_SHORT_MEMORY);
    cancel.evidence_alarm(PREDICTION_BRAKING);
    cancel.evidence_sigma(3.0);
    ASSERT_TRUE(MatchedWithin(w, 10)) << "the node's reader did not match";
    w.Write(Event(1, SOUND_SCHEDULED, INSTRUMENT_TOM, hit, sound::kFullStrikeSpeed));
    w.Write(Event(2, SOUND_SCHEDULED, INSTRUMENT_BELL, feint, sound::kFullStrikeSpeed));
    w.Write(cancel);
    ASSERT_TRUE(w.WaitForAcknowledgments(5));
  }
  run.Join();
  const nlohmann::json s = node.summary();
  EXPECT_EQ(s["played"], 1);
  EXPECT_EQ(s["played_late"], 0);
  EXPECT_EQ(s["cancelled"], 1);
  ASSERT_TRUE(s.contains("play"));
  EXPECT_EQ(s["play"]["frames_dropped"], 0);
  EXPECT_EQ(s["play"]["underruns"], 0);
  EXPECT_GT(s["play"]["frames_rewound"].get<int64_t>(), 0);
  const sound::Timeline wav = sound::ReadWav(o.out_wav);
  std::ifstream in(dir + "/out.raw", std::ios::binary);
  const std::string raw((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_EQ(s["play"]["frames_written"].get<int64_t>(), static_cast<int64_t>(raw.size() / 2));
  // The device started with the node's loop, a little after t = 0 (well before the hit): from
  // there on it has the WAV's frames.
  ASSERT_LE(raw.size(), 2 * wav.end_frame());
  const size_t skipped = wav.end_frame() - raw.size() / 2;
  EXPECT_LT(skipped, static_cast<size_t>(0.5 * 44100));
  const std::string wav_bytes = sound::WavBytes(wav);
  EXPECT_TRUE(raw == wav_bytes.substr(44 + 2 * skipped)) << "the device's frames differ";
  EXPECT_GT(wav.Rms(0.9, 1.0), 0.05);  // the tom is in both
}

TEST(SoundNode, RefusesAnAudioDeviceItCannotOpenOrNothingToPlayInto) {
  SoundNodeOptions o;
  o.play_device = "hw:97";
  EXPECT_THROW(SoundNode node(o), std::runtime_error);
  o.play_device.clear();
  try {
    SoundNode node(o);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "nothing to play into: give --out FILE.wav, --play DEVICE or both");
  }
}

TEST(SoundNode, RefusesAnOutputItCannotWrite) {
  SoundNodeOptions o;
  o.out_wav = "/nonexistent/dir/out.wav";
  try {
    SoundNode node(o);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "cannot write --out /nonexistent/dir/out.wav");
  }
}

}  // namespace
}  // namespace dsim
