#include "bridge/scene_channels.h"

#include <gtest/gtest.h>

#include <memory>
#include <nlohmann/json.hpp>
#include <stdexcept>

namespace dsim::bridge {
namespace {

using nlohmann::json;

ObjectDescription Description(int id, int modes) {
  ObjectDescription d;
  d.id = id;
  d.shape.size = {0.2, 0.15, 0.1};
  d.modes = modes;
  return d;
}

std::shared_ptr<const ObjectModel> Model(int id, int modes) {
  return std::make_shared<const ObjectModel>(Description(id, modes));
}

// Object `id`'s entity in a SceneUpdate.
const json* Entity(const json& update, int id) {
  for (const json& e : update["entities"]) {
    if (e["id"] == "obj/" + std::to_string(id)) return &e;
  }
  return nullptr;
}

TEST(SceneChannels, ObjectModelHoldsTheMeshAndEveryWireModePerVertex) {
  SceneChannels s;
  s.SetModel(3, Model(3, 14));
  const ObjectModel model(Description(3, 14));
  const json j = json::parse(s.ObjectModelJson(3));
  const int V = model.vertex_count();
  EXPECT_EQ(j["object_id"], 3);
  EXPECT_EQ(j["is_fixed"], false);
  ASSERT_EQ(j["vertices"].size(), size_t(3 * V));
  ASSERT_EQ(j["indices"].size(), 3 * model.mesh().triangles.size());
  ASSERT_EQ(j["modes"].size(), 12u);  // ModalState carries 12 of the 14
  for (const json& m : j["modes"]) ASSERT_EQ(m.size(), size_t(3 * V));
  // Float precision of the values written.
  for (int v = 0; v < V; v += 17) {
    for (int a = 0; a < 3; ++a) {
      EXPECT_NEAR(j["vertices"][3 * v + a].get<double>(), model.rest_vertices()(a, v), 1e-7);
      EXPECT_NEAR(j["modes"][5][3 * v + a].get<double>(), model.vertex_modes()(3 * v + a, 5),
                  1e-6 * model.vertex_modes().cwiseAbs().maxCoeff());
    }
  }
  EXPECT_EQ(j["indices"][4].get<int>(), model.mesh().triangles[1][1]);
  EXPECT_THROW(s.ObjectModelJson(4), std::logic_error);  // no model
  EXPECT_THROW(s.SetModel(4, nullptr), std::invalid_argument);
}

TEST(SceneChannels, MeshesGoOutWhenTheModesMoveAVertexTransformsWithEveryState) {
  SceneChannels s(1e-4);
  s.SetModel(1, Model(1, 12));
  const ObjectModel model(Description(1, 12));
  Eigen::VectorXd q = Eigen::VectorXd::Zero(12);
  const Eigen::Quaterniond rot(Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitZ()));
  s.SetState(1, {1, 2, 3}, rot, q, 2, 1500000000ull);
  SceneChannels::Tick t = s.Advance();
  ASSERT_FALSE(t.transforms.empty());
  const json tf = json::parse(t.transforms)["transforms"][0];
  EXPECT_EQ(tf["parent_frame_id"], "world");
  EXPECT_EQ(tf["child_frame_id"], "obj/1");
  EXPECT_EQ(tf["timestamp"]["sec"], 1);
  EXPECT_EQ(tf["timestamp"]["nsec"], 500000000);
  EXPECT_NEAR(tf["translation"]["y"].get<double>(), 2, 1e-7);
  EXPECT_NEAR(tf["rotation"]["w"].get<double>(), rot.w(), 1e-7);
  EXPECT_NEAR(tf["rotation"]["z"].get<double>(), rot.z(), 1e-7);
  ASSERT_FALSE(t.update.empty());
  const json u = json::parse(t.update);
  const json* e = Entity(u, 1);
  ASSERT_NE(e, nullptr);
  EXPECT_EQ((*e)["frame_id"], "obj/1");
  EXPECT_EQ((*e)["frame_locked"], true);
  ASSERT_EQ((*e)["triangles"].size(), 1u);
  EXPECT_EQ((*e)["triangles"][0]["points"].size(), size_t(model.vertex_count()));
  EXPECT_EQ((*e)["triangles"][0]["indices"].size(), 3 * model.mesh().triangles.size());
  ASSERT_EQ(t.update_per_object.size(), 1u);
  ASSERT_EQ(t.transform_per_object.size(), 1u);

