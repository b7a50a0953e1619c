#include "physics/state_io.h"

#include "common/json_util.h"
#include "physics/world.h"

namespace dsim {

std::string StateLine(const World& world) {
  std::string out;
  out.reserve(256 + 400 * static_cast<size_t>(world.body_count()));
  out += "{\"step\":";
  out += std::to_string(world.step());
  out += ",\"t\":";
  AppendJsonNumber(out, world.time());
  out += ",\"objects\":[";
  for (int i = 0; i < world.body_count(); ++i) {
    const Body& b = world.body(i);
    if (i) out += ',';
    out += "{\"id\":";
    out += std::to_string(b.id);
    out += ",\"position\":[";
    for (int k = 0; k < 3; ++k) {
      if (k) out += ',';
      AppendJsonNumber(out, b.state.p_WB[k]);
    }
    const auto& q = b.state.q_WB;
    const double qv[4] = {q.w(), q.x(), q.y(), q.z()};
    out += "],\"orientation\":[";
    for (int k = 0; k < 4; ++k) {
      if (k) out += ',';
      AppendJsonNumber(out, qv[k]);
    }
    out += "],\"velocity\":[";
    for (int k = 0; k < 3; ++k) {
      if (k) out += ',';
      AppendJsonNumber(out, b.state.v_WB[k]);
    }
    out += "],\"angular_velocity\":[";
    for (int k = 0; k < 3; ++k) {
      if (k) out += ',';
      AppendJsonNumber(out, b.state.w_WB[k]);
    }
    out += "],\"modes\":[";
    for (int k = 0; k < b.state.modes.size(); ++k) {
      if (k) out += ',';
      AppendJsonNumber(out, b.state.modes[k]);
    }
    out += "]";
    if (b.status != BodyStatus::kActive) {
      out += ",\"status\":\"";
      out += ToString(b.status);
      out += "\"";
    }
    out += "}";
  }
  out += "],\"contacts\":";
  out += std::to_string(world.last_stats().contact_pairs);
  out += ",\"floor_contacts\":";
  out += std::to_string(world.last_stats().floor_contacts);
  out += "}";
  return out;
}

}  // namespace dsim
