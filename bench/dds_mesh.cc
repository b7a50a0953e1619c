// The data plane's floor (not a test): what Fast DDS alone costs a node for sim_node's pattern
// of messages, with no physics and none of sim_node's bookkeeping. N processes (--node-id
// 1..N) each write --states states per step in ModalStateBatch chunks of at most 256, as
// sim_node does, on its topic and QoS (dsim.state_batch, keyed readers that expect inline
// QoS), take their peers' batches in the stepping thread as sim_node does (a listener only
// wakes a waiting loop), and, as sim_node does, write step s's batch at the step's start and do
// its work once every peer has completed step s - B (--async-bound, bounded asynchrony), which
// its batch of s - B + 1 says. --work-us spins the stepping thread that long per step,
// standing in for the physics (so that a CPU quota throttles the node as often as a
// sim_node's), streaming through --work-mb MiB of memory as the physics streams through its
// objects (which evicts Fast DDS's data from the caches between messages, as the physics
// does). --timing adds sim_node's NodeTiming (its topic and QoS: reliable, a 1 s liveliness
// lease) at its cadence while it writes a batch every step: every 50 ms. Each node prints one
// JSON object from step --from-step on: {"node_id","nodes",
// "states","steps","steps_per_s","wait_fraction","cpu_ms_per_step": {"process","thread",
// "dds_threads"},"states_received_per_step"}, CPU per step of the node's process, of its
// stepping thread and of Fast DDS's threads (process less thread). launch_scripts/data_plane.sh
// runs it on emulated machines beside sim_node. Exits non-zero only when it cannot run (no peer
// within --timeout, a DDS error).
#include <ModalStateBatchPubSubTypes.h>
#include <NodeTimingPubSubTypes.h>

#include <CLI/CLI.hpp>
#include <algorithm>
#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <fastdds/dds/core/LoanableSequence.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <iostream>
#include <map>
#include <nlohmann/json.hpp>
#include <thread>
#include <vector>

#include "common/cpu_clock.h"
#include "common/json_util.h"
#include "dds/participant.h"
#include "dds/process_flags.h"
#include "dds/wait_set.h"
#include "dds/writer.h"
#include "idl/topics.h"

