#include "record/mcap_writer.h"

#include <lz4frame.h>
#include <zstd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <limits>

#include "record/mcap_format.h"
#include "record/record_store.h"

#ifndef DSIM_VERSION
#define DSIM_VERSION "unknown"
#endif

namespace dsim {
namespace {

using mcap::Encoder;

void EncodeMap(Encoder& e, std::vector<uint8_t>* out, const std::map<std::string, std::string>& m) {
  const size_t at = out->size();
  e.U32(0);
  for (const auto& [k, v] : m) {
    e.String(k);
    e.String(v);
  }
  e.Put32(at, static_cast<uint32_t>(out->size() - at - 4));
}

void EncodeMap(Encoder& e, std::vector<uint8_t>* out, const std::map<uint16_t, uint64_t>& m) {
  const size_t at = out->size();
  e.U32(0);
  for (const auto& [k, v] : m) {
    e.U16(k);
    e.U64(v);
  }
  e.Put32(at, static_cast<uint32_t>(out->size() - at - 4));
}

}  // namespace

McapCompression ParseMcapCompression(const std::string& name) {
  if (name == "none") return McapCompression::kNone;
  if (name == "zstd") return McapCompression::kZstd;
  if (name == "lz4") return McapCompression::kLz4;
  throw RecordError("unknown compression '" + name + "'; use zstd, lz4 or none");
}

const char* McapCompressionField(McapCompression c) {
  switch (c) {
    case McapCompression::kZstd:
      return "zstd";
    case McapCompression::kLz4:
      return "lz4";
    case McapCompression::kNone:
      break;
  }
  return "";
}

McapWriter::McapWriter(const std::string& path, McapWriterOptions options)
    : path_(path), options_(std::move(options)) {
  if (options_.library.empty()) options_.library = "dsim " DSIM_VERSION;
  if (options_.chunk_bytes == 0) throw RecordError("MCAP chunk size must be > 0");
  file_ = std::fopen(path.c_str(), "wb");
  if (file_ == nullptr) throw RecordError("cannot create " + path + ": " + std::strerror(errno));
  std::setvbuf(file_, nullptr, _IOFBF, 1 << 16);
  std::vector<uint8_t> head(mcap::kMagic, mcap::kMagic + mcap::kMagicSize);
  Encoder e(&head);
  const size_t at = e.BeginRecord(mcap::kHeader);
  e.String(options_.profile);
  e.String(options_.library);
  e.EndRecord(at);
  try {
    WriteBytes(head.data(), head.size());
  } catch (...) {
    std::fclose(file_);
    file_ = nullptr;
    throw;
  }
  chunk_.reserve(options_.chunk_bytes + 4096);
}

McapWriter::~McapWriter() {
  try {
    Close();
  } catch (const RecordError&) {
    // Nothing more to do at destruction; Close() before to see the error.
  }
  if (file_ != nullptr) std::fclose(file_);
}

void McapWriter::CheckOpen(const char* what) const {
  if (closed_) throw RecordError(std::string(what) + " after " + path_ + " was closed");
}

void McapWriter::WriteBytes(const uint8_t* p, size_t n) {
  if (n == 0) return;
  if (std::fwrite(p, 1, n, file_) != n)
    throw RecordError("writing " + path_ + ": " + std::strerror(errno));
  data_crc_ = mcap::Crc32Update(data_crc_, p, n);
  offset_ += n;
}

uint16_t McapWriter::AddSchema(const std::string& name, const std::string& encoding,
                               const std::string& data) {
  CheckOpen("AddSchema");
  if (schema_records_.size() >= std::numeric_limits<uint16_t>::max())
    throw RecordError("too many MCAP schemas");
  const auto id = static_cast<uint16_t>(schema_records_.size() + 1);
  std::vector<uint8_t> r;
  Encoder e(&r);
  const size_t at = e.BeginRecord(mcap::kSchema);
  e.U16(id);
  e.String(name);
  e.String(encoding);
  e.String(data);  // uint32 length-prefixed bytes
  e.EndRecord(at);
  WriteChunk();  // the records before it stay before it
  WriteBytes(r.data(), r.size());
  schema_records_.push_back(std::move(r));
  return id;
}

uint16_t McapWriter::AddChannel(uint16_t schema_id, const std::string& topic,
                                const std::string& message_encoding,
                                const std::map<std::string, std::string>& metadata) {
  CheckOpen("AddChannel");
  if (schema_id > schema_records_.size()) {
    throw RecordError("channel " + topic + ": unknown schema id " + std::to_string(schema_id));
  }
  if (channel_records_.size() >= std::numeric_limits<uint16_t>::max())
    throw RecordError("too many MCAP channels");
  const auto id = static_cast<uint16_t>(channel_records_.size() + 1);
  std::vector<uint8_t> r;
  Encoder e(&r);
  const size_t at = e.BeginRecord(mcap::kChannel);
  e.U16(id);
  e.U16(schema_id);
  e.String(topic);
  e.String(message_encoding);
  EncodeMap(e, &r, metadata);
  e.EndRecord(at);
  WriteChunk();
  WriteBytes(r.data(), r.size());
  channel_records_.push_back(std::move(r));
  channel_ids_.insert(id);
  channel_message_counts_[id] = 0;
  return id;
}

void McapWriter::AddMetadata(const std::string& name,
                             const std::map<std::string, std::string>& entries) {
  CheckOpen("AddMetadata");
  std::vector<uint8_t> r;
  Encoder e(&r);
  const size_t at = e.BeginRecord(mcap::kMetadata);
  e.String(name);
  EncodeMap(e, &r, entries);
  e.EndRecord(at);
  WriteChunk();
  metadata_indexes_.push_back({offset_, r.size(), name});
  WriteBytes(r.data(), r.size());
}

void McapWriter::WriteMessage(uint16_t channel_id, uint32_t sequence, uint64_t log_time_ns,
                              uint64_t publish_time_ns, const uint8_t* data, size_t size) {
  CheckOpen("WriteMessage");
  if (!channel_ids_.count(channel_id))
    throw RecordError("message on unknown MCAP channel " + std::to_string(channel_id));
  const uint64_t at = chunk_.size();
  const uint64_t length = mcap::kMessageHeader + size;
  chunk_.resize(at + mcap::kRecordPrefix + length);
  uint8_t* p = chunk_.data() + at;
  auto put = [&p](uint64_t v, int n) {
    for (int i = 0; i < n; ++i) *p++ = static_cast<uint8_t>(v >> (8 * i));
  };
  put(mcap::kMessage, 1);
  put(length, 8);
  put(channel_id, 2);
  put(sequence, 4);
  put(log_time_ns, 8);
  put(publish_time_ns, 8);
  if (size > 0) std::memcpy(p, data, size);

  if (chunk_index_.empty()) {
    chunk_start_ns_ = chunk_end_ns_ = log_time_ns;
  } else {
    chunk_start_ns_ = std::min(chunk_start_ns_, log_time_ns);
    chunk_end_ns_ = std::max(chunk_end_ns_, log_time_ns);
  }
  chunk_index_[channel_id].emplace_back(log_time_ns, at);
  first_ns_ = message_count_ == 0 ? log_time_ns : std::min(first_ns_, log_time_ns);
  last_ns_ = message_count_ == 0 ? log_time_ns : std::max(last_ns_, log_time_ns);
  ++message_count_;
  ++channel_message_counts_[channel_id];
  if (chunk_.size() >= options_.chunk_bytes) WriteChunk();
}

void McapWriter::WriteChunk() {
  if (chunk_.empty()) return;
  const uint32_t crc = mcap::Crc32(chunk_.data(), chunk_.size());
  const uint8_t* records = chunk_.data();
  size_t records_size = chunk_.size();
  switch (options_.compression) {
    case McapCompression::kNone:
      break;
    case McapCompression::kZstd: {
      compressed_.resize(ZSTD_compressBound(chunk_.size()));
      const size_t n =
          ZSTD_compress(compressed_.data(), compressed_.size(), chunk_.data(), chunk_.size(), 1);
      if (ZSTD_isError(n)) throw RecordError(std::string("zstd: ") + ZSTD_getErrorName(n));
      records = compressed_.data();
      records_size = n;
      break;
    }
    case McapCompression::kLz4: {
      LZ4F_preferences_t prefs{};
      prefs.frameInfo.contentSize = chunk_.size();
      compressed_.resize(LZ4F_compressFrameBound(chunk_.size(), &prefs));
      const size_t n = LZ4F_compressFrame(compressed_.data(), compressed_.size(), chunk_.data(),
                                          chunk_.size(), &prefs);
      if (LZ4F_isError(n)) throw RecordError(std::string("lz4: ") + LZ4F_getErrorName(n));
      records = compressed_.data();
      records_size = n;
      break;
    }
  }
  const std::string compression = McapCompressionField(options_.compression);

  ChunkIndex index{};
  index.start_ns = chunk_start_ns_;
  index.end_ns = chunk_end_ns_;
  index.offset = offset_;
  index.compressed_size = records_size;
  index.uncompressed_size = chunk_.size();

  // The chunk record without its records field (written from where it lies), then the
  // message indexes: one write of the small parts each.
  scratch_.clear();
  Encoder e(&scratch_);
  const uint64_t content = 8 + 8 + 8 + 4 + 4 + compression.size() + 8 + records_size;
  e.U8(mcap::kChunk);
  e.U64(content);
  e.U64(chunk_index_.empty() ? 0 : chunk_start_ns_);
  e.U64(chunk_index_.empty() ? 0 : chunk_end_ns_);
  e.U64(chunk_.size());
  e.U32(crc);
  e.String(compression);
  e.U64(records_size);
  WriteBytes(scratch_.data(), scratch_.size());
  WriteBytes(records, records_size);
  index.length = mcap::kRecordPrefix + content;

  scratch_.clear();
  const uint64_t indexes_at = offset_;
  for (const auto& [channel, entries] : chunk_index_) {
    index.message_index_offsets[channel] = indexes_at + scratch_.size();
    const size_t at = e.BeginRecord(mcap::kMessageIndex);
    e.U16(channel);
    e.U32(static_cast<uint32_t>(entries.size() * 16));
    for (const auto& [t, off] : entries) {
      e.U64(t);
      e.U64(off);
    }
    e.EndRecord(at);
  }
  index.message_index_length = scratch_.size();
  WriteBytes(scratch_.data(), scratch_.size());
  chunk_indexes_.push_back(std::move(index));
  chunk_.clear();
  chunk_index_.clear();
}

void McapWriter::Flush() {
  CheckOpen("Flush");
  WriteChunk();
  if (std::fflush(file_) != 0) throw RecordError("writing " + path_ + ": " + std::strerror(errno));
}

void McapWriter::Close() {
  if (closed_ || file_ == nullptr) return;
  closed_ = true;
  WriteChunk();
  std::vector<uint8_t> out;
  Encoder e(&out);
  {
    const size_t at = e.BeginRecord(mcap::kDataEnd);
    e.U32(data_crc_);
    e.EndRecord(at);
  }
  const uint64_t summary_start = offset_ + out.size();
  // The summary, grouped by opcode; each group's place for the summary offsets.
  std::vector<std::tuple<uint8_t, uint64_t, uint64_t>> groups;
  auto group = [&](uint8_t op, auto&& write) {
    const uint64_t from = offset_ + out.size();
    write();
    const uint64_t length = offset_ + out.size() - from;
    if (length > 0) groups.emplace_back(op, from, length);
  };
  group(mcap::kSchema, [&] {
    for (const auto& r : schema_records_) e.Bytes(r.data(), r.size());
  });
  group(mcap::kChannel, [&] {
    for (const auto& r : channel_records_) e.Bytes(r.data(), r.size());
  });
  group(mcap::kStatistics, [&] {
    const size_t at = e.BeginRecord(mcap::kStatistics);
    e.U64(message_count_);
    e.U16(static_cast<uint16_t>(schema_records_.size()));
    e.U32(static_cast<uint32_t>(channel_records_.size()));
    e.U32(0);  // attachments
    e.U32(static_cast<uint32_t>(metadata_indexes_.size()));
    e.U32(static_cast<uint32_t>(chunk_indexes_.size()));
    e.U64(message_count_ ? first_ns_ : 0);
    e.U64(message_count_ ? last_ns_ : 0);
    EncodeMap(e, &out, channel_message_counts_);
    e.EndRecord(at);
  });
  group(mcap::kMetadataIndex, [&] {
    for (const auto& m : metadata_indexes_) {
      const size_t at = e.BeginRecord(mcap::kMetadataIndex);
      e.U64(m.offset);
      e.U64(m.length);
      e.String(m.name);
      e.EndRecord(at);
    }
  });
  group(mcap::kChunkIndex, [&] {
    for (const auto& c : chunk_indexes_) {
      const size_t at = e.BeginRecord(mcap::kChunkIndex);
      e.U64(c.start_ns);
      e.U64(c.end_ns);
      e.U64(c.offset);
      e.U64(c.length);
      EncodeMap(e, &out, c.message_index_offsets);
      e.U64(c.message_index_length);
      e.String(McapCompressionField(options_.compression));
      e.U64(c.compressed_size);
      e.U64(c.uncompressed_size);
      e.EndRecord(at);
    }
  });
  const uint64_t summary_offset_start = offset_ + out.size();
  for (const auto& [op, from, length] : groups) {
    const size_t at = e.BeginRecord(mcap::kSummaryOffset);
    e.U8(op);
    e.U64(from);
    e.U64(length);
    e.EndRecord(at);
  }
  e.U8(mcap::kFooter);
  e.U64(mcap::kFooterContent);  // known: the summary CRC below covers it
  e.U64(summary_start);
  e.U64(summary_offset_start);
  // The summary CRC covers the summary up to and including summary_offset_start.
  const size_t summary_in_out = summary_start - offset_;
  const uint32_t summary_crc =
      mcap::Crc32(out.data() + summary_in_out, out.size() - summary_in_out);
  e.U32(summary_crc);
  e.Bytes(mcap::kMagic, mcap::kMagicSize);
  WriteBytes(out.data(), out.size());
  const int flushed = std::fflush(file_);
  const int closed = std::fclose(file_);
  file_ = nullptr;
  if (flushed != 0 || closed != 0)
    throw RecordError("writing " + path_ + ": " + std::strerror(errno));
}

}  // namespace dsim
