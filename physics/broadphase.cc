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
  std::vector<char> active;  // per object: in the tree (once registered)
  fcl::DynamicAABBTreeCollisionManagerd manager;
  bool registered = false;
  // Scratch of Pairs(): the pairs in the tree's order, where each i's pairs start, the next
  // free place of each i.
  std::vector<std::pair<int, int>> found;
  std::vector<size_t> start, next;
};

Broadphase::Broadphase(int n) : impl_(std::make_unique<Impl>()) {
  for (int i = 0; i < n; ++i) {
    impl_->objects.push_back(std::make_unique<BoxObject>(impl_->geometry, i));
    impl_->objects.back()->SetBox(Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero());
  }
  impl_->active.assign(static_cast<size_t>(n), 1);
}

Broadphase::~Broadphase() = default;

void Broadphase::Add() {
  impl_->objects.push_back(
      std::make_unique<BoxObject>(impl_->geometry, static_cast<int>(impl_->objects.size())));
  impl_->objects.back()->SetBox(Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero());
  impl_->active.push_back(1);
  if (impl_->registered) impl_->manager.registerObject(impl_->objects.back().get());
}

void Broadphase::SetActive(int i, bool active) {
  char& a = impl_->active[static_cast<size_t>(i)];
  if (static_cast<bool>(a) == active) return;
  a = active;
  if (!impl_->registered) return;
  if (active) {
    impl_->manager.registerObject(impl_->objects[static_cast<size_t>(i)].get());
  } else {
    impl_->manager.unregisterObject(impl_->objects[static_cast<size_t>(i)].get());
  }
}

void Broadphase::SetBox(int i, const Eigen::Vector3d& min, const Eigen::Vector3d& max) {
  impl_->objects[i]->SetBox(min, max);
}

void Broadphase::Pairs(std::vector<std::pair<int, int>>* pairs) {
  if (!impl_->registered) {
    std::vector<fcl::CollisionObjectd*> all;
    for (size_t i = 0; i < impl_->objects.size(); ++i)
      if (impl_->active[i]) all.push_back(impl_->objects[i].get());
    impl_->manager.registerObjects(all);
    impl_->manager.setup();
    impl_->registered = true;
  } else {
    impl_->manager.update();
  }
  auto& found = impl_->found;
  found.clear();
  impl_->manager.collide(&found, &CollectPair);
  // Sorted by (i, j), as std::sort on the pairs would, in linear time: a counting sort by i
  // (pairs of one i stay in the order found), then each i's few pairs by j.
  auto& start = impl_->start;
  start.assign(impl_->objects.size() + 1, 0);
  for (const auto& p : found) ++start[p.first + 1];
  for (size_t i = 1; i < start.size(); ++i) start[i] += start[i - 1];
  pairs->resize(found.size());
  auto& next = impl_->next;
  next.assign(start.begin(), start.end() - 1);
  for (const auto& p : found) (*pairs)[next[p.first]++] = p;
  for (size_t i = 0; i + 1 < start.size(); ++i) {
    const auto first = pairs->begin() + start[i], last = pairs->begin() + start[i + 1];
    if (last - first > 1) std::sort(first, last);
  }
}

}  // namespace dsim