namespace {

using eprosima::fastrtps::types::ReturnCode_t;
using Clock = std::chrono::steady_clock;
FASTDDS_SEQUENCE(BatchSeq, dsim::ModalStateBatch);

std::atomic<bool> g_stop{false};
extern "C" void OnSignal(int) { g_stop = true; }

// Spins the stepping thread for `seconds` of its CPU time, reading and writing `memory` in
// turn (empty: registers only), as the physics streams through its objects' models and states.
void Spin(double seconds, std::vector<double>* memory, size_t* cursor) {
  const double until = dsim::ThreadCpuS() + seconds;
  volatile double x = 1.0;
  while (dsim::ThreadCpuS() < until) {
    if (memory->empty()) {
      for (int i = 0; i < 200; ++i) x = x * 1.0000001 + 1e-9;
      continue;
    }
    // 4 KiB a turn, wrapping around the buffer.
    double acc = x;
    for (int i = 0; i < 512; ++i) {
      double& v = (*memory)[*cursor];
      acc += v;
      v = acc * 1e-9;
      *cursor = *cursor + 1 == memory->size() ? 0 : *cursor + 1;
    }
    x = acc;
  }
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"dds_mesh: sim_node's ModalStateBatch pattern alone, N processes"};
  uint32_t node_id = 1, nodes = 2, states = 100;
  int64_t steps = 1000, from_step = 50, bound = 2;
  double work_us = 0, work_mb = 0, timeout = 60;
  bool timing = false;
  dsim::dds::ProcessFlags flags;
  app.add_option("--node-id", node_id, "this process's node id, 1..N")->check(CLI::Range(1, 255));
  app.add_option("--nodes", nodes, "processes in the mesh")->check(CLI::Range(1, 255));
  app.add_option("--states", states, "states this node writes per step")
      ->check(CLI::Range(0, 100000));
  app.add_option("--steps", steps, "steps to run")->check(CLI::PositiveNumber);
  app.add_option("--from-step", from_step, "first step counted")->check(CLI::NonNegativeNumber);
  app.add_option("--async-bound", bound, "step s's work waits for every peer's batch of s - B + 1")
      ->check(CLI::Range(1, 1000));
  app.add_option("--work-us", work_us, "CPU time spun per step (us), in place of physics")
      ->check(CLI::Range(0.0, 1e6));
  app.add_option("--work-mb", work_mb,
                 "memory the spun work streams through (MiB; 0: none), as physics does")
      ->check(CLI::Range(0.0, 4096.0));
  app.add_flag("--timing", timing, "also write NodeTiming as sim_node does");
  app.add_option("--timeout", timeout, "give up after this long (s)")->check(CLI::PositiveNumber);
  dsim::dds::AddProcessFlags(app, flags);
  CLI11_PARSE(app, argc, argv);
  if (node_id > nodes) {
    std::fprintf(stderr, "dds_mesh: --node-id %u is not in 1..--nodes %u\n", node_id, nodes);
    return 2;
  }
  if (from_step >= steps) {
    std::fprintf(stderr, "dds_mesh: --from-step must be below --steps\n");
    return 2;
  }
  std::signal(SIGINT, OnSignal);
  std::signal(SIGTERM, OnSignal);
  const auto deadline = Clock::now() + std::chrono::duration<double>(timeout);
  try {
    // Wakes the stepping thread only while it waits, as sim_node's listener does; declared
    // before the participant, whose readers call it.
    dsim::dds::DataAvailable wake;
    dsim::dds::Participant p(flags.domain, "dds_mesh." + std::to_string(node_id),
                             dsim::dds::ResolveQosFile(flags.qos), nullptr, flags.discovery());
    auto* topic = p.GetTopic<dsim::ModalStateBatchPubSubType>(dsim::topics::kModalStateBatch);
    auto w = p.CreateWriter<dsim::ModalStateBatchPubSubType>(dsim::topics::kModalStateBatch,
                                                             dsim::dds::qos::kStateBatch);
    eprosima::fastdds::dds::DataReaderQos rq = p.ReaderQos(dsim::dds::qos::kStateBatch);
    rq.expects_inline_qos(true);
    auto* r = p.CreateReader(topic, rq, &wake);
    dsim::dds::Writer<dsim::NodeTiming> timing_w;
    eprosima::fastdds::dds::DataReader* timing_r = nullptr;
    if (timing) {
      timing_w = p.CreateWriter<dsim::NodeTimingPubSubType>(dsim::topics::kNodeTimingTopic,
                                                            dsim::dds::qos::kNodeTiming);
      eprosima::fastdds::dds::DataReaderQos tq = p.ReaderQos(dsim::dds::qos::kNodeTiming);
      tq.expects_inline_qos(true);
      timing_r = p.CreateReader(
          p.GetTopic<dsim::NodeTimingPubSubType>(dsim::topics::kNodeTimingTopic), tq, &wake);
    }
    // Every peer's writer matched (and this node's own), and every peer's reader.
    for (;;) {
      eprosima::fastdds::dds::SubscriptionMatchedStatus sm;
      eprosima::fastdds::dds::PublicationMatchedStatus pm;
      r->get_subscription_matched_status(sm);
      w.get()->get_publication_matched_status(pm);
      if (sm.current_count >= static_cast<int32_t>(nodes) &&
          pm.current_count >= static_cast<int32_t>(nodes))
        break;
      if (g_stop || Clock::now() > deadline) {
        std::fprintf(stderr, "dds_mesh: node %u: %d of %u writers matched within %.0f s\n", node_id,
                     sm.current_count, nodes, timeout);
        return 1;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    std::map<uint32_t, int64_t> peer_step;  // the latest step each peer wrote
    for (uint32_t k = 1; k <= nodes; ++k) {
      if (k != node_id) peer_step[k] = -1;
    }
    uint64_t received = 0;
    double checksum = 0;
    dsim::NodeTiming t;
    t.node_id(node_id);
    auto last_timing = Clock::now();
    auto write_timing = [&](int64_t completed) {
      t.step(static_cast<uint64_t>(std::max<int64_t>(completed, 0)));
      t.objects(states);
      timing_w.Write(t);
      last_timing = Clock::now();
    };
    auto take = [&] {
      if (timing_r) {
        dsim::NodeTiming in;
        eprosima::fastdds::dds::SampleInfo info;
        while (timing_r->take_next_sample(&in, &info) == ReturnCode_t::RETCODE_OK) {
        }
      }
      BatchSeq data;
      eprosima::fastdds::dds::SampleInfoSeq infos;
      while (r->take(data, infos, 64) == ReturnCode_t::RETCODE_OK) {
        for (BatchSeq::size_type k = 0; k < data.length(); ++k) {
          if (!infos[k].valid_data) continue;
          const dsim::ModalStateBatch& b = data[k];
          auto it = peer_step.find(b.node_id());
          if (it == peer_step.end()) continue;  // this node's own
          it->second = std::max(it->second, static_cast<int64_t>(b.step()));
          for (const dsim::ModalState& m : b.states()) checksum += m.p_WB()[0] + m.modes()[11];
          received += b.states().size();
        }
        r->return_loan(data, infos);
      }
    };
    // The step's chunks of at most MODAL_STATE_BATCH_MAX states.
    std::vector<dsim::ModalStateBatch> chunks((states + dsim::MODAL_STATE_BATCH_MAX - 1) /
                                              dsim::MODAL_STATE_BATCH_MAX);
    for (uint32_t i = 0; i < states; ++i) {
      dsim::ModalStateBatch& b = chunks[i / dsim::MODAL_STATE_BATCH_MAX];
      b.node_id(node_id);
      b.chunk(i / dsim::MODAL_STATE_BATCH_MAX);
      dsim::ModalState m;
      m.object_id(node_id * 100000 + i + 1);
      m.owner_node(node_id);
      m.epoch(1);
      m.q_WB()[0] = 1.0f;
      b.states().push_back(m);
    }
    std::vector<double> memory(static_cast<size_t>(work_mb * (1 << 20) / sizeof(double)), 1.0);
    size_t cursor = 0;
    double wait_s = 0, cpu0 = 0, thread0 = 0;
    uint64_t received0 = 0;
    Clock::time_point t0 = Clock::now();
    for (int64_t s = 0; s < steps && !g_stop; ++s) {
      if (s == from_step) {
        t0 = Clock::now();
        cpu0 = dsim::ProcessCpuS();
        thread0 = dsim::ThreadCpuS();
        received0 = received;
        wait_s = 0;
      }
      for (dsim::ModalStateBatch& b : chunks) {
        b.step(static_cast<uint64_t>(s));
        for (dsim::ModalState& m : b.states()) {
          m.step(static_cast<uint64_t>(s));
          m.p_WB()[0] = static_cast<float>(s) * 1e-3f;
          m.modes()[11] = static_cast<float>(m.object_id()) * 1e-6f;
        }
        w.Write(b);
      }
      // The gate: every peer has completed s - B (written its batch of s - B + 1).
      const auto wait0 = Clock::now();
      for (;;) {
        take();
        bool go = true;
        for (const auto& [k, last] : peer_step) go = go && last >= s - bound + 1;
        if (go) break;
        if (g_stop || Clock::now() > deadline) {
          std::fprintf(stderr, "dds_mesh: node %u: no peer progress at step %lld\n", node_id,
                       static_cast<long long>(s));
          return 1;
        }
        wake.Wait(0.05);
      }
      wait_s += std::chrono::duration<double>(Clock::now() - wait0).count();
      if (work_us > 0) Spin(1e-6 * work_us, &memory, &cursor);
      if (timing && std::chrono::duration<double>(Clock::now() - last_timing).count() >= 0.05)
        write_timing(s);
    }
    const double wall = std::chrono::duration<double>(Clock::now() - t0).count();
    const double cpu = dsim::ProcessCpuS() - cpu0, thread = dsim::ThreadCpuS() - thread0;
    const double counted = static_cast<double>(steps - from_step);
    // The peers may still need this node's last batches: stay matched a little.
    const auto linger = Clock::now() + std::chrono::milliseconds(500);
    while (!g_stop && Clock::now() < linger) {
      take();
      wake.Wait(0.05);
    }
    p.DeleteReader(r);
    if (timing_r) p.DeleteReader(timing_r);
    const nlohmann::json out = {
        {"node_id", node_id},
        {"nodes", nodes},
        {"states", states},
        {"async_bound", bound},
        {"work_us", work_us},
        {"work_mb", work_mb},
        {"timing", timing},
        {"steps", steps - from_step},
        {"steps_per_s", counted / wall},
        {"wait_fraction", wait_s / wall},
        {"cpu_ms_per_step",
         {{"process", 1e3 * cpu / counted},
          {"thread", 1e3 * thread / counted},
          {"dds_threads", 1e3 * (cpu - thread) / counted}}},
        {"states_received_per_step", static_cast<double>(received - received0) / counted},
        {"checksum", checksum}};
    std::cout << dsim::DumpJsonLine(out) << std::endl;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "dds_mesh: %s\n", e.what());
    return 1;
  }
  return 0;
}
