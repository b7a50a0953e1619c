#include "physics/partition.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <set>
#include <stdexcept>
#include <string>
#include <utility>

namespace dsim {
namespace {

// A side x side grid on the floor, spacing 0.2 m, listed row by row along x (as bench_400 is).
SceneConfig Grid(int side, PartitionKind kind) {
  SceneConfig s;
  s.partition = kind;
  int id = 1;
  for (int ix = 0; ix < side; ++ix) {
    for (int iy = 0; iy < side; ++iy) {
      ObjectConfig o;
      o.description.id = id++;
      o.position = {0.2 * ix, 0.2 * iy, 0.1};
      s.objects.push_back(o);
    }
  }
  return s;
}

// Pairs of grid neighbours (4-connected) with two owners.
int CrossPairs(const SceneConfig& s, const std::vector<uint32_t>& owner) {
  int cross = 0;
  for (size_t i = 0; i < s.objects.size(); ++i) {
    for (size_t j = i + 1; j < s.objects.size(); ++j) {
      const double d = (s.objects[i].position - s.objects[j].position).norm();
      if (d < 0.25 && owner[i] != owner[j]) ++cross;
    }
  }
  return cross;
}

std::map<uint32_t, int> Counts(const std::vector<uint32_t>& owner) {
  std::map<uint32_t, int> c;
  for (uint32_t o : owner) ++c[o];
  return c;
}

TEST(InitialOwners, OrderGivesContiguousBlocksOfTheSceneOrder) {
  const SceneConfig s = Grid(1, PartitionKind::kOrder);
  SceneConfig ten;
  for (int i = 0; i < 10; ++i) {
    ObjectConfig o;
    o.description.id = i + 1;
    o.position = {-0.3 * i, 0, 0};  // against the order: kOrder does not look at positions
    ten.objects.push_back(o);
  }
  EXPECT_EQ(InitialOwners(ten, 3), (std::vector<uint32_t>{1, 1, 1, 1, 2, 2, 2, 3, 3, 3}));
  EXPECT_EQ(InitialOwners(s, 4), (std::vector<uint32_t>{1}));
}

TEST(InitialOwners, SpaceCutsASquarePileIntoQuadrantsAndFewerPairsCrossNodes) {
  const SceneConfig space = Grid(8, PartitionKind::kSpace);
  const SceneConfig order = Grid(8, PartitionKind::kOrder);
  const std::vector<uint32_t> q = InitialOwners(space, 4);
  // Node k's 16 objects are the 4 x 4 block of its quadrant.
  for (size_t i = 0; i < q.size(); ++i) {
    const bool high_x = space.objects[i].position.x() > 0.7;
    const bool high_y = space.objects[i].position.y() > 0.7;
    EXPECT_EQ(q[i], 1u + 2u * high_x + high_y) << "object " << i;
  }
  // The cuts' length: 2 lines of 8 neighbour pairs for quadrants, 3 for strips.
  EXPECT_EQ(CrossPairs(space, q), 16);
  EXPECT_EQ(CrossPairs(order, InitialOwners(order, 4)), 24);
  // 8 nodes: blocks of 2 x 4, cut by one line of 8 pairs, two of 4 (the halves across y) and
  // four of 4 (the quadrants across x), against 7 strip cuts of 8.
  EXPECT_EQ(CrossPairs(space, InitialOwners(space, 8)), 8 + 2 * 4 + 4 * 4);
  EXPECT_EQ(CrossPairs(order, InitialOwners(order, 8)), 7 * 8);
}

TEST(InitialOwners, EveryNodeGetsTheFloorOrTheCeilingOfItsShare) {
  for (const PartitionKind kind : {PartitionKind::kOrder, PartitionKind::kSpace}) {
    for (int side : {1, 2, 5, 7}) {
      const SceneConfig s = Grid(side, kind);
      const int n = side * side;
      for (int nodes = 1; nodes <= 9; ++nodes) {
        const std::vector<uint32_t> owner = InitialOwners(s, nodes);
        ASSERT_EQ(owner.size(), static_cast<size_t>(n));
        std::map<uint32_t, int> c = Counts(owner);
        for (int k = 1; k <= nodes; ++k) {
          const int got = c.count(k) ? c[k] : 0;
          EXPECT_GE(got, n / nodes) << "side " << side << ", node " << k << " of " << nodes;
          EXPECT_LE(got, (n + nodes - 1) / nodes) << "side " << side << ", node " << k;
        }
        for (const auto& [k, count] : c) {
          EXPECT_GE(k, 1u);
          EXPECT_LE(k, static_cast<uint32_t>(nodes));
        }
      }
    }
  }
}

TEST(InitialOwners, SpaceCutsTheWidestExtentAndTiesGoByOrder) {
  // A row along y listed backwards: the cut is across y, the low half to node 1.
  SceneConfig s;
  s.partition = PartitionKind::kSpace;
  for (int i = 0; i < 6; ++i) {
    ObjectConfig o;
    o.description.id = i + 1;
    o.position = {0, 1.0 - 0.2 * i, 0};
    s.objects.push_back(o);
  }
  EXPECT_EQ(InitialOwners(s, 2), (std::vector<uint32_t>{2, 2, 2, 1, 1, 1}));
  // All at one point: the scene's order decides.
  for (auto& o : s.objects) o.position.setZero();
  EXPECT_EQ(InitialOwners(s, 2), (std::vector<uint32_t>{1, 1, 1, 2, 2, 2}));
  EXPECT_EQ(InitialOwners(s, 4), (std::vector<uint32_t>{1, 1, 2, 3, 3, 4}));
}

TEST(InitialOwners, RejectsNoNodes) {
  EXPECT_THROW(InitialOwners(Grid(2, PartitionKind::kSpace), 0), std::invalid_argument);
}

TEST(InitialOwners, TheSceneFileNamesThePartition) {
  const std::string head = "partition: ";
  const std::string objects = R"(
objects:
  - id: 1
    shape: {size: [0.1, 0.1, 0.1], exponents: [1, 1]}
    position: [0, 0, 0.5]
)";
  EXPECT_EQ(ParseScene(objects, "a.yaml").partition, PartitionKind::kOrder);
  EXPECT_EQ(ParseScene(head + "space" + objects, "a.yaml").partition, PartitionKind::kSpace);
  EXPECT_EQ(ParseScene(head + "order" + objects, "a.yaml").partition, PartitionKind::kOrder);
  try {
    ParseScene(head + "blocks" + objects, "a.yaml");
    FAIL() << "an unknown partition was accepted";
  } catch (const SceneError& e) {
    EXPECT_EQ(std::string(e.what()), "a.yaml: partition: must be order or space, got 'blocks'");
  }
  EXPECT_THROW(ParseScene(head + "[space]" + objects, "a.yaml"), SceneError);
}

}  // namespace
}  // namespace dsim
