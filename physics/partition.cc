#include "physics/partition.h"

#include <algorithm>
#include <limits>
#include <numeric>
#include <stdexcept>
#include <string>

namespace dsim {
namespace {

// Gives the objects `ids` (indices into `scene.objects`) to nodes first..first+nodes-1.
void Bisect(const SceneConfig& scene, std::vector<int> ids, int first, int nodes,
            std::vector<uint32_t>* owners) {
  if (nodes == 1 || ids.size() <= 1) {
    for (const int i : ids) (*owners)[static_cast<size_t>(i)] = static_cast<uint32_t>(first);
    return;
  }
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
  Eigen::Vector3d hi = -lo;
  for (const int i : ids) {
    lo = lo.cwiseMin(scene.objects[static_cast<size_t>(i)].position);
    hi = hi.cwiseMax(scene.objects[static_cast<size_t>(i)].position);
  }
  Eigen::Index axis = 0;
  (hi - lo).maxCoeff(&axis);
  std::stable_sort(ids.begin(), ids.end(), [&](int a, int b) {
    return scene.objects[static_cast<size_t>(a)].position(axis) <
           scene.objects[static_cast<size_t>(b)].position(axis);
  });
  const int low_nodes = nodes / 2;
  const size_t m = ids.size();
  const size_t low = (m * static_cast<size_t>(low_nodes) + static_cast<size_t>(nodes) - 1) /
                     static_cast<size_t>(nodes);
  Bisect(scene, std::vector<int>(ids.begin(), ids.begin() + static_cast<std::ptrdiff_t>(low)),
         first, low_nodes, owners);
  Bisect(scene, std::vector<int>(ids.begin() + static_cast<std::ptrdiff_t>(low), ids.end()),
         first + low_nodes, nodes - low_nodes, owners);
}

}  // namespace

std::vector<uint32_t> InitialOwners(const SceneConfig& scene, int nodes) {
  if (nodes < 1) throw std::invalid_argument("nodes must be >= 1, got " + std::to_string(nodes));
  const size_t n = scene.objects.size();
  std::vector<uint32_t> owners(n, 1);
  switch (scene.partition) {
    case PartitionKind::kOrder:
      for (size_t i = 0; i < n; ++i) {
        owners[i] =
            static_cast<uint32_t>(1 + (static_cast<int64_t>(i) * nodes) / static_cast<int64_t>(n));
      }
      break;
    case PartitionKind::kSpace: {
      std::vector<int> ids(n);
      std::iota(ids.begin(), ids.end(), 0);
      Bisect(scene, std::move(ids), 1, nodes, &owners);
      break;
    }
  }
  return owners;
}

}  // namespace dsim
