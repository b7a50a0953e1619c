// The topic table against the generated type support: every type has its topic, its name is the
// type support's name, and its schema is one self-contained IDL text.
#include "idl/topics.h"

#include <CommandPubSubTypes.h>
#include <ModalStateBatchPubSubTypes.h>
#include <ModalStatePubSubTypes.h>
#include <NodeTimingPubSubTypes.h>
#include <ObjectSpecPubSubTypes.h>
#include <OwnershipPubSubTypes.h>
#include <PredictedPosePubSubTypes.h>
#include <PredictionEventPubSubTypes.h>
#include <SensorSamplePubSubTypes.h>
#include <SoundEventPubSubTypes.h>
#include <gtest/gtest.h>

#include <set>
#include <stdexcept>
#include <string>

namespace {

using dsim::topics::All;
using dsim::topics::Find;
using dsim::topics::Get;

size_t Count(const std::string& text, const std::string& what) {
  size_t n = 0;
  for (size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

template <typename PubSub>
void ExpectTypeName(const char* topic) {
  PubSub type;
  const dsim::topics::TopicInfo& t = Get(topic);
  EXPECT_EQ(std::string("dsim::") + t.type, type.getName()) << topic;
}

TEST(Topics, OneEntryPerTypeNamedAsTheTypeSupport) {
  EXPECT_EQ(All().size(), 10u);
  std::set<std::string> names;
  for (const auto& t : All()) {
    EXPECT_EQ(std::string(t.name), std::string(t.type));
    EXPECT_TRUE(names.insert(t.name).second) << t.name;
  }
  ExpectTypeName<dsim::ObjectSpecPubSubType>("ObjectSpec");
  ExpectTypeName<dsim::ModalStatePubSubType>("ModalState");
  ExpectTypeName<dsim::ModalStateBatchPubSubType>("ModalStateBatch");
  ExpectTypeName<dsim::NodeTimingPubSubType>("NodeTiming");
  ExpectTypeName<dsim::OwnershipPubSubType>("Ownership");
  ExpectTypeName<dsim::CommandPubSubType>("Command");
  ExpectTypeName<dsim::SensorSamplePubSubType>("SensorSample");
  ExpectTypeName<dsim::PredictedPosePubSubType>("PredictedPose");
  ExpectTypeName<dsim::PredictionEventPubSubType>("PredictionEvent");
  ExpectTypeName<dsim::SoundEventPubSubType>("SoundEvent");
}

TEST(Topics, QosProfilesByIntent) {
  EXPECT_STREQ(Get("ModalState").qos_profile, "dsim.state_stream");
  EXPECT_STREQ(Get("ObjectSpec").qos_profile, "dsim.state_stream");
  EXPECT_STREQ(Get("ModalStateBatch").qos_profile, "dsim.state_batch");
  EXPECT_STREQ(Get("NodeTiming").qos_profile, "dsim.node_timing");
  EXPECT_STREQ(Get("Ownership").qos_profile, "dsim.event_log");
  EXPECT_STREQ(Get("Command").qos_profile, "dsim.command");
  EXPECT_STREQ(Get("SensorSample").qos_profile, "dsim.sensor_stream");
  EXPECT_STREQ(Get("PredictedPose").qos_profile, "dsim.sensor_stream");
}

TEST(Topics, SchemasAreSelfContained) {
  for (const auto& t : All()) {
    const std::string schema = t.schema_idl;
    EXPECT_EQ(schema.find("#include"), std::string::npos) << t.name;
    EXPECT_EQ(Count(schema, std::string("struct ") + t.type + " {"), 1u) << t.name;
    EXPECT_GE(Count(schema, "@final"), 1u) << t.name;
    EXPECT_NE(schema.find("module dsim {"), std::string::npos) << t.name;
  }
  // Command embeds an ObjectSpec: its schema carries that struct once, before Command.
  const std::string command = Get("Command").schema_idl;
  EXPECT_EQ(Count(command, "struct ObjectSpec {"), 1u);
  EXPECT_LT(command.find("struct ObjectSpec {"), command.find("struct Command {"));
  // ModalStateBatch embeds ModalState the same way.
  const std::string batch = Get("ModalStateBatch").schema_idl;
  EXPECT_EQ(Count(batch, "struct ModalState {"), 1u);
  EXPECT_LT(batch.find("struct ModalState {"), batch.find("struct ModalStateBatch {"));
  // Only the batch is left out of the tools' default sets: it repeats ModalState's states.
  for (const auto& t : All()) EXPECT_EQ(t.by_default, std::string(t.name) != "ModalStateBatch");
  // A field of each, so that the text is the file and not only its declarations.
  EXPECT_NE(std::string(Get("ModalState").schema_idl).find("float modes[12];"), std::string::npos);
}

TEST(Topics, UnknownTopicNamesTheKnownOnes) {
  EXPECT_EQ(Find("Nope"), nullptr);
  try {
    Get("Nope");
    FAIL() << "no throw";
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()),
              "unknown topic 'Nope'; the topics are ObjectSpec, ModalState, ModalStateBatch, "
              "NodeTiming, Ownership, "
              "Command, "
              "SensorSample, PredictedPose, PredictionEvent, SoundEvent");
  }
}

}  // namespace
