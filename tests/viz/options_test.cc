// The replay's options validate themselves (docs/conventions.md, "Options"), and the page's builder
// calls it before it reads anything.
#include <gtest/gtest.h>

#include <limits>

#include "aerobat/viz/replay.h"
#include "test_support.h"
#include "validation_support.h"

namespace aerobat::viz {
namespace {

using testing::accepts;
using testing::rejects;

TEST(ReplayOptions, TheDefaultsValidateAndEachRuleNamesItsField) {
  EXPECT_TRUE(accepts(ReplayOptions{}));
  ReplayOptions o;
  o.max_frame_rate_hz = 0.0;
  EXPECT_TRUE(rejects(o, "max_frame_rate_hz", "0"));
  o.max_frame_rate_hz = std::numeric_limits<double>::quiet_NaN();
  EXPECT_TRUE(rejects(o, "max_frame_rate_hz", "nan"));
  o = {};
  o.max_frames = 1;
  EXPECT_TRUE(rejects(o, "max_frames", "1"));
  o = {};
  o.strip_bins = 9;
  EXPECT_TRUE(rejects(o, "strip_bins", "9"));
}

TEST(ReplayOptions, TheReplayRefusesBadOptionsBeforeItLooksForTheLog) {
  ReplayOptions o;
  o.max_frames = 0;
  try {
    replay_html("/nonexistent/log.csv", testing::nexus(), o);
    ADD_FAILURE() << "replay_html accepted it";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "max_frames");
    EXPECT_EQ(e.value(), "0");
  }
}

}  // namespace
}  // namespace aerobat::viz
