// libFuzzer target: the scene parser. Any input must either parse into a scene that passes
// validation or be refused with a SceneError; anything else (another exception, a crash, a
// sanitizer report) is a finding.
#include <cstddef>
#include <cstdint>
#include <string>

#include "physics/scene.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const dsim::SceneConfig scene = dsim::ParseScene(text, "fuzz.yaml");
    dsim::ValidateScene(scene);  // a parsed scene is a valid one: this must not throw
  } catch (const dsim::SceneError&) {
    // refused with a message: the expected outcome for bad input
  }
  return 0;
}
