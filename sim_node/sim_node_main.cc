// sim_node: owns and simulates objects of a shared world, publishes their state and its
// timing over DDS (see sim_node/dds/sim_node.h and docs/running.md).
#include <CLI/CLI.hpp>
#include <stdexcept>
#include <string>

#include "dds/participant.h"
#include "dds/process.h"
#include "physics/scene.h"
#include "sim_node/dds/sim_node.h"

int main(int argc, char** argv) {
  dsim::dds::Process process("sim_node",
                             "sim_node: simulates its objects of a shared world over DDS");
  process.set_usage_hint("see sim_node --help");
  CLI::App& app = process.app();
  dsim::SimNodeOptions o;
  std::string mode = "async", balance = "off", quorum = "majority";
  app.add_option("--node-id", o.node_id, "this node's id (1..255)")
      ->required()
      ->check(CLI::Range(1, 255));
  app.add_option("--scene", o.scene_path, "scene file (YAML), the same on every node")
      ->required()
      ->check(CLI::ExistingFile);
  app.add_option("--nodes", o.nodes, "nodes of the initial partition")->check(CLI::Range(1, 255));
  app.add_option("--own", o.own,
                 "objects owned at the start: all, none or ids 1,4,7 (default: even spread)");
  app.add_option("--mode", mode, "async (bounded asynchrony) or sync (lock-step)")
      ->check(CLI::IsMember({"async", "sync"}));
  app.add_option("--async-bound", o.async_bound, "B: steps ahead of the slowest live peer")
      ->check(CLI::Range(1, 1000));
  app.add_option("--steps", o.steps, "stop after this many steps, then leave the world")
      ->check(CLI::NonNegativeNumber);
  app.add_option("--dt", o.dt, "time step (s), default the scene's")->check(CLI::PositiveNumber);
  app.add_option("--rate", o.rate_hz, "steps per second (default: as fast as possible)")
      ->check(CLI::NonNegativeNumber);
  app.add_option("--balance", balance, "agoric load balancing on|off")
      ->check(CLI::IsMember({"on", "off"}));
  app.add_option("--balance-start", o.balance_start, "step at which balancing starts")
      ->check(CLI::NonNegativeNumber);
  std::string balance_rule = "thesis";
  app.add_option("--balance-rule", balance_rule, "balancing rule: thesis (eq. 2.31/2.32) or spread")
      ->check(CLI::IsMember({"thesis", "spread"}));
  app.add_option("--balance-dead-band", o.balancer.dead_band,
                 "offer work only above (1 + this) x the average iteration time")
      ->check(CLI::Range(0.0, 0.99));
  app.add_option("--balance-cooldown", o.balancer.cooldown_steps,
                 "steps between a migration and the next offer")
      ->check(CLI::NonNegativeNumber);
  app.add_option("--quorum", quorum,
                 "majority: a node that sees no quorum of the world yields (no split brain while "
                 "the network is cut); off: it never does (two nodes survive either's crash)")
      ->check(CLI::IsMember({"majority", "off"}));
  app.add_option("--metrics", o.metrics_path, "JSON lines: one record per iteration and a summary");
  app.add_option("--startup-timeout", o.startup_timeout_s, "seconds to wait for the initial peers")
      ->check(CLI::PositiveNumber);
  if (const auto rc = process.Parse(argc, argv, "sim_node", [&] { return o.node_id; })) return *rc;
  return process.Run(
      [&] {
        o.sync = mode == "sync";
        o.balance = balance == "on";
        o.quorum = quorum == "majority";
        o.domain = process.flags().domain;
        o.qos_file = process.flags().qos;
        o.balancer.rule = dsim::balancer::ParseRule(balance_rule);
        try {
          o.discovery = process.flags().discovery();
        } catch (const std::exception& e) {
          return process.Usage(e.what());  // a bad --peers is a usage error here
        }
        const dsim::dds::StopSignals signals;
        dsim::SimNode node(o);
        const dsim::dds::StopForwarder forward([&] { node.Stop(); });
        return node.Run();
      },
      dsim::dds::UsageIf<dsim::SceneError, std::invalid_argument>);
}
