#include "wire/remote_world.h"

#include <cstdio>
#include <exception>
#include <utility>

#include "common/claim_order.h"
#include "wire/wire.h"

namespace dsim::wire {
namespace {

// A model depends on the description without its id: the key is every other field, exactly.
std::string ModelKey(const ObjectDescription& d) {
  char buf[512];
  std::snprintf(buf, sizeof(buf), "%a %a %a %a %a|%a %a %a %a %a|%d %d %d %a %d", d.shape.size.x(),
                d.shape.size.y(), d.shape.size.z(), d.shape.e1, d.shape.e2, d.material.density,
                d.material.youngs_modulus, d.material.poisson_ratio, d.material.rayleigh_alpha,
                d.material.rayleigh_beta, d.modes, d.mesh_vertices, d.spike_count, d.spike_height,
                d.fixed ? 1 : 0);
  return buf;
}

}  // namespace

std::shared_ptr<const ObjectModel> RemoteWorld::ModelFor(const ObjectDescription& d,
                                                         std::string* why) {
  const std::string key = ModelKey(d);
  if (auto m = models_[key].lock()) return m;
  std::shared_ptr<const ObjectModel> m;
  try {
    m = std::make_shared<const ObjectModel>(d);
  } catch (const std::exception& e) {
    models_.erase(key);
    *why = e.what();
    return nullptr;
  }
  // A new model: forget those nobody holds any more (at most one per object and caller's).
  for (auto it = models_.begin(); it != models_.end();) {
    it = it->second.expired() ? models_.erase(it) : std::next(it);
  }
  models_[key] = m;
  return m;
}

std::string RemoteWorld::OnSpec(const ObjectSpec& spec) {
  if (spec.object_id() < 1) return "object id 0";
  ObjectDescription d;
  std::string why = FromObjectSpec(spec, &d);
  if (!why.empty()) return why;
  d.id = static_cast<int>(spec.object_id());
  auto it = objects_.find(spec.object_id());
  if (it == objects_.end() && objects_.size() >= kMaxObjects)
    return "more than " + std::to_string(kMaxObjects) + " objects";
  std::shared_ptr<const ObjectModel> model = ModelFor(d, &why);
  if (!model) return why;
  if (it == objects_.end()) it = objects_.emplace(spec.object_id(), Object{}).first;
  Object& o = it->second;
  if (o.model != model) {
    Object fresh;
    fresh.model = std::move(model);
    o = std::move(fresh);  // a state for another model's mode count is not this one's
  }
  return "";
}

Admission RemoteWorld::OnState(const ModalState& m, int64_t source_ns, ObjectState* decoded) {
  const auto it = objects_.find(m.object_id());
  if (it == objects_.end()) {
    ++before_spec_;
    return {Admission::kNoSpec, ""};
  }
  Object& o = it->second;
  ObjectState s;
  std::string why = FromModalState(m, o.model->mode_count(), &s);
  if (!why.empty()) return {Admission::kInvalid, std::move(why)};
  if (decoded) *decoded = s;
  const bool same_claim = m.epoch() == o.epoch && m.owner_node() == o.owner;
  if (o.has_state && !ClaimSupersedes(m.epoch(), m.owner_node(), o.epoch, o.owner) &&
      !(same_claim && m.step() > o.step)) {
    ++older_;
    return {Admission::kOlder, ""};
  }
  o.state = std::move(s);
  o.has_state = true;
  o.owner = m.owner_node();
  o.epoch = m.epoch();
  o.step = m.step();
  o.source_ns = source_ns;
  ++accepted_;
  return {Admission::kAccepted, ""};
}

const RemoteWorld::Object* RemoteWorld::Find(uint32_t id) const {
  const auto it = objects_.find(id);
  return it == objects_.end() ? nullptr : &it->second;
}

int RemoteWorld::model_count() const {
  int n = 0;
  for (const auto& [key, m] : models_) n += !m.expired();
  return n;
}

}  // namespace dsim::wire
