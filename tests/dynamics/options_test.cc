// The flight model's options validate themselves (docs/conventions.md, "Options"), and the integrator
// and the vehicle call it.
#include <gtest/gtest.h>

#include <limits>
#include <memory>

#include "aerobat/dynamics/integrator.h"
#include "aerobat/dynamics/vehicle.h"
#include "test_support.h"
#include "validation_support.h"

namespace aerobat::dynamics {
namespace {

using testing::accepts;
using testing::rejects;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

TEST(AdaptiveOptions, TheDefaultsValidateAndEachRuleNamesItsField) {
  EXPECT_TRUE(accepts(AdaptiveOptions{}));
  AdaptiveOptions o;
  o.relative_tolerance = 0.0;
  EXPECT_TRUE(rejects(o, "relative_tolerance", "0"));
  o.relative_tolerance = 1.0;
  EXPECT_TRUE(rejects(o, "relative_tolerance", "1"));
  o = {};
  o.absolute_tolerance = -1e-12;
  EXPECT_TRUE(rejects(o, "absolute_tolerance", "-1e-12"));
  o.absolute_tolerance = 0.0;
  EXPECT_TRUE(accepts(o)) << "a purely relative error norm";
  o = {};
  o.min_step_s = 0.0;
  EXPECT_TRUE(rejects(o, "min_step_s", "0"));
  o = {};
  o.max_step_s = 1e-11;
  EXPECT_TRUE(rejects(o, "max_step_s", "1e-11")) << "below min_step_s";
  o = {};
  o.max_step_s = std::numeric_limits<double>::infinity();
  EXPECT_TRUE(rejects(o, "max_step_s", "inf"));
  o = {};
  o.initial_step_s = 1.0;
  EXPECT_TRUE(rejects(o, "initial_step_s", "1")) << "above max_step_s";
  o.initial_step_s = kNaN;
  EXPECT_TRUE(rejects(o, "initial_step_s", "nan"));
  o = {};
  o.max_steps = 0;
  EXPECT_TRUE(rejects(o, "max_steps", "0"));
}

TEST(AdaptiveOptions, TheIntegratorRefusesANonPositiveMinimumStepNamingTheField) {
  auto still = [](double, const RigidBodyState&) { return StateDerivative{}; };
  AdaptiveOptions o;
  o.min_step_s = -1.0;
  try {
    integrate_adaptive(still, 0.0, RigidBodyState{}, 1.0, o);
    ADD_FAILURE() << "integrate_adaptive accepted it";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "min_step_s");
    EXPECT_EQ(e.value(), "-1");
  }
}

TEST(VehicleOptions, TheDefaultsValidateAndAMomentLimitMustBePositive) {
  EXPECT_TRUE(accepts(VehicleOptions{}));
  VehicleOptions o;
  o.max_moment_B_Nm = Eigen::Vector3d(0.1, 0.0, 0.1);
  EXPECT_TRUE(rejects(o, "max_moment_B_Nm", "0"));
  o.max_moment_B_Nm = Eigen::Vector3d(0.1, 0.1, kNaN);
  EXPECT_TRUE(rejects(o, "max_moment_B_Nm", "nan"));
  o.max_moment_B_Nm = Eigen::Vector3d(0.1, std::numeric_limits<double>::infinity(), 0.1);
  EXPECT_TRUE(accepts(o)) << "infinity: that axis unclamped";
}

TEST(VehicleOptions, TheVehicleRefusesANegativeMomentLimitNamingItsValue) {
  VehicleOptions o;
  o.max_moment_B_Nm = Eigen::Vector3d(-0.1, 0.1, 0.1);
  try {
    Vehicle(testing::nexus(), std::make_shared<SimpleModel>(testing::nexus_constants().simple), o);
    ADD_FAILURE() << "Vehicle accepted it";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "max_moment_B_Nm");
    EXPECT_EQ(e.value(), "-0.1");
  }
}

}  // namespace
}  // namespace aerobat::dynamics
