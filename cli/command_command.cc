#include "cli/command_command.h"

#include <CommandPubSubTypes.h>
#include <NodeTimingPubSubTypes.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <random>
#include <set>
#include <thread>

#include "dds/participant.h"
#include "idl/topics.h"
#include "physics/scene.h"
#include "wire/wire.h"

namespace dsim {

const std::vector<std::string>& CommandKinds() {
  static const std::vector<std::string> kinds = {"apply-force", "delete-constraint", "pause",
                                                 "resume",      "remove-object",     "add-object"};
  return kinds;
}

int RunCommand(const CommandOptions& o) {
  Command c;
  std::random_device rd;
  c.command_id((static_cast<uint64_t>(rd()) << 32) | rd());
  if (o.kind == "apply-force") {
    c.kind(COMMAND_APPLY_FORCE);
  } else if (o.kind == "delete-constraint") {
    c.kind(COMMAND_DELETE_CONSTRAINT);
  } else if (o.kind == "pause") {
    c.kind(COMMAND_PAUSE);
  } else if (o.kind == "resume") {
    c.kind(COMMAND_RESUME);
  } else if (o.kind == "add-object") {
    c.kind(COMMAND_ADD_OBJECT);
  } else {
    c.kind(COMMAND_REMOVE_OBJECT);
  }
  if ((o.kind == "apply-force" || o.kind == "remove-object" || o.kind == "add-object") &&
      o.object < 1) {
    throw std::invalid_argument(o.kind + " needs --object ID");
  }
  if (o.kind == "delete-constraint" && o.constraint < 0)
    throw std::invalid_argument("delete-constraint needs --constraint I");
  if (o.force.size() != 3 || o.point.size() != 3)
    throw std::invalid_argument("--force and --point take x,y,z");
  c.object_id(static_cast<uint32_t>(std::max(o.object, 0)));
  c.constraint(static_cast<uint32_t>(std::max(o.constraint, 0)));
  c.force({o.force[0], o.force[1], o.force[2]});
  c.point({o.point[0], o.point[1], o.point[2]});
  c.duration_s(o.duration_s);
  c.step(static_cast<uint64_t>(o.step));
  c.orientation({1.0, 0.0, 0.0, 0.0});
  if (o.kind == "add-object") {
    // The new object as a scene file describes it (model and initial state), validated there.
    if (o.scene.empty())
      throw std::invalid_argument("add-object needs --scene FILE with the object");
    const SceneConfig scene = LoadSceneFile(o.scene);
    const int i = scene.IndexOf(o.object);
    if (i < 0) throw std::invalid_argument(o.scene + " has no object " + std::to_string(o.object));
    const ObjectConfig& obj = scene.objects[static_cast<size_t>(i)];
    ObjectSpec spec = wire::ToObjectSpec(obj.description);
    spec.object_id(static_cast<uint32_t>(o.object));
    c.spec(spec);
    c.position({obj.position.x(), obj.position.y(), obj.position.z()});
    c.orientation(
        {obj.orientation.w(), obj.orientation.x(), obj.orientation.y(), obj.orientation.z()});
    c.velocity({obj.velocity.x(), obj.velocity.y(), obj.velocity.z()});
    c.owner_node(static_cast<uint32_t>(o.owner));
  }
  dds::Participant p(o.domain, "dsim.command", dds::ResolveQosFile(o.qos_file), nullptr,
                     o.discovery);
  dds::Writer<Command> writer =
      p.CreateWriter<CommandPubSubType>(topics::kCommandTopic, dds::qos::kCommand);
  auto* timing = p.CreateReader(p.GetTopic<NodeTimingPubSubType>(topics::kNodeTimingTopic),
                                dds::qos::kNodeTiming);
  // Commands are volatile: a node whose reader has not matched yet would never get this one.
  // Wait until the writer has matched a reader for every node heard on NodeTiming (each
  // sim_node has one) and that has held for a moment (discovery, and with DDS Security the
  // handshakes, reach the nodes one by one), then publish and wait for acknowledgement.
  const auto start = std::chrono::steady_clock::now();
  const auto deadline = start + std::chrono::duration<double>(o.timeout_s);
  eprosima::fastdds::dds::PublicationMatchedStatus status;
  std::set<uint32_t> nodes;
  uint64_t latest_step = 0;  // the furthest step a node has reported
  int last_matched = -1;
  size_t last_nodes = 0;
  auto stable_since = start;
  // Authentication handshakes take longer than plain discovery, one peer after the other.
  // Plain discovery reaches the nodes one by one as well: on a loaded machine (the test suite
  // running two at a time) a second node matched more than 300 ms after the first, the
  // command went to the first alone, and the world stayed paused.
  const auto settle = std::chrono::milliseconds(o.discovery.identity_dir.empty() ? 1000 : 1500);
  while (true) {
    NodeTiming t;
    eprosima::fastdds::dds::SampleInfo info;
    while (timing->take_next_sample(&t, &info) ==
           eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK) {
      if (info.valid_data && !t.leaving()) {
        nodes.insert(t.node_id());
        latest_step = std::max(latest_step, t.step());
      }
    }
    writer.get()->get_publication_matched_status(status);
    const auto now = std::chrono::steady_clock::now();
    if (status.current_count != last_matched || nodes.size() != last_nodes) {
      last_matched = status.current_count;
      last_nodes = nodes.size();
      stable_since = now;
    }
    const bool all =
        status.current_count > 0 && static_cast<size_t>(status.current_count) >= nodes.size();
    if (all && now - stable_since > settle) break;
    if (now > deadline) {
      if (status.current_count > 0) break;  // the nodes there are
      std::fprintf(stderr, "dsim command: no sim_node on domain %d within %.1f s\n", o.domain,
                   o.timeout_s);
      return 1;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  const bool written = writer.Write(c);
  if (o.step > 0 && latest_step >= static_cast<uint64_t>(o.step)) {
    std::fprintf(stderr,
                 "dsim command: a node was already at step %llu, past --step %lld: the nodes apply "
                 "it on receipt\n",
                 static_cast<unsigned long long>(latest_step), static_cast<long long>(o.step));
  }
  writer.get()->get_publication_matched_status(status);
  // A command not written is not acknowledged. The wait's time-out is reported below, not
  // logged: stdout holds the JSON.
  const bool acked = written && writer.get()->wait_for_acknowledgments(
                                    eprosima::fastrtps::Duration_t(o.timeout_s)) ==
                                    eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK;
  std::printf("{\"command_id\":%llu,\"kind\":\"%s\",\"readers\":%d,\"acknowledged\":%s}\n",
              static_cast<unsigned long long>(c.command_id()), o.kind.c_str(), status.current_count,
              acked ? "true" : "false");
  return acked ? 0 : 1;
}

}  // namespace dsim
