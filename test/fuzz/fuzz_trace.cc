// libFuzzer target: the tracker trace parser (the trace CSV of docs/file_formats.md). Any input
// either parses into a trace of finite, time-ordered samples or is refused with a TraceError.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "predictor/trace.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const dsim::predictor::Trace trace = dsim::predictor::ParseTraceCsv(text, "fuzz.csv");
    // What the parser promises its users; a breach is a finding.
    if (trace.samples.size() < 2) std::abort();
    for (size_t i = 0; i < trace.samples.size(); ++i) {
      const auto& s = trace.samples[i];
      if (!std::isfinite(s.t) || !s.position.allFinite()) std::abort();
      if (i > 0 && !(s.t > trace.samples[i - 1].t)) std::abort();
    }
  } catch (const dsim::predictor::TraceError&) {
  }
  return 0;
}
