#include "render_node/offline.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>

#include "common/stats.h"
#include "physics/scene.h"
#include "physics/world.h"

namespace dsim::render {
namespace {

using Clock = std::chrono::steady_clock;

struct StateLineData {
  double t = 0;
  int64_t line = 0;
  Frame frame;
};

Eigen::VectorXd ReadNumbers(const nlohmann::json& a, size_t n, const std::string& what,
                            const std::string& where) {
  if (!a.is_array() || (n != SIZE_MAX && a.size() != n)) {
    throw std::invalid_argument(where + ": " + what + " must be an array of " +
                                (n == SIZE_MAX ? "numbers" : std::to_string(n) + " numbers"));
  }
  Eigen::VectorXd v(static_cast<Eigen::Index>(a.size()));
  for (size_t k = 0; k < a.size(); ++k) {
    if (!a[k].is_number())
      throw std::invalid_argument(where + ": " + what + "[" + std::to_string(k) +
                                  "] is not a number");
    v[static_cast<Eigen::Index>(k)] = a[k].get<double>();
    if (!std::isfinite(v[static_cast<Eigen::Index>(k)]))
      throw std::invalid_argument(where + ": " + what + " is not finite");
  }
  return v;
}

}  // namespace

std::string FrameName(int k) {
  char name[32];
  std::snprintf(name, sizeof(name), "frame_%06d.png", k);
  return name;
}

OfflineResult RenderStatesFile(const OfflineOptions& options) {
  if (!(options.fps > 0) || !std::isfinite(options.fps) || options.fps > 10000) {
    throw std::invalid_argument("--fps must be in (0, 10000], got " + std::to_string(options.fps));
  }
  const SceneConfig scene = LoadSceneFile(options.scene_path);
  const World world(scene);  // the models, exactly as the physics derives them
  std::map<int, int> index_of;
  for (int i = 0; i < world.body_count(); ++i) index_of[world.body(i).id] = i;

  std::ifstream in(options.states_path);
  if (!in) throw std::invalid_argument("cannot read --states " + options.states_path);
  std::error_code ec;
  std::filesystem::create_directories(options.out_dir, ec);
  if (ec || !std::filesystem::is_directory(options.out_dir)) {
    throw std::invalid_argument("cannot create --out " + options.out_dir +
                                (ec ? ": " + ec.message() : ""));
  }

  RenderOptions ro = options.render;
  ro.floor = scene.has_floor;
  ro.floor_height_m = scene.floor_height;
  if (options.camera_from_scene && world.body_count() > 0) {
    Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e300), hi = Eigen::Vector3d::Constant(-1e300);
    for (int i = 0; i < world.body_count(); ++i) {
      const Body& b = world.body(i);
      const double r = b.model->bounding_radius();
      lo = lo.cwiseMin(b.state.p_WB - Eigen::Vector3d::Constant(r));
      hi = hi.cwiseMax(b.state.p_WB + Eigen::Vector3d::Constant(r));
    }
    if (scene.has_floor) lo.z() = std::min(lo.z(), scene.floor_height);
    ro.camera = Camera::Framing(lo, hi, static_cast<double>(ro.width) / ro.height);
  }
  Renderer renderer(ro);

  auto parse = [&](const std::string& text, int64_t line_no) {
    const std::string where = options.states_path + ":" + std::to_string(line_no);
    nlohmann::json j;
    try {
      j = nlohmann::json::parse(text);
    } catch (const std::exception& e) {
      throw std::invalid_argument(where + ": not a JSON line (" + std::string(e.what()) + ")");
    }
    if (!j.is_object() || !j.contains("t") || !j["t"].is_number() || !j.contains("objects") ||
        !j["objects"].is_array()) {
      throw std::invalid_argument(
          where + ": a state line needs \"t\" (s) and \"objects\" (see docs/file_formats.md)");
    }
    StateLineData s;
    s.t = j["t"].get<double>();
    s.line = line_no;
    if (!std::isfinite(s.t)) throw std::invalid_argument(where + ": t is not finite");
    for (const auto& o : j["objects"]) {
      if (!o.is_object() || !o.contains("id") || !o["id"].is_number_integer()) {
        throw std::invalid_argument(where + ": every object needs an integer \"id\"");
      }
      const int id = o["id"].get<int>();
      auto it = index_of.find(id);
      if (it == index_of.end()) {
        throw std::invalid_argument(where + ": object " + std::to_string(id) +
                                    " is not in the scene " + options.scene_path);
      }
      const std::string status = o.contains("status") && o["status"].is_string()
                                     ? o["status"].get<std::string>()
                                     : "active";
      if (status != "active") continue;  // removed, out of bounds or non-finite: not drawn
      const Body& b = world.body(it->second);
      const std::string what = "object " + std::to_string(id) + " ";
      DrawObject d;
      d.model = b.model;
      d.p_WB = ReadNumbers(o.value("position", nlohmann::json()), 3, what + "position", where);
      const Eigen::VectorXd q =
          ReadNumbers(o.value("orientation", nlohmann::json()), 4, what + "orientation", where);
      if (std::abs(q.norm() - 1.0) > 1e-3)
        throw std::invalid_argument(where + ": " + what + "orientation is not a unit quaternion");
      d.q_WB = Eigen::Quaterniond(q[0], q[1], q[2], q[3]).normalized();
      d.modes = o.contains("modes")
                    ? ReadNumbers(o["modes"], static_cast<size_t>(b.model->mode_count()),
                                  what + "modes", where)
                    : Eigen::VectorXd::Zero(b.model->mode_count());
      d.color = PaletteColor(id);
      s.frame.objects.push_back(std::move(d));
    }
    return s;
  };

  OfflineResult result;
  std::vector<double> frame_ms;
  const auto start = Clock::now();
  auto emit = [&](const StateLineData& s) {
    const auto t0 = Clock::now();
    renderer.Render(s.frame);
    WritePng(renderer.Capture(),
             (std::filesystem::path(options.out_dir) / FrameName(++result.frames)).string());
    frame_ms.push_back(std::chrono::duration<double, std::milli>(Clock::now() - t0).count());
  };

  const double period = 1.0 / options.fps;
  const double eps = 1e-6 * period;  // a millionth of a frame: the rounding of t and of --fps
  std::string text;
  int64_t line_no = 0;
  bool have = false;
  StateLineData current;
  int64_t frame_k = 0;
  double target = 0;
  while (std::getline(in, text)) {
    ++line_no;
    if (text.find_first_not_of(" \t\r") == std::string::npos) continue;
    StateLineData next = parse(text, line_no);
    if (!have) {
      result.first_t = next.t;
      target = next.t;
    } else if (next.t < current.t) {
      throw std::invalid_argument(options.states_path + ":" + std::to_string(line_no) +
                                  ": time goes backwards (" + std::to_string(next.t) + " s after " +
                                  std::to_string(current.t) + " s)");
    }
    // Frames whose time lies before this line show the latest line before it.
    while (have && next.t > target + eps) {
      emit(current);
      target = result.first_t + static_cast<double>(++frame_k) * period;
    }
    current = std::move(next);
    have = true;
  }
  if (!have) throw std::invalid_argument(options.states_path + " holds no states");
  result.last_t = current.t;
  while (target <= current.t + eps) {
    emit(current);
    target = result.first_t + static_cast<double>(++frame_k) * period;
  }
  result.wall_s = std::chrono::duration<double>(Clock::now() - start).count();
  result.frame_time_p50_ms = Percentile(frame_ms, 50);
  result.frame_time_p99_ms = Percentile(frame_ms, 99);
  return result;
}

}  // namespace dsim::render
