#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <map>
#include <random>
#include <set>

#include "record/mcap_format.h"
#include "record/mcap_reader.h"
#include "record/mcap_recording.h"
#include "record/mcap_writer.h"
#include "record/recording.h"

namespace dsim {
namespace {

std::string TempPath(const std::string& name) {
  return ::testing::TempDir() + "/dsim_mcap_" + std::to_string(::getpid()) + "_" + name;
}

std::vector<uint8_t> ReadBytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::vector<uint8_t>(std::istreambuf_iterator<char>(in), {});
}

void WriteBytes(const std::string& path, const std::vector<uint8_t>& b, size_t n) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(b.data()), static_cast<std::streamsize>(n));
}

uint64_t Le(const std::vector<uint8_t>& b, size_t at, int n) {
  uint64_t v = 0;
  for (int i = 0; i < n; ++i) v |= static_cast<uint64_t>(b.at(at + i)) << (8 * i);
  return v;
}

struct Sent {
  uint16_t channel;
  uint64_t log, publish;
  std::vector<uint8_t> data;
};

// A payload that looks like CDR: the XCDR1 little-endian encapsulation header, then bytes
// that differ from message to message.
std::vector<uint8_t> Payload(int k, size_t size) {
  std::vector<uint8_t> d = {0x00, 0x01, 0x00, 0x00};
  for (size_t i = 0; i < size; ++i)
    d.push_back(static_cast<uint8_t>((k * 31 + static_cast<int>(i) * 7) & 0xFF));
  return d;
}

// Writes `n` messages on two channels, log times increasing by 1 us, into small chunks.
std::vector<Sent> WriteFile(const std::string& path, McapCompression c, int n,
                            uint64_t chunk_bytes = 1000) {
  McapWriter w(path, {c, chunk_bytes, "", ""});
  const uint16_t s1 =
      w.AddSchema("dsim::ModalState", "omgidl", "module dsim { struct ModalState { long id; }; };");
  const uint16_t s2 = w.AddSchema("dsim::NodeTiming", "omgidl",
                                  "module dsim { struct NodeTiming { long node; }; };");
  const uint16_t a = w.AddChannel(s1, "ModalState", "cdr", {{"qos_profile", "dsim.state_stream"}});
  const uint16_t b = w.AddChannel(s2, "NodeTiming", "cdr", {{"qos_profile", "dsim.node_timing"}});
  std::vector<Sent> sent;
  for (int k = 0; k < n; ++k) {
    const uint16_t ch = k % 3 == 0 ? b : a;
    Sent m{ch, 1'700'000'000'000'000'000ull + 1000ull * k,
           1'700'000'000'000'000'000ull + 1000ull * k - 500,
           Payload(k, static_cast<size_t>(k % 50))};
    w.WriteMessage(m.channel, static_cast<uint32_t>(k), m.log, m.publish, m.data.data(),
                   m.data.size());
    sent.push_back(std::move(m));
  }
  w.Close();
  return sent;
}

std::vector<Sent> ReadAll(const McapReader& r) {
  std::vector<Sent> out;
  r.ForEach({}, [&](const McapMessageView& m) {
    out.push_back({m.channel_id, m.log_time_ns, m.publish_time_ns,
                   std::vector<uint8_t>(m.data, m.data + m.size)});
    return true;
  });
  return out;
}

TEST(McapFormat, Crc32IsZlibs) {
  // The check value of CRC-32 (ISO-HDLC, as zlib and MCAP use it) over "123456789".
  const std::string s = "123456789";
  EXPECT_EQ(mcap::Crc32(reinterpret_cast<const uint8_t*>(s.data()), s.size()), 0xCBF43926u);
  // A running CRC fed in pieces equals the CRC of the whole.
  const uint32_t part = mcap::Crc32(reinterpret_cast<const uint8_t*>(s.data()), 4);
  EXPECT_EQ(mcap::Crc32Update(part, reinterpret_cast<const uint8_t*>(s.data()) + 4, 5),
            0xCBF43926u);
  EXPECT_EQ(mcap::Crc32(nullptr, 0), 0u);
}

class McapRoundTrip : public ::testing::TestWithParam<McapCompression> {};

