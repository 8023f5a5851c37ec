#include "aerobat/dynamics/propeller.h"

#include <algorithm>
#include <cmath>

#include "aerobat/dynamics/simple_force.h"
#include "aerobat/error.h"
#include "aerobat/math/scalar.h"

namespace aerobat::dynamics {

const io::NameTable<WakeModel>& wake_model_names() {
  static const io::NameTable<WakeModel> table = {{"static", WakeModel::kStatic}, {"momentum", WakeModel::kMomentum}};
  return table;
}

const char* to_string(WakeModel model) { return io::name_of(wake_model_names(), model).c_str(); }

const io::NameTable<SlipstreamModel>& slipstream_names() {
  static const io::NameTable<SlipstreamModel> table = {{"thesis_cylinder", SlipstreamModel::kThesisCylinder},
                                                       {"momentum", SlipstreamModel::kMomentum}};
  return table;
}

const char* to_string(SlipstreamModel model) { return io::name_of(slipstream_names(), model).c_str(); }

SlipstreamModel parse_slipstream(const std::string& name, const std::string& field) {
  return io::parse_name(slipstream_names(), name, field, "slipstream");
}

JetSection momentum_jet(double R, double V, double far_wake_increment_mps, double x) {
  JetSection jet;
  if (!(x >= 0.0) || !(far_wake_increment_mps > 0.0)) return jet;
  const double free_stream = std::max(V, 0.0);
  const double v_i = 0.5 * far_wake_increment_mps;  // actuator disc: half the far-wake increment at the disc
  jet.velocity_increment_mps = v_i * (1.0 + x / std::sqrt(R * R + x * x));
  jet.radius_m = R * std::sqrt((free_stream + v_i) / (free_stream + jet.velocity_increment_mps));
  return jet;
}

PropellerModel PropellerModel::from_planform(const geometry::Planform& planform, WakeModel wake) {
  if (!planform.propeller) {
    throw InputError(planform.source_file, 0, "propeller", "the flight models need a propeller section");
  }
  const geometry::Propeller& p = *planform.propeller;
  PropellerModel model;
  model.air_density_kg_m3_ = planform.air_density_kg_m3;
  model.disc_area_m2_ = p.disc_area_m2();
  model.diameter_m_ = p.diameter_m;
  model.max_thrust_N_ = p.max_thrust_N;
  model.wake_ = wake;
  if (p.rotor_inertia_kg_m2) {
    model.rotor_inertia_kg_m2_ = *p.rotor_inertia_kg_m2;
    model.rotor_inertia_source_ = "planform";
  } else if (p.mass_kg) {
    // A two-bladed propeller as a uniform rod of its diameter about its centre: m D^2 / 12. Real blades
    // taper outward, so this overestimates by up to about 30 %; documented in docs/flight-models.md.
    model.rotor_inertia_kg_m2_ = *p.mass_kg * p.diameter_m * p.diameter_m / 12.0;
    model.rotor_inertia_source_ = "estimated from mass (m D^2 / 12)";
  } else {
    model.rotor_inertia_source_ = "unknown (gyroscopic term off)";
  }
  return model;
}

double PropellerModel::wake_velocity_mps(double thrust_N, double vx) const {
  const double rho_A = air_density_kg_m3_ * disc_area_m2_;
  if (wake_ == WakeModel::kMomentum && vx > 0.0 && thrust_N > 0.0) {
    // Momentum theory in axial flight: v_p solves T = rho A v_p (vx + v_p / 2), so that
    // (vx + v_p)^2 = vx^2 + 2 T / (rho A), the square of the static wake (eq. 2.13) of the same thrust.
    return -vx + std::sqrt(vx * vx + 2.0 * thrust_N / rho_A);
  }
  return static_wake_mps(thrust_N, rho_A);  // eq. 2.13
}

double PropellerModel::rotor_speed_radps(double thrust_N) const {
  if (!(thrust_N > 0.0)) return 0.0;
  const double d2 = diameter_m_ * diameter_m_;
  return math::kTwoPi * std::sqrt(thrust_N / (thrust_coefficient_ * air_density_kg_m3_ * d2 * d2));
}

Eigen::Vector3d PropellerModel::rotor_angular_momentum_B(double thrust_N) const {
  return {rotor_inertia_kg_m2_ * rotor_speed_radps(thrust_N), 0.0, 0.0};
}

}  // namespace aerobat::dynamics
