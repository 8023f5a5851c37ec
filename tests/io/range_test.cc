// The ranges "start:stop:step" of the command line and the Python module (io/range.h).
#include "aerobat/io/range.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "aerobat/error.h"

namespace aerobat::io {
namespace {

TEST(AlphaRange, ParsesStartStopStepInclusive) {
  const AlphaRange r = parse_alpha_range("0:90:1");
  EXPECT_EQ(r.angles_deg().size(), 91u);
  EXPECT_DOUBLE_EQ(r.angles_deg().back(), 90.0);
  EXPECT_EQ(parse_alpha_range("10").angles_deg(), std::vector<double>{10.0});
}

TEST(AlphaRange, RejectsBadRangesNamingTheOptionAndText) {
  for (const char* bad : {"0:90:0", "0:90", "a:b:c", "90:0:1", "0:100:1", "nan", "0:inf:1", "0:90:-1"}) {
    try {
      parse_alpha_range(bad);
      ADD_FAILURE() << bad << " accepted";
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("--alpha"), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(bad), std::string::npos) << e.what();
    }
  }
}

TEST(NumberRange, KeepsTheStopValueThatRoundingPutsJustBeyondTheLastWholeStep) {
  // (0.3 - 0) / 0.1 = 2.9999999999999996 in doubles: the range still has four values, the last one 0.3.
  const std::vector<double> v = parse_range("0:0.3:0.1", "--speed", 0.0, 1.0, "m/s").values();
  ASSERT_EQ(v.size(), 4u);
  EXPECT_NEAR(v.back(), 0.3, 1e-15);
  // ... and a stop a tenth of a step short of the next value does not add one.
  EXPECT_EQ(parse_range("0:0.29:0.1", "--speed", 0.0, 1.0, "m/s").values().size(), 3u);
}

TEST(NumberRange, RejectsARangeOfMoreThanItsMostValuesNamingTheField) {
  try {
    (void)parse_range("0:200:0.001", "--speed", 0.0, 200.0, "m/s");
    ADD_FAILURE() << "200000 values accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "--speed");
    EXPECT_EQ(e.value(), "0:200:0.001");
  }
}

}  // namespace
}  // namespace aerobat::io
