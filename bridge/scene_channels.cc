#include "bridge/scene_channels.h"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <stdexcept>

#include "common/json_util.h"

namespace dsim::bridge {
namespace {

// ModalState carries 12 modal amplitudes (idl/ModalState.idl).
constexpr int kModalStateModes = 12;

// The shortest text that reads back as the same float (values here are float on the wire).
void AppendFloat(std::string& out, double v) {
  if (!std::isfinite(v)) {
    AppendJsonNumber(out, v);  // the project's strings for non-finite values
    return;
  }
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof(buf), static_cast<float>(v));
  out.append(buf, r.ptr);
}

void AppendTime(std::string& out, uint64_t ns) {
  out += "{\"sec\":" + std::to_string(ns / 1000000000ull) +
         ",\"nsec\":" + std::to_string(ns % 1000000000ull) + "}";
}

void AppendVec(std::string& out, const char* x, const char* y, const char* z,
               const Eigen::Vector3d& v) {
  out += "{\"";
  out += x;
  out += "\":";
  AppendFloat(out, v.x());
  out += ",\"";
  out += y;
  out += "\":";
  AppendFloat(out, v.y());
  out += ",\"";
  out += z;
  out += "\":";
  AppendFloat(out, v.z());
  out += "}";
}

void AppendQuat(std::string& out, const Eigen::Quaterniond& q) {
  out += "{\"x\":";
  AppendFloat(out, q.x());
  out += ",\"y\":";
  AppendFloat(out, q.y());
  out += ",\"z\":";
  AppendFloat(out, q.z());
  out += ",\"w\":";
  AppendFloat(out, q.w());
  out += "}";
}

// The triangles' vertex indices, three per triangle, comma-separated.
void AppendIndices(std::string& out, const SurfaceMesh& mesh) {
  bool first = true;
  for (const auto& t : mesh.triangles) {
    for (int i : t) {
      if (!first) out += ',';
      first = false;
      out += std::to_string(i);
    }
  }
}

std::string FrameOf(int id) { return "obj/" + std::to_string(id); }

// A distinct colour per owner node (0: none yet), RGB in [0, 1].
std::array<double, 3> OwnerColor(uint32_t owner) {
  static const double kColors[][3] = {
      {0.6, 0.6, 0.6},    {0.89, 0.29, 0.20}, {0.20, 0.51, 0.81}, {0.30, 0.69, 0.29},
      {0.60, 0.31, 0.64}, {1.00, 0.50, 0.00}, {0.10, 0.75, 0.75}, {0.90, 0.45, 0.70},
      {0.65, 0.34, 0.16}, {0.55, 0.75, 0.10},
  };
  const uint32_t n = sizeof(kColors) / sizeof(kColors[0]);
  const uint32_t k = owner == 0 ? 0 : 1 + (owner - 1) % (n - 1);
  return {kColors[k][0], kColors[k][1], kColors[k][2]};
}

// The modes a client can drive from ModalState.
int WireModes(const ObjectModel& m) { return std::min(m.mode_count(), kModalStateModes); }

Eigen::VectorXd Displacement(const ObjectModel& m, const Eigen::VectorXd& modes) {
  const int k = std::min<int>(WireModes(m), static_cast<int>(modes.size()));
  if (k == 0) return Eigen::VectorXd::Zero(m.vertex_modes().rows());
  return m.vertex_modes().leftCols(k) * modes.head(k);
}

}  // namespace

SceneChannels::SceneChannels(double vertex_tolerance_m) : tolerance_(vertex_tolerance_m) {
  if (!(vertex_tolerance_m >= 0)) throw std::invalid_argument("vertex tolerance must be >= 0 m");
}

void SceneChannels::SetModel(int id, std::shared_ptr<const ObjectModel> model) {
  if (!model) throw std::invalid_argument("object " + std::to_string(id) + ": no model");
  Object& o = objects_[id];
  if (o.model != model) {
    o.model = std::move(model);
    o.mesh_sent = false;
    if (o.has_state) o.new_state = true;
  }
}

bool SceneChannels::HasModel(int id) const {
  const auto it = objects_.find(id);
  return it != objects_.end() && it->second.model != nullptr;
}