  // Nothing new: nothing out.
  t = s.Advance();
  EXPECT_TRUE(t.transforms.empty());
  EXPECT_TRUE(t.update.empty());

  // A new pose with modes that move no vertex by 0.1 mm: a transform, no mesh.
  const double unit = model.vertex_modes().col(0).cwiseAbs().maxCoeff();  // m per unit amplitude
  q(0) = 0.5e-4 / unit;
  s.SetState(1, {1, 2, 4}, rot, q, 2, 2000000000ull);
  t = s.Advance();
  EXPECT_FALSE(t.transforms.empty());
  EXPECT_TRUE(t.update.empty());

  // 1 mm at the most displaced vertex: the deformed mesh, r + sum_k q_k phi_k.
  q(0) = 1e-3 / unit;
  q(3) = 0.5e-3 / model.vertex_modes().col(3).cwiseAbs().maxCoeff();
  s.SetState(1, {1, 2, 4}, rot, q, 2, 2100000000ull);
  t = s.Advance();
  ASSERT_FALSE(t.update.empty());
  const json moved_update = json::parse(t.update);
  const json* moved = Entity(moved_update, 1);
  ASSERT_NE(moved, nullptr);
  const Eigen::VectorXd disp = model.vertex_modes() * q;
  const json& pts = (*moved)["triangles"][0]["points"];
  for (int v = 0; v < model.vertex_count(); v += 7) {
    const Eigen::Vector3d p = model.rest_vertices().col(v) + disp.segment<3>(3 * v);
    EXPECT_NEAR(pts[v]["x"].get<double>(), p.x(), 1e-7);
    EXPECT_NEAR(pts[v]["y"].get<double>(), p.y(), 1e-7);
    EXPECT_NEAR(pts[v]["z"].get<double>(), p.z(), 1e-7);
  }

  // A new owner recolours the mesh even with the modes still.
  s.SetState(1, {1, 2, 4}, rot, q, 3, 2200000000ull);
  t = s.Advance();
  EXPECT_FALSE(t.update.empty());
  // Without subscribers to the meshes none are made; they follow when there are.
  q(0) = 3e-3 / unit;
  s.SetState(1, {1, 2, 4}, rot, q, 3, 2300000000ull);
  EXPECT_TRUE(s.Advance(false).update.empty());
  s.SetState(1, {1, 2, 4}, rot, q, 3, 2400000000ull);
  EXPECT_FALSE(s.Advance(true).update.empty());
}

TEST(SceneChannels, AStateBeforeItsModelGetsItsMeshWhenTheModelComes) {
  SceneChannels s;
  s.SetState(8, {0, 0, 1}, Eigen::Quaterniond::Identity(), Eigen::VectorXd::Zero(12), 1, 1);
  SceneChannels::Tick t = s.Advance();
  EXPECT_FALSE(t.transforms.empty());
  EXPECT_TRUE(t.update.empty());
  s.SetModel(8, Model(8, 12));
  t = s.Advance();
  EXPECT_FALSE(t.update.empty());
}

TEST(SceneChannels, SchemasAreJson) {
  for (const std::string& schema :
       {SceneUpdateSchema(), FrameTransformsSchema(), ObjectModelSchema()}) {
    const json j = json::parse(schema);
    EXPECT_EQ(j["type"], "object");
  }
  EXPECT_EQ(json::parse(SceneUpdateSchema())["title"], "foxglove.SceneUpdate");
}

}  // namespace
}  // namespace dsim::bridge
