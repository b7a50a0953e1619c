#pragma once
// The physical world of one process: bodies (ObjectModel + ObjectState), penalty contact by
// points against implicit functions, a floor plane, energy constraints, and the step.
//
// Step (velocity Verlet / kick-drift-kick, exact for constant loads, symplectic for the
// conservative ones; thesis section 2.3.1 discretises the same dynamics):
//   1. half kick:  v += (F/m + g) dt/2,  L_W += tau dt/2            (last loads)
//   2. drift:      p += v dt, R <- exp(w dt) R with w from L_W at the midpoint rotation;
//                  modes: exact damped oscillator step under the last modal loads
//   3. loads at the new configuration: contacts, floor, constraints
//   4. half kick with the new loads.
// Only owned, non-fixed, active bodies are integrated; contact pairs are computed when at
// least one side is owned, and loads are applied to owned bodies only (chapter 2: a
// cross-node pair is tested on both nodes, each applying forces to its own objects).
// Numerical trouble never throws in the step: a body whose state turns non-finite is put
// back to its last finite state, frozen and counted; one that leaves the bounds is frozen
// and counted (the error state of docs/scene_format.md).
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <memory>
#include <unordered_map>
#include <utility>
#include <vector>

#include "physics/cost_timer.h"
#include "physics/modal_integrator.h"
#include "physics/object_model.h"
#include "physics/scene.h"

namespace dsim {

class Broadphase;

struct ObjectState {
  Eigen::Vector3d p_WB = Eigen::Vector3d::Zero();            // m
  Eigen::Quaterniond q_WB = Eigen::Quaterniond::Identity();  // unit
  Eigen::Vector3d v_WB = Eigen::Vector3d::Zero();            // m/s
  Eigen::Vector3d w_WB = Eigen::Vector3d::Zero();            // rad/s, in W
  Eigen::VectorXd modes;                                     // q_k
  Eigen::VectorXd mode_rates;                                // dq_k/dt
};

enum class BodyStatus { kActive, kOutOfBounds, kNonFinite, kRemoved };
const char* ToString(BodyStatus s);

struct Body {
  int id = 0;                                // object id of the scene
  std::shared_ptr<const ObjectModel> model;  // shared by bodies with equal descriptions
  ObjectState state;
  BodyStatus status = BodyStatus::kActive;
  bool owned = true;
  // Derived from the state at the current step. A body that this world does not own (a
  // remote object, moved by SetState) gets its deformation field, its box and its vertices
  // only when a step's contact tests need them: its field and box once it is near an owned
  // body (World::ComputeLoads), its vertices once a pair with it is tested
  // (World::UpdateVertices). Until then world_vertices is stale and the box is a bound of the
  // rotated rest box grown by the displacement bound; R_WB is always current.
  Eigen::Matrix3d R_WB = Eigen::Matrix3d::Identity();
  DeformationField field;
  bool field_current = false;
  bool vertices_current = false;
  Eigen::Matrix3Xd world_vertices;         // 3 x V (m)
  Eigen::Vector3d box_min, box_max;        // world AABB of the vertices, or a bound of it (m)
  Eigen::Vector3d rest_center, rest_half;  // the rest vertices' AABB, B frame (m)
  double max_vertex_displacement = 0;      // max |u| over the vertices this step (m)
  // Loads at the current step (W frame; modal loads in modal coordinates).
  Eigen::Vector3d force = Eigen::Vector3d::Zero();
  Eigen::Vector3d torque = Eigen::Vector3d::Zero();
  Eigen::VectorXd modal_load;
  // The nodal loads (N, B frame) of contacts at material points other than the body's own
  // vertices, gathered during a load pass and projected onto the modes at its end (loads at
  // its vertices go straight to modal_load).
  Eigen::Matrix<double, 27, 3> nodal_load = Eigen::Matrix<double, 27, 3>::Zero();
  std::vector<DampedOscillatorStep> mode_steps;
  int contact_points = 0;  // this step
  // Measured compute time of this body in the last step (s, the stepping thread's CPU time):
  // its integration and vertex update, its floor contacts and its share of the pair tests (a
  // pair of two owned bodies splits its time, a pair with a remote body is this body's). The
  // load balancer's cost model: objects are weighed by what they cost, not counted. CPU time,
  // not wall time: a preemption or a CPU quota's throttling lands in whichever body is being
  // computed (physics/cost_timer.h); the machine's speed is the load estimator's speed factor,
  // apart from the work.
  double cost_s = 0;
};

struct StepStats {
  int candidate_pairs = 0;  // broadphase pairs tested
  int contact_pairs = 0;    // object-object pairs with at least one penetrating point
  int floor_contacts = 0;   // objects touching the floor
  int contact_points = 0;
  double dynamics_s = 0;   // integration and deformed-vertex update
  double collision_s = 0;  // broadphase, narrowphase, contact loads
  double constraints_s = 0;
  // The cost of the remote bodies (a node's view of its peers' objects), wall clock: the
  // broadphase (boxes and pairs of every body), the candidate pairs with a remote side (their
  // vertex updates and contact tests) against all the candidate pairs, and their counts.
  double broadphase_s = 0;
  double pairs_s = 0;
  double remote_pairs_s = 0;
  int remote_pairs = 0;
  int remote_vertex_updates = 0;
  // Remote bodies near an owned one (within the reach of the broadphase), of all the active
  // remote bodies: only these enter the broadphase and get their fields.
  int remote_near = 0;
  int remote_active = 0;
};

// Counts of numerical trouble (MuJoCo's warning counters), cumulative.
struct WorldWarnings {
  int64_t nonfinite_states = 0;
  int64_t out_of_bounds = 0;
  int64_t newton_failures = 0;
  int64_t stiffness_clamped = 0;
};

class World {
 public:
  // Throws SceneError (via ValidateScene) for an invalid scene.
  explicit World(const SceneConfig& scene);
  ~World();
  World(const World&) = delete;
  World& operator=(const World&) = delete;

