#pragma once
// The bridge's ClientSink (bridge/hub.h): what WebSocket clients publish, validated like any
// received sample and written to DDS.
//
// SensorSample (topic SensorSample, encoding cdr, schema dsim::SensorSample): the payload is the
// sample's CDR bytes as on DDS (4-byte encapsulation header, XCDR1, either byte order),
// deserialized by the generated type support, and refused, counted by kind, when:
//   malformed       it does not decode, or its length is not the type's (another type's bytes);
//   foreign_sensor  its sensor_id is not one the bridge offers (--client-sensors);
//   invalid         wire::ValidateSensorSample refuses it (non-finite, not a unit quaternion);
//   out_of_range    its position lies outside the scene's bounds (--scene), or its time is more
//                   than max_clock_offset_s from the bridge's clock;
//   out_of_order    its time or sample number is not after the connection's last for the sensor;
//   sensor_in_use   another connection published that sensor within the last second.
// Command (only with `command`): the Command's CDR bytes, refused when malformed or of an
// unknown kind; the sim_nodes validate the rest as they do any Command.
// Everything taken is written at once (best-effort for SensorSample, as sensor_source writes)
// through a dds::Writer (dds/writer.h): each write checked, counted by topic in the publisher's
// WriteCounters, a failure counted by kind and logged the first time; nothing is queued here.
// Event loop only.
#include <Eigen/Core>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "bridge/hub.h"

namespace dsim {

class SensorSample;

namespace dds {
class Participant;
class WriteCounters;
}  // namespace dds

struct ClientPublishOptions {
  std::vector<uint32_t> sensors;  // sensor ids clients may publish SensorSample for
  bool command = false;           // clients may publish Command
  bool has_bounds = false;        // positions must lie within [bounds_min, bounds_max] (m)
  Eigen::Vector3d bounds_min = Eigen::Vector3d::Zero();
  Eigen::Vector3d bounds_max = Eigen::Vector3d::Zero();
  double max_clock_offset_s = 1.0;  // a sample's t_ns this far from the bridge's clock is refused
  double sensor_hold_s = 1.0;       // a sensor stays with the connection that last published it
};

class ClientPublisher : public bridge::ClientSink {
 public:
  // Writers for SensorSample on `sensors` and for Command on `commands` (either may be null:
  // no writes, for tests of the checks). now_ns: CLOCK_REALTIME.
  ClientPublisher(ClientPublishOptions options, dds::Participant* sensors,
                  dds::Participant* commands, std::function<int64_t()> now_ns);
  ~ClientPublisher() override;

  // The topics clients may advertise.
  std::vector<bridge::ClientTopic> topics() const;

  bridge::ClientVerdict Take(bridge::ConnectionId id, const bridge::ClientChannel& channel,
                             const char* payload, size_t size) override;
  void Closed(bridge::ConnectionId id) override;

  // The checks of a decoded sample from connection id at now_ns (no DDS); on acceptance the
  // connection's last time and number for the sensor move on.
  bridge::ClientVerdict Check(bridge::ConnectionId id, const SensorSample& s, int64_t now_ns);

  // Samples written to DDS, every topic; writes that failed, every kind.
  uint64_t written() const;
  uint64_t write_failures() const;
  // The counts of the writes: samples and bytes by topic, failures by kind.
  const dds::WriteCounters& write_counters() const { return *counters_; }

 private:
  struct Last {
    int64_t t_ns = 0;
    uint64_t number = 0;
  };
  struct Holder {
    bridge::ConnectionId id = 0;
    int64_t last_ns = 0;
  };
  bridge::ClientVerdict TakeSensorSample(bridge::ConnectionId id, const char* payload, size_t size);
  bridge::ClientVerdict TakeCommand(const char* payload, size_t size);

  struct Writers;  // the dds::Writer of each topic (client_publisher.cc: they include Fast DDS)

  ClientPublishOptions options_;
  std::function<int64_t()> now_ns_;
  std::shared_ptr<dds::WriteCounters> counters_;
  std::unique_ptr<Writers> writers_;
  std::map<bridge::ConnectionId, std::map<uint32_t, Last>> last_;
  std::map<uint32_t, Holder> holder_;  // sensor -> the connection publishing it
};

}  // namespace dsim
