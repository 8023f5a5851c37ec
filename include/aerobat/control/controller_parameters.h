// The real parameters of each controller law, one table per law: the one list that the scenario's
// reader (`controller` and `controller.lqr`, docs/scenario-format.md), the tuner (simulation/tune.h) and
// the Monte Carlo campaign id (simulation/monte_carlo.h) each walk, so that a parameter added here is
// read, tuned and hashed without a second list to keep in step. Every double of ControllerGains and of
// LqrWeights has its entry (tests/simulation/controller_parameters_test.cc checks the count and each
// user). The back-stepping controller's moment_feedforward is no gain of ControllerGains but a
// scenario option (Scenario::moment_feedforward): its readers name it themselves.
#pragma once

#include "aerobat/control/backstepping.h"
#include "aerobat/control/lqr.h"
#include "aerobat/math/scalar.h"

namespace aerobat::control {

/// One parameter of a law's struct (`Parameters`: ControllerGains or LqrWeights).
template <typename Parameters>
struct ControllerParameter {
  /// The scenario's key (`controller.<key>` or `controller.lqr.<key>`), which the tuner and the
  /// tuned-gains file use too; its value is in the key's unit.
  const char* key;
  double Parameters::*member;
  /// The member from a value in the key's unit, value * to_member (1 where the units agree).
  double to_member;
  /// The key's unit from the member, member * from_member. Not 1 / to_member: each way is the one
  /// multiplication the reader and the tuner have always made, so every value rounds as it did.
  double from_member;
  /// The name in the campaign id's text, which holds the member itself (in the member's unit); null: `key`.
  const char* campaign_key;
  /// Whether the tuner searches it (simulation::tuned_parameters).
  bool tuned;

  const char* campaign_name() const { return campaign_key != nullptr ? campaign_key : key; }
  /// The parameter of `p` in the key's unit.
  double value(const Parameters& p) const { return p.*member * from_member; }
  /// Sets the parameter of `p` from `v` in the key's unit.
  void set(Parameters& p, double v) const { p.*member = v * to_member; }
};

using BacksteppingParameter = ControllerParameter<ControllerGains>;
using LqrParameter = ControllerParameter<LqrWeights>;

/// The back-stepping controller's gains, in ControllerGains's order (the order of the `controller`
/// keys, of the tuner's vector and of the campaign id's text).
inline constexpr BacksteppingParameter kBacksteppingParameters[] = {
    {"position_frequency_radps", &ControllerGains::position_frequency_radps, 1.0, 1.0, nullptr, true},
    {"position_damping", &ControllerGains::position_damping, 1.0, 1.0, nullptr, true},
    {"k_psi", &ControllerGains::k_psi, 1.0, 1.0, nullptr, true},
    {"c_psi", &ControllerGains::c_psi, 1.0, 1.0, nullptr, true},
    {"k_eta", &ControllerGains::k_eta, 1.0, 1.0, nullptr, true},
    {"k_T", &ControllerGains::k_T, 1.0, 1.0, nullptr, true},
    {"c_T", &ControllerGains::c_T, 1.0, 1.0, nullptr, true},
    {"k_zeta", &ControllerGains::k_zeta, 1.0, 1.0, nullptr, true},
    // Not tuned: a gain-margin test of the orientation loop, 1 by design.
    {"angular_acceleration_gain", &ControllerGains::angular_acceleration_gain, 1.0, 1.0, nullptr, false},
};

/// The LQR's Bryson maxima, in LqrWeights's order (of the `controller.lqr` keys, of the tuner's vector
/// and of the campaign id's text). The scenario gives the attitude in degrees, as the estimator's noise
/// is; the campaign id keeps its radians.
inline constexpr LqrParameter kLqrParameters[] = {
    {"position_m", &LqrWeights::position_m, 1.0, 1.0, nullptr, true},
    {"velocity_mps", &LqrWeights::velocity_mps, 1.0, 1.0, nullptr, true},
    {"attitude_deg", &LqrWeights::attitude_rad, math::kRadiansPerDegree, math::kDegreesPerRadian, "attitude_rad", true},
    {"rate_radps", &LqrWeights::rate_radps, 1.0, 1.0, nullptr, true},
    {"thrust_N", &LqrWeights::thrust_N, 1.0, 1.0, nullptr, true},
    {"thrust_rate_Nps", &LqrWeights::thrust_rate_Nps, 1.0, 1.0, nullptr, true},
    {"thrust_ddot_Nps2", &LqrWeights::thrust_ddot_Nps2, 1.0, 1.0, nullptr, true},
    {"moment_Nm", &LqrWeights::moment_Nm, 1.0, 1.0, nullptr, true},
};

}  // namespace aerobat::control
