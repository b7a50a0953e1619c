#include "physics/scene.h"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <fstream>
#include <set>
#include <sstream>

namespace dsim {
namespace {

std::string Num(double v) {
  std::ostringstream os;
  os << v;
  return os.str();
}

// Parsing context: "file: objects[2] (id 3): " prefixes.
class Parser {
 public:
  explicit Parser(std::string source) : source_(std::move(source)) {}

  [[noreturn]] void Fail(const std::string& where, const std::string& what) const {
    throw SceneError(source_ + ": " + (where.empty() ? "" : where + ": ") + what);
  }

  void CheckKeys(const YAML::Node& node, const std::string& where,
                 const std::set<std::string>& allowed) const {
    if (!node.IsMap()) Fail(where, "must be a mapping");
    for (const auto& kv : node) {
      const std::string key = kv.first.as<std::string>();
      if (!allowed.count(key)) {
        std::string list;
        for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
        Fail(where, "unknown key '" + key + "' (known keys: " + list + ")");
      }
    }
  }

  double Scalar(const YAML::Node& node, const std::string& where, const std::string& field) const {
    if (!node.IsScalar()) Fail(where, field + " must be a number");
    try {
      const double v = node.as<double>();
      if (!std::isfinite(v)) Fail(where, field + " must be finite, got " + node.Scalar());
      return v;
    } catch (const YAML::Exception&) {
      Fail(where, field + " must be a number, got '" + node.Scalar() + "'");
    }
  }

  int64_t Integer(const YAML::Node& node, const std::string& where,
                  const std::string& field) const {
    if (!node.IsScalar()) Fail(where, field + " must be an integer");
    try {
      return node.as<int64_t>();
    } catch (const YAML::Exception&) {
      Fail(where, field + " must be an integer, got '" + node.Scalar() + "'");
    }
  }

  bool Bool(const YAML::Node& node, const std::string& where, const std::string& field) const {
    try {
      return node.as<bool>();
    } catch (const YAML::Exception&) {
      Fail(where, field + " must be true or false");
    }
  }

  template <int N>
  Eigen::Matrix<double, N, 1> Vector(const YAML::Node& node, const std::string& where,
                                     const std::string& field) const {
    if (!node.IsSequence() || node.size() != N) {
      Fail(where, field + " must be a list of " + std::to_string(N) + " numbers");
    }
    Eigen::Matrix<double, N, 1> v;
    for (int i = 0; i < N; ++i)
      v[i] = Scalar(node[i], where, field + "[" + std::to_string(i) + "]");
    return v;
  }

  const YAML::Node Require(const YAML::Node& node, const std::string& key,
                           const std::string& where) const {
    const YAML::Node child = node[key];
    if (!child) Fail(where, "missing required key '" + key + "'");
    return child;
  }

  const std::string& source() const { return source_; }

