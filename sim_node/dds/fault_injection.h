#pragma once
// Fault injection in the transport (the kernel's netem is not available): a per-message
// delivery delay with jitter on every UDP message a participant sends, switched on per process
// by the environment, for benchmarks and fault tests:
//   DSIM_INJECT_DELAY="MEAN_MS,JITTER_MS"   each message leaves MEAN +- JITTER ms (uniform) late
//   DSIM_INJECT_LOSS="PERCENT"              each message that carries data of a topic (an RTPS
//                                           DATA or DATA_FRAG submessage of a user writer) is
//                                           dropped with this chance; discovery traffic is not
// A participant created with injection on uses UDPv4 only, with intra-process delivery and
// data sharing off, so that every sample crosses the transport being tested.
#include <cstdint>
#include <memory>
#include <string>

namespace eprosima::fastdds::rtps {
struct TransportDescriptorInterface;
}

namespace dsim::dds {

struct FaultInjection {
  double delay_mean_s = 0;
  double delay_jitter_s = 0;
  double loss = 0;  // probability of dropping a data message, [0, 1)
  bool active() const { return delay_mean_s > 0 || delay_jitter_s > 0 || loss > 0; }
};

// From DSIM_INJECT_DELAY and DSIM_INJECT_LOSS; throws DdsError naming the variable if one is
// malformed.
FaultInjection FaultInjectionFromEnvironment();
FaultInjection ParseFaultInjection(const std::string& delay, const std::string& loss = "");

// A UDPv4 transport whose sends go through a delay queue (its own thread).
std::shared_ptr<eprosima::fastdds::rtps::TransportDescriptorInterface> MakeDelayTransport(const FaultInjection& f);

// Messages delayed and data messages dropped so far in this process, counted where it happens.
uint64_t DelayedMessages();
uint64_t DroppedMessages();

// Whether an RTPS message carries a DATA or DATA_FRAG submessage of a user (not built-in
// discovery) writer.
bool CarriesData(const uint8_t* message, uint32_t size);

}  // namespace dsim::dds
