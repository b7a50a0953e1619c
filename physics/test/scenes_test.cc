// The shipped scenes: their structure (as the thesis describes each example) and the
// behaviour each one exists to show.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>

#include "physics/scene.h"
#include "physics/world.h"

namespace dsim {
namespace {

SceneConfig Load(const std::string& name) {
  return LoadSceneFile(std::string(DSIM_SOURCE_DIR) + "/scenes/" + name + ".yaml");
}

int Count(const SceneConfig& s, ConstraintType t) {
  return static_cast<int>(std::count_if(s.constraints.begin(), s.constraints.end(),
                                        [&](const ConstraintConfig& c) { return c.type == t; }));
}

TEST(Scenes, AllShippedScenesLoad) {
  for (const char* name :
       {"human_figure", "lattice_5x5", "spiked_squash", "bench_25", "balance_30", "musicworld"}) {
    EXPECT_NO_THROW(Load(name)) << name;
  }
}

TEST(Scenes, MusicWorldHeadsLieWhereTheDrummerStrikes) {
  // The synthetic drummer strikes at z = 0.8 m over (0, 0), (0.35, 0.1), (-0.3, 0.15), (0.1, 0.4).
  const SceneConfig s = Load("musicworld");
  const World w(s);
  const double xy[4][2] = {{0.0, 0.0}, {0.35, 0.1}, {-0.3, 0.15}, {0.1, 0.4}};
  int instruments = 0;
  for (int i = 0; i < w.body_count(); ++i) {
    if (s.objects[static_cast<size_t>(i)].instrument.empty()) continue;
    ++instruments;
    EXPECT_TRUE(s.objects[static_cast<size_t>(i)].description.fixed);
    const double x = xy[instruments - 1][0], y = xy[instruments - 1][1];
    EXPECT_LT(w.InsideOutsideAt(i, {x, y, 0.795}), 1.0) << i;  // just below the head: inside
    EXPECT_GT(w.InsideOutsideAt(i, {x, y, 0.81}), 1.0) << i;   // 1 cm above: outside
  }
  EXPECT_EQ(instruments, 4);
  ASSERT_EQ(s.sensors.size(), 2u);
  for (const auto& k : s.sensors)
    EXPECT_TRUE(s.objects[static_cast<size_t>(s.IndexOf(k.object))].description.fixed);
}

TEST(Scenes, Bench25IsTheThesisExperiment) {
  const SceneConfig s = Load("bench_25");
  ASSERT_EQ(s.objects.size(), 25u);
  for (const auto& o : s.objects) {
    EXPECT_EQ(o.description.modes, 12);
    EXPECT_EQ(o.description.mesh_vertices, 182);
    EXPECT_FALSE(o.description.fixed);
  }
  EXPECT_GE(Count(s, ConstraintType::kPointPosition), 5);
  EXPECT_GE(Count(s, ConstraintType::kPointToPoint), 5);
  World w(s);
  EXPECT_EQ(w.body(0).model->mesh().triangles.size(), 360u);
  double contacts = 0;
  int first_contact_step = -1;
  for (int i = 0; i < 500; ++i) {
    w.Step();
    contacts += w.last_stats().contact_pairs;
    if (first_contact_step < 0 && w.last_stats().contact_pairs > 0) first_contact_step = i + 1;
  }
  EXPECT_GE(contacts / 500.0, 20.0);
  EXPECT_EQ(first_contact_step, 1);
  double speed = 0;
  for (int i = 0; i < w.body_count(); ++i) speed = std::max(speed, w.body(i).state.v_WB.norm());
  EXPECT_LT(speed, 5.0);
  EXPECT_EQ(w.warnings().nonfinite_states + w.warnings().out_of_bounds, 0);
}

// Fig. 2-8: ten rigid superquadrics and nine point-to-point constraints; deleting the
// constraint that holds up the head moves the figure from hanging to lying on the floor.
TEST(Scenes, HumanFigureMovesBetweenTwoRestStates) {
  const SceneConfig s = Load("human_figure");
  ASSERT_EQ(s.objects.size(), 10u);
  EXPECT_EQ(Count(s, ConstraintType::kPointToPoint), 9);
  for (const auto& o : s.objects) EXPECT_EQ(o.description.modes, 0);
  int deleted = -1;
  for (size_t i = 0; i < s.constraints.size(); ++i) {
    if (s.constraints[i].delete_at_step >= 0 && s.constraints[i].a == 1)
      deleted = static_cast<int>(i);
  }
  ASSERT_GE(deleted, 0) << "the head's constraint is deleted";
  const int64_t at = s.constraints[deleted].delete_at_step;
  World w(s);
  for (int64_t i = 0; i < at - 1; ++i) w.Step();
  // First rest state: hanging still from the head, feet above the floor.
  double speed = 0, lowest = 1e9;
  for (int i = 0; i < w.body_count(); ++i) {
    speed = std::max(speed, w.body(i).state.v_WB.norm());
    lowest = std::min(lowest, w.body(i).box_min.z());
  }
  EXPECT_LT(speed, 0.05);
  EXPECT_GT(lowest, 0.2);
  const double head_hanging = w.body(0).state.p_WB.z();
  for (int i = 0; i < 4000; ++i) w.Step();
  // Second rest state: lying on the floor.
  speed = 0;
  double highest = 0;
  for (int i = 0; i < w.body_count(); ++i) {
    speed = std::max(speed, w.body(i).state.v_WB.norm());
    highest = std::max(highest, w.body(i).box_max.z());
  }
  EXPECT_GT(head_hanging, 1.9);
  EXPECT_LT(highest, 0.45);
  EXPECT_LT(speed, 0.1);
  EXPECT_EQ(w.warnings().stiffness_clamped, 0);
}

TEST(Scenes, LatticeDeletesTwelveConstraintsAndFindsANewRestState) {
  const SceneConfig s = Load("lattice_5x5");
  ASSERT_EQ(s.objects.size(), 25u);
  const int deletions = static_cast<int>(
      std::count_if(s.constraints.begin(), s.constraints.end(),
                    [](const ConstraintConfig& c) { return c.delete_at_step >= 0; }));
  EXPECT_EQ(deletions, 12);
  World w(s);
  for (int i = 0; i < 1499; ++i) w.Step();
  double lowest_before = 1e9;
  for (int i = 0; i < w.body_count(); ++i)
    lowest_before = std::min(lowest_before, w.body(i).state.p_WB.z());
  for (int i = 0; i < 3000; ++i) w.Step();
  double lowest_after = 1e9, speed = 0;
  for (int i = 0; i < w.body_count(); ++i) {
    lowest_after = std::min(lowest_after, w.body(i).state.p_WB.z());
    speed = std::max(speed, w.body(i).state.v_WB.norm());
  }
  EXPECT_LT(lowest_after, lowest_before - 0.1);
  EXPECT_LT(speed, 0.2);
  EXPECT_EQ(w.warnings().nonfinite_states + w.warnings().out_of_bounds, 0);
}

// Fig. 2-10: the spiked model rests on its spikes: only spike tips touch the floor.
TEST(Scenes, SpikedSquashRestsOnItsSpikes) {
  const SceneConfig s = Load("spiked_squash");
  ASSERT_EQ(s.objects.size(), 3u);
  World w(s);
  const int spiked = w.IndexOf(1);
  ASSERT_GT(w.body(spiked).model->description().spike_count, 0);
  for (int i = 0; i < 2500; ++i) w.Step();
  const Body& b = w.body(spiked);
  const auto& spikes = b.model->mesh().spike_vertices;
  double lowest_plain = 1e9, lowest_spike = 1e9;
  for (int v = 0; v < b.model->vertex_count(); ++v) {
    const double z = b.world_vertices(2, v);
    if (std::find(spikes.begin(), spikes.end(), v) != spikes.end()) {
      lowest_spike = std::min(lowest_spike, z);
    } else {
      lowest_plain = std::min(lowest_plain, z);
    }
  }
  EXPECT_LT(lowest_spike, 0.0);  // penetrating the floor's penalty layer
  EXPECT_GT(lowest_plain, 0.01);
  // The squashing collision deformed it.
  EXPECT_GT(b.state.modes.norm(), 0.0);
}

}  // namespace
}  // namespace dsim
