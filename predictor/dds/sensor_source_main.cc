// sensor_source --sensor-id S (--trace FILE.csv | --synthetic drum|circle|random_jerk)
//               [--seed N] [--duration S] [--rate HZ] [--loop] [--wait-subscribers N]
//               [--write-trace FILE]
// Plays a recorded trace (docs/file_formats.md "Traces and noise models") or a synthetic motion
// onto SensorSample in real time: sample k goes out at start + (t_k - t_0) and carries that instant
// (ns of CLOCK_REALTIME). --rate: the synthetic motion's sample rate, or at most that many samples
// per second of a trace. A malformed trace is refused with file:line and the reason.
#include <SensorSamplePubSubTypes.h>
#include <spdlog/spdlog.h>

#include <CLI/CLI.hpp>
#include <chrono>
#include <stdexcept>
#include <thread>

#include "dds/participant.h"
#include "dds/process.h"
#include "idl/topics.h"
#include "predictor/synthetic.h"
#include "predictor/trace.h"
#include "wire/predictor_wire.h"

int main(int argc, char** argv) {
  dsim::dds::Process process(
      "sensor_source",
      "sensor_source: plays a tracker trace or a synthetic motion onto SensorSample");
  CLI::App& app = process.app();
  uint32_t sensor_id = 0;
  std::string trace_file, synthetic;
  uint64_t seed = 1;
  double duration = 30, rate = 0, drum_height = 0.8, noise = 0.0005;
  bool loop = false, stamp_at_send = false;
  std::string write_trace;
  int wait_subscribers = 0;
  app.add_option("--sensor-id", sensor_id, "sensor id of the samples")->required();
  auto* t_opt = app.add_option("--trace", trace_file, "trace CSV (t,x,y,z[,qw,qx,qy,qz])");
  auto* s_opt = app.add_option("--synthetic", synthetic, "drum, circle or random_jerk")
                    ->check(CLI::IsMember({"drum", "circle", "random_jerk"}));
  t_opt->excludes(s_opt);
  app.add_option("--seed", seed, "synthetic: random seed");
  app.add_option("--duration", duration, "synthetic: seconds of motion")
      ->check(CLI::PositiveNumber);
  app.add_option("--noise", noise, "synthetic: measurement noise, standard deviation (m)")
      ->check(CLI::NonNegativeNumber);
  app.add_option("--drum-height", drum_height, "synthetic drum: height of the drum head (m)");
  app.add_option("--rate", rate, "samples per second (synthetic, default 120; trace: at most)")
      ->check(CLI::PositiveNumber);
  app.add_flag("--loop", loop, "start over at the end, until stopped");
  app.add_flag("--stamp-at-send", stamp_at_send,
               "stamp each sample with the time it is written, as a live tracker stamps its "
               "acquisition (default: its time in the trace; a late wake-up of this process "
               "then counts in every consumer's latency)");
  app.add_option("--write-trace", write_trace,
                 "write the samples as a trace CSV to this file and exit (no DDS)");
  app.add_option("--wait-subscribers", wait_subscribers,
                 "wait (up to 10 s) for this many matched readers first")
      ->check(CLI::NonNegativeNumber);
  app.callback([&] {
    if (trace_file.empty() && synthetic.empty())
      throw CLI::ValidationError("one of --trace or --synthetic is required");
  });
  if (const auto rc = process.Parse(argc, argv, "sensor_source")) return *rc;
  namespace pr = dsim::predictor;
  return process.Run(
      [&] {
        const dsim::dds::StopSignals signals;
        pr::Trace trace;
        if (!trace_file.empty()) {
          trace = pr::LoadTraceCsv(trace_file);
          if (rate > 0) trace = pr::Decimate(trace, rate);
        } else {
          pr::SyntheticOptions o;
          o.name = synthetic;
          o.seed = seed;
          o.duration_s = duration;
          o.rate_hz = rate > 0 ? rate : 120;
          o.noise_m = noise;
          o.drum_height = drum_height;
          trace = pr::MakeSynthetic(o).trace;
        }
        if (!write_trace.empty()) {
          pr::SaveTraceCsv(trace, write_trace);
          spdlog::info("sensor_source: wrote {} samples to {}", trace.samples.size(), write_trace);
          return 0;
        }
        dsim::dds::Participant p(
            process.flags().domain, "sensor_source." + std::to_string(sensor_id),
            dsim::dds::ResolveQosFile(process.flags().qos), nullptr, process.flags().discovery());
        dsim::dds::Writer<dsim::SensorSample> writer = p.CreateWriter<dsim::SensorSamplePubSubType>(
            dsim::topics::kSensorSample, dsim::dds::qos::kSensorStream);
        if (wait_subscribers > 0) {
          const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(10);
          eprosima::fastdds::dds::PublicationMatchedStatus st;
          while (!dsim::dds::StopRequested() && std::chrono::steady_clock::now() < deadline) {
            writer.get()->get_publication_matched_status(st);
            if (st.current_count >= wait_subscribers) break;
            std::this_thread::sleep_for(std::chrono::milliseconds(20));
          }
          if (st.current_count < wait_subscribers) {
            throw dsim::dds::DdsError("no " + std::to_string(wait_subscribers) +
                                      " subscribers within 10 s");
          }
        }
        spdlog::info("sensor_source {}: {} samples ({:.1f} s at {:.1f} Hz) from {}", sensor_id,
                     trace.samples.size(), trace.duration(), trace.mean_rate(), trace.source);
        uint64_t sequence = 0;
        const double period = trace.mean_rate() > 0 ? 1.0 / trace.mean_rate() : 0.01;
        const int64_t start_ns = dsim::wire::RealtimeNowNs();
        const auto start = std::chrono::steady_clock::now();
        double offset = 0;  // seconds of trace time before this pass
        dsim::SensorSample m;
        m.sensor_id(sensor_id);
        do {
          const double t0 = trace.samples.front().t;
          for (const auto& s : trace.samples) {
            if (dsim::dds::StopRequested()) break;
            const double when = offset + (s.t - t0);
            std::this_thread::sleep_until(
                start + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                            std::chrono::duration<double>(when)));
            m.t_ns(stamp_at_send ? dsim::wire::RealtimeNowNs() : start_ns + dsim::wire::ToNs(when));
            m.sample_number(++sequence);
            m.position({s.position.x(), s.position.y(), s.position.z()});
            m.has_orientation(trace.has_orientation);
            m.orientation(
                {s.orientation.w(), s.orientation.x(), s.orientation.y(), s.orientation.z()});
            writer.Write(m);
          }
          offset += trace.duration() + period;
        } while (loop && !dsim::dds::StopRequested());
        spdlog::info("sensor_source {}: sent {} samples ({} written, {} failed writes)", sensor_id,
                     sequence, writer.counters()->samples(), writer.counters()->failed());
        return 0;
      },
      dsim::dds::UsageIf<pr::TraceError, std::invalid_argument>);
}
