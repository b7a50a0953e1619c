#include "sound/alsa_output.h"

#include <alsa/asoundlib.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <stdexcept>
#include <vector>

namespace dsim::sound {
namespace {

std::runtime_error AlsaError(const std::string& device, const std::string& what, int err) {
  return std::runtime_error("audio device '" + device + "': " + what + ": " + snd_strerror(err));
}

}  // namespace

AlsaOutput::AlsaOutput(const std::string& device, int rate_hz, double latency_s)
    : device_(device), rate_(rate_hz), latency_s_(latency_s) {
  if (!(latency_s >= 0.005 && latency_s <= 1.0))
    throw std::invalid_argument("the audio latency must be in [0.005, 1] s, got " +
                                std::to_string(latency_s));
  if (device.empty()) throw std::invalid_argument("no audio device named");
  if (const int err =
          snd_pcm_open(&pcm_, device.c_str(), SND_PCM_STREAM_PLAYBACK, SND_PCM_NONBLOCK);
      err < 0) {
    pcm_ = nullptr;
    throw AlsaError(device, "cannot open it for playback", err);
  }
  // Mono 16-bit at the timeline's rate, resampled and converted by ALSA where the device needs
  // it; the whole buffer about latency_s.
  if (const int err = snd_pcm_set_params(pcm_, SND_PCM_FORMAT_S16_LE, SND_PCM_ACCESS_RW_INTERLEAVED,
                                         1, static_cast<unsigned>(rate_hz), 1,
                                         static_cast<unsigned>(std::lround(latency_s * 1e6)));
      err < 0) {
    snd_pcm_close(pcm_);
    pcm_ = nullptr;
    throw AlsaError(device, "cannot play 16-bit mono at " + std::to_string(rate_hz) + " Hz", err);
  }
}

AlsaOutput::~AlsaOutput() {
  if (pcm_ != nullptr) snd_pcm_close(pcm_);
}

bool AlsaOutput::WriteUpTo(const Timeline& timeline, int64_t end) {
  std::vector<int16_t> buf;
  while (next_frame_ < end) {
    const int64_t n = std::min<int64_t>(end - next_frame_, 4096);
    buf.resize(static_cast<size_t>(n));
    for (int64_t k = 0; k < n; ++k)
      buf[static_cast<size_t>(k)] = Pcm16(timeline.At(static_cast<size_t>(next_frame_ + k)));
    const snd_pcm_sframes_t w = snd_pcm_writei(pcm_, buf.data(), static_cast<snd_pcm_uframes_t>(n));
    if (w == -EAGAIN) return false;  // full: the rest at the next call
    if (w == -EPIPE || w == -ESTRPIPE) {
      // Ran dry (or was suspended): restart it and write on.
      ++underruns_;
      if (const int err = snd_pcm_recover(pcm_, static_cast<int>(w), 1); err < 0)
        throw AlsaError(device_, "cannot restart it after an underrun", err);
      continue;
    }
    if (w < 0) throw AlsaError(device_, "cannot write to it", static_cast<int>(w));
    next_frame_ += w;
    written_ += w;
    if (w < n) return false;
  }
  return true;
}

void AlsaOutput::Pump(const Timeline& timeline, double now_s) {
  const int64_t due = static_cast<int64_t>(std::floor((now_s + latency_s_) * rate_));
  // More than two latencies behind: the device's clock is slower than the wall clock, or the
  // process was not scheduled; skip what is late so that the next sounds play on time.
  const int64_t late_limit = static_cast<int64_t>(2 * latency_s_ * rate_);
  if (!started_) {
    // The device starts at the first call: the frames before it are not the device's to play.
    started_ = true;
    next_frame_ = std::max<int64_t>(next_frame_, due - static_cast<int64_t>(latency_s_ * rate_));
  }
  if (due - next_frame_ > late_limit) {
    const int64_t skip = due - next_frame_ - late_limit / 2;
    dropped_ += skip;
    next_frame_ += skip;
  }
  WriteUpTo(timeline, due);
}

int64_t AlsaOutput::Rewind(int64_t frame) {
  const int64_t want = next_frame_ - std::max<int64_t>(frame, 0);
  if (want <= 0) return next_frame_;
  const snd_pcm_sframes_t can = snd_pcm_rewindable(pcm_);
  if (can <= 0) return next_frame_;
  const snd_pcm_sframes_t got =
      snd_pcm_rewind(pcm_, static_cast<snd_pcm_uframes_t>(std::min<int64_t>(want, can)));
  if (got > 0) {
    next_frame_ -= got;
    written_ -= got;
    rewound_ += got;
  }
  return next_frame_;
}

int64_t AlsaOutput::ChangeableFrom() {
  const snd_pcm_sframes_t can = snd_pcm_rewindable(pcm_);
  return next_frame_ - std::max<snd_pcm_sframes_t>(can, 0);
}

void AlsaOutput::Finish(const Timeline& timeline) {
  const int64_t end = static_cast<int64_t>(timeline.end_frame());
  snd_pcm_nonblock(pcm_, 0);  // blocking: write the rest and wait for it to play
  WriteUpTo(timeline, end);
  if (const int err = snd_pcm_drain(pcm_); err < 0 && err != -EPIPE)
    throw AlsaError(device_, "cannot drain it", err);
}

}  // namespace dsim::sound
