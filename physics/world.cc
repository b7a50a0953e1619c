#include "physics/world.h"

#include <Eigen/Dense>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

#include "common/check.h"
#include "physics/broadphase.h"

namespace dsim {
namespace {

using Clock = std::chrono::steady_clock;

double Seconds(Clock::time_point a, Clock::time_point b) {
  return std::chrono::duration<double>(b - a).count();
}

bool SameModel(const ObjectDescription& a, const ObjectDescription& b) {
  return a.shape.size == b.shape.size && a.shape.e1 == b.shape.e1 && a.shape.e2 == b.shape.e2 &&
         a.material.density == b.material.density &&
         a.material.youngs_modulus == b.material.youngs_modulus &&
         a.material.poisson_ratio == b.material.poisson_ratio &&
         a.material.rayleigh_alpha == b.material.rayleigh_alpha &&
         a.material.rayleigh_beta == b.material.rayleigh_beta && a.modes == b.modes &&
         a.mesh_vertices == b.mesh_vertices && a.spike_count == b.spike_count &&
         a.spike_height == b.spike_height;
}

Eigen::Quaterniond ExpMap(const Eigen::Vector3d& rotation_vector) {
  const double angle = rotation_vector.norm();
  if (angle < 1e-300) return Eigen::Quaterniond::Identity();
  return Eigen::Quaterniond(Eigen::AngleAxisd(angle, rotation_vector / angle));
}

bool StateFinite(const ObjectState& s) {
  return s.p_WB.allFinite() && s.q_WB.coeffs().allFinite() && s.v_WB.allFinite() &&
         s.w_WB.allFinite() && s.modes.allFinite() && s.mode_rates.allFinite();
}

// Angular velocity in W from angular momentum L_W at rotation R (principal inertia I).
Eigen::Vector3d OmegaFromMomentum(const Eigen::Matrix3d& R, const Eigen::Vector3d& I,
                                  const Eigen::Vector3d& L) {
  return R * (R.transpose() * L).cwiseQuotient(I);
}

Eigen::Vector3d MomentumFromOmega(const Eigen::Matrix3d& R, const Eigen::Vector3d& I,
                                  const Eigen::Vector3d& w) {
  return R * (R.transpose() * w).cwiseProduct(I);
}

}  // namespace

const char* ToString(BodyStatus s) {
  switch (s) {
    case BodyStatus::kActive:
      return "active";
    case BodyStatus::kOutOfBounds:
      return "out_of_bounds";
    case BodyStatus::kNonFinite:
      return "non_finite";
    case BodyStatus::kRemoved:
      return "removed";
  }
  return "unknown";
}

World::World(const SceneConfig& scene) : scene_(scene) {
  ValidateScene(scene_);
  bodies_.reserve(scene_.objects.size());
  for (const auto& o : scene_.objects) {
    index_of_[o.description.id] = static_cast<int>(bodies_.size());
    bodies_.push_back(MakeBody(o));
  }
  for (const auto& c : scene_.constraints) {
    Constraint k;
    k.config = c;
    k.a = IndexOf(c.a);
    k.b = c.type == ConstraintType::kPointToPoint ? IndexOf(c.b) : -1;
    DSIM_DEMAND(k.a >= 0 && (c.type == ConstraintType::kPointPosition || k.b >= 0));
    // Effective mass of the constraint's relative motion (both points' compliances).
    double inv_m =
        bodies_[k.a].model->fixed() ? 0.0 : bodies_[k.a].model->PointInverseMass(c.point_a);
    if (k.b >= 0 && !bodies_[k.b].model->fixed())
      inv_m += bodies_[k.b].model->PointInverseMass(c.point_b);
    if (inv_m <= 0) inv_m = 1e-300;
    const double m_eff = 1.0 / inv_m;
    // Explicit stability (velocity Verlet with the spring and dashpot evaluated at the step
    // ends): k dt^2 / m_eff <= kMaxSpringNumber, c dt / m_eff <= kMaxDampingNumber.
    const double h = scene_.dt;
    const double k_max = kMaxSpringNumber * m_eff / (h * h);
    if (k.config.stiffness > k_max) {
      k.config.stiffness = k_max;
      ++warnings_.stiffness_clamped;
    }
    k.damping =
        c.damping >= 0 ? c.damping : c.damping_ratio * 2.0 * std::sqrt(k.config.stiffness * m_eff);
    const double c_max = kMaxDampingNumber * m_eff / h;
    if (k.damping > c_max) {
      k.damping = c_max;
      ++warnings_.stiffness_clamped;
    }
    constraints_.push_back(k);
  }
  broadphase_ = std::make_unique<Broadphase>(body_count());
  in_broadphase_.assign(bodies_.size(), 1);
  for (auto& b : bodies_) UpdateDerived(b);
  ComputeLoads();
}

// A body at the object's initial state, sharing the model of a body with an equal description.
Body World::MakeBody(const ObjectConfig& o) {
  std::shared_ptr<const ObjectModel> model;
  for (const auto& m : models_) {
    if (SameModel(m->description(), o.description)) model = m;
  }
  if (!model) {
    model = std::make_shared<const ObjectModel>(o.description);
    models_.push_back(model);
  }
  Body b;
  b.id = o.description.id;
  b.model = model;
  b.state.p_WB = o.position;
  b.state.q_WB = o.orientation.normalized();
  b.state.v_WB = o.velocity;
  b.state.w_WB = o.angular_velocity;
  const int m = model->mode_count();
  b.state.modes = Eigen::VectorXd::Zero(m);
  b.state.mode_rates = Eigen::VectorXd::Zero(m);
  b.modal_load = Eigen::VectorXd::Zero(m);
  for (int k = 0; k < m; ++k) {
    b.mode_steps.emplace_back(model->omega()(k), model->modal_damping()(k), scene_.dt);
  }
  if (o.description.fixed) {
    b.state.v_WB.setZero();
    b.state.w_WB.setZero();
  }
  const Eigen::Vector3d lo = model->rest_vertices().rowwise().minCoeff(),
                        hi = model->rest_vertices().rowwise().maxCoeff();
  b.rest_center = 0.5 * (lo + hi);
  b.rest_half = 0.5 * (hi - lo);
  return b;
}

int World::AddBody(const ObjectConfig& o) {
  DSIM_THROW_UNLESS(o.description.id >= 1,
                    "object ids are >= 1, got " + std::to_string(o.description.id));
  DSIM_THROW_UNLESS(IndexOf(o.description.id) < 0,
                    "object " + std::to_string(o.description.id) + " exists already");
  SceneConfig one = scene_;
  one.objects = {o};
  one.constraints.clear();
  one.sensors.clear();
  ValidateScene(one);  // the object's own checks (description, finite state, inside the bounds)
  const int i = body_count();
  index_of_[o.description.id] = i;
  bodies_.push_back(MakeBody(o));
  scene_.objects.push_back(o);
  broadphase_->Add();
  in_broadphase_.push_back(1);
  UpdateDerived(bodies_.back());
  return i;
}

World::~World() = default;

int World::IndexOf(int object_id) const {
  const auto it = index_of_.find(object_id);
  return it == index_of_.end() ? -1 : it->second;
}

void World::SetState(int index, const ObjectState& state) {
  Body& b = bodies_[index];
  DSIM_DEMAND(state.modes.size() == b.model->mode_count() &&
              state.mode_rates.size() == b.model->mode_count());
  b.state = state;
  b.state.q_WB.normalize();
  if (b.owned) {
    UpdateDerived(b);
    return;
  }
  b.R_WB = b.state.q_WB.toRotationMatrix();
  b.field_current = false;
  b.vertices_current = false;
}

void World::AddExternalForce(int index, const Eigen::Vector3d& F_W, const Eigen::Vector3d& r_B,
                             int64_t until_step) {
  DSIM_THROW_UNLESS(index >= 0 && index < body_count(),
                    "unknown body index " + std::to_string(index));
  DSIM_THROW_UNLESS(F_W.allFinite() && r_B.allFinite(), "external force and point must be finite");
  external_.push_back({index, F_W, r_B, until_step});
}

void World::RemoveBody(int index) {
  DSIM_THROW_UNLESS(index >= 0 && index < body_count(),
                    "unknown body index " + std::to_string(index));
  bodies_[index].status = BodyStatus::kRemoved;
  bodies_[index].state.v_WB.setZero();
  bodies_[index].state.w_WB.setZero();
}

bool World::DeleteConstraint(int i) {
  DSIM_THROW_UNLESS(i >= 0 && i < constraint_count(), "unknown constraint " + std::to_string(i) +
                                                          "; constraints are 0.." +
                                                          std::to_string(constraint_count() - 1));
  if (!constraints_[i].active) return false;
  constraints_[i].active = false;
  return true;
}

void World::SetOwned(int index, bool owned) {
  Body& b = bodies_[index];
  b.owned = owned;
  if (!owned) ClearLoads(b);
  UpdateDerived(b);
}

void World::ClearLoads(Body& b) {
  b.force.setZero();
  b.torque.setZero();
  b.modal_load.setZero();
  b.nodal_load.setZero();
  b.contact_points = 0;
}

void World::UpdateDerived(Body& b) {
  b.R_WB = b.state.q_WB.toRotationMatrix();
  b.field_current = false;
  b.vertices_current = false;
  EnsureField(b);
  if (b.owned) UpdateVertices(b);
}

void World::EnsureField(Body& b) {
  if (b.field_current) return;
  b.model->ComputeField(b.state.modes, &b.field);
  b.field_current = true;
  if (b.owned) return;  // its box is its vertices' (UpdateVertices)
  const Eigen::Vector3d c = b.R_WB * b.rest_center + b.state.p_WB;
  const Eigen::Vector3d h =
      b.R_WB.cwiseAbs() * b.rest_half +
      Eigen::Vector3d::Constant(b.field.zero ? 0.0 : b.field.displacement_bound);
  b.box_min = c - h;
  b.box_max = c + h;
  b.max_vertex_displacement = b.field.zero ? 0.0 : b.field.displacement_bound;
}

void World::MarkOwnedRegion() {
  near_marked_.clear();
  near_dims_.setZero();
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
  Eigen::Vector3d hi = -lo;
  double cell = 0;
  for (const Body& b : bodies_) {
    if (!b.owned || b.status != BodyStatus::kActive) continue;
    const double pad = 0.5 * b.model->sample_spacing();
    const Eigen::Vector3d bl = b.box_min.array() - pad, bh = b.box_max.array() + pad;
    if (!bl.allFinite() || !bh.allFinite()) continue;
    lo = lo.cwiseMin(bl);
    hi = hi.cwiseMax(bh);
    cell = std::max(cell, (bh - bl).maxCoeff());
  }
  if (!(cell > 0)) return;  // nothing owned: nothing near
  // Cells half as large as the largest owned box (each box marks at most 3 per axis), at
  // most 2^20 of them.
  cell *= 0.5;
  Eigen::Vector3i dims;
  for (;;) {
    const Eigen::Vector3d n = ((hi - lo) / cell).array().floor() + 1.0;
    if (n.prod() <= double(1 << 20)) {
      dims = n.cast<int>();
      break;
    }
    cell *= 2;
  }
  near_origin_ = lo;
  near_lo_ = lo;
  near_hi_ = hi;
  near_cell_ = cell;
  near_dims_ = dims;
  near_marked_.assign(static_cast<size_t>(dims.prod()), 0);
  for (const Body& b : bodies_) {
    if (!b.owned || b.status != BodyStatus::kActive) continue;
    const double pad = 0.5 * b.model->sample_spacing();
    const Eigen::Vector3d bl = b.box_min.array() - pad, bh = b.box_max.array() + pad;
    if (!bl.allFinite() || !bh.allFinite()) continue;
    Eigen::Vector3i c0, c1;
    for (int a = 0; a < 3; ++a) {
      c0(a) = std::clamp(static_cast<int>(std::floor((bl(a) - lo(a)) / cell)), 0, dims(a) - 1);
      c1(a) = std::clamp(static_cast<int>(std::floor((bh(a) - lo(a)) / cell)), 0, dims(a) - 1);
    }
    for (int z = c0.z(); z <= c1.z(); ++z)
      for (int y = c0.y(); y <= c1.y(); ++y)
        for (int x = c0.x(); x <= c1.x(); ++x)
          near_marked_[static_cast<size_t>((z * dims.y() + y) * dims.x() + x)] = 1;
  }
}

bool World::NearOwned(const Body& b) const {
  if (near_marked_.empty()) return false;
  const Eigen::Vector3d& p = b.state.p_WB;
  if (!p.allFinite() || !b.state.modes.allFinite()) return true;  // as before: the broadphase's
  // EnsureField's box with the displacement's bound in place of the field's (which it holds),
  // padded as for the broadphase.
  const Eigen::Vector3d c = b.R_WB * b.rest_center + p;
  const Eigen::Vector3d h =
      (b.R_WB.cwiseAbs() * b.rest_half).array() +
      (b.model->DisplacementBound(b.state.modes) + 0.5 * b.model->sample_spacing());
  const Eigen::Vector3d cl = c - h, ch = c + h;
  if ((ch.array() < near_lo_.array()).any() || (cl.array() > near_hi_.array()).any()) return false;
  Eigen::Vector3i c0, c1;
  for (int a = 0; a < 3; ++a) {
    c0(a) = std::clamp(static_cast<int>(std::floor((cl(a) - near_origin_(a)) / near_cell_)), 0,
                       near_dims_(a) - 1);
    c1(a) = std::clamp(static_cast<int>(std::floor((ch(a) - near_origin_(a)) / near_cell_)), 0,
                       near_dims_(a) - 1);
  }
  for (int z = c0.z(); z <= c1.z(); ++z)
    for (int y = c0.y(); y <= c1.y(); ++y)
      for (int x = c0.x(); x <= c1.x(); ++x)
        if (near_marked_[static_cast<size_t>((z * near_dims_.y() + y) * near_dims_.x() + x)])
          return true;
  return false;
}

void World::UpdateVertices(Body& b) {
  if (b.vertices_current) return;
  EnsureField(b);
  const ObjectModel& m = *b.model;
  b.vertices_current = true;
  const int V = m.vertex_count();
  const bool deformed = !b.field.zero;
  b.max_vertex_displacement = deformed ? b.field.displacement_bound : 0.0;
  // By axis, all vertices at once: X_i = R_i0 r_x + R_i1 r_y + R_i2 r_z + p_i with r the
  // deformed rest vertex, summed in the order of R * r + p.
  const auto& rest = m.rest_vertices_by_axis();
  if (deformed) {
    vertex_scratch_.noalias() = m.vertex_modes_by_axis() * b.state.modes;
  } else {
    vertex_scratch_.setZero(3 * V);
  }
  const double *rx = rest.col(0).data(), *ry = rest.col(1).data(), *rz = rest.col(2).data();
  const double *dx = vertex_scratch_.data(), *dy = dx + V, *dz = dy + V;
  // Locals, so that the stores below cannot alias them.
  const Eigen::Matrix3d R = b.R_WB;
  const Eigen::Vector3d p = b.state.p_WB;
  b.world_vertices.resize(3, V);
  double* out = b.world_vertices.data();
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
  Eigen::Vector3d hi = -lo;
  for (int v = 0; v < V; ++v) {
    const double x = rx[v] + dx[v], y = ry[v] + dy[v], z = rz[v] + dz[v];
    const Eigen::Vector3d X(R(0, 0) * x + R(0, 1) * y + R(0, 2) * z + p(0),
                            R(1, 0) * x + R(1, 1) * y + R(1, 2) * z + p(1),
                            R(2, 0) * x + R(2, 1) * y + R(2, 2) * z + p(2));
    out[3 * v] = X(0);
    out[3 * v + 1] = X(1);
    out[3 * v + 2] = X(2);
    lo = lo.cwiseMin(X);
    hi = hi.cwiseMax(X);
  }
  b.box_min = lo;
  b.box_max = hi;
}

Eigen::Vector3d World::WorldPoint(int index, const Eigen::Vector3d& r) const {
  const Body& b = bodies_[index];
  if (!b.field_current) {  // a remote body the step has not needed yet
    DeformationField f;
    b.model->ComputeField(b.state.modes, &f);
    return b.R_WB * (r + b.model->Displacement(f, r)) + b.state.p_WB;
  }
  return b.R_WB * (r + b.model->Displacement(b.field, r)) + b.state.p_WB;
}

double World::InsideOutsideAt(int index, const Eigen::Vector3d& X, Eigen::Vector3d* r_out,
                              Eigen::Vector3d* grad_W) const {
  const Body& b = bodies_[index];
  const Eigen::Vector3d p = b.R_WB.transpose() * (X - b.state.p_WB);
  Eigen::Vector3d r;
  Eigen::Matrix3d J;
  DeformationField fresh;  // a remote body the step has not needed yet
  if (!b.field_current) b.model->ComputeField(b.state.modes, &fresh);
  if (!b.model->InvertDeformation(b.field_current ? b.field : fresh, p, &r, &J)) {
    return std::numeric_limits<double>::infinity();
  }
  Eigen::Vector3d g;
  const double G = RadialInsideOutside(b.model->shape(), r, &g);
  if (r_out) *r_out = r;
  if (grad_W) *grad_W = b.R_WB * (J.transpose().partialPivLu().solve(g));
  return G;
}

void World::Step() {
  Predict();
  Correct();
}

void World::Predict() {
  const double h = scene_.dt;
  const double linear_decay = std::exp(-0.5 * h * scene_.drag.linear);
  const double angular_decay = std::exp(-0.5 * h * scene_.drag.angular);
  const auto t0 = Clock::now();
  // A body's time runs from the end of the previous one, the skipped bodies' test included.
  cost_timer_.Reset(bodies_.size());
  cost_timer_.Start();
  for (auto& b : bodies_) {
    if (!b.owned || b.model->fixed() || b.status != BodyStatus::kActive) continue;
    const ObjectModel& m = *b.model;
    ObjectState& previous = previous_state_;  // reused: no allocation per body and step
    previous = b.state;
    ObjectState& s = b.state;
    const Eigen::Vector3d& I = m.principal_inertia();
    // Half kick with the loads of the current configuration.
    s.v_WB = linear_decay * s.v_WB + (b.force / m.mass() + scene_.gravity) * (0.5 * h);
    Eigen::Vector3d L = angular_decay * MomentumFromOmega(b.R_WB, I, s.w_WB) + b.torque * (0.5 * h);
    // Drift. Rotation: implicit midpoint on the torque-free flow with L_W held.
    s.p_WB += s.v_WB * h;
    Eigen::Vector3d w = OmegaFromMomentum(b.R_WB, I, L);
    for (int it = 0; it < 3; ++it) {
      const Eigen::Quaterniond q_mid = ExpMap(w * (0.5 * h)) * s.q_WB;
      w = OmegaFromMomentum(q_mid.toRotationMatrix(), I, L);
    }
    s.q_WB = (ExpMap(w * h) * s.q_WB).normalized();
    s.w_WB = OmegaFromMomentum(s.q_WB.toRotationMatrix(), I, L);
    for (int k = 0; k < m.mode_count(); ++k) {
      b.mode_steps[k].Advance(b.modal_load(k), &s.modes(k), &s.mode_rates(k));
    }
    if (!StateFinite(s)) {
      b.state = previous;
      b.state.v_WB.setZero();
      b.state.w_WB.setZero();
      b.state.mode_rates.setZero();
      b.status = BodyStatus::kNonFinite;
      ++warnings_.nonfinite_states;
    } else if (scene_.has_bounds && ((s.p_WB.array() < scene_.bounds_min.array()).any() ||
                                     (s.p_WB.array() > scene_.bounds_max.array()).any())) {
      b.status = BodyStatus::kOutOfBounds;
      ++warnings_.out_of_bounds;
    }
    UpdateDerived(b);
    cost_timer_.Item(static_cast<int>(&b - bodies_.data()), 1.0);
  }
  cost_timer_.Finish();
  for (size_t i = 0; i < bodies_.size(); ++i)
    bodies_[i].cost_s = cost_timer_.cost_s(static_cast<int>(i));
  ++step_;
  predict_s_ = Seconds(t0, Clock::now());
}

void World::Correct() {
  const double h = scene_.dt;
  const double linear_decay = std::exp(-0.5 * h * scene_.drag.linear);
  const double angular_decay = std::exp(-0.5 * h * scene_.drag.angular);
  ComputeLoads();
  const auto t2 = Clock::now();
  for (auto& b : bodies_) {
    if (!b.owned || b.model->fixed() || b.status != BodyStatus::kActive) continue;
    const ObjectModel& m = *b.model;
    b.state.v_WB = linear_decay * b.state.v_WB + (b.force / m.mass() + scene_.gravity) * (0.5 * h);
    const Eigen::Vector3d L =
        angular_decay * MomentumFromOmega(b.R_WB, m.principal_inertia(), b.state.w_WB) +
        b.torque * (0.5 * h);
    b.state.w_WB = OmegaFromMomentum(b.R_WB, m.principal_inertia(), L);
    if (!StateFinite(b.state)) {
      b.state.v_WB.setZero();
      b.state.w_WB.setZero();
      b.state.mode_rates.setZero();
      b.status = BodyStatus::kNonFinite;
      ++warnings_.nonfinite_states;
    }
  }
  stats_.dynamics_s = predict_s_ + Seconds(t2, Clock::now());
}

void World::ApplyLoad(Body& b, const Eigen::Vector3d& X, const Eigen::Vector3d& F,
                      const Eigen::Matrix3Xd& W) {
  b.force += F;
  b.torque += (X - b.state.p_WB).cross(F);
  if (W.cols() > 0) b.modal_load.noalias() += W.transpose() * (b.R_WB.transpose() * F);
}

double World::PointStiffness(const Body& sampled, const Body* other, double m_eff) {
  const double Ea = sampled.model->description().material.youngs_modulus;
  double E = Ea;
  if (other) {
    const double Eb = other->model->description().material.youngs_modulus;
    E = Ea * Eb / (Ea + Eb);
  }
  double k = scene_.contact.stiffness_scale * E * sampled.model->sample_spacing();
  // Stability of the explicit contact load, per point (many points may act at once).
  const double k_max = kMaxContactSpringNumber * m_eff / (scene_.dt * scene_.dt);
  if (k > k_max) {
    k = k_max;
    ++warnings_.stiffness_clamped;
  }
  return k;
}

// Whether every point of A is farther from B's centre than any point inside B: CollideOneWay's
// first test, shared so that a pair can be skipped before its vertices are computed.
static bool OutOfReach(const Body& A, const Body& B) {
  const double R = B.model->implicit_radius() + B.field.displacement_bound + 1e-9;
  return (A.state.p_WB - B.state.p_WB).norm() >
         R + A.model->bounding_radius() + A.max_vertex_displacement;
}

void World::CollideOneWay(int ia, int ib, bool* touching) {
  Body& A = bodies_[ia];
  Body& B = bodies_[ib];
  const ObjectModel& mA = *A.model;
  const ObjectModel& mB = *B.model;
  const bool a_moves = !mA.fixed(), b_moves = !mB.fixed();
  const double m_eff = a_moves && b_moves ? mA.mass() * mB.mass() / (mA.mass() + mB.mass())
                                          : (a_moves ? mA.mass() : mB.mass());
  double k = -1, c = 0;
  const auto& cc = scene_.contact;
  patch_.clear();
  const double slack = 0.5 * mB.sample_spacing() + 1e-9;
  const Eigen::Vector3d lo = B.box_min.array() - slack, hi = B.box_max.array() + slack;
  const Eigen::Vector3d& a = mB.shape().size;
  // |r - r0| <= reject for the exact material point r of the affine estimate r0, so
  // G(r) >= G(r0) - L reject: most candidates are rejected without Newton iterations.
  const double reject = B.field.affine_inverse.norm() * B.field.nonaffine_bound + 1e-9;
  const double G_margin = 1.0 + RadialInsideOutsideLipschitz(mB.shape()) * reject;
  // Every point inside B is within R of B's centre.
  const double R = mB.implicit_radius() + B.field.displacement_bound + 1e-9;
  const double R2 = R * R;
  if (OutOfReach(A, B)) return;
  // The same bound on F = G^(2/e1), which costs one power less per sample.
  const double e1 = mB.shape().e1;
  const double F_margin = e1 == 1.0 ? G_margin * G_margin : std::pow(G_margin, 2.0 / e1);
  for (const VertexCluster& cluster : mA.clusters()) {
    // Whole cluster outside B's box? Sphere (rest sphere moved rigidly, grown by the largest
    // vertex displacement) against the box.
    const Eigen::Vector3d center = A.R_WB * cluster.center + A.state.p_WB;
    const double rad = cluster.radius + A.max_vertex_displacement;
    const Eigen::Vector3d gap = (lo - center).cwiseMax(center - hi).cwiseMax(0.0);
    if (gap.squaredNorm() > rad * rad) continue;
    if ((center - B.state.p_WB).norm() > rad + R) continue;
    for (const int v : cluster.vertices) {
      const Eigen::Vector3d X = A.world_vertices.col(v);
      const Eigen::Vector3d d = X - B.state.p_WB;
      if (d.squaredNorm() > R2) continue;
      if ((X.array() < lo.array()).any() || (X.array() > hi.array()).any()) continue;
      const Eigen::Vector3d p = B.R_WB.transpose() * d;
      const Eigen::Vector3d r0 =
          B.field.zero ? p : Eigen::Vector3d(B.field.affine_inverse * (p - B.field.offset));
      if ((r0.cwiseAbs().array() > a.array() + reject).any()) continue;
      Eigen::Vector3d r = r0;
      Eigen::Matrix3d J = Eigen::Matrix3d::Identity();
      if (!B.field.zero && InsideOutside(mB.shape(), r0) >= F_margin) continue;
      if (!B.field.zero && !mB.InvertDeformation(B.field, p, &r, &J)) {
        ++warnings_.newton_failures;
        continue;
      }
      Eigen::Vector3d g;
      const double G = RadialInsideOutside(mB.shape(), r, &g);
      if (G >= 1.0) continue;
      Eigen::Vector3d grad =
          B.R_WB * (B.field.zero ? g : Eigen::Vector3d(J.transpose().inverse() * g));
      const double gn = grad.norm();
      if (!(gn > 0)) continue;
      const Eigen::Vector3d n = grad / gn;
      const double depth = std::min((1.0 - G) / gn, a.minCoeff());
      if (k < 0) {
        k = PointStiffness(A, &B, m_eff);
        c = cc.damping_ratio * std::sqrt(k * m_eff);
      }
      // Relative velocity at X of the two rigid motions. The modal rates are left out: they
      // are not part of the shared state (ModalState), so a node computes the same contact
      // force for a pair whether the other object is its own or a peer's.
      const Eigen::Vector3d vA = A.state.v_WB + A.state.w_WB.cross(X - A.state.p_WB);
      const Eigen::Vector3d vB = B.state.v_WB + B.state.w_WB.cross(X - B.state.p_WB);
      const Eigen::Vector3d rel = vA - vB;
      const double fn = std::max(0.0, k * depth - c * rel.dot(n));
      patch_.push_back({X, n, rel, r, v, fn});
    }
  }
  if (patch_.empty()) return;
  *touching = true;
  const double inv_m =
      (a_moves ? mA.surface_inverse_mass() : 0.0) + (b_moves ? mB.surface_inverse_mass() : 0.0);
  ApplyPatch(A, &B, inv_m);
}

void World::ApplyPatch(Body& A, Body* B, double inverse_mass) {
  const auto& cc = scene_.contact;
  double total_fn = 0;
  for (const auto& p : patch_) total_fn += p.fn;
  // Viscous coefficient of the sliding branch: friction * total_fn / slip; keep
  // coefficient * dt * inverse_mass <= kMaxDampingNumber.
  const double slip = std::max(
      cc.slip_velocity, cc.friction * total_fn * scene_.dt * inverse_mass / kMaxDampingNumber);
  const ObjectModel& mA = *A.model;
  for (const auto& p : patch_) {
    const Eigen::Vector3d vt = p.rel - p.rel.dot(p.n) * p.n;
    const Eigen::Vector3d F = p.fn * p.n - (cc.friction * p.fn / std::max(vt.norm(), slip)) * vt;
    ++stats_.contact_points;
    if (A.owned) {
      ++A.contact_points;
      A.force += F;
      A.torque += (p.X - A.state.p_WB).cross(F);
      if (mA.mode_count() > 0)
        mA.ScatterAtVertexModal(p.vertex, A.R_WB.transpose() * F, &A.modal_load);
    }
    if (B && B->owned) {
      ++B->contact_points;
      B->force -= F;
      B->torque -= (p.X - B->state.p_WB).cross(F);
      if (B->model->mode_count() > 0)
        B->model->Scatter(p.r_other, -(B->R_WB.transpose() * F), &B->nodal_load);
    }
  }
  patch_.clear();
}

void World::CollidePair(int ia, int ib) {
  bool touching = false;
  CollideOneWay(ia, ib, &touching);
  CollideOneWay(ib, ia, &touching);
  if (touching) ++stats_.contact_pairs;
}

void World::FloorContacts(int i) {
  Body& A = bodies_[i];
  const ObjectModel& m = *A.model;
  if (A.box_min.z() >= scene_.floor_height) return;
  const auto& cc = scene_.contact;
  const double k = PointStiffness(A, nullptr, m.mass());
  const double c = cc.damping_ratio * std::sqrt(k * m.mass());
  const Eigen::Vector3d n(0, 0, 1);
  patch_.clear();
  for (const VertexCluster& cluster : m.clusters()) {
    const double center_z = A.R_WB.row(2).dot(cluster.center) + A.state.p_WB.z();
    if (center_z - cluster.radius - A.max_vertex_displacement > scene_.floor_height) continue;
    for (const int v : cluster.vertices) {
      const Eigen::Vector3d X = A.world_vertices.col(v);
      const double depth = scene_.floor_height - X.z();
      if (depth <= 0) continue;
      Eigen::Vector3d vel = A.state.v_WB + A.state.w_WB.cross(X - A.state.p_WB);
      if (m.mode_count() > 0) vel += A.R_WB * m.VertexModalVelocity(v, A.state.mode_rates);
      const double fn = std::max(0.0, k * depth - c * vel.dot(n));
      patch_.push_back({X, n, vel, Eigen::Vector3d::Zero(), v, fn});
    }
  }
  if (patch_.empty()) return;
  ++stats_.floor_contacts;
  ApplyPatch(A, nullptr, m.surface_inverse_mass());
}

void World::ConstraintLoads() {
  Eigen::Matrix3Xd Wa, Wb;
  for (auto& k : constraints_) {
    if (k.active && k.config.delete_at_step >= 0 && step_ >= k.config.delete_at_step)
      k.active = false;
    if (!k.active) continue;
    Body& A = bodies_[k.a];
    if (A.status != BodyStatus::kActive) continue;
    EnsureField(A);
    if (k.b >= 0) EnsureField(bodies_[k.b]);
    const Eigen::Vector3d Xa = WorldPoint(k.a, k.config.point_a);
    // Gap rate from the rigid motions only (the modal rates are not shared between nodes).
    const Eigen::Vector3d va = A.state.v_WB + A.state.w_WB.cross(Xa - A.state.p_WB);
    Eigen::Vector3d gap, rate;
    Eigen::Vector3d Xb;
    if (k.b < 0) {
      gap = Xa - k.config.target;
      rate = va;
    } else {
      if (bodies_[k.b].status != BodyStatus::kActive) continue;
      Xb = WorldPoint(k.b, k.config.point_b);
      gap = Xa - Xb;
      const Body& B = bodies_[k.b];
      rate = va - (B.state.v_WB + B.state.w_WB.cross(Xb - B.state.p_WB));
    }
    const Eigen::Vector3d F = -k.config.stiffness * gap - k.damping * rate;
    if (A.owned && !A.model->fixed()) {
      A.model->ModeMatrixAt(k.config.point_a, &Wa);
      ApplyLoad(A, Xa, F, Wa);
    }
    if (k.b >= 0) {
      Body& B = bodies_[k.b];
      if (B.owned && !B.model->fixed()) {
        B.model->ModeMatrixAt(k.config.point_b, &Wb);
        ApplyLoad(B, Xb, -F, Wb);
      }
    }
  }
}

void World::ComputeLoads() {
  const auto t0 = Clock::now();
  stats_.candidate_pairs = stats_.contact_pairs = stats_.floor_contacts = stats_.contact_points = 0;
  stats_.remote_pairs = stats_.remote_vertex_updates = 0;
  stats_.pairs_s = stats_.remote_pairs_s = 0;
  // Only owned bodies are loaded (ApplyPatch, the constraints and the external forces skip the
  // others), and a body's loads are cleared when it stops being owned: a remote body's stay
  // zero, and a node pays for clearing its own bodies only, not the whole world's.
  for (auto& b : bodies_) {
    if (b.owned) ClearLoads(b);
  }
  // A remote body enters the broadphase only near an owned one (NearOwned): the pairs of two
  // remote bodies are not tested, and one far from every owned body has no pairs to test.
  if (std::any_of(bodies_.begin(), bodies_.end(), [](const Body& b) { return !b.owned; }))
    MarkOwnedRegion();
  stats_.remote_near = stats_.remote_active = 0;
  for (int i = 0; i < body_count(); ++i) {
    Body& b = bodies_[i];
    bool in = true;
    if (!b.owned) {
      const bool active = b.status == BodyStatus::kActive;
      stats_.remote_active += active;
      in = active && NearOwned(b);
      if (in) {
        ++stats_.remote_near;
        EnsureField(b);
      }
    }
    if (in_broadphase_[i] != in) {
      broadphase_->SetActive(i, in);
      in_broadphase_[i] = in;
    }
    if (!in) continue;
    const double pad = 0.5 * b.model->sample_spacing();
    broadphase_->SetBox(i, b.box_min.array() - pad, b.box_max.array() + pad);
  }
  broadphase_->Pairs(&pairs_);
  stats_.broadphase_s = Seconds(t0, Clock::now());
  // A pair's time runs from the end of the previous one (CostTimer: the CPU time of the
  // pairs' and the floor contacts' computation, read per group).
  cost_timer_.Start();
  for (const auto& [i, j] : pairs_) {
    const Body& a = bodies_[i];
    const Body& b = bodies_[j];
    if (a.status != BodyStatus::kActive || b.status != BodyStatus::kActive) continue;
    if (a.model->fixed() && b.model->fixed()) continue;
    if (!a.owned && !b.owned) continue;
    ++stats_.candidate_pairs;
    const bool remote = !a.owned || !b.owned;
    // A pair whose centres are out of reach both ways has nothing to test (CollideOneWay would
    // return at once): a remote body's vertices are not computed for it.
    if (remote && OutOfReach(a, b) && OutOfReach(b, a)) {
      const double share = a.owned && b.owned ? 0.5 : 1.0;
      const double dt = cost_timer_.Item(a.owned ? i : -1, share, b.owned ? j : -1, share);
      stats_.pairs_s += dt;
      stats_.remote_pairs_s += dt;
      ++stats_.remote_pairs;
      continue;
    }
    if (remote) stats_.remote_vertex_updates += !bodies_[a.owned ? j : i].vertices_current;
    UpdateVertices(bodies_[i]);
    UpdateVertices(bodies_[j]);
    CollidePair(i, j);
    const double share = a.owned && b.owned ? 0.5 : 1.0;
    const double dt = cost_timer_.Item(a.owned ? i : -1, share, b.owned ? j : -1, share);
    stats_.pairs_s += dt;
    if (remote) {
      ++stats_.remote_pairs;
      stats_.remote_pairs_s += dt;
    }
  }
  if (scene_.has_floor) {
    // As for the pairs, one clock reading per body that reaches the floor; the bodies above it
    // cost a comparison, which goes to the next one timed.
    for (int i = 0; i < body_count(); ++i) {
      const Body& b = bodies_[i];
      if (b.owned && !b.model->fixed() && b.status == BodyStatus::kActive &&
          b.box_min.z() < scene_.floor_height) {
        FloorContacts(i);
        cost_timer_.Item(i, 1.0);
      }
    }
  }
  cost_timer_.Finish();
  for (int i = 0; i < body_count(); ++i) bodies_[i].cost_s = cost_timer_.cost_s(i);
  for (auto& b : bodies_) {
    if (!b.owned || b.model->mode_count() == 0 || b.nodal_load.isZero(0.0)) continue;
    const Eigen::Matrix<double, 3, 27> by_node = b.nodal_load.transpose();  // dof 3 n + a
    b.modal_load.noalias() += b.model->node_modes().transpose() *
                              Eigen::Map<const Eigen::Matrix<double, 81, 1>>(by_node.data());
  }
  for (auto it = external_.begin(); it != external_.end();) {
    if (it->until_step < step_) {
      it = external_.erase(it);
      continue;
    }
    Body& b = bodies_[it->index];
    if (b.owned && !b.model->fixed() && b.status == BodyStatus::kActive) {
      Eigen::Matrix3Xd W;
      b.model->ModeMatrixAt(it->r_B, &W);
      ApplyLoad(b, WorldPoint(it->index, it->r_B), it->F_W, W);
    }
    ++it;
  }
  const auto t1 = Clock::now();
  ConstraintLoads();
  stats_.collision_s = Seconds(t0, t1);
  stats_.constraints_s = Seconds(t1, Clock::now());
}

double World::TotalEnergy() const {
  double e = 0;
  for (const auto& b : bodies_) {
    if (b.status != BodyStatus::kActive || b.model->fixed()) continue;
    const ObjectModel& m = *b.model;
    const auto& s = b.state;
    e += 0.5 * m.mass() * s.v_WB.squaredNorm();
    e += 0.5 * s.w_WB.dot(MomentumFromOmega(b.R_WB, m.principal_inertia(), s.w_WB));
    e -= m.mass() * scene_.gravity.dot(s.p_WB);
    for (int k = 0; k < m.mode_count(); ++k) {
      e += 0.5 * (s.mode_rates(k) * s.mode_rates(k) +
                  m.omega()(k) * m.omega()(k) * s.modes(k) * s.modes(k));
    }
  }
  for (int i = 0; i < constraint_count(); ++i) {
    const auto& k = constraints_[i];
    if (!k.active) continue;
    const Eigen::Vector3d Xa = WorldPoint(k.a, k.config.point_a);
    const Eigen::Vector3d gap = k.b < 0 ? Eigen::Vector3d(Xa - k.config.target)
                                        : Eigen::Vector3d(Xa - WorldPoint(k.b, k.config.point_b));
    e += 0.5 * k.config.stiffness * gap.squaredNorm();
  }
  return e;
}

}  // namespace dsim
