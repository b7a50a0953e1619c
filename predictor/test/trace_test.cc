#include "predictor/trace.h"

#include <gtest/gtest.h>

namespace dsim::predictor {
namespace {

std::string ErrorOf(const std::string& text) {
  try {
    ParseTraceCsv(text, "f.csv");
  } catch (const TraceError& e) {
    return e.what();
  }
  return "";
}

TEST(Trace, ParsesPositionsOrientationsAndIgnoresOtherColumns) {
  const Trace t = ParseTraceCsv(
      "t,x,y,z,qw,qx,qy,qz,extra\n0,1,2,3,1,0,0,0,9\n0.01,1.5,2,3,0,1,0,0,9\n", "f.csv");
  ASSERT_EQ(t.samples.size(), 2u);
  EXPECT_TRUE(t.has_orientation);
  EXPECT_DOUBLE_EQ(t.samples[1].position.x(), 1.5);
  EXPECT_DOUBLE_EQ(t.samples[1].orientation.x(), 1.0);
  Eigen::Vector3d p;
  ASSERT_TRUE(t.PositionAt(0.005, 0.1, &p));
  EXPECT_NEAR(p.x(), 1.25, 1e-12);
  EXPECT_FALSE(t.PositionAt(0.02, 0.1, &p));
  EXPECT_FALSE(t.PositionAt(0.005, 0.001, &p));  // across a gap longer than allowed
}

TEST(Trace, MalformedInputNamesFileLineAndReason) {
  EXPECT_EQ(ErrorOf("t,x,y\n0,1,2\n"),
            "f.csv:1: the header must name the columns t,x,y,z (found 't,x,y')");
  EXPECT_EQ(ErrorOf("t,x,y,z\n0,1,2,3\n0,1,2,3\n"),
            "f.csv:3: t = 0 does not increase (previous 0)");
  EXPECT_EQ(ErrorOf("t,x,y,z\n0,1,2,3\n0.1,nan,2,3\n"), "f.csv:3: column x is not finite: 'nan'");
  EXPECT_EQ(ErrorOf("t,x,y,z\n0,1,2,3\n0.1,1,2\n"), "f.csv:3: 3 columns, the header has 4");
  EXPECT_EQ(ErrorOf("t,x,y,z\n0,1,2,3\n0.1,1,abc,3\n"), "f.csv:3: column y is not a number: 'abc'");
  EXPECT_EQ(ErrorOf("t,x,y,z,qw,qx\n"), "f.csv:1: orientation needs all of qw,qx,qy,qz");
  EXPECT_EQ(ErrorOf("t,x,y,z,qw,qx,qy,qz\n0,0,0,0,2,0,0,0\n"),
            "f.csv:2: orientation is not a unit quaternion (norm 2)");
  EXPECT_EQ(ErrorOf("t,x,y,z\n0,1,2,3\n"), "f.csv: a trace needs at least two samples");
  EXPECT_EQ(ErrorOf(""), "f.csv: empty trace (no header t,x,y,z)");
}

TEST(Trace, DecimationKeepsOneSampleAPeriod) {
  Trace t;
  for (int k = 0; k < 121; ++k) {
    TraceSample s;
    s.t = k / 120.0;
    s.position.setZero();
    t.samples.push_back(s);
  }
  const Trace d = Decimate(t, 60);
  EXPECT_EQ(d.samples.size(), 61u);
  EXPECT_NEAR(d.mean_rate(), 60, 1e-9);
}

}  // namespace
}  // namespace dsim::predictor
