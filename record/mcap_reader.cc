#include "record/mcap_reader.h"

#include <fcntl.h>
#include <lz4frame.h>
#include <sys/mman.h>
#include <sys/stat.h>
#include <unistd.h>
#include <zstd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <queue>
#include <set>
#include <stdexcept>
#include <tuple>

#include "record/mcap_format.h"
#include "record/record_store.h"

namespace dsim {
namespace {

// Uncompressed chunks larger than this are refused rather than allocated: a damaged size
// field must not take the machine's memory (the writer's chunks are about 1 MiB).
constexpr uint64_t kMaxChunkBytes = uint64_t{1} << 30;

// A field that does not fit where it should; caught at the record or chunk it belongs to.
class FormatError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

std::string Hex(uint32_t v) {
  char buf[16];
  std::snprintf(buf, sizeof(buf), "0x%08x", v);
  return buf;
}

// Bounded little-endian reads over [p, p + n); `base` is the file offset of p, for messages.
class Cursor {
 public:
  Cursor(const uint8_t* p, uint64_t n, uint64_t base) : p_(p), n_(n), base_(base) {}
  uint64_t left() const { return n_ - pos_; }
  uint64_t pos() const { return pos_; }
  const uint8_t* here() const { return p_ + pos_; }
  void Need(uint64_t k, const char* what) const {
    if (k > left()) {
      throw FormatError(std::string(what) + " at offset " + std::to_string(base_ + pos_) +
                        " needs " + std::to_string(k) + " bytes, " + std::to_string(left()) +
                        " left");
    }
  }
  uint64_t Le(int k, const char* what) {
    Need(static_cast<uint64_t>(k), what);
    uint64_t v = 0;
    for (int i = 0; i < k; ++i) v |= static_cast<uint64_t>(p_[pos_ + i]) << (8 * i);
    pos_ += static_cast<uint64_t>(k);
    return v;
  }
  uint8_t U8(const char* what) { return static_cast<uint8_t>(Le(1, what)); }
  uint16_t U16(const char* what) { return static_cast<uint16_t>(Le(2, what)); }
  uint32_t U32(const char* what) { return static_cast<uint32_t>(Le(4, what)); }
  uint64_t U64(const char* what) { return Le(8, what); }
  std::string String(const char* what) {
    const uint32_t k = U32(what);
    Need(k, what);
    std::string s(reinterpret_cast<const char*>(here()), k);
    pos_ += k;
    return s;
  }
  void Skip(uint64_t k, const char* what) {
    Need(k, what);
    pos_ += k;
  }
  std::map<std::string, std::string> StringMap(const char* what) {
    Cursor m = Sub(U32(what), what);
    std::map<std::string, std::string> out;
    while (m.left() > 0) {
      std::string k = m.String(what);
      out[k] = m.String(what);
    }
    return out;
  }
  std::map<uint16_t, uint64_t> IdMap(const char* what) {
    Cursor m = Sub(U32(what), what);
    std::map<uint16_t, uint64_t> out;
    while (m.left() > 0) {
      const uint16_t k = m.U16(what);
      out[k] = m.U64(what);
    }
    return out;
  }
  // The next k bytes as a cursor of their own; this one moves past them.
  Cursor Sub(uint64_t k, const char* what) {
    Need(k, what);
    Cursor c(here(), k, base_ + pos_);
    pos_ += k;
    return c;
  }

