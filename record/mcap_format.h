#pragma once
// The pieces of the MCAP container format (version 0) that its writer and reader share: the
// magic, the record opcodes, the CRC-32 the format checksums with, and little-endian
// encoding of its fixed-width fields. See docs/file_formats.md ("MCAP recordings").
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

namespace dsim::mcap {

// 0x89 'M' 'C' 'A' 'P' '0' '\r' '\n': at the start and at the end of every file; '0' is the
// major version.
inline constexpr uint8_t kMagic[8] = {0x89, 'M', 'C', 'A', 'P', '0', '\r', '\n'};
inline constexpr size_t kMagicSize = sizeof(kMagic);

enum Op : uint8_t {
  kHeader = 0x01,
  kFooter = 0x02,
  kSchema = 0x03,
  kChannel = 0x04,
  kMessage = 0x05,
  kChunk = 0x06,
  kMessageIndex = 0x07,
  kChunkIndex = 0x08,
  kAttachment = 0x09,
  kAttachmentIndex = 0x0A,
  kStatistics = 0x0B,
  kMetadata = 0x0C,
  kMetadataIndex = 0x0D,
  kSummaryOffset = 0x0E,
  kDataEnd = 0x0F,
};

// Every record: opcode (1 byte), content length (uint64), content.
inline constexpr size_t kRecordPrefix = 9;
// Footer content: summary_start, summary_offset_start (uint64 each), summary_crc (uint32).
inline constexpr size_t kFooterContent = 20;
// Message content before its data: channel_id, sequence, log_time, publish_time.
inline constexpr size_t kMessageHeader = 2 + 4 + 8 + 8;

// CRC-32 as zlib computes it (IEEE 802.3 polynomial, reflected, initial value and final xor
// 0xFFFFFFFF). Crc32Update continues a running CRC: start from 0, feed the bytes in order.
uint32_t Crc32Update(uint32_t crc, const uint8_t* data, size_t size);
inline uint32_t Crc32(const uint8_t* data, size_t size) { return Crc32Update(0, data, size); }

const char* OpName(uint8_t op);  // "Chunk", ... or "opcode 0x42"

// Appends fields little-endian, as the format stores them.
class Encoder {
 public:
  explicit Encoder(std::vector<uint8_t>* out) : out_(out) {}
  void U8(uint8_t v) { out_->push_back(v); }
  void U16(uint16_t v) { Le(v, 2); }
  void U32(uint32_t v) { Le(v, 4); }
  void U64(uint64_t v) { Le(v, 8); }
  void Bytes(const uint8_t* p, size_t n) { out_->insert(out_->end(), p, p + n); }
  void String(const std::string& s) {  // uint32 length, then the bytes
    U32(static_cast<uint32_t>(s.size()));
    Bytes(reinterpret_cast<const uint8_t*>(s.data()), s.size());
  }
  // Starts a record: opcode and a placeholder length; EndRecord fills the length in.
  size_t BeginRecord(uint8_t op) {
    U8(op);
    const size_t at = out_->size();
    U64(0);
    return at;
  }
  void EndRecord(size_t at) { Put64(at, out_->size() - at - 8); }
  void Put32(size_t at, uint32_t v) {
    for (int i = 0; i < 4; ++i) (*out_)[at + i] = static_cast<uint8_t>(v >> (8 * i));
  }
  void Put64(size_t at, uint64_t v) {
    for (int i = 0; i < 8; ++i) (*out_)[at + i] = static_cast<uint8_t>(v >> (8 * i));
  }

 private:
  void Le(uint64_t v, int n) {
    for (int i = 0; i < n; ++i) out_->push_back(static_cast<uint8_t>(v >> (8 * i)));
  }
  std::vector<uint8_t>* out_;
};

}  // namespace dsim::mcap
