#include "bridge/client_publisher.h"

#include <Command.h>
#include <CommandPubSubTypes.h>
#include <SensorSample.h>
#include <SensorSamplePubSubTypes.h>
#include <fastcdr/Cdr.h>
#include <fastcdr/FastBuffer.h>
#include <fastcdr/exceptions/Exception.h>

#include <algorithm>
#include <cmath>
#include <memory>

#include "dds/participant.h"
#include "dds/writer.h"
#include "idl/topics.h"
#include "wire/predictor_wire.h"

namespace dsim {
namespace {

using bridge::ClientVerdict;

// Decodes one sample of T from CDR bytes with their encapsulation header. Returns "" or why
// not: too short, not plain CDR, a bad value (a boolean byte > 1), or more bytes than the type
// has (beyond the 3 of padding an encapsulation may announce).
template <class T>
std::string DecodeCdr(const char* payload, size_t size, T* out) {
  if (size < 4) return std::to_string(size) + " bytes: no 4-byte encapsulation header";
  if (payload[0] != 0 || (payload[1] != 0 && payload[1] != 1))
    return "encapsulation is not plain CDR (00 00 or 00 01)";
  try {
    eprosima::fastcdr::FastBuffer buffer(const_cast<char*>(payload), size);
    eprosima::fastcdr::Cdr cdr(buffer, eprosima::fastcdr::Cdr::DEFAULT_ENDIAN,
                               eprosima::fastcdr::Cdr::DDS_CDR);
    cdr.read_encapsulation();
    out->deserialize(cdr);
    const size_t used = cdr.getSerializedDataLength();
    if (size > used + 3) {
      return std::to_string(size) + " bytes where the type has " + std::to_string(used) +
             ": the payload of another type?";
    }
  } catch (const eprosima::fastcdr::exception::Exception& e) {
    return std::string("does not decode: ") + e.what();
  }
  return "";
}

bool AllFinite(const double* v, size_t n) {
  for (size_t i = 0; i < n; ++i) {
    if (!std::isfinite(v[i])) return false;
  }
  return true;
}

}  // namespace

// Without a participant a topic's Writer is empty, and nothing is written (nor counted).
struct ClientPublisher::Writers {
  dds::Writer<SensorSample> sensor;
  dds::Writer<Command> command;
};

ClientPublisher::ClientPublisher(ClientPublishOptions options, dds::Participant* sensors,
                                 dds::Participant* commands, std::function<int64_t()> now_ns)
    : options_(std::move(options)),
      now_ns_(std::move(now_ns)),
      counters_(std::make_shared<dds::WriteCounters>("dsim bridge client_publish")),
      writers_(std::make_unique<Writers>()) {
  if (!options_.sensors.empty() && sensors != nullptr) {
    writers_->sensor = sensors->CreateWriter<SensorSamplePubSubType>(
        topics::kSensorSample, dds::qos::kSensorStream, counters_);
  }
  if (options_.command && commands != nullptr) {
    writers_->command = commands->CreateWriter<CommandPubSubType>(topics::kCommandTopic,
                                                                  dds::qos::kCommand, counters_);
  }
}

ClientPublisher::~ClientPublisher() = default;

uint64_t ClientPublisher::written() const { return counters_->samples(); }

uint64_t ClientPublisher::write_failures() const {
  return static_cast<uint64_t>(counters_->failed());
}

std::vector<bridge::ClientTopic> ClientPublisher::topics() const {
  std::vector<bridge::ClientTopic> t;
  if (!options_.sensors.empty()) t.push_back({topics::kSensorSample, "dsim::SensorSample", "cdr"});
  if (options_.command) t.push_back({topics::kCommandTopic, "dsim::Command", "cdr"});
  return t;
}

ClientVerdict ClientPublisher::Take(bridge::ConnectionId id, const bridge::ClientChannel& channel,
                                    const char* payload, size_t size) {
  if (channel.topic == topics::kSensorSample && !options_.sensors.empty())
    return TakeSensorSample(id, payload, size);
  if (channel.topic == topics::kCommandTopic && options_.command) return TakeCommand(payload, size);
  return {"foreign_channel", "clients may not publish on " + channel.topic};
}

ClientVerdict ClientPublisher::TakeSensorSample(bridge::ConnectionId id, const char* payload,
                                                size_t size) {
  SensorSample s;
  if (std::string why = DecodeCdr(payload, size, &s); !why.empty())
    return {"malformed", "SensorSample of " + why};
  ClientVerdict v = Check(id, s, now_ns_());
  if (!v.kind.empty()) return v;
  // A failure is counted (and logged once) by the Writer; the client's sample was valid.
  if (writers_->sensor) writers_->sensor.Write(s);
  return {};
}

ClientVerdict ClientPublisher::Check(bridge::ConnectionId id, const SensorSample& s,
                                     int64_t now_ns) {
  const uint32_t sensor = s.sensor_id();
  if (std::find(options_.sensors.begin(), options_.sensors.end(), sensor) ==
      options_.sensors.end()) {
    std::string offered;
    for (uint32_t k : options_.sensors)
      offered += (offered.empty() ? "" : ", ") + std::to_string(k);
    return {"foreign_sensor", "sensor " + std::to_string(sensor) +
                                  " is not offered to clients (only " + offered + ")"};
  }
  if (std::string why = wire::ValidateSensorSample(s); !why.empty())
    return {"invalid", "sensor " + std::to_string(sensor) + ": " + why};
  if (options_.has_bounds) {
    for (int i = 0; i < 3; ++i) {
      const double x = s.position()[static_cast<size_t>(i)];
      if (x < options_.bounds_min[i] || x > options_.bounds_max[i]) {
        return {"out_of_range",
                "sensor " + std::to_string(sensor) + ": position " +
                    std::to_string(s.position()[0]) + ", " + std::to_string(s.position()[1]) +
                    ", " + std::to_string(s.position()[2]) + " m is outside the scene's bounds"};
      }
    }
  }
  const double offset_s = static_cast<double>(s.t_ns() - now_ns) * 1e-9;
  if (!(std::abs(offset_s) <= options_.max_clock_offset_s)) {
    return {"out_of_range", "sensor " + std::to_string(sensor) + ": time " +
                                std::to_string(offset_s) + " s from the bridge's clock (at most " +
                                std::to_string(options_.max_clock_offset_s) +
                                "); is the client's clock offset estimated?"};
  }
  const auto h = holder_.find(sensor);
  if (h != holder_.end() && h->second.id != id &&
      static_cast<double>(now_ns - h->second.last_ns) * 1e-9 < options_.sensor_hold_s) {
    return {"sensor_in_use",
            "sensor " + std::to_string(sensor) + " is being published by another client"};
  }
  auto& last = last_[id];
  const auto l = last.find(sensor);
  if (l != last.end() && (s.t_ns() <= l->second.t_ns || s.sample_number() <= l->second.number)) {
    return {"out_of_order", "sensor " + std::to_string(sensor) + ": sample " +
                                std::to_string(s.sample_number()) + " is not after the last one (" +
                                std::to_string(l->second.number) + ") in time and number"};
  }
  last[sensor] = {s.t_ns(), s.sample_number()};
  holder_[sensor] = {id, now_ns};
  return {};
}

ClientVerdict ClientPublisher::TakeCommand(const char* payload, size_t size) {
  Command c;
  if (std::string why = DecodeCdr(payload, size, &c); !why.empty())
    return {"malformed", "Command of " + why};
  if (c.kind() < COMMAND_APPLY_FORCE || c.kind() > COMMAND_ADD_OBJECT)
    return {"invalid", "Command of unknown kind " + std::to_string(c.kind())};
  if (!AllFinite(c.force().data(), 3) || !AllFinite(c.point().data(), 3) ||
      !std::isfinite(c.duration_s()) || !AllFinite(c.position().data(), 3) ||
      !AllFinite(c.orientation().data(), 4) || !AllFinite(c.velocity().data(), 3))
    return {"invalid", "Command with a non-finite number"};
  if (writers_->command) writers_->command.Write(c);
  return {};
}

void ClientPublisher::Closed(bridge::ConnectionId id) {
  last_.erase(id);
  for (auto it = holder_.begin(); it != holder_.end();) {
    it = it->second.id == id ? holder_.erase(it) : std::next(it);
  }
}

}  // namespace dsim
