#pragma once
// dsim bridge: joins a domain as a DDS participant (role viewer under --security) and serves
// the Foxglove WebSocket protocol (bridge/protocol.h) and the browser viewer's files on one
// port. Every DDS topic is a channel (encoding cdr, schema the type's OMG IDL, the samples'
// CDR bytes unchanged); the bridge's own channels carry the 3D scene and the objects' models
// as JSON (bridge/scene_channels.h). Nothing a client sends reaches DDS.
//
// Stdout carries JSON lines only: {"event":"listening",...} once the port is open, and a
// summary when it stops (SIGINT/SIGTERM or --duration): per channel the messages published,
// per connection the messages forwarded and dropped.
#include <atomic>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "sim_node/dds/participant.h"

namespace dsim {

struct BridgeOptions {
  std::string address = "127.0.0.1";
  int port = 8765;                             // 0: any free port (printed)
  std::vector<std::string> topics;             // DDS topics to advertise; empty: all
  double scene_rate_hz = 30;                   // SceneUpdate / FrameTransforms at most this often
  size_t send_buffer_bytes = size_t{8} << 20;  // per client; past it the oldest data is dropped
  std::string www_dir;                         // empty: <dir of dsim>/../share/dsim/viewer
  double duration_s = 0;                       // 0: until stopped
  double vertex_tolerance_m = 1e-4;            // a mesh is resent when a vertex moved more
  int domain = 0;
  std::string qos_file;
  dds::DiscoveryOptions discovery;
};

// The default --www: <directory of the running executable>/../share/dsim/viewer.
std::string DefaultViewerDir();

int RunBridge(const BridgeOptions& options, const std::atomic<bool>& stop);

}  // namespace dsim
