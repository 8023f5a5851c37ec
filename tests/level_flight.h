// A reference for the LQR's tests (tests/control/lqr_test.cc, tests/simulation/controller_law_test.cc):
// straight and level flight.
#pragma once

#include <Eigen/Core>
#include <string>

#include "aerobat/control/trajectory.h"
#include "aerobat/math/scalar.h"

namespace aerobat::testing {

/// Straight and level at speed V northward at altitude h (NED z = -h), the body y axis east (beta = 90 deg).
class LevelFlight final : public control::Trajectory {
 public:
  LevelFlight(double speed_mps, double altitude_m) : speed_(speed_mps), altitude_(altitude_m) {}
  control::TrajectorySample sample(double t_s) const override {
    control::TrajectorySample s;
    for (auto& p : s.p_I) p.setZero();
    s.p_I[0] = Eigen::Vector3d(speed_ * t_s, 0.0, -altitude_);
    s.p_I[1] = Eigen::Vector3d(speed_, 0.0, 0.0);
    s.beta_rad = {math::kHalfPi, 0.0, 0.0};
    return s;
  }
  double duration_s() const override { return 1e9; }
  std::string name() const override { return "level_flight"; }

 private:
  double speed_, altitude_;
};

}  // namespace aerobat::testing