std::string SceneChannels::ObjectModelJson(int id) const {
  const auto it = objects_.find(id);
  if (it == objects_.end() || !it->second.model)
    throw std::logic_error("object " + std::to_string(id) + " has no model");
  const ObjectModel& m = *it->second.model;
  const Eigen::Matrix3Xd& X = m.rest_vertices();
  std::string out = "{\"object_id\":" + std::to_string(id) + ",\"vertices\":[";
  for (int v = 0; v < X.cols(); ++v) {
    for (int a = 0; a < 3; ++a) {
      if (v + a > 0) out += ',';
      AppendFloat(out, X(a, v));
    }
  }
  out += "],\"indices\":[";
  AppendIndices(out, m.mesh());
  out += "],\"modes\":[";
  for (int k = 0; k < WireModes(m); ++k) {
    out += k ? ",[" : "[";
    for (int r = 0; r < m.vertex_modes().rows(); ++r) {
      if (r) out += ',';
      AppendFloat(out, m.vertex_modes()(r, k));
    }
    out += "]";
  }
  out += "],\"is_fixed\":";
  out += m.fixed() ? "true" : "false";
  out += "}";
  return out;
}

void SceneChannels::SetState(int id, const Eigen::Vector3d& p_WB, const Eigen::Quaterniond& q_WB,
                             const Eigen::VectorXd& modes, uint32_t owner, uint64_t timestamp_ns) {
  Object& o = objects_[id];
  o.has_state = true;
  o.new_state = true;
  o.p_WB = p_WB;
  o.q_WB = q_WB;
  o.modes = modes;
  o.owner = owner;
  o.timestamp_ns = timestamp_ns;
}

std::string SceneChannels::EntityJson(int id, const Object& o, const Eigen::VectorXd& u) const {
  const ObjectModel& m = *o.model;
  const Eigen::Matrix3Xd& X = m.rest_vertices();
  std::string out = "{\"timestamp\":";
  AppendTime(out, o.timestamp_ns);
  out += ",\"frame_id\":\"" + FrameOf(id) + "\",\"id\":\"" + FrameOf(id) +
         "\",\"lifetime\":{\"sec\":0,\"nsec\":0},\"frame_locked\":true,\"metadata\":[{\"key\":"
         "\"owner_node\",\"value\":\"" +
         std::to_string(o.owner) +
         "\"}],\"arrows\":[],\"cubes\":[],\"spheres\":[],\"cylinders\":[],\"lines\":[],"
         "\"triangles\":[{\"pose\":{"
         "\"position\":{\"x\":0,\"y\":0,\"z\":0},\"orientation\":{\"x\":0,\"y\":0,\"z\":0,\"w\":1}}"
         ",\"points\":[";
  for (int v = 0; v < X.cols(); ++v) {
    if (v) out += ',';
    AppendVec(out, "x", "y", "z", X.col(v) + u.segment<3>(3 * v));
  }
  const auto c = OwnerColor(o.owner);
  out += "],\"color\":";
  AppendVec(out, "r", "g", "b", {c[0], c[1], c[2]});
  out.back() = ',';
  out += "\"a\":1},\"colors\":[],\"indices\":[";
  AppendIndices(out, m.mesh());
  out += "]}],\"texts\":[],\"models\":[]}";
  return out;
}

SceneChannels::Tick SceneChannels::Advance(bool with_entities) {
  Tick t;
  std::string transforms, entities;
  for (auto& [id, o] : objects_) {
    if (!o.new_state || !o.has_state) continue;
    o.new_state = false;
    t.timestamp_ns = std::max(t.timestamp_ns, o.timestamp_ns);
    std::string tf = "{\"timestamp\":";
    AppendTime(tf, o.timestamp_ns);
    tf += ",\"parent_frame_id\":\"world\",\"child_frame_id\":\"" + FrameOf(id) +
          "\",\"translation\":";
    AppendVec(tf, "x", "y", "z", o.p_WB);
    tf += ",\"rotation\":";
    AppendQuat(tf, o.q_WB);
    tf += "}";
    if (!transforms.empty()) transforms += ',';
    transforms += tf;
    t.transform_per_object.emplace_back(id, "{\"transforms\":[" + tf + "]}");
    if (!o.model || !with_entities) continue;
    const Eigen::VectorXd u = Displacement(*o.model, o.modes);
    const bool moved = !o.mesh_sent || o.sent_displacement.size() != u.size() ||
                       o.owner != o.sent_owner ||
                       (u - o.sent_displacement).cwiseAbs().maxCoeff() > tolerance_;
    if (!moved) continue;
    o.mesh_sent = true;
    o.sent_displacement = u;
    o.sent_owner = o.owner;
    const std::string e = EntityJson(id, o, u);
    if (!entities.empty()) entities += ',';
    entities += e;
    t.update_per_object.emplace_back(id, "{\"deletions\":[],\"entities\":[" + e + "]}");
  }
  if (!transforms.empty()) t.transforms = "{\"transforms\":[" + transforms + "]}";
  if (!entities.empty()) t.update = "{\"deletions\":[],\"entities\":[" + entities + "]}";
  return t;
}

