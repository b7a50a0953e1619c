#include "predictor/dds/predictor_node.h"

#include <PredictedPosePubSubTypes.h>
#include <PredictionEventPubSubTypes.h>
#include <SensorSamplePubSubTypes.h>
#include <spdlog/spdlog.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <fastdds/dds/publisher/DataWriterListener.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fstream>
#include <stdexcept>
#include <thread>

#include "common/json_util.h"
#include "dds/participant.h"
#include "dds/reject_counter.h"
#include "dds/writer.h"
#include "idl/topics.h"
#include "predictor/dds/prediction_wire.h"
#include "predictor/noise_model.h"
#include "predictor/predictors.h"
#include "wire/predictor_wire.h"

namespace dsim {
namespace {

namespace pr = predictor;

// The per-sample work, run in Fast DDS's receive thread as each sample arrives (no hand-off
// to another thread: the latency of a prediction is what matters here).
class Pipeline : public eprosima::fastdds::dds::DataReaderListener {
 public:
  // `bank`, if given, runs beside `predictor` on the same samples and raises the alarms (the
  // multiple-model detection of wrong predictions for a model that has none of its own).
  Pipeline(uint32_t sensor_id, std::vector<double> leads, pr::SensorPredictor* predictor,
           pr::SensorPredictor* bank)
      : sensor_id_(sensor_id),
        leads_(std::move(leads)),
        predictor_(*predictor),
        bank_(bank),
        rejected_("predictor_node " + std::to_string(sensor_id)) {
    // A lead of 0 asked for takes the lead-0 instance; the short-memory estimate is not sent.
    for (double l : leads_) now_lead_free_ = now_lead_free_ && std::lround(l * 1e6) != 0;
  }
  dds::Writer<PredictedPose> pose_w;
  dds::Writer<PredictionEvent> event_w;
  int64_t poses = 0, events = 0, samples = 0;
  std::atomic<int> writers_matched{0};  // SensorSample writers this reader has matched
  const dds::RejectCounter& rejected() const { return rejected_; }

  void on_subscription_matched(
      eprosima::fastdds::dds::DataReader*,
      const eprosima::fastdds::dds::SubscriptionMatchedStatus& s) override {
    writers_matched = s.current_count;
  }

  void on_data_available(eprosima::fastdds::dds::DataReader* reader) override {
    SensorSample s;
    eprosima::fastdds::dds::SampleInfo info;
    while (reader->take_next_sample(&s, &info) ==
           eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK) {
      if (!info.valid_data || s.sensor_id() != sensor_id_) continue;
      ++samples;
      const std::string why = wire::ValidateSensorSample(s);
      if (!why.empty()) {
        rejected_.Reject(why);
        continue;
      }
      if (Add(s)) Publish(s);
    }
  }

 private:
  // Feeds the sample to the predictor (and the bank); false if the predictor refused it.
  bool Add(const SensorSample& s) {
    const Eigen::Vector3d pos(s.position()[0], s.position()[1], s.position()[2]);
    const Eigen::Quaterniond q(s.orientation()[0], s.orientation()[1], s.orientation()[2],
                               s.orientation()[3]);
    alarms_.clear();
    const pr::InputStats before = predictor_.stats();
    std::vector<pr::Alarm> own;  // with a bank, the model's own (restarts) are not published
    if (!predictor_.Add(wire::FromNs(s.t_ns()), pos, s.has_orientation() ? &q : nullptr,
                        bank_ ? &own : &alarms_)) {
      rejected_.Reject(predictor_.stats().non_increasing > before.non_increasing
                           ? "time not after the previous sample"
                           : "non-finite");
      return false;
    }
    if (bank_) bank_->Add(wire::FromNs(s.t_ns()), pos, nullptr, &alarms_);
    return true;
  }

