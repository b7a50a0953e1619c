// dsim: the user's command-line tool. Subcommands:
//   dsim run --scene F --steps N [--out states.jsonl] [--json]
//       a single-process reference run
//   dsim modes --scene F --object ID [--json]
//       modal analysis of one object
//   dsim echo TOPIC [--count N] [--timeout S]
//       samples of a topic, JSON lines
//   dsim command KIND [--object ID] [--constraint I] [--force x,y,z] ...
//       steer a running world
//   dsim predict-eval --trace F [--leads ..] [--json] [--dump DIR]
//       offline accuracy of every predictor
//   dsim calibrate --trace F [--lead L] [--out FILE] [--json]
//       fit the predictors' noise model
//   dsim render --states F --scene F --out DIR [--fps F] [--json]
//       frames of a reference run
//   dsim musicworld-eval --trace F [--drum-height H] [--json]
//   dsim musicworld-eval --trace LEFT --trace RIGHT --hits HITS [--lag S] [--json]
//       drum sounds on time, false, missed
//   dsim check --scene F [--duration S] [--json] [--history FILE]
//       a running world's invariants
//   dsim status [--duration S] [--watch] [--json]
//       the live nodes, like a top
//   dsim record --out run.db|run.mcap [--topics T,..] [--duration S] [--compression C]
//       every sample, SQLite or MCAP
//   dsim replay run.db|run.mcap [--rate X] [--topics T,..]
//       republish a recording
//   dsim info run.db|run.mcap [--json]
//       what a recording holds
//   dsim topics [--json] [--schema NAME] [--roles]
//       the topic table (idl/topics.h)
//   dsim bridge [--port P] [--address A] [--topics T,..] [--www DIR] [--scene F]
//       [--client-sensors ID,..] [--client-command] [--token FILE] [--insecure]
//       Foxglove WebSocket bridge and viewer files
// Common flags (accepted before or after the subcommand): --domain N, --qos FILE,
// --security DIR. Logs go to stderr; with --json stdout holds only the JSON. Bad input exits
// with status 2 and a one-line reason; SIGINT/SIGTERM stop a run cleanly after the current
// step, with its summary.
#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

#include <CLI/CLI.hpp>
#include <atomic>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "bridge/bridge.h"
#include "cli/check_command.h"
#include "cli/command_command.h"
#include "cli/echo_command.h"
#include "cli/predict_commands.h"
#include "cli/record_commands.h"
#include "cli/status_command.h"
#include "cli/topics_command.h"
#include "common/json_util.h"
#include "dds/participant.h"
#include "dds/process_flags.h"
#include "physics/scene.h"
#include "physics/state_io.h"
#include "physics/world.h"
#include "predictor/noise_model.h"
#include "predictor/real_hits.h"
#include "predictor/trace.h"
#include "record/recording.h"
#include "render_node/offline.h"
#include "render_node/render_flags.h"

