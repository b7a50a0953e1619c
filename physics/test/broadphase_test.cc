// The broadphase's pairs are exactly the overlapping boxes of a brute-force test of all pairs,
// each once as (i < j), sorted, as the boxes move from call to call and objects are added.
#include "physics/broadphase.h"

#include <gtest/gtest.h>

#include <random>
#include <utility>
#include <vector>

namespace dsim {
namespace {

struct Box {
  Eigen::Vector3d min = Eigen::Vector3d::Zero(), max = Eigen::Vector3d::Zero();
};

std::vector<std::pair<int, int>> BruteForce(const std::vector<Box>& boxes) {
  std::vector<std::pair<int, int>> out;
  for (int i = 0; i < static_cast<int>(boxes.size()); ++i) {
    for (int j = i + 1; j < static_cast<int>(boxes.size()); ++j) {
      const bool overlap = (boxes[i].min.array() <= boxes[j].max.array()).all() &&
                           (boxes[j].min.array() <= boxes[i].max.array()).all();
      if (overlap) out.emplace_back(i, j);
    }
  }
  return out;  // in (i, j) order by construction
}

TEST(Broadphase, PairsAreTheOverlappingBoxesSortedAsTheyMoveAndObjectsAreAdded) {
  std::mt19937 gen(11);
  std::uniform_real_distribution<double> pos(0.0, 4.0), size(0.05, 0.6);
  auto random_box = [&] {
    const Eigen::Vector3d c(pos(gen), pos(gen), pos(gen));
    const Eigen::Vector3d h(size(gen), size(gen), size(gen));
    return Box{c - h, c + h};
  };
  std::vector<Box> boxes(150);
  Broadphase bp(static_cast<int>(boxes.size()));
  std::vector<std::pair<int, int>> pairs;
  size_t total = 0;
  for (int round = 0; round < 6; ++round) {
    if (round == 3) {
      for (int k = 0; k < 20; ++k) {
        bp.Add();
        boxes.emplace_back();
      }
    }
    for (size_t i = 0; i < boxes.size(); ++i) {
      boxes[i] = random_box();
      bp.SetBox(static_cast<int>(i), boxes[i].min, boxes[i].max);
    }
    bp.Pairs(&pairs);
    EXPECT_EQ(pairs, BruteForce(boxes)) << "round " << round;
    total += pairs.size();
  }
  EXPECT_GT(total, 600u);  // dense enough that objects have several pairs each
}

}  // namespace
}  // namespace dsim
