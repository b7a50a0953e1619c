#pragma once
// A histogram of latencies in fixed memory: percentiles of any number of samples without
// keeping them. Buckets grow geometrically by kRatio from kMinMs, so a percentile read from
// it is within a factor kRatio (0.5 %) of the nearest-rank percentile of the samples
// (common/stats.h's Percentile) for samples in [kMinMs, kMaxMs]; samples below kMinMs count
// in the first bucket and read as kMinMs, samples above kMaxMs (and NaN) in the last and read
// as kMaxMs, so nothing is lost from the count. A long-running process (the bridge forwards
// tens of thousands of messages a second) records every sample in 30 kB, where a vector of
// them grows by 8 bytes each.
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>

namespace dsim {

class LatencyHistogram {
 public:
  static constexpr double kMinMs = 1e-3;  // 1 us
  static constexpr double kMaxMs = 1e5;   // 100 s
  static constexpr double kRatio = 1.005;
  // Bucket b holds (kMinMs * kRatio^(b-1), kMinMs * kRatio^b]; b = 0..ceil(log(kMaxMs / kMinMs) /
  // log(kRatio)).
  static constexpr size_t kBuckets = 3695;

  void Add(double ms) {
    ++buckets_[Bucket(ms)];
    ++count_;
  }
  uint64_t count() const { return count_; }

  // The p-th percentile (0 < p <= 100) by nearest rank, as the upper edge of its bucket
  // (clamped to [kMinMs, kMaxMs]); 0 for no samples.
  double Percentile(double p) const {
    if (count_ == 0) return 0;
    uint64_t rank = static_cast<uint64_t>(std::ceil(p / 100.0 * static_cast<double>(count_)));
    if (rank == 0) rank = 1;
    uint64_t seen = 0;
    for (size_t b = 0; b < kBuckets; ++b) {
      seen += buckets_[b];
      if (seen >= rank) return UpperEdge(b);
    }
    return kMaxMs;
  }

 private:
  static size_t Bucket(double ms) {
    if (!(ms > kMinMs)) return ms <= kMinMs ? 0 : kBuckets - 1;  // NaN: the last bucket
    if (ms >= kMaxMs) return kBuckets - 1;
    const double b = std::ceil(std::log(ms / kMinMs) / std::log(kRatio));
    return b >= static_cast<double>(kBuckets - 1) ? kBuckets - 1 : static_cast<size_t>(b);
  }
  static double UpperEdge(size_t b) {
    const double edge = kMinMs * std::pow(kRatio, static_cast<double>(b));
    return edge < kMaxMs ? edge : kMaxMs;
  }

  std::array<uint64_t, kBuckets> buckets_{};
  uint64_t count_ = 0;
};

}  // namespace dsim
