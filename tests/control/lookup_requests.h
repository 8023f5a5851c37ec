// The look-up requests of the control tests (control_test.cc, optimal_lookup_test.cc): a path's velocity
// with its derivatives, flown by the Nexus with one turning, climbing desired acceleration and one
// turning heading, all with analytic derivatives.
#pragma once

#include <Eigen/Core>
#include <cmath>

#include "aerobat/control/lookup.h"
#include "aerobat/dynamics/state.h"
#include "test_support.h"

namespace aerobat::testing {

/// The request at time t for the velocity u with its derivatives u1, u2: the Nexus's mass
/// (nexus_force_model) times the desired acceleration a(t) = (0.8 cos 2t, 0.5 sin t, -0.3 + 0.1 t) less
/// gravity, with a's derivatives, and the heading beta = 0.3 + 0.2 t.
inline control::LookupRequest turning_climb_request(double t, const Eigen::Vector3d& u, const Eigen::Vector3d& u1,
                                                    const Eigen::Vector3d& u2) {
  const double m = nexus_force_model().mass_kg, g = dynamics::kStandardGravity_mps2;
  control::LookupRequest r;
  const Eigen::Vector3d a(0.8 * std::cos(2 * t), 0.5 * std::sin(t), -0.3 + 0.1 * t);
  const Eigen::Vector3d a1(-1.6 * std::sin(2 * t), 0.5 * std::cos(t), 0.1);
  const Eigen::Vector3d a2(-3.2 * std::cos(2 * t), -0.5 * std::sin(t), 0.0);
  r.force_I_N = {m * (a - Eigen::Vector3d(0, 0, g)), m * a1, m * a2};
  r.velocity_I_mps = {u, u1, u2};
  r.beta_rad = {0.3 + 0.2 * t, 0.2, 0.0};
  return r;
}

}  // namespace aerobat::testing
