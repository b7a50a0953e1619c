#include "sound/dds/sound_node.h"

#include <SoundEventPubSubTypes.h>
#include <spdlog/spdlog.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fstream>
#include <stdexcept>

#include "common/json_util.h"
#include "common/realtime.h"
#include "dds/participant.h"
#include "dds/reject_counter.h"
#include "idl/topics.h"
#include "sound/alsa_output.h"
#include "sound/player.h"
#include "wire/predictor_wire.h"

namespace dsim {
namespace {

const SoundNodeOptions& Validated(const SoundNodeOptions& o) {
  if (!(o.duration_s >= 0 && o.duration_s <= 86400)) {
    throw std::invalid_argument("--duration must be in [0, 86400] s, got " +
                                std::to_string(o.duration_s));
  }
  if (o.out_wav.empty() && o.play_device.empty())
    throw std::invalid_argument("nothing to play into: give --out FILE.wav, --play DEVICE or both");
  if (!o.out_wav.empty()) {
    std::ofstream probe(o.out_wav);
    if (!probe) throw std::invalid_argument("cannot write --out " + o.out_wav);
  }
  return o;
}

}  // namespace

struct SoundNode::Impl {
  explicit Impl(const SoundNodeOptions& o)
      : opt(Validated(o)),
        output(opt.play_device.empty() ? nullptr
                                       : std::make_unique<sound::AlsaOutput>(
                                             opt.play_device, kRateHz, opt.play_latency_s)),
        start_ns(RealtimeNowNs()),
        player(start_ns, kRateHz) {}

  // The device's frames due by now. A sound released since the last call whose frames were
  // written already (the device is a latency ahead, the release 5 ms) has them taken back and
  // written again; what the device can no longer take back is no longer the timeline's to
  // change (a sound released for it starts after it), and without a WAV to write it is
  // forgotten.
  void Play() {
    if (!output) return;
    RewindToAdded();
    output->Pump(player.timeline(), (RealtimeNowNs() - start_ns) * 1e-9);
    const int64_t fixed = output->ChangeableFrom();
    player.PlayNoEarlierThan(static_cast<double>(fixed) / kRateHz);
    if (opt.out_wav.empty() &&
        fixed - static_cast<int64_t>(player.timeline().first_frame()) > kRateHz) {
      player.timeline().DiscardBefore(static_cast<size_t>(fixed));
    }
  }

  // Takes back from the device the frames of the sounds put into the timeline since the last
  // call, as far as it allows.
  void RewindToAdded() {
    if (const double t = player.TakeEarliestAdded(); std::isfinite(t))
      output->Rewind(static_cast<int64_t>(std::floor(t * kRateHz)));
  }

  static constexpr int kRateHz = 44100;

  // Everything that came since the last call, into the player.
  void Take() {
    SoundEvent e;
    eprosima::fastdds::dds::SampleInfo info;
    while (reader->take_next_sample(&e, &info) ==
           eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK) {
      if (!info.valid_data) continue;
      const int64_t now = RealtimeNowNs();
      if (const std::string why = wire::ValidateSoundEvent(e); !why.empty()) {
        rejected.Reject(why);
        continue;
      }
      if (e.kind() == SOUND_CANCELLED) {
        player.Cancel(e.event_id(), now,
                      {{"cancel_reason", topics::CancelReasonName(e.cancel_reason())},
                       {"evidence_model", e.evidence_model()},
                       {"evidence_alarm", e.evidence_alarm()},
                       {"evidence_sigma", e.evidence_sigma()}});
        continue;
      }
      if (!sound::ValidInstrumentCode(e.instrument())) {
        rejected.Reject("unknown instrument " + std::to_string(e.instrument()));
        continue;
      }
      const std::string why = player.Schedule(
          {e.event_id(), e.sensor_id(), e.object_id(), e.node_id(),
           static_cast<sound::Instrument>(e.instrument()), e.scheduled_t_ns(), e.strike_velocity()},
          now);
      if (!why.empty()) rejected.Reject(why);
    }
  }

  SoundNodeOptions opt;
  std::unique_ptr<sound::AlsaOutput> output;
  int64_t start_ns;
  sound::Player player;
  dds::RejectCounter rejected{"sound_node"};
  dds::DataAvailable wake;  // outlives the participant whose reader calls it
  std::unique_ptr<dds::Participant> participant;
  eprosima::fastdds::dds::DataReader* reader = nullptr;
  std::atomic<bool> stop{false};
};

SoundNode::SoundNode(const SoundNodeOptions& options) : impl_(std::make_unique<Impl>(options)) {
  Impl& g = *impl_;
  g.participant = std::make_unique<dds::Participant>(
      g.opt.domain, "sound_node", dds::ResolveQosFile(g.opt.qos_file), nullptr, g.opt.discovery);
  g.reader = g.participant->CreateReader(
      g.participant->GetTopic<SoundEventPubSubType>(topics::kSoundEvent), dds::qos::kEventLog,
      &g.wake);
  spdlog::info("sound_node: playing SoundEvents of domain {} into {}{}{}", g.opt.domain,
               g.opt.out_wav.empty() ? "" : g.opt.out_wav,
               g.opt.out_wav.empty() || !g.output ? "" : " and ",
               g.output ? "audio device '" + g.opt.play_device + "'" : "");
}

SoundNode::~SoundNode() = default;

void SoundNode::Stop() { impl_->stop = true; }

int SoundNode::Run() {
  Impl& g = *impl_;
  const auto t0 = std::chrono::steady_clock::now();
  const auto duration = std::chrono::duration<double>(g.opt.duration_s);
  while (!g.stop && (g.opt.duration_s <= 0 || std::chrono::steady_clock::now() - t0 < duration)) {
    g.Take();
    g.player.Advance(RealtimeNowNs());
    g.Play();
    // Woken by a new event at once; else every 0.5 ms, a tenth of the release lead, to
    // release what has come due (and keep the device's buffer full).
    g.wake.Wait(0.0005);
  }
  g.participant.reset();
  g.player.Advance(RealtimeNowNs());
  g.player.timeline().ExtendTo(std::max(g.opt.duration_s, (RealtimeNowNs() - g.start_ns) * 1e-9));
  if (g.output) {
    g.RewindToAdded();  // the sounds of the last release too
    g.output->Finish(g.player.timeline());
  }
  if (!g.opt.out_wav.empty()) sound::WriteWav(g.opt.out_wav, g.player.timeline());
  if (!g.opt.log_path.empty()) {
    std::ofstream log(g.opt.log_path);
    for (const auto& j : g.player.log()) log << DumpJsonLine(j) << "\n";
  }
  spdlog::info("sound_node: {}", DumpJsonLine(summary()));
  return 0;
}

nlohmann::json SoundNode::summary() const {
  const Impl& g = *impl_;
  nlohmann::json j = {{"played", g.player.played()},
                      {"played_late", g.player.played_late()},
                      {"cancelled", g.player.cancelled()},
                      {"cancel_too_late", g.player.too_late()},
                      {"rejected", g.rejected.counts()},
                      {"wav_s", g.opt.out_wav.empty() ? 0.0 : g.player.timeline().duration()}};
  if (g.output) {
    j["play"] = {{"device", g.output->device()},
                 {"latency_s", g.output->latency_s()},
                 {"frames_written", g.output->frames_written()},
                 {"frames_dropped", g.output->frames_dropped()},
                 {"frames_rewound", g.output->frames_rewound()},
                 {"underruns", g.output->underruns()}};
  }
  return j;
}

}  // namespace dsim
