#include "common/latency_histogram.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "common/stats.h"

namespace dsim {
namespace {

TEST(LatencyHistogram, PercentilesAreWithinOneBucketOfTheSamples) {
  std::mt19937 rng(7);
  std::lognormal_distribution<double> latency(0.0, 1.5);  // ms, spread over decades
  std::vector<double> samples;
  LatencyHistogram h;
  for (int i = 0; i < 100000; ++i) {
    const double ms = latency(rng);
    samples.push_back(ms);
    h.Add(ms);
  }
  EXPECT_EQ(h.count(), samples.size());
  for (double p : {1.0, 50.0, 90.0, 99.0, 99.9, 100.0}) {
    const double exact = Percentile(samples, p);
    // The bucket's upper edge: at or above the sample, below it times the bucket ratio.
    EXPECT_GE(h.Percentile(p), exact * (1 - 1e-12)) << p;
    EXPECT_LE(h.Percentile(p), exact * LatencyHistogram::kRatio * (1 + 1e-12)) << p;
  }
}

TEST(LatencyHistogram, OutOfRangeSamplesAreCountedAtTheEdges) {
  LatencyHistogram h;
  h.Add(-3);
  h.Add(0);
  h.Add(1e9);
  h.Add(std::numeric_limits<double>::quiet_NaN());
  EXPECT_EQ(h.count(), 4u);
  EXPECT_DOUBLE_EQ(h.Percentile(50), LatencyHistogram::kMinMs);
  EXPECT_DOUBLE_EQ(h.Percentile(100), LatencyHistogram::kMaxMs);
}

TEST(LatencyHistogram, TheLastBucketReachesTheUpperEdge) {
  // The bucket count covers kMaxMs exactly: a sample just below it is in range.
  LatencyHistogram h;
  h.Add(LatencyHistogram::kMaxMs * 0.999);
  EXPECT_LE(h.Percentile(50), LatencyHistogram::kMaxMs);
  EXPECT_GE(h.Percentile(50), LatencyHistogram::kMaxMs * 0.999);
  EXPECT_GE(std::pow(LatencyHistogram::kRatio, LatencyHistogram::kBuckets - 1),
            LatencyHistogram::kMaxMs / LatencyHistogram::kMinMs);
}

TEST(LatencyHistogram, EmptyReadsZero) { EXPECT_EQ(LatencyHistogram().Percentile(50), 0); }

}  // namespace
}  // namespace dsim
