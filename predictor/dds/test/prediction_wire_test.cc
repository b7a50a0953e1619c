// The predictor's outputs as samples: an alarm survives CDR as a PredictionEvent that the
// wire accepts and shows in JSON.
#include "predictor/dds/prediction_wire.h"

#include <PredictionEventPubSubTypes.h>
#include <fastdds/rtps/common/SerializedPayload.h>
#include <gtest/gtest.h>

#include "wire/predictor_wire.h"

namespace dsim::predictor {
namespace {

// Serialized by the generated type support and read back, as a DataWriter and DataReader do.
PredictionEvent RoundTrip(PredictionEvent& sample) {
  PredictionEventPubSubType type;
  eprosima::fastrtps::rtps::SerializedPayload_t payload(type.getSerializedSizeProvider(&sample)());
  EXPECT_TRUE(type.serialize(&sample, &payload));
  PredictionEvent out;
  EXPECT_TRUE(type.deserialize(&payload, &out));
  return out;
}

TEST(PredictionEventWire, ABrakingAlarmCarriesTheShortMemoryModelAndItsSquaredSigma) {
  Alarm a;
  a.kind = Alarm::kBraking;
  a.t = 12.5;
  a.from_model = a.to_model = kCodeBankShortMemory;
  a.nis = 5.0 * 5.0;
  PredictionEvent e = ToPredictionEvent(3, 42, a);
  const PredictionEvent back = RoundTrip(e);
  EXPECT_EQ(back.kind(), PREDICTION_BRAKING);
  EXPECT_EQ(back.from_model(), PREDICTOR_MM_SHORT_MEMORY);
  EXPECT_EQ(back.to_model(), PREDICTOR_MM_SHORT_MEMORY);
  EXPECT_EQ(back.nis(), 25.0);
  EXPECT_EQ(back.t_ns(), 12'500'000'000);
  EXPECT_EQ(wire::ValidatePredictionEvent(back), "");
  const nlohmann::json j = wire::ToJson(back);
  EXPECT_EQ(j["kind"], PREDICTION_BRAKING);
  EXPECT_EQ(j["nis"], 25.0);
  EXPECT_EQ(j["from_model"], PREDICTOR_MM_SHORT_MEMORY);
}

}  // namespace
}  // namespace dsim::predictor
