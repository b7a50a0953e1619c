#pragma once
// The initial spread of a scene's objects over nodes 1..N: what every sim_node computes alike
// when it is given no list of objects of its own (sim_node --nodes N without --own).
#include <cstdint>
#include <vector>

#include "physics/scene.h"

namespace dsim {

// Owner (1..nodes) of each object of `scene.objects`, in their order. Every node gets
// floor(n / nodes) or ceil(n / nodes) of the n objects (fixed ones count like the others).
//  - PartitionKind::kOrder: contiguous blocks of the scene's order, object i to node
//    1 + floor(i nodes / n).
//  - PartitionKind::kSpace: recursive coordinate bisection of the objects' initial positions.
//    A set of m objects for the k nodes a..a+k-1 is cut across its widest extent (x, y or z;
//    the first on a tie), at the plane that leaves ceil(m floor(k/2) / k) objects on the low
//    side for the first floor(k/2) nodes; both sides are cut again until one node is left.
//    Objects at the same coordinate go by scene order. A node's objects are then a compact
//    region, which keeps the pairs that two nodes test (a pair of objects of two owners) to
//    the regions' faces: on a square pile 4 nodes get quadrants instead of strips.
// Throws std::invalid_argument when nodes < 1.
std::vector<uint32_t> InitialOwners(const SceneConfig& scene, int nodes);

}  // namespace dsim
