#pragma once
// dsim bridge: joins a domain as a DDS participant (role viewer under --security) and serves
// the Foxglove WebSocket protocol (bridge/protocol.h) and the browser viewer's files on one
// port. Every DDS topic is a channel (encoding cdr, schema the type's OMG IDL, the samples'
// CDR bytes unchanged); the bridge's own channels carry the 3D scene and the objects' models
// as JSON (bridge/scene_channels.h). Nothing a client sends reaches DDS.
//
// Stdout carries JSON lines only: {"event":"listening",...} once the port is open, with
// --stats-interval a {"event":"memory",...} line that often (docs/bridge_memory.md), and a
// summary when it stops (SIGINT/SIGTERM or --duration): per channel the messages published,
// per connection the messages forwarded and dropped.
//
// Memory is bounded by design (docs/bridge_memory.md): per client what its queue and socket
// hold (--send-buffer, bridge/send_queue.h), the hand-off from the DDS threads to the event
// loop (bridge/handoff_queue.h), a number of clients set by --memory-budget; latencies are
// kept as histograms of fixed size.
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
  // What the bridge may hold for its clients: the hand-off from DDS (a quarter, at most 4 MiB)
  // and a send buffer per client; clients past (budget - hand-off) / send buffer are refused.
  size_t memory_budget_bytes = size_t{256} << 20;
  double stats_interval_s = 0;       // > 0: a {"event":"memory"} line this often
  std::string www_dir;               // empty: <dir of dsim>/../share/dsim/viewer
  double duration_s = 0;             // 0: until stopped
  double vertex_tolerance_m = 1e-4;  // a mesh is resent when a vertex moved more
  int domain = 0;
  std::string qos_file;
  dds::DiscoveryOptions discovery;
};

// The default --www: <directory of the running executable>/../share/dsim/viewer.
std::string DefaultViewerDir();

int RunBridge(const BridgeOptions& options, const std::atomic<bool>& stop);

}  // namespace dsim
