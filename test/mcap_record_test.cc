// dsim record to MCAP on a real world of 2 sim_nodes: what dsim info counts, a recorder killed
// mid-run whose file still reads, a replay of the MCAP file byte for byte, and the errors a
// user gets for a file name or flag that does not fit. Real processes on loopback, a DDS
// domain of this test's own, every process reaped.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/stat.h>

#include <chrono>
#include <fstream>
#include <memory>
#include <nlohmann/json.hpp>
#include <set>
#include <string>
#include <thread>
#include <vector>

#include "record/recording.h"
#include "test/support/process_util.h"
#include "test/support/recorded_payloads.h"
#include "test/support/sim_node_args.h"

namespace dsim::test {
namespace {

using nlohmann::json;

const std::string kBench = Source("scenes/bench_25.yaml");
constexpr int kSteps = 300;

std::vector<std::string> NodeArgs(int id, const std::string& domain) {
  return SimNodeArgs{id, 2, kBench, domain, "", kSteps, {"--rate", "100"}}.Argv();
}

int64_t FileSize(const std::string& path) {
  struct stat st {};
  return ::stat(path.c_str(), &st) == 0 ? static_cast<int64_t>(st.st_size) : -1;
}

json Info(const std::string& path) {
  const auto r = RunProcess({Bin("dsim"), "info", path, "--json"});
  EXPECT_EQ(r.exit_code, 0) << r.err;
  return json::parse(r.out);
}

TEST(McapRecord, ARecordedWorldCountsAsItRanAndAKilledRecordingStillReads) {
  const std::string dir = TempDir("mcap_record");
  const std::string domain = std::to_string(Domain(3)),
                    replay_domain = std::to_string(Domain(3) + 1);
  const std::string topics = "ObjectSpec,ModalState,NodeTiming";
  Child rec(
      {Bin("dsim"), "record", "--out", dir + "/run.mcap", "--topics", topics, "--domain", domain});
  Child killed({Bin("dsim"), "record", "--out", dir + "/killed.mcap", "--topics", topics,
                "--compression", "lz4", "--domain", domain});
  // Both recorders' readers exist before the nodes start.
  ASSERT_TRUE(WaitForText(rec.err_path(), "dsim record: recording", 30));
  ASSERT_TRUE(WaitForText(killed.err_path(), "dsim record: recording", 30));
  std::vector<std::unique_ptr<Child>> nodes;
  for (int k = 1; k <= 2; ++k) nodes.push_back(std::make_unique<Child>(NodeArgs(k, domain)));
  // The second recorder dies mid-run (SIGKILL: no summary, no footer) once it has flushed a
  // chunk with states (every 0.5 s, each about a MiB before compression or less); what the
  // file holds so far is read as a killed file is.
  auto flushed_states = [&] {
    const auto r = RunProcess({Bin("dsim"), "info", dir + "/killed.mcap", "--json"});
    const json i = json::parse(r.out, nullptr, false);
    if (r.exit_code != 0 || !i.is_object()) return 0;
    return i.value("/topics/ModalState/messages"_json_pointer, 0);
  };
  ASSERT_TRUE(WaitUntil([&] { return flushed_states() > 0; }, 30, 0.1))
      << FileSize(dir + "/killed.mcap");
  killed.Signal(SIGKILL);
  EXPECT_EQ(killed.Wait(10).signal, SIGKILL);
  for (auto& n : nodes) EXPECT_EQ(n->Wait(60).exit_code, 0);
  // A node leaves once its readers have acknowledged its samples: the recorder holds them all.
  rec.Signal(SIGTERM);
  ASSERT_EQ(rec.Wait(30).exit_code, 0);

  const json j = Info(dir + "/run.mcap");
  EXPECT_EQ(j["metadata"]["format"], "mcap") << j.dump();
  EXPECT_EQ(j["metadata"]["domain"], domain) << j.dump();
  EXPECT_FALSE(j.contains("problems")) << j.dump();
  const json& states = j["topics"]["ModalState"];
  EXPECT_EQ(states["type"], "dsim::ModalState");
  // 25 objects, each published by its owner at each of 300 steps; reliable, and the recorder
  // keeps up to 1000 samples per object between two polls. A state written before the
  // recorder matched its writer reaches it only if it is the latest (history); two recorders
  // discovering at once on a loaded machine can miss the first steps: 10 % margin.
  EXPECT_GE(states["messages"].get<int>(), 25 * kSteps * 90 / 100) << j.dump();
  // Each payload as Fast DDS serialized it: the 4-byte encapsulation header and 120 bytes.
  EXPECT_EQ(states["bytes"].get<int64_t>(), states["messages"].get<int64_t>() * (4 + 120))
      << j.dump();
  EXPECT_EQ(states["writers"], 2) << j.dump();
  EXPECT_EQ(j["topics"]["NodeTiming"]["writers"], 2) << j.dump();
  EXPECT_GE(j["topics"]["ObjectSpec"]["messages"].get<int>(), 25) << j.dump();
  const double span = states["duration_s"].get<double>();
  EXPECT_GT(span, 2.5) << j.dump();  // 300 steps at 100 Hz
  EXPECT_LT(span, 8.0) << j.dump();

  // The killed recording: what it flushed before the kill reads, and it says what it lost.
  const auto k = RunProcess({Bin("dsim"), "info", dir + "/killed.mcap", "--json"});
  ASSERT_EQ(k.exit_code, 0) << k.err;
  const json kj = json::parse(k.out);
  ASSERT_TRUE(kj.contains("problems")) << kj.dump();
  EXPECT_NE(k.err.find("no usable summary"), std::string::npos) << k.err;
  EXPECT_GT(kj["topics"]["ModalState"]["messages"].get<int>(), 0) << kj.dump();
  EXPECT_LT(kj["topics"]["ModalState"]["messages"].get<int>(), states["messages"].get<int>())
      << kj.dump();

  // dsim replay reads MCAP: a SQLite recorder on another domain receives the same states.
  Child rec2({Bin("dsim"), "record", "--out", dir + "/replayed.db", "--topics", topics, "--domain",
              replay_domain});
  ASSERT_TRUE(WaitForText(rec2.err_path(), "dsim record: recording", 30));
  const auto replay = RunProcess({Bin("dsim"), "replay", dir + "/run.mcap", "--rate", "4", "--json",
                                  "--domain", replay_domain});
  ASSERT_EQ(replay.exit_code, 0) << replay.err;
  // The replay ends once the recorder has acknowledged every state.
  EXPECT_EQ(json::parse(replay.out)["sent"], j["messages"]);
  rec2.Signal(SIGTERM);
  ASSERT_EQ(rec2.Wait(30).exit_code, 0);
  const auto original = RecordedPayloads(dir + "/run.mcap", "ModalState");
  const auto replayed = RecordedPayloads(dir + "/replayed.db", "ModalState");
  EXPECT_EQ(replayed.size(), original.size());
  EXPECT_TRUE(replayed == original) << "the replayed states differ from the recorded ones";
}

TEST(McapRecord, ANameOrFlagThatDoesNotFitIsOneLineAndExit2) {
  const std::string dir = TempDir("mcap_record_bad");
  const std::string domain = std::to_string(Domain(4));
  const auto bag = RunProcess(
      {Bin("dsim"), "record", "--out", dir + "/run.bag", "--duration", "1", "--domain", domain});
  EXPECT_EQ(bag.exit_code, 2);
  EXPECT_NE(bag.err.find("unknown recording format"), std::string::npos) << bag.err;
  const auto db = RunProcess({Bin("dsim"), "record", "--out", dir + "/run.db", "--compression",
                              "lz4", "--duration", "1", "--domain", domain});
  EXPECT_EQ(db.exit_code, 2);
  EXPECT_NE(db.err.find("--compression applies to MCAP"), std::string::npos) << db.err;
  const auto gz = RunProcess({Bin("dsim"), "record", "--out", dir + "/run.mcap", "--compression",
                              "gzip", "--duration", "1", "--domain", domain});
  EXPECT_EQ(gz.exit_code, 2) << gz.err;
  // A file with MCAP's magic and nothing readable after it.
  {
    std::ofstream(dir + "/junk.mcap", std::ios::binary) << "\x89MCAP0\r\n"
                                                        << std::string(40, '\x7f');
  }
  const auto junk = RunProcess({Bin("dsim"), "info", dir + "/junk.mcap"});
  EXPECT_EQ(junk.exit_code, 2);
  EXPECT_NE(junk.err.find("damaged MCAP header"), std::string::npos) << junk.err;
}

}  // namespace
}  // namespace dsim::test
