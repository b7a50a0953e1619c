#pragma once
// JSON helpers shared by every process. The project's JSON never carries a bare NaN or
// null for a number: non-finite values are written as the strings "NaN", "Infinity" and
// "-Infinity" (docs/file_formats.md).
#include <nlohmann/json_fwd.hpp>
#include <string>

namespace dsim {

// Appends `value` to `out` as a JSON number with 17 significant digits (round-trips a
// double), or as one of the strings above when it is not finite.
void AppendJsonNumber(std::string& out, double value);

// Same, with `digits` significant digits (9 round-trips a float).
void AppendJsonNumber(std::string& out, double value, int digits);

// Returns a copy of `j` in which every non-finite number is replaced by its string form.
nlohmann::json SanitizeNonFinite(const nlohmann::json& j);

// Dumps `j` on one line after SanitizeNonFinite.
std::string DumpJsonLine(const nlohmann::json& j);

}  // namespace dsim
