// Loads a scene, steps it, serialises one ModalState and renders the world off-screen: the
// installed headers, libraries and generated DDS types are usable from outside the source tree.
#include <ModalStatePubSubTypes.h>
#include <fastrtps/rtps/common/SerializedPayload.h>

#include <cstdio>

#include "physics/scene.h"
#include "physics/world.h"
#include "render_node/renderer.h"

int main(int argc, char** argv) {
  if (argc != 2) return 2;
  dsim::World world(dsim::LoadSceneFile(argv[1]));
  for (int i = 0; i < 5; ++i) world.Step();
  dsim::ModalState state;
  state.object_id(static_cast<uint32_t>(world.body(0).id));
  dsim::ModalStatePubSubType type;
  eprosima::fastrtps::rtps::SerializedPayload_t payload(type.m_typeSize);
  if (!type.serialize(&state, &payload)) return 1;
  dsim::render::Renderer renderer(dsim::render::RenderOptions{});
  dsim::render::Frame frame;
  for (int i = 0; i < world.body_count(); ++i) {
    const dsim::Body& b = world.body(i);
    frame.objects.push_back(
        {b.model, b.state.p_WB, b.state.q_WB, b.state.modes, dsim::render::PaletteColor(b.id)});
  }
  renderer.Render(frame);
  const dsim::render::Image image = renderer.Capture();
  int sky = 0;
  for (int y = 0; y < image.height; ++y) {
    for (int x = 0; x < image.width; ++x) sky += image.at(x, y)[2] == dsim::render::kSkyRgb[2];
  }
  std::printf("consumer: %d bodies at step %lld, ModalState %u bytes, a %dx%d frame with %s\n",
              world.body_count(), static_cast<long long>(world.step()), payload.length, image.width,
              image.height,
              sky > 0 && sky < image.width * image.height ? "sky and more" : "nothing drawn");
  return 0;
}
