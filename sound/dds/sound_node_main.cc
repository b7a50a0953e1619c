// sound_node --out FILE.wav [--log FILE.jsonl] [--duration S] [--domain N]
// Plays the SoundEvents of a world (MusicWorld): every scheduled sound is released 5 ms before
// its time and synthesised into the WAV timeline at that time (t = 0 at start-up); a sound
// cancelled before its release makes no sound. Writes the WAV and a JSON-lines log of what was
// played, cancelled or cancelled too late at the end (--duration, SIGINT or SIGTERM); see
// sound/dds/sound_node.h.
#include <CLI/CLI.hpp>

#include "dds/process.h"
#include "sound/dds/sound_node.h"

int main(int argc, char** argv) {
  dsim::dds::Process process("sound_node",
                             "sound_node: plays the world's SoundEvents into a WAV file");
  CLI::App& app = process.app();
  dsim::SoundNodeOptions o;
  app.add_option("--out", o.out_wav, "the WAV file to write")->required();
  app.add_option("--log", o.log_path, "JSON lines: sounds played, cancelled, cancelled too late");
  app.add_option("--duration", o.duration_s,
                 "stop after this many seconds (default: at SIGINT/SIGTERM)")
      ->check(CLI::Range(0.0, 86400.0));
  if (const auto rc = process.Parse(argc, argv, "sound_node")) return *rc;
  return process.RunNode<dsim::SoundNode>(o, dsim::dds::FailureIf<dsim::dds::DdsError>);
}
