// The wire contract of ModalState: at most 128 bytes of payload for 12 modes (the thesis's
// 120 bytes, section 2.2.1), key and owner fields present.
#include <ModalState.h>
#include <ModalStatePubSubTypes.h>
#include <ObjectSpecPubSubTypes.h>
#include <fastrtps/rtps/common/SerializedPayload.h>
#include <gtest/gtest.h>

namespace {

TEST(ModalStateWire, PayloadFitsThesisBudget) {
  dsim::ModalStatePubSubType type;
  dsim::ModalState state;
  state.object_id(7);
  state.owner_node(2);
  state.step(123456789012ULL);
  eprosima::fastrtps::rtps::SerializedPayload_t payload(type.m_typeSize);
  ASSERT_TRUE(type.serialize(&state, &payload));
  // 4 bytes encapsulation header + CDR body.
  EXPECT_LE(payload.length - 4u, 120u);
  EXPECT_LE(payload.length, 128u);
  EXPECT_TRUE(type.m_isGetKeyDefined);

  dsim::ModalState back;
  ASSERT_TRUE(type.deserialize(&payload, &back));
  EXPECT_EQ(back.object_id(), 7u);
  EXPECT_EQ(back.owner_node(), 2u);
  EXPECT_EQ(back.step(), 123456789012ULL);
}

TEST(ObjectSpecWire, IsKeyed) {
  dsim::ObjectSpecPubSubType type;
  EXPECT_TRUE(type.m_isGetKeyDefined);
}

}  // namespace
