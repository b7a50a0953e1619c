#include "physics/broadphase.h"

#include <fcl/broadphase/broadphase_dynamic_AABB_tree.h>
#include <fcl/geometry/shape/sphere.h>
#include <fcl/narrowphase/collision_object.h>

#include <algorithm>
#include <cstdint>

namespace dsim {
namespace {

// A collision object whose world AABB is set directly (the deformed vertices' box) rather
// than computed from a geometry.
class BoxObject : public fcl::CollisionObjectd {
 public:
  BoxObject(const std::shared_ptr<fcl::CollisionGeometryd>& g, int index)
      : fcl::CollisionObjectd(g), index_(index) {
    setUserData(&index_);
  }
  void SetBox(const Eigen::Vector3d& min, const Eigen::Vector3d& max) {
    aabb = fcl::AABBd(min, max);
  }

 private:
  int index_;
};

bool CollectPair(fcl::CollisionObjectd* a, fcl::CollisionObjectd* b, void* data) {
  auto* pairs = static_cast<std::vector<std::pair<int, int>>*>(data);
  const int i = *static_cast<int*>(a->getUserData());
  const int j = *static_cast<int*>(b->getUserData());
  pairs->emplace_back(std::min(i, j), std::max(i, j));
  return false;  // keep going
}

}  // namespace

struct Broadphase::Impl {
  std::shared_ptr<fcl::CollisionGeometryd> geometry = std::make_shared<fcl::Sphered>(1.0);
  std::vector<std::unique_ptr<BoxObject>> objects;
  fcl::DynamicAABBTreeCollisionManagerd manager;
  bool registered = false;
  std::vector<uint64_t> keys;  // scratch of Pairs()
};

Broadphase::Broadphase(int n) : impl_(std::make_unique<Impl>()) {
  for (int i = 0; i < n; ++i) {
    impl_->objects.push_back(std::make_unique<BoxObject>(impl_->geometry, i));
    impl_->objects.back()->SetBox(Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero());
  }
}

Broadphase::~Broadphase() = default;

void Broadphase::Add() {
  impl_->objects.push_back(
      std::make_unique<BoxObject>(impl_->geometry, static_cast<int>(impl_->objects.size())));
  impl_->objects.back()->SetBox(Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero());
  if (impl_->registered) impl_->manager.registerObject(impl_->objects.back().get());
}

void Broadphase::SetBox(int i, const Eigen::Vector3d& min, const Eigen::Vector3d& max) {
  impl_->objects[i]->SetBox(min, max);
}

void Broadphase::Pairs(std::vector<std::pair<int, int>>* pairs) {
  if (!impl_->registered) {
    std::vector<fcl::CollisionObjectd*> all;
    for (auto& o : impl_->objects) all.push_back(o.get());
    impl_->manager.registerObjects(all);
    impl_->manager.setup();
    impl_->registered = true;
  } else {
    impl_->manager.update();
  }
  pairs->clear();
  impl_->manager.collide(pairs, &CollectPair);
  // Sorted as one 64-bit key per pair (i above j): the order of std::sort on the pairs, at
  // the cost of integer comparisons.
  auto& keys = impl_->keys;
  keys.clear();
  for (const auto& [i, j] : *pairs)
    keys.push_back(static_cast<uint64_t>(i) << 32 | static_cast<uint32_t>(j));
  std::sort(keys.begin(), keys.end());
  for (size_t k = 0; k < keys.size(); ++k)
    (*pairs)[k] = {static_cast<int>(keys[k] >> 32), static_cast<int>(keys[k] & 0xffffffffu)};
}

}  // namespace dsim
