#pragma once
// The file of `dsim record` / `dsim replay` / `dsim info`: an SQLite database laid out the way
// rosbag2's sqlite3 storage is. Every received sample is one row of `messages`: its topic,
// the time it was received (`timestamp`, ns of CLOCK_REALTIME), the writer's source time, the
// writer's GUID and the CDR-serialized payload (with its encapsulation header) exactly as a
// DataWriter of the topic's type would send it. No DDS here: payloads are opaque bytes.
//
//   topics(id INTEGER PRIMARY KEY, name TEXT UNIQUE, type TEXT, qos_profile TEXT)
//   messages(id INTEGER PRIMARY KEY, topic_id INTEGER, timestamp INTEGER,
//            source_timestamp INTEGER, writer TEXT, data BLOB)
//   metadata(key TEXT PRIMARY KEY, value TEXT)    -- format, version, domain, started_ns
#include <cstdint>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "record/recording.h"

struct sqlite3;
struct sqlite3_stmt;

namespace dsim {

// Creates (or truncates) a recording and appends messages in batched transactions.
class RecordWriter : public RecordingWriter {
 public:
  RecordWriter(const std::string& path, const std::map<std::string, std::string>& metadata);
  ~RecordWriter() override;
  RecordWriter(const RecordWriter&) = delete;
  RecordWriter& operator=(const RecordWriter&) = delete;

  void AddTopic(const RecordedTopic& topic) override;  // the schema is not stored
  void Append(const RecordedMessage& m) override;
  void Flush() override;  // commits what was appended
  void Close() override { Flush(); }
  int64_t written() const override { return written_; }

 private:
  sqlite3* db_ = nullptr;
  sqlite3_stmt* insert_ = nullptr;
  std::map<std::string, int64_t> topic_ids_;
  bool in_transaction_ = false;
  int64_t written_ = 0;
};

// Reads a recording; throws RecordError on a file that is not one.
class RecordReader : public RecordingReader {
 public:
  explicit RecordReader(const std::string& path);
  ~RecordReader() override;
  RecordReader(const RecordReader&) = delete;
  RecordReader& operator=(const RecordReader&) = delete;

  RecordingSummary Summarize() const override;
  std::map<std::string, std::string> Topics() const override;
  void ForEach(const std::vector<std::string>& topics,
               const std::function<bool(const RecordedMessage&)>& fn) const override;

 private:
  sqlite3* db_ = nullptr;
};

}  // namespace dsim