TEST_P(McapRoundTrip, EveryMessageComesBackThroughTheSummary) {
  const std::string path =
      TempPath(std::string("rt_") + McapCompressionField(GetParam()) + ".mcap");
  const std::vector<Sent> sent = WriteFile(path, GetParam(), 300);
  const McapReader r(path);
  EXPECT_TRUE(r.indexed());
  EXPECT_TRUE(r.problems().empty()) << r.problems().front();
  std::string why;
  EXPECT_EQ(r.CheckDataCrc(&why), McapReader::Crc::kMatches) << why;
  EXPECT_EQ(r.profile(), "");
  EXPECT_EQ(r.library().rfind("dsim ", 0), 0u) << r.library();
  ASSERT_EQ(r.schemas().size(), 2u);
  EXPECT_EQ(r.schemas().at(1).name, "dsim::ModalState");
  EXPECT_EQ(r.schemas().at(1).encoding, "omgidl");
  ASSERT_EQ(r.channels().size(), 2u);
  EXPECT_EQ(r.channels().at(2).topic, "NodeTiming");
  EXPECT_EQ(r.channels().at(2).schema_id, 2);
  EXPECT_EQ(r.channels().at(2).message_encoding, "cdr");
  EXPECT_EQ(r.channels().at(2).metadata.at("qos_profile"), "dsim.node_timing");
  // 300 messages of 9 + 22 + 4..53 bytes in chunks of about 1000 bytes.
  EXPECT_GE(r.chunks().size(), 10u);
  for (const auto& c : r.chunks()) EXPECT_EQ(c.compression, McapCompressionField(GetParam()));
  ASSERT_NE(r.statistics(), nullptr);
  EXPECT_EQ(r.statistics()->message_count, 300u);
  EXPECT_EQ(r.statistics()->chunk_count, r.chunks().size());
  EXPECT_EQ(r.statistics()->channel_message_counts.at(2), 100u);
  EXPECT_EQ(r.statistics()->start_ns, sent.front().log);
  EXPECT_EQ(r.statistics()->end_ns, sent.back().log);
  const std::vector<Sent> got = ReadAll(r);
  ASSERT_EQ(got.size(), sent.size());
  for (size_t k = 0; k < got.size(); ++k) {
    EXPECT_EQ(got[k].channel, sent[k].channel);
    EXPECT_EQ(got[k].log, sent[k].log);
    EXPECT_EQ(got[k].publish, sent[k].publish);
    EXPECT_EQ(got[k].data, sent[k].data);
  }
  int timing = 0;
  r.ForEach({2}, [&](const McapMessageView& m) {
    EXPECT_EQ(m.channel_id, 2);
    return ++timing < 1000;
  });
  EXPECT_EQ(timing, 100);
  std::remove(path.c_str());
}

INSTANTIATE_TEST_SUITE_P(Compressions, McapRoundTrip,
                         ::testing::Values(McapCompression::kNone, McapCompression::kZstd,
                                           McapCompression::kLz4),
                         [](const ::testing::TestParamInfo<McapCompression>& p) {
                           return std::string(p.param == McapCompression::kNone
                                                  ? "none"
                                                  : McapCompressionField(p.param));
                         });