  // One step: Predict() then Correct().
  void Step();
  // The two halves of a step, for nodes that exchange states in between: Predict() does the
  // first half kick and the drift of the owned bodies and advances step() (positions, modes
  // and half-step velocities are then those of the new step: what peers need); Correct()
  // computes the loads at the new configuration (after SetState of the remote bodies) and
  // does the second half kick.
  void Predict();
  void Correct();

  int64_t step() const { return step_; }
  // Sets the step counter (a node joining a running world starts at the world's step).
  void SetStep(int64_t step) { step_ = step; }
  double time() const { return static_cast<double>(step_) * scene_.dt; }
  double dt() const { return scene_.dt; }
  const SceneConfig& scene() const { return scene_; }

  int body_count() const { return static_cast<int>(bodies_.size()); }
  const Body& body(int index) const { return bodies_[index]; }
  int IndexOf(int object_id) const;  // -1 if unknown

  // Adds an object to the running world (an operator's add-object command); returns its
  // index. Throws SceneError or std::invalid_argument for an invalid one or a taken id.
  int AddBody(const ObjectConfig& object);

  // Ownership: only owned bodies are integrated and receive loads.
  void SetOwned(int index, bool owned);
  // Brings a body's world_vertices (and exact box) up to date with its state.
  void UpdateVertices(int index) { UpdateVertices(bodies_[index]); }
  // Replaces the state of a body (e.g. a remote body's latest received state) and
  // recomputes its derived quantities (a body not owned: its rotation now, the rest when a
  // step's contact tests need them, or on UpdateVertices, WorldPoint, InsideOutsideAt).
  void SetState(int index, const ObjectState& state);

  // An external force F (N, world frame) on body point r (B frame) for the steps up to and
  // including until_step (as by an operator's Command). Applied while the body is owned.
  void AddExternalForce(int index, const Eigen::Vector3d& F_W, const Eigen::Vector3d& r_B,
                        int64_t until_step);
  // Takes a body out of the world for good (Command): it no longer moves or collides.
  void RemoveBody(int index);

  int constraint_count() const { return static_cast<int>(constraints_.size()); }
  bool constraint_active(int i) const { return constraints_[i].active; }
  // Deletes constraint i (as by Command); returns false if it was already deleted.
  bool DeleteConstraint(int i);

  // Limits of the explicit treatment of springs (dimensionless k dt^2 / m_eff and
  // c dt / m_eff). Larger values are clamped and counted in warnings().stiffness_clamped.
  static constexpr double kMaxSpringNumber = 0.3;
  static constexpr double kMaxDampingNumber = 0.5;
  static constexpr double kMaxContactSpringNumber = 0.05;

