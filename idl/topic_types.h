// The C++ type behind each topic of idl/topics.h, for code that handles every topic generically
// (dsim echo, record, replay, the WebSocket bridge): WithTopicType("ModalState", f) calls
// f(TopicType<ModalState, ModalStatePubSubType>{}). It is the one place a topic name is turned
// into a type. Includes every generated type header: include it only in the .cc files that
// dispatch, never in a header.
#pragma once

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

#include <stdexcept>
#include <string>
#include <utility>

#include "topics.h"  // same folder, in the tree and installed

namespace dsim::topics {

template <class T, class PubSub>
struct TopicType {
  using Data = T;
  using PubSubType = PubSub;
};

// Returns f(TopicType<T, PubSub>{}) for the topic `name`; every call of f must return the same
// type. Throws std::invalid_argument("unknown topic <name> (known: ...)") for any other name.
template <class F>
decltype(auto) WithTopicType(const std::string& name, F&& f) {
  if (name == kObjectSpec) return f(TopicType<ObjectSpec, ObjectSpecPubSubType>{});
  if (name == kModalState) return f(TopicType<ModalState, ModalStatePubSubType>{});
  if (name == kModalStateBatch) return f(TopicType<ModalStateBatch, ModalStateBatchPubSubType>{});
  if (name == kNodeTimingTopic) return f(TopicType<NodeTiming, NodeTimingPubSubType>{});
  if (name == kOwnership) return f(TopicType<Ownership, OwnershipPubSubType>{});
  if (name == kCommandTopic) return f(TopicType<Command, CommandPubSubType>{});
  if (name == kSensorSample) return f(TopicType<SensorSample, SensorSamplePubSubType>{});
  if (name == kPredictedPose) return f(TopicType<PredictedPose, PredictedPosePubSubType>{});
  if (name == kPredictionEvent) return f(TopicType<PredictionEvent, PredictionEventPubSubType>{});
  if (name == kSoundEvent) return f(TopicType<SoundEvent, SoundEventPubSubType>{});
  throw std::invalid_argument("unknown topic " + name + " (known: " + Names() + ")");
}

}  // namespace dsim::topics
