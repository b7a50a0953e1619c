#pragma once
// Scene configuration: plain structs with defaults (docs/scene_format.md documents every
// key, unit and default) and the YAML loader that validates them.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "physics/object_model.h"

namespace dsim {

struct ObjectConfig {
  ObjectDescription description;
  // MusicWorld: the instrument this object sounds as when a tracked stick strikes it
  // (snare, tom, cymbal, bell), "" for none.
  std::string instrument;
  Eigen::Vector3d position = Eigen::Vector3d::Zero();               // p_WB (m)
  Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();  // q_WB (unit)
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();               // v_WB (m/s)
  Eigen::Vector3d angular_velocity = Eigen::Vector3d::Zero();       // w_WB, in W (rad/s)
  std::string name;                                                 // optional label
};

enum class ConstraintType { kPointPosition, kPointToPoint };

// An energy constraint (thesis eq. 2.13 framework): the potential E = k/2 |d|^2 of the gap d
// between a body point and a world target (point_position) or between two body points
// (point_to_point), plus a dashpot on the gap rate so that rest states are reached.
struct ConstraintConfig {
  ConstraintType type = ConstraintType::kPointToPoint;
  int a = 0;                                          // object id
  Eigen::Vector3d point_a = Eigen::Vector3d::Zero();  // body point of a, B frame (m)
  int b = 0;                                          // object id (point_to_point)
  Eigen::Vector3d point_b = Eigen::Vector3d::Zero();  // body point of b, B frame (m)
  Eigen::Vector3d target = Eigen::Vector3d::Zero();   // world target (point_position, m)
  double stiffness = 500.0;                           // N/m
  // Dashpot (N s/m); negative: damping_ratio * 2 sqrt(k m_eff).
  double damping = -1.0;
  double damping_ratio = 0.5;
  int64_t delete_at_step = -1;  // removed before this step; -1 never
};

struct SensorConfig {
  int id = 0;
  int object = 0;
};

// Penalty contact (thesis section 2.2.2: points of one object against the other's
// inside-outside function). Per contact point: normal force k d + c d_dot (never pulling),
// regularised Coulomb friction.
struct ContactConfig {
  // k = stiffness_scale * E* * sample spacing of the sampled object (N/m), E* the series
  // modulus E1 E2 / (E1 + E2) (the object's own E against the floor and fixed objects).
  double stiffness_scale = 1.0;
  double damping_ratio = 0.3;   // c = damping_ratio * sqrt(k m_eff)
  double friction = 0.5;        // Coulomb coefficient
  double slip_velocity = 0.01;  // m/s, below which friction is proportional to slip
};

// Velocity damping of the rigid motion, like air drag (1/s): dv/dt = -linear v,
// dw/dt = -angular w. Applied exactly (exponential decay) in each half kick. Default none.
struct DragConfig {
  double linear = 0.0;
  double angular = 0.0;
};

// How the objects are spread over nodes 1..N when a node is given no list of its own
// (`InitialOwners`, physics/partition.h).
enum class PartitionKind {
  kOrder,  // contiguous blocks of the scene's order
  kSpace,  // compact regions of space, cut across the widest extent in turn
};

struct SceneConfig {
  std::string source = "<memory>";  // file the scene came from, for messages
  PartitionKind partition = PartitionKind::kOrder;
  double dt = 0.002;  // s
  Eigen::Vector3d gravity{0, 0, -9.81};
  bool has_floor = false;
  double floor_height = 0.0;
  bool has_bounds = false;
  Eigen::Vector3d bounds_min{-10, -10, -1};
  Eigen::Vector3d bounds_max{10, 10, 10};
  ContactConfig contact;
  DragConfig drag;
  std::vector<ObjectConfig> objects;
  std::vector<ConstraintConfig> constraints;
  std::vector<SensorConfig> sensors;

  // Index of the object with `id` in `objects`, or -1.
  int IndexOf(int id) const;
};

// Errors in a scene file. what() names the file, the object (id and index) and the field,
// e.g. "scenes/x.yaml: objects[2] (id 3): shape.size[1] must be > 0 m, got -0.1".
class SceneError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

SceneConfig LoadSceneFile(const std::string& path);
SceneConfig ParseScene(const std::string& yaml_text, const std::string& source_name);

// Checks cross references and values of a scene built in code; throws SceneError.
void ValidateScene(const SceneConfig& scene);

}  // namespace dsim
