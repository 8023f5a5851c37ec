// Mass properties from components (docs/planform-format.md, "Mass properties from components").
#include "aerobat/geometry/mass_properties.h"

#include <cmath>
#include <cstdio>
#include <utility>

#include "aerobat/error.h"
#include "aerobat/math/scalar.h"

namespace aerobat::geometry {
namespace {

/// Gauss-Legendre points per piecewise-linear segment: exact to degree 9, the integrands of this file
/// (c x_mid^2 s^0, c^3, c s^2, ...) are of degree <= 3.
constexpr int kSegmentPoints = 5;
/// Gauss-Legendre points in theta on an elliptic surface: the integrands are trigonometric polynomials
/// of degree <= 6 in theta, integrated to rounding by 24 points.
constexpr int kEllipticPoints = 24;

struct Rule {
  std::vector<double> x, w;  ///< nodes and weights on [-1, 1]
};

/// Gauss-Legendre nodes by Newton's iteration on P_n (from the Chebyshev guess), weights
/// 2 / ((1 - x^2) P_n'(x)^2).
Rule gauss_legendre(int n) {
  Rule rule;
  for (int i = 0; i < n; ++i) {
    double x = std::cos(math::kPi * (i + 0.75) / (n + 0.5));
    double derivative = 0.0;
    for (int iteration = 0; iteration < 100; ++iteration) {
      double p0 = 1.0, p1 = x;
      for (int k = 2; k <= n; ++k) {
        const double p2 = ((2.0 * k - 1.0) * x * p1 - (k - 1.0) * p0) / k;
        p0 = p1;
        p1 = p2;
      }
      derivative = n * (x * p1 - p0) / (x * x - 1.0);
      const double step = p1 / derivative;
      x -= step;
      if (std::abs(step) < 1e-16) break;
    }
    rule.x.push_back(x);
    rule.w.push_back(2.0 / ((1.0 - x * x) * derivative * derivative));
  }
  return rule;
}

const Rule& segment_rule() {
  static const Rule rule = gauss_legendre(kSegmentPoints);
  return rule;
}

const Rule& elliptic_rule() {
  static const Rule rule = gauss_legendre(kEllipticPoints);
  return rule;
}

/// The B position of a point of a plate: span coordinate s, chordwise x, normal coordinate `offset_m`.
Eigen::Vector3d on_plate(PlateKind plate, double x_m, double s_m, double offset_m) {
  return plate == PlateKind::kHorizontal ? Eigen::Vector3d(x_m, s_m, offset_m) : Eigen::Vector3d(x_m, offset_m, s_m);
}

/// |r|^2 1 - r r^T: the inertia of a unit point mass at r about the origin.
Eigen::Matrix3d point_tensor(const Eigen::Vector3d& r) {
  return r.squaredNorm() * Eigen::Matrix3d::Identity() - r * r.transpose();
}

}  // namespace

const char* to_string(MassComponent::Kind kind) {
  switch (kind) {
    case MassComponent::Kind::kPoint: return "point";
    case MassComponent::Kind::kPlate: return "plate";
    case MassComponent::Kind::kRod: return "rod";
  }
  return "point";
}

double integrate_span(const Surface& surface, const std::function<double(double, double, double)>& f) {
  double total = 0.0;
  if (surface.law == ChordLaw::kElliptic) {
    const double centre_m = 0.5 * (surface.span_min_m() + surface.span_max_m());
    const double half_span_m = 0.5 * (surface.span_max_m() - surface.span_min_m());
    const Rule& rule = elliptic_rule();
    for (std::size_t i = 0; i < rule.x.size(); ++i) {
      const double theta = 0.5 * math::kPi * (rule.x[i] + 1.0);  // [0, pi]
      const double s_m = centre_m - half_span_m * std::cos(theta);
      const double ds_dtheta = half_span_m * std::sin(theta);
      total += 0.5 * math::kPi * rule.w[i] * ds_dtheta * f(s_m, surface.chord_at(s_m), surface.x_le_at(s_m));
    }
    return total;
  }
  const Rule& rule = segment_rule();
  for (std::size_t k = 1; k < surface.stations.size(); ++k) {
    const Station& a = surface.stations[k - 1];
    const Station& b = surface.stations[k];
    const double half_width_m = 0.5 * (b.span_m - a.span_m);
    for (std::size_t i = 0; i < rule.x.size(); ++i) {
      const double t = 0.5 * (rule.x[i] + 1.0);
      // Interpolated here rather than by chord_at(): exact at the segment's own ends.
      const double s_m = a.span_m + t * (b.span_m - a.span_m);
      const double chord_m = a.chord_m + t * (b.chord_m - a.chord_m);
      const double x_le_m = a.x_le_m + t * (b.x_le_m - a.x_le_m);
      total += half_width_m * rule.w[i] * f(s_m, chord_m, x_le_m);
    }
  }
  return total;
}

MassComponent point_component(const std::string& name, double mass_kg, const Eigen::Vector3d& position_B_m,
                              const Eigen::Matrix3d& own_inertia_B_kg_m2) {
  MassComponent c;
  c.name = name;
  c.kind = MassComponent::Kind::kPoint;
  c.mass_kg = mass_kg;
  c.cg_B_m = position_B_m;
  c.inertia_B_kg_m2 = own_inertia_B_kg_m2;
  c.description = own_inertia_B_kg_m2.isZero(0.0) ? "point mass" : "point mass with its own inertia";
  return c;
}

MassComponent plate_component(const std::string& name, const Surface& surface, PlateKind plate, double offset_m,
                              double thickness_m, double density_kg_m3) {
  AEROBAT_ASSERT(thickness_m > 0.0 && density_kg_m3 > 0.0, "plate '" << name << "' needs thickness and density > 0");
  // Per unit span, the chord runs from x_le - c to x_le: int x dx = c x_mid, int x^2 dx = c (x_mid^2 + c^2/12),
  // with x_mid = x_le - c/2 the chord's midpoint.
  const auto mid = [](double c, double x_le) { return x_le - 0.5 * c; };
  const double area_m2 = integrate_span(surface, [](double, double c, double) { return c; });
  const double sx = integrate_span(surface, [&](double, double c, double x_le) { return c * mid(c, x_le); });
  const double ss = integrate_span(surface, [](double s, double c, double) { return c * s; });
  const double sxx = integrate_span(surface, [&](double, double c, double x_le) {
    const double m = mid(c, x_le);
    return c * (m * m + c * c / 12.0);
  });
  const double sss = integrate_span(surface, [](double s, double c, double) { return c * s * s; });
  const double sxs = integrate_span(surface, [&](double s, double c, double x_le) { return c * mid(c, x_le) * s; });
  const double sigma_kg_m2 = density_kg_m3 * thickness_m;

  MassComponent out;
  out.name = name;
  out.kind = MassComponent::Kind::kPlate;
  out.mass_kg = sigma_kg_m2 * area_m2;
  const double x_cg = sx / area_m2, s_cg = ss / area_m2;
  out.cg_B_m = on_plate(plate, x_cg, s_cg, offset_m);
  // Second moments about the plate's own CG: in-plane (x, s), and n the plate normal (thickness).
  const double m = out.mass_kg;
  const double Ixx_c = sigma_kg_m2 * sxx - m * x_cg * x_cg;   // int (x - x_cg)^2 dm
  const double Iss_c = sigma_kg_m2 * sss - m * s_cg * s_cg;   // int (s - s_cg)^2 dm
  const double Ixs_c = sigma_kg_m2 * sxs - m * x_cg * s_cg;   // int (x - x_cg)(s - s_cg) dm
  const double Inn_c = m * thickness_m * thickness_m / 12.0;  // int n^2 dm across the thickness
  // Second-moment matrix S = int r r^T dm about the CG in B, then I = tr(S) 1 - S.
  Eigen::Matrix3d S = Eigen::Matrix3d::Zero();
  const int s_axis = plate == PlateKind::kHorizontal ? 1 : 2;
  const int n_axis = plate == PlateKind::kHorizontal ? 2 : 1;
  S(0, 0) = Ixx_c;
  S(s_axis, s_axis) = Iss_c;
  S(n_axis, n_axis) = Inn_c;
  S(0, s_axis) = S(s_axis, 0) = Ixs_c;
  out.inertia_B_kg_m2 = S.trace() * Eigen::Matrix3d::Identity() - S;
  char text[160];
  std::snprintf(text, sizeof text, "plate of %s surface %s: %.6g m x %.6g kg/m^3 over %.6g m^2", to_string(plate),
                surface.name.c_str(), thickness_m, density_kg_m3, area_m2);
  out.description = text;
  return out;
}

MassComponent rod_component(const std::string& name, const Eigen::Vector3d& a_B_m, const Eigen::Vector3d& b_B_m,
                            double mass_per_length_kg_m) {
  const double length_m = (b_B_m - a_B_m).norm();
  AEROBAT_ASSERT(length_m > 0.0 && mass_per_length_kg_m > 0.0, "rod '" << name << "' needs a length and a mass per length");
  const Eigen::Vector3d u = (b_B_m - a_B_m) / length_m;
  MassComponent out;
  out.name = name;
  out.kind = MassComponent::Kind::kRod;
  out.mass_kg = mass_per_length_kg_m * length_m;
  out.cg_B_m = 0.5 * (a_B_m + b_B_m);
  out.inertia_B_kg_m2 = out.mass_kg * length_m * length_m / 12.0 * (Eigen::Matrix3d::Identity() - u * u.transpose());
  char text[120];
  std::snprintf(text, sizeof text, "rod: %.6g m x %.6g kg/m", length_m, mass_per_length_kg_m);
  out.description = text;
  return out;
}

MassProperties combine(const std::vector<MassComponent>& components) {
  AEROBAT_ASSERT(!components.empty(), "combine needs at least one component");
  MassProperties total;
  Eigen::Vector3d moment = Eigen::Vector3d::Zero();
  for (const MassComponent& c : components) {
    total.mass_kg += c.mass_kg;
    moment += c.mass_kg * c.cg_B_m;
  }
  AEROBAT_ASSERT(total.mass_kg > 0.0, "components of zero total mass");
  total.cg_B_m = moment / total.mass_kg;
  for (const MassComponent& c : components) {
    total.inertia_B_kg_m2 += c.inertia_B_kg_m2 + c.mass_kg * point_tensor(c.cg_B_m - total.cg_B_m);
  }
  total.inertia_B_kg_m2 = 0.5 * (total.inertia_B_kg_m2 + total.inertia_B_kg_m2.transpose());  // exactly symmetric
  return total;
}

MeanAerodynamicChord mean_aerodynamic_chord(const Surface& surface) {
  MeanAerodynamicChord mac;
  mac.surface = surface.name;
  mac.area_m2 = integrate_span(surface, [](double, double c, double) { return c; });
  mac.mac_m = integrate_span(surface, [](double, double c, double) { return c * c; }) / mac.area_m2;
  const double x_qc_m =
      integrate_span(surface, [](double, double c, double x_le) { return c * (x_le - 0.25 * c); }) / mac.area_m2;
  mac.x_le_m = x_qc_m + 0.25 * mac.mac_m;
  mac.span_m = integrate_span(surface, [](double s, double c, double) { return s * c; }) / mac.area_m2;
  return mac;
}

const Surface& reference_wing(const Planform& planform) {
  const Surface* best = &planform.horizontal.surfaces.front();
  for (const Surface& surface : planform.horizontal.surfaces) {
    if (surface.area_m2() > best->area_m2()) best = &surface;
  }
  return *best;
}

}  // namespace aerobat::geometry
