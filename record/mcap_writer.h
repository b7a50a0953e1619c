#pragma once
// Writes an MCAP file (format version 0; docs/file_formats.md, "MCAP recordings"):
//
//   Magic Header [Schema|Channel|Metadata ... Chunk MessageIndex...]* DataEnd
//   Schema* Channel* Statistics Metadata-index* ChunkIndex* SummaryOffset* Footer Magic
//
// Schemas, channels and metadata go straight into the data section (outside chunks), so that
// a reader that scans a file cut short still knows every channel of every complete chunk.
// Messages are batched into chunks (optionally compressed with zstd or lz4 frames), each
// followed by one MessageIndex per channel it holds. A chunk is written when its records pass
// `chunk_bytes` (uncompressed) and at every Flush(); whatever was flushed survives a writer
// killed afterwards. Close() adds the data section's CRC and the summary section.
//
// Throws RecordError (record/record_store.h) on bad arguments and on I/O failure.
#include <cstdint>
#include <cstdio>
#include <map>
#include <set>
#include <string>
#include <vector>

namespace dsim {

enum class McapCompression { kNone, kZstd, kLz4 };

// "none", "zstd" or "lz4" (as on the command line); throws RecordError naming the choices.
McapCompression ParseMcapCompression(const std::string& name);
// The Chunk record's compression field: "", "zstd", "lz4".
const char* McapCompressionField(McapCompression c);

struct McapWriterOptions {
  McapCompression compression = McapCompression::kZstd;
  uint64_t chunk_bytes = 1 << 20;  // uncompressed records per chunk, at most (about)
  std::string profile;             // Header profile: empty (no well-known profile)
  std::string library;             // Header library; default "dsim <version>"
};

class McapWriter {
 public:
  McapWriter(const std::string& path, McapWriterOptions options);
  ~McapWriter();  // Close(); errors are lost then: Close() before to see them
  McapWriter(const McapWriter&) = delete;
  McapWriter& operator=(const McapWriter&) = delete;

  // A schema; returns its id (1, 2, ...).
  uint16_t AddSchema(const std::string& name, const std::string& encoding, const std::string& data);
  // A channel on `topic`; schema_id 0 (no schema) or one returned by AddSchema. Returns its id.
  uint16_t AddChannel(uint16_t schema_id, const std::string& topic,
                      const std::string& message_encoding,
                      const std::map<std::string, std::string>& metadata);
  // A Metadata record (between chunks: the open chunk is written first).
  void AddMetadata(const std::string& name, const std::map<std::string, std::string>& entries);
  // One message on a channel; times are ns since the Unix epoch.
  void WriteMessage(uint16_t channel_id, uint32_t sequence, uint64_t log_time_ns,
                    uint64_t publish_time_ns, const uint8_t* data, size_t size);
  // Writes the open chunk and hands everything written so far to the operating system.
  void Flush();
  // Flush, then DataEnd, the summary section, the footer and the closing magic. Idempotent.
  void Close();

  uint64_t messages() const { return message_count_; }
  uint64_t chunks() const { return chunk_indexes_.size(); }
  uint64_t bytes_written() const { return offset_; }

 private:
  struct ChunkIndex {
    uint64_t start_ns, end_ns, offset, length;
    std::map<uint16_t, uint64_t> message_index_offsets;
    uint64_t message_index_length, compressed_size, uncompressed_size;
  };
  struct MetadataIndex {
    uint64_t offset, length;
    std::string name;
  };
  void WriteBytes(const uint8_t* p, size_t n);  // to the file, counted in offset_ and the CRC
  void WriteChunk();
  void CheckOpen(const char* what) const;

  std::string path_;
  McapWriterOptions options_;
  std::FILE* file_ = nullptr;
  bool closed_ = false;
  uint64_t offset_ = 0;    // bytes written so far
  uint32_t data_crc_ = 0;  // running CRC of everything written (until DataEnd)

  std::vector<std::vector<uint8_t>> schema_records_, channel_records_;  // for the summary
  std::set<uint16_t> channel_ids_;
  std::vector<MetadataIndex> metadata_indexes_;
  std::vector<ChunkIndex> chunk_indexes_;
  std::map<uint16_t, uint64_t> channel_message_counts_;
  uint64_t message_count_ = 0, first_ns_ = 0, last_ns_ = 0;

  // The open chunk: its uncompressed records, their time span, and per channel the
  // (log_time, offset in the records) of each message.
  std::vector<uint8_t> chunk_;
  uint64_t chunk_start_ns_ = 0, chunk_end_ns_ = 0;
  std::map<uint16_t, std::vector<std::pair<uint64_t, uint64_t>>> chunk_index_;
  std::vector<uint8_t> scratch_, compressed_;
};

}  // namespace dsim