 private:
  const uint8_t* p_;
  uint64_t n_, pos_ = 0, base_;
};

McapSchema ParseSchema(Cursor c) {
  McapSchema s;
  s.id = c.U16("schema id");
  s.name = c.String("schema name");
  s.encoding = c.String("schema encoding");
  s.data = c.String("schema data");
  return s;
}

McapChannel ParseChannel(Cursor c) {
  McapChannel ch;
  ch.id = c.U16("channel id");
  ch.schema_id = c.U16("channel schema id");
  ch.topic = c.String("channel topic");
  ch.message_encoding = c.String("channel message encoding");
  ch.metadata = c.StringMap("channel metadata");
  return ch;
}

McapMetadata ParseMetadata(Cursor c) {
  McapMetadata m;
  m.name = c.String("metadata name");
  m.entries = c.StringMap("metadata entries");
  return m;
}

McapMessageView ParseMessage(Cursor c) {
  McapMessageView m;
  m.channel_id = c.U16("message channel id");
  m.sequence = c.U32("message sequence");
  m.log_time_ns = c.U64("message log time");
  m.publish_time_ns = c.U64("message publish time");
  m.data = c.here();
  m.size = c.left();
  return m;
}

// The fields of a Chunk record before its records (content starts at the cursor).
struct ChunkHeader {
  uint64_t start_ns, end_ns, uncompressed_size;
  uint32_t crc;
  std::string compression;
  uint64_t records_size;
};

ChunkHeader ParseChunkHeader(Cursor& c) {
  ChunkHeader h;
  h.start_ns = c.U64("chunk start time");
  h.end_ns = c.U64("chunk end time");
  h.uncompressed_size = c.U64("chunk uncompressed size");
  h.crc = c.U32("chunk CRC");
  h.compression = c.String("chunk compression");
  h.records_size = c.U64("chunk records size");
  if (h.records_size != c.left()) {
    throw FormatError("chunk records field of " + std::to_string(h.records_size) +
                      " bytes in a record with " + std::to_string(c.left()) + " left");
  }
  return h;
}

}  // namespace

struct McapReader::Chunk {
  std::vector<uint8_t> owned;  // decompressed records (empty when stored uncompressed)
  std::vector<McapMessageView> messages;
};

bool McapReader::LooksLikeMcap(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  char magic[mcap::kMagicSize];
  if (!in.read(magic, sizeof(magic))) return false;
  return std::memcmp(magic, mcap::kMagic, mcap::kMagicSize) == 0;
}

McapReader::McapReader(const std::string& path) : path_(path) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) throw RecordError("cannot open " + path + ": " + std::strerror(errno));
  struct stat st {};
  if (::fstat(fd, &st) != 0) {
    const int err = errno;
    ::close(fd);
    throw RecordError("cannot open " + path + ": " + std::strerror(err));
  }
  size_ = static_cast<size_t>(st.st_size);
  if (size_ > 0) {
    void* m = ::mmap(nullptr, size_, PROT_READ, MAP_PRIVATE, fd, 0);
    if (m == MAP_FAILED) {
      const int err = errno;
      ::close(fd);
      throw RecordError("cannot map " + path + ": " + std::strerror(err));
    }
    data_ = static_cast<const uint8_t*>(m);
    mapped_ = true;
  }
  ::close(fd);
  try {
    Open();
  } catch (...) {
    if (mapped_) ::munmap(const_cast<uint8_t*>(data_), size_);
    throw;
  }
}

McapReader::McapReader(const uint8_t* data, size_t size, std::string name)
    : path_(std::move(name)), data_(data), size_(size) {
  Open();
}

McapReader::~McapReader() {
  if (mapped_) ::munmap(const_cast<uint8_t*>(data_), size_);
}

void McapReader::Open() {
  ReadHeader();
  std::string why;
  indexed_ = ReadSummary(&why);
  if (!indexed_) {
    problems_.push_back("no usable summary (" + why + "): scanned the data section");
    Scan();
  }
}

void McapReader::ReadHeader() {
  if (size_ < mcap::kMagicSize || std::memcmp(data_, mcap::kMagic, mcap::kMagicSize) != 0) {
    throw RecordError(path_ + " is not an MCAP file (it does not start with the MCAP magic)");
  }
  try {
    Cursor c(data_ + mcap::kMagicSize, size_ - mcap::kMagicSize, mcap::kMagicSize);
    const uint8_t op = c.U8("header opcode");
    if (op != mcap::kHeader)
      throw FormatError(std::string("the first record is a ") + mcap::OpName(op) +
                        ", not a Header");
    const uint64_t length = c.U64("header length");
    Cursor h = c.Sub(length, "header");
    profile_ = h.String("header profile");
    library_ = h.String("header library");
  } catch (const FormatError& e) {
    throw RecordError(path_ + ": damaged MCAP header: " + e.what());
  }
}

void McapReader::AddSchema(McapSchema s) const {
  if (s.id == 0) return;  // invalid by the format; ignored
  schemas_[s.id] = std::move(s);
}

void McapReader::AddChannel(McapChannel c) const { channels_[c.id] = std::move(c); }

