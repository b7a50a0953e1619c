#pragma once
// The per-step states file of `dsim run --out` (docs/file_formats.md):
// {"step": s, "t": seconds, "objects": [{"id": i, "position": [x,y,z],
//  "orientation": [w,x,y,z], "modes": [...]}, ...], "contacts": n}
#include <string>

namespace dsim {

class World;

// One line (without the newline) for the world's current step.
std::string StateLine(const World& world);

}  // namespace dsim
