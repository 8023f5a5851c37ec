// The identification's options validate themselves (docs/conventions.md, "Options"), and identify()
// calls it; the robust loss is one enum with one name table.
#include <gtest/gtest.h>

#include <limits>

#include "aerobat/identification/identify.h"
#include "test_support.h"
#include "validation_support.h"

namespace aerobat::identification {
namespace {

using testing::accepts;
using testing::rejects;

TEST(IdentifyOptions, TheDefaultsValidate) { EXPECT_TRUE(accepts(IdentifyOptions{})); }

TEST(IdentifyOptions, RejectsANonPositiveNodeIntervalNamingTheField) {
  IdentifyOptions o;
  o.node_interval_s = 0.0;
  EXPECT_TRUE(rejects(o, "node_interval_s", "0"));
  o.node_interval_s = std::numeric_limits<double>::infinity();
  EXPECT_TRUE(rejects(o, "node_interval_s", "inf"));
}

TEST(IdentifyOptions, RejectsANonPositiveHuberScaleOrSigmaNamingTheField) {
  IdentifyOptions o;
  o.huber_scale = -3.0;
  EXPECT_TRUE(rejects(o, "huber_scale", "-3"));
  const std::pair<const char*, double IdentifyOptions::*> sigmas[] = {
      {"sigma_position_m", &IdentifyOptions::sigma_position_m},
      {"sigma_attitude_rad", &IdentifyOptions::sigma_attitude_rad},
      {"sigma_velocity_mps", &IdentifyOptions::sigma_velocity_mps},
      {"sigma_rate_radps", &IdentifyOptions::sigma_rate_radps}};
  for (const auto& [name, sigma] : sigmas) {
    o = {};
    o.*sigma = 0.0;
    EXPECT_TRUE(rejects(o, name, "0"));
    o.*sigma = std::numeric_limits<double>::quiet_NaN();
    EXPECT_TRUE(rejects(o, name, "nan"));
  }
}

TEST(IdentifyOptions, RejectsIterationAndThreadCountsOutsideTheCommandLinesRanges) {
  IdentifyOptions o;
  o.max_iterations = 0;
  EXPECT_TRUE(rejects(o, "max_iterations", "0"));
  o.max_iterations = kMaxIdentifyIterations + 1;
  EXPECT_TRUE(rejects(o, "max_iterations", "100001"));
  o = {};
  o.threads = 0;
  EXPECT_TRUE(rejects(o, "threads", "0"));
  o.threads = kMaxIdentifyThreads + 1;
  EXPECT_TRUE(rejects(o, "threads", "65"));
  o.threads = kMaxIdentifyThreads;
  o.max_iterations = kMaxIdentifyIterations;
  EXPECT_TRUE(accepts(o));
}

TEST(IdentifyOptions, IdentifyRefusesBadOptionsBeforeItReadsTheLog) {
  IdentifyOptions o;
  o.node_interval_s = -0.5;
  try {
    identify(FlightLog{}, testing::nexus(), o);
    ADD_FAILURE() << "identify accepted it";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "node_interval_s");
    EXPECT_EQ(e.value(), "-0.5");
  }
}

TEST(RobustLoss, EveryLossHasOneNameThatParsesBackToIt) {
  EXPECT_EQ(io::names_of(robust_loss_names()), (std::vector<std::string>{"huber", "none"}));
  for (RobustLoss loss : {RobustLoss::kHuber, RobustLoss::kNone}) {
    EXPECT_EQ(io::parse_name(robust_loss_names(), to_string(loss), "--loss", "loss"), loss);
  }
  EXPECT_EQ(IdentifyOptions{}.loss, RobustLoss::kHuber) << "the default since issue 13";
  try {
    io::parse_name(robust_loss_names(), "cauchy", "--loss", "loss");
    ADD_FAILURE() << "an unknown loss was accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "--loss");
    EXPECT_EQ(e.value(), "cauchy");
  }
}

}  // namespace
}  // namespace aerobat::identification
