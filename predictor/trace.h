// Recorded or synthetic tracker traces (docs/file_formats.md "Traces and noise models": CSV with
// header t,x,y,z and optionally qw,qx,qy,qz; seconds and metres; strictly increasing t; other
// columns ignored).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <stdexcept>
#include <string>
#include <vector>

namespace dsim::predictor {

struct TraceSample {
  double t = 0;              // s
  Eigen::Vector3d position;  // m
  Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();
};

struct Trace {
  std::string source;  // file name or generator description
  bool has_orientation = false;
  std::vector<TraceSample> samples;

  double duration() const { return samples.empty() ? 0.0 : samples.back().t - samples.front().t; }
  // Mean sample rate (Hz) over the whole trace.
  double mean_rate() const;
  // Position at time t, linear between samples (t inside the trace); false outside it or
  // across a gap longer than max_gap_s (no truth there).
  bool PositionAt(double t, double max_gap_s, Eigen::Vector3d* p) const;
};

// A malformed trace: what() is "file:line: reason".
class TraceError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

Trace LoadTraceCsv(const std::string& path);
Trace ParseTraceCsv(const std::string& text, const std::string& source);
void SaveTraceCsv(const Trace& trace, const std::string& path);

// Positions divided by units_per_m: a trace recorded in other units, in metres.
void ScalePositions(Trace* trace, double units_per_m);

// Every sample at least 1/rate_hz after the previously kept one (a slower tracker).
Trace Decimate(const Trace& trace, double rate_hz);

}  // namespace dsim::predictor
