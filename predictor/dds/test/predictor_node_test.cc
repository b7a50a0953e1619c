// An in-process PredictorNode fed SensorSamples by a writer of the test, its PredictedPoses
// taken by a reader of the test.
#include "predictor/dds/predictor_node.h"

#include <PredictedPosePubSubTypes.h>
#include <SensorSamplePubSubTypes.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <Eigen/Dense>
#include <chrono>
#include <cmath>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <filesystem>
#include <fstream>
#include <limits>
#include <mutex>
#include <thread>
#include <vector>

#include "dds/participant.h"
#include "idl/topics.h"

namespace dsim {
namespace {

int Domain() { return 10 + static_cast<int>(::getpid() % 211); }

// Every PredictedPose, taken as it arrives.
class Poses : public eprosima::fastdds::dds::DataReaderListener {
 public:
  void on_data_available(eprosima::fastdds::dds::DataReader* reader) override {
    PredictedPose p;
    eprosima::fastdds::dds::SampleInfo info;
    while (reader->take_next_sample(&p, &info) ==
           eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK) {
      if (!info.valid_data) continue;
      std::lock_guard<std::mutex> l(m_);
      poses_.push_back(p);
    }
  }
  std::vector<PredictedPose> Get() {
    std::lock_guard<std::mutex> l(m_);
    return poses_;
  }
  // Whether the pose of `sample_number` at `lead_us` has come.
  bool Has(uint64_t sample_number, uint32_t lead_us) {
    std::lock_guard<std::mutex> l(m_);
    for (const auto& p : poses_) {
      if (p.sample_number() == sample_number && p.lead_us() == lead_us) return true;
    }
    return false;
  }

