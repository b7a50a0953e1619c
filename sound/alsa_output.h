#pragma once
// Real-time playback of a Timeline on an ALSA PCM device: "default" (the machine's sound,
// through PulseAudio or PipeWire where they run), "hw:0", "null" (a sink that takes every
// frame and plays nothing: a machine without a sound card), or "file:'out.raw',raw" (the
// frames written to a file as well). 16-bit mono at the timeline's rate; ALSA's plug layer
// converts where the device needs it.
//
// Frame k of the timeline is due at t = k / rate s after the timeline's start. Pump(now_s)
// writes the frames due up to now_s + latency_s, never blocking: a device that is full takes
// the rest at the next call, one that ran dry (an underrun) is restarted and counted. The
// writer follows the wall clock, not the device's: a device whose clock is slower falls behind,
// and frames more than two latencies late are dropped (counted) so that what plays stays on
// time; one that is faster runs dry now and then. A frame written is heard about latency_s
// later. A sound added to the timeline after its frames were written is not lost: Rewind takes
// back the frames the device has not played yet (ALSA's rewind; the hw, plug, dmix, null and
// file devices allow it, PulseAudio's plugin does not), so that the next Pump writes them again;
// ChangeableFrom() says from which frame on the timeline can still change what is heard.
#include <cstdint>
#include <string>

#include "sound/synth.h"

struct _snd_pcm;

namespace dsim::sound {

class AlsaOutput {
 public:
  // Opens `device` for playback at the timeline's rate with a buffer of about latency_s (in
  // [0.005, 1] s). Throws std::invalid_argument for a latency out of range and
  // std::runtime_error naming the device and ALSA's reason when it cannot be opened or set up.
  AlsaOutput(const std::string& device, int rate_hz, double latency_s);
  ~AlsaOutput();
  AlsaOutput(const AlsaOutput&) = delete;
  AlsaOutput& operator=(const AlsaOutput&) = delete;

  // Writes the timeline's frames due by now_s + latency_s (silence where the timeline has
  // none yet); the first call starts the device at now_s (the frames before are not written).
  // Throws std::runtime_error when the device fails in a way a restart cannot mend.
  void Pump(const Timeline& timeline, double now_s);
  // Writes the frames up to the timeline's end and waits until the device has played them.
  void Finish(const Timeline& timeline);
  // Takes back the frames from `frame` on that were written and not yet played, as far as the
  // device allows (from the earliest it allows where `frame` is earlier): the next Pump writes
  // them again from the timeline. Returns the first frame that will be written again
  // (next_frame() where nothing could be taken back).
  int64_t Rewind(int64_t frame);
  // The first frame whose samples can still change what the device plays: the frames before it
  // are the device's (next_frame() less what it could take back).
  int64_t ChangeableFrom();

  // The next frame to write: everything before it has been written (or dropped).
  int64_t next_frame() const { return next_frame_; }
  int64_t frames_written() const { return written_; }
  int64_t frames_dropped() const { return dropped_; }
  // Frames taken back by Rewind (and written again).
  int64_t frames_rewound() const { return rewound_; }
  int underruns() const { return underruns_; }
  double latency_s() const { return latency_s_; }
  const std::string& device() const { return device_; }

 private:
  // Writes frames [next_frame_, end) as far as the device takes them; false when it is full.
  bool WriteUpTo(const Timeline& timeline, int64_t end);

  std::string device_;
  int rate_;
  double latency_s_;
  _snd_pcm* pcm_ = nullptr;
  int64_t next_frame_ = 0, written_ = 0, dropped_ = 0, rewound_ = 0;
  int underruns_ = 0;
  bool started_ = false;
};

}  // namespace dsim::sound
