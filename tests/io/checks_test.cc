// The checks the options structs' validate() are made of (io/checks.h).
#include <gtest/gtest.h>

#include <limits>

#include "aerobat/io/checks.h"

namespace aerobat::io {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/// The InputError `check` throws, or a default one (empty field) if it throws none.
template <typename Check>
InputError error_of(Check check) {
  try {
    check();
  } catch (const InputError& e) {
    return e;
  }
  return InputError("", 0, "", "");
}

TEST(NumberText, IsTheShortestTextThatReadsBackAsTheNumber) {
  EXPECT_EQ(number_text(0.0), "0");
  EXPECT_EQ(number_text(-0.5), "-0.5");
  EXPECT_EQ(number_text(1e-300), "1e-300");
  EXPECT_EQ(number_text(0.1), "0.1");
  EXPECT_EQ(number_text(1.0000001), "1.0000001") << "more than 6 digits when 6 would not read back";
  EXPECT_EQ(number_text(kInf), "inf");
  EXPECT_EQ(number_text(kNaN), "nan");
}

TEST(Checks, RejectNaNInfinityAndTheWrongSignNamingTheFieldAndTheValue) {
  EXPECT_EQ(error_of([] { require_finite_positive("sigma_m", 0.0); }).value(), "0");
  EXPECT_EQ(error_of([] { require_finite_positive("sigma_m", kInf); }).field(), "sigma_m");
  EXPECT_EQ(error_of([] { require_finite_positive("sigma_m", kNaN); }).value(), "nan");
  EXPECT_NO_THROW(require_finite_positive("sigma_m", 1e-300));
  EXPECT_EQ(error_of([] { require_finite_non_negative("sigma_m", -1e-300); }).value(), "-1e-300");
  EXPECT_NO_THROW(require_finite_non_negative("sigma_m", 0.0));
  EXPECT_EQ(error_of([] { require_positive_bound("lost_m", kNaN); }).value(), "nan");
  EXPECT_EQ(error_of([] { require_positive_bound("lost_m", 0.0); }).field(), "lost_m");
  EXPECT_NO_THROW(require_positive_bound("lost_m", kInf));
}

TEST(Checks, AnIntervalsOpenEndsExcludeTheEndAndTheMessageSaysWhichEndsAreOpen) {
  const InputError open_low = error_of([] { require_within("tolerance", 0.0, 0.0, true, 1.0, false); });
  EXPECT_EQ(open_low.field(), "tolerance");
  EXPECT_EQ(open_low.value(), "0");
  EXPECT_EQ(open_low.problem(), "must lie in (0, 1]");
  EXPECT_NO_THROW(require_within("tolerance", 1.0, 0.0, true, 1.0, false));
  EXPECT_EQ(error_of([] { require_within("f", 1.0, 0.0, false, 1.0, true); }).problem(), "must lie in [0, 1)");
  EXPECT_NO_THROW(require_within("f", 0.0, 0.0, false, 1.0, true));
  EXPECT_EQ(error_of([] { require_within("f", kNaN, 0.0, false, 1.0, false); }).value(), "nan");
}

TEST(Checks, ACountOutsideItsRangeIsNamedWithTheRangeOrItsFloorAlone) {
  const InputError capped = error_of([] { require_count("threads", 65, 1, 64); });
  EXPECT_EQ(capped.value(), "65");
  EXPECT_EQ(capped.problem(), "must lie within [1, 64]");
  const InputError floor = error_of([] { require_count("max_steps", 0, 1, std::numeric_limits<long long>::max()); });
  EXPECT_EQ(floor.problem(), "must be >= 1");
  EXPECT_NO_THROW(require_count("threads", 64, 1, 64));
  EXPECT_EQ(error_of([] { require_size("runs", std::numeric_limits<std::size_t>::max(), 1, 10); }).value(),
            "18446744073709551615")
      << "a size_t above LLONG_MAX is not read as negative";
}

struct Inner {
  double tolerance = 0.0;
  void validate() const { require_finite_positive("tolerance", tolerance); }
};

TEST(Checks, AMembersFieldsArePrefixedWithItsName) {
  const InputError e = error_of([] { validate_member("newton", Inner{}); });
  EXPECT_EQ(e.field(), "newton.tolerance");
  EXPECT_EQ(e.value(), "0");
  EXPECT_EQ(e.problem(), "must be finite and > 0");
}

}  // namespace
}  // namespace aerobat::io
