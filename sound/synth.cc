#include "sound/synth.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <fstream>
#include <random>
#include <stdexcept>

namespace dsim::sound {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kNoteLengthS = 3.0;  // notes are cut after this (the bell is down 70 dB by then)

void Put16(std::string& out, uint16_t v) {
  out.push_back(static_cast<char>(v & 0xff));
  out.push_back(static_cast<char>(v >> 8));
}
void Put32(std::string& out, uint32_t v) {
  Put16(out, static_cast<uint16_t>(v & 0xffff));
  Put16(out, static_cast<uint16_t>(v >> 16));
}

}  // namespace

Instrument ParseInstrument(const std::string& name) {
  if (name == "snare") return Instrument::kSnare;
  if (name == "tom") return Instrument::kTom;
  if (name == "cymbal") return Instrument::kCymbal;
  if (name == "bell") return Instrument::kBell;
  throw std::invalid_argument("unknown instrument '" + name +
                              "'; instruments are snare, tom, cymbal, bell");
}

const char* InstrumentName(Instrument i) {
  switch (i) {
    case Instrument::kSnare:
      return "snare";
    case Instrument::kTom:
      return "tom";
    case Instrument::kCymbal:
      return "cymbal";
    case Instrument::kBell:
      return "bell";
  }
  return "?";
}

bool ValidInstrumentCode(uint32_t code) { return code >= 1 && code <= 4; }

Timeline::Timeline(int rate_hz) : rate_(rate_hz) {
  if (rate_hz < 8000 || rate_hz > 192000)
    throw std::invalid_argument("sample rate must be in 8000..192000 Hz");
}

void Timeline::ExtendTo(double duration_s) {
  const size_t n = static_cast<size_t>(std::ceil(std::max(0.0, duration_s) * rate_));
  if (end_frame() < n) samples_.resize(n - first_, 0.0f);
}

void Timeline::DiscardBefore(size_t frame) {
  if (frame <= first_) return;
  const size_t n = std::min(frame - first_, samples_.size());
  samples_.erase(samples_.begin(), samples_.begin() + static_cast<std::ptrdiff_t>(n));
  first_ = frame;
}

void Timeline::AddStrike(double t_s, Instrument instrument, double v) {
  if (!(t_s >= 0) || !std::isfinite(t_s) || !std::isfinite(v))
    throw std::invalid_argument("a strike needs a finite time >= 0 and speed");
  const double amp = std::clamp(v / kFullStrikeSpeed, 0.0, 1.0);
  const size_t start = static_cast<size_t>(std::llround(t_s * rate_));
  const size_t n = static_cast<size_t>(kNoteLengthS * rate_);
  if (start + n <= first_) return;  // all of it before what is held
  if (end_frame() < start + n) samples_.resize(start + n - first_, 0.0f);
  std::mt19937 rng(static_cast<uint32_t>(start * 2654435761u));
  std::uniform_real_distribution<double> noise(-1.0, 1.0);
  double hp_prev_in = 0, hp_prev_out = 0, phase = 0;
  const double dt = 1.0 / rate_;
  const double hp_a = 1.0 / (1.0 + 2 * kPi * 3000.0 * dt);
  for (size_t k = 0; k < n; ++k) {
    const double t = k * dt;
    double x = 0;
    switch (instrument) {
      case Instrument::kSnare:
        x = 0.6 * std::sin(2 * kPi * 190 * t) * std::exp(-t / 0.08) +
            0.4 * noise(rng) * std::exp(-t / 0.06);
        break;
      case Instrument::kTom: {
        const double f = 110 * (1 - 0.15 * std::min(1.0, t / 0.4));
        phase += 2 * kPi * f * dt;
        x = 0.9 * std::sin(phase) * std::exp(-t / 0.18);
        break;
      }
      case Instrument::kCymbal: {
        const double in = noise(rng);
        const double out = hp_a * (hp_prev_out + in - hp_prev_in);  // first-order high-pass
        hp_prev_in = in;
        hp_prev_out = out;
        x = 0.5 * out * std::exp(-t / 0.6);
        break;
      }
      case Instrument::kBell: {
        static const double ratios[4] = {1.0, 2.76, 5.40, 8.93},
                            weights[4] = {0.5, 0.25, 0.15, 0.1};
        for (int p = 0; p < 4; ++p)
          x += weights[p] * std::sin(2 * kPi * 880 * ratios[p] * t) * std::exp(-t * (1 + p) / 0.9);
        break;
      }
    }
    if (start + k >= first_) samples_[start + k - first_] += static_cast<float>(amp * x);
  }
}

