// Loads a scene, steps it and serialises one ModalState: the installed headers, libraries and
// generated DDS types are usable from outside the source tree.
#include <ModalStatePubSubTypes.h>
#include <fastrtps/rtps/common/SerializedPayload.h>

#include <cstdio>

#include "sim_node/scene.h"
#include "sim_node/world.h"

int main(int argc, char** argv) {
  if (argc != 2) return 2;
  dsim::World world(dsim::LoadSceneFile(argv[1]));
  for (int i = 0; i < 5; ++i) world.Step();
  dsim::ModalState state;
  state.object_id(static_cast<uint32_t>(world.body(0).id));
  dsim::ModalStatePubSubType type;
  eprosima::fastrtps::rtps::SerializedPayload_t payload(type.m_typeSize);
  if (!type.serialize(&state, &payload)) return 1;
  std::printf("consumer: %d bodies at step %lld, ModalState %u bytes\n", world.body_count(),
              static_cast<long long>(world.step()), payload.length);
  return 0;
}
