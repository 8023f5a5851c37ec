#include "aerobat/dynamics/aero_model.h"

#include <Eigen/Geometry>
#include <cmath>

namespace aerobat::dynamics {

Wrench SimpleModel::wrench(const Eigen::Vector3d& v, const Eigen::Vector3d&, double wake_mps) const {
  const double vx = v.x(), vy = v.y(), vz = v.z();
  const double v_h = std::hypot(vx, vz);             // eq. 2.7
  const double v_v = std::hypot(vx, vy);             // eq. 2.8
  const double v_hp = std::hypot(vx + wake_mps, vz);  // eq. 2.9
  const double v_vp = std::hypot(vx + wake_mps, vy);  // eq. 2.10
  Wrench w;
  w.force_B_N.z() = -(k_.k_h_kg_m * v_h + k_.k_hp_kg_m * v_hp) * vz;  // eq. 2.11
  w.force_B_N.y() = -(k_.k_v_kg_m * v_v + k_.k_vp_kg_m * v_vp) * vy;  // eq. 2.12
  return w;
}

FiniteSectionModel::FiniteSectionModel(const aero::AerodynamicConstants& constants, const Eigen::Vector3d& cg_B_m,
                                       FiniteSectionOptions options)
    : options_(options) {
  std::vector<const aero::Strip*> ordered;
  for (const auto& s : constants.strips) if (s.plate == geometry::PlateKind::kHorizontal) ordered.push_back(&s);
  horizontal_count_ = static_cast<int>(ordered.size());
  for (const auto& s : constants.strips) if (s.plate == geometry::PlateKind::kVertical) ordered.push_back(&s);
  p_B_m_.resize(3, static_cast<Eigen::Index>(ordered.size()));
  for (std::size_t i = 0; i < ordered.size(); ++i) {
    const aero::Strip& s = *ordered[i];
    const bool horizontal = s.plate == geometry::PlateKind::kHorizontal;
    const Eigen::Vector3d p(s.x_quarter_chord_m, horizontal ? s.span_m : s.offset_m, horizontal ? s.offset_m : s.span_m);
    p_B_m_.col(static_cast<Eigen::Index>(i)) = p - cg_B_m;
    K_.push_back(0.5 * constants.air_density_kg_m3 * s.chord_m * s.width_m * s.k_F);
    in_wake_.push_back(s.wake_fraction);
  }
}

Wrench FiniteSectionModel::wrench(const Eigen::Vector3d& v, const Eigen::Vector3d& w, double wake_mps) const {
  const double wake = options_.wake_term ? wake_mps : 0.0;
  const Eigen::Vector3d w_used = options_.angular_velocity_term ? w : Eigen::Vector3d::Zero();
  Wrench out;
  const int n = static_cast<int>(K_.size());
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector3d p = p_B_m_.col(i);
    const Eigen::Vector3d u = v + w_used.cross(p);  // eq. 2.15 without the wake
    const double f = in_wake_[i];
    Eigen::Vector3d F = Eigen::Vector3d::Zero();
    if (i < horizontal_count_) {
      // Horizontal plate: normal z, in-plane speed from (u_x, u_z) (eqs. 2.7, 2.9 per strip).
      const double speed = (1.0 - f) * std::hypot(u.x(), u.z()) + f * std::hypot(u.x() + wake, u.z());
      F.z() = -K_[i] * speed * u.z();
    } else {
      const double speed = (1.0 - f) * std::hypot(u.x(), u.y()) + f * std::hypot(u.x() + wake, u.y());
      F.y() = -K_[i] * speed * u.y();
    }
    out.force_B_N += F;
    out.moment_B_Nm += p.cross(F);
  }
  return out;
}

}  // namespace aerobat::dynamics
