// For exponents (1, 1) a superquadric is an ellipsoid, so FCL's own ellipsoid test is an
// independent check of the point-sampling narrowphase: separated pairs (FCL distance > 0)
// never produce a contact, and pairs FCL finds overlapping by more than the sampling spacing
// always do.
#include <fcl/geometry/shape/ellipsoid.h>
#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/distance.h>
#include <gtest/gtest.h>

#include <random>

#include "physics/world.h"

namespace dsim {
namespace {

TEST(NarrowphaseAgainstFcl, EllipsoidsAgreeWithFcl) {
  std::mt19937 gen(2024);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  std::uniform_real_distribution<double> axis(0.06, 0.2);
  int separated = 0, deep = 0;
  for (int trial = 0; trial < 300; ++trial) {
    SceneConfig s;
    s.gravity.setZero();
    Eigen::Vector3d size_a(axis(gen), axis(gen), axis(gen)),
        size_b(axis(gen), axis(gen), axis(gen));
    const Eigen::Quaterniond qa = Eigen::Quaterniond::UnitRandom(),
                             qb = Eigen::Quaterniond::UnitRandom();
    const Eigen::Vector3d dir = Eigen::Vector3d(unit(gen), unit(gen), unit(gen)).normalized();
    const double dist =
        (0.3 + 0.8 * (unit(gen) + 1.0) / 2.0) * (size_a.maxCoeff() + size_b.maxCoeff());
    ObjectConfig a, b;
    a.description.id = 1;
    a.description.shape.size = size_a;
    a.description.modes = 0;
    a.orientation = qa;
    b.description.id = 2;
    b.description.shape.size = size_b;
    b.description.modes = 0;
    b.orientation = qb;
    b.position = dist * dir;
    s.objects = {a, b};
    const World w(s);  // loads (and contacts) are computed at construction

    auto ga = std::make_shared<fcl::Ellipsoidd>(size_a);
    auto gb = std::make_shared<fcl::Ellipsoidd>(size_b);
    fcl::Transform3d ta = fcl::Transform3d::Identity(), tb = fcl::Transform3d::Identity();
    ta.linear() = qa.toRotationMatrix();
    tb.linear() = qb.toRotationMatrix();
    tb.translation() = b.position;
    fcl::CollisionObjectd oa(ga, ta), ob(gb, tb);
    fcl::CollisionRequestd creq(1, true);
    fcl::CollisionResultd cres;
    fcl::collide(&oa, &ob, creq, cres);
    const int ours = w.last_stats().contact_pairs;
    if (!cres.isCollision()) {
      fcl::DistanceRequestd dreq;
      fcl::DistanceResultd dres;
      fcl::distance(&oa, &ob, dreq, dres);
      if (dres.min_distance > 1e-6) {
        ++separated;
        EXPECT_EQ(ours, 0) << "trial " << trial << ": FCL distance " << dres.min_distance;
      }
    } else {
      const double depth = cres.getContact(0).penetration_depth;
      const double spacing =
          std::max(w.body(0).model->sample_spacing(), w.body(1).model->sample_spacing());
      if (depth > 1.5 * spacing) {
        ++deep;
        EXPECT_EQ(ours, 1) << "trial " << trial << ": FCL penetration " << depth;
      }
    }
  }
  // Both regimes were exercised.
  EXPECT_GT(separated, 50);
  EXPECT_GT(deep, 20);
}

}  // namespace
}  // namespace dsim
