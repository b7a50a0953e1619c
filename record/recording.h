#pragma once
// Recordings of dsim's topics (`dsim record`, `dsim replay`, `dsim info`) in either of two
// formats (docs/file_formats.md):
//   - SQLite (`.db`, `.db3`), laid out as rosbag2's sqlite3 storage: record/record_store.h;
//   - MCAP (`.mcap`), which Foxglove and the MCAP libraries open: record/mcap_recording.h.
// Both store every received sample as its CDR payload (XCDR1 with its 4-byte encapsulation
// header, as Fast DDS serializes it), its receive time and its writer's source time. No DDS
// here: payloads are opaque bytes.
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include "record/mcap_writer.h"

namespace dsim {

// A file that is not a recording (or not one of a known format version), or an I/O failure.
class RecordError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct RecordedTopic {
  std::string name;         // DDS topic name, "ModalState"
  std::string type;         // "dsim::ModalState"
  std::string qos_profile;  // of idl/dsim_qos.xml, "dsim.state_stream"
  std::string
      schema_idl;  // the type's IDL flattened into one text (MCAP's omgidl schema); may be empty
};

struct RecordedMessage {
  std::string topic;
  int64_t timestamp_ns = 0;         // received (ns of CLOCK_REALTIME)
  int64_t source_timestamp_ns = 0;  // written
  std::string writer;               // the writer's GUID (SQLite only; empty from MCAP)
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
  // What a damaged file lost (MCAP: chunks dropped, a cut-short end); empty when whole.
  std::vector<std::string> problems;
};

class RecordingWriter {
 public:
  virtual ~RecordingWriter() = default;
  virtual void AddTopic(const RecordedTopic& topic) = 0;
  // Throws RecordError for a topic not added.
  virtual void Append(const RecordedMessage& m) = 0;
  // Everything appended so far is in the file: it survives the process being killed.
  virtual void Flush() = 0;
  // Finishes the file (MCAP: its summary and footer); nothing can be appended afterwards.
  virtual void Close() = 0;
  virtual int64_t written() const = 0;
};

class RecordingReader {
 public:
  virtual ~RecordingReader() = default;
  virtual RecordingSummary Summarize() const = 0;
  // The topics and their types, by name.
  virtual std::map<std::string, std::string> Topics() const = 0;
  // Every message of the given topics (all when empty) in the order received; stop early by
  // returning false.
  virtual void ForEach(const std::vector<std::string>& topics,
                       const std::function<bool(const RecordedMessage&)>& fn) const = 0;
  // What could not be read (see RecordingSummary::problems), as found so far.
  virtual std::vector<std::string> Problems() const { return {}; }
};

enum class RecordingFormat { kSqlite, kMcap };

// By the file name's extension: .db / .db3 SQLite, .mcap MCAP; RecordError for any other.
RecordingFormat FormatForPath(const std::string& path);

struct RecordingOptions {
  McapCompression compression = McapCompression::kZstd;  // MCAP only
  uint64_t chunk_bytes = 1 << 20;                        // MCAP only
};

// A new recording at `path` in the format its extension names (an old file there is replaced).
std::unique_ptr<RecordingWriter> CreateRecording(const std::string& path,
                                                 const std::map<std::string, std::string>& metadata,
                                                 const RecordingOptions& options = {});

// Opens a recording of either format, told apart by its content (MCAP's magic), not its name.
std::unique_ptr<RecordingReader> OpenRecording(const std::string& path);

}  // namespace dsim
