// predictor_node --sensor-id S [--leads 0.0333,0.0667] [--model kalman|multiple_model|...]
//                [--noise FILE] [--domain N] [--qos FILE] [--stats FILE]
// Subscribes to SensorSample, predicts sensor S's pose each lead ahead of every sample and
// publishes PredictedPose (one instance per lead) and the predictor's PredictionEvents.
// Bad samples from the network are dropped, counted and logged once per kind.
#include <atomic>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <fstream>
#include <map>
#include <memory>
#include <thread>

#include <CLI/CLI.hpp>
#include <PredictedPosePubSubTypes.h>
#include <PredictionEventPubSubTypes.h>
#include <SensorSamplePubSubTypes.h>
#include <nlohmann/json.hpp>
#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

#include <fastdds/dds/subscriber/SampleInfo.hpp>

#include "common/json_util.h"
#include "predictor/dds/predictor_wire.h"
#include "predictor/noise_model.h"
#include "predictor/predictors.h"
#include "sim_node/dds/process_flags.h"

namespace {

std::atomic<bool> g_stop{false};
extern "C" void OnSignal(int) { g_stop = true; }

// The per-sample work, run in Fast DDS's receive thread as each sample arrives (no hand-off
// to another thread: the latency of a prediction is what matters here).
class Pipeline : public eprosima::fastdds::dds::DataReaderListener {
 public:
  // `bank`, if given, runs beside `predictor` on the same samples and raises the alarms (the
  // multiple-model detection of wrong predictions for a model that has none of its own).
  Pipeline(uint32_t sensor_id, std::vector<double> leads, dsim::predictor::SensorPredictor* predictor,
           dsim::predictor::SensorPredictor* bank = nullptr)
      : sensor_id_(sensor_id), leads_(std::move(leads)), predictor_(*predictor), bank_(bank) {
    // A lead of 0 asked for takes the lead-0 instance; the short-memory estimate is not sent.
    for (double l : leads_) now_lead_free_ = now_lead_free_ && std::lround(l * 1e6) != 0;
  }
  eprosima::fastdds::dds::DataWriter* pose_w = nullptr;
  eprosima::fastdds::dds::DataWriter* event_w = nullptr;
  std::map<std::string, int64_t> rejected;
  int64_t poses = 0, events = 0, samples = 0;

  void on_data_available(eprosima::fastdds::dds::DataReader* reader) override {
    namespace pr = dsim::predictor;
    dsim::SensorSample s;
    eprosima::fastdds::dds::SampleInfo info;
    while (reader->take_next_sample(&s, &info) == eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK) {
      if (!info.valid_data || s.sensor_id() != sensor_id_) continue;
      ++samples;
      const std::string why = dsim::dds::ValidateSensorSample(s);
      if (!why.empty()) {
        Reject(why);
        continue;
      }
      const Eigen::Vector3d pos(s.position()[0], s.position()[1], s.position()[2]);
      const Eigen::Quaterniond q(s.orientation()[0], s.orientation()[1], s.orientation()[2], s.orientation()[3]);
      alarms_.clear();
      const pr::InputStats before = predictor_.stats();
      if (bank_) {
        std::vector<pr::Alarm> own;  // the model's own (restarts) are not published when a bank alarms
        if (!predictor_.Add(dsim::dds::FromNs(s.t_ns()), pos, s.has_orientation() ? &q : nullptr, &own)) {
          Reject(predictor_.stats().non_increasing > before.non_increasing ? "time not after the previous sample" : "non-finite");
          continue;
        }
        bank_->Add(dsim::dds::FromNs(s.t_ns()), pos, nullptr, &alarms_);
      } else if (!predictor_.Add(dsim::dds::FromNs(s.t_ns()), pos, s.has_orientation() ? &q : nullptr, &alarms_)) {
        Reject(predictor_.stats().non_increasing > before.non_increasing ? "time not after the previous sample" : "non-finite");
        continue;
      }
      // The poses first: an alarm is about them, and a consumer needs them soonest.
      if (predictor_.ready()) {
        for (double lead : leads_) {
          const pr::Prediction pred = predictor_.Predict(lead);
          const Eigen::Quaterniond qp = predictor_.PredictOrientation(lead);
          dsim::PredictedPose out = dsim::dds::ToPredictedPose(sensor_id_, lead, s.t_ns(), s.sample_number(), pred,
                                                               predictor_.has_orientation() ? &qp : nullptr);
          pose_w->write(&out);
          ++poses;
        }
      }
      // The bank's short-memory estimate of the sensor now (lead 0): where a prediction's
      // consumer checks, just before acting on it, that the sensor can still get there.
      const pr::SensorPredictor& source = bank_ ? *bank_ : predictor_;
      const pr::ShortMemoryFit* now = source.short_memory();
      if (now && now->ready() && now_lead_free_) {
        pr::Prediction p;
        p.position = now->position();
        p.velocity = now->velocity();
        p.model = pr::kCodeBankShortMemory;
        dsim::PredictedPose out = dsim::dds::ToPredictedPose(sensor_id_, 0.0, s.t_ns(), s.sample_number(), p, nullptr);
        pose_w->write(&out);
        ++poses;
      }
      for (const pr::Alarm& a : alarms_) {
        dsim::PredictionEvent e = dsim::dds::ToPredictionEvent(sensor_id_, ++event_id_, a);
        event_w->write(&e);
        ++events;
      }
    }
  }

