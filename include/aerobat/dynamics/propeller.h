// Momentum-theory propeller on the body x axis (thesis sec. 2.3, eq. 2.13), and the rotor speed that
// the gyroscopic term of eq. 3.6 needs.
#pragma once

#include <Eigen/Core>
#include <string>

#include "aerobat/geometry/planform.h"
#include "aerobat/io/names.h"

namespace aerobat::dynamics {

enum class WakeModel {
  kStatic,    ///< thesis eq. 2.13: v_p = sqrt(2 T / (rho A)), ignoring the free stream
  kMomentum,  ///< v_p = -v_x + sqrt(v_x^2 + 2 T / (rho A)) for v_x > 0 (far-wake increment), static form otherwise
};
const char* to_string(WakeModel model);
/// The wake models' names: "static", "momentum".
const io::NameTable<WakeModel>& wake_model_names();

/// How the finite-section plant places the propeller's wake on its strips (aero_model.h).
enum class SlipstreamModel {
  kThesisCylinder,  ///< thesis sec. 2.3: a cylinder of the disc's radius at the far-wake increment everywhere behind
  kMomentum,        ///< momentum_jet below: developing speed, contracting radius
};
/// The slipstream models' names: "thesis_cylinder", "momentum".
const io::NameTable<SlipstreamModel>& slipstream_names();
const char* to_string(SlipstreamModel model);
/// The model named as to_string names it. @throws InputError naming `field` and the name if unknown.
SlipstreamModel parse_slipstream(const std::string& name, const std::string& field);

/// One cross-section of the momentum-theory jet of an actuator disc (docs/flight-models.md, "The
/// developing slipstream").
struct JetSection {
  double velocity_increment_mps = 0.0;  ///< axial speed above the free stream, uniform over the section
  double radius_m = 0.0;
};
/// The jet `distance_m` behind a disc of radius R (along -x_B) whose far-wake increment is
/// `far_wake_increment_mps` (= 2 v_i, what PropellerModel::wake_velocity_mps returns) with axial free
/// stream V = `axial_free_stream_mps` through the disc (values < 0 are taken as 0):
///   v(x) = v_i (1 + x / sqrt(R^2 + x^2))               (the semi-infinite vortex cylinder on its axis)
///   r(x) = R sqrt((V + v_i) / (V + v(x)))             (continuity: rho pi r^2 (V + v) constant)
/// so r(0) = R and far behind v -> 2 v_i and, in hover, r -> R / sqrt(2). Ahead of the disc
/// (distance_m < 0) and with no wake the section is empty (zero increment, zero radius).
JetSection momentum_jet(double disc_radius_m, double axial_free_stream_mps, double far_wake_increment_mps,
                        double distance_m);

/// Static thrust coefficient C_T of T = C_T rho n^2 D^4 (n in rev/s) used when the planform gives none:
/// typical of 8 in slow-flyer propellers such as the Nexus's 8 x 4.5 at static conditions.
constexpr double kDefaultThrustCoefficient = 0.11;

class PropellerModel {
 public:
  /// @throws InputError if the planform has no propeller section.
  static PropellerModel from_planform(const geometry::Planform& planform, WakeModel wake = WakeModel::kStatic);

  /// Far-wake velocity increment along +x_B [m/s] for thrust T [N] (negative T: no wake) at body-axis
  /// free-stream component v_x [m/s].
  double wake_velocity_mps(double thrust_N, double vx_B_mps) const;
  /// Rotor speed [rad/s] from T = C_T rho n^2 D^4 (n = rotor_speed / 2 pi), zero for T <= 0.
  double rotor_speed_radps(double thrust_N) const;
  /// J_r w_r along +x_B (a tractor propeller turning clockwise seen from behind: positive about +x_B).
  Eigen::Vector3d rotor_angular_momentum_B(double thrust_N) const;

  double disc_area_m2() const { return disc_area_m2_; }
  double max_thrust_N() const { return max_thrust_N_; }
  double rotor_inertia_kg_m2() const { return rotor_inertia_kg_m2_; }
  /// "planform", "estimated from mass (m D^2 / 12)" or "unknown (gyroscopic term off)".
  const std::string& rotor_inertia_source() const { return rotor_inertia_source_; }
  WakeModel wake_model() const { return wake_; }

 private:
  double air_density_kg_m3_ = 1.225;
  double disc_area_m2_ = 0.0;
  double diameter_m_ = 0.0;
  double max_thrust_N_ = 0.0;
  double thrust_coefficient_ = kDefaultThrustCoefficient;
  double rotor_inertia_kg_m2_ = 0.0;
  std::string rotor_inertia_source_;
  WakeModel wake_ = WakeModel::kStatic;
};

}  // namespace aerobat::dynamics
