#pragma once
// dsim recordings in MCAP (docs/file_formats.md, "MCAP recordings"): one Schema per type
// (encoding `omgidl`, name `dsim::<Type>`, the type's flattened IDL), one Channel per topic
// (message encoding `cdr`, metadata `qos_profile`), one Message per sample with
// log_time = receive time and publish_time = the writer's source time, and Metadata records:
// `dsim` (the recording's metadata: domain, started_ns) and one `dsim.writer` (`topic`,
// `writer` GUID) per DDS writer heard, written before that writer's first message.
#include <map>
#include <set>
#include <string>
#include <vector>

#include "record/mcap_reader.h"
#include "record/mcap_writer.h"
#include "record/recording.h"

namespace dsim {

class McapRecordWriter : public RecordingWriter {
 public:
  McapRecordWriter(const std::string& path, const std::map<std::string, std::string>& metadata,
                   const RecordingOptions& options);
  void AddTopic(const RecordedTopic& topic) override;
  void Append(const RecordedMessage& m) override;
  void Flush() override { mcap_.Flush(); }
  void Close() override { mcap_.Close(); }
  int64_t written() const override { return static_cast<int64_t>(mcap_.messages()); }

 private:
  McapWriter mcap_;
  std::map<std::string, uint16_t> schema_ids_;   // by type
  std::map<std::string, uint16_t> channel_ids_;  // by topic
  std::map<uint16_t, uint32_t> sequence_;        // last sequence number per channel
  std::set<std::string> writers_;
};

class McapRecordReader : public RecordingReader {
 public:
  explicit McapRecordReader(const std::string& path) : mcap_(path) {}
  RecordingSummary Summarize() const override;
  std::map<std::string, std::string> Topics() const override;
  void ForEach(const std::vector<std::string>& topics,
               const std::function<bool(const RecordedMessage&)>& fn) const override;
  std::vector<std::string> Problems() const override { return mcap_.problems(); }
  const McapReader& mcap() const { return mcap_; }

 private:
  std::string TypeOf(const McapChannel& c) const;
  McapReader mcap_;
};

}  // namespace dsim
