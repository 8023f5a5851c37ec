// Balance on the finite-section model: neutral point, static margin, trim moments, balance studies
// (docs/flight-models.md, "Balance").
#include "aerobat/dynamics/balance.h"

#include <cmath>
#include <cstdio>
#include <limits>
#include <memory>

#include "aerobat/dynamics/aero_model.h"
#include "aerobat/dynamics/vehicle.h"
#include "aerobat/error.h"
#include "aerobat/math/scalar.h"

namespace aerobat::dynamics {
namespace {

/// The angle the power-off neutral point is taken at when the level trim is not found [rad]; without a
/// wake the strip forces are K V^2 sin a on every strip, so the power-off neutral point does not depend
/// on the angle (docs/flight-models.md).
constexpr double kFallbackAlpha_rad = 5.0 / math::kDegreesPerRadian;

std::string format(const char* pattern, double a, double b = 0.0, double c = 0.0) {
  char buffer[200];
  std::snprintf(buffer, sizeof buffer, pattern, a, b, c);
  return buffer;
}

Wrench wrench_at(const FiniteSectionModel& model, const NeutralPointConditions& c, double alpha_rad) {
  const Eigen::Vector3d v(c.speed_mps * std::cos(alpha_rad), 0.0, c.speed_mps * std::sin(alpha_rad));
  return model.wrench(v, Eigen::Vector3d::Zero(), c.wake_mps);
}

}  // namespace

NeutralPoint neutral_point(const aero::AerodynamicConstants& constants, const Eigen::Vector3d& cg_B_m,
                           const NeutralPointConditions& conditions) {
  const FiniteSectionModel model(constants, cg_B_m);
  const double h = conditions.step_rad;
  const Wrench plus = wrench_at(model, conditions, conditions.alpha_rad + h);
  const Wrench minus = wrench_at(model, conditions, conditions.alpha_rad - h);
  NeutralPoint np;
  np.conditions = conditions;
  np.dMy_dalpha_Nm = (plus.moment_B_Nm.y() - minus.moment_B_Nm.y()) / (2.0 * h);
  np.dFz_dalpha_N = (plus.force_B_N.z() - minus.force_B_N.z()) / (2.0 * h);
  if (!(std::abs(np.dFz_dalpha_N) > 0.0) || !std::isfinite(np.dFz_dalpha_N)) {
    throw InputError("", 0, "neutral point", "the model has no lift slope dF_z/da at this flow state",
                     format("V %.6g m/s, a %.6g deg", conditions.speed_mps, conditions.alpha_rad * math::kDegreesPerRadian));
  }
  // About the point O + dx e_x: M_y = M_y,O + dx F_z, so d/da vanishes at dx = -(dM_y/da) / (dF_z/da).
  np.x_B_m = cg_B_m.x() - np.dMy_dalpha_Nm / np.dFz_dalpha_N;
  return np;
}

std::vector<double> balance_trim_speeds_mps() { return {0.0, 4.0, 8.0, 12.0}; }

std::string study_label(const geometry::Planform& planform) {
  if (!planform.mass_study || !planform.mass_study->resolved || !planform.mass) return "";
  const geometry::MassStudy& study = *planform.mass_study;
  std::string label = format("study: CG moved along x from %.6g m to %.6g m, inertia about the CG kept",
                             study.unmoved_cg_B_m.x(), planform.mass->cg_B_m.x());
  if (study.static_margin_mac) label += format(" (target static margin %.6g %% MAC)", 100.0 * *study.static_margin_mac);
  if (study.cg_x_m) label += " (cg_x_m given)";
  return label;
}

void resolve_mass_study(geometry::Planform& planform, const aero::AerodynamicConstants& constants) {
  if (!planform.mass_study || planform.mass_study->resolved) return;
  if (!planform.mass) {
    throw InputError(planform.source_file, 0, "mass_properties.study", "a balance study needs mass properties");
  }
  geometry::MassStudy& study = *planform.mass_study;
  study.unmoved_cg_B_m = planform.mass->cg_B_m;
  if (study.cg_x_m) {
    planform.mass->cg_B_m.x() = *study.cg_x_m;
  } else {
    NeutralPointConditions conditions;
    conditions.speed_mps = kStudySpeed_mps;
    conditions.alpha_rad = kFallbackAlpha_rad;  // power off: the angle does not matter
    const NeutralPoint np = neutral_point(constants, planform.mass->cg_B_m, conditions);
    const double mac_m = geometry::mean_aerodynamic_chord(geometry::reference_wing(planform)).mac_m;
    planform.mass->cg_B_m.x() = np.x_B_m + *study.static_margin_mac * mac_m;
  }
  study.resolved = true;
}

BalanceReport compute_balance(const geometry::Planform& source, const aero::AerodynamicConstants& constants,
                              double speed_mps) {
  if (!(speed_mps > 0.0) || !std::isfinite(speed_mps)) {
    throw InputError("", 0, "--speed-mps", "must be > 0 (the neutral point is taken in level flight)",
                     format("%.6g", speed_mps));
  }
  if (!source.mass || !source.propeller) {
    throw InputError(source.source_file, 0, source.mass ? "propeller" : "mass_properties",
                     "the balance needs the planform's mass_properties and propeller sections");
  }
  geometry::Planform planform = source;
  resolve_mass_study(planform, constants);
  BalanceReport out;
  out.aircraft = planform.name;
  out.mass = *planform.mass;
  out.components = planform.mass_components;
  out.study = planform.mass_study.has_value();
  out.study_label = study_label(planform);
  out.unmoved_cg_B_m = planform.mass_study ? planform.mass_study->unmoved_cg_B_m : planform.mass->cg_B_m;
  out.mac = geometry::mean_aerodynamic_chord(geometry::reference_wing(planform));
  out.speed_mps = speed_mps;

  const Eigen::Vector3d cg_B_m = planform.mass->cg_B_m;
  const auto model = std::make_shared<FiniteSectionModel>(constants, cg_B_m);
  const Vehicle vehicle(planform, model);
  out.trims = trim_sweep(vehicle, balance_trim_speeds_mps());
  out.trim_conditions = std::string("finite-section model with its rate and wake terms, ") +
                        to_string(vehicle.propeller().wake_model()) +
                        " wake (eq. 2.13), thrust and angle of attack from the level-flight trim, hover at 90 deg";

  const TrimPoint trim = trim_level_flight(vehicle, speed_mps);
  NeutralPointConditions conditions;
  conditions.speed_mps = speed_mps;
  conditions.alpha_rad = trim.found ? trim.alpha_rad : kFallbackAlpha_rad;
  out.neutral_point = neutral_point(constants, cg_B_m, conditions);
  if (trim.found) {
    conditions.wake_mps = vehicle.propeller().wake_velocity_mps(trim.thrust_N, speed_mps * std::cos(trim.alpha_rad));
    out.neutral_point_powered = neutral_point(constants, cg_B_m, conditions);
  } else {
    out.neutral_point_powered.x_B_m = std::numeric_limits<double>::quiet_NaN();
  }
  const double mac_m = out.mac.mac_m;
  out.cg_mac_fraction = (out.mac.x_le_m - cg_B_m.x()) / mac_m;
  out.np_mac_fraction = (out.mac.x_le_m - out.neutral_point.x_B_m) / mac_m;
  out.static_margin_mac = (cg_B_m.x() - out.neutral_point.x_B_m) / mac_m;
  return out;
}

}  // namespace aerobat::dynamics