 private:
  std::mutex m_;
  std::vector<PredictedPose> poses_;
};

template <class Condition>
bool WaitFor(Condition done, double timeout_s) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
  while (!done()) {
    if (std::chrono::steady_clock::now() > deadline) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  return true;
}

// A straight line at constant velocity, the motion the constant-velocity model assumes: its
// predictions are exact but for rounding (positions of ~1 m, times of ~1 s: 1e-9 m is a
// million times the double precision's error and far below any modelling error).
TEST(PredictorNode, PublishesExactPredictionsOfALineAndRejectsBadSamples) {
  const std::string dir =
      std::string(DSIM_BINARY_DIR) + "/test_tmp/predictor_node_" + std::to_string(::getpid());
  std::filesystem::create_directories(dir);
  PredictorNodeOptions o;
  o.sensor_id = 5;
  o.leads_s = {0.05};
  o.model = "constant_velocity";
  o.domain = Domain();
  o.stats_path = dir + "/stats.json";
  PredictorNode node(o);
  std::thread run([&] { EXPECT_EQ(node.Run(), 0); });
  struct Join {
    PredictorNode& node;
    std::thread& t;
    ~Join() {
      node.Stop();
      if (t.joinable()) t.join();
    }
  } join{node, run};

  Poses poses;  // outlives the participant whose reader calls it
  dds::Participant p(Domain(), "predictor_node_test", dds::ResolveQosFile(""));
  auto w = p.CreateWriter<SensorSamplePubSubType>(topics::kSensorSample, dds::qos::kSensorStream);
  auto* r = p.CreateReader(p.GetTopic<PredictedPosePubSubType>(topics::kPredictedPose),
                           dds::qos::kSensorStream, &poses);
  ASSERT_TRUE(WaitFor(
      [&] {
        eprosima::fastdds::dds::PublicationMatchedStatus pub;
        eprosima::fastdds::dds::SubscriptionMatchedStatus sub;
        w.get()->get_publication_matched_status(pub);
        r->get_subscription_matched_status(sub);
        return pub.current_count >= 1 && sub.current_count >= 1 &&
               node.sensor_writers_matched() >= 1 && node.pose_readers_matched() >= 1;
      },
      10));

  const Eigen::Vector3d p0(0.2, 0.1, 1.0), v(1.0, -2.0, 0.5);  // m, m/s
  constexpr int64_t kT0Ns = 1000000000, kPeriodNs = 10000000;  // from t = 1 s at 100 Hz
  auto sample = [&](uint32_t sensor, uint64_t k, int64_t t_ns) {
    SensorSample s;
    s.sensor_id(sensor);
    s.sample_number(k);
    s.t_ns(t_ns);
    const Eigen::Vector3d x = p0 + v * (t_ns * 1e-9);
    s.position({x.x(), x.y(), x.z()});
    return s;
  };
  constexpr uint64_t kSamples = 100;
  for (uint64_t k = 1; k <= kSamples; ++k) {
    const int64_t t_ns = kT0Ns + static_cast<int64_t>(k) * kPeriodNs;
    SensorSample s = sample(5, k, t_ns);
    ASSERT_TRUE(w.Write(s));
    if (k % 10 == 0) {  // another sensor on the topic, and two bad samples of this one
      SensorSample other = sample(6, k, t_ns);
      w.Write(other);
      SensorSample again = sample(5, k, t_ns);  // the same time again
      if (k == 50) w.Write(again);
      SensorSample nan = sample(5, k, t_ns + kPeriodNs / 2);
      nan.position()[1] = std::numeric_limits<double>::quiet_NaN();
      if (k == 70) w.Write(nan);
    }
    // Paced by the node: the next sample goes once this one's pose is out (the readers keep
    // the last 16 samples of an instance unread at most).
    if (k >= 10) {
      ASSERT_TRUE(WaitFor([&] { return poses.Has(k, 50000); }, 10)) << "no pose of sample " << k;
    }
  }
  node.Stop();
  run.join();

  int predictions = 0, now_estimates = 0;
  for (const PredictedPose& pose : poses.Get()) {
    EXPECT_EQ(pose.sensor_id(), 5u);
    if (pose.lead_us() == 0) {  // the bank's short-memory estimate of the sensor now
      EXPECT_EQ(pose.model(), PREDICTOR_MM_SHORT_MEMORY);
      ++now_estimates;
      continue;
    }
    ASSERT_EQ(pose.lead_us(), 50000u);
    EXPECT_EQ(pose.target_t_ns() - pose.sample_t_ns(), 50000000);
    EXPECT_EQ(pose.sample_t_ns(), kT0Ns + static_cast<int64_t>(pose.sample_number()) * kPeriodNs);
    EXPECT_EQ(pose.model(), PREDICTOR_CONSTANT_VELOCITY);
    const Eigen::Vector3d at(pose.position()[0], pose.position()[1], pose.position()[2]);
    const Eigen::Vector3d vel(pose.velocity()[0], pose.velocity()[1], pose.velocity()[2]);
    if (pose.sample_number() == 1) {  // one sample gives no velocity yet: the model holds it
      EXPECT_LT((at - (p0 + v * (pose.sample_t_ns() * 1e-9))).norm(), 1e-9);
      EXPECT_EQ(vel.norm(), 0.0);
    } else {  // two or more samples of the line: on it, lead ahead
      EXPECT_LT((at - (p0 + v * (pose.target_t_ns() * 1e-9))).norm(), 1e-9)
          << "sample " << pose.sample_number();
      EXPECT_LT((vel - v).norm(), 1e-7) << "sample " << pose.sample_number();
    }
    ++predictions;
  }
  EXPECT_GE(predictions, static_cast<int>(kSamples) - 9);
  EXPECT_GT(now_estimates, 0);

  const nlohmann::json stats = node.stats();
  EXPECT_EQ(stats["samples"], kSamples + 2);  // this sensor's, the two bad ones included
  EXPECT_EQ(stats["accepted"], kSamples);
  EXPECT_EQ(stats["rejected"], (nlohmann::json{{"non-finite position", 1},
                                               {"time not after the previous sample", 1}}));
  EXPECT_EQ(stats["model"], "constant_velocity");
  EXPECT_GE(stats["poses_published"].get<int>(),
            predictions + now_estimates);  // all it sent, some maybe not yet taken
  std::ifstream file(o.stats_path);
  std::string line;
  ASSERT_TRUE(std::getline(file, line));
  EXPECT_EQ(nlohmann::json::parse(line), stats);
}

TEST(PredictorNode, RefusesOptionsItCannotRunWith) {
  PredictorNodeOptions o;
  o.leads_s = {};
  try {
    PredictorNode node(o);
    FAIL();
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "--leads needs at least one lead");
  }
  o.leads_s = {0.05};
  o.model = "crystal_ball";
  EXPECT_THROW(PredictorNode{o}, std::invalid_argument);
}

}  // namespace
}  // namespace dsim
