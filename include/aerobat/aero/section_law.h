// Two-dimensional section laws: sectional lift and normal-force coefficients against effective angle.
#pragma once

#include <memory>

#include "aerobat/geometry/planform.h"

namespace aerobat::aero {

/// A section law maps the effective angle of attack a_eff [rad] to sectional coefficients, all based on
/// the free-stream dynamic pressure (the thesis's convention, eq. A.29).
class SectionLaw {
 public:
  virtual ~SectionLaw() = default;
  /// Sectional lift coefficient c_l(a_eff).
  virtual double cl(double a_eff_rad) const = 0;
  /// d c_l / d a_eff [1/rad].
  virtual double dcl_da(double a_eff_rad) const = 0;
  /// Sectional normal-force coefficient (force normal to the plate).
  virtual double cn(double a_eff_rad) const = 0;
  /// Smallest positive angle at which dc_l/da turns negative [rad]; past it the discrete lifting-line
  /// problem of a non-elliptic wing loses uniqueness (docs/lifting-line.md). Infinity if never.
  virtual double peak_angle_rad() const = 0;
  virtual geometry::SectionLawKind kind() const = 0;

  /// c_l and dc_l/da at a_eff = atan2(normal, tangential) (the velocity components normal and
  /// tangential to the plate, any common scale, tangential >= 0). The solvers' hot path; laws may
  /// override it to avoid trigonometric calls.
  virtual void cl_and_slope(double normal, double tangential, double* cl, double* dcl_da) const;
};

/// Thin-airfoil flat plate without small-angle assumption (thesis eqs. A.15-A.19, 2.4):
/// c_n = 2 pi sin a, c_l = c_n cos a = pi sin 2a. Peaks at 45 deg.
class FlatPlateLaw final : public SectionLaw {
 public:
  double cl(double a_eff_rad) const override;
  double dcl_da(double a_eff_rad) const override;
  double cn(double a_eff_rad) const override;
  double peak_angle_rad() const override;
  geometry::SectionLawKind kind() const override { return geometry::SectionLawKind::kFlatPlate; }
  /// With u = tangential, v = normal: pi sin 2a = 2 pi u v / (u^2 + v^2), 2 pi cos 2a = 2 pi (u^2 - v^2) / (u^2 + v^2).
  void cl_and_slope(double normal, double tangential, double* cl, double* dcl_da) const override;
};

/// Classical linear law c_l = 2 pi a, for validation against Glauert's results. The normal force is
/// taken normal to the plate as for the flat plate, c_n = c_l / cos a: meaningful at small angles only.
class LinearLaw final : public SectionLaw {
 public:
  double cl(double a_eff_rad) const override;
  double dcl_da(double a_eff_rad) const override;
  double cn(double a_eff_rad) const override;
  double peak_angle_rad() const override;
  geometry::SectionLawKind kind() const override { return geometry::SectionLawKind::kLinear; }
};

std::unique_ptr<SectionLaw> make_section_law(geometry::SectionLawKind kind);

}  // namespace aerobat::aero
