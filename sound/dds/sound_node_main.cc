// sound_node --out FILE.wav [--log FILE.jsonl] [--duration S] [--domain N]
// Plays the SoundEvents of a world (MusicWorld): every scheduled sound is released 5 ms before
// its time and synthesised into the WAV timeline at that time (t = 0 at start-up); a sound
// cancelled before its release makes no sound. Writes the WAV and a JSON-lines log of what was
// played, cancelled or cancelled too late at the end (--duration, SIGINT or SIGTERM).
#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <fstream>
#include <map>
#include <thread>

#include <CLI/CLI.hpp>
#include <SoundEventPubSubTypes.h>
#include <nlohmann/json.hpp>
#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

#include <fastdds/dds/subscriber/SampleInfo.hpp>

#include "common/json_util.h"
#include "common/realtime.h"
#include "sim_node/dds/process_flags.h"
#include "sound/player.h"

namespace {

std::atomic<bool> g_stop{false};
extern "C" void OnSignal(int) { g_stop = true; }

}  // namespace

int main(int argc, char** argv) {
  spdlog::set_default_logger(spdlog::stderr_color_mt("sound_node"));
  CLI::App app{"sound_node: plays the world's SoundEvents into a WAV file"};
  std::string out, log_path;
  double duration = 0;
  app.add_option("--out", out, "the WAV file to write")->required();
  app.add_option("--log", log_path, "JSON lines: sounds played, cancelled, cancelled too late");
  app.add_option("--duration", duration, "stop after this many seconds (default: at SIGINT/SIGTERM)")
      ->check(CLI::Range(0.0, 86400.0));
  dsim::dds::ProcessFlags dds_flags;
  dsim::dds::AddProcessFlags(app, dds_flags);
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::fprintf(stderr, "sound_node: %s (see --help)\n", e.what());
    return 2;
  }
  if (const std::string refusal = dsim::dds::UseSecurity(dds_flags, "sound_node", "sound_node"); !refusal.empty()) {
    std::fprintf(stderr, "%s\n", refusal.c_str());
    return 2;
  }
  std::signal(SIGINT, OnSignal);
  std::signal(SIGTERM, OnSignal);
  try {
    {
      std::ofstream probe(out);
      if (!probe) throw std::invalid_argument("cannot write --out " + out);
    }
    const int64_t start = dsim::RealtimeNowNs();
    dsim::sound::Player player(start);
    std::map<std::string, int64_t> rejected;
    auto reject = [&](const std::string& why) {
      if (rejected[why]++ == 0) spdlog::warn("sound_node: rejected a SoundEvent: {} (counted from now on)", why);
    };
    {
      dsim::dds::Participant p(dds_flags.domain, "sound_node", dsim::dds::ResolveQosFile(dds_flags.qos), nullptr,
                               dds_flags.discovery());
      auto* reader = p.CreateReader(p.GetTopic<dsim::SoundEventPubSubType>("SoundEvent"), dsim::dds::qos::kEventLog);
      spdlog::info("sound_node: playing SoundEvents of domain {} into {}", dds_flags.domain, out);
      const auto t0 = std::chrono::steady_clock::now();
      while (!g_stop && (duration <= 0 || std::chrono::steady_clock::now() - t0 < std::chrono::duration<double>(duration))) {
        dsim::SoundEvent e;
        eprosima::fastdds::dds::SampleInfo info;
        while (reader->take_next_sample(&e, &info) == eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK) {
          if (!info.valid_data) continue;
          const int64_t now = dsim::RealtimeNowNs();
          if (e.kind() == dsim::SOUND_CANCELLED) {
            player.Cancel(e.event_id(), now);
            continue;
          }
          if (e.kind() != dsim::SOUND_SCHEDULED) {
            reject("unknown kind " + std::to_string(e.kind()));
            continue;
          }
          if (!dsim::sound::ValidInstrumentCode(e.instrument())) {
            reject("unknown instrument " + std::to_string(e.instrument()));
            continue;
          }
          const std::string why = player.Schedule({e.event_id(), e.sensor_id(), e.object_id(), e.node_id(),
                                                   static_cast<dsim::sound::Instrument>(e.instrument()), e.scheduled_t_ns(),
                                                   e.strike_velocity()},
                                                  now);
          if (!why.empty()) reject(why);
        }
        player.Advance(dsim::RealtimeNowNs());
        std::this_thread::sleep_for(std::chrono::microseconds(500));
      }
    }
    player.Advance(dsim::RealtimeNowNs());
    player.timeline().ExtendTo(std::max(duration, (dsim::RealtimeNowNs() - start) * 1e-9));
    dsim::sound::WriteWav(out, player.timeline());
    if (!log_path.empty()) {
      std::ofstream log(log_path);
      for (const auto& j : player.log()) log << dsim::DumpJsonLine(j) << "\n";
    }
    const nlohmann::json summary = {{"played", player.played()}, {"cancelled", player.cancelled()},
                                    {"cancel_too_late", player.too_late()}, {"rejected", rejected},
                                    {"wav_s", player.timeline().duration()}};
    spdlog::info("sound_node: {} -> {}", dsim::DumpJsonLine(summary), out);
  } catch (const dsim::dds::DdsError& e) {
    std::fprintf(stderr, "sound_node: %s\n", e.what());
    return 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "sound_node: %s\n", e.what());
    return 2;
  }
  return 0;
}
