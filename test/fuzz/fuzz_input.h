// A reader of fuzzer bytes for the structured targets: numbers are taken from the input as
// it comes, and a double can be any bit pattern (NaN, infinities, denormals) when asked.
#pragma once
#include <cstddef>
#include <cstdint>
#include <cstring>

namespace dsim::fuzz {

class Input {
 public:
  Input(const uint8_t* data, size_t size) : data_(data), size_(size) {}
  bool empty() const { return pos_ >= size_; }
  size_t remaining() const { return size_ - pos_; }
  const uint8_t* rest() const { return data_ + pos_; }

  uint8_t Byte() { return empty() ? 0 : data_[pos_++]; }
  uint32_t U32() {
    uint32_t v = 0;
    for (int i = 0; i < 4; ++i) v = (v << 8) | Byte();
    return v;
  }
  // A double from 8 raw bytes: every value a sender could put on the wire.
  double RawDouble() {
    uint64_t bits = 0;
    for (int i = 0; i < 8; ++i) bits = (bits << 8) | Byte();
    double v;
    std::memcpy(&v, &bits, sizeof v);
    return v;
  }
  // A value in [lo, hi] from 2 bytes: the plausible range, so that the fuzzer reaches the
  // code behind the validation too.
  double InRange(double lo, double hi) {
    const uint32_t v = (static_cast<uint32_t>(Byte()) << 8) | Byte();
    return lo + (hi - lo) * (v / 65535.0);
  }

 private:
  const uint8_t* data_;
  size_t size_;
  size_t pos_ = 0;
};

}  // namespace dsim::fuzz
