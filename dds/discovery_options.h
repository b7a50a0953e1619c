#pragma once
// How a participant finds its peers beyond multicast discovery on the local network, and its
// DDS Security identity. Plain data (no Fast DDS headers), for the options of node classes.
#include <string>
#include <vector>

namespace dsim::dds {

struct DiscoveryOptions {
  // Unicast addresses (IPv4) of hosts to announce to, for networks without multicast.
  std::vector<std::string> peers;
  // "IP:PORT" of a Fast DDS discovery server (fast-discovery-server); the participant
  // becomes its client.
  std::string discovery_server;
  // DDS Security: a directory with this participant's identity (cert.pem, key.pem, ca.pem,
  // governance.p7s, permissions.p7s; launch_scripts/make_certs.sh). Empty: not secured.
  std::string identity_dir;
};

}  // namespace dsim::dds
