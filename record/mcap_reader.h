#pragma once
// Reads an MCAP file (format version 0), whole or cut short.
//
// A file with a footer and a summary section is read through its summary (schemas, channels,
// statistics, metadata and chunk indexes), checked against the summary CRC. A file without
// one, or whose summary does not check, e.g. a recording whose writer was killed, is scanned
// from the start instead: record by record up to the first one that does not fit in the file
// or is not a record at all; every complete chunk before that point is read. Chunks are
// validated before use (record lengths, decompressed size, CRC of the uncompressed records
// where the writer stored one); one that fails is dropped, and every drop is reported in
// problems() with its offset and reason. A file that is not MCAP at all, or whose header is
// damaged, throws RecordError (record/record_store.h) naming the file and what is wrong.
//
// The file is memory-mapped; message views point into it or into a decompressed chunk and
// are valid only during the callback that receives them.
#include <cstddef>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <set>
#include <string>
#include <vector>

namespace dsim {

struct McapSchema {
  uint16_t id = 0;
  std::string name, encoding, data;
};

struct McapChannel {
  uint16_t id = 0, schema_id = 0;
  std::string topic, message_encoding;
  std::map<std::string, std::string> metadata;
};

struct McapMetadata {
  std::string name;
  std::map<std::string, std::string> entries;
};

struct McapMessageView {
  uint16_t channel_id = 0;
  uint32_t sequence = 0;
  uint64_t log_time_ns = 0, publish_time_ns = 0;
  const uint8_t* data = nullptr;
  size_t size = 0;
};

// Where a chunk lies and what it says of itself (from its chunk index, or its own header
// when the file was scanned).
struct McapChunkInfo {
  uint64_t offset = 0, length = 0;  // the whole Chunk record
  uint64_t start_ns = 0, end_ns = 0;
  std::string compression;
  uint64_t compressed_size = 0, uncompressed_size = 0;
};

struct McapStatistics {
  uint64_t message_count = 0;
  uint32_t chunk_count = 0, metadata_count = 0, channel_count = 0;
  uint64_t start_ns = 0, end_ns = 0;
  std::map<uint16_t, uint64_t> channel_message_counts;
};

class McapReader {
 public:
  explicit McapReader(const std::string& path);
  // Reads `size` bytes at `data`, which the caller keeps alive and unchanged while this reader
  // lives (a file read elsewhere, a fuzzer's input); `name` stands for the file in messages.
  McapReader(const uint8_t* data, size_t size, std::string name);
  ~McapReader();
  McapReader(const McapReader&) = delete;
  McapReader& operator=(const McapReader&) = delete;

  // True when the leading bytes are MCAP's magic (whatever follows).
  static bool LooksLikeMcap(const std::string& path);

  const std::string& path() const { return path_; }
  const std::string& profile() const { return profile_; }
  const std::string& library() const { return library_; }
  // Read through the summary section (false: scanned from the start).
  bool indexed() const { return indexed_; }
  const std::map<uint16_t, McapSchema>& schemas() const { return schemas_; }
  const std::map<uint16_t, McapChannel>& channels() const { return channels_; }
  const std::vector<McapMetadata>& metadata() const { return metadata_; }
  const std::vector<McapChunkInfo>& chunks() const { return chunks_; }
  // The summary's Statistics record, if the file was read through one that had it.
  const McapStatistics* statistics() const { return has_statistics_ ? &statistics_ : nullptr; }
  // What was dropped and why ("chunk at offset 1234: CRC mismatch ..."), in the order found;
  // ForEach adds the chunks that fail while it reads.
  const std::vector<std::string>& problems() const { return problems_; }

  // Every message of the readable chunks (and any outside chunks) in log-time order, file
  // order among equal times; messages on the channels in `channels` only, unless it is
  // empty. Stops early when fn returns false.
  void ForEach(const std::vector<uint16_t>& channels,
               const std::function<bool(const McapMessageView&)>& fn) const;

  // Checks the data section CRC of the DataEnd record against the bytes before it; `why`
  // says what did not match, or why there is nothing to check.
  enum class Crc { kMatches, kMismatch, kAbsent };
  Crc CheckDataCrc(std::string* why) const;

 private:
  struct Chunk;
  void Open();  // everything but mapping the file
  void ReadHeader();
  bool ReadSummary(std::string* why);
  void Scan();
  // Decompresses and validates one chunk; nullptr (and a problem) when it does not check.
  std::unique_ptr<Chunk> LoadChunk(const McapChunkInfo& info, bool register_channels) const;
  void AddSchema(McapSchema s) const;
  void AddChannel(McapChannel c) const;

  std::string path_;
  const uint8_t* data_ = nullptr;
  size_t size_ = 0;
  bool mapped_ = false;  // data_ is this reader's mapping of the file
  std::string profile_, library_;
  bool indexed_ = false;
  uint64_t data_end_offset_ = 0;  // offset of the DataEnd record; 0: none found
  mutable std::map<uint16_t, McapSchema> schemas_;
  mutable std::map<uint16_t, McapChannel> channels_;
  std::vector<McapMetadata> metadata_;
  std::vector<McapChunkInfo> chunks_;
  std::vector<uint64_t> loose_messages_;  // offsets of Message records outside chunks
  McapStatistics statistics_;
  bool has_statistics_ = false;
  mutable std::vector<std::string> problems_;
  mutable std::set<uint64_t> reported_chunks_;  // damaged chunks already in problems_
};

}  // namespace dsim