  const StepStats& last_stats() const { return stats_; }
  // The broadphase's pairs of body indices at the last step's loads: every pair of boxes
  // (padded by half a sample spacing) that overlap, among the owned bodies and the remote ones
  // near them (two remote bodies are never paired). Where each object's neighbours are.
  const std::vector<std::pair<int, int>>& broadphase_pairs() const { return pairs_; }
  const WorldWarnings& warnings() const { return warnings_; }

  // Kinetic (translational, rotational, modal) + elastic modal + gravitational + constraint
  // potential energy (J) of the active bodies. Contact penalty energy is not included.
  double TotalEnergy() const;

  // World position of body point r (B frame, undeformed coordinates) including deformation.
  Eigen::Vector3d WorldPoint(int index, const Eigen::Vector3d& r) const;

  // Signed inside-outside test of world point X against body i (exact for the deformed
  // shape, eq. 2.11): returns G (< 1 inside, 1 on the surface) and, when wanted, the
  // material point and the world gradient of G. Returns +inf when the deformation could not
  // be inverted there.
  double InsideOutsideAt(int index, const Eigen::Vector3d& X, Eigen::Vector3d* r = nullptr,
                         Eigen::Vector3d* grad_W = nullptr) const;

 private:
  struct ExternalForce {
    int index;
    Eigen::Vector3d F_W, r_B;
    int64_t until_step;
  };
  std::vector<ExternalForce> external_;
  CostTimer cost_timer_;  // the bodies' cost_s

  struct Constraint {
    ConstraintConfig config;
    int a = -1, b = -1;
    bool active = true;
    double damping = 0;
  };

  Body MakeBody(const ObjectConfig& o);
  void UpdateDerived(Body& b);
  void ClearLoads(Body& b);
  // The field of the body's modes and, for a body not owned, its box (the bound above).
  void EnsureField(Body& b);
  void UpdateVertices(Body& b);
  // The owned bodies' broadphase boxes on a grid (near_*), and whether a body not owned may
  // have a box that overlaps one of them: a box that holds the one EnsureField would give it
  // (its turned rest box grown by ObjectModel::DisplacementBound, not by the field's bound)
  // against the grid's cells. Never false for a body whose broadphase box overlaps an owned
  // body's; the bodies it is false for stay out of the broadphase and keep a stale field.
  void MarkOwnedRegion();
  bool NearOwned(const Body& b) const;
  void ComputeLoads();
  void ApplyLoad(Body& b, const Eigen::Vector3d& X, const Eigen::Vector3d& F,
                 const Eigen::Matrix3Xd& W);
  void CollidePair(int ia, int ib);
  void CollideOneWay(int ia, int ib, bool* touching);
  void FloorContacts(int i);
  void ConstraintLoads();
  double PointStiffness(const Body& sampled, const Body* other, double m_eff);
  // A penetrating sample of one contact patch, before friction.
  struct ContactPoint {
    Eigen::Vector3d X, n, rel, r_other;
    int vertex;
    double fn;
  };
  // Applies the normal and friction forces of one patch (sampled body a against b, or the
  // floor when b is null). Friction is regularised Coulomb; its slip velocity grows with the
  // patch's total normal force so that the viscous branch stays within the explicit limit.
  void ApplyPatch(Body& a, Body* b, double inverse_mass);
  std::vector<ContactPoint> patch_;
  // Scratch of the step, kept to avoid allocations: the state before a drift, the vertex
  // displacements of one body (3V, by axis).
  ObjectState previous_state_;
  Eigen::VectorXd vertex_scratch_;

  SceneConfig scene_;
  std::unordered_map<int, int> index_of_;  // object id -> body index
  std::vector<std::shared_ptr<const ObjectModel>>
      models_;  // shared by bodies with equal descriptions
  std::vector<Body> bodies_;
  std::vector<Constraint> constraints_;
  std::unique_ptr<Broadphase> broadphase_;
  std::vector<std::pair<int, int>> pairs_;
  // The owned region (MarkOwnedRegion): cells of near_cell_ m from near_origin_, near_dims_
  // per axis, near_marked_ per cell (x fastest); none marked where nothing is owned.
  Eigen::Vector3d near_origin_ = Eigen::Vector3d::Zero(), near_lo_, near_hi_;
  Eigen::Vector3i near_dims_ = Eigen::Vector3i::Zero();
  double near_cell_ = 1;
  std::vector<char> near_marked_;
  std::vector<char> in_broadphase_;  // per body, as last given to the broadphase
  int64_t step_ = 0;
  double predict_s_ = 0;
  StepStats stats_;
  WorldWarnings warnings_;
};

}  // namespace dsim