// The file's layout read byte by byte, without the reader: magic, header, chunks each
// followed by message indexes, DataEnd, the summary grouped by opcode with a summary offset
// per group, footer, magic; every index points where it says.
TEST(McapWriter, LayoutIsTheFormats) {
  const std::string path = TempPath("layout.mcap");
  WriteFile(path, McapCompression::kZstd, 120);
  const std::vector<uint8_t> b = ReadBytes(path);
  ASSERT_GE(b.size(), 16u);
  EXPECT_TRUE(std::equal(mcap::kMagic, mcap::kMagic + 8, b.begin()));
  EXPECT_TRUE(std::equal(mcap::kMagic, mcap::kMagic + 8, b.end() - 8));
  const size_t footer = b.size() - 8 - 29;
  ASSERT_EQ(b[footer], mcap::kFooter);
  const uint64_t summary_start = Le(b, footer + 9, 8), summary_offset_start = Le(b, footer + 17, 8);
  EXPECT_EQ(Le(b, footer + 25, 4),
            mcap::Crc32(b.data() + summary_start, footer + 9 + 16 - summary_start));
  // The data section: records up to DataEnd, whose CRC covers everything before it.
  std::vector<uint8_t> ops;
  size_t pos = 8;
  std::set<uint64_t> chunk_at, index_at;
  while (pos < summary_start) {
    ops.push_back(b[pos]);
    if (b[pos] == mcap::kChunk) chunk_at.insert(pos);
    if (b[pos] == mcap::kMessageIndex) index_at.insert(pos);
    if (b[pos] == mcap::kDataEnd) {
      EXPECT_EQ(Le(b, pos + 9, 4), mcap::Crc32(b.data(), pos));
    }
    pos += 9 + Le(b, pos + 1, 8);
  }
  EXPECT_EQ(pos, summary_start);
  ASSERT_FALSE(ops.empty());
  EXPECT_EQ(ops.front(), mcap::kHeader);
  EXPECT_EQ(ops.back(), mcap::kDataEnd);
  for (size_t k = 0; k + 1 < ops.size(); ++k) {
    if (ops[k] == mcap::kChunk) {
      EXPECT_EQ(ops[k + 1], mcap::kMessageIndex);  // each chunk's indexes follow it
    }
  }
  // The summary: groups of one opcode each, as the summary offsets list them.
  std::map<uint8_t, std::pair<uint64_t, uint64_t>> groups;
  for (pos = summary_offset_start; pos < footer; pos += 9 + Le(b, pos + 1, 8)) {
    ASSERT_EQ(b[pos], mcap::kSummaryOffset);
    groups[b[pos + 9]] = {Le(b, pos + 10, 8), Le(b, pos + 18, 8)};
  }
  for (uint8_t op : {mcap::kSchema, mcap::kChannel, mcap::kStatistics, mcap::kChunkIndex,
                     mcap::kMetadataIndex}) {
    if (op == mcap::kMetadataIndex) continue;  // no metadata in this file
    ASSERT_TRUE(groups.count(op)) << mcap::OpName(op);
  }
  size_t chunk_indexes = 0;
  for (const auto& [op, span] : groups) {
    for (pos = span.first; pos < span.first + span.second; pos += 9 + Le(b, pos + 1, 8)) {
      ASSERT_EQ(b[pos], op) << "a summary group mixes opcodes";
      if (op != mcap::kChunkIndex) continue;
      ++chunk_indexes;
      const uint64_t chunk = Le(b, pos + 9 + 16, 8);
      EXPECT_TRUE(chunk_at.count(chunk));
      EXPECT_EQ(Le(b, pos + 9 + 24, 8),
                9 + Le(b, chunk + 1, 8));  // chunk_length includes opcode and length
      const size_t map_at = pos + 9 + 32;
      const uint64_t map_bytes = Le(b, map_at, 4);
      for (size_t e = map_at + 4; e < map_at + 4 + map_bytes; e += 10)
        EXPECT_TRUE(index_at.count(Le(b, e + 2, 8)));
    }
  }
  EXPECT_EQ(chunk_indexes, chunk_at.size());
  std::remove(path.c_str());
}

TEST(McapReader, MessagesComeInLogTimeOrderAcrossChunks) {
  const std::string path = TempPath("order.mcap");
  {
    McapWriter w(path, {McapCompression::kNone, 200, "", ""});
    const uint16_t ch = w.AddChannel(0, "t", "cdr", {});
    // Received out of order across chunk boundaries; two share a time (file order holds).
    for (uint64_t t : {50, 10, 40, 30, 30, 20, 60, 5, 70, 45}) {
      const uint8_t d[8] = {static_cast<uint8_t>(t), 1, 2, 3, 4, 5, 6, 7};
      w.WriteMessage(ch, static_cast<uint32_t>(t), t, t, d, sizeof(d));
      if (t == 40 || t == 60) w.Flush();
    }
  }
  const McapReader r(path);
  std::vector<uint64_t> times;
  r.ForEach({}, [&](const McapMessageView& m) {
    times.push_back(m.log_time_ns);
    return true;
  });
  EXPECT_EQ(times, (std::vector<uint64_t>{5, 10, 20, 30, 30, 40, 45, 50, 60, 70}));
  std::remove(path.c_str());
}

