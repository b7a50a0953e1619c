#pragma once
// Summary statistics of measured samples.
#include <algorithm>
#include <cmath>
#include <vector>

namespace dsim {

// The p-th percentile (0 < p <= 100) by nearest rank; 0 for no samples.
inline double Percentile(std::vector<double> samples, double p) {
  if (samples.empty()) return 0;
  std::sort(samples.begin(), samples.end());
  const size_t rank =
      static_cast<size_t>(std::ceil(p / 100.0 * static_cast<double>(samples.size())));
  return samples[std::min(samples.size() - 1, rank == 0 ? 0 : rank - 1)];
}

}  // namespace dsim
