// Planform geometry: chord and leading-edge laws, exact areas, and the aerodynamic fingerprint.
#include "aerobat/geometry/planform.h"

#include "aerobat/error.h"
#include "aerobat/io/checks.h"
#include "aerobat/io/hex.h"
#include "aerobat/math/scalar.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

namespace aerobat::geometry {
namespace {

// --- Piecewise-linear surfaces -------------------------------------------------------------------

/// Index i of the segment [stations[i], stations[i+1]] that contains s (s clamped to the span).
std::size_t segment_index(const std::vector<Station>& stations, double s_m) {
  const auto after = std::upper_bound(stations.begin(), stations.end(), s_m,
                                      [](double s, const Station& st) { return s < st.span_m; });
  const auto index = static_cast<std::size_t>(after - stations.begin());
  return std::clamp<std::size_t>(index, 1, stations.size() - 1) - 1;
}

/// Linear interpolation of `member` between the two stations around s (s clamped to the span).
double interpolate(const std::vector<Station>& stations, double s_m, double Station::*member) {
  const std::size_t i = segment_index(stations, s_m);
  const Station& a = stations[i];
  const Station& b = stations[i + 1];
  const double t = std::clamp((s_m - a.span_m) / (b.span_m - a.span_m), 0.0, 1.0);
  return (1.0 - t) * (a.*member) + t * (b.*member);  // exact at both stations
}

// --- Elliptic surfaces ---------------------------------------------------------------------------

double elliptic_half_span_m(const Surface& surface) {
  return 0.5 * (surface.span_max_m() - surface.span_min_m());
}

double elliptic_centre_m(const Surface& surface) {
  return 0.5 * (surface.span_max_m() + surface.span_min_m());
}

double elliptic_chord_m(const Surface& surface, double s_m) {
  const double eta = (s_m - elliptic_centre_m(surface)) / elliptic_half_span_m(surface);
  return surface.elliptic_root_chord_m * std::sqrt(std::max(0.0, 1.0 - eta * eta));
}

void check_surface(const Surface& surface) {
  AEROBAT_ASSERT(surface.stations.size() >= 2, "surface '" << surface.name << "' has "
                                                           << surface.stations.size() << " stations");
  AEROBAT_ASSERT(surface.law != ChordLaw::kElliptic || surface.stations.size() == 2,
                 "elliptic surface '" << surface.name << "' must have exactly 2 end stations");
}

// --- Canonical serialisation for the fingerprint ---------------------------------------------------

/// Appends `label=value;` with the value printed to round-trip exactly (-0 printed as 0).
void put(std::string& out, const char* label, double value) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%s=%.17g;", label, value + 0.0);
  out += buffer;
}

void put(std::string& out, const char* label, const Eigen::Vector3d& v) {
  put(out, label, v.x());
  put(out, label, v.y());
  put(out, label, v.z());
}

std::string serialise(const Surface& surface) {
  std::string out = std::string("surface:") + to_string(surface.law) + ";";
  if (surface.law == ChordLaw::kElliptic) {
    put(out, "s0", surface.span_min_m());
    put(out, "s1", surface.span_max_m());
    put(out, "c0", surface.elliptic_root_chord_m);
    put(out, "xqc", surface.elliptic_quarter_chord_x_m);
    return out;
  }
  for (const Station& station : surface.stations) {
    put(out, "s", station.span_m);
    put(out, "x", station.x_le_m);
    put(out, "c", station.chord_m);
  }
  return out;
}

/// Surfaces are sorted by their text: the merged chord does not depend on their order in the file.
std::string serialise(const Plate& plate) {
  std::string out = std::string("plate:") + to_string(plate.kind) + ";";
  put(out, "offset", plate.offset_m);
  if (plate.zero_lift_drag != 0.0) put(out, "cd0", plate.zero_lift_drag);  // absent at 0: old fingerprints kept
  std::vector<std::string> surfaces;
  for (const Surface& surface : plate.surfaces) surfaces.push_back(serialise(surface));
  std::sort(surfaces.begin(), surfaces.end());
  for (const std::string& surface : surfaces) out += surface;
  return out;
}

std::string serialise_aerodynamics(const Planform& planform) {
  std::string out = "aerobat-planform-v1;";
  put(out, "rho", planform.air_density_kg_m3);
  out += serialise(planform.horizontal);
  if (planform.vertical) out += serialise(*planform.vertical);
  if (planform.propeller) {
    put(out, "prop_d", planform.propeller->diameter_m);
    put(out, "prop_hub", planform.propeller->hub_B_m);
    put(out, "prop_T", planform.propeller->max_thrust_N);
  }
  const SolverSettings& solver = planform.solver;
  out += "solver:" + std::to_string(solver.stations) + "," + std::to_string(solver.fourier_terms) + "," +
         std::to_string(solver.regularised_terms) + "," + to_string(solver.section_law) +
         (solver.lifting_line == LiftingLineKind::kMerged ? "" : std::string(",") + to_string(solver.lifting_line)) + ";";
  // The table's content (not its path) only for the table law: every other planform keeps its text.
  if (solver.section_law == SectionLawKind::kTable && solver.section_table) {
    const io::SectionTable& table = *solver.section_table;
    out += table.symmetric ? "table:symmetric;" : "table:;";
    for (std::size_t i = 0; i < table.alpha_rad.size(); ++i) {
      put(out, "a", table.alpha_rad[i]);
      put(out, "cl", table.cl[i]);
      put(out, "cd", table.cd[i]);
      put(out, "cm", table.cm[i]);
    }
  }
  return out;
}


}  // namespace

