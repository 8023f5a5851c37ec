// Mass properties from components: known answers (thesis Table 2.1 by hand, textbook plate and rod,
// a plate plus a point mass by hand, tapered and elliptic plates against independent integrations) and
// the bad-input rules of the new planform keys.
#include "aerobat/error.h"
#include "aerobat/geometry/mass_properties.h"
#include "aerobat/geometry/planform.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "test_support.h"

namespace aerobat::geometry {
namespace {

/// Sums and products of a few O(1) numbers: a few ulps of the quantity.
constexpr double kExact = 1e-12;
/// Relative agreement of the quadrature with a nested midpoint rule of 4000 x 400 cells (its error is
/// O(h^2), about 1e-7 relative here).
constexpr double kMidpointRelative = 2e-6;

/// A bare rectangular wing (0.2 m chord, 0.8 m span, leading edge at x = 0) whose mass_properties the
/// tests fill in; "MASS" is replaced by the mass section.
const std::string kBase = R"(aircraft: "Mass test"
units: SI
horizontal_plate:
  surfaces:
    - {name: wing, shape: rectangular, span_m: 0.8, chord_m: 0.2, x_le_m: 0.0}
vertical_plate:
  offset_m: 0.0
  surfaces:
    - name: fin
      stations:
        - [-0.2, -0.5, 0.1]
        - [ 0.0, -0.5, 0.2]
MASS)";

std::string with_mass(const std::string& mass) {
  std::string text = kBase;
  text.replace(text.find("MASS"), 4, mass);
  return text;
}

struct Failure {
  std::string message, field, value;
  int line = -1;
};

Failure failure_of(const std::string& yaml) {
  try {
    parse_planform(yaml, "mass.yaml");
  } catch (const InputError& e) {
    return {e.what(), e.field(), e.value(), e.line()};
  }
  ADD_FAILURE() << "no InputError for:\n" << yaml;
  return {};
}

::testing::AssertionResult Contains(const std::string& text, const std::string& part) {
  if (text.find(part) != std::string::npos) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "'" << text << "' does not contain '" << part << "'";
}

// --- Known answers ------------------------------------------------------------------------------

TEST(MassComponents, TheEightPartsOfThesisTable21GiveTheHandComputedMassAndCg) {
  // Table 2.1 as printed (thesis frame: x to the tail, z up; cm), entered in metres in that frame.
  const Planform p = parse_planform(with_mass(R"(mass_properties:
  components_frame: thesis_nose
  components:
    - {name: engine_controller, type: point, mass_kg: 0.0070, position_m: [0.105, -0.004, -0.024]}
    - {name: receiver,          type: point, mass_kg: 0.0042, position_m: [-0.009, 0.0, 0.0]}
    - {name: battery,           type: point, mass_kg: 0.0425, position_m: [0.176, 0.001, 0.004]}
    - {name: aileron_servo,     type: point, mass_kg: 0.0085, position_m: [0.170, 0.0, -0.011]}
    - {name: elevator_servo,    type: point, mass_kg: 0.0085, position_m: [0.220, 0.001, -0.006]}
    - {name: rudder_servo,      type: point, mass_kg: 0.0085, position_m: [0.268, 0.006, -0.028]}
    - {name: motor,             type: point, mass_kg: 0.0185, position_m: [-0.009, 0.0, 0.0]}
    - {name: propeller,         type: point, mass_kg: 0.0219, position_m: [-0.027, 0.0, 0.0]}
)"), "t.yaml");
  ASSERT_TRUE(p.mass);
  // By hand, in g and cm: mass 7 + 4.2 + 42.5 + 3 x 8.5 + 18.5 + 21.9 = 119.6 g; first moments
  // sum m x = 73.5 - 3.78 + 748 + 144.5 + 187 + 227.8 - 16.65 - 59.13 = 1301.24 g cm,
  // sum m y = -2.8 + 4.25 + 0.85 + 5.1 = 7.4, sum m z = -16.8 + 17 - 9.35 - 5.1 - 23.8 = -38.05:
  // CG (10.880, 0.0619, -0.3181) cm in the thesis frame, i.e. (-x, y, -z) in B.
  EXPECT_NEAR(p.mass->mass_kg, 0.1196, kExact);
  EXPECT_NEAR(p.mass->cg_B_m.x(), -1301.24 / 119.6 / 100.0, kExact);
  EXPECT_NEAR(p.mass->cg_B_m.y(), 7.4 / 119.6 / 100.0, kExact);
  EXPECT_NEAR(p.mass->cg_B_m.z(), 38.05 / 119.6 / 100.0, kExact);
  EXPECT_EQ(p.mass_components.size(), 8u);
  EXPECT_EQ(p.mass_components[2].name, "battery");
  EXPECT_NEAR(p.mass_components[2].cg_B_m.z(), -0.004, kExact);  // 4 mm toward the cockpit = up = -z_B
}

TEST(MassComponents, AUniformRectangularPlateHasTheTextbookInertiaOfASlab) {
  const Planform p = parse_planform(
      with_mass("mass_properties:\n  components:\n    - {name: w, type: plate, surface: wing, thickness_m: 0.003, "
                "density_kg_m3: 40}\n    - {name: f, type: plate, surface: fin, thickness_m: 0.003, density_kg_m3: 40}\n"),
      "t.yaml");
  const MassComponent& wing = p.mass_components[0];
  const double a = 0.2, b = 0.8, t = 0.003, m = 40.0 * t * a * b;
  EXPECT_NEAR(wing.mass_kg, m, kExact);
  EXPECT_NEAR(wing.cg_B_m.x(), -0.1, kExact);
  EXPECT_NEAR(wing.cg_B_m.y(), 0.0, kExact);
  // A box of sides a (x), b (y), t (z): I_xx = m (b^2 + t^2)/12, I_yy = m (a^2 + t^2)/12, I_zz = m (a^2 + b^2)/12.
  EXPECT_NEAR(wing.inertia_B_kg_m2(0, 0), m * (b * b + t * t) / 12.0, kExact * m);
  EXPECT_NEAR(wing.inertia_B_kg_m2(1, 1), m * (a * a + t * t) / 12.0, kExact * m);
  EXPECT_NEAR(wing.inertia_B_kg_m2(2, 2), m * (a * a + b * b) / 12.0, kExact * m);
  EXPECT_NEAR(wing.inertia_B_kg_m2(0, 1), 0.0, kExact * m);
  EXPECT_NEAR(wing.inertia_B_kg_m2(0, 2), 0.0, kExact * m);
}

TEST(MassComponents, ARodHasTheTextbookInertiaAboutItsMidpoint) {
  const double lambda = 2e-3, L = 0.5;
  const MassComponent along_y = rod_component("r", {0.1, -0.25, 0.0}, {0.1, 0.25, 0.0}, lambda);
  const double m = lambda * L;
  EXPECT_NEAR(along_y.mass_kg, m, kExact);
  EXPECT_NEAR(along_y.cg_B_m.x(), 0.1, kExact);
  EXPECT_NEAR(along_y.inertia_B_kg_m2(0, 0), m * L * L / 12.0, kExact * m);
  EXPECT_NEAR(along_y.inertia_B_kg_m2(1, 1), 0.0, kExact * m);
  EXPECT_NEAR(along_y.inertia_B_kg_m2(2, 2), m * L * L / 12.0, kExact * m);
  // At 45 deg in the x-y plane, u = (1, 1, 0)/sqrt 2: I = (m L^2/12)(1 - u u^T), so I_xy = -m L^2/24.
  const double d = L / std::sqrt(2.0);
  const MassComponent diagonal = rod_component("d", {0.0, 0.0, 0.0}, {d, d, 0.0}, lambda);
  EXPECT_NEAR(diagonal.inertia_B_kg_m2(0, 1), -m * L * L / 24.0, kExact * m);
  EXPECT_NEAR(diagonal.inertia_B_kg_m2(0, 0), m * L * L / 24.0, kExact * m);
  EXPECT_NEAR(diagonal.inertia_B_kg_m2(2, 2), m * L * L / 12.0, kExact * m);
}

TEST(MassComponents, APlatePlusAPointMassCombineByTheParallelAxisTheoremAsByHand) {
  const Planform p = parse_planform(
      with_mass("mass_properties:\n  components:\n    - {name: w, type: plate, surface: wing, thickness_m: 0.002, "
                "density_kg_m3: 50}\n    - {name: lead, type: point, mass_kg: 0.016, position_m: [0.1, 0.2, 0.05]}\n"),
      "t.yaml");
  // Plate: 50 x 0.002 x 0.16 = 0.016 kg at (-0.1, 0, 0); the point mass (0.016 kg) at (0.1, 0.2, 0.05).
  // Total 0.032 kg at (0, 0.1, 0.025). Each part is d = (-+0.1, -+0.1, -+0.025) from the CG, so the
  // parallel-axis terms are m (d_y^2 + d_z^2) = 0.016 x 0.010625 each about x, m (d_x^2 + d_z^2) =
  // 0.016 x 0.010625 about y, m (d_x^2 + d_y^2) = 0.016 x 0.02 about z, and -m d_x d_y = -0.016 x 0.01
  // (same sign for both parts) for I_xy, -m d_x d_z = -0.016 x 0.0025 for I_xz, -0.016 x 0.0025 for I_yz.
  const double mp = 0.016, t = 0.002;
  const double plate_xx = mp * (0.64 + t * t) / 12.0, plate_yy = mp * (0.04 + t * t) / 12.0,
               plate_zz = mp * (0.04 + 0.64) / 12.0;
  ASSERT_TRUE(p.mass);
  EXPECT_NEAR(p.mass->mass_kg, 0.032, kExact);
  EXPECT_NEAR(p.mass->cg_B_m.x(), 0.0, kExact);
  EXPECT_NEAR(p.mass->cg_B_m.y(), 0.1, kExact);
  EXPECT_NEAR(p.mass->cg_B_m.z(), 0.025, kExact);
  const Eigen::Matrix3d& J = p.mass->inertia_B_kg_m2;
  EXPECT_NEAR(J(0, 0), plate_xx + 2.0 * 0.016 * 0.010625, kExact);
  EXPECT_NEAR(J(1, 1), plate_yy + 2.0 * 0.016 * 0.010625, kExact);
  EXPECT_NEAR(J(2, 2), plate_zz + 2.0 * 0.016 * 0.02, kExact);
  EXPECT_NEAR(J(0, 1), -2.0 * 0.016 * 0.01, kExact);
  EXPECT_NEAR(J(0, 2), -2.0 * 0.016 * 0.0025, kExact);
  EXPECT_NEAR(J(1, 2), -2.0 * 0.016 * 0.0025, kExact);
}

/// Mass, CG and inertia of a lamina (no thickness) by a nested midpoint rule over its outline: the
/// independent answer for the quadrature of plate_component.
struct Midpoint {
  double mass = 0.0;
  Eigen::Vector3d cg = Eigen::Vector3d::Zero();
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();
};

Midpoint midpoint_lamina(const Surface& surface, PlateKind plate, double offset_m, double sigma_kg_m2) {
  constexpr int kSpanCells = 4000, kChordCells = 400;
  Midpoint out;
  Eigen::Matrix3d second = Eigen::Matrix3d::Zero();  // int r r^T dm about the origin
  const double s0 = surface.span_min_m(), ds = (surface.span_max_m() - s0) / kSpanCells;
  for (int i = 0; i < kSpanCells; ++i) {
    const double s = s0 + (i + 0.5) * ds;
    const double c = surface.chord_at(s), x_le = surface.x_le_at(s), dx = c / kChordCells;
    for (int j = 0; j < kChordCells; ++j) {
      const double x = x_le - (j + 0.5) * dx;
      const Eigen::Vector3d r = plate == PlateKind::kHorizontal ? Eigen::Vector3d(x, s, offset_m) : Eigen::Vector3d(x, offset_m, s);
      const double dm = sigma_kg_m2 * dx * ds;
      out.mass += dm;
      out.cg += dm * r;
      second += dm * r * r.transpose();
    }
  }
  out.cg /= out.mass;
  const Eigen::Matrix3d about_cg = second - out.mass * out.cg * out.cg.transpose();
  out.inertia = about_cg.trace() * Eigen::Matrix3d::Identity() - about_cg;
  return out;
}

void expect_matches_midpoint(const MassComponent& c, const Midpoint& reference, double thickness_m, PlateKind plate) {
  EXPECT_NEAR(c.mass_kg, reference.mass, kMidpointRelative * reference.mass);
  const double size = std::sqrt(reference.inertia.trace() / reference.mass);
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(c.cg_B_m[k], reference.cg[k], kMidpointRelative * size) << k;
  // The slab's thickness adds m t^2/12 to the two in-plane axes (x and the span axis).
  Eigen::Matrix3d lamina = c.inertia_B_kg_m2;
  const double thickness_term = c.mass_kg * thickness_m * thickness_m / 12.0;
  lamina(0, 0) -= thickness_term;
  lamina(plate == PlateKind::kHorizontal ? 1 : 2, plate == PlateKind::kHorizontal ? 1 : 2) -= thickness_term;
  const double scale = reference.inertia.trace();
  for (int r = 0; r < 3; ++r) {
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(lamina(r, k), reference.inertia(r, k), kMidpointRelative * scale) << r << k;
  }
}

TEST(MassComponents, ATaperedSweptPlateMatchesAnIndependentNumericIntegration) {
  Surface tapered;
  tapered.name = "tapered";
  tapered.stations = {{-0.5, -0.15, 0.12}, {0.1, 0.0, 0.30}, {0.4, -0.08, 0.18}};  // asymmetric, swept, kinked
  const MassComponent horizontal = plate_component("h", tapered, PlateKind::kHorizontal, 0.02, 0.003, 40.0);
  expect_matches_midpoint(horizontal, midpoint_lamina(tapered, PlateKind::kHorizontal, 0.02, 0.12), 0.003,
                          PlateKind::kHorizontal);
  // The same outline as a vertical plate: its span axis is z.
  const MassComponent vertical = plate_component("v", tapered, PlateKind::kVertical, -0.01, 0.003, 40.0);
  expect_matches_midpoint(vertical, midpoint_lamina(tapered, PlateKind::kVertical, -0.01, 0.12), 0.003,
                          PlateKind::kVertical);
}

TEST(MassComponents, AnEllipticPlateHasTheRollInertiaOfAnEllipse) {
  const Planform p = parse_planform(R"(aircraft: e
units: SI
horizontal_plate:
  surfaces:
    - {name: wing, shape: elliptic, span_m: 1.6, root_chord_m: 0.25, x_quarter_chord_m: -0.1}
mass_properties:
  components:
    - {name: foam, type: plate, surface: wing, thickness_m: 0.003, density_kg_m3: 40}
)", "e.yaml");
  const MassComponent& c = p.mass_components.at(0);
  const double h = 0.8, t = 0.003, m = 40.0 * t * 0.25 * 0.25 * 3.14159265358979323846 * 1.6;
  EXPECT_NEAR(c.mass_kg, m, kExact);
  // int s^2 dm over the ellipse = m h^2 / 4, plus the slab's m t^2 / 12.
  EXPECT_NEAR(c.inertia_B_kg_m2(0, 0), m * h * h / 4.0 + m * t * t / 12.0, kExact * m);
  EXPECT_NEAR(c.cg_B_m.y(), 0.0, kExact);
  const Midpoint reference = midpoint_lamina(p.horizontal.surfaces[0], PlateKind::kHorizontal, 0.0, 40.0 * t);
  // The midpoint rule converges as h^1.5 at the elliptic tips: a looser tolerance for it.
  EXPECT_NEAR(c.inertia_B_kg_m2(1, 1) - m * t * t / 12.0, reference.inertia(1, 1), 1e-4 * reference.inertia(1, 1));
}

TEST(MassComponents, APropellerGivenItsOwnInertiaInTheThesisFrameIsTurnedIntoB) {
  const Planform p = parse_planform(with_mass(R"(mass_properties:
  components_frame: thesis_nose
  components:
    - {name: a, type: point, mass_kg: 0.01, position_m: [0.1, 0.0, 0.0], inertia_kg_m2: {xx: 2.0e-5, yy: 1.0e-5, zz: 1.5e-5, xy: 1.0e-6, xz: 2.0e-6, yz: 3.0e-6}}
    - {name: b, type: point, mass_kg: 0.01, position_m: [0.2, 0.0, 0.0]}
)"), "t.yaml");
  // A half turn about y: x and z change sign, so I_xy and I_yz do, I_xz does not.
  const Eigen::Matrix3d& own = p.mass_components[0].inertia_B_kg_m2;
  EXPECT_EQ(own(0, 1), -1.0e-6);
  EXPECT_EQ(own(1, 2), -3.0e-6);
  EXPECT_EQ(own(0, 2), 2.0e-6);
  EXPECT_EQ(own(0, 0), 2.0e-5);
  EXPECT_NEAR(p.mass->cg_B_m.x(), -0.15, kExact);
}

TEST(MassComponents, TheShippedNexusIsBuiltFromComponentsAndItsThesisTwinFromTotals) {
  const Planform nexus = testing::shipped_planform("nexus");
  const Planform thesis = testing::shipped_planform("nexus_thesis_mass");
  EXPECT_FALSE(nexus.mass_components.empty());
  EXPECT_TRUE(thesis.mass_components.empty());
  EXPECT_EQ(thesis.mass->mass_kg, 0.136);
  EXPECT_EQ(thesis.mass->inertia_B_kg_m2(0, 0), 9.59e-5);
  // The same airframe: one coefficients file serves both.
  EXPECT_EQ(nexus.fingerprint(), thesis.fingerprint());
  // The components' total is the sum of its parts (each part's mass is its own input).
  double sum_kg = 0.0;
  for (const MassComponent& c : nexus.mass_components) sum_kg += c.mass_kg;
  EXPECT_NEAR(nexus.mass->mass_kg, sum_kg, kExact);
}

// --- Bad input ----------------------------------------------------------------------------------

TEST(MassComponentsFile, RejectsTotalsBesideComponents) {
  const Failure f = failure_of(with_mass(
      "mass_properties:\n  mass_kg: 0.1\n  components:\n    - {name: a, type: point, mass_kg: 0.01, position_m: [0, 0, 0]}\n"));
  EXPECT_EQ(f.field, "mass_properties.mass_kg");
  EXPECT_EQ(f.line, 14);
  EXPECT_TRUE(Contains(f.message, "either the totals"));
}

TEST(MassComponentsFile, RejectsAnUnknownComponentKeySuggestingTheClosest) {
  const Failure f = failure_of(with_mass(
      "mass_properties:\n  components:\n    - {name: a, type: point, mass: 0.01, position_m: [0, 0, 0]}\n"));
  EXPECT_EQ(f.field, "mass_properties.components[0].mass");
  EXPECT_EQ(f.line, 15);
  EXPECT_TRUE(Contains(f.message, "did you mean 'mass_kg'"));
}

TEST(MassComponentsFile, RejectsAKeyOfAnotherComponentType) {
  const Failure f = failure_of(with_mass(
      "mass_properties:\n  components:\n    - {name: a, type: point, mass_kg: 0.01, position_m: [0, 0, 0], thickness_m: 0.003}\n"));
  EXPECT_EQ(f.field, "mass_properties.components[0].thickness_m");
  EXPECT_TRUE(Contains(f.message, "does not apply to type point"));
}

TEST(MassComponentsFile, RejectsAnUnknownTypeListingTheTypes) {
  const Failure f = failure_of(with_mass("mass_properties:\n  components:\n    - {name: a, type: points, mass_kg: 0.01}\n"));
  EXPECT_EQ(f.field, "mass_properties.components[0].type");
  EXPECT_EQ(f.value, "points");
  EXPECT_TRUE(Contains(f.message, "did you mean 'point'"));
}

TEST(MassComponentsFile, RejectsAnUnknownSurfaceNameSuggestingTheClosest) {
  const Failure f = failure_of(with_mass(
      "mass_properties:\n  components:\n    - {name: a, type: plate, surface: wings, thickness_m: 0.003, density_kg_m3: 40}\n"));
  EXPECT_EQ(f.field, "mass_properties.components[0].surface");
  EXPECT_EQ(f.value, "wings");
  EXPECT_EQ(f.line, 15);
  EXPECT_TRUE(Contains(f.message, "did you mean 'wing'"));
}

TEST(MassComponentsFile, RejectsASurfaceLookedForInTheWrongPlate) {
  const Failure f = failure_of(with_mass("mass_properties:\n  components:\n    - {name: a, type: plate, surface: fin, "
                                         "plate: horizontal, thickness_m: 0.003, density_kg_m3: 40}\n"));
  EXPECT_EQ(f.field, "mass_properties.components[0].surface");
  EXPECT_TRUE(Contains(f.message, "no surface of that name"));
}

TEST(MassComponentsFile, RejectsNonPositiveMassThicknessDensityAndLength) {
  EXPECT_EQ(failure_of(with_mass("mass_properties:\n  components:\n    - {type: point, mass_kg: -0.01, position_m: [0, 0, 0]}\n"))
                .field,
            "mass_properties.components[0].mass_kg");
  const Failure thickness = failure_of(with_mass(
      "mass_properties:\n  components:\n    - {type: plate, surface: wing, thickness_m: 0, density_kg_m3: 40}\n"));
  EXPECT_EQ(thickness.field, "mass_properties.components[0].thickness_m");
  EXPECT_TRUE(Contains(thickness.message, "must be > 0"));
  EXPECT_EQ(failure_of(with_mass("mass_properties:\n  components:\n    - {type: plate, surface: wing, thickness_m: 0.003, "
                                 "density_kg_m3: .nan}\n"))
                .field,
            "mass_properties.components[0].density_kg_m3");
  EXPECT_EQ(failure_of(with_mass("mass_properties:\n  components:\n    - {type: rod, from_m: [0, 0, 0], to_m: [0, 0, 0], "
                                 "mass_per_length_kg_m: 0.002}\n"))
                .field,
            "mass_properties.components[0].to_m");
  EXPECT_EQ(failure_of(with_mass("mass_properties:\n  components:\n    - {type: rod, from_m: [0, 0, 0], to_m: [0, 1, 0], "
                                 "mass_per_length_kg_m: -1}\n"))
                .field,
            "mass_properties.components[0].mass_per_length_kg_m");
}

TEST(MassComponentsFile, RejectsComponentsWhoseInertiaIsSingular) {
  const Failure f = failure_of(with_mass("mass_properties:\n  components:\n    - {type: point, mass_kg: 0.01, position_m: [0, 0, 0]}\n"
                                         "    - {type: point, mass_kg: 0.01, position_m: [1, 0, 0]}\n"));
  EXPECT_EQ(f.field, "mass_properties.components");
  EXPECT_TRUE(Contains(f.message, "singular"));
}

TEST(MassComponentsFile, RejectsAComponentsFrameWithTotalsAndAnUnknownFrame) {
  EXPECT_EQ(failure_of(with_mass("mass_properties:\n  components_frame: body\n  mass_kg: 0.1\n  cg_m: [0, 0, 0]\n"
                                 "  inertia_kg_m2: {xx: 1.0e-3, yy: 1.0e-3, zz: 1.0e-3, xy: 0, xz: 0, yz: 0}\n"))
                .field,
            "mass_properties.components_frame");
  const Failure f = failure_of(with_mass(
      "mass_properties:\n  components_frame: nose\n  components:\n    - {type: point, mass_kg: 0.01, position_m: [0, 0, 0]}\n"));
  EXPECT_EQ(f.field, "mass_properties.components_frame");
  EXPECT_TRUE(Contains(f.message, "allowed: body, thesis_nose"));
}

TEST(MassComponentsFile, RejectsAStudyWithBothOrNeitherTargetAndAPercentage) {
  const std::string totals = "mass_properties:\n  mass_kg: 0.1\n  cg_m: [0, 0, 0]\n"
                             "  inertia_kg_m2: {xx: 1.0e-3, yy: 1.0e-3, zz: 1.0e-3, xy: 0, xz: 0, yz: 0}\n";
  EXPECT_EQ(failure_of(with_mass(totals + "  study: {cg_x_m: -0.05, static_margin_mac: 0.1}\n")).field,
            "mass_properties.study");
  EXPECT_EQ(failure_of(with_mass(totals + "  study: {}\n")).field, "mass_properties.study");
  const Failure percent = failure_of(with_mass(totals + "  study: {static_margin_mac: 10}\n"));
  EXPECT_EQ(percent.field, "mass_properties.study.static_margin_mac");
  EXPECT_TRUE(Contains(percent.message, "fraction"));
  const Failure typo = failure_of(with_mass(totals + "  study: {static_margin: 0.1}\n"));
  EXPECT_TRUE(Contains(typo.message, "did you mean 'static_margin_mac'"));
  const Planform ok = parse_planform(with_mass(totals + "  study: {static_margin_mac: 0.1}\n"), "t.yaml");
  ASSERT_TRUE(ok.mass_study);
  EXPECT_EQ(*ok.mass_study->static_margin_mac, 0.1);
  EXPECT_FALSE(ok.mass_study->resolved);
}

// --- Mean aerodynamic chord ---------------------------------------------------------------------

TEST(MeanAerodynamicChord, OfATaperedWingIsTheTextbookFormula) {
  const Planform nexus = testing::shipped_planform("nexus");
  const Surface& wing = reference_wing(nexus);
  EXPECT_EQ(wing.name, "wing");
  const MeanAerodynamicChord mac = mean_aerodynamic_chord(wing);
  // MAC = (2/3) c_r (1 + l + l^2)/(1 + l) for taper l, with no sweep its leading edge is the root's.
  const double c_r = wing.chord_at(0.0), l = 0.6;
  EXPECT_NEAR(mac.mac_m, 2.0 / 3.0 * c_r * (1.0 + l + l * l) / (1.0 + l), kExact);
  EXPECT_NEAR(mac.x_le_m, -0.05, kExact);
  EXPECT_NEAR(mac.span_m, 0.0, kExact);
}

}  // namespace
}  // namespace aerobat::geometry