 private:
  std::string source_;
};

ObjectConfig ParseObject(const Parser& p, const YAML::Node& n, int index) {
  std::string where = "objects[" + std::to_string(index) + "]";
  if (!n.IsMap()) p.Fail(where, "must be a mapping");
  ObjectConfig o;
  const int64_t id = p.Integer(p.Require(n, "id", where), where, "id");
  if (id < 1 || id > 0x7fffffff)
    p.Fail(where, "id must be in 1..2147483647, got " + std::to_string(id));
  o.description.id = static_cast<int>(id);
  where += " (id " + std::to_string(id) + ")";
  p.CheckKeys(n, where,
              {"id", "name", "shape", "material", "modes", "mesh", "spikes", "position",
               "orientation", "velocity", "angular_velocity", "fixed", "instrument"});
  if (n["name"]) o.name = n["name"].as<std::string>();

  const YAML::Node shape = p.Require(n, "shape", where);
  p.CheckKeys(shape, where + ": shape", {"size", "exponents"});
  o.description.shape.size =
      p.Vector<3>(p.Require(shape, "size", where + ": shape"), where, "shape.size");
  const Eigen::Vector2d e =
      p.Vector<2>(p.Require(shape, "exponents", where + ": shape"), where, "shape.exponents");
  o.description.shape.e1 = e[0];
  o.description.shape.e2 = e[1];

  if (const YAML::Node m = n["material"]) {
    p.CheckKeys(m, where + ": material", {"density", "youngs_modulus", "poisson_ratio", "damping"});
    auto& mat = o.description.material;
    if (m["density"]) mat.density = p.Scalar(m["density"], where, "material.density");
    if (m["youngs_modulus"])
      mat.youngs_modulus = p.Scalar(m["youngs_modulus"], where, "material.youngs_modulus");
    if (m["poisson_ratio"])
      mat.poisson_ratio = p.Scalar(m["poisson_ratio"], where, "material.poisson_ratio");
    if (m["damping"]) {
      const Eigen::Vector2d d = p.Vector<2>(m["damping"], where, "material.damping");
      mat.rayleigh_alpha = d[0];
      mat.rayleigh_beta = d[1];
    }
  }
  if (n["modes"]) o.description.modes = static_cast<int>(p.Integer(n["modes"], where, "modes"));
  if (const YAML::Node mesh = n["mesh"]) {
    p.CheckKeys(mesh, where + ": mesh", {"vertices"});
    if (mesh["vertices"]) {
      o.description.mesh_vertices =
          static_cast<int>(p.Integer(mesh["vertices"], where, "mesh.vertices"));
    }
  }
  if (const YAML::Node spikes = n["spikes"]) {
    p.CheckKeys(spikes, where + ": spikes", {"count", "height"});
    if (spikes["count"])
      o.description.spike_count =
          static_cast<int>(p.Integer(spikes["count"], where, "spikes.count"));
    if (spikes["height"])
      o.description.spike_height = p.Scalar(spikes["height"], where, "spikes.height");
  }
  o.position = p.Vector<3>(p.Require(n, "position", where), where, "position");
  if (n["orientation"]) {
    const Eigen::Vector4d q = p.Vector<4>(n["orientation"], where, "orientation");
    if (std::abs(q.norm() - 1.0) > 1e-3) {
      p.Fail(where,
             "orientation [w, x, y, z] must be a unit quaternion, has norm " + Num(q.norm()));
    }
    o.orientation = Eigen::Quaterniond(q[0], q[1], q[2], q[3]).normalized();
  }
  if (n["velocity"]) o.velocity = p.Vector<3>(n["velocity"], where, "velocity");
  if (n["angular_velocity"])
    o.angular_velocity = p.Vector<3>(n["angular_velocity"], where, "angular_velocity");
  if (n["fixed"]) o.description.fixed = p.Bool(n["fixed"], where, "fixed");
  if (const YAML::Node inst = n["instrument"]) {
    o.instrument = inst.as<std::string>("");
    if (o.instrument != "snare" && o.instrument != "tom" && o.instrument != "cymbal" &&
        o.instrument != "bell") {
      p.Fail(where + ": instrument",
             "must be snare, tom, cymbal or bell, got '" + o.instrument + "'");
    }
  }
  try {
    ValidateObjectDescription(o.description);
  } catch (const std::invalid_argument& ex) {
    p.Fail(where, ex.what());
  }
  return o;
}

ConstraintConfig ParseConstraint(const Parser& p, const YAML::Node& n, int index) {
  const std::string where = "constraints[" + std::to_string(index) + "]";
  p.CheckKeys(n, where,
              {"type", "a", "point_a", "b", "point_b", "target", "stiffness", "damping",
               "damping_ratio", "delete_at_step"});
  ConstraintConfig c;
  const std::string type = p.Require(n, "type", where).as<std::string>();
  if (type == "point_position") {
    c.type = ConstraintType::kPointPosition;
    c.target = p.Vector<3>(p.Require(n, "target", where), where, "target");
    if (n["b"] || n["point_b"])
      p.Fail(where, "a point_position constraint takes no 'b' or 'point_b'");
  } else if (type == "point_to_point") {
    c.type = ConstraintType::kPointToPoint;
    c.b = static_cast<int>(p.Integer(p.Require(n, "b", where), where, "b"));
    if (n["point_b"]) c.point_b = p.Vector<3>(n["point_b"], where, "point_b");
    if (n["target"]) p.Fail(where, "a point_to_point constraint takes no 'target'");
  } else {
    p.Fail(where, "type must be point_position or point_to_point, got '" + type + "'");
  }
  c.a = static_cast<int>(p.Integer(p.Require(n, "a", where), where, "a"));
  if (n["point_a"]) c.point_a = p.Vector<3>(n["point_a"], where, "point_a");
  if (n["stiffness"]) c.stiffness = p.Scalar(n["stiffness"], where, "stiffness");
  if (n["damping"]) c.damping = p.Scalar(n["damping"], where, "damping");
  if (n["damping_ratio"]) c.damping_ratio = p.Scalar(n["damping_ratio"], where, "damping_ratio");
  if (n["delete_at_step"])
    c.delete_at_step = p.Integer(n["delete_at_step"], where, "delete_at_step");
  return c;
}

}  // namespace

int SceneConfig::IndexOf(int id) const {
  for (size_t i = 0; i < objects.size(); ++i) {
    if (objects[i].description.id == id) return static_cast<int>(i);
  }
  return -1;
}

void ValidateScene(const SceneConfig& s) {
  const Parser p(s.source);
  if (!(s.dt > 0 && s.dt <= 0.1)) p.Fail("", "dt must be in (0, 0.1] s, got " + Num(s.dt));
  if (!s.gravity.allFinite()) p.Fail("", "gravity must be finite");
  if (s.has_bounds) {
    for (int i = 0; i < 3; ++i) {
      if (!(s.bounds_min[i] < s.bounds_max[i])) {
        p.Fail("bounds", "min[" + std::to_string(i) + "] must be < max[" + std::to_string(i) + "]");
      }
    }
  }
  const auto& c = s.contact;
  if (!(c.stiffness_scale > 0)) p.Fail("contact", "stiffness_scale must be > 0");
  if (!(c.damping_ratio >= 0)) p.Fail("contact", "damping_ratio must be >= 0");
  if (!(c.friction >= 0)) p.Fail("contact", "friction must be >= 0");
  if (!(c.slip_velocity > 0)) p.Fail("contact", "slip_velocity must be > 0");
  if (!(s.drag.linear >= 0) || !(s.drag.angular >= 0))
    p.Fail("drag", "linear and angular must be >= 0 (1/s)");
  if (s.objects.empty()) p.Fail("objects", "the scene has no objects");
  std::set<int> ids;
  for (size_t i = 0; i < s.objects.size(); ++i) {
    const auto& o = s.objects[i];
    const std::string where =
        "objects[" + std::to_string(i) + "] (id " + std::to_string(o.description.id) + ")";
    if (o.description.id < 1) p.Fail(where, "id must be >= 1");
    if (!ids.insert(o.description.id).second)
      p.Fail(where, "duplicate object id " + std::to_string(o.description.id));
    try {
      ValidateObjectDescription(o.description);
    } catch (const std::invalid_argument& ex) {
      p.Fail(where, ex.what());
    }
    if (!o.position.allFinite() || !o.velocity.allFinite() || !o.angular_velocity.allFinite()) {
      p.Fail(where, "position, velocity and angular_velocity must be finite");
    }
    if (s.has_bounds && ((o.position.array() < s.bounds_min.array()).any() ||
                         (o.position.array() > s.bounds_max.array()).any())) {
      p.Fail(where, "position is outside bounds");
    }
  }
  std::string id_range = std::to_string(*ids.begin()) + ".." + std::to_string(*ids.rbegin());
  for (size_t i = 0; i < s.constraints.size(); ++i) {
    const auto& k = s.constraints[i];
    const std::string where = "constraints[" + std::to_string(i) + "]";
    if (!ids.count(k.a))
      p.Fail(where, "a: unknown object id " + std::to_string(k.a) + "; objects are " + id_range);
    if (k.type == ConstraintType::kPointToPoint) {
      if (!ids.count(k.b))
        p.Fail(where, "b: unknown object id " + std::to_string(k.b) + "; objects are " + id_range);
      if (k.a == k.b) p.Fail(where, "a and b must be different objects");
    }
    if (!(k.stiffness > 0)) p.Fail(where, "stiffness must be > 0 N/m, got " + Num(k.stiffness));
    if (!(k.damping_ratio >= 0)) p.Fail(where, "damping_ratio must be >= 0");
    if (k.delete_at_step < -1) p.Fail(where, "delete_at_step must be >= 0 (or absent)");
  }
  std::set<int> sensor_ids;
  for (size_t i = 0; i < s.sensors.size(); ++i) {
    const auto& k = s.sensors[i];
    const std::string where = "sensors[" + std::to_string(i) + "]";
    if (k.id < 1) p.Fail(where, "id must be >= 1");
    if (!sensor_ids.insert(k.id).second)
      p.Fail(where, "duplicate sensor id " + std::to_string(k.id));
    if (!ids.count(k.object))
      p.Fail(where,
             "object: unknown object id " + std::to_string(k.object) + "; objects are " + id_range);
  }
}

SceneConfig ParseScene(const std::string& text, const std::string& source) {
  const Parser p(source);
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& ex) {
    throw SceneError(source + ":" + std::to_string(ex.mark.line + 1) + ":" +
                     std::to_string(ex.mark.column + 1) + ": YAML syntax error: " + ex.msg);
  }
  if (!root || root.IsNull()) p.Fail("", "the file is empty");
  SceneConfig s;
  s.source = source;
  try {
    p.CheckKeys(root, "",
                {"dt", "gravity", "floor", "bounds", "contact", "drag", "objects", "constraints",
                 "sensors", "name", "description", "partition"});
    if (root["dt"]) s.dt = p.Scalar(root["dt"], "", "dt");
    if (const YAML::Node part = root["partition"]) {
      const std::string kind = part.IsScalar() ? part.Scalar() : "";
      if (kind == "order") {
        s.partition = PartitionKind::kOrder;
      } else if (kind == "space") {
        s.partition = PartitionKind::kSpace;
      } else {
        p.Fail("partition", "must be order or space, got '" + kind + "'");
      }
    }
    if (root["gravity"]) s.gravity = p.Vector<3>(root["gravity"], "", "gravity");
    if (const YAML::Node f = root["floor"]) {
      p.CheckKeys(f, "floor", {"height"});
      s.has_floor = true;
      if (f["height"]) s.floor_height = p.Scalar(f["height"], "floor", "height");
    }
    if (const YAML::Node b = root["bounds"]) {
      p.CheckKeys(b, "bounds", {"min", "max"});
      s.has_bounds = true;
      s.bounds_min = p.Vector<3>(p.Require(b, "min", "bounds"), "bounds", "min");
      s.bounds_max = p.Vector<3>(p.Require(b, "max", "bounds"), "bounds", "max");
    }
    if (const YAML::Node c = root["contact"]) {
      p.CheckKeys(c, "contact", {"stiffness_scale", "damping_ratio", "friction", "slip_velocity"});
      if (c["stiffness_scale"])
        s.contact.stiffness_scale = p.Scalar(c["stiffness_scale"], "contact", "stiffness_scale");
      if (c["damping_ratio"])
        s.contact.damping_ratio = p.Scalar(c["damping_ratio"], "contact", "damping_ratio");
      if (c["friction"]) s.contact.friction = p.Scalar(c["friction"], "contact", "friction");
      if (c["slip_velocity"])
        s.contact.slip_velocity = p.Scalar(c["slip_velocity"], "contact", "slip_velocity");
    }
    if (const YAML::Node d = root["drag"]) {
      p.CheckKeys(d, "drag", {"linear", "angular"});
      if (d["linear"]) s.drag.linear = p.Scalar(d["linear"], "drag", "linear");
      if (d["angular"]) s.drag.angular = p.Scalar(d["angular"], "drag", "angular");
    }
    const YAML::Node objects = p.Require(root, "objects", "");
    if (!objects.IsSequence()) p.Fail("objects", "must be a list");
    for (size_t i = 0; i < objects.size(); ++i)
      s.objects.push_back(ParseObject(p, objects[i], static_cast<int>(i)));
    if (const YAML::Node cs = root["constraints"]) {
      if (!cs.IsSequence()) p.Fail("constraints", "must be a list");
      for (size_t i = 0; i < cs.size(); ++i)
        s.constraints.push_back(ParseConstraint(p, cs[i], static_cast<int>(i)));
    }
    if (const YAML::Node ss = root["sensors"]) {
      if (!ss.IsSequence()) p.Fail("sensors", "must be a list");
      for (size_t i = 0; i < ss.size(); ++i) {
        const std::string where = "sensors[" + std::to_string(i) + "]";
        p.CheckKeys(ss[i], where, {"id", "object"});
        SensorConfig k;
        k.id = static_cast<int>(p.Integer(p.Require(ss[i], "id", where), where, "id"));
        k.object = static_cast<int>(p.Integer(p.Require(ss[i], "object", where), where, "object"));
        s.sensors.push_back(k);
      }
    }
  } catch (const YAML::Exception& ex) {
    throw SceneError(source + ":" + std::to_string(ex.mark.line + 1) + ": " + ex.msg);
  }
  ValidateScene(s);
  return s;
}

SceneConfig LoadSceneFile(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw SceneError(path + ": cannot open scene file");
  std::stringstream ss;
  ss << in.rdbuf();
  return ParseScene(ss.str(), path);
}

}  // namespace dsim