bool McapReader::ReadSummary(std::string* why) {
  const size_t footer_record = mcap::kRecordPrefix + mcap::kFooterContent;
  if (size_ < 2 * mcap::kMagicSize + footer_record ||
      std::memcmp(data_ + size_ - mcap::kMagicSize, mcap::kMagic, mcap::kMagicSize) != 0) {
    *why = "no footer: the file was not closed";
    return false;
  }
  const uint64_t footer_at = size_ - mcap::kMagicSize - footer_record;
  try {
    Cursor f(data_ + footer_at, footer_record, footer_at);
    if (f.U8("footer opcode") != mcap::kFooter || f.U64("footer length") != mcap::kFooterContent) {
      throw FormatError("no Footer record before the closing magic");
    }
    const uint64_t summary_start = f.U64("summary start");
    const uint64_t summary_offset_start = f.U64("summary offset start");
    const uint32_t summary_crc = f.U32("summary CRC");
    if (summary_start == 0) throw FormatError("the footer points to no summary");
    if (summary_start < mcap::kMagicSize || summary_start > footer_at ||
        (summary_offset_start != 0 &&
         (summary_offset_start < summary_start || summary_offset_start > footer_at))) {
      throw FormatError("the footer's summary offsets lie outside the file");
    }
    if (summary_crc != 0) {
      const uint64_t end = footer_at + mcap::kRecordPrefix + 16;
      const uint32_t crc = mcap::Crc32(data_ + summary_start, end - summary_start);
      if (crc != summary_crc)
        throw FormatError("summary CRC " + Hex(crc) + " where the footer says " + Hex(summary_crc));
    }
    const uint64_t end = summary_offset_start != 0 ? summary_offset_start : footer_at;
    Cursor c(data_ + summary_start, end - summary_start, summary_start);
    std::vector<std::pair<uint64_t, uint64_t>> metadata_at;
    while (c.left() > 0) {
      const uint8_t op = c.U8("summary record opcode");
      const uint64_t length = c.U64("summary record length");
      Cursor r = c.Sub(length, mcap::OpName(op));
      switch (op) {
        case mcap::kSchema:
          AddSchema(ParseSchema(r));
          break;
        case mcap::kChannel:
          AddChannel(ParseChannel(r));
          break;
        case mcap::kChunkIndex: {
          McapChunkInfo ci;
          ci.start_ns = r.U64("chunk index start time");
          ci.end_ns = r.U64("chunk index end time");
          ci.offset = r.U64("chunk index offset");
          ci.length = r.U64("chunk index length");
          r.IdMap("chunk index message index offsets");
          r.U64("chunk index message index length");
          ci.compression = r.String("chunk index compression");
          ci.compressed_size = r.U64("chunk index compressed size");
          ci.uncompressed_size = r.U64("chunk index uncompressed size");
          if (ci.offset < mcap::kMagicSize || ci.length > summary_start ||
              ci.offset > summary_start - ci.length) {
            throw FormatError("a chunk index points outside the data section");
          }
          chunks_.push_back(std::move(ci));
          break;
        }
        case mcap::kStatistics: {
          statistics_.message_count = r.U64("statistics message count");
          r.U16("statistics schema count");
          statistics_.channel_count = r.U32("statistics channel count");
          r.U32("statistics attachment count");
          statistics_.metadata_count = r.U32("statistics metadata count");
          statistics_.chunk_count = r.U32("statistics chunk count");
          statistics_.start_ns = r.U64("statistics start time");
          statistics_.end_ns = r.U64("statistics end time");
          statistics_.channel_message_counts = r.IdMap("statistics channel message counts");
          has_statistics_ = true;
          break;
        }
        case mcap::kMetadataIndex: {
          const uint64_t offset = r.U64("metadata index offset");
          const uint64_t length2 = r.U64("metadata index length");
          metadata_at.emplace_back(offset, length2);
          break;
        }
        default:
          break;  // attachment indexes, records of later versions: not needed here
      }
    }
    for (const auto& [offset, length] : metadata_at) {
      if (offset < mcap::kMagicSize || length < mcap::kRecordPrefix || length > summary_start ||
          offset > summary_start - length) {
        throw FormatError("a metadata index points outside the data section");
      }
      Cursor m(data_ + offset, length, offset);
      if (m.U8("metadata opcode") != mcap::kMetadata)
        throw FormatError("a metadata index points to no Metadata record");
      const uint64_t content = m.U64("metadata length");
      metadata_.push_back(ParseMetadata(m.Sub(content, "metadata")));
    }
    // The DataEnd record just before the summary, if the writer put it there.
    const uint64_t data_end =
        summary_start >= mcap::kRecordPrefix + 4 ? summary_start - mcap::kRecordPrefix - 4 : 0;
    if (data_end >= mcap::kMagicSize && data_[data_end] == mcap::kDataEnd)
      data_end_offset_ = data_end;
    std::sort(chunks_.begin(), chunks_.end(),
              [](const McapChunkInfo& a, const McapChunkInfo& b) { return a.offset < b.offset; });
    return true;
  } catch (const FormatError& e) {
    *why = e.what();
    schemas_.clear();
    channels_.clear();
    chunks_.clear();
    metadata_.clear();
    statistics_ = McapStatistics{};
    has_statistics_ = false;
    return false;
  }
}