// A recording killed mid-write: the file is cut at every possible length. Each cut opens (or,
// inside the magic or the header, says clearly that it cannot), and exactly the messages of
// the chunks that lie whole before the cut come back, each intact.
TEST(McapReader, AFileCutAnywhereGivesBackEveryCompleteChunk) {
  for (McapCompression c : {McapCompression::kNone, McapCompression::kZstd}) {
    const std::string path = TempPath("whole.mcap"), cut = TempPath("cut.mcap");
    const std::vector<Sent> sent = WriteFile(path, c, 200, 600);
    const std::vector<uint8_t> bytes = ReadBytes(path);
    // Where each chunk ends and how many messages it holds, from the whole file's index.
    std::vector<std::pair<uint64_t, size_t>> chunk_end;
    {
      const McapReader whole(path);
      size_t before = 0;
      for (const auto& ci : whole.chunks()) {
        size_t in = 0;
        whole.ForEach({}, [&](const McapMessageView& m) {
          in += m.log_time_ns >= ci.start_ns && m.log_time_ns <= ci.end_ns;
          return true;
        });
        chunk_end.emplace_back(ci.offset + ci.length, in);
        before += in;
      }
      ASSERT_EQ(before, sent.size());
      ASSERT_GE(chunk_end.size(), 8u);
    }
    const size_t header_end = 8 + 9 + Le(bytes, 9, 8);
    // Every length in memory; a few as files on disk too.
    WriteBytes(cut, bytes, bytes.size());
    for (size_t n = bytes.size() + 1; n-- > 0;) {
      const bool on_disk = n % 997 == 0 || n == bytes.size();
      if (on_disk) {
        ASSERT_EQ(::truncate(cut.c_str(), static_cast<off_t>(n)), 0);
      }
      if (n < header_end) {
        EXPECT_THROW((McapReader{bytes.data(), n, "cut"}), RecordError) << "cut at " << n;
        if (on_disk) {
          EXPECT_THROW(McapReader{cut}, RecordError) << "cut at " << n;
        }
        continue;
      }
      size_t expected = 0;
      for (const auto& [end, count] : chunk_end) expected += end <= n ? count : 0;
      if (on_disk) {
        EXPECT_EQ(ReadAll(McapReader(cut)).size(), expected) << "cut at " << n;
      }
      const McapReader r(bytes.data(), n, "cut");
      const std::vector<Sent> got = ReadAll(r);
      ASSERT_EQ(got.size(), expected) << "cut at " << n << " of " << bytes.size();
      for (size_t k = 0; k < got.size(); ++k)
        ASSERT_EQ(got[k].data, sent[k].data) << "cut at " << n;
      if (n < bytes.size()) {
        EXPECT_FALSE(r.indexed());
        EXPECT_FALSE(r.problems().empty()) << "cut at " << n << " not reported";
      }
    }
    std::remove(path.c_str());
    std::remove(cut.c_str());
  }
}

TEST(McapReader, AFlushedWriterStillRunningLeavesAReadableFile) {
  const std::string path = TempPath("live.mcap");
  McapWriter w(path, {McapCompression::kLz4, 1 << 20, "", ""});
  const uint16_t ch =
      w.AddChannel(w.AddSchema("dsim::ModalState", "omgidl", "x"), "ModalState", "cdr", {});
  const std::vector<uint8_t> d = Payload(1, 116);
  for (int k = 0; k < 500; ++k) w.WriteMessage(ch, k, 1000 + k, 1000 + k, d.data(), d.size());
  w.Flush();
  for (int k = 0; k < 10; ++k)
    w.WriteMessage(ch, k, 5000 + k, 5000 + k, d.data(), d.size());  // not flushed
  const McapReader r(path);  // as `dsim info` would open a recording in progress
  EXPECT_FALSE(r.indexed());
  EXPECT_EQ(ReadAll(r).size(), 500u);
  EXPECT_EQ(r.channels().at(ch).topic, "ModalState");
}

