#pragma once
// The drum kit's own synthesis (no DDS): each strike is a short physically-shaped note added
// into a mono 16-bit PCM timeline, and the timeline is written as a WAV file.
//   snare:  a 190 Hz membrane mode with an exponential decay (tau 80 ms) plus a band of noise
//           (the snares, tau 60 ms);
//   tom:    a 110 Hz membrane mode whose pitch falls 15 % over the note (tau 180 ms);
//   cymbal: noise through a first-order high-pass (3 kHz), tau 600 ms;
//   bell:   inharmonic partials 1, 2.76, 5.40, 8.93 x 880 Hz (a free bar's modes), tau 900 ms.
// Loudness follows the strike speed: amplitude = min(1, v / kFullStrikeSpeed).
// Deterministic: the noise is seeded per strike from its time.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

namespace dsim::sound {

enum class Instrument { kSnare = 1, kTom = 2, kCymbal = 3, kBell = 4 };
// "snare", "tom", "cymbal", "bell"; throws std::invalid_argument otherwise.
Instrument ParseInstrument(const std::string& name);
const char* InstrumentName(Instrument i);
bool ValidInstrumentCode(uint32_t code);

inline constexpr double kFullStrikeSpeed = 4.0;  // m/s: a full-volume stroke

class Timeline {
 public:
  explicit Timeline(int rate_hz = 44100);
  int rate() const { return rate_; }
  // Adds a strike starting at t_s (s from the start of the timeline, >= 0); the part of it
  // before first_frame() is dropped.
  void AddStrike(double t_s, Instrument instrument, double strike_velocity);
  // Extends the timeline with silence to at least duration_s.
  void ExtendTo(double duration_s);
  double duration() const { return static_cast<double>(end_frame()) / rate_; }
  // The samples held: frames first_frame() .. end_frame() - 1.
  const std::vector<float>& samples() const { return samples_; }
  std::vector<float>& mutable_samples() { return samples_; }
  size_t first_frame() const { return first_; }
  size_t end_frame() const { return first_ + samples_.size(); }
  // Frame k's sample, 0 where none is held (before first_frame() or from end_frame()).
  float At(size_t frame) const {
    return frame >= first_ && frame < end_frame() ? samples_[frame - first_] : 0.0f;
  }
  // Forgets the frames before `frame` (a real-time output that has played them keeps memory
  // bounded); a timeline so trimmed can no longer be written as a WAV.
  void DiscardBefore(size_t frame);
  // Root mean square of the samples in [t0, t1) (s) that are held.
  double Rms(double t0, double t1) const;

 private:
  int rate_;
  size_t first_ = 0;
  std::vector<float> samples_;
};

// A sample as 16-bit PCM, clipped to [-1, 1]: what the WAV file and the audio device get.
inline int16_t Pcm16(float x) {
  return static_cast<int16_t>(std::lround(32767.0 * std::clamp(x, -1.0f, 1.0f)));
}

// 16-bit PCM mono (Pcm16). Throws std::runtime_error naming the file on failure, or when the
// timeline was trimmed (DiscardBefore).
void WriteWav(const std::string& path, const Timeline& timeline);
// The same file's bytes.
std::string WavBytes(const Timeline& timeline);
// One full-volume strike (kFullStrikeSpeed) of the instrument alone, from t = 0: what a player
// that scales by its own gain (the browser viewer: amplitude min(1, v / kFullStrikeSpeed), as
// AddStrike) plays for each strike.
Timeline StrikeSample(Instrument instrument, int rate_hz = 44100);
// Reads a file written by WriteWav (16-bit PCM mono); throws std::runtime_error otherwise.
Timeline ReadWav(const std::string& path);

}  // namespace dsim::sound
