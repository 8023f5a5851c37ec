#include "aerobat/aero/section_law.h"

#include <cmath>
#include <limits>

#include "aerobat/error.h"
#include "aerobat/math/scalar.h"

namespace aerobat::aero {

// Eq. A.18 (normal force) and its lift component: c_l = 2 pi sin a cos a = pi sin 2a.
double FlatPlateLaw::cl(double a) const { return math::kPi * std::sin(2.0 * a); }
double FlatPlateLaw::dcl_da(double a) const { return 2.0 * math::kPi * std::cos(2.0 * a); }
double FlatPlateLaw::cn(double a) const { return 2.0 * math::kPi * std::sin(a); }
double FlatPlateLaw::peak_angle_rad() const { return 0.25 * math::kPi; }

void SectionLaw::cl_and_slope(double normal, double tangential, double* cl_out, double* dcl_out) const {
  const double a = std::atan2(normal, tangential);
  *cl_out = cl(a);
  *dcl_out = dcl_da(a);
}

void FlatPlateLaw::cl_and_slope(double normal, double tangential, double* cl_out, double* dcl_out) const {
  const double inv = 2.0 * math::kPi / (normal * normal + tangential * tangential);
  *cl_out = inv * normal * tangential;
  *dcl_out = inv * (tangential - normal) * (tangential + normal);
}

double LinearLaw::cl(double a) const { return 2.0 * math::kPi * a; }
double LinearLaw::dcl_da(double) const { return 2.0 * math::kPi; }
double LinearLaw::cn(double a) const { return 2.0 * math::kPi * a / std::cos(a); }
double LinearLaw::peak_angle_rad() const { return std::numeric_limits<double>::infinity(); }

std::unique_ptr<SectionLaw> make_section_law(geometry::SectionLawKind kind) {
  switch (kind) {
    case geometry::SectionLawKind::kFlatPlate:
      return std::make_unique<FlatPlateLaw>();
    case geometry::SectionLawKind::kLinear:
      return std::make_unique<LinearLaw>();
  }
  AEROBAT_ASSERT(false, "unknown section law");
  return nullptr;
}

}  // namespace aerobat::aero