void McapReader::Scan() {
  uint64_t pos = mcap::kMagicSize;
  {
    Cursor c(data_ + pos, size_ - pos, pos);
    c.U8("header opcode");
    pos += mcap::kRecordPrefix + c.U64("header length");  // checked by ReadHeader
  }
  bool ended = false;
  while (pos < size_) {
    const uint64_t left = size_ - pos;
    if (left < mcap::kRecordPrefix) {
      problems_.push_back("the file ends in a record's first " + std::to_string(left) +
                          " bytes at offset " + std::to_string(pos) + "; dropped");
      return;
    }
    const uint8_t op = data_[pos];
    Cursor lc(data_ + pos + 1, 8, pos + 1);
    const uint64_t length = lc.U64("record length");
    if (op == 0) {
      problems_.push_back("no record at offset " + std::to_string(pos) +
                          " (opcode 0); the remaining " + std::to_string(left) + " bytes dropped");
      return;
    }
    if (length > left - mcap::kRecordPrefix) {
      problems_.push_back(std::string(mcap::OpName(op)) + " record at offset " +
                          std::to_string(pos) + " is cut short (length " + std::to_string(length) +
                          ", " + std::to_string(left - mcap::kRecordPrefix) +
                          " bytes left); dropped");
      return;
    }
    Cursor r(data_ + pos + mcap::kRecordPrefix, length, pos + mcap::kRecordPrefix);
    try {
      switch (op) {
        case mcap::kSchema:
          AddSchema(ParseSchema(r));
          break;
        case mcap::kChannel:
          AddChannel(ParseChannel(r));
          break;
        case mcap::kMetadata:
          metadata_.push_back(ParseMetadata(r));
          break;
        case mcap::kMessage:
          r.Need(mcap::kMessageHeader, "message");
          loose_messages_.push_back(pos);
          break;
        case mcap::kChunk: {
          const ChunkHeader h = ParseChunkHeader(r);
          McapChunkInfo ci;
          ci.offset = pos;
          ci.length = mcap::kRecordPrefix + length;
          ci.start_ns = h.start_ns;
          ci.end_ns = h.end_ns;
          ci.compression = h.compression;
          ci.compressed_size = h.records_size;
          ci.uncompressed_size = h.uncompressed_size;
          if (LoadChunk(ci, true) != nullptr) chunks_.push_back(std::move(ci));
          break;
        }
        case mcap::kDataEnd:
          data_end_offset_ = pos;
          ended = true;
          break;
        case mcap::kFooter:
          ended = true;
          break;
        case mcap::kHeader:
          throw FormatError("a second Header");
        default:
          break;  // indexes, attachments, private records
      }
    } catch (const FormatError& e) {
      problems_.push_back(std::string(mcap::OpName(op)) + " record at offset " +
                          std::to_string(pos) + " does not parse (" + e.what() + "); skipped");
    }
    if (ended) return;
    pos += mcap::kRecordPrefix + length;
  }
  problems_.push_back("the data section ends at offset " + std::to_string(size_) +
                      " without a DataEnd record: the writer did not finish the file");
}

