#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <stdexcept>

#include "sound/player.h"
#include "sound/synth.h"
#include "test/support/expect_throws.h"

namespace dsim::sound {
namespace {

constexpr int64_t kS = 1000000000;

TEST(Synth, AStrikeSoundsWhereItIsAndLouderWhenHarder) {
  Timeline t;
  t.AddStrike(0.5, Instrument::kSnare, 2.0);
  t.AddStrike(2.0, Instrument::kSnare, 4.0);
  EXPECT_EQ(t.Rms(0.0, 0.5), 0.0);  // silence before the strike
  EXPECT_GT(t.Rms(0.5, 0.6), 0.05);
  EXPECT_NEAR(t.Rms(2.0, 2.1) / t.Rms(0.5, 0.6), 2.0,
              0.05);  // twice the speed, twice the amplitude
  for (Instrument i : {Instrument::kTom, Instrument::kCymbal, Instrument::kBell}) {
    Timeline u;
    u.AddStrike(0.0, i, 4.0);
    EXPECT_GT(u.Rms(0.0, 0.1), 0.02) << InstrumentName(i);
    EXPECT_LT(u.Rms(2.5, 3.0), 0.1 * u.Rms(0.0, 0.1)) << InstrumentName(i);  // it decays
  }
  DSIM_EXPECT_THROWS_MESSAGE(
      ParseInstrument("kazoo"), std::invalid_argument,
      "unknown instrument 'kazoo'; instruments are snare, tom, cymbal, bell");
}

TEST(Synth, WavRoundTrips) {
  Timeline t(22050);
  t.AddStrike(0.1, Instrument::kBell, 3.0);
  const std::string path =
      (std::filesystem::temp_directory_path() / ("dsim_wav_" + std::to_string(getpid()) + ".wav"))
          .string();
  WriteWav(path, t);
  const Timeline back = ReadWav(path);
  EXPECT_EQ(back.rate(), 22050);
  ASSERT_EQ(back.samples().size(), t.samples().size());
  for (size_t k = 0; k < t.samples().size(); k += 97)
    EXPECT_NEAR(back.samples()[k], t.samples()[k], 1.0 / 32767 + 1e-6);
  std::filesystem::remove(path);
  DSIM_EXPECT_THROWS_MESSAGE(ReadWav(path), std::runtime_error,
                             R"(^cannot read .*dsim_wav_[0-9]+\.wav$)");
}

TEST(Player, CancelBeforeReleaseSilencesAfterIsTooLate) {
  Player p(0);
  SoundRequest a{1, 1, 10, 1, Instrument::kSnare, 1 * kS, 3.0};
  SoundRequest b{2, 1, 10, 1, Instrument::kSnare, 2 * kS, 3.0};
  SoundRequest c{3, 2, 11, 1, Instrument::kTom, 3 * kS, 3.0};
  EXPECT_EQ(p.Schedule(a, 0), "");
  EXPECT_EQ(p.Schedule(b, 0), "");
  EXPECT_EQ(p.Schedule(c, 0), "");
  EXPECT_EQ(p.Schedule(a, 0), "");  // a repeat changes nothing
  p.Cancel(2, 2 * kS - kS / 10);    // 100 ms before: in time
  p.Advance(1 * kS - 6000000);      // 6 ms before a: not yet released
  EXPECT_EQ(p.played(), 0);
  p.Advance(1 * kS - 4000000);  // 4 ms before: released
  EXPECT_EQ(p.played(), 1);
  p.Advance(3 * kS);
  p.Cancel(3, 3 * kS, {{"cancel_reason", "late_arrival"}});  // after its release: too late
  p.timeline().ExtendTo(4.0);
  EXPECT_EQ(p.played(), 2);
  EXPECT_EQ(p.cancelled(), 1);
  EXPECT_EQ(p.too_late(), 1);
  EXPECT_GT(p.timeline().Rms(1.0, 1.1), 0.02);
  EXPECT_LT(p.timeline().Rms(2.0, 2.1),
            0.2 * p.timeline().Rms(1.0, 1.1));  // b made no sound (a's tail only)
  EXPECT_EQ(p.log().size(), 4u);
  EXPECT_EQ(p.log()[0]["event"], "cancelled");
  EXPECT_FALSE(p.log()[0].contains("cancel_reason"));  // none given
  EXPECT_EQ(p.log()[3]["event"], "cancel_too_late");
  EXPECT_EQ(p.log()[3]["cancel_reason"], "late_arrival");  // the evidence is logged with it
  EXPECT_EQ(p.Schedule({4, 1, 10, 1, Instrument::kSnare, -1, 1.0}, 0),
            "scheduled before the player started");
  EXPECT_EQ(p.Schedule({5, 1, 10, 1, Instrument::kSnare, 20 * kS, 1.0}, 0),
            "scheduled more than 10 s ahead");
  EXPECT_EQ(p.Schedule({6, 1, 10, 1, Instrument::kSnare, 5 * kS, NAN}, 0),
            "strike velocity out of range");
}

TEST(Player, ARealTimeOutputLearnsWhereTheTimelineChangedAndStartsALateSoundAtItsFloor) {
  Player p(0);
  EXPECT_EQ(p.Schedule({1, 1, 10, 1, Instrument::kSnare, 1 * kS, 3.0}, 0), "");
  EXPECT_EQ(p.Schedule({2, 1, 10, 1, Instrument::kTom, 2 * kS, 3.0}, 0), "");
  EXPECT_TRUE(std::isinf(p.TakeEarliestAdded()));  // nothing released yet
  p.Advance(1 * kS - 4000000);                     // 4 ms before: released, at its own time
  EXPECT_EQ(p.played(), 1);
  EXPECT_DOUBLE_EQ(p.TakeEarliestAdded(), 1.0);
  EXPECT_TRUE(std::isinf(p.TakeEarliestAdded()));  // taken
  // The device has played up to 2.01 s when the second sound is released: it starts there.
  p.PlayNoEarlierThan(2.01);
  p.Advance(2 * kS);
  EXPECT_EQ(p.played(), 2);
  EXPECT_EQ(p.played_late(), 1);
  EXPECT_DOUBLE_EQ(p.log().back()["t_s"].get<double>(), 2.01);
  EXPECT_NEAR(p.log().back()["late_s"].get<double>(), 0.01, 1e-12);
  EXPECT_DOUBLE_EQ(p.TakeEarliestAdded(), 2.01);
}

TEST(Synth, ATrimmedTimelineKeepsItsTimesAndHasNoWav) {
  Timeline whole, trimmed;
  whole.AddStrike(0.5, Instrument::kSnare, 3.0);
  trimmed.AddStrike(0.5, Instrument::kSnare, 3.0);
  trimmed.DiscardBefore(44100 / 2 + 100);
  EXPECT_EQ(trimmed.first_frame(), 44100u / 2 + 100);
  EXPECT_EQ(trimmed.end_frame(), whole.end_frame());
  EXPECT_DOUBLE_EQ(trimmed.duration(), whole.duration());
  for (size_t k = 0; k < whole.end_frame(); k += 97)
    ASSERT_EQ(trimmed.At(k), k < trimmed.first_frame() ? 0.0f : whole.At(k)) << k;
  // A strike partly before what is held keeps only the rest, at its own place.
  trimmed.AddStrike(0.5, Instrument::kTom, 3.0);
  whole.AddStrike(0.5, Instrument::kTom, 3.0);
  EXPECT_EQ(trimmed.At(44100 / 2 + 200), whole.At(44100 / 2 + 200));
  EXPECT_NEAR(trimmed.Rms(0.6, 0.7), whole.Rms(0.6, 0.7), 1e-9);
  EXPECT_THROW(WavBytes(trimmed), std::runtime_error);
}

}  // namespace
}  // namespace dsim::sound
