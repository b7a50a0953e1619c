#include "cli/history_log.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>
#include <vector>

namespace dsim {
namespace {

using nlohmann::json;

std::vector<json> ReadJsonLines(const std::string& path) {
  std::vector<json> out;
  std::ifstream in(path);
  for (std::string line; std::getline(in, line);) out.push_back(json::parse(line));
  return out;
}

std::string TempPath(const std::string& name) {
  return ::testing::TempDir() + "/" + name + "_" + std::to_string(::getpid()) + ".jsonl";
}

TEST(HistoryLog, StateLineCarriesBothTimesAndTheClaim) {
  const json j = json::parse(HistoryLine(HistoryState{1700000000.25, 1700000000.125, 7, 3, 2, 41}));
  EXPECT_EQ(j["k"], "state");
  EXPECT_DOUBLE_EQ(j["recv_t"].get<double>(), 1700000000.25);
  EXPECT_DOUBLE_EQ(j["src_t"].get<double>(), 1700000000.125);  // 17 digits: sub-ms survives
  EXPECT_EQ(j["object"], 7);
  EXPECT_EQ(j["owner"], 3);
  EXPECT_EQ(j["epoch"], 2);
  EXPECT_EQ(j["step"], 41);
}

TEST(HistoryLog, OwnershipLineNamesTheKind) {
  const json j = json::parse(HistoryLine(HistoryOwnership{2.0, 1.5, 5, 9, 4, 1, 3, 800}));
  EXPECT_EQ(j["k"], "ownership");
  EXPECT_EQ(j["kind"], "adopt");
  EXPECT_EQ(j["object"], 9);
  EXPECT_EQ(j["from"], 4);
  EXPECT_EQ(j["to"], 1);
  EXPECT_EQ(j["epoch"], 3);
  EXPECT_EQ(OwnershipKindName(1), "offer");
  EXPECT_EQ(OwnershipKindName(4), "handover");
  EXPECT_EQ(OwnershipKindName(6), "claim");
  EXPECT_EQ(OwnershipKindName(42), "42");
}

TEST(HistoryLog, TimingLineHasNullQuorumFieldsWhenTheTypeLacksThem) {
  HistoryTiming t;
  t.recv_t = 3;
  t.src_t = 2.5;
  t.node = 2;
  t.step = 100;
  t.objects = 6;
  t.guid = "01.0f.aa.bb";
  json j = json::parse(HistoryLine(t));
  EXPECT_EQ(j["k"], "timing");
  EXPECT_EQ(j["node"], 2);
  EXPECT_EQ(j["leaving"], false);
  EXPECT_TRUE(j["yielded"].is_null());
  EXPECT_TRUE(j["hears"].is_null());
  EXPECT_TRUE(j["members"].is_null());
  EXPECT_EQ(j["guid"], "01.0f.aa.bb");
  EXPECT_FALSE(j.contains("invalid"));
  t.yielded = true;
  t.hears = std::vector<uint32_t>{1, 3};
  t.members = std::vector<uint32_t>{1, 2, 3, 4};
  t.invalid = "step went backwards";
  j = json::parse(HistoryLine(t));
  EXPECT_EQ(j["yielded"], true);
  EXPECT_EQ(j["hears"], json::array({1, 3}));
  EXPECT_EQ(j["members"], json::array({1, 2, 3, 4}));
  EXPECT_EQ(j["invalid"], "step went backwards");
}

TEST(HistoryLog, WritesOneLinePerObservationAndFlushesOnItsPeriod) {
  const std::string path = TempPath("history");
  {
    HistoryLog log(path, 0.25);
    log.Write(HistoryState{1, 1, 1, 1, 1, 1});
    log.MaybeFlush(10.0);  // the first call flushes
    EXPECT_EQ(ReadJsonLines(path).size(), 1u);
    log.Write(HistoryOwnership{1, 1, 6, 1, 0, 1, 1, 0});
    log.MaybeFlush(10.1);  // within the period: buffered
    log.MaybeFlush(10.3);
    EXPECT_EQ(ReadJsonLines(path).size(), 2u);
    log.Write(HistoryTiming{});
    EXPECT_EQ(log.lines(), 3);
    EXPECT_TRUE(log.error().empty());
  }
  const auto lines = ReadJsonLines(path);
  ASSERT_EQ(lines.size(), 3u);
  EXPECT_EQ(lines[0]["k"], "state");
  EXPECT_EQ(lines[1]["k"], "ownership");
  EXPECT_EQ(lines[2]["k"], "timing");
  ::unlink(path.c_str());
}

TEST(HistoryLog, AnUnwritablePathIsRefusedWithItsReason) {
  try {
    HistoryLog log("/nonexistent_dir_for_history/h.jsonl");
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("--history /nonexistent_dir_for_history/h.jsonl: cannot open for writing"),
              std::string::npos)
        << what;
    EXPECT_NE(what.find("No such file or directory"), std::string::npos) << what;
  }
}

}  // namespace
}  // namespace dsim
