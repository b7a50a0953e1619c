#pragma once
// Fault injection in the transport (the kernel's netem is not available): a per-message
// delivery delay with jitter on every UDP message a participant sends, switched on per process
// by the environment, for benchmarks and fault tests:
//   DSIM_INJECT_DELAY="MEAN_MS,JITTER_MS"   each message leaves MEAN +- JITTER ms (uniform) late
//   DSIM_INJECT_LOSS="PERCENT"              each message that carries data of a topic (an RTPS
//                                           DATA or DATA_FRAG submessage of a user writer) is
//                                           dropped with this chance; discovery traffic is not
// A participant created with injection on uses UDPv4 only, with intra-process delivery and
// data sharing off, so that every sample crosses the transport being tested. What a transport
// delays and drops is counted per participant (FaultCounters, Participant::faults()): several
// nodes in one process each report their own.
#include <atomic>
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

// Messages delayed and data messages dropped by the transports that count into it, where it
// happens. Shared by a participant and its transport (whose thread may end after the
// participant), and by the successive participants of one node.
struct FaultCounters {
  std::atomic<uint64_t> delayed{0};
  std::atomic<uint64_t> dropped{0};
};

// A UDPv4 transport whose sends go through a delay queue (its own thread), counting into
// `counters` (not null) and into the process totals below.
std::shared_ptr<eprosima::fastdds::rtps::TransportDescriptorInterface> MakeDelayTransport(
    const FaultInjection& f, std::shared_ptr<FaultCounters> counters);

// Messages delayed and data messages dropped so far by every participant of this process (for
// a process with one participant, the same as its Participant::faults()).
uint64_t DelayedMessages();
uint64_t DroppedMessages();

// Whether an RTPS message carries a DATA or DATA_FRAG submessage of a user (not built-in
// discovery) writer.
bool CarriesData(const uint8_t* message, uint32_t size);

}  // namespace dsim::dds
