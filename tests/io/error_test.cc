#include "aerobat/error.h"

#include <gtest/gtest.h>

namespace aerobat {
namespace {

TEST(InputError, NamesFileLineFieldProblemAndValueOnOneLine) {
  InputError error("wing.yaml", 12, "solver.stations", "must be >= 8", "3");
  EXPECT_STREQ(error.what(), "wing.yaml:12: solver.stations: must be >= 8 (got 3)");
}

TEST(InputError, LeavesOutUnknownPartsAndFoldsNewlines) {
  InputError error("", 0, "alpha", "bad\nrange", "");
  EXPECT_STREQ(error.what(), "alpha: bad range");
}

TEST(AerobatAssert, ThrowsInternalErrorWithTheCondition) {
  EXPECT_THROW(AEROBAT_ASSERT(1 == 2, "one is not two"), InternalError);
}

}  // namespace
}  // namespace aerobat
