#include "wire/wire.h"

#include <algorithm>
#include <cmath>

namespace dsim::wire {
namespace {

template <class Array>
bool AllFinite(const Array& a) {
  for (auto v : a) {
    if (!std::isfinite(v)) return false;
  }
  return true;
}

}  // namespace

ObjectSpec ToObjectSpec(const ObjectDescription& d) {
  ObjectSpec s;
  s.object_id(static_cast<uint32_t>(d.id));
  s.size({d.shape.size.x(), d.shape.size.y(), d.shape.size.z()});
  s.exponents({d.shape.e1, d.shape.e2});
  s.density(d.material.density);
  s.youngs_modulus(d.material.youngs_modulus);
  s.poisson_ratio(d.material.poisson_ratio);
  s.rayleigh_damping({d.material.rayleigh_alpha, d.material.rayleigh_beta});
  s.mode_count(static_cast<uint32_t>(d.modes));
  s.mesh_vertices(static_cast<uint32_t>(d.mesh_vertices));
  s.spike_count(static_cast<uint32_t>(d.spike_count));
  s.spike_height(d.spike_height);
  s.is_fixed(d.fixed);
  std::array<float, 12> scale{};
  for (int k = 0; k < std::min(d.modes, 12); ++k) scale[k] = 1.0f;
  s.mode_scale(scale);
  return s;
}

std::string FromObjectSpec(const ObjectSpec& s, ObjectDescription* d) {
  if (s.object_id() == 0) return "object_id 0";
  if (!AllFinite(s.size()) || !AllFinite(s.exponents()) || !std::isfinite(s.density()) ||
      !std::isfinite(s.youngs_modulus()) || !std::isfinite(s.poisson_ratio()) ||
      !AllFinite(s.rayleigh_damping()) || !std::isfinite(s.spike_height())) {
    return "non-finite field";
  }
  ObjectDescription out;
  out.id = static_cast<int>(s.object_id());
  out.shape.size = {s.size()[0], s.size()[1], s.size()[2]};
  out.shape.e1 = s.exponents()[0];
  out.shape.e2 = s.exponents()[1];
  out.material.density = s.density();
  out.material.youngs_modulus = s.youngs_modulus();
  out.material.poisson_ratio = s.poisson_ratio();
  out.material.rayleigh_alpha = s.rayleigh_damping()[0];
  out.material.rayleigh_beta = s.rayleigh_damping()[1];
  if (s.mode_count() > 75 || s.mesh_vertices() > 100000 || s.spike_count() > s.mesh_vertices()) {
    return "mode, vertex or spike count out of range";
  }
  out.modes = static_cast<int>(s.mode_count());
  out.mesh_vertices = static_cast<int>(s.mesh_vertices());
  out.spike_count = static_cast<int>(s.spike_count());
  out.spike_height = s.spike_height();
  out.fixed = s.is_fixed();
  try {
    ValidateObjectDescription(out);
  } catch (const std::exception& e) {
    return e.what();
  }
  *d = out;
  return "";
}

ModalState ToModalState(const Body& b, uint32_t owner, uint32_t epoch, uint64_t step) {
  ModalState m;
  m.object_id(static_cast<uint32_t>(b.id));
  m.owner_node(owner);
  m.epoch(epoch);
  m.step(step);
  const auto& s = b.state;
  m.p_WB({float(s.p_WB.x()), float(s.p_WB.y()), float(s.p_WB.z())});
  m.q_WB({float(s.q_WB.w()), float(s.q_WB.x()), float(s.q_WB.y()), float(s.q_WB.z())});
  m.v_WB({float(s.v_WB.x()), float(s.v_WB.y()), float(s.v_WB.z())});
  m.w_WB({float(s.w_WB.x()), float(s.w_WB.y()), float(s.w_WB.z())});
  std::array<float, 12> modes{};
  for (int k = 0; k < std::min<int>(kWireModes, static_cast<int>(s.modes.size())); ++k)
    modes[k] = float(s.modes(k));
  m.modes(modes);
  return m;
}

std::string FromModalState(const ModalState& m, int mode_count, ObjectState* st) {
  if (m.owner_node() == 0) return "owner_node 0";
  if (!AllFinite(m.p_WB()) || !AllFinite(m.q_WB()) || !AllFinite(m.v_WB()) ||
      !AllFinite(m.w_WB()) || !AllFinite(m.modes())) {
    return "non-finite value";
  }
  const auto& q = m.q_WB();
  const double n = std::sqrt(double(q[0]) * q[0] + double(q[1]) * q[1] + double(q[2]) * q[2] +
                             double(q[3]) * q[3]);
  if (std::abs(n - 1.0) > 1e-3)
    return "orientation is not a unit quaternion (norm " + std::to_string(n) + ")";
  for (int k = mode_count; k < kWireModes; ++k) {
    if (m.modes()[k] != 0.0f)
      return "modal amplitude " + std::to_string(k) + " set for an object with " +
             std::to_string(mode_count) + " modes";
  }
  st->p_WB = {m.p_WB()[0], m.p_WB()[1], m.p_WB()[2]};
  st->q_WB = Eigen::Quaterniond(q[0], q[1], q[2], q[3]).normalized();
  st->v_WB = {m.v_WB()[0], m.v_WB()[1], m.v_WB()[2]};
  st->w_WB = {m.w_WB()[0], m.w_WB()[1], m.w_WB()[2]};
  if (st->modes.size() != mode_count) st->modes = Eigen::VectorXd::Zero(mode_count);
  st->mode_rates = Eigen::VectorXd::Zero(mode_count);
  for (int k = 0; k < std::min(mode_count, kWireModes); ++k) st->modes(k) = m.modes()[k];
  return "";
}

Ownership ToOwnership(const Body& b, uint32_t kind, uint32_t from, uint32_t to, uint32_t epoch,
                      uint64_t step) {
  Ownership o;
  o.object_id(static_cast<uint32_t>(b.id));
  o.kind(kind);
  o.from_node(from);
  o.to_node(to);
  o.epoch(epoch);
  o.step(step);
  const auto& s = b.state;
  o.p_WB({s.p_WB.x(), s.p_WB.y(), s.p_WB.z()});
  o.q_WB({s.q_WB.w(), s.q_WB.x(), s.q_WB.y(), s.q_WB.z()});
  o.v_WB({s.v_WB.x(), s.v_WB.y(), s.v_WB.z()});
  o.w_WB({s.w_WB.x(), s.w_WB.y(), s.w_WB.z()});
  std::array<double, 75> modes{}, rates{};
  for (int k = 0; k < s.modes.size(); ++k) {
    modes[k] = s.modes(k);
    rates[k] = s.mode_rates(k);
  }
  o.modes(modes);
  o.mode_rates(rates);
  o.mode_count(static_cast<uint32_t>(s.modes.size()));
  return o;
}

std::string FromOwnership(const Ownership& o, int mode_count, ObjectState* st) {
  if (o.to_node() == 0) return "to_node 0";
  if (static_cast<int>(o.mode_count()) != mode_count)
    return "mode_count does not match the object's";
  if (!AllFinite(o.p_WB()) || !AllFinite(o.q_WB()) || !AllFinite(o.v_WB()) ||
      !AllFinite(o.w_WB()) || !AllFinite(o.modes()) || !AllFinite(o.mode_rates())) {
    return "non-finite value";
  }
  const auto& q = o.q_WB();
  const double n = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
  if (std::abs(n - 1.0) > 1e-6) return "orientation is not a unit quaternion";
  st->p_WB = {o.p_WB()[0], o.p_WB()[1], o.p_WB()[2]};
  st->q_WB = Eigen::Quaterniond(q[0], q[1], q[2], q[3]).normalized();
  st->v_WB = {o.v_WB()[0], o.v_WB()[1], o.v_WB()[2]};
  st->w_WB = {o.w_WB()[0], o.w_WB()[1], o.w_WB()[2]};
  st->modes = Eigen::VectorXd(mode_count);
  st->mode_rates = Eigen::VectorXd(mode_count);
  for (int k = 0; k < mode_count; ++k) {
    st->modes(k) = o.modes()[k];
    st->mode_rates(k) = o.mode_rates()[k];
  }
  return "";
}

std::string ValidateNodeTiming(const NodeTiming& t) {
  if (t.node_id() == 0) return "node_id 0";
  if (!std::isfinite(t.iter_s()) || !std::isfinite(t.smoothed_iter_s()) ||
      !std::isfinite(t.wait_s()) || !std::isfinite(t.cost_s()) || t.iter_s() < 0 ||
      t.smoothed_iter_s() < 0 || t.wait_s() < 0 || t.cost_s() < 0) {
    return "non-finite or negative time";
  }
  // Node ids in ascending order, each once: the sender's sorted sets.
  auto ids_ok = [](const std::vector<uint32_t>& ids) {
    for (size_t k = 0; k < ids.size(); ++k) {
      if (ids[k] == 0 || ids[k] > 255 || (k > 0 && ids[k] <= ids[k - 1])) return false;
    }
    return true;
  };
  if (!ids_ok(t.hears())) return "hears: node ids not in 1..255, ascending, each once";
  if (!ids_ok(t.members())) return "members: node ids not in 1..255, ascending, each once";
  if (!std::binary_search(t.members().begin(), t.members().end(), t.node_id()) &&
      !t.members().empty())
    return "members does not hold the sender";
  return "";
}

}  // namespace dsim::wire
