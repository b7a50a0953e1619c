#pragma once
// The bridge's own channels, computed from the objects' models and states with the physics
// library (no DDS here):
//   foxglove.SceneUpdate     one entity per object, frame obj/<id>, frame-locked: a triangle
//                            list of the surface mesh in the body frame, its vertices deformed
//                            by the object's modes (ObjectModel: p = r + sum_k q_k phi_k(r),
//                            thesis eqs. 2.9-2.10); resent only when the modes moved a vertex
//                            by more than the vertex tolerance, or the owner (its colour) changed.
//   foxglove.FrameTransforms world -> obj/<id>: the rigid pose (p_WB, q_WB) of each object.
//   dsim.ObjectModel         per object, once: rest vertices, triangle indices and each kept
//                            mode's displacement per unit amplitude at every vertex, so that a
//                            client deforms the mesh from ModalState itself
//                            (docs/file_formats.md "Bridge channels").
// All JSON; the schemas (JSON Schema) are below. Not thread-safe: one thread owns it.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "physics/object_model.h"

namespace dsim::bridge {

inline constexpr const char* kSceneUpdateTopic = "/dsim/scene";
inline constexpr const char* kFrameTransformsTopic = "/dsim/tf";
inline constexpr const char* kObjectModelTopic = "/dsim/object_model";

std::string SceneUpdateSchema();      // foxglove.SceneUpdate, the fields this bridge writes
std::string FrameTransformsSchema();  // foxglove.FrameTransforms
std::string ObjectModelSchema();      // dsim.ObjectModel

class SceneChannels {
 public:
  // vertex_tolerance_m: a displacement change below this at every vertex resends no mesh.
  explicit SceneChannels(double vertex_tolerance_m = 1e-4);

  // The model of object `id` (not null; wire::RemoteWorld builds it from the object's
  // ObjectSpec, once per distinct description). A new model for an object resends its mesh.
  void SetModel(int id, std::shared_ptr<const ObjectModel> model);
  bool HasModel(int id) const;
  int object_count() const { return static_cast<int>(objects_.size()); }

  // dsim.ObjectModel of object `id` (which has a model), one JSON object.
  std::string ObjectModelJson(int id) const;

  // The latest state of object `id`: pose, the modal amplitudes as carried (at most
  // the model's mode count are used), owner node, timestamp (ns).
  void SetState(int id, const Eigen::Vector3d& p_WB, const Eigen::Quaterniond& q_WB,
                const Eigen::VectorXd& modes, uint32_t owner, uint64_t timestamp_ns);

  struct Tick {
    // FrameTransforms of every object whose state came since the last tick ("" if none), and
    // the same one object at a time (object id, message), for the latest-per-object cache.
    std::string transforms;
    std::vector<std::pair<int, std::string>> transform_per_object;
    // SceneUpdate of the entities to (re)send ("" if none), and one entity at a time.
    std::string update;
    std::vector<std::pair<int, std::string>> update_per_object;
    uint64_t timestamp_ns = 0;  // the newest state's
  };
  // What changed since the last call. Without `with_entities` no meshes are made (no one
  // subscribes to them): an object's mesh then goes out at its first state after that changes.
  Tick Advance(bool with_entities = true);

 private:
  struct Object {
    std::shared_ptr<const ObjectModel> model;
    bool has_state = false;
    bool new_state = false;
    bool mesh_sent = false;
    Eigen::Vector3d p_WB = Eigen::Vector3d::Zero();
    Eigen::Quaterniond q_WB = Eigen::Quaterniond::Identity();
    Eigen::VectorXd modes;
    uint32_t owner = 0;
    uint32_t sent_owner = 0;
    uint64_t timestamp_ns = 0;
    Eigen::VectorXd sent_displacement;  // 3V, of the mesh last sent
  };
  std::string EntityJson(int id, const Object& o, const Eigen::VectorXd& displacement) const;

  double tolerance_;
  std::map<int, Object> objects_;
};

}  // namespace dsim::bridge