std::unique_ptr<McapReader::Chunk> McapReader::LoadChunk(const McapChunkInfo& info,
                                                         bool register_channels) const {
  auto chunk = std::make_unique<Chunk>();
  try {
    if (info.length < mcap::kRecordPrefix || info.offset > size_ ||
        info.length > size_ - info.offset) {
      throw FormatError("lies outside the file");
    }
    Cursor c(data_ + info.offset, info.length, info.offset);
    if (c.U8("chunk opcode") != mcap::kChunk) throw FormatError("is no Chunk record");
    if (c.U64("chunk length") != info.length - mcap::kRecordPrefix)
      throw FormatError("length differs from its index");
    const ChunkHeader h = ParseChunkHeader(c);
    if (h.uncompressed_size > kMaxChunkBytes) {
      throw FormatError("claims " + std::to_string(h.uncompressed_size) +
                        " uncompressed bytes, more than " + std::to_string(kMaxChunkBytes));
    }
    const uint8_t* records = c.here();
    if (h.compression.empty()) {
      if (h.uncompressed_size != h.records_size)
        throw FormatError("uncompressed, yet its sizes differ");
    } else if (h.compression == "zstd") {
      chunk->owned.resize(h.uncompressed_size);
      const size_t n =
          ZSTD_decompress(chunk->owned.data(), chunk->owned.size(), records, h.records_size);
      if (ZSTD_isError(n)) throw FormatError(std::string("zstd: ") + ZSTD_getErrorName(n));
      if (n != h.uncompressed_size)
        throw FormatError("decompresses to " + std::to_string(n) + " bytes, not the size stated");
      records = chunk->owned.data();
    } else if (h.compression == "lz4") {
      chunk->owned.resize(h.uncompressed_size);
      LZ4F_dctx* dctx = nullptr;
      if (LZ4F_isError(LZ4F_createDecompressionContext(&dctx, LZ4F_VERSION)))
        throw FormatError("lz4: no context");
      size_t out_at = 0, in_at = 0, hint = 1;
      while (hint != 0 && in_at < h.records_size) {
        size_t out_n = chunk->owned.size() - out_at, in_n = h.records_size - in_at;
        hint = LZ4F_decompress(dctx, chunk->owned.data() + out_at, &out_n, records + in_at, &in_n,
                               nullptr);
        if (LZ4F_isError(hint)) {
          LZ4F_freeDecompressionContext(dctx);
          throw FormatError(std::string("lz4: ") + LZ4F_getErrorName(hint));
        }
        out_at += out_n;
        in_at += in_n;
        if (out_n == 0 && in_n == 0) break;  // no progress: output full or input exhausted
      }
      LZ4F_freeDecompressionContext(dctx);
      if (hint != 0 || out_at != h.uncompressed_size) {
        throw FormatError("lz4 frame decompresses to " + std::to_string(out_at) +
                          " bytes, not the " + std::to_string(h.uncompressed_size) + " stated");
      }
      records = chunk->owned.data();
    } else {
      throw FormatError("unsupported compression '" + h.compression + "'");
    }
    if (h.crc != 0) {
      const uint32_t crc = mcap::Crc32(records, h.uncompressed_size);
      if (crc != h.crc)
        throw FormatError("CRC " + Hex(crc) + " of its records where it says " + Hex(h.crc));
    }
    Cursor rc(records, h.uncompressed_size, 0);
    while (rc.left() > 0) {
      const uint8_t op = rc.U8("record opcode in chunk");
      const uint64_t length = rc.U64("record length in chunk");
      Cursor r = rc.Sub(length, mcap::OpName(op));
      if (op == mcap::kMessage) {
        chunk->messages.push_back(ParseMessage(r));
      } else if (op == mcap::kSchema && register_channels) {
        AddSchema(ParseSchema(r));
      } else if (op == mcap::kChannel && register_channels) {
        AddChannel(ParseChannel(r));
      }
    }
  } catch (const FormatError& e) {
    if (reported_chunks_.insert(info.offset).second) {
      problems_.push_back("chunk at offset " + std::to_string(info.offset) + " " + e.what() +
                          "; dropped");
    }
    return nullptr;
  }
  return chunk;
}