double Timeline::Rms(double t0, double t1) const {
  const size_t a = std::max(first_, static_cast<size_t>(std::max(0.0, t0) * rate_));
  const size_t b = std::min(end_frame(), static_cast<size_t>(std::max(0.0, t1) * rate_));
  if (b <= a) return 0;
  double s = 0;
  for (size_t k = a; k < b; ++k) s += static_cast<double>(At(k)) * At(k);
  return std::sqrt(s / static_cast<double>(b - a));
}

std::string WavBytes(const Timeline& timeline) {
  if (timeline.first_frame() != 0)
    throw std::runtime_error("a timeline whose start was discarded has no WAV");
  std::string out;
  const auto& s = timeline.samples();
  const uint32_t data_bytes = static_cast<uint32_t>(s.size() * 2);
  out.reserve(44 + data_bytes);
  out += "RIFF";
  Put32(out, 36 + data_bytes);
  out += "WAVEfmt ";
  Put32(out, 16);
  Put16(out, 1);  // PCM
  Put16(out, 1);  // mono
  Put32(out, static_cast<uint32_t>(timeline.rate()));
  Put32(out, static_cast<uint32_t>(timeline.rate()) * 2);
  Put16(out, 2);
  Put16(out, 16);
  out += "data";
  Put32(out, data_bytes);
  for (float x : s) Put16(out, static_cast<uint16_t>(Pcm16(x)));
  return out;
}

void WriteWav(const std::string& path, const Timeline& timeline) {
  std::ofstream out(path, std::ios::binary);
  if (!out) throw std::runtime_error("cannot write " + path);
  const std::string bytes = WavBytes(timeline);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  if (!out) throw std::runtime_error("cannot write " + path);
}

Timeline StrikeSample(Instrument instrument, int rate_hz) {
  Timeline t(rate_hz);
  t.AddStrike(0.0, instrument, kFullStrikeSpeed);
  return t;
}

Timeline ReadWav(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read " + path);
  std::vector<char> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  auto u16 = [&](size_t at) {
    return static_cast<uint16_t>(static_cast<uint8_t>(bytes[at]) |
                                 (static_cast<uint8_t>(bytes[at + 1]) << 8));
  };
  auto u32 = [&](size_t at) {
    return static_cast<uint32_t>(u16(at)) | (static_cast<uint32_t>(u16(at + 2)) << 16);
  };
  if (bytes.size() < 44 || std::memcmp(bytes.data(), "RIFF", 4) != 0 ||
      std::memcmp(bytes.data() + 8, "WAVEfmt ", 8) != 0 || u16(20) != 1 || u16(22) != 1 ||
      u16(34) != 16 || std::memcmp(bytes.data() + 36, "data", 4) != 0) {
    throw std::runtime_error(path + " is not a 16-bit PCM mono WAV file");
  }
  const uint32_t n = std::min<uint32_t>(u32(40), static_cast<uint32_t>(bytes.size() - 44)) / 2;
  Timeline t(static_cast<int>(u32(24)));
  t.ExtendTo(static_cast<double>(n) / t.rate());
  auto& s = t.mutable_samples();
  for (uint32_t k = 0; k < n; ++k) s[k] = static_cast<int16_t>(u16(44 + 2 * k)) / 32767.0f;
  return t;
}

}  // namespace dsim::sound
