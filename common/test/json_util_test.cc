#include "common/json_util.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <nlohmann/json.hpp>

namespace dsim {
namespace {

TEST(JsonUtil, NonFiniteNumbersBecomeStrings) {
  std::string out;
  AppendJsonNumber(out, std::numeric_limits<double>::quiet_NaN());
  out += ",";
  AppendJsonNumber(out, std::numeric_limits<double>::infinity());
  out += ",";
  AppendJsonNumber(out, -std::numeric_limits<double>::infinity());
  EXPECT_EQ(out, "\"NaN\",\"Infinity\",\"-Infinity\"");
}

TEST(JsonUtil, FiniteNumbersRoundTrip) {
  const double values[] = {0.1, -1.0 / 3.0, 6.02214076e23, 1e-300, 0.0};
  for (double v : values) {
    std::string out;
    AppendJsonNumber(out, v);
    EXPECT_EQ(std::stod(out), v) << out;
  }
}

TEST(JsonUtil, SanitizeReplacesNestedNonFinite) {
  nlohmann::json j = {{"a", std::nan("")}, {"b", {1.0, std::numeric_limits<double>::infinity()}}};
  EXPECT_EQ(DumpJsonLine(j), R"({"a":"NaN","b":[1.0,"Infinity"]})");
}

}  // namespace
}  // namespace dsim
