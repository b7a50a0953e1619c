#include "predictor/trace.h"

#include <cmath>
#include <fstream>
#include <iomanip>
#include <sstream>

namespace dsim::predictor {
namespace {

std::vector<std::string> SplitCsv(const std::string& line) {
  std::vector<std::string> out;
  std::string cell;
  std::istringstream in(line);
  while (std::getline(in, cell, ',')) {
    const auto b = cell.find_first_not_of(" \t\r");
    const auto e = cell.find_last_not_of(" \t\r");
    out.push_back(b == std::string::npos ? "" : cell.substr(b, e - b + 1));
  }
  if (!line.empty() && line.back() == ',') out.push_back("");
  return out;
}

double ParseNumber(const std::string& cell, const std::string& where, const std::string& column) {
  if (cell.empty()) throw TraceError(where + ": column " + column + " is empty");
  size_t used = 0;
  double v = 0;
  try {
    v = std::stod(cell, &used);
  } catch (const std::exception&) {
    throw TraceError(where + ": column " + column + " is not a number: '" + cell + "'");
  }
  if (used != cell.size())
    throw TraceError(where + ": column " + column + " is not a number: '" + cell + "'");
  if (!std::isfinite(v))
    throw TraceError(where + ": column " + column + " is not finite: '" + cell + "'");
  return v;
}

}  // namespace

double Trace::mean_rate() const {
  if (samples.size() < 2 || duration() <= 0) return 0;
  return static_cast<double>(samples.size() - 1) / duration();
}

bool Trace::PositionAt(double t, double max_gap_s, Eigen::Vector3d* p) const {
  if (samples.empty() || t < samples.front().t || t > samples.back().t) return false;
  // First sample with time > t.
  size_t lo = 0, hi = samples.size();
  while (lo < hi) {
    const size_t mid = (lo + hi) / 2;
    if (samples[mid].t <= t)
      lo = mid + 1;
    else
      hi = mid;
  }
  if (lo == 0) return false;
  const TraceSample& a = samples[lo - 1];
  if (lo == samples.size()) {
    *p = a.position;
    return true;
  }
  const TraceSample& b = samples[lo];
  if (b.t - a.t > max_gap_s) return false;
  const double u = (t - a.t) / (b.t - a.t);
  *p = (1 - u) * a.position + u * b.position;
  return true;
}

Trace ParseTraceCsv(const std::string& text, const std::string& source) {
  Trace trace;
  trace.source = source;
  std::istringstream in(text);
  std::string line;
  int line_no = 0;
  int ct = -1, cx = -1, cy = -1, cz = -1, cqw = -1, cqx = -1, cqy = -1, cqz = -1;
  size_t columns = 0;
  bool header = false;
  while (std::getline(in, line)) {
    ++line_no;
    const std::string where = source + ":" + std::to_string(line_no);
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.find_first_not_of(" \t") == std::string::npos) continue;
    if (line[line.find_first_not_of(" \t")] == '#') continue;
    const std::vector<std::string> cells = SplitCsv(line);
    if (!header) {
      for (size_t i = 0; i < cells.size(); ++i) {
        const std::string& c = cells[i];
        int* slot = c == "t"    ? &ct
                    : c == "x"  ? &cx
                    : c == "y"  ? &cy
                    : c == "z"  ? &cz
                    : c == "qw" ? &cqw
                    : c == "qx" ? &cqx
                    : c == "qy" ? &cqy
                    : c == "qz" ? &cqz
                                : nullptr;
        if (!slot) continue;
        if (*slot >= 0) throw TraceError(where + ": column " + c + " appears twice in the header");
        *slot = static_cast<int>(i);
      }
      if (ct < 0 || cx < 0 || cy < 0 || cz < 0)
        throw TraceError(where + ": the header must name the columns t,x,y,z (found '" + line +
                         "')");
      const int nq = (cqw >= 0) + (cqx >= 0) + (cqy >= 0) + (cqz >= 0);
      if (nq != 0 && nq != 4) throw TraceError(where + ": orientation needs all of qw,qx,qy,qz");
      trace.has_orientation = nq == 4;
      columns = cells.size();
      header = true;
      continue;
    }
    if (cells.size() != columns)
      throw TraceError(where + ": " + std::to_string(cells.size()) + " columns, the header has " +
                       std::to_string(columns));
    TraceSample s;
    s.t = ParseNumber(cells[ct], where, "t");
    s.position = {ParseNumber(cells[cx], where, "x"), ParseNumber(cells[cy], where, "y"),
                  ParseNumber(cells[cz], where, "z")};
    if (trace.has_orientation) {
      Eigen::Quaterniond q(
          ParseNumber(cells[cqw], where, "qw"), ParseNumber(cells[cqx], where, "qx"),
          ParseNumber(cells[cqy], where, "qy"), ParseNumber(cells[cqz], where, "qz"));
      const double n = q.norm();
      if (std::abs(n - 1.0) > 1e-3) {
        std::ostringstream msg;
        msg << where << ": orientation is not a unit quaternion (norm " << n << ")";
        throw TraceError(msg.str());
      }
      s.orientation = q.normalized();
    }
    if (!trace.samples.empty() && s.t <= trace.samples.back().t) {
      std::ostringstream msg;
      msg << std::setprecision(12) << where << ": t = " << s.t << " does not increase (previous "
          << trace.samples.back().t << ")";
      throw TraceError(msg.str());
    }
    trace.samples.push_back(s);
  }
  if (!header) throw TraceError(source + ": empty trace (no header t,x,y,z)");
  if (trace.samples.size() < 2) throw TraceError(source + ": a trace needs at least two samples");
  return trace;
}

Trace LoadTraceCsv(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw TraceError(path + ": cannot open the trace");
  std::stringstream buf;
  buf << in.rdbuf();
  return ParseTraceCsv(buf.str(), path);
}

void SaveTraceCsv(const Trace& trace, const std::string& path) {
  std::ofstream out(path);
  if (!out) throw TraceError(path + ": cannot write the trace");
  out << (trace.has_orientation ? "t,x,y,z,qw,qx,qy,qz\n" : "t,x,y,z\n");
  out << std::setprecision(10);
  for (const auto& s : trace.samples) {
    out << s.t << ',' << s.position.x() << ',' << s.position.y() << ',' << s.position.z();
    if (trace.has_orientation)
      out << ',' << s.orientation.w() << ',' << s.orientation.x() << ',' << s.orientation.y() << ','
          << s.orientation.z();
    out << '\n';
  }
  if (!out) throw TraceError(path + ": writing the trace failed");
}

Trace Decimate(const Trace& trace, double rate_hz) {
  Trace out;
  out.source = trace.source + " @" + std::to_string(static_cast<int>(std::lround(rate_hz))) + " Hz";
  out.has_orientation = trace.has_orientation;
  const double period = 1.0 / rate_hz;
  for (const auto& s : trace.samples) {
    // A small tolerance keeps a 120 Hz tracker's every other sample at 60 Hz despite jitter.
    if (out.samples.empty() || s.t - out.samples.back().t >= 0.95 * period)
      out.samples.push_back(s);
  }
  return out;
}

void ScalePositions(Trace* trace, double units_per_m) {
  for (auto& s : trace->samples) s.position /= units_per_m;
}

}  // namespace dsim::predictor
