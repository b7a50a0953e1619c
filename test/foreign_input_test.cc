// A foreign participant publishes malformed and unauthorised samples into a running world:
// each kind is rejected and counted by the nodes, never applied, and the run stays correct.
// Running nodes take their peers' states from ModalStateBatch, so that is where a foreign
// participant's states reach them.
#include <CommandPubSubTypes.h>
#include <ModalStateBatchPubSubTypes.h>
#include <ModalStatePubSubTypes.h>
#include <NodeTimingPubSubTypes.h>
#include <ObjectSpecPubSubTypes.h>
#include <OwnershipPubSubTypes.h>
#include <PredictionEventPubSubTypes.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <thread>

#include "dds/participant.h"
#include "idl/topics.h"
#include "test/support/process_util.h"
#include "test/support/sim_node_args.h"

namespace dsim::test {
namespace {

using nlohmann::json;
const std::string kBench = Source("scenes/bench_25.yaml");

template <class W>
void WaitMatched(W& w, int readers) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(20);
  eprosima::fastdds::dds::PublicationMatchedStatus st;
  while (std::chrono::steady_clock::now() < deadline) {
    w.get()->get_publication_matched_status(st);
    if (st.current_count >= readers) return;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  FAIL() << "writer did not match " << readers << " readers";
}

// Writes m alone in a batch in the name of `node` (its owner by default), at its step. Each
// batch is a chunk of its own: the readers keep the last few per node and chunk, and a burst
// of batches written at once must not replace one another before they are taken.
void WriteBatch(dds::Writer<ModalStateBatch>& w, const ModalState& m, uint32_t node = 0) {
  static uint32_t chunk = 0;
  ModalStateBatch b;
  b.node_id(node ? node : m.owner_node());
  b.chunk(chunk++);
  b.step(m.step());
  b.states().push_back(m);
  w.Write(b);
}

ModalState State(uint32_t object, uint32_t owner, uint32_t epoch, uint64_t step) {
  ModalState m;
  m.object_id(object);
  m.owner_node(owner);
  m.epoch(epoch);
  m.step(step);
  m.p_WB({0.f, 0.f, 0.5f});
  m.q_WB({1.f, 0.f, 0.f, 0.f});
  return m;
}

TEST(ForeignInput, BadSamplesAreRejectedCountedAndNeverApplied) {
  const std::string dir = TempDir("foreign");
  const int steps = 400;
  std::vector<std::unique_ptr<Child>> nodes;
  for (int k = 1; k <= 2; ++k) {
    nodes.push_back(std::make_unique<Child>(std::vector<std::string>{
        Bin("sim_node"), "--node-id", std::to_string(k), "--nodes", "2", "--scene", kBench,
        "--mode", "sync", "--steps", std::to_string(steps), "--rate", "150", "--domain",
        std::to_string(Domain()), "--metrics", dir + "/m" + std::to_string(k)}));
  }
  {
    dds::Participant p(Domain(), "intruder", dds::ResolveQosFile(""));
    // Synchronous writes: the samples below share instances, and an asynchronous keep-last 1
    // writer would replace one with the next before sending it.
    auto state_qos = p.WriterQos(dds::qos::kStateStream);
    state_qos.publish_mode().kind = eprosima::fastdds::dds::SYNCHRONOUS_PUBLISH_MODE;
    auto batch_qos = p.WriterQos(dds::qos::kStateBatch);
    auto states = p.CreateWriter<ModalStateBatchPubSubType>(topics::kModalStateBatch, batch_qos);
    auto timing =
        p.CreateWriter<NodeTimingPubSubType>(topics::kNodeTimingTopic, dds::qos::kNodeTiming);
    auto commands = p.CreateWriter<CommandPubSubType>(topics::kCommandTopic, dds::qos::kCommand);
    auto ownership = p.CreateWriter<OwnershipPubSubType>(topics::kOwnership, dds::qos::kEventLog);
    auto specs = p.CreateWriter<ObjectSpecPubSubType>(topics::kObjectSpec, dds::qos::kStateStream);
    WaitMatched(ownership, 2);
    WaitMatched(states, 2);
    WaitMatched(commands, 2);
    WaitForLines(dir + "/m1", 60);
    // Object 20 belongs to node 2 (objects 14..25), object 3 to node 1.
    ModalState nan_state = State(20, 2, 1, 100);
    nan_state.p_WB()[0] = std::numeric_limits<float>::quiet_NaN();
    WriteBatch(states, nan_state);  // invalid contents, from "node 2"
    ModalState forged = State(20, 1, 1, 100);
    WriteBatch(states, forged);  // node 2's object in node 1's name
    ModalState unknown = State(999, 2, 1, 100);
    WriteBatch(states, unknown);  // no such object
    ModalState hijack = State(3, 9, 7, 100);
    WriteBatch(states, hijack);  // a higher epoch from a node nobody knows
    ModalState bad_quat = State(20, 2, 1, 100);
    bad_quat.q_WB({2.f, 0.f, 0.f, 0.f});
    WriteBatch(states, bad_quat);
    ModalState mixed = State(20, 2, 1, 100);
    WriteBatch(states, mixed, 1);            // node 2's state in a batch of node 1
    ModalState stale = State(3, 1, 0, 100);  // an epoch older than the one the world is at
    stale.p_WB({50.f, 50.f, 50.f});
    WriteBatch(states, stale);
    ObjectSpec huge;  // a new object with more modes than an element has, and a negative size
    huge.object_id(600);
    huge.size({0.1, -0.1, 0.1});
    huge.exponents({1.0, 1.0});
    huge.mode_count(200);
    specs.Write(huge);
    ModalState of_huge = State(600, 2, 1, 100);  // its state: the object never joins
    WriteBatch(states, of_huge);
    NodeTiming t;
    t.node_id(5);
    t.iter_s(std::numeric_limits<double>::infinity());
    timing.Write(t);
    Command c;
    c.command_id(1);
    c.kind(COMMAND_APPLY_FORCE);
    c.object_id(4242);
    commands.Write(c);
    Command c2;
    c2.command_id(2);
    c2.kind(COMMAND_APPLY_FORCE);
    c2.object_id(5);
    c2.force({std::nan(""), 0.0, 0.0});
    commands.Write(c2);
    Command c3;
    c3.command_id(3);
    c3.kind(77);
    commands.Write(c3);
    Command c4;  // an object that exists already
    c4.command_id(4);
    c4.kind(COMMAND_ADD_OBJECT);
    c4.spec().object_id(3);
    c4.orientation({1.0, 0.0, 0.0, 0.0});
    commands.Write(c4);
    Command c5;  // a new one with a nonsense model
    c5.command_id(5);
    c5.kind(COMMAND_ADD_OBJECT);
    c5.spec().object_id(500);
    c5.spec().size({-1.0, 0.1, 0.1});
    c5.orientation({1.0, 0.0, 0.0, 0.0});
    commands.Write(c5);
    Ownership grab;  // a hand-over of node 1's object 3 "from" a node that does not own it
    grab.object_id(3);
    grab.kind(OWNERSHIP_HANDOVER);
    grab.from_node(7);
    grab.to_node(2);
    grab.epoch(9);
    grab.mode_count(12);
    grab.q_WB({1.0, 0.0, 0.0, 0.0});
    ownership.Write(grab);
    ownership.WaitForAcknowledgments(5);
    states.WaitForAcknowledgments(5);
    commands.WaitForAcknowledgments(5);
  }
  for (auto& n : nodes) {
    const auto r = n->Wait(120);
    EXPECT_EQ(r.exit_code, 0) << r.err;
  }
  const json s1 = MetricsSummary(dir + "/m1"), s2 = MetricsSummary(dir + "/m2");
  const json& rej1 = s1["rejected"];
  EXPECT_GE(rej1.value("ModalState.invalid", 0), 2) << s1.dump();  // NaN, quaternion
  EXPECT_GE(rej1.value("ModalState.wrong_owner", 0), 1) << s1.dump();
  EXPECT_GE(rej1.value("ModalState.unknown_object", 0), 1) << s1.dump();
  EXPECT_GE(rej1.value("ModalState.unknown_owner", 0), 1) << s1.dump();
  EXPECT_GE(rej1.value("ModalStateBatch.inconsistent", 0), 1) << s1.dump();
  EXPECT_GE(s2["rejected"].value("ModalStateBatch.inconsistent", 0), 1) << s2.dump();
  EXPECT_GE(rej1.value("NodeTiming.invalid", 0), 1) << s1.dump();
  EXPECT_GE(rej1.value("ObjectSpec.invalid", 0), 1) << s1.dump();
  EXPECT_GE(s2["stale_dropped"].get<int>(), 1) << s2.dump();  // node 1 refuses it as in its name
  EXPECT_GE(rej1.value("Command.invalid", 0), 5) << s1.dump();
  EXPECT_GE(s2["rejected"].value("Command.invalid", 0), 5) << s2.dump();
  EXPECT_GE(s2["rejected"].value("Ownership.not_the_owner", 0), 1) << s2.dump();
  EXPECT_EQ(s2["taken_over"], 0);
  // Nothing was applied: no ownership moved, no command ran, every state stayed finite.
  for (const json& s : {s1, s2}) {
    EXPECT_EQ(s["released"], 0);
    EXPECT_EQ(s["sync_timeouts"], 0);  // no sample of the real owner was lost
    EXPECT_TRUE(s["commands_applied"].empty());
    for (const auto& st : s["final_states"]) {
      for (double v : st["position"]) EXPECT_TRUE(std::isfinite(v));
    }
  }
  EXPECT_EQ(s1["final_states"].size() + s2["final_states"].size(), 25u);
  EXPECT_EQ(s1["remote_states_held"].get<int>() + s2["remote_states_held"].get<int>(),
            25);  // object 600 never joined
}

// A MusicWorld node reads the predictor's alarms (it cancels sounds on them): an alarm of an
// unknown kind, or with a statistic or lead that is not a finite value >= 0, is refused and
// counted, never acted on.
TEST(ForeignInput, BadPredictionEventsAreRejectedAndCounted) {
  const std::string dir = TempDir("foreign_alarms");
  Child node({Bin("sim_node"), "--node-id", "1", "--nodes", "1", "--scene",
              Source("scenes/musicworld.yaml"), "--steps", "600", "--rate", "250", "--domain",
              std::to_string(Domain()), "--metrics", dir + "/m1"});
  {
    dds::Participant p(Domain(), "intruder", dds::ResolveQosFile(""));
    auto alarms =
        p.CreateWriter<PredictionEventPubSubType>(topics::kPredictionEvent, dds::qos::kEventLog);
    WaitMatched(alarms, 1);
    WaitForLines(dir + "/m1", 20);
    auto alarm = [&](uint32_t kind, double nis, double lead_s) {
      static uint64_t id = 0;
      PredictionEvent e;
      e.sensor_id(1);
      e.event_id(++id);
      e.t_ns(1);
      e.kind(kind);
      e.nis(nis);
      e.lead_s(lead_s);
      alarms.Write(e);
    };
    alarm(77, 1.0, 0.0667);                                      // no such kind
    alarm(PREDICTION_INNOVATION_OUTLIER, std::nan(""), 0.0667);  // NaN statistic
    alarm(PREDICTION_BRAKING, -4.0, 0.0);                        // negative statistic
    alarm(PREDICTION_MODEL_SWITCH, 2.0, std::numeric_limits<double>::infinity());  // lead
    alarms.WaitForAcknowledgments(5);
  }
  const auto r = node.Wait(60);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  const json s = MetricsSummary(dir + "/m1");
  EXPECT_EQ(s["rejected"].value("PredictionEvent.invalid", 0), 4) << s.dump();
}

TEST(Commands, OperatorSteersARunningWorld) {
  const std::string dir = TempDir("commands");
  const std::string scene = Source("scenes/human_figure.yaml");
  // Long enough for five dsim command processes to discover the node, one after the other
  // (each waits a second for its matches to hold): 15 s.
  Child node({Bin("sim_node"), "--node-id", "1", "--own", "all", "--scene", scene, "--steps",
              "12000", "--rate", "800", "--domain", std::to_string(Domain()), "--metrics",
              dir + "/m1"});
  WaitForLines(dir + "/m1", 100);
  auto command = [&](std::vector<std::string> args) {
    std::vector<std::string> argv = {Bin("dsim"), "command"};
    argv.insert(argv.end(), args.begin(), args.end());
    argv.push_back("--domain");
    argv.push_back(std::to_string(Domain()));
    const auto r = RunProcess(argv);
    EXPECT_EQ(r.exit_code, 0) << r.err;
    return json::parse(r.out);
  };
  EXPECT_TRUE(command({"delete-constraint", "--constraint", "9"})["acknowledged"]
                  .get<bool>());  // the head's hook
  command({"apply-force", "--object", "2", "--force", "0,30,0", "--duration", "0.2"});
  command({"pause"});
  std::this_thread::sleep_for(std::chrono::milliseconds(400));
  const size_t paused_at = ReadLines(dir + "/m1").size();
  std::this_thread::sleep_for(std::chrono::milliseconds(400));
  EXPECT_EQ(ReadLines(dir + "/m1").size(), paused_at);  // no steps while paused
  command({"resume"});
  // A command for a step the world has passed is applied on receipt, and the tool says so.
  const auto late = RunProcess(
      {Bin("dsim"), "command", "resume", "--step", "1", "--domain", std::to_string(Domain())});
  EXPECT_EQ(late.exit_code, 0) << late.err;
  EXPECT_NE(late.err.find("past --step 1"), std::string::npos) << late.err;
  const auto bad =
      RunProcess({Bin("dsim"), "command", "apply-force", "--domain", std::to_string(Domain())});
  EXPECT_EQ(bad.exit_code, 2) << bad.out;  // needs --object
  const auto r = node.Wait(60);
  EXPECT_EQ(r.exit_code, 0) << r.err;
  const json s = MetricsSummary(dir + "/m1");
  EXPECT_EQ(s["commands_applied"]["delete_constraint"], 1);
  EXPECT_EQ(s["commands_applied"]["apply_force"], 1);
  EXPECT_EQ(s["commands_applied"]["pause"], 1);
  EXPECT_EQ(s["commands_applied"]["resume"], 2);
  // Without its hook the figure fell: the head is far below where it hung (2.0 m).
  for (const auto& st : s["final_states"]) {
    if (st["id"] == 1) {
      EXPECT_LT(st["position"][2].get<double>(), 1.5);
    }
  }
}

// An operator adds an object to a running 2-node world: both nodes add it at the named step,
// the named owner simulates it (it falls onto the pile) and the other sees its states.
TEST(Commands, AddedObjectJoinsTheWorldOwnedByTheNamedNode) {
  const std::string dir = TempDir("add");
  const std::string extra = dir + "/extra.yaml";
  std::ofstream(extra)
      << "dt: 0.002\nobjects:\n"
         "  - {id: 100, shape: {size: [0.08, 0.08, 0.08], exponents: [1, 1]},\n"
         "     material: {density: 1000, youngs_modulus: 2.0e5, poisson_ratio: 0.3},\n"
         "     modes: 12, position: [0, 0, 1.0]}\n";
  // The command names a step about 2.6 s ahead (at 250 Hz, from the 50th step): time for the
  // command tool to discover the world on a loaded machine. (A command for a step already
  // past is applied at once, which this test would see as a late first step.)
  const int steps = 1400, add_at = 700;
  std::vector<std::unique_ptr<Child>> nodes;
  for (int k = 1; k <= 2; ++k) {
    nodes.push_back(std::make_unique<Child>(std::vector<std::string>{
        Bin("sim_node"), "--node-id", std::to_string(k), "--nodes", "2", "--scene", kBench,
        "--steps", std::to_string(steps), "--rate", "250", "--domain", std::to_string(Domain()),
        "--metrics", dir + "/m" + std::to_string(k)}));
  }
  WaitForLines(dir + "/m1", 50);
  const auto r = RunProcess({Bin("dsim"), "command", "add-object", "--scene", extra, "--object",
                             "100", "--owner", "2", "--step", std::to_string(add_at), "--domain",
                             std::to_string(Domain())});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  // A node that joins after the object was added learns it from its owner (its ObjectSpec is
  // transient-local) and holds its state besides the scene's.
  WaitForLines(dir + "/m2", add_at + 100);
  Child late({Bin("sim_node"), "--node-id", "3", "--nodes", "2", "--own", "none", "--scene", kBench,
              "--steps", "100", "--rate", "250", "--domain", std::to_string(Domain()), "--metrics",
              dir + "/m3"});
  const auto late_done = late.Wait(60);
  EXPECT_EQ(late_done.exit_code, 0) << late_done.err;
  for (auto& n : nodes) {
    const auto done = n->Wait(60);
    EXPECT_EQ(done.exit_code, 0) << done.err;
  }
  const json s3 = MetricsSummary(dir + "/m3");
  EXPECT_EQ(s3["remote_states_held"], 26);
  EXPECT_FALSE(s3["rejected"].contains("ModalState.unknown_object")) << s3["rejected"].dump();
  const json s1 = MetricsSummary(dir + "/m1"), s2 = MetricsSummary(dir + "/m2");
  EXPECT_EQ(s1["commands_applied"]["add_object"], 1);
  EXPECT_EQ(s2["commands_applied"]["add_object"], 1);
  // Node 2 integrates it from the step it was added on, node 1 never.
  int first = -1, last = -1;
  for (const auto& line : ReadLines(dir + "/m2")) {
    const json j = json::parse(line);
    if (j.value("summary", false)) continue;
    for (int id : j["owned_ids"]) {
      if (id != 100) continue;
      if (first < 0) first = j["step"];
      last = j["step"];
    }
  }
  EXPECT_EQ(first, add_at + 1);
  EXPECT_EQ(last, steps);
  for (const auto& line : ReadLines(dir + "/m1")) {
    const json j = json::parse(line);
    if (j.value("summary", false)) continue;
    for (int id : j["owned_ids"]) EXPECT_NE(id, 100);
  }
  // Node 1 holds its published states besides those of node 2's other 12 objects.
  EXPECT_EQ(s1["remote_states_held"], 13);
  // It fell from 1.0 m onto the pile (whose objects' tops are at about 0.2 m) and rests there.
  bool found = false;
  for (const auto& st : s2["final_states"]) {
    if (st["id"] != 100) continue;
    found = true;
    EXPECT_LT(st["position"][2].get<double>(), 0.5);
    EXPECT_GT(st["position"][2].get<double>(), 0.08);
  }
  EXPECT_TRUE(found);
}

// Two claims on one object under one epoch (a crash the survivors did not see alike) resolve
// to the lower node id on every node: the owner that loses releases the object, a third node
// follows the lower claimant too, and a higher node's claim is refused. A foreign
// participant plays node 1 (lower than the owner, node 2) and node 9; when it goes, the
// survivors adopt what node 1 held, and the world holds every object once throughout.
TEST(ClaimOrder, TwoClaimsOfOneEpochGoToTheLowerNodeOnEveryNode) {
  const std::string dir = TempDir("claim_order");
  const std::string domain = std::to_string(Domain());
  // Node 2 owns the whole world under epoch 1; node 3 joins it and owns nothing (no balancing).
  // The claim order is what is tested, not the quorum: the foreign nodes 1 and 9 hear no one
  // (their NodeTimings list nobody) and go together, which the quorum rule would take for a cut
  // that leaves nodes 2 and 3 half of the world without its lowest id (--quorum off).
  std::vector<std::unique_ptr<Child>> nodes;
  nodes.push_back(std::make_unique<Child>(
      std::vector<std::string>{Bin("sim_node"), "--node-id", "2", "--nodes", "3", "--own", "all",
                               "--scene", kBench, "--steps", "1600", "--rate", "100", "--domain",
                               domain, "--metrics", dir + "/m2", "--quorum", "off"}));
  WaitForLines(dir + "/m2", 20);
  nodes.push_back(std::make_unique<Child>(
      std::vector<std::string>{Bin("sim_node"), "--node-id", "3", "--nodes", "3", "--own", "none",
                               "--scene", kBench, "--steps", "1400", "--rate", "100", "--domain",
                               domain, "--metrics", dir + "/m3", "--quorum", "off"}));
  Child checker(
      {Bin("dsim"), "check", "--scene", kBench, "--domain", domain, "--duration", "11", "--json"});
  WaitForLines(dir + "/m3", 50);
  const uint32_t taken = 7;  // odd: survivors {2, 3} give its adoption to node 3
  const uint32_t refused = 10;
  {
    using eprosima::fastdds::dds::SampleInfo;
    using eprosima::fastrtps::types::ReturnCode_t;
    dds::Participant p(Domain(), "claimant", dds::ResolveQosFile(""));
    auto* timing_t = p.GetTopic<NodeTimingPubSubType>(topics::kNodeTimingTopic);
    auto* state_t = p.GetTopic<ModalStatePubSubType>(topics::kModalState);
    auto timing =
        p.CreateWriter<NodeTimingPubSubType>(topics::kNodeTimingTopic, dds::qos::kNodeTiming);
    auto state_qos = p.WriterQos(dds::qos::kStateStream);
    state_qos.publish_mode().kind = eprosima::fastdds::dds::SYNCHRONOUS_PUBLISH_MODE;
    // The claims go per object (for `dsim check`) and in batches (for the running nodes).
    auto states = p.CreateWriter<ModalStatePubSubType>(topics::kModalState, state_qos);
    auto batches =
        p.CreateWriter<ModalStateBatchPubSubType>(topics::kModalStateBatch, dds::qos::kStateBatch);
    auto* timing_r = p.CreateReader(timing_t, dds::qos::kNodeTiming);
    auto* state_r = p.CreateReader(state_t, dds::qos::kStateLive);
    WaitMatched(batches, 2);
    WaitMatched(timing, 2);
    // The owner's latest states of the two objects and its step, to claim them where they are.
    std::map<uint32_t, ModalState> latest;
    uint64_t step = 0;
    auto listen = [&] {
      NodeTiming t;
      SampleInfo info;
      while (timing_r->take_next_sample(&t, &info) == ReturnCode_t::RETCODE_OK) {
        if (info.valid_data && t.node_id() == 2) step = std::max(step, t.step());
      }
      ModalState m;
      while (state_r->take_next_sample(&m, &info) == ReturnCode_t::RETCODE_OK) {
        if (info.valid_data && m.owner_node() == 2) latest[m.object_id()] = m;
      }
    };
    auto announce = [&](uint32_t node, uint32_t objects) {
      NodeTiming t;
      t.node_id(node);
      t.step(step + 1000000);  // far ahead: the nodes' bounded asynchrony never waits for it
      t.iter_s(0.001);
      t.smoothed_iter_s(0.001);
      t.objects(objects);
      timing.Write(t);
    };
    const auto until = [](double s) {
      return std::chrono::steady_clock::now() + std::chrono::duration<double>(s);
    };
    // Until this participant's readers hear node 2 (discovery matches them in their own
    // time), and for half a second at least, so that the nodes know nodes 1 and 9.
    const auto deadline = until(20);
    for (int k = 0; std::chrono::steady_clock::now() < deadline; ++k) {
      listen();
      if (k >= 25 && step > 0 && latest.count(taken) && latest.count(refused)) break;
      announce(1, 0);
      announce(9, 0);
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    ASSERT_TRUE(latest.count(taken) && latest.count(refused))
        << "no state of objects 7 and 10 from node 2";
    ASSERT_EQ(latest[taken].epoch(), 1u);
    // Node 1 claims object 7 under the owner's epoch for 1.5 s; node 9 claims object 10 for
    // 0.2 s: a higher claim on an epoch node 2 has held for seconds, which the nodes refuse
    // and the checker reports as a duplicate at once.
    ModalState claim7 = latest[taken], claim10 = latest[refused];
    claim7.owner_node(1);
    claim10.owner_node(9);
    for (int k = 0; k < 150; ++k) {
      listen();
      if (k % 5 == 0) {
        announce(1, 1);
        announce(9, k < 20 ? 1 : 0);
      }
      claim7.step(step + 1);
      states.Write(claim7);
      WriteBatch(batches, claim7);
      if (k < 20) {
        claim10.step(step + 1);
        states.Write(claim10);
        WriteBatch(batches, claim10);
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
  }  // node 1 and node 9 go: the survivors adopt object 7 under epoch 2
  for (auto& n : nodes) {
    const auto r = n->Wait(60);
    EXPECT_EQ(r.exit_code, 0) << r.err;
  }
  const auto c = checker.Wait(30);
  const json s2 = MetricsSummary(dir + "/m2"), s3 = MetricsSummary(dir + "/m3");
  // Node 2 gave object 7 up to node 1 and refused node 9's claim on object 10.
  EXPECT_EQ(s2["released"], 1) << s2.dump();
  EXPECT_GE(s2["rejected"].value("ModalState.wrong_owner", 0), 1) << s2.dump();
  EXPECT_GE(s3["rejected"].value("ModalState.wrong_owner", 0), 1) << s3.dump();
  // Node 3, a third party, took node 1's claim as well: it is the one that adopted object 7
  // when node 1 went (it adopts only what it holds to be the dead node's).
  EXPECT_EQ(s3["adopted"], 1) << s3.dump();
  EXPECT_EQ(s2["adopted"], 0) << s2.dump();
  EXPECT_EQ(s2["orphans_adopted"].get<int>() + s3["orphans_adopted"].get<int>(), 0);
  // Every object in the world at the end (node 3 leaves first and hands object 7 to node 2).
  std::set<int> ids;
  for (const json& s : {s2, s3}) {
    for (const auto& st : s["final_states"]) ids.insert(st["id"].get<int>());
  }
  EXPECT_EQ(ids.size(), 25u);
  // The observer: one conflict, resolved (node 1 over node 2); node 9's claim on an epoch
  // that node 2 held for seconds is a duplicate (the nodes refused it); nothing lost.
  ASSERT_FALSE(c.out.empty()) << c.err;
  const json report = json::parse(c.out.substr(0, c.out.find('\n')));
  EXPECT_EQ(report["claim_conflicts"], 1) << report.dump();
  EXPECT_EQ(report["duplicated_ids"], json::array({refused})) << report.dump();
  EXPECT_EQ(report["objects_lost"], 0) << report.dump();
}

}  // namespace
}  // namespace dsim::test
