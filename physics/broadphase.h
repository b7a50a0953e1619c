#pragma once
// Broadphase: the candidate pairs whose world axis-aligned bounding boxes overlap, from
// FCL's dynamic AABB tree (O(n log n) per step rather than the O(n^2) of testing all pairs).
// FCL stays behind this interface so that its heavy headers do not reach the rest.
#include <Eigen/Core>
#include <memory>
#include <utility>
#include <vector>

namespace dsim {

class Broadphase {
 public:
  explicit Broadphase(int object_count);
  ~Broadphase();
  Broadphase(const Broadphase&) = delete;
  Broadphase& operator=(const Broadphase&) = delete;

  // Adds an object (index = the previous count); its box must be set before the next Pairs().
  void Add();

  // Sets the box of object i (world frame, m). Call for every object, then Pairs().
  void SetBox(int i, const Eigen::Vector3d& min, const Eigen::Vector3d& max);

  // Whether object i takes part in the pairs (all do at first). An inactive object's box is
  // not looked at; it is out of the tree until it is active again.
  void SetActive(int i, bool active);

  // Pairs (i < j) of overlapping boxes, sorted, after the boxes set since the last call.
  void Pairs(std::vector<std::pair<int, int>>* pairs);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace dsim
