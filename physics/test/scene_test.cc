#include "physics/scene.h"

#include <gtest/gtest.h>

#include <string>

namespace dsim {
namespace {

const char* kValid = R"(
dt: 0.002
gravity: [0, 0, -9.81]
floor: {height: 0.0}
bounds: {min: [-10, -10, -1], max: [10, 10, 10]}
objects:
  - id: 1
    shape: {size: [0.1, 0.1, 0.2], exponents: [1.0, 1.0]}
    material: {density: 1000, youngs_modulus: 2.0e5, poisson_ratio: 0.3, damping: [0.0, 0.01]}
    modes: 12
    mesh: {vertices: 182}
    spikes: {count: 0, height: 0.0}
    position: [0, 0, 0.5]
    orientation: [1, 0, 0, 0]
    velocity: [0, 0, 0]
    angular_velocity: [0, 0, 0]
    fixed: false
  - id: 2
    shape: {size: [0.1, 0.1, 0.1], exponents: [0.5, 1.0]}
    position: [0, 0, 1.0]
constraints:
  - {type: point_to_point, a: 1, point_a: [0, 0, 0.2], b: 2, point_b: [0, 0, -0.2], stiffness: 500, delete_at_step: 300}
  - {type: point_position, a: 2, point_a: [0, 0, 0], target: [0, 0, 1], stiffness: 500}
sensors:
  - {id: 1, object: 2}
)";

TEST(Scene, ParsesTheDesignExample) {
  const SceneConfig s = ParseScene(kValid, "example.yaml");
  EXPECT_EQ(s.objects.size(), 2u);
  EXPECT_TRUE(s.has_floor);
  EXPECT_TRUE(s.has_bounds);
  EXPECT_DOUBLE_EQ(s.objects[0].description.material.rayleigh_beta, 0.01);
  EXPECT_EQ(s.objects[1].description.modes, 12);           // default
  EXPECT_EQ(s.objects[1].description.mesh_vertices, 182);  // default
  EXPECT_DOUBLE_EQ(s.objects[1].description.shape.e1, 0.5);
  ASSERT_EQ(s.constraints.size(), 2u);
  EXPECT_EQ(s.constraints[0].delete_at_step, 300);
  EXPECT_EQ(s.constraints[1].type, ConstraintType::kPointPosition);
  EXPECT_EQ(s.sensors.at(0).object, 2);
}

// Returns the message of the SceneError thrown for `text`.
std::string ErrorOf(const std::string& text) {
  try {
    ParseScene(text, "bad.yaml");
  } catch (const SceneError& e) {
    return e.what();
  }
  return "(no error)";
}

std::string Replace(std::string text, const std::string& from, const std::string& to) {
  const auto pos = text.find(from);
  EXPECT_NE(pos, std::string::npos) << from;
  return text.replace(pos, from.size(), to);
}

TEST(Scene, ErrorsNameTheFileTheObjectAndTheField) {
  EXPECT_EQ(ErrorOf(Replace(kValid, "size: [0.1, 0.1, 0.2]", "size: [0.1, -0.1, 0.2]")),
            "bad.yaml: objects[0] (id 1): shape.size[1] must be > 0 m, got -0.1");
  EXPECT_EQ(ErrorOf(Replace(kValid, "exponents: [0.5, 1.0]", "exponents: [0.5, 2.5]")),
            "bad.yaml: objects[1] (id 2): shape.exponents must be in [0.1, 2], got 2.5");
  EXPECT_EQ(ErrorOf(Replace(kValid, "b: 2, point_b", "b: 42, point_b")),
            "bad.yaml: constraints[0]: b: unknown object id 42; objects are 1..2");
  EXPECT_EQ(ErrorOf(Replace(kValid, "    position: [0, 0, 1.0]\n", "")),
            "bad.yaml: objects[1] (id 2): missing required key 'position'");
  EXPECT_EQ(
      ErrorOf(Replace(kValid, "    shape: {size: [0.1, 0.1, 0.1], exponents: [0.5, 1.0]}\n", "")),
      "bad.yaml: objects[1] (id 2): missing required key 'shape'");
  EXPECT_EQ(ErrorOf(Replace(kValid, "modes: 12", "modes: 80")),
            "bad.yaml: objects[0] (id 1): modes must be in 0..75 (one 27-node element has 75 "
            "deformation modes), got 80");
  EXPECT_EQ(ErrorOf(Replace(kValid, "poisson_ratio: 0.3", "poisson_ratio: 0.5")),
            "bad.yaml: objects[0] (id 1): material.poisson_ratio must be in [0, 0.5), got 0.5");
  EXPECT_EQ(ErrorOf(Replace(kValid, "density: 1000", "density: lots")),
            "bad.yaml: objects[0] (id 1): material.density must be a number, got 'lots'");
  EXPECT_EQ(ErrorOf(Replace(kValid, "  - id: 2", "  - id: 1")),
            "bad.yaml: objects[1] (id 1): duplicate object id 1");
  EXPECT_EQ(ErrorOf(Replace(kValid, "{id: 1, object: 2}", "{id: 1, object: 9}")),
            "bad.yaml: sensors[0]: object: unknown object id 9; objects are 1..2");
  EXPECT_EQ(ErrorOf(Replace(kValid, "orientation: [1, 0, 0, 0]", "orientation: [1, 1, 0, 0]")),
            "bad.yaml: objects[0] (id 1): orientation [w, x, y, z] must be a unit quaternion, has "
            "norm 1.41421");
  EXPECT_EQ(ErrorOf(Replace(kValid, "modes: 12", "modez: 12")).substr(0, 62),
            "bad.yaml: objects[0] (id 1): unknown key 'modez' (known keys: ");
  EXPECT_EQ(ErrorOf(Replace(kValid, "type: point_position", "type: hinge")),
            "bad.yaml: constraints[1]: type must be point_position or point_to_point, got 'hinge'");
  EXPECT_EQ(ErrorOf(Replace(kValid, "position: [0, 0, 0.5]", "position: [0, 0, 50]")),
            "bad.yaml: objects[0] (id 1): position is outside bounds");
  EXPECT_EQ(ErrorOf(Replace(kValid, "vertices: 182", "vertices: 13")),
            "bad.yaml: objects[0] (id 1): mesh.vertices = 13 cannot be sampled: vertices - 2 must "
            "be rings x "
            "segments with rings >= 2 and segments >= 3 (e.g. 26, 42, 102, 182, 402)");
  EXPECT_EQ(ErrorOf(Replace(kValid, "dt: 0.002", "dt: -1")),
            "bad.yaml: dt must be in (0, 0.1] s, got -1");
  EXPECT_EQ(ErrorOf(Replace(kValid, "stiffness: 500}", "stiffness: .nan}")),
            "bad.yaml: constraints[1]: stiffness must be finite, got .nan");
}

TEST(Scene, UnknownInstrumentsAreRefused) {
  const std::string yaml =
      "objects:\n  - {id: 1, shape: {size: [0.1, 0.1, 0.1], exponents: [1, 1]}, position: [0, 0, "
      "1], instrument: kazoo}\n";
  try {
    ParseScene(yaml, "kit.yaml");
    ADD_FAILURE() << "no error";
  } catch (const SceneError& e) {
    EXPECT_NE(
        std::string(e.what()).find("instrument: must be snare, tom, cymbal or bell, got 'kazoo'"),
        std::string::npos)
        << e.what();
  }
}

TEST(Scene, SyntaxErrorsGiveTheLine) {
  const std::string msg = ErrorOf("dt: 0.002\nobjects:\n  - id: 1\n   shape: [");
  EXPECT_EQ(msg.rfind("bad.yaml:4:", 0), 0u) << msg;
  EXPECT_NE(msg.find("YAML syntax error"), std::string::npos) << msg;
  EXPECT_EQ(ErrorOf(""), "bad.yaml: the file is empty");
  EXPECT_EQ(ErrorOf("dt: 0.002\n"), "bad.yaml: missing required key 'objects'");
}

TEST(Scene, MissingFileIsAClearError) {
  try {
    LoadSceneFile("/nonexistent/scene.yaml");
    FAIL();
  } catch (const SceneError& e) {
    EXPECT_STREQ(e.what(), "/nonexistent/scene.yaml: cannot open scene file");
  }
}

}  // namespace
}  // namespace dsim