TEST(McapReader, ADamagedChunkIsDroppedAndReportedTheOthersRead) {
  const std::string path = TempPath("damaged.mcap");
  const std::vector<Sent> sent = WriteFile(path, McapCompression::kNone, 200, 600);
  std::vector<uint8_t> bytes = ReadBytes(path);
  McapChunkInfo second;
  {
    const McapReader r(path);
    ASSERT_GE(r.chunks().size(), 3u);
    second = r.chunks()[1];
  }
  bytes[second.offset + second.length - 3] ^= 0x5A;  // inside the last message's payload
  WriteBytes(path, bytes, bytes.size());
  const McapReader r(path);
  const std::vector<Sent> got = ReadAll(r);
  EXPECT_LT(got.size(), sent.size());
  EXPECT_GT(got.size(), sent.size() / 2);
  ASSERT_EQ(r.problems().size(), 1u);
  EXPECT_NE(r.problems()[0].find("chunk at offset " + std::to_string(second.offset)),
            std::string::npos)
      << r.problems()[0];
  EXPECT_NE(r.problems()[0].find("CRC"), std::string::npos) << r.problems()[0];
  std::string why;
  EXPECT_EQ(r.CheckDataCrc(&why), McapReader::Crc::kMismatch);
  std::remove(path.c_str());
}

// Any byte of a file changed to anything: the reader reads what still checks or refuses the
// file with RecordError; it never crashes, hangs or returns a message that was not written.
TEST(McapReader, AnyCorruptByteGivesAnErrorOrWhatStillChecks) {
  for (McapCompression c :
       {McapCompression::kNone, McapCompression::kZstd, McapCompression::kLz4}) {
    const std::string path = TempPath("whole.mcap");
    const std::vector<Sent> sent = WriteFile(path, c, 30, 400);
    std::set<std::vector<uint8_t>> written;
    for (const auto& s : sent) written.insert(s.data);
    const std::vector<uint8_t> bytes = ReadBytes(path);
    std::mt19937 rng(7);
    std::vector<uint8_t> b = bytes;
    for (size_t at = 0; at < bytes.size(); ++at) {
      if (at > 0) b[at - 1] = bytes[at - 1];
      b[at] = static_cast<uint8_t>(bytes[at] ^ (1 + rng() % 255));
      try {
        const McapReader r(b.data(), b.size(), "bad");
        size_t n = 0;
        r.ForEach({}, [&](const McapMessageView& m) {
          // Only the uncompressed chunks' messages lie unchecked where the writer stored no CRC;
          // ours always stores one, so each message read is one written.
          if (!written.count(std::vector<uint8_t>(m.data, m.data + m.size)))
            ADD_FAILURE() << "byte " << at;
          ++n;
          return true;
        });
        EXPECT_LE(n, sent.size());
      } catch (const RecordError& e) {
        EXPECT_FALSE(std::string(e.what()).empty());
      }
    }
    std::remove(path.c_str());
  }
}

TEST(McapReader, AnythingButMcapIsRefusedWithTheReason) {
  const std::string text = TempPath("text.mcap"), empty = TempPath("empty.mcap");
  std::ofstream(text) << "t,x,y,z\n0,0,0,0\n";
  std::ofstream{empty};
  for (const std::string& p : {text, empty}) {
    try {
      McapReader r(p);
      FAIL() << p << " opened";
    } catch (const RecordError& e) {
      EXPECT_NE(std::string(e.what()).find("is not an MCAP file"), std::string::npos) << e.what();
    }
  }
  EXPECT_THROW(McapReader(TempPath("missing.mcap")), RecordError);
  EXPECT_THROW(McapWriter("/nonexistent_dir/x.mcap", {}), RecordError);
  std::remove(text.c_str());
  std::remove(empty.c_str());
}

TEST(McapWriter, BadArgumentsAreErrors) {
  const std::string path = TempPath("args.mcap");
  McapWriter w(path, {});
  EXPECT_THROW(w.AddChannel(3, "t", "cdr", {}), RecordError);  // no schema 3
  const uint8_t d = 0;
  EXPECT_THROW(w.WriteMessage(1, 0, 0, 0, &d, 1), RecordError);  // no channel 1
  w.Close();
  EXPECT_THROW(w.AddSchema("a", "omgidl", "b"), RecordError);
  EXPECT_THROW(ParseMcapCompression("gzip"), RecordError);
  EXPECT_EQ(ParseMcapCompression("lz4"), McapCompression::kLz4);
  std::remove(path.c_str());
}

RecordedMessage Message(const std::string& topic, int64_t t_ns, std::vector<uint8_t> data,
                        const std::string& writer) {
  RecordedMessage m;
  m.topic = topic;
  m.timestamp_ns = t_ns;
  m.source_timestamp_ns = t_ns - 1000;
  m.writer = writer;
  m.data = std::move(data);
  return m;
}

