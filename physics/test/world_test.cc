#include "physics/world.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "physics/state_io.h"
#include "test/support/expect_throws.h"

namespace dsim {
namespace {

ObjectConfig Sphere(int id, double radius, const Eigen::Vector3d& position, int modes = 0) {
  ObjectConfig o;
  o.description.id = id;
  o.description.shape.size = Eigen::Vector3d::Constant(radius);
  o.description.modes = modes;
  o.position = position;
  return o;
}

SceneConfig EmptyScene() {
  SceneConfig s;
  s.source = "test";
  return s;
}

TEST(World, FreeFallMatchesTheAnalyticTrajectory) {
  SceneConfig s = EmptyScene();
  ObjectConfig o = Sphere(1, 0.1, {0, 0, 5}, 12);
  o.velocity = {1.0, -0.5, 3.0};
  s.objects.push_back(o);
  World w(s);
  const int n = 1000;
  for (int i = 0; i < n; ++i) w.Step();
  const double t = n * s.dt;
  const Eigen::Vector3d expected = o.position + o.velocity * t + 0.5 * s.gravity * t * t;
  // Velocity Verlet is exact for a constant force; only rounding remains.
  EXPECT_LT((w.body(0).state.p_WB - expected).norm(), 1e-10);
  EXPECT_LT((w.body(0).state.v_WB - (o.velocity + s.gravity * t)).norm(), 1e-10);
  EXPECT_NEAR(w.time(), t, 1e-15);
  // Gravity is uniform: it does not excite deformation in the floating frame.
  EXPECT_LT(w.body(0).state.modes.norm(), 1e-15);
}

// Zero damping, no contact: a spinning, vibrating asymmetric body in gravity. The scheme is
// second order in (omega dt) ~ 1e-2 and symplectic, so the energy error stays at the 1e-4
// level of the motion's energy and does not drift.
TEST(World, EnergyStaysBoundedWithoutDampingOverTenThousandSteps) {
  SceneConfig s = EmptyScene();
  ObjectConfig o = Sphere(1, 0.1, {0, 0, 5}, 12);
  o.description.shape.size = {0.08, 0.12, 0.2};
  o.description.material.rayleigh_alpha = 0;
  o.description.material.rayleigh_beta = 0;
  o.angular_velocity = {2.0, 0.5, 4.0};
  o.velocity = {0.2, 0, 30};
  s.objects.push_back(o);
  World w(s);
  ObjectState st = w.body(0).state;
  st.modes.setConstant(1e-3);
  w.SetState(0, st);
  const double e0 = w.TotalEnergy();
  const ObjectModel& m = *w.body(0).model;
  double motion = 0.5 * m.mass() * o.velocity.squaredNorm();
  for (int k = 0; k < m.mode_count(); ++k) motion += 0.5 * std::pow(m.omega()(k) * 1e-3, 2);
  double worst = 0;
  for (int i = 0; i < 10000; ++i) {
    w.Step();
    worst = std::max(worst, std::abs(w.TotalEnergy() - e0));
  }
  EXPECT_LT(worst, 1e-4 * motion) << "energy " << e0 << " motion " << motion;
  EXPECT_EQ(w.warnings().nonfinite_states, 0);
}

// Height at which the floor's penalty springs (k per vertex) carry the weight of a rigid,
// upright object: sum_v k max(0, -z_v) = m g, solved by bisection on the rest vertices.
double StaticFloorHeight(const ObjectModel& m, double k, double g) {
  double lo = 0, hi = m.shape().size.z();
  for (int it = 0; it < 200; ++it) {
    const double z = 0.5 * (lo + hi);
    double f = 0;
    for (int v = 0; v < m.vertex_count(); ++v)
      f += k * std::max(0.0, -(z + m.rest_vertices()(2, v)));
    (f > m.mass() * g ? lo : hi) = z;
  }
  return 0.5 * (lo + hi);
}

TEST(World, RigidObjectDroppedOnTheFloorSettlesAtTheStaticHeightAndStays) {
  SceneConfig s = EmptyScene();
  s.has_floor = true;
  s.objects.push_back(Sphere(1, 0.1, {0, 0, 0.3}));
  World w(s);
  const ObjectModel& m = *w.body(0).model;
  const double k = m.description().material.youngs_modulus * m.sample_spacing();
  const double z_static = StaticFloorHeight(m, k, 9.81);
  ASSERT_LT(z_static, 0.1);
  ASSERT_GT(z_static, 0.09);
  for (int i = 0; i < 2500; ++i) w.Step();  // 5 s
  const double z1 = w.body(0).state.p_WB.z();
  EXPECT_NEAR(z1, z_static, 1e-6);
  EXPECT_LT(w.body(0).state.v_WB.norm(), 1e-5);
  for (int i = 0; i < 1000; ++i) w.Step();
  EXPECT_NEAR(w.body(0).state.p_WB.z(), z1, 1e-8);
  EXPECT_EQ(w.last_stats().floor_contacts, 1);
  EXPECT_EQ(w.warnings().stiffness_clamped, 0);
}

TEST(World, DeformableObjectOnTheFloorSettlesLowerThanTheRigidOne) {
  SceneConfig s = EmptyScene();
  s.has_floor = true;
  s.objects.push_back(Sphere(1, 0.1, {0, 0, 0.3}, 12));
  World w(s);
  const ObjectModel& m = *w.body(0).model;
  const double z_rigid =
      StaticFloorHeight(m, m.description().material.youngs_modulus * m.sample_spacing(), 9.81);
  for (int i = 0; i < 3000; ++i) w.Step();
  const Body& b = w.body(0);
  EXPECT_LT(b.state.v_WB.norm(), 1e-4);
  EXPECT_LT(b.state.mode_rates.norm(), 1e-4);
  EXPECT_LT(b.state.p_WB.z(), z_rigid);  // elastic compliance adds to the penalty's
  EXPECT_GT(b.state.p_WB.z(), 0.075);
  EXPECT_GT(b.state.modes.norm(), 0.0);  // the contact load deforms it
}

TEST(World, PointPositionConstraintSagsByWeightOverStiffness) {
  SceneConfig s = EmptyScene();
  s.objects.push_back(Sphere(1, 0.1, {0, 0, 1.0}));
  ConstraintConfig c;
  c.type = ConstraintType::kPointPosition;
  c.a = 1;
  c.point_a = {0, 0, 0.1};
  c.target = {0, 0, 1.1};
  c.stiffness = 2000;
  s.constraints.push_back(c);
  World w(s);
  for (int i = 0; i < 5000; ++i) w.Step();
  const double m = w.body(0).model->mass();
  const double sag = m * 9.81 / c.stiffness;
  EXPECT_NEAR(w.body(0).state.p_WB.z(), 1.0 - sag, 1e-9);
  EXPECT_LT(w.body(0).state.v_WB.norm(), 1e-9);
}

TEST(World, PointToPointChainCarriesTheWeightBelow) {
  SceneConfig s = EmptyScene();
  s.objects.push_back(Sphere(1, 0.1, {0, 0, 1.0}));
  s.objects.push_back(Sphere(2, 0.05, {0, 0, 0.8}));
  ConstraintConfig top;
  top.type = ConstraintType::kPointPosition;
  top.a = 1;
  top.target = {0, 0, 1.0};
  top.stiffness = 4000;
  ConstraintConfig link;
  link.a = 1;
  link.point_a = {0, 0, -0.1};
  link.b = 2;
  link.point_b = {0, 0, 0.1};
  link.stiffness = 1000;
  s.constraints = {top, link};
  World w(s);
  for (int i = 0; i < 8000; ++i) w.Step();
  const double m1 = w.body(0).model->mass(), m2 = w.body(1).model->mass();
  EXPECT_NEAR(w.body(0).state.p_WB.z(), 1.0 - (m1 + m2) * 9.81 / top.stiffness, 1e-8);
  const double gap = (w.WorldPoint(0, link.point_a) - w.WorldPoint(1, link.point_b)).z();
  EXPECT_NEAR(gap, m2 * 9.81 / link.stiffness, 1e-8);
}

TEST(World, DeletingAConstraintChangesTheRestState) {
  SceneConfig s = EmptyScene();
  s.has_floor = true;
  s.objects.push_back(Sphere(1, 0.1, {0, 0, 1.0}));
  ConstraintConfig c;
  c.type = ConstraintType::kPointPosition;
  c.a = 1;
  c.target = {0, 0, 1.0};
  c.stiffness = 5000;
  c.delete_at_step = 1500;
  s.constraints.push_back(c);
  World w(s);
  for (int i = 0; i < 1499; ++i) w.Step();
  EXPECT_TRUE(w.constraint_active(0));
  EXPECT_GT(w.body(0).state.p_WB.z(), 0.98);
  for (int i = 0; i < 3000; ++i) w.Step();
  EXPECT_FALSE(w.constraint_active(0));
  EXPECT_LT(w.body(0).state.p_WB.z(), 0.1);
  EXPECT_GT(w.body(0).state.p_WB.z(), 0.09);
  EXPECT_FALSE(w.DeleteConstraint(0));
  DSIM_EXPECT_THROWS_MESSAGE(w.DeleteConstraint(7), std::invalid_argument,
                             R"(unknown constraint 7; constraints are 0\.\.0$)");
}

// Contact forces are equal and opposite at one point, so a collision conserves total linear
// and angular momentum; the penalty dashpot dissipates energy (0 < restitution < 1).
TEST(World, CollisionConservesMomentum) {
  SceneConfig s = EmptyScene();
  s.gravity.setZero();
  ObjectConfig a = Sphere(1, 0.1, {-0.3, 0, 0.02}, 12);
  ObjectConfig b = Sphere(2, 0.08, {0.3, 0, -0.02}, 12);
  b.description.shape.e1 = 0.7;
  a.velocity = {1.0, 0.1, 0};
  b.velocity = {-0.8, 0, 0.05};
  s.objects = {a, b};
  World w(s);
  auto momentum = [&] {
    Eigen::Vector3d p = Eigen::Vector3d::Zero(), L = Eigen::Vector3d::Zero();
    for (int i = 0; i < w.body_count(); ++i) {
      const Body& bd = w.body(i);
      const double m = bd.model->mass();
      p += m * bd.state.v_WB;
      const Eigen::Matrix3d R = bd.R_WB;
      L += bd.state.p_WB.cross(m * bd.state.v_WB) +
           R * (R.transpose() * bd.state.w_WB).cwiseProduct(bd.model->principal_inertia());
    }
    return std::make_pair(p, L);
  };
  const auto [p0, L0] = momentum();
  int contact_steps = 0;
  for (int i = 0; i < 500; ++i) {
    w.Step();
    contact_steps += w.last_stats().contact_pairs;
  }
  const auto [p1, L1] = momentum();
  EXPECT_GT(contact_steps, 5);
  EXPECT_LT((p1 - p0).norm(), 1e-9 * p0.norm());
  // Modal momenta carry no linear momentum; angular momentum of the modes about the centre
  // is second order in the (small) amplitudes.
  EXPECT_LT((L1 - L0).norm(), 1e-4 * (L0.norm() + 0.1 * p0.norm()));
  const double closing0 = (a.velocity - b.velocity).x();
  const double closing1 = (w.body(0).state.v_WB - w.body(1).state.v_WB).x();
  EXPECT_LT(closing1, 0.0);               // they separate
  EXPECT_GT(-closing1, 0.05 * closing0);  // with some restitution
  EXPECT_LT(-closing1, closing0);         // and lose energy
}

TEST(World, SameSceneGivesTheSameResultTwice) {
  SceneConfig s = EmptyScene();
  s.has_floor = true;
  for (int i = 0; i < 6; ++i) {
    ObjectConfig o = Sphere(i + 1, 0.1, {0.15 * i - 0.4, 0.02 * i, 0.2 + 0.21 * i}, 12);
    o.velocity = {0.3 * (i % 2 ? 1 : -1), 0, 0};
    s.objects.push_back(o);
  }
  auto run = [&] {
    World w(s);
    std::string all;
    for (int i = 0; i < 300; ++i) {
      w.Step();
      all += StateLine(w);
    }
    return all;
  };
  EXPECT_EQ(run(), run());
}

TEST(World, LeavingTheBoundsIsAnErrorStateThatFreezesTheObject) {
  SceneConfig s = EmptyScene();
  s.has_bounds = true;
  s.bounds_min = {-1, -1, -1};
  s.bounds_max = {1, 1, 1};
  s.gravity.setZero();
  ObjectConfig fast = Sphere(1, 0.1, {0, 0, 0});
  fast.velocity = {10, 0, 0};
  s.objects = {fast, Sphere(2, 0.1, {0, 0.5, 0})};
  World w(s);
  for (int i = 0; i < 100; ++i) w.Step();
  EXPECT_EQ(w.body(0).status, BodyStatus::kOutOfBounds);
  EXPECT_EQ(w.body(1).status, BodyStatus::kActive);
  EXPECT_EQ(w.warnings().out_of_bounds, 1);
  const Eigen::Vector3d frozen = w.body(0).state.p_WB;
  w.Step();
  EXPECT_EQ(w.body(0).state.p_WB, frozen);
  EXPECT_NE(StateLine(w).find("\"status\":\"out_of_bounds\""), std::string::npos);
}

TEST(World, BodiesThatAreNotOwnedAreNeitherIntegratedNorLoaded) {
  SceneConfig s = EmptyScene();
  s.objects = {Sphere(1, 0.1, {0, 0, 1}), Sphere(2, 0.1, {0.15, 0, 1})};
  World w(s);
  w.SetOwned(1, false);
  const ObjectState before = w.body(1).state;
  for (int i = 0; i < 50; ++i) w.Step();
  EXPECT_EQ(w.body(1).state.p_WB, before.p_WB);
  EXPECT_TRUE(w.body(1).force.isZero());
  // The owned one falls and was pushed away by the obstacle it overlapped.
  EXPECT_LT(w.body(0).state.p_WB.z(), 1.0);
  EXPECT_LT(w.body(0).state.v_WB.x(), 0.0);
}

// A body given to another node keeps no loads of the steps it was owned: a node clears only its
// own bodies' loads at each step.
TEST(World, ABodyThatStopsBeingOwnedDropsItsLoads) {
  SceneConfig s = EmptyScene();
  s.objects = {Sphere(1, 0.1, {0, 0, 1}), Sphere(2, 0.1, {0.15, 0, 1})};
  World w(s);
  w.Step();
  ASSERT_FALSE(w.body(1).force.isZero());  // the two overlap: contact loads on both
  ASSERT_GT(w.body(1).contact_points, 0);
  w.SetOwned(1, false);
  EXPECT_TRUE(w.body(1).force.isZero());
  EXPECT_TRUE(w.body(1).torque.isZero());
  EXPECT_TRUE(w.body(1).modal_load.isZero());
  EXPECT_EQ(w.body(1).contact_points, 0);
  w.Step();
  EXPECT_TRUE(w.body(1).force.isZero());
  EXPECT_FALSE(w.body(0).force.isZero());  // the owned one is still pushed by it
  w.SetOwned(1, true);
  w.Step();
  EXPECT_FALSE(w.body(1).force.isZero());
}

TEST(World, InsideOutsideOfADeformedBodyIsExactOnItsVertices) {
  SceneConfig s = EmptyScene();
  s.objects.push_back(Sphere(1, 0.1, {0.3, -0.2, 1.0}, 12));
  s.objects[0].orientation =
      Eigen::Quaterniond(Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()));
  World w(s);
  ObjectState st = w.body(0).state;
  for (int k = 0; k < st.modes.size(); ++k) st.modes(k) = 0.002 * std::sin(k + 1.0);
  w.SetState(0, st);
  const Body& b = w.body(0);
  for (int v = 0; v < b.model->vertex_count(); ++v) {
    Eigen::Vector3d grad;
    EXPECT_NEAR(w.InsideOutsideAt(0, b.world_vertices.col(v), nullptr, &grad), 1.0, 1e-8);
    EXPECT_LT(w.InsideOutsideAt(0, b.world_vertices.col(v) - 0.003 * grad.normalized()), 1.0);
    EXPECT_GT(w.InsideOutsideAt(0, b.world_vertices.col(v) + 0.003 * grad.normalized()), 1.0);
  }
}

}  // namespace
}  // namespace dsim
