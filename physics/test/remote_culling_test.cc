// A world that owns part of the objects leaves the remote ones far from every owned one out of
// its broadphase and its per-body work (World::NearOwned): the loads of its own objects must be
// those of the whole world, and a remote object within reach must always be tested.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "physics/ballistic.h"
#include "physics/world.h"

namespace dsim {
namespace {

ObjectConfig Ball(int id, const Eigen::Vector3d& position, double e1 = 1.0) {
  ObjectConfig o;
  o.description.id = id;
  o.description.shape.size = Eigen::Vector3d::Constant(0.1);
  o.description.shape.e1 = e1;
  o.description.modes = 12;
  o.position = position;
  return o;
}

// A pile like bench_400's: nx x ny balls in two layers, neighbours touching, ordered by x.
SceneConfig Pile(int nx, int ny) {
  SceneConfig s;
  s.source = "pile";
  int id = 1;
  for (int x = 0; x < nx; ++x)
    for (int y = 0; y < ny; ++y) {
      s.objects.push_back(Ball(id++, {0.198 * x, 0.198 * y, 0.1}, x % 2 ? 0.8 : 1.0));
      if (x + 1 < nx && y + 1 < ny)
        s.objects.push_back(Ball(id++, {0.198 * x + 0.099, 0.198 * y + 0.099, 0.26}));
    }
  return s;
}

// States with jitter, rotation, deformation and motion, the same for every world given `seed`.
std::vector<ObjectState> Jittered(const World& w, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<ObjectState> states;
  for (int i = 0; i < w.body_count(); ++i) {
    ObjectState s = w.body(i).state;
    s.p_WB += 0.01 * Eigen::Vector3d(u(rng), u(rng), u(rng));
    s.q_WB = Eigen::Quaterniond(1.0, 0.2 * u(rng), 0.2 * u(rng), 0.2 * u(rng)).normalized();
    s.v_WB = 0.3 * Eigen::Vector3d(u(rng), u(rng), u(rng));
    s.w_WB = 2.0 * Eigen::Vector3d(u(rng), u(rng), u(rng));
    for (int k = 0; k < s.modes.size(); ++k) {
      s.modes(k) = 2e-3 * u(rng);
      s.mode_rates(k) = 0.05 * u(rng);
    }
    states.push_back(s);
  }
  return states;
}

void Place(World* w, const std::vector<ObjectState>& states) {
  for (int i = 0; i < w->body_count(); ++i) w->SetState(i, states[i]);
}

TEST(RemoteCulling, OwnedLoadsAreThoseOfTheWholeWorld) {
  const SceneConfig scene = Pile(8, 6);
  // A strip (the default partition's block), every third object (a balancer's scatter), one.
  const std::vector<std::vector<bool>> partitions = [&] {
    const int n = static_cast<int>(scene.objects.size());
    std::vector<std::vector<bool>> p(3, std::vector<bool>(n, false));
    for (int i = 0; i < n; ++i) {
      p[0][i] = i >= n / 4 && i < n / 2;
      p[1][i] = i % 3 == 0;
      p[2][i] = i == n / 2;
    }
    return p;
  }();
  for (unsigned seed = 1; seed <= 4; ++seed) {
    World whole(scene);
    const std::vector<ObjectState> states = Jittered(whole, seed);
    Place(&whole, states);
    whole.Correct();
    for (size_t k = 0; k < partitions.size(); ++k) {
      World part(scene);
      for (int i = 0; i < part.body_count(); ++i) part.SetOwned(i, partitions[k][i]);
      Place(&part, states);
      part.Correct();
      int owned = 0;
      for (int i = 0; i < part.body_count(); ++i) {
        if (!partitions[k][i]) continue;
        ++owned;
        SCOPED_TRACE("seed " + std::to_string(seed) + ", partition " + std::to_string(k) +
                     ", body " + std::to_string(i));
        // The same pairs in the same order: the same sums, bit for bit.
        EXPECT_EQ(part.body(i).force, whole.body(i).force);
        EXPECT_EQ(part.body(i).torque, whole.body(i).torque);
        EXPECT_EQ(part.body(i).modal_load, whole.body(i).modal_load);
        EXPECT_EQ(part.body(i).contact_points, whole.body(i).contact_points);
        EXPECT_EQ(part.body(i).state.v_WB, whole.body(i).state.v_WB);
      }
      const StepStats& st = part.last_stats();
      EXPECT_EQ(st.remote_active, part.body_count() - owned);
      EXPECT_GT(st.remote_near, 0);
      // The strip (3 of 8 columns) leaves the objects beyond its neighbours' columns out, the
      // single object all but its neighbours.
      if (k == 0) EXPECT_LT(st.remote_near, 0.65 * st.remote_active);
      if (k == 2) EXPECT_LT(st.remote_near, 0.25 * st.remote_active);
    }
  }
}

// The box the broadphase would give a remote body (World::EnsureField's), padded.
void RemoteBox(const World& w, int i, Eigen::Vector3d* lo, Eigen::Vector3d* hi) {
  const Body& b = w.body(i);
  DeformationField f;
  b.model->ComputeField(b.state.modes, &f);
  const Eigen::Vector3d c = b.R_WB * b.rest_center + b.state.p_WB;
  const Eigen::Vector3d h = b.R_WB.cwiseAbs() * b.rest_half +
                            Eigen::Vector3d::Constant(f.zero ? 0.0 : f.displacement_bound) +
                            Eigen::Vector3d::Constant(0.5 * b.model->sample_spacing());
  *lo = c - h;
  *hi = c + h;
}

TEST(RemoteCulling, ARemoteBodyWithinReachIsAlwaysTested) {
  // An owned ball and a remote one moving towards it: at every gap up to the contact distance
  // plus its motion of one step (and beyond), the pair is tested whenever the boxes the
  // broadphase would have given them overlap, and it touches when it did before.
  SceneConfig s;
  s.source = "two";
  s.objects = {Ball(1, {0, 0, 1}), Ball(2, {1, 0, 1}, 0.7)};
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  int tested = 0, culled = 0, touching = 0;
  World w(s), whole(s);
  w.SetOwned(1, false);
  const ObjectState a0 = w.body(0).state;
  for (int trial = 0; trial < 400; ++trial) {
    w.SetState(0, a0);
    whole.SetState(0, a0);
    const Eigen::Vector3d dir = Eigen::Vector3d(u(rng), u(rng), u(rng)).normalized();
    const double speed = 5.0 * std::abs(u(rng));
    // From overlapping to well apart: 0.2 m is the balls' contact distance.
    const double gap = 0.18 + 0.3 * (0.5 + 0.5 * u(rng)) + speed * s.dt;
    ObjectState b = w.body(1).state;
    b.p_WB = w.body(0).state.p_WB + gap * dir;
    b.q_WB = Eigen::Quaterniond(u(rng), u(rng), u(rng), u(rng)).normalized();
    b.v_WB = -speed * dir;
    for (int k = 0; k < b.modes.size(); ++k) b.modes(k) = 5e-3 * u(rng);
    // The node applies the state moved on to the step (ApplyRemoteStates).
    MoveBallistically(&b, s.dt);
    w.SetState(1, b);
    w.Correct();
    Eigen::Vector3d lo, hi;
    RemoteBox(w, 1, &lo, &hi);
    const Body& a = w.body(0);
    const double pad = 0.5 * a.model->sample_spacing();
    const bool overlap = (lo.array() <= a.box_max.array() + pad).all() &&
                         (hi.array() >= a.box_min.array() - pad).all();
    const StepStats& st = w.last_stats();
    if (overlap) {
      EXPECT_EQ(st.remote_near, 1) << "trial " << trial << ", gap " << gap;
      EXPECT_EQ(st.candidate_pairs, 1) << "trial " << trial << ", gap " << gap;
      ++tested;
      touching += st.contact_pairs;
    } else {
      EXPECT_EQ(st.contact_pairs, 0);
      culled += st.remote_near == 0;
    }
    // The same loads as in a world that owns both.
    whole.SetState(1, b);
    whole.Correct();
    EXPECT_EQ(w.body(0).force, whole.body(0).force) << "trial " << trial;
  }
  EXPECT_GT(tested, 50);
  EXPECT_GT(touching, 20);
  EXPECT_GT(culled, 20);
}

TEST(RemoteCulling, DisplacementBoundHoldsTheFieldsBound) {
  ObjectDescription d;
  d.id = 1;
  d.shape.size = {0.1, 0.15, 0.08};
  d.modes = 20;
  const ObjectModel m(d);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int trial = 0; trial < 200; ++trial) {
    Eigen::VectorXd q(m.mode_count());
    for (int k = 0; k < q.size(); ++k) q(k) = (trial % 2 ? 1e-1 : 1e-3) * u(rng);
    if (trial % 7 == 0) q.setZero();
    if (trial % 5 == 0) q(trial % q.size()) = 0.01;  // one mode alone: the bound is tight
    DeformationField f;
    m.ComputeField(q, &f);
    EXPECT_GE(m.DisplacementBound(q), f.displacement_bound) << "trial " << trial;
  }
}

TEST(RemoteCulling, FieldOfALazyRemoteBodyIsComputedWhereItIsAsked) {
  // WorldPoint and InsideOutsideAt of a remote body whose field the step has not needed.
  SceneConfig s;
  s.source = "two";
  s.objects = {Ball(1, {0, 0, 1}), Ball(2, {5, 0, 1})};
  World lazy(s), eager(s);
  lazy.SetOwned(1, false);
  ObjectState b = lazy.body(1).state;
  for (int k = 0; k < b.modes.size(); ++k) b.modes(k) = 3e-3 * (k % 3 - 1);
  lazy.SetState(1, b);
  eager.SetState(1, b);  // owned: derived at once
  const Eigen::Vector3d r(0.05, -0.02, 0.07), X(5.03, 0.01, 1.02);
  EXPECT_EQ(lazy.WorldPoint(1, r), eager.WorldPoint(1, r));
  EXPECT_EQ(lazy.InsideOutsideAt(1, X), eager.InsideOutsideAt(1, X));
  lazy.UpdateVertices(1);
  EXPECT_EQ(lazy.body(1).world_vertices, eager.body(1).world_vertices);
}

}  // namespace
}  // namespace dsim