// The same recording in both formats summarizes alike: what `dsim info` prints.
TEST(Recording, BothFormatsSummarizeAlike) {
  std::map<std::string, RecordingSummary> summaries;
  for (const std::string ext : {".db", ".mcap"}) {
    const std::string path = TempPath("both" + ext);
    {
      auto w = CreateRecording(path, {{"domain", "7"}, {"started_ns", "5"}});
      w->AddTopic({"ModalState", "dsim::ModalState", "dsim.state_stream",
                   "module dsim { struct ModalState {}; };"});
      w->AddTopic({"NodeTiming", "dsim::NodeTiming", "dsim.node_timing", ""});
      w->AddTopic({"Command", "dsim::Command", "dsim.command", ""});
      for (int k = 0; k < 50; ++k) {
        w->Append(Message("ModalState", 1000 + 10 * k, Payload(k, 116), k % 2 ? "w1" : "w2"));
        if (k % 10 == 0) w->Append(Message("NodeTiming", 1005 + 10 * k, Payload(k, 40), "w3"));
        if (k == 25) w->Flush();
      }
      EXPECT_EQ(w->written(), 55);
      w->Close();
    }
    auto r = OpenRecording(path);
    summaries[ext] = r->Summarize();
    EXPECT_TRUE(summaries[ext].problems.empty());
    EXPECT_EQ(r->Topics().at("ModalState"), "dsim::ModalState");
    std::vector<int64_t> times;
    r->ForEach({"NodeTiming"}, [&](const RecordedMessage& m) {
      EXPECT_EQ(m.topic, "NodeTiming");
      EXPECT_EQ(m.source_timestamp_ns, m.timestamp_ns - 1000);
      times.push_back(m.timestamp_ns);
      return true;
    });
    EXPECT_EQ(times, (std::vector<int64_t>{1005, 1105, 1205, 1305, 1405}));
    std::remove(path.c_str());
  }
  const RecordingSummary& a = summaries[".db"];
  const RecordingSummary& b = summaries[".mcap"];
  EXPECT_EQ(b.metadata.at("format"), "mcap");
  EXPECT_EQ(b.metadata.at("domain"), "7");
  EXPECT_EQ(b.metadata.at("started_ns"), "5");
  EXPECT_EQ(a.messages, 55);
  EXPECT_EQ(b.messages, a.messages);
  EXPECT_EQ(b.bytes, a.bytes);
  EXPECT_EQ(b.first_ns, a.first_ns);
  EXPECT_EQ(b.last_ns, a.last_ns);
  ASSERT_EQ(b.topics.size(), a.topics.size());
  for (size_t k = 0; k < a.topics.size(); ++k) {
    EXPECT_EQ(b.topics[k].name, a.topics[k].name);
    EXPECT_EQ(b.topics[k].type, a.topics[k].type);
    EXPECT_EQ(b.topics[k].messages, a.topics[k].messages);
    EXPECT_EQ(b.topics[k].bytes, a.topics[k].bytes);
    EXPECT_EQ(b.topics[k].writers, a.topics[k].writers) << a.topics[k].name;
    EXPECT_EQ(b.topics[k].first_ns, a.topics[k].first_ns);
    EXPECT_EQ(b.topics[k].last_ns, a.topics[k].last_ns);
  }
}

TEST(Recording, TheExtensionChoosesTheFormatAndAnUnknownOneIsRefused) {
  EXPECT_EQ(FormatForPath("a/run.mcap"), RecordingFormat::kMcap);
  EXPECT_EQ(FormatForPath("run.db"), RecordingFormat::kSqlite);
  try {
    CreateRecording(TempPath("run.bag"), {});
    FAIL() << "a .bag recording was created";
  } catch (const RecordError& e) {
    EXPECT_NE(std::string(e.what()).find("unknown recording format"), std::string::npos)
        << e.what();
  }
  // Reading goes by content: an MCAP file under another name still opens as MCAP.
  const std::string path = TempPath("renamed.db");
  WriteFile(path, McapCompression::kZstd, 10);
  EXPECT_EQ(OpenRecording(path)->Summarize().messages, 10);
  std::remove(path.c_str());
}

}  // namespace
}  // namespace dsim
