#pragma once
// The sound_node process as a class (configure in the constructor, Run(), Stop()), so that a
// test can run it in-process beside its own writers.
//
// Plays the SoundEvents of a world (MusicWorld) into a timeline whose t = 0 is the node's
// construction: every scheduled sound is released sound::Player::kReleaseS before its time and
// synthesised at that time; a sound cancelled
// before its release makes no sound, one cancelled later is logged as too late. An event of an
// unknown kind or instrument, or one the player refuses (before the start, too far ahead, a bad
// strike velocity), is dropped, counted per reason and logged once.
//
// The timeline goes to a WAV file (out_wav), written at the end (duration_s, or Stop()), at
// least duration_s long, and/or as it is due to an ALSA device (play_device, as
// sound::AlsaOutput: frame k written k / rate - play_latency_s after the start, heard about
// then; the frames of a sound released after they were written are taken back and written
// again, where the device allows it, else the sound starts at the first frame it can still
// change: played_late). With a device and no WAV the timeline is forgotten as it is played. At the
// end the log of what was played, cancelled or cancelled too late is written.
#include <cstdint>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>

#include "dds/discovery_options.h"

namespace dsim {

struct SoundNodeOptions {
  std::string out_wav;           // the WAV file to write ("": none; then play_device is needed)
  std::string play_device;       // the ALSA device to play on as it goes ("": none)
  double play_latency_s = 0.02;  // the device's buffer: how far ahead frames are written
  std::string log_path;          // JSON lines: played, cancelled, cancelled too late ("": none)
  double duration_s = 0;         // stop after this long (0: at Stop())
  int domain = 0;
  std::string qos_file;  // "": the shipped profiles
  dds::DiscoveryOptions discovery;
};

class SoundNode {
 public:
  // Checks that out_wav can be written, opens the audio device, starts the timeline and
  // creates the DDS entities. Throws std::invalid_argument (an unwritable --out, neither --out
  // nor --play, a bad duration or latency), std::runtime_error (a device that cannot be opened)
  // or dds::DdsError.
  explicit SoundNode(const SoundNodeOptions& options);
  ~SoundNode();
  SoundNode(const SoundNode&) = delete;
  SoundNode& operator=(const SoundNode&) = delete;

  // Plays until duration_s or Stop(), then writes the WAV and the log. Returns the process exit
  // code (0); throws std::runtime_error if the WAV cannot be written.
  int Run();
  // Asks Run() to finish (thread- and signal-safe).
  void Stop();

  // played, played_late (after their time: released too late for the device), cancelled,
  // cancel_too_late, rejected (by reason), wav_s, and with a device "play" (device,
  // latency_s, frames_written, frames_dropped, frames_rewound, underruns). Complete once Run()
  // has returned.
  nlohmann::json summary() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace dsim