  void Publish(const SensorSample& s) {
    // The poses first: an alarm is about them, and a consumer needs them soonest.
    if (predictor_.ready()) {
      for (double lead : leads_) {
        const pr::Prediction pred = predictor_.Predict(lead);
        const Eigen::Quaterniond qp = predictor_.PredictOrientation(lead);
        PredictedPose out = pr::ToPredictedPose(sensor_id_, lead, s.t_ns(), s.sample_number(), pred,
                                                predictor_.has_orientation() ? &qp : nullptr);
        pose_w.Write(out);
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
      PredictedPose out =
          pr::ToPredictedPose(sensor_id_, 0.0, s.t_ns(), s.sample_number(), p, nullptr);
      pose_w.Write(out);
      ++poses;
    }
    for (const pr::Alarm& a : alarms_) {
      PredictionEvent e = pr::ToPredictionEvent(sensor_id_, ++event_id_, a);
      event_w.Write(e);
      ++events;
    }
  }

  uint32_t sensor_id_;
  std::vector<double> leads_;
  pr::SensorPredictor& predictor_;
  pr::SensorPredictor* bank_;
  dds::RejectCounter rejected_;
  std::vector<pr::Alarm> alarms_;
  uint64_t event_id_ = 0;
  bool now_lead_free_ = true;
};

const PredictorNodeOptions& Validated(const PredictorNodeOptions& o) {
  if (o.leads_s.empty()) throw std::invalid_argument("--leads needs at least one lead");
  for (double l : o.leads_s) {
    if (!(l >= 0 && l <= 2))
      throw std::invalid_argument("--leads: " + std::to_string(l) + " is not in [0, 2] s");
  }
  if (!(o.max_gap_s > 0)) throw std::invalid_argument("--max-gap must be positive");
  return o;
}

pr::PredictorConfig Config(const PredictorNodeOptions& o) {
  pr::PredictorConfig config;
  config.noise = o.noise_file.empty() ? pr::DefaultNoiseModel() : pr::LoadNoiseModel(o.noise_file);
  return config;
}

}  // namespace

// Counts the PredictedPose readers the pose writer has matched (a best-effort writer sends
// nothing to a reader it has not matched yet).
struct PoseMatches : public eprosima::fastdds::dds::DataWriterListener {
  std::atomic<int> readers{0};
  void on_publication_matched(eprosima::fastdds::dds::DataWriter*,
                              const eprosima::fastdds::dds::PublicationMatchedStatus& s) override {
    readers = s.current_count;
  }
};

struct PredictorNode::Impl {
  PoseMatches pose_matches;  // before the participant: its writer calls it
  explicit Impl(const PredictorNodeOptions& o)
      : opt(Validated(o)),
        model(pr::ParseModel(o.model)),
        config(Config(o)),
        predictor(model, config),
        bank(o.bank_alarms && model != pr::Model::kMultipleModel
                 ? std::make_unique<pr::SensorPredictor>(pr::Model::kMultipleModel, config)
                 : nullptr),
        pipeline(o.sensor_id, o.leads_s, &predictor, bank.get()) {
    predictor.max_gap_s = o.max_gap_s;
    if (bank) bank->max_gap_s = o.max_gap_s;
  }

  PredictorNodeOptions opt;
  pr::Model model;
  pr::PredictorConfig config;
  pr::SensorPredictor predictor;
  std::unique_ptr<pr::SensorPredictor> bank;
  Pipeline pipeline;  // outlives the participant whose reader calls it
  // What the writers wrote and failed to write (outlives the participant, for stats()).
  std::shared_ptr<dds::WriteCounters> written;
  std::unique_ptr<dds::Participant> participant;
  std::atomic<bool> stop{false};
};

PredictorNode::PredictorNode(const PredictorNodeOptions& options)
    : impl_(std::make_unique<Impl>(options)) {
  Impl& g = *impl_;
  g.participant = std::make_unique<dds::Participant>(
      g.opt.domain, "predictor_node." + std::to_string(g.opt.sensor_id),
      dds::ResolveQosFile(g.opt.qos_file), nullptr, g.opt.discovery);
  dds::Participant& p = *g.participant;
  g.written =
      std::make_shared<dds::WriteCounters>("predictor_node " + std::to_string(g.opt.sensor_id));
  g.pipeline.pose_w = p.CreateWriter<PredictedPosePubSubType>(
      topics::kPredictedPose, dds::qos::kSensorStream, g.written, &g.pose_matches);
  g.pipeline.event_w = p.CreateWriter<PredictionEventPubSubType>(topics::kPredictionEvent,
                                                                 dds::qos::kEventLog, g.written);
  p.CreateReader(p.GetTopic<SensorSamplePubSubType>(topics::kSensorSample), dds::qos::kSensorStream,
                 &g.pipeline);
  spdlog::info("predictor_node {}: model {}, noise from {}, {} leads, domain {}", g.opt.sensor_id,
               pr::ModelName(g.model), g.config.noise.source, g.opt.leads_s.size(), g.opt.domain);
}

PredictorNode::~PredictorNode() = default;

void PredictorNode::Stop() { impl_->stop = true; }

int PredictorNode::Run() {
  Impl& g = *impl_;
  while (!g.stop) std::this_thread::sleep_for(std::chrono::milliseconds(20));
  g.participant.reset();  // and with it the receive thread: the counts are final from here
  const std::string line = DumpJsonLine(stats());
  spdlog::info("predictor_node {}: stopped: {}", g.opt.sensor_id, line);
  if (!g.opt.stats_path.empty()) {
    std::ofstream out(g.opt.stats_path);
    out << line << "\n";
  }
  return 0;
}

int PredictorNode::sensor_writers_matched() const { return impl_->pipeline.writers_matched.load(); }

int PredictorNode::pose_readers_matched() const { return impl_->pose_matches.readers.load(); }

nlohmann::json PredictorNode::stats() const {
  const Impl& g = *impl_;
  const pr::InputStats& st = g.predictor.stats();
  return {
      {"sensor_id", g.opt.sensor_id},
      {"model", pr::ModelName(g.model)},
      {"samples", g.pipeline.samples},
      {"accepted", st.accepted},
      {"gaps", st.gaps},
      {"jumps", st.jumps},
      {"bad_quaternion", st.bad_quaternion},
      {"rejected", g.pipeline.rejected().counts()},
      {"poses_published", g.pipeline.poses},
      {"events_published", g.pipeline.events},
      {"samples_written", g.written->samples_by_topic()},  // by topic, the writes that succeeded
      {"write_failures", g.written->failures()}};          // by operation and topic
}

}  // namespace dsim