const char* to_string(PlateKind kind) {
  return kind == PlateKind::kHorizontal ? "horizontal" : "vertical";
}

const char* to_string(ChordLaw law) {
  return law == ChordLaw::kElliptic ? "elliptic" : "piecewise_linear";
}

const io::NameTable<SectionLawKind>& section_law_names() {
  static const io::NameTable<SectionLawKind> table = {{"flat_plate", SectionLawKind::kFlatPlate},
                                                      {"linear", SectionLawKind::kLinear},
                                                      {"flat_plate_measured", SectionLawKind::kFlatPlateMeasured},
                                                      {"table", SectionLawKind::kTable}};
  return table;
}

const char* to_string(SectionLawKind kind) { return io::name_of(section_law_names(), kind).c_str(); }

const io::NameTable<LiftingLineKind>& lifting_line_names() {
  static const io::NameTable<LiftingLineKind> table = {{"merged", LiftingLineKind::kMerged},
                                                       {"multi_surface", LiftingLineKind::kMultiSurface}};
  return table;
}

const char* to_string(LiftingLineKind kind) { return io::name_of(lifting_line_names(), kind).c_str(); }

void SolverSettings::validate() const {
  io::require_count("stations", stations, kMinSolverStations, kMaxSolverStations);
  io::require_count("fourier_terms", fourier_terms, 1, stations);
  io::require_count("regularised_terms", regularised_terms, 1, stations);
  if (section_law == SectionLawKind::kTable && !section_table) {
    throw InputError("", 0, "section_table", "the table section law needs a section table", "");
  }
  if (section_law != SectionLawKind::kTable && section_table) {
    throw InputError("", 0, "section_table", "a section table is used only by section_law: table",
                     to_string(section_law));
  }
}

// --- Surface -------------------------------------------------------------------------------------

double Surface::chord_at(double s_m) const {
  check_surface(*this);
  if (!(s_m >= span_min_m() && s_m <= span_max_m())) return 0.0;
  if (law == ChordLaw::kElliptic) return elliptic_chord_m(*this, s_m);
  return interpolate(stations, s_m, &Station::chord_m);
}

double Surface::x_le_at(double s_m) const {
  check_surface(*this);
  const double s_clamped_m = std::clamp(s_m, span_min_m(), span_max_m());
  // Straight quarter-chord line: the leading edge is a quarter chord ahead of it.
  if (law == ChordLaw::kElliptic) return elliptic_quarter_chord_x_m + 0.25 * chord_at(s_clamped_m);
  return interpolate(stations, s_clamped_m, &Station::x_le_m);
}

double Surface::area_m2() const {
  check_surface(*this);
  if (law == ChordLaw::kElliptic) return 0.25 * math::kPi * elliptic_root_chord_m * (span_max_m() - span_min_m());
  double area_m2 = 0.0;  // trapezoids: exact for a chord linear between stations
  for (std::size_t i = 1; i < stations.size(); ++i) {
    const double width_m = stations[i].span_m - stations[i - 1].span_m;
    area_m2 += 0.5 * width_m * (stations[i].chord_m + stations[i - 1].chord_m);
  }
  return area_m2;
}

// --- Plate ---------------------------------------------------------------------------------------

double Plate::span_min_m() const {
  AEROBAT_ASSERT(!surfaces.empty(), to_string(kind) << " plate has no surfaces");
  double s_m = surfaces.front().span_min_m();
  for (const Surface& surface : surfaces) s_m = std::min(s_m, surface.span_min_m());
  return s_m;
}

double Plate::span_max_m() const {
  AEROBAT_ASSERT(!surfaces.empty(), to_string(kind) << " plate has no surfaces");
  double s_m = surfaces.front().span_max_m();
  for (const Surface& surface : surfaces) s_m = std::max(s_m, surface.span_max_m());
  return s_m;
}

double Plate::chord_at(double s_m) const {
  double chord_m = 0.0;
  for (const Surface& surface : surfaces) chord_m += surface.chord_at(s_m);
  return chord_m;
}

double Plate::area_m2() const {
  double area_m2 = 0.0;
  for (const Surface& surface : surfaces) area_m2 += surface.area_m2();
  return area_m2;
}

// --- Propeller and planform ----------------------------------------------------------------------

double Propeller::disc_area_m2() const { return 0.25 * math::kPi * diameter_m * diameter_m; }

std::vector<const Plate*> Planform::plates() const {
  std::vector<const Plate*> result{&horizontal};
  if (vertical) result.push_back(&*vertical);
  return result;
}

std::uint64_t Planform::fingerprint() const { return io::fnv1a_64(serialise_aerodynamics(*this)); }

}  // namespace aerobat::geometry
