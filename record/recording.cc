#include "record/recording.h"

#include "record/mcap_reader.h"
#include "record/mcap_recording.h"
#include "record/record_store.h"

namespace dsim {
namespace {

bool EndsWith(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() &&
         s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}

}  // namespace

RecordingFormat FormatForPath(const std::string& path) {
  if (EndsWith(path, ".mcap")) return RecordingFormat::kMcap;
  if (EndsWith(path, ".db") || EndsWith(path, ".db3")) return RecordingFormat::kSqlite;
  throw RecordError(path +
                    ": unknown recording format; name the file .mcap (MCAP) or .db (SQLite)");
}

std::unique_ptr<RecordingWriter> CreateRecording(const std::string& path,
                                                 const std::map<std::string, std::string>& metadata,
                                                 const RecordingOptions& options) {
  if (FormatForPath(path) == RecordingFormat::kMcap)
    return std::make_unique<McapRecordWriter>(path, metadata, options);
  return std::make_unique<RecordWriter>(path, metadata);
}

std::unique_ptr<RecordingReader> OpenRecording(const std::string& path) {
  if (McapReader::LooksLikeMcap(path)) return std::make_unique<McapRecordReader>(path);
  return std::make_unique<RecordReader>(path);
}

}  // namespace dsim
