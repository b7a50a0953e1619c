#pragma once
// dsim bridge: joins a domain as a DDS participant (role viewer under --security) and serves
// the Foxglove WebSocket protocol (bridge/protocol.h) and the browser viewer's files on one
// port. Every DDS topic is a channel (encoding cdr, schema the type's OMG IDL, the samples'
// CDR bytes unchanged); the bridge's own channels carry the 3D scene and the objects' models
// as JSON (bridge/scene_channels.h), and /dsim/kit, the MusicWorld kit of --scene (instruments,
// sticks, the sensors clients may publish). Each instrument's sample, rendered by sound/'s
// synthesis, is served as /sounds/<instrument>.wav. With --client-sensors (and --client-command)
// clients may publish SensorSample (Command) through the Foxglove protocol's client publishing,
// validated and rate-limited per connection (bridge/client_publisher.h); nothing else a client
// sends reaches DDS. The server's time goes to every client (the time capability) 10 times a
// second, for clients that put the bridge's timestamps on their own clocks.
//
// A bridge that listens beyond loopback (its WebSocket side has no DDS Security) requires the
// secret of --token FILE from every client (bridge/server.h) and refuses to start without one
// unless told --insecure.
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

#include "dds/participant.h"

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
  std::string security_dir;  // --security's directory ("": none)
  // MusicWorld: the world's scene (instruments for /dsim/kit, bounds and sensors for client
  // samples); "": no kit, no bounds.
  std::string scene_file;
  // Client publishing: the sensor ids clients may publish SensorSample for (each bound to a
  // stick by --scene when it is given), and whether they may publish Command.
  std::vector<uint32_t> client_sensors;
  bool client_command = false;
  double client_rate_hz = 1000;  // per connection, sustained
  double client_burst = 250;
  std::string token_file;  // the secret every client presents ("": none)
  bool insecure = false;   // listen beyond loopback without a token
};

// The token of a --token file: its first line, which must be 16..256 characters of
// [A-Za-z0-9._~-] (they go into URLs and cookies as they are). Throws std::invalid_argument.
std::string ReadTokenFile(const std::string& path);

// The default --www: <directory of the running executable>/../share/dsim/viewer.
std::string DefaultViewerDir();

int RunBridge(const BridgeOptions& options, const std::atomic<bool>& stop);

}  // namespace dsim
