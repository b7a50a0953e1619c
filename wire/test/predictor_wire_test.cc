// The wire forms of the MusicWorld events: a SoundEvent's cancellation evidence and a
// PredictionEvent's alarm survive CDR and reach the JSON of `dsim echo`; alarms that no
// consumer can use are refused with the reason.
#include "wire/predictor_wire.h"

#include <PredictionEventPubSubTypes.h>
#include <SoundEventPubSubTypes.h>
#include <fastdds/rtps/common/SerializedPayload.h>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "wire/wire_json.h"

namespace dsim::wire {
namespace {

// Serialized by the generated type support and read back, as a DataWriter and DataReader do.
template <class PubSub>
typename PubSub::type RoundTrip(typename PubSub::type& sample) {
  PubSub type;
  eprosima::fastrtps::rtps::SerializedPayload_t payload(type.getSerializedSizeProvider(&sample)());
  EXPECT_TRUE(type.serialize(&sample, &payload));
  typename PubSub::type out;
  EXPECT_TRUE(type.deserialize(&payload, &out));
  return out;
}

TEST(SoundEventWire, ACancellationCarriesItsEvidenceThroughCdrToJson) {
  SoundEvent e;
  e.event_id((uint64_t{2} << 40) | 17);
  e.kind(SOUND_CANCELLED);
  e.node_id(2);
  e.sensor_id(1);
  e.object_id(31);
  e.instrument(INSTRUMENT_SNARE);
  e.scheduled_t_ns(1'766'000'000'123'456'789);
  e.strike_velocity(2.5);
  e.cancel_reason(CANCEL_BRAKING);
  e.evidence_model(PREDICTOR_MM_SHORT_MEMORY);
  e.evidence_alarm(PREDICTION_BRAKING);
  e.evidence_sigma(4.75);
  const SoundEvent back = RoundTrip<SoundEventPubSubType>(e);
  EXPECT_EQ(back, e);
  const nlohmann::json j = ToJson(back);
  EXPECT_EQ(j["kind"], "cancelled");
  EXPECT_EQ(j["cancel_reason"], "braking");
  EXPECT_EQ(j["evidence_model"], PREDICTOR_MM_SHORT_MEMORY);
  EXPECT_EQ(j["evidence_alarm"], PREDICTION_BRAKING);
  EXPECT_EQ(j["evidence_sigma"], 4.75);
  EXPECT_EQ(j["scheduled_t_ns"], 1'766'000'000'123'456'789);
  e.cancel_reason(CANCEL_LATE_ARRIVAL);
  e.evidence_alarm(0);
  EXPECT_EQ(ToJson(e)["cancel_reason"], "late_arrival");
  e.cancel_reason(CANCEL_NOT_REACHING);
  EXPECT_EQ(ToJson(e)["cancel_reason"], "not_reaching");
  e.cancel_reason(9);
  EXPECT_EQ(ToJson(e)["cancel_reason"], "unknown 9");
}

TEST(SoundEventWire, AScheduledSoundHasNoEvidence) {
  SoundEvent e;  // the evidence fields start at 0, as sim_node publishes a scheduled sound
  e.kind(SOUND_SCHEDULED);
  const nlohmann::json j = ToJson(RoundTrip<SoundEventPubSubType>(e));
  EXPECT_EQ(j["kind"], "scheduled");
  EXPECT_EQ(j["cancel_reason"], "none");
  EXPECT_EQ(j["evidence_model"], 0);
  EXPECT_EQ(j["evidence_alarm"], 0);
  EXPECT_EQ(j["evidence_sigma"], 0.0);
}

TEST(SoundEventWire, AnEventOfNoKindOrACancellationWithoutUsableEvidenceIsRefused) {
  SoundEvent e;
  e.kind(SOUND_SCHEDULED);
  EXPECT_EQ(ValidateSoundEvent(e), "");
  e.kind(7);
  EXPECT_EQ(ValidateSoundEvent(e), "unknown kind 7");
  e.kind(SOUND_CANCELLED);
  EXPECT_EQ(ValidateSoundEvent(e), "cancellation with unknown reason 0");
  e.cancel_reason(CANCEL_LATE_ARRIVAL);
  e.evidence_sigma(10.0);
  EXPECT_EQ(ValidateSoundEvent(e), "");
  for (double bad : {-0.5, std::nan(""), std::numeric_limits<double>::infinity()}) {
    e.evidence_sigma(bad);
    EXPECT_EQ(ValidateSoundEvent(e), "cancellation with evidence_sigma not finite and >= 0");
  }
  e.evidence_sigma(0.0);  // a reset's alarm has no statistic
  e.cancel_reason(CANCEL_NOT_REACHING + 7);
  EXPECT_EQ(ValidateSoundEvent(e), "cancellation with unknown reason 9");
}

TEST(PredictionEventWire, AnAlarmNoConsumerCanWeighIsRefusedWithTheReason) {
  PredictionEvent e;
  e.kind(PREDICTION_INNOVATION_OUTLIER);
  e.nis(20.0);
  e.lead_s(1.0 / 15);
  EXPECT_EQ(ValidatePredictionEvent(e), "");
  PredictionEvent bad = e;
  bad.nis(std::numeric_limits<double>::quiet_NaN());
  EXPECT_NE(ValidatePredictionEvent(bad).find("is not a finite value >= 0"), std::string::npos);
  EXPECT_EQ(ValidatePredictionEvent(bad).rfind("nis ", 0), 0u) << ValidatePredictionEvent(bad);
  bad.nis(-1.0);
  EXPECT_EQ(ValidatePredictionEvent(bad), "nis -1.000000 is not a finite value >= 0");
  bad = e;
  bad.lead_s(std::numeric_limits<double>::infinity());
  EXPECT_EQ(ValidatePredictionEvent(bad), "lead_s inf is not a finite value >= 0");
  bad = e;
  bad.kind(0);
  EXPECT_EQ(ValidatePredictionEvent(bad), "unknown kind 0 (PREDICTION_* are 1..4)");
  bad.kind(5);
  EXPECT_EQ(ValidatePredictionEvent(bad), "unknown kind 5 (PREDICTION_* are 1..4)");
}

}  // namespace
}  // namespace dsim::wire
