// work_noise [--mib 64] [--chunks 600] [--chunk-ms 3] [--label NAME]
// The machine's own noise in the CPU time of fixed work, the floor under the balancer's work_s:
// the same chunk of work again and again, each timed with the thread's CPU clock. --mib 4
// stays in the caches; --mib 64 (the default) walks a buffer larger than them, as the steady
// balance scene's objects do. Run alone, then as several copies at once, each in a node's
// machine (launch_scripts/balance_experiment.sh --noise-floor does both). Prints one JSON
// line: the chunk's CPU time at the 10th, 50th and 90th percentile (ms) and p90 / p10.
// Exits non-zero only when it cannot run.
#include <CLI/CLI.hpp>
#include <algorithm>
#include <cstdint>
#include <iostream>
#include <nlohmann/json.hpp>
#include <vector>

#include "common/cpu_clock.h"
#include "common/stats.h"

int main(int argc, char** argv) {
  CLI::App app{"work_noise: the CPU time of one fixed chunk of work, again and again"};
  int mib = 64, chunks = 600;
  double chunk_ms = 3;
  std::string label;
  app.add_option("--mib", mib, "buffer the work walks (MiB)")->check(CLI::Range(1, 4096));
  app.add_option("--chunks", chunks, "chunks timed")->check(CLI::Range(10, 1000000));
  app.add_option("--chunk-ms", chunk_ms, "about this much CPU time per chunk")
      ->check(CLI::Range(0.1, 1000.0));
  app.add_option("--label", label, "a name for the output");
  CLI11_PARSE(app, argc, argv);

  const size_t n = static_cast<size_t>(mib) << 18;  // floats
  std::vector<float> buf(n);
  for (size_t i = 0; i < n; ++i) buf[i] = static_cast<float>(i & 1023);
  // A stride coprime with the size: every load a new cache line, in an order the prefetcher
  // does not follow far.
  const size_t stride = 4099;
  volatile float sink = 0;
  auto chunk = [&](size_t loads) {
    float acc = 0;
    size_t at = 0;
    for (size_t i = 0; i < loads; ++i) {
      at += stride;
      if (at >= n) at -= n;
      acc += buf[at] * 1.0001f;
    }
    sink = sink + acc;
  };
  // Calibrate the loads per chunk to --chunk-ms.
  size_t loads = 1 << 16;
  for (;;) {
    const double t0 = dsim::ThreadCpuS();
    chunk(loads);
    const double t = dsim::ThreadCpuS() - t0;
    if (t >= 1e-3 * chunk_ms || loads > (size_t{1} << 34)) {
      loads = static_cast<size_t>(static_cast<double>(loads) * 1e-3 * chunk_ms / std::max(t, 1e-9));
      break;
    }
    loads *= 2;
  }
  std::vector<double> ms;
  ms.reserve(static_cast<size_t>(chunks));
  for (int c = 0; c < chunks; ++c) {
    const double t0 = dsim::ThreadCpuS();
    chunk(loads);
    ms.push_back(1e3 * (dsim::ThreadCpuS() - t0));
  }
  const double p10 = dsim::Percentile(ms, 10), p50 = dsim::Percentile(ms, 50),
               p90 = dsim::Percentile(ms, 90);
  nlohmann::json out = {{"label", label},
                        {"mib", mib},
                        {"chunks", chunks},
                        {"p10_ms", p10},
                        {"p50_ms", p50},
                        {"p90_ms", p90},
                        {"p90_over_p10", p10 > 0 ? p90 / p10 : 0.0}};
  std::cout << out.dump() << std::endl;
  return 0;
}