 private:
  void Reject(const std::string& why) {
    if (rejected[why]++ == 0) spdlog::warn("predictor_node {}: dropped a sample: {} (counted from now on)", sensor_id_, why);
  }

  uint32_t sensor_id_;
  std::vector<double> leads_;
  dsim::predictor::SensorPredictor& predictor_;
  dsim::predictor::SensorPredictor* bank_;
  std::vector<dsim::predictor::Alarm> alarms_;
  uint64_t event_id_ = 0;
  bool now_lead_free_ = true;
};

}  // namespace

int main(int argc, char** argv) {
  spdlog::set_default_logger(spdlog::stderr_color_mt("predictor_node"));
  CLI::App app{"predictor_node: Kalman-filtered poses of a tracked sensor, predicted a lead time ahead"};
  uint32_t sensor_id = 0;
  std::vector<double> leads = {1.0 / 30, 1.0 / 15};
  std::string model_name = "multiple_model", noise_file, stats_file;
  double max_gap = 0.25;
  app.add_option("--sensor-id", sensor_id, "the sensor to predict")->required();
  app.add_option("--leads", leads, "lead times (s), comma-separated")->delimiter(',')->check(CLI::Range(0.0, 2.0));
  app.add_option("--model", model_name, "kalman, multiple_model, constant_velocity, smooth_velocity, desp, hold");
  app.add_option("--noise", noise_file, "noise model (YAML from dsim calibrate); default: the shipped one")->check(CLI::ExistingFile);
  app.add_option("--max-gap", max_gap, "a longer drop-out restarts the filters (s)")->check(CLI::PositiveNumber);
  std::string alarms = "bank";
  app.add_option("--alarms", alarms,
                 "PredictionEvents from a multiple-model bank run beside the model (bank, default) or from the model itself")
      ->check(CLI::IsMember({"bank", "model"}));
  dsim::dds::ProcessFlags dds_flags;
  dsim::dds::AddProcessFlags(app, dds_flags);
  app.add_option("--stats", stats_file, "write the input and output counts (JSON) here at exit");
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::fprintf(stderr, "predictor_node: %s (see --help)\n", e.what());
    return 2;
  }
  if (const std::string refusal = dsim::dds::UseSecurity(dds_flags, "predictor_node", "predictor_node"); !refusal.empty()) {
    std::fprintf(stderr, "%s\n", refusal.c_str());
    return 2;
  }
  if (leads.empty()) {
    std::fprintf(stderr, "predictor_node: --leads needs at least one lead\n");
    return 2;
  }
  std::signal(SIGINT, OnSignal);
  std::signal(SIGTERM, OnSignal);
  namespace pr = dsim::predictor;
  try {
    pr::PredictorConfig config;
    config.noise = noise_file.empty() ? pr::DefaultNoiseModel() : pr::LoadNoiseModel(noise_file);
    const pr::Model model = pr::ParseModel(model_name);
    pr::SensorPredictor predictor(model, config);
    predictor.max_gap_s = max_gap;

    std::unique_ptr<pr::SensorPredictor> bank;
    if (alarms == "bank" && model != pr::Model::kMultipleModel) {
      bank = std::make_unique<pr::SensorPredictor>(pr::Model::kMultipleModel, config);
      bank->max_gap_s = max_gap;
    }
    Pipeline pipeline(sensor_id, leads, &predictor, bank.get());  // outlives the participant whose reader calls it
    {
      dsim::dds::Participant p(dds_flags.domain, "predictor_node." + std::to_string(sensor_id),
                               dsim::dds::ResolveQosFile(dds_flags.qos), nullptr, dds_flags.discovery());
      pipeline.pose_w = p.CreateWriter(p.GetTopic<dsim::PredictedPosePubSubType>("PredictedPose"), dsim::dds::qos::kSensorStream);
      pipeline.event_w = p.CreateWriter(p.GetTopic<dsim::PredictionEventPubSubType>("PredictionEvent"), dsim::dds::qos::kEventLog);
      p.CreateReader(p.GetTopic<dsim::SensorSamplePubSubType>("SensorSample"), dsim::dds::qos::kSensorStream, &pipeline);
      spdlog::info("predictor_node {}: model {}, noise from {}, {} leads, domain {}", sensor_id, pr::ModelName(model),
                   config.noise.source, leads.size(), dds_flags.domain);
      while (!g_stop) std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }  // the participant, and with it the receive thread, is gone before the counts are read
    const pr::InputStats& st = predictor.stats();
    nlohmann::json j = {{"sensor_id", sensor_id}, {"model", pr::ModelName(model)}, {"samples", pipeline.samples},
                        {"accepted", st.accepted}, {"gaps", st.gaps}, {"jumps", st.jumps},
                        {"bad_quaternion", st.bad_quaternion}, {"rejected", pipeline.rejected},
                        {"poses_published", pipeline.poses}, {"events_published", pipeline.events}};
    spdlog::info("predictor_node {}: stopped: {}", sensor_id, dsim::DumpJsonLine(j));
    if (!stats_file.empty()) {
      std::ofstream out(stats_file);
      out << dsim::DumpJsonLine(j) << "\n";
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "predictor_node: %s\n", e.what());
    return dynamic_cast<const dsim::dds::DdsError*>(&e) ? 1 : 2;
  }
  return 0;
}