namespace {

std::atomic<bool> g_stop{false};
extern "C" void OnSignal(int) { g_stop = true; }

constexpr int kExitBadInput = 2;
constexpr int kExitFailure = 1;

struct RunOptions {
  std::string scene;
  int64_t steps = 0;
  std::string out;
  bool json = false;
};

struct ModesOptions {
  std::string scene;
  int object = 0;
  bool json = false;
};

struct Summary {
  double mean = 0, min = INFINITY, max = -INFINITY;
  int64_t n = 0;
  void Add(double v) {
    mean += (v - mean) / static_cast<double>(++n);
    min = std::min(min, v);
    max = std::max(max, v);
  }
  nlohmann::json ToJson() const {
    return {{"mean", mean}, {"min", n ? min : 0.0}, {"max", n ? max : 0.0}};
  }
};

int Run(const RunOptions& opt) {
  dsim::SceneConfig scene = dsim::LoadSceneFile(opt.scene);
  std::unique_ptr<std::ofstream> out;
  if (!opt.out.empty()) {
    out = std::make_unique<std::ofstream>(opt.out);
    if (!*out) {
      std::fprintf(stderr, "dsim run: cannot write %s\n", opt.out.c_str());
      return kExitFailure;
    }
  }
  dsim::World world(scene);
  const double e0 = world.TotalEnergy();
  if (out) *out << dsim::StateLine(world) << '\n';
  Summary contacts, floor, dyn, col, con, points;
  const auto t0 = std::chrono::steady_clock::now();
  int64_t done = 0;
  for (; done < opt.steps && !g_stop; ++done) {
    world.Step();
    const auto& s = world.last_stats();
    contacts.Add(s.contact_pairs);
    floor.Add(s.floor_contacts);
    points.Add(s.contact_points);
    dyn.Add(s.dynamics_s);
    col.Add(s.collision_s);
    con.Add(s.constraints_s);
    if (out) *out << dsim::StateLine(world) << '\n';
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (out) {
    out->flush();
    if (!*out) {
      std::fprintf(stderr, "dsim run: writing %s failed\n", opt.out.c_str());
      return kExitFailure;
    }
  }
  int active = 0, out_of_bounds = 0, nonfinite = 0;
  for (int i = 0; i < world.body_count(); ++i) {
    switch (world.body(i).status) {
      case dsim::BodyStatus::kActive:
        ++active;
        break;
      case dsim::BodyStatus::kOutOfBounds:
        ++out_of_bounds;
        break;
      case dsim::BodyStatus::kNonFinite:
        ++nonfinite;
        break;
      case dsim::BodyStatus::kRemoved:
        break;
    }
  }
  const auto& w = world.warnings();
  nlohmann::json j = {
      {"scene", opt.scene},
      {"objects", world.body_count()},
      {"constraints", world.constraint_count()},
      {"steps", done},
      {"interrupted", done < opt.steps},
      {"dt", world.dt()},
      {"sim_time_s", world.time()},
      {"wall_s", wall},
      {"steps_per_s", done > 0 ? static_cast<double>(done) / wall : 0.0},
      {"contacts_per_step", contacts.ToJson()},
      {"floor_contacts_per_step", floor.ToJson()},
      {"contact_points_per_step", points.ToJson()},
      {"time_per_step_ms",
       {{"dynamics", dyn.mean * 1e3},
        {"collision", col.mean * 1e3},
        {"constraints", con.mean * 1e3}}},
      {"energy_j", {{"initial", e0}, {"final", world.TotalEnergy()}}},
      {"status", {{"active", active}, {"out_of_bounds", out_of_bounds}, {"non_finite", nonfinite}}},
      {"warnings",
       {{"nonfinite_states", w.nonfinite_states},
        {"out_of_bounds", w.out_of_bounds},
        {"newton_failures", w.newton_failures},
        {"stiffness_clamped", w.stiffness_clamped}}},
  };
  if (!opt.out.empty()) j["out"] = opt.out;
  if (opt.json) {
    std::cout << dsim::DumpJsonLine(j) << std::endl;
  } else {
    std::printf("dsim run: %s\n", opt.scene.c_str());
    std::printf("  %d objects, %d constraints, %lld steps of %.4g s (sim time %.3f s)%s\n",
                world.body_count(), world.constraint_count(), static_cast<long long>(done),
                world.dt(), world.time(), done < opt.steps ? ", interrupted" : "");
    std::printf("  wall time %.3f s: %.0f steps/s\n", wall, done > 0 ? done / wall : 0.0);
    std::printf("  per step: dynamics %.4f ms, collision %.4f ms, constraints %.4f ms\n",
                dyn.mean * 1e3, col.mean * 1e3, con.mean * 1e3);
    std::printf(
        "  contacting pairs per step: mean %.1f (min %.0f, max %.0f); objects on the floor: mean "
        "%.1f\n",
        contacts.mean, contacts.n ? contacts.min : 0, contacts.n ? contacts.max : 0, floor.mean);
    std::printf("  energy: %.6g J -> %.6g J\n", e0, world.TotalEnergy());
    std::printf("  objects: %d active, %d out of bounds, %d non-finite (recovered)\n", active,
                out_of_bounds, nonfinite);
    if (!opt.out.empty()) std::printf("  states: %s\n", opt.out.c_str());
  }
  return 0;
}

int Modes(const ModesOptions& opt) {
  const dsim::SceneConfig scene = dsim::LoadSceneFile(opt.scene);
  const int index = scene.IndexOf(opt.object);
  if (index < 0) {
    std::fprintf(stderr, "dsim modes: %s has no object %d\n", opt.scene.c_str(), opt.object);
    return kExitBadInput;
  }
  const dsim::ObjectModel model(scene.objects[index].description);
  const auto& basis = model.basis();
  const int kept = basis.rigid_modes + model.mode_count();
  std::vector<double> hz;
  for (int k = 0; k < kept; ++k)
    hz.push_back(std::sqrt(std::max(0.0, basis.eigenvalues(k))) / (2 * M_PI));
  nlohmann::json j = {{"object", opt.object},
                      {"frequencies_hz", hz},
                      {"rigid_modes", basis.rigid_modes},
                      {"orthonormality_residual", basis.orthonormality_residual},
                      {"stiffness_residual", basis.stiffness_residual},
                      {"deformation_modes", model.mode_count()},
                      {"mass_kg", model.mass()},
                      {"vertices", model.vertex_count()},
                      {"triangles", model.mesh().triangles.size()}};
  if (opt.json) {
    std::cout << dsim::DumpJsonLine(j) << std::endl;
    return 0;
  }
  std::printf("object %d: mass %.4g kg, %d vertices, %zu triangles\n", opt.object, model.mass(),
              model.vertex_count(), model.mesh().triangles.size());
  std::printf("  %d rigid modes, %d deformation modes kept\n", basis.rigid_modes,
              model.mode_count());
  for (int k = 0; k < kept; ++k) {
    std::printf("  mode %2d  %12.6g Hz%s\n", k + 1, hz[k],
                k < basis.rigid_modes ? "  (rigid)" : "");
  }
  std::printf("  orthonormality residual max|Phi^T M Phi - I| = %.3g\n",
              basis.orthonormality_residual);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  // Stdout carries the subcommands' output (JSON lines, CSV): logs go to stderr.
  spdlog::set_default_logger(spdlog::stderr_color_mt("dsim"));
  CLI::App app{"dsim: distributed, interactive physical simulation (command-line tool)"};
  app.require_subcommand(1);
  dsim::dds::ProcessFlags common;
  dsim::dds::AddProcessFlags(app, common);

  RunOptions run;
  CLI::App* run_cmd = app.add_subcommand("run", "single-process reference run of a scene");
  run_cmd->add_option("--scene", run.scene, "scene file (YAML)")
      ->required()
      ->check(CLI::ExistingFile);
  run_cmd->add_option("--steps", run.steps, "number of steps")
      ->required()
      ->check(CLI::Range(int64_t{0}, int64_t{1} << 40));
  run_cmd->add_option("--out", run.out, "write per-step states (JSON lines)");
  run_cmd->add_flag("--json", run.json, "print the summary as one JSON object on stdout");

  ModesOptions modes;
  CLI::App* modes_cmd = app.add_subcommand("modes", "modal frequencies and checks of one object");
  modes_cmd->add_option("--scene", modes.scene, "scene file (YAML)")
      ->required()
      ->check(CLI::ExistingFile);
  modes_cmd->add_option("--object", modes.object, "object id")->required();
  modes_cmd->add_flag("--json", modes.json, "print JSON on stdout");

  dsim::EchoOptions echo;
  CLI::App* echo_cmd = app.add_subcommand("echo", "print the samples of a topic as JSON lines");
  echo_cmd->add_option("topic", echo.topic, "topic name")
      ->required()
      ->check(CLI::IsMember(dsim::EchoTopics()));
  echo_cmd->add_option("--count", echo.count, "stop after N samples")
      ->check(CLI::NonNegativeNumber);
  echo_cmd->add_option("--timeout", echo.timeout_s, "give up after S seconds")
      ->check(CLI::NonNegativeNumber);

  dsim::CommandOptions command;
  CLI::App* command_cmd =
      app.add_subcommand("command", "steer a running world: publish one Command");
  command_cmd
      ->add_option("kind", command.kind,
                   "apply-force, delete-constraint, pause, resume, remove-object, add-object")
      ->required()
      ->check(CLI::IsMember(dsim::CommandKinds()));
  command_cmd->add_option("--object", command.object, "object id");
  command_cmd->add_option("--constraint", command.constraint,
                          "constraint index in the scene (0-based)");
  command_cmd->add_option("--force", command.force, "force in the world frame (N): x,y,z")
      ->delimiter(',')
      ->expected(3);
  command_cmd->add_option("--point", command.point, "point of application, body frame (m): x,y,z")
      ->delimiter(',')
      ->expected(3);
  command_cmd->add_option("--duration", command.duration_s, "seconds of sim time the force acts")
      ->check(CLI::Range(0.0, 3600.0));
  command_cmd->add_option("--step", command.step, "apply at this step (default: on receipt)")
      ->check(CLI::NonNegativeNumber);
  command_cmd->add_option("--scene", command.scene, "add-object: scene file describing the object")
      ->check(CLI::ExistingFile);
  command_cmd
      ->add_option("--owner", command.owner,
                   "add-object: node id that simulates it (default: the lowest live one)")
      ->check(CLI::NonNegativeNumber);
  command_cmd->add_option("--timeout", command.timeout_s, "seconds to wait for the nodes")
      ->check(CLI::PositiveNumber);

  dsim::PredictEvalOptions eval;
  CLI::App* eval_cmd =
      app.add_subcommand("predict-eval", "offline accuracy of every predictor on a trace");
  eval_cmd->add_option("--trace", eval.trace, "trace CSV (t,x,y,z[,qw,qx,qy,qz])")
      ->required()
      ->check(CLI::ExistingFile);
  eval_cmd->add_option("--leads", eval.leads, "lead times (s), comma-separated")
      ->delimiter(',')
      ->check(CLI::Range(0.0, 2.0));
  eval_cmd->add_flag("--json", eval.json, "print one JSON object on stdout");
  eval_cmd->add_option("--dump", eval.dump_dir, "write DIR/<model>.csv with t,lead,x,y,z");
  eval_cmd->add_option("--noise", eval.noise_file, "noise model (default: the shipped one)")
      ->check(CLI::ExistingFile);
  eval_cmd->add_option("--decimate", eval.decimate_hz, "thin the trace to this rate first (Hz)")
      ->check(CLI::PositiveNumber);

  dsim::CalibrateOptions calib;
  CLI::App* calib_cmd =
      app.add_subcommand("calibrate", "fit the predictors' noise model to a trace");
  calib_cmd->add_option("--trace", calib.trace, "trace CSV")->required()->check(CLI::ExistingFile);
  calib_cmd->add_option("--lead", calib.lead, "refit q for the prediction error at this lead (s)")
      ->check(CLI::Range(0.0, 2.0));
  calib_cmd->add_option("--out", calib.out, "write the noise model (YAML) here");
  calib_cmd->add_flag("--json", calib.json, "print the fits as JSON on stdout");

  dsim::HitEvalCommandOptions hit;
  CLI::App* hit_cmd = app.add_subcommand(
      "musicworld-eval", "drum sounds scheduled ahead: on time, false, missed, per method");
  hit_cmd->add_option("--trace", hit.traces, "trace CSV, z up (with --hits: left hand, then right)")
      ->required()
      ->check(CLI::ExistingFile);
  hit_cmd->add_option("--hits", hit.hits_file, "the kit's MIDI hits (t,instrument,velocity,limb)")
      ->check(CLI::ExistingFile);
  CLI::Option* lag_opt =
      hit_cmd->add_option("--lag", hit.lag_s, "tracker-to-MIDI lag (s; default: fitted per take)")
          ->check(CLI::Range(-0.2, 0.5));
  hit_cmd->add_option("--units-per-m", hit.units_per_m, "trace units per metre (with --hits)")
      ->check(CLI::PositiveNumber);
  hit_cmd
      ->add_option("--head-quantile", hit.head_quantile,
                   "each hand's head: this quantile of its lowest points at its hits")
      ->check(CLI::Range(0.0, 1.0));
  hit_cmd->add_option("--drum-height", hit.drum_height, "height of the flat drum head (m)");
  hit_cmd->add_option("--lead", hit.lead, "sound pipeline lead (s)")->check(CLI::Range(0.001, 1.0));
  hit_cmd->add_option("--noise", hit.noise_file, "noise model (default: the shipped one)")
      ->check(CLI::ExistingFile);
  hit_cmd->add_option("--dump", hit.dump_dir,
                      "write DIR/trace.csv, hits.csv and <method>.csv (the sounds)");
  hit_cmd->add_flag("--json", hit.json, "print one JSON object on stdout");

  dsim::render::OfflineOptions render;
  dsim::render::PictureFlags picture;
  bool render_json = false;
  CLI::App* render_cmd = app.add_subcommand(
      "render", "frames of a reference run (dsim run --out), one per 1/F s of sim time");
  render_cmd
      ->add_option("--states", render.states_path, "states file (JSON lines of dsim run --out)")
      ->required()
      ->check(CLI::ExistingFile);
  render_cmd->add_option("--scene", render.scene_path, "the run's scene file")
      ->required()
      ->check(CLI::ExistingFile);
  render_cmd->add_option("--out", render.out_dir, "directory for frame_000001.png, ...")
      ->required();
  render_cmd->add_option("--fps", render.fps, "frames per second of sim time")
      ->check(CLI::Range(0.001, 10000.0));
  render_cmd->add_flag("--json", render_json, "print the summary as one JSON object on stdout");
  picture.Add(*render_cmd);

  dsim::CheckOptions check;
  CLI::App* check_cmd = app.add_subcommand(
      "check", "watch a running world: one owner per object, none lost, no bad state");
  check_cmd->add_option("--scene", check.scene, "the world's scene file")
      ->required()
      ->check(CLI::ExistingFile);
  check_cmd
      ->add_option("--duration", check.duration_s,
                   "stop after S seconds (default: on SIGINT/SIGTERM)")
      ->check(CLI::NonNegativeNumber);
  check_cmd->add_option("--max-gap", check.max_gap_s, "an object unpublished this long (s) is lost")
      ->check(CLI::PositiveNumber);
  check_cmd
      ->add_option("--stale-grace", check.stale_grace_s,
                   "in-flight allowance for superseded states (s)")
      ->check(CLI::NonNegativeNumber);
  check_cmd
      ->add_option("--start-timeout", check.start_timeout_s,
                   "fail if no state arrives within S seconds")
      ->check(CLI::PositiveNumber);
  check_cmd->add_flag("--json", check.json, "print the report as one JSON line on stdout");
  check_cmd->add_option("--history", check.history,
                        "write every state, Ownership message and NodeTiming taken to FILE, one "
                        "JSON line each (times: seconds of CLOCK_REALTIME)");

  dsim::StatusOptions status;
  CLI::App* status_cmd = app.add_subcommand(
      "status", "the live nodes: step, iteration time, objects, lag behind the slowest");
  status_cmd
      ->add_option("--duration", status.duration_s,
                   "listen S seconds (default 1.5; with --watch: until stopped)")
      ->check(CLI::NonNegativeNumber);
  status_cmd->add_flag("--watch", status.watch, "print again every --interval seconds");
  status_cmd->add_option("--interval", status.interval_s, "seconds between prints with --watch")
      ->check(CLI::Range(0.05, 3600.0));
  status_cmd->add_flag("--json", status.json, "print each table as one JSON line on stdout");

  dsim::RecordOptions record;
  CLI::App* record_cmd = app.add_subcommand(
      "record", "store every sample of the topics in a recording (SQLite or MCAP)");
  record_cmd
      ->add_option("--out", record.out, "recording file to create: .db (SQLite) or .mcap (MCAP)")
      ->required();
  record_cmd->add_option("--topics", record.topics, "topics, comma-separated (default: all)")
      ->delimiter(',')
      ->check(CLI::IsMember(dsim::EchoTopics()));
  record_cmd
      ->add_option("--duration", record.duration_s,
                   "stop after S seconds (default: on SIGINT/SIGTERM)")
      ->check(CLI::NonNegativeNumber);
  record_cmd
      ->add_option("--compression", record.compression,
                   "MCAP chunk compression: zstd (default), lz4 or none")
      ->check(CLI::IsMember({"zstd", "lz4", "none"}));
  dsim::ReplayOptions replay;
  CLI::App* replay_cmd =
      app.add_subcommand("replay", "republish a recording with its original timing");
  replay_cmd->add_option("file", replay.file, "recording (dsim record --out)")
      ->required()
      ->check(CLI::ExistingFile);
  replay_cmd->add_option("--rate", replay.rate, "speed-up factor (default 1)")
      ->check(CLI::Range(0.001, 1000.0));
  replay_cmd->add_option("--topics", replay.topics, "only these topics, comma-separated")
      ->delimiter(',')
      ->check(CLI::IsMember(dsim::EchoTopics()));
  replay_cmd->add_flag("--json", replay.json, "print the summary as one JSON line on stdout");
  std::string info_file;
  bool info_json = false;
  CLI::App* info_cmd = app.add_subcommand("info", "what a recording holds, per topic");
  info_cmd->add_option("file", info_file, "recording (dsim record --out)")
      ->required()
      ->check(CLI::ExistingFile);
  info_cmd->add_flag("--json", info_json, "print it as one JSON line on stdout");

  dsim::TopicsOptions topics;
  CLI::App* topics_cmd =
      app.add_subcommand("topics", "the topics: name, type, QoS profile, writers and readers");
  topics_cmd->add_flag("--json", topics.json, "print them as one JSON array on stdout");
  topics_cmd->add_flag("--roles", topics.roles,
                       "per security role, the topics it publishes and subscribes to");
  topics_cmd->add_option("--schema", topics.schema,
                         "print this topic's IDL schema, flattened into one text");

  dsim::BridgeOptions bridge;
  CLI::App* bridge_cmd = app.add_subcommand(
      "bridge", "serve the domain to Foxglove WebSocket clients and the browser viewer");
  bridge_cmd->add_option("--port", bridge.port, "TCP port for WebSocket and HTTP (0: any free one)")
      ->check(CLI::Range(0, 65535));
  bridge_cmd->add_option("--address", bridge.address, "IP address to listen on");
  bridge_cmd
      ->add_option("--topics", bridge.topics,
                   "DDS topics to advertise, comma-separated (default: all)")
      ->delimiter(',');
  bridge_cmd
      ->add_option("--scene-rate", bridge.scene_rate_hz, "3D scene updates per second at most")
      ->check(CLI::Range(0.1, 1000.0));
  bridge_cmd
      ->add_option("--send-buffer", bridge.send_buffer_bytes,
                   "bytes a client may lag behind before its oldest data is dropped")
      ->check(CLI::Range(size_t{4096}, size_t{1} << 32));
  bridge_cmd
      ->add_option("--memory-budget", bridge.memory_budget_bytes,
                   "bytes the bridge may hold for its clients: the DDS hand-off and one send "
                   "buffer per client; clients past it are refused (HTTP 503)")
      ->check(CLI::Range(size_t{8192}, size_t{1} << 40));
  bridge_cmd
      ->add_option("--stats-interval", bridge.stats_interval_s,
                   "print a memory line (JSON) every S seconds (0: none)")
      ->check(CLI::NonNegativeNumber);
  bridge_cmd->add_option("--www", bridge.www_dir,
                         "directory of static files (default: <dsim>/../share/dsim/viewer)");
  bridge_cmd
      ->add_option("--duration", bridge.duration_s,
                   "stop after S seconds (default: on SIGINT/SIGTERM)")
      ->check(CLI::NonNegativeNumber);
  bridge_cmd
      ->add_option("--scene", bridge.scene_file,
                   "the world's scene: the kit (/dsim/kit), bounds and sticks for client samples")
      ->check(CLI::ExistingFile);
  bridge_cmd
      ->add_option("--client-sensors", bridge.client_sensors,
                   "sensor ids clients may publish SensorSample for, comma-separated")
      ->delimiter(',');
  bridge_cmd->add_flag("--client-command", bridge.client_command,
                       "clients may publish Command (under --security: with the operator's "
                       "identity)");
  bridge_cmd
      ->add_option("--client-rate", bridge.client_rate_hz,
                   "client messages per second per connection (default 1000)")
      ->check(CLI::Range(1.0, 1e6));
  bridge_cmd
      ->add_option("--client-burst", bridge.client_burst,
                   "client messages in one burst per connection (default 250)")
      ->check(CLI::Range(1.0, 1e6));
  bridge_cmd
      ->add_option("--token", bridge.token_file,
                   "file whose first line is the secret every client must present")
      ->check(CLI::ExistingFile);
  bridge_cmd->add_flag("--insecure", bridge.insecure,
                       "listen beyond loopback without --token (anyone who reaches the port "
                       "reads the world)");

  for (CLI::App* sub :
       {run_cmd, modes_cmd, echo_cmd, command_cmd, eval_cmd, calib_cmd, render_cmd, hit_cmd,
        check_cmd, status_cmd, record_cmd, replay_cmd, info_cmd, topics_cmd, bridge_cmd}) {
    sub->fallthrough();  // --domain etc. after the subcommand
  }
  // The first word that is not an option (nor an option's value) names the subcommand: an
  // unknown one fails whatever follows it (--help included, which CLI11 would answer first).
  for (int i = 1; i < argc; ++i) {
    const std::string word = argv[i];
    if (word.empty() || word[0] == '-') continue;
    const std::string before = argv[i - 1];
    const bool option_value = i > 1 && before.size() > 1 && before[0] == '-' &&
                              before.find('=') == std::string::npos &&
                              app.get_option_no_throw(before) != nullptr &&
                              app.get_option_no_throw(before)->get_type_size() != 0;
    if (option_value) continue;
    std::string names;
    bool known = false;
    for (const CLI::App* sub : app.get_subcommands({})) {
      names += (names.empty() ? "" : ", ") + sub->get_name();
      known = known || sub->get_name() == word;
    }
    if (known) break;
    std::fprintf(stderr,
                 "dsim: unknown subcommand '%s'; the subcommands are %s (see dsim --help)\n",
                 word.c_str(), names.c_str());
    return kExitBadInput;
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::fprintf(stderr, "dsim: %s (see dsim --help)\n", e.what());
    return kExitBadInput;
  }
  // The identity of the subcommand's role (launch_scripts/make_certs.sh): an operator may
  // publish Command, a replay republishes any topic, every other subcommand only subscribes.
  const std::string role = *command_cmd ? "operator" : *replay_cmd ? "replay" : "viewer";
  if (const std::string refusal = dsim::dds::UseSecurity(common, "dsim", role); !refusal.empty()) {
    std::fprintf(stderr, "%s\n", refusal.c_str());
    return kExitBadInput;
  }
  std::signal(SIGINT, OnSignal);
  std::signal(SIGTERM, OnSignal);
  // The subcommands that join the domain get its flags.
  auto with_dds = [&common](auto& options) -> auto& {
    options.domain = common.domain;
    options.qos_file = common.qos;
    options.discovery = common.discovery();
    return options;
  };
  try {
    if (*run_cmd) return Run(run);
    if (*modes_cmd) return Modes(modes);
    if (*eval_cmd) return dsim::RunPredictEval(eval);
    if (*calib_cmd) return dsim::RunCalibrate(calib);
    if (*hit_cmd) {
      hit.lag_given = lag_opt->count() > 0;
      return dsim::RunHitEval(hit);
    }
    if (*render_cmd) {
      picture.Apply(&render.render);
      render.camera_from_scene = !picture.camera_given();
      const dsim::render::OfflineResult r = dsim::render::RenderStatesFile(render);
      const nlohmann::json j = {
          {"frames", r.frames},
          {"first_t", r.first_t},
          {"last_t", r.last_t},
          {"fps", render.fps},
          {"wall_s", r.wall_s},
          {"out", render.out_dir},
          {"frame_time_ms", {{"p50", r.frame_time_p50_ms}, {"p99", r.frame_time_p99_ms}}}};
      if (render_json) {
        std::cout << dsim::DumpJsonLine(j) << std::endl;
      } else {
        std::fprintf(stderr, "dsim render: %d frames of %.4g..%.4g s in %s\n", r.frames, r.first_t,
                     r.last_t, render.out_dir.c_str());
      }
      return 0;
    }
    if (*command_cmd) return dsim::RunCommand(with_dds(command));
    if (*check_cmd) return dsim::RunCheck(with_dds(check), g_stop);
    if (*info_cmd) return dsim::RunInfo(info_file, info_json);
    if (*topics_cmd) {
      dsim::RunTopics(topics, std::cout);
      return 0;
    }
    if (*record_cmd) return dsim::RunRecord(with_dds(record), g_stop);
    if (*replay_cmd) return dsim::RunReplay(with_dds(replay), g_stop);
    if (*status_cmd) return dsim::RunStatus(with_dds(status), g_stop);
    if (*echo_cmd) return dsim::RunEcho(with_dds(echo), g_stop);
    if (*bridge_cmd) {
      bridge.security_dir = common.security;
      return dsim::RunBridge(with_dds(bridge), g_stop);
    }
  } catch (const dsim::predictor::TraceError& e) {
    std::fprintf(stderr, "dsim: %s\n", e.what());
    return kExitBadInput;
  } catch (const dsim::predictor::HitsError& e) {
    std::fprintf(stderr, "dsim: %s\n", e.what());
    return kExitBadInput;
  } catch (const dsim::predictor::NoiseModelError& e) {
    std::fprintf(stderr, "dsim: %s\n", e.what());
    return kExitBadInput;
  } catch (const dsim::RecordError& e) {
    std::fprintf(stderr, "dsim: %s\n", e.what());
    return kExitBadInput;
  } catch (const dsim::render::RenderError& e) {
    std::fprintf(stderr, "dsim: %s\n", e.what());
    return kExitFailure;
  } catch (const dsim::SceneError& e) {
    std::fprintf(stderr, "dsim: %s\n", e.what());
    return kExitBadInput;
  } catch (const std::invalid_argument& e) {
    std::fprintf(stderr, "dsim: %s\n", e.what());
    return kExitBadInput;
  } catch (const dsim::dds::DdsError& e) {
    std::fprintf(stderr, "dsim: %s\n", e.what());
    return kExitFailure;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "dsim: %s\n", e.what());
    return kExitFailure;
  }
  return kExitBadInput;
}
