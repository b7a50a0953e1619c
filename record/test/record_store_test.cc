#include "record/record_store.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <fstream>

namespace dsim {
namespace {

std::string TempPath(const std::string& name) {
  return ::testing::TempDir() + "/dsim_record_" + std::to_string(::getpid()) + "_" + name;
}

RecordedMessage Message(const std::string& topic, int64_t t_ns, std::vector<uint8_t> data,
                        const std::string& writer = "w1") {
  RecordedMessage m;
  m.topic = topic;
  m.timestamp_ns = t_ns;
  m.source_timestamp_ns = t_ns - 1000;
  m.writer = writer;
  m.data = std::move(data);
  return m;
}

TEST(RecordStore, MessagesComeBackInTheOrderReceivedWithTheirBytes) {
  const std::string path = TempPath("order.db");
  {
    RecordWriter w(path, {{"domain", "7"}});
    w.AddTopic({"ModalState", "dsim::ModalState", "dsim.state_stream", ""});
    w.AddTopic({"NodeTiming", "dsim::NodeTiming", "dsim.node_timing", ""});
    w.Append(Message("ModalState", 3000, {0, 1, 0, 0, 42}));
    w.Append(Message("NodeTiming", 1000, {0, 1, 0, 0, 7, 7}, "w2"));
    w.Flush();
    w.Append(Message("ModalState", 2000, {0, 1, 0, 0, 43}));
    EXPECT_EQ(w.written(), 3);
  }  // the destructor commits the last batch
  const RecordReader r(path);
  std::vector<int64_t> times;
  std::vector<std::vector<uint8_t>> data;
  r.ForEach({}, [&](const RecordedMessage& m) {
    times.push_back(m.timestamp_ns);
    data.push_back(m.data);
    return true;
  });
  EXPECT_EQ(times, (std::vector<int64_t>{1000, 2000, 3000}));
  EXPECT_EQ(data[1], (std::vector<uint8_t>{0, 1, 0, 0, 43}));
  int states = 0;
  r.ForEach({"ModalState"}, [&](const RecordedMessage& m) {
    EXPECT_EQ(m.topic, "ModalState");
    EXPECT_EQ(m.source_timestamp_ns, m.timestamp_ns - 1000);
    ++states;
    return true;
  });
  EXPECT_EQ(states, 2);
  const RecordingSummary s = r.Summarize();
  EXPECT_EQ(s.messages, 3);
  EXPECT_EQ(s.bytes, 16);
  EXPECT_EQ(s.first_ns, 1000);
  EXPECT_EQ(s.last_ns, 3000);
  EXPECT_EQ(s.metadata.at("domain"), "7");
  ASSERT_EQ(s.topics.size(), 2u);
  EXPECT_EQ(s.topics[0].name, "ModalState");
  EXPECT_EQ(s.topics[0].messages, 2);
  EXPECT_EQ(s.topics[0].writers, 1);
  EXPECT_EQ(r.Topics().at("NodeTiming"), "dsim::NodeTiming");
  std::remove(path.c_str());
}

TEST(RecordStore, AnythingButARecordingIsRefusedWithItsName) {
  const std::string text = TempPath("not_a_db.db");
  std::ofstream(text) << "t,x,y,z\n0,0,0,0\n";
  try {
    RecordReader r(text);
    FAIL() << "a CSV file opened as a recording";
  } catch (const RecordError& e) {
    EXPECT_NE(std::string(e.what()).find("not a dsim recording"), std::string::npos) << e.what();
  }
  EXPECT_THROW(RecordReader(TempPath("missing.db")), RecordError);
  EXPECT_THROW(RecordWriter("/nonexistent_dir/run.db", {}), RecordError);
  std::remove(text.c_str());
}

TEST(RecordStore, AMessageOfAnUnknownTopicIsAnError) {
  const std::string path = TempPath("unknown.db");
  RecordWriter w(path, {});
  EXPECT_THROW(w.Append(Message("Nope", 1, {1})), RecordError);
  std::remove(path.c_str());
}

}  // namespace
}  // namespace dsim
