#include "wire/wire_json.h"

#include <string>
#include <vector>

#include "idl/topics.h"

namespace dsim::wire {
namespace {

template <class A>
nlohmann::json Arr(const A& a, size_t n = 0) {
  nlohmann::json out = nlohmann::json::array();
  const size_t count = n ? n : a.size();
  for (size_t i = 0; i < count; ++i) out.push_back(static_cast<double>(a[i]));
  return out;
}

}  // namespace

nlohmann::json ToJson(const ObjectSpec& s) {
  return {{"object_id", s.object_id()},
          {"size", Arr(s.size())},
          {"exponents", Arr(s.exponents())},
          {"density", s.density()},
          {"youngs_modulus", s.youngs_modulus()},
          {"poisson_ratio", s.poisson_ratio()},
          {"rayleigh_damping", Arr(s.rayleigh_damping())},
          {"mode_count", s.mode_count()},
          {"mesh_vertices", s.mesh_vertices()},
          {"spike_count", s.spike_count()},
          {"spike_height", s.spike_height()},
          {"is_fixed", s.is_fixed()},
          {"mode_scale", Arr(s.mode_scale())}};
}

nlohmann::json ToJson(const ModalState& s) {
  return {{"object_id", s.object_id()}, {"owner_node", s.owner_node()}, {"step", s.step()},
          {"epoch", s.epoch()},         {"p_WB", Arr(s.p_WB())},        {"q_WB", Arr(s.q_WB())},
          {"v_WB", Arr(s.v_WB())},      {"w_WB", Arr(s.w_WB())},        {"modes", Arr(s.modes())}};
}

nlohmann::json ToJson(const ModalStateBatch& s) {
  nlohmann::json states = nlohmann::json::array();
  for (const ModalState& m : s.states()) states.push_back(ToJson(m));
  return {{"node_id", s.node_id()}, {"chunk", s.chunk()}, {"step", s.step()}, {"states", states}};
}

nlohmann::json ToJson(const NodeTiming& s) {
  return {{"node_id", s.node_id()}, {"step", s.step()},
          {"iter_s", s.iter_s()},   {"smoothed_iter_s", s.smoothed_iter_s()},
          {"wait_s", s.wait_s()},   {"objects", s.objects()},
          {"cost_s", s.cost_s()},   {"leaving", s.leaving()},
          {"yielded", s.yielded()}, {"hears", s.hears()},
          {"members", s.members()}};
}

nlohmann::json ToJson(const Ownership& s) {
  return {{"object_id", s.object_id()},
          {"kind", s.kind()},
          {"from_node", s.from_node()},
          {"to_node", s.to_node()},
          {"epoch", s.epoch()},
          {"step", s.step()},
          {"p_WB", Arr(s.p_WB())},
          {"q_WB", Arr(s.q_WB())},
          {"v_WB", Arr(s.v_WB())},
          {"w_WB", Arr(s.w_WB())},
          {"mode_count", s.mode_count()},
          {"modes", Arr(s.modes(), std::min<size_t>(s.mode_count(), 75))},
          {"mode_rates", Arr(s.mode_rates(), std::min<size_t>(s.mode_count(), 75))}};
}

nlohmann::json ToJson(const Command& s) {
  return {{"command_id", s.command_id()},
          {"kind", s.kind()},
          {"object_id", s.object_id()},
          {"constraint", s.constraint()},
          {"force", Arr(s.force())},
          {"point", Arr(s.point())},
          {"duration_s", s.duration_s()},
          {"step", s.step()},
          {"spec", ToJson(s.spec())},
          {"position", Arr(s.position())},
          {"orientation", Arr(s.orientation())},
          {"velocity", Arr(s.velocity())},
          {"owner_node", s.owner_node()}};
}

nlohmann::json ToJson(const SoundEvent& s) {
  return nlohmann::json({{"event_id", s.event_id()},
                         {"kind", s.kind() == SOUND_CANCELLED ? "cancelled" : "scheduled"},
                         {"node_id", s.node_id()},
                         {"sensor_id", s.sensor_id()},
                         {"object_id", s.object_id()},
                         {"instrument", s.instrument()},
                         {"scheduled_t_ns", s.scheduled_t_ns()},
                         {"strike_velocity", s.strike_velocity()},
                         {"cancel_reason", topics::CancelReasonName(s.cancel_reason())},
                         {"evidence_model", s.evidence_model()},
                         {"evidence_alarm", s.evidence_alarm()},
                         {"evidence_sigma", s.evidence_sigma()}});
}

}  // namespace dsim::wire