void McapReader::ForEach(const std::vector<uint16_t>& channels,
                         const std::function<bool(const McapMessageView&)>& fn) const {
  const std::set<uint16_t> wanted(channels.begin(), channels.end());
  auto keep = [&](const McapMessageView& m) {
    return channels_.count(m.channel_id) && (wanted.empty() || wanted.count(m.channel_id));
  };
  // Sources in order of their earliest log time: every chunk, and the messages outside chunks
  // as one more. A message is due once no source still to be opened can hold an earlier one.
  struct Source {
    uint64_t start_ns, file_offset;
    const McapChunkInfo* chunk;  // nullptr: the messages outside chunks
  };
  std::vector<Source> sources;
  for (const auto& c : chunks_) sources.push_back({c.start_ns, c.offset, &c});
  std::vector<McapMessageView> loose;
  for (uint64_t at : loose_messages_) {
    Cursor c(data_ + at + 1, 8, at + 1);
    const uint64_t length = c.U64("message length");
    loose.push_back(
        ParseMessage(Cursor(data_ + at + mcap::kRecordPrefix, length, at + mcap::kRecordPrefix)));
  }
  if (!loose.empty()) {
    uint64_t first = loose.front().log_time_ns;
    for (const auto& m : loose) first = std::min(first, m.log_time_ns);
    sources.push_back({first, loose_messages_.front(), nullptr});
  }
  std::sort(sources.begin(), sources.end(), [](const Source& a, const Source& b) {
    return std::tie(a.start_ns, a.file_offset) < std::tie(b.start_ns, b.file_offset);
  });
  // (log time, source's file offset, index in source): file order among equal times.
  using Key = std::tuple<uint64_t, uint64_t, size_t>;
  struct Pending {
    Key key;
    McapMessageView view;
    bool operator>(const Pending& o) const { return key > o.key; }
  };
  std::priority_queue<Pending, std::vector<Pending>, std::greater<Pending>> heap;
  std::map<uint64_t, std::unique_ptr<Chunk>> open;  // by file offset, until their messages are out
  std::map<uint64_t, size_t> left_in;               // messages still in the heap per open chunk
  for (size_t i = 0; i < sources.size(); ++i) {
    const Source& s = sources[i];
    if (s.chunk != nullptr) {
      auto chunk = LoadChunk(*s.chunk, false);
      size_t kept = 0;
      for (size_t k = 0; chunk != nullptr && k < chunk->messages.size(); ++k) {
        const McapMessageView& m = chunk->messages[k];
        if (!keep(m)) continue;
        heap.push({Key{m.log_time_ns, s.file_offset, k}, m});
        ++kept;
      }
      if (kept > 0) {
        left_in[s.file_offset] = kept;
        open[s.file_offset] = std::move(chunk);
      }
    } else {
      for (size_t k = 0; k < loose.size(); ++k) {
        if (keep(loose[k])) heap.push({Key{loose[k].log_time_ns, loose_messages_[k], 0}, loose[k]});
      }
    }
    const uint64_t next_start = i + 1 < sources.size() ? sources[i + 1].start_ns : UINT64_MAX;
    while (!heap.empty() && (std::get<0>(heap.top().key) < next_start || i + 1 == sources.size())) {
      const Pending p = heap.top();
      heap.pop();
      if (!fn(p.view)) return;
      auto it = left_in.find(std::get<1>(p.key));
      if (it != left_in.end() && --it->second == 0) {
        open.erase(it->first);
        left_in.erase(it);
      }
    }
  }
}

McapReader::Crc McapReader::CheckDataCrc(std::string* why) const {
  if (data_end_offset_ == 0) {
    *why = "no DataEnd record";
    return Crc::kAbsent;
  }
  Cursor c(data_ + data_end_offset_, size_ - data_end_offset_, data_end_offset_);
  c.U8("data end opcode");
  if (c.U64("data end length") < 4 || c.left() < 4) {
    *why = "DataEnd record too short";
    return Crc::kMismatch;
  }
  const uint32_t stored = c.U32("data section CRC");
  if (stored == 0) {
    *why = "the writer stored no data section CRC";
    return Crc::kAbsent;
  }
  const uint32_t crc = mcap::Crc32(data_, data_end_offset_);
  if (crc != stored) {
    *why = "data section CRC " + Hex(crc) + " where DataEnd says " + Hex(stored);
    return Crc::kMismatch;
  }
  return Crc::kMatches;
}

}  // namespace dsim
