#pragma once
// The DDS flags of every dsim process and `dsim` subcommand (docs/architecture.md "Processes"):
// --domain, --qos, --security, --peers, --discovery-server. For the project's own mains (not
// installed: it needs CLI11).
#include <CLI/CLI.hpp>
#include <string>
#include <vector>

#include "dds/participant.h"

namespace dsim::dds {

struct ProcessFlags {
  int domain = 0;
  std::string qos;
  std::string security;
  std::string peers;
  std::string discovery_server;
  std::string identity;  // set by UseSecurity: this process's identity directory under --security

  // Throws DdsError for a peer that is not an IPv4 address.
  DiscoveryOptions discovery() const {
    return {peers.empty() ? std::vector<std::string>{} : ParsePeers(peers), discovery_server,
            identity};
  }
};

inline void AddProcessFlags(CLI::App& app, ProcessFlags& f) {
  app.add_option("--domain", f.domain, "DDS domain id")->check(CLI::Range(0, 232));
  app.add_option("--qos", f.qos, "Fast DDS XML QoS profiles file (default: the shipped one)")
      ->check(CLI::ExistingFile);
  app.add_option("--security", f.security, "DDS Security identities directory")
      ->check(CLI::ExistingDirectory);
  app.add_option("--peers", f.peers, "unicast peers for networks without multicast: IPv4,IPv4,...");
  app.add_option("--discovery-server", f.discovery_server, "Fast DDS discovery server IP:PORT");
}

// With --security DIR: this process's identity (IdentityDir: DIR/<role>_<node-id>/ or
// DIR/<role>/), which discovery() then carries. Returns "" or the one-line refusal.
inline std::string UseSecurity(ProcessFlags& f, const std::string& process, const std::string& role,
                               int node_id = 0) {
  if (f.security.empty()) return "";
  try {
    f.identity = IdentityDir(f.security, role, node_id);
  } catch (const DdsError& e) {
    return process + ": " + e.what();
  }
  return "";
}

}  // namespace dsim::dds
