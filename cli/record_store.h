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
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

struct sqlite3;
struct sqlite3_stmt;

namespace dsim {

// A file that is not a recording (or not one of this format version), or an I/O failure.
class RecordError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct RecordedMessage {
  std::string topic;
  int64_t timestamp_ns = 0;         // received
  int64_t source_timestamp_ns = 0;  // written
  std::string writer;
  std::vector<uint8_t> data;
};

struct TopicSummary {
  std::string name, type;
  int64_t messages = 0, bytes = 0, writers = 0;
  int64_t first_ns = 0, last_ns = 0;
};

struct RecordingSummary {
  std::map<std::string, std::string> metadata;
  std::vector<TopicSummary> topics;  // by name
  int64_t messages = 0, bytes = 0;
  int64_t first_ns = 0, last_ns = 0;
};

// Creates (or truncates) a recording and appends messages in batched transactions.
class RecordWriter {
 public:
  RecordWriter(const std::string& path, const std::map<std::string, std::string>& metadata);
  ~RecordWriter();
  RecordWriter(const RecordWriter&) = delete;
  RecordWriter& operator=(const RecordWriter&) = delete;

  void AddTopic(const std::string& name, const std::string& type, const std::string& qos_profile);
  void Append(const RecordedMessage& m);
  void Flush();  // commits what was appended
  int64_t written() const { return written_; }

 private:
  sqlite3* db_ = nullptr;
  sqlite3_stmt* insert_ = nullptr;
  std::map<std::string, int64_t> topic_ids_;
  bool in_transaction_ = false;
  int64_t written_ = 0;
};

// Reads a recording; throws RecordError on a file that is not one.
class RecordReader {
 public:
  explicit RecordReader(const std::string& path);
  ~RecordReader();
  RecordReader(const RecordReader&) = delete;
  RecordReader& operator=(const RecordReader&) = delete;

  RecordingSummary Summarize() const;
  // The topics and their types, by name.
  std::map<std::string, std::string> Topics() const;
  // Every message of the given topics (all when empty) in the order received; stop early by
  // returning false.
  void ForEach(const std::vector<std::string>& topics, const std::function<bool(const RecordedMessage&)>& fn) const;

 private:
  sqlite3* db_ = nullptr;
};

}  // namespace dsim
