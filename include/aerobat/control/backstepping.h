// The trajectory-tracking controller of thesis ch. 4, re-derived with a consistent set of frames
// (docs/control.md). Translational PD, orientation look-up, orientation control on SO(3) and the
// back-stepping augmentation, with thrust as a state (T, T') whose second derivative is the input.
//
// Errors: gamma = [e; e'] with e = p - p_r (I); psi = log(R_d^T R) (the attitude error as a rotation
// vector); e_w = w - R^T R_d w_d (B); tau = T - T_d. The acceleration error is written exactly, through
// the geodesic from (R_d, T_d) to (R, T), as Delta = (G_R psi + G_T tau) / m, so its Lyapunov cross term
// is psi . X + tau Y with X = G_R^T B^T P gamma / m, Y = G_T . B^T P gamma / m (the thesis's F_i, G_i, H_i
// in one smooth form, without a 1/sin(theta)). With
//   eta  = e_w + c_psi psi + X / k_psi,           zeta = tau' + c_T tau + Y / k_T,
//   V    = 1/2 gamma^T P gamma + k_psi/2 |psi|^2 + 1/2 |eta|^2 + k_T/2 tau^2 + 1/2 zeta^2      (cf. 4.33)
// the laws below give V' = -1/2 |gamma|^2 - k_psi c_psi |psi|^2 - k_eta |eta|^2 - k_T c_T tau^2
// - k_zeta zeta^2 on the exact simple model (cf. 4.44).
#pragma once

#include <Eigen/Core>
#include <memory>

#include "aerobat/control/controller.h"
#include "aerobat/control/lookup.h"
#include "aerobat/control/trajectory.h"
#include "aerobat/dynamics/aero_model.h"
#include "aerobat/dynamics/propeller.h"
#include "aerobat/dynamics/state.h"

namespace aerobat::control {

struct ControllerGains {
  double position_frequency_radps = 1.5;  ///< K_p = w^2 I, K_d = 2 zeta w I  (eq. 4.9)
  double position_damping = 0.9;
  double k_psi = 2.0;    ///< weight of the attitude error in V
  double c_psi = 6.0;    ///< attitude error -> rate command [1/s]
  double k_eta = 10.0;   ///< rate-error decay [1/s]
  double k_T = 1.0;      ///< weight of the thrust error in V
  double c_T = 8.0;      ///< thrust error -> thrust-rate command [1/s]
  double k_zeta = 8.0;   ///< thrust-rate-error decay [1/s]
  /// Multiplier on the commanded angular acceleration before it becomes a moment (a gain-margin test of
  /// the orientation loop; 1 is the design, for which the Lyapunov statement holds) [-].
  double angular_acceleration_gain = 1.0;
  /// @throws InputError naming the first gain that is not finite and > 0.
  void validate() const;
};

class BacksteppingController final : public Controller {
 public:
  /// @param model     the simple model the controller is designed on (constants, density, disc area, mass)
  /// @param inertia   J_B about the CG [kg m^2]; @param rotor  propeller (for J_r w_r of eq. 3.6)
  BacksteppingController(ForceModel model, const Eigen::Matrix3d& inertia_B_kg_m2, dynamics::PropellerModel rotor,
                         ControllerGains gains, std::unique_ptr<LookupRule> lookup);
  BacksteppingController(const BacksteppingController& other);

  ControllerOutput compute(const TrajectorySample& reference, const ControllerInput& input) override;
  std::string name() const override { return to_string(ControllerLaw::kBackstepping); }
  bool states_lyapunov() const override { return true; }
  std::unique_ptr<Controller> clone() const override { return std::make_unique<BacksteppingController>(*this); }

  /// Optional: cancel an aerodynamic moment the simple model lacks by feeding forward `moment_model`'s
  /// moment at the measured state (e.g. the finite-section model's). Off by default: the thesis's
  /// controller assumes no aerodynamic moment. The Lyapunov statement then holds for the plant whose
  /// moment this is, provided its forces are the simple model's.
  void set_moment_feedforward(std::shared_ptr<const dynamics::AeroModel> moment_model) { moment_model_ = std::move(moment_model); }

  const ForceModel& model() const { return model_; }
  const ControllerGains& gains() const { return gains_; }
  const LookupRule& lookup_rule() const { return *lookup_; }
  /// The look-up answer for a state (without touching the controller's warm start), for initial states.
  LookupResult lookup_only(const TrajectorySample& reference, const ControllerInput& input) const override;

 private:
  ForceModel model_;
  Eigen::Matrix3d J_;
  dynamics::PropellerModel rotor_;
  ControllerGains gains_;
  std::unique_ptr<LookupRule> lookup_;
  std::shared_ptr<const dynamics::AeroModel> moment_model_;
  double p11_ = 0, p12_ = 0, p22_ = 0;  ///< per-axis P of A^T P + P A = -I (eq. 4.12)
};

}  // namespace aerobat::control
