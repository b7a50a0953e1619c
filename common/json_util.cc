#include "common/json_util.h"

#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>

namespace dsim {

void AppendJsonNumber(std::string& out, double value, int digits) {
  if (std::isnan(value)) {
    out += "\"NaN\"";
  } else if (std::isinf(value)) {
    out += value > 0 ? "\"Infinity\"" : "\"-Infinity\"";
  } else {
    char buffer[40];
    const int n = std::snprintf(buffer, sizeof buffer, "%.*g", digits, value);
    out.append(buffer, static_cast<size_t>(n));
  }
}

void AppendJsonNumber(std::string& out, double value) { AppendJsonNumber(out, value, 17); }

nlohmann::json SanitizeNonFinite(const nlohmann::json& j) {
  if (j.is_number_float()) {
    const double v = j.get<double>();
    if (std::isnan(v)) return "NaN";
    if (std::isinf(v)) return v > 0 ? "Infinity" : "-Infinity";
    return j;
  }
  if (j.is_array()) {
    nlohmann::json out = nlohmann::json::array();
    for (const auto& e : j) out.push_back(SanitizeNonFinite(e));
    return out;
  }
  if (j.is_object()) {
    nlohmann::json out = nlohmann::json::object();
    for (auto it = j.begin(); it != j.end(); ++it) out[it.key()] = SanitizeNonFinite(it.value());
    return out;
  }
  return j;
}

std::string DumpJsonLine(const nlohmann::json& j) { return SanitizeNonFinite(j).dump(); }

}  // namespace dsim
