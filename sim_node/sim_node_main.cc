// sim_node: owns and simulates objects of a shared world, publishes their state and its
// timing over DDS (see sim_node/dds/sim_node.h and the README).
#include <atomic>
#include <csignal>
#include <cstdio>
#include <thread>

#include <CLI/CLI.hpp>
#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

#include "sim_node/dds/process_flags.h"
#include "sim_node/dds/sim_node.h"
#include "sim_node/scene.h"

namespace {
std::atomic<bool> g_stop{false};
extern "C" void OnSignal(int) { g_stop = true; }
}  // namespace

int main(int argc, char** argv) {
  spdlog::set_default_logger(spdlog::stderr_color_mt("sim_node"));
  CLI::App app{"sim_node: simulates its objects of a shared world over DDS"};
  dsim::SimNodeOptions o;
  std::string mode = "async", balance = "off", balance_rule = "thesis";
  int64_t balance_start = 0;
  app.add_option("--node-id", o.node_id, "this node's id (1..255)")->required()->check(CLI::Range(1, 255));
  app.add_option("--scene", o.scene_path, "scene file (YAML), the same on every node")->required()->check(CLI::ExistingFile);
  app.add_option("--nodes", o.nodes, "nodes of the initial partition")->check(CLI::Range(1, 255));
  app.add_option("--own", o.own, "objects owned at the start: all, none or ids 1,4,7 (default: even spread)");
  app.add_option("--mode", mode, "async (bounded asynchrony) or sync (lock-step)")->check(CLI::IsMember({"async", "sync"}));
  app.add_option("--async-bound", o.async_bound, "B: steps ahead of the slowest live peer")->check(CLI::Range(1, 1000));
  app.add_option("--steps", o.steps, "stop after this many steps, then leave the world")->check(CLI::NonNegativeNumber);
  app.add_option("--dt", o.dt, "time step (s), default the scene's")->check(CLI::PositiveNumber);
  app.add_option("--rate", o.rate_hz, "steps per second (default: as fast as possible)")->check(CLI::NonNegativeNumber);
  app.add_option("--balance", balance, "agoric load balancing on|off")->check(CLI::IsMember({"on", "off"}));
  app.add_option("--balance-start", balance_start, "step at which balancing starts")->check(CLI::NonNegativeNumber);
  app.add_option("--balance-rule", balance_rule, "balancing rule: thesis (eq. 2.31/2.32) or spread")
      ->check(CLI::IsMember({"thesis", "spread"}));
  app.add_option("--balance-dead-band", o.balance_dead_band,
                 "offer work only above (1 + this) x the average iteration time")->check(CLI::Range(0.0, 0.99));
  app.add_option("--balance-cooldown", o.balance_cooldown, "steps between a migration and the next offer")
      ->check(CLI::NonNegativeNumber);
  app.add_option("--metrics", o.metrics_path, "JSON lines: one record per iteration and a summary");
  dsim::dds::ProcessFlags dds_flags;
  dsim::dds::AddProcessFlags(app, dds_flags);
  app.add_option("--startup-timeout", o.startup_timeout_s, "seconds to wait for the initial peers")->check(CLI::PositiveNumber);
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    std::fprintf(stderr, "sim_node: %s (see sim_node --help)\n", e.what());
    return 2;
  }
  o.sync = mode == "sync";
  o.domain = dds_flags.domain;
  o.qos_file = dds_flags.qos;
  if (const std::string refusal = dsim::dds::UseSecurity(dds_flags, "sim_node", "sim_node", o.node_id); !refusal.empty()) {
    std::fprintf(stderr, "%s\n", refusal.c_str());
    return 2;
  }
  try {
    const dsim::dds::DiscoveryOptions discovery = dds_flags.discovery();
    o.peers = discovery.peers;
    o.discovery_server = discovery.discovery_server;
    o.identity_dir = discovery.identity_dir;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "sim_node: %s\n", e.what());
    return 2;
  }
  o.balance = balance == "on";
  o.balance_start = balance_start;
  o.balance_rule = balance_rule;
  std::signal(SIGINT, OnSignal);
  std::signal(SIGTERM, OnSignal);
  try {
    dsim::SimNode node(o);
    // Forwards SIGINT/SIGTERM (a flag set by the handler) to the node; joined on every path.
    std::atomic<bool> done{false};
    std::thread watcher([&] {
      while (!g_stop && !done) std::this_thread::sleep_for(std::chrono::milliseconds(5));
      if (g_stop) node.Stop();
    });
    struct Join {
      std::atomic<bool>& done;
      std::thread& t;
      ~Join() {
        done = true;
        t.join();
      }
    } join{done, watcher};
    return node.Run();
  } catch (const dsim::SceneError& e) {
    std::fprintf(stderr, "sim_node: %s\n", e.what());
    return 2;
  } catch (const std::invalid_argument& e) {
    std::fprintf(stderr, "sim_node: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "sim_node: %s\n", e.what());
    return 1;
  }
}