// JSON Schemas (draft 2020-12) of what the bridge writes; the foxglove ones follow Foxglove's
// published message definitions for these fields.
namespace {

constexpr const char* kTimeSchema =
    R"json({"type":"object","properties":{"sec":{"type":"integer","minimum":0},"nsec":{"type":"integer","minimum":0,"maximum":999999999}}})json";
constexpr const char* kVector3Schema =
    R"json({"type":"object","properties":{"x":{"type":"number"},"y":{"type":"number"},"z":{"type":"number"}}})json";
constexpr const char* kQuaternionSchema =
    R"json({"type":"object","properties":{"x":{"type":"number"},"y":{"type":"number"},"z":{"type":"number"},"w":{"type":"number"}}})json";

std::string Subst(std::string s) {
  auto replace = [&s](const std::string& from, const std::string& to) {
    for (size_t p = s.find(from); p != std::string::npos; p = s.find(from, p + to.size()))
      s.replace(p, from.size(), to);
  };
  replace("$TIME", kTimeSchema);
  replace("$VEC3", kVector3Schema);
  replace("$QUAT", kQuaternionSchema);
  return s;
}

}  // namespace

std::string SceneUpdateSchema() {
  return Subst(
      R"json({"title":"foxglove.SceneUpdate","description":"An update to the entities displayed in a 3D scene","type":"object",
"properties":{
"deletions":{"type":"array","items":{"type":"object","properties":{"timestamp":$TIME,"type":{"type":"integer","enum":[0,1]},"id":{"type":"string"}}}},
"entities":{"type":"array","items":{"title":"foxglove.SceneEntity","type":"object","properties":{
"timestamp":$TIME,"frame_id":{"type":"string"},"id":{"type":"string"},"lifetime":$TIME,"frame_locked":{"type":"boolean"},
"metadata":{"type":"array","items":{"type":"object","properties":{"key":{"type":"string"},"value":{"type":"string"}}}},
"arrows":{"type":"array"},"cubes":{"type":"array"},"spheres":{"type":"array"},"cylinders":{"type":"array"},"lines":{"type":"array"},
"triangles":{"type":"array","items":{"title":"foxglove.TriangleListPrimitive","type":"object","properties":{
"pose":{"type":"object","properties":{"position":$VEC3,"orientation":$QUAT}},
"points":{"type":"array","items":$VEC3},
"color":{"type":"object","properties":{"r":{"type":"number"},"g":{"type":"number"},"b":{"type":"number"},"a":{"type":"number"}}},
"colors":{"type":"array"},
"indices":{"type":"array","items":{"type":"integer","minimum":0}}}}},
"texts":{"type":"array"},"models":{"type":"array"}}}}}})json");
}

std::string FrameTransformsSchema() {
  return Subst(
      R"json({"title":"foxglove.FrameTransforms","description":"An array of FrameTransform messages","type":"object",
"properties":{"transforms":{"type":"array","items":{"title":"foxglove.FrameTransform","type":"object","properties":{
"timestamp":$TIME,"parent_frame_id":{"type":"string"},"child_frame_id":{"type":"string"},"translation":$VEC3,"rotation":$QUAT}}}}})json");
}

std::string ObjectModelSchema() {
  return R"json({"title":"dsim.ObjectModel","description":"One object's surface mesh and modal displacements in its body frame (m); vertex v deformed by ModalState amplitudes q: p_v = vertices[3v..3v+2] + sum_k q_k modes[k][3v..3v+2]","type":"object",
"properties":{"object_id":{"type":"integer","minimum":1},
"vertices":{"type":"array","items":{"type":"number"},"description":"rest positions x,y,z per vertex, body frame (m)"},
"indices":{"type":"array","items":{"type":"integer","minimum":0},"description":"triangles, three vertex indices each"},
"modes":{"type":"array","items":{"type":"array","items":{"type":"number"}},"description":"per kept mode k (ModalState.modes[k]): dx,dy,dz per vertex per unit amplitude (m / (m sqrt(kg)))"},
"is_fixed":{"type":"boolean"}},
"required":["object_id","vertices","indices","modes","is_fixed"]})json";
}

}  // namespace dsim::bridge
