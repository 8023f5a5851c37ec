// Sweeps of the lifting line over angle of attack, with post-stall honesty:
//  - continuation in angle from alpha = 0, so every answer is on the branch continuous from zero lift;
//  - a resolution check per angle (the answer at n stations against the answer at n/2), which flags the
//    angles where the discrete problem has stopped having a resolution-independent answer
//    (docs/references.md, "The post-stall problem");
//  - a documented regularised answer at the flagged angles: the circulation truncated to the first few
//    Fourier modes and fitted by least squares (the thesis's own N = 5 is such a truncation).
// See docs/lifting-line.md for the derivation and the tolerances.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "aerobat/aero/newton_solver.h"
#include "aerobat/aero/thesis_solver.h"
#include "aerobat/io/names.h"
#include "aerobat/math/scalar.h"

namespace aerobat::aero {

struct SweepOptions {
  int stations = 80;          ///< n of the answer; the check solves at max(8, n / 2) as well
  NewtonOptions newton;
  bool check_resolution = true;
  /// The change between n/2 and n stations: the larger of the relative change of C_N (floor 1e-3 on
  /// |C_N|) and the RMS change of the circulation relative to its RMS. An angle is flagged
  /// resolution-dependent when a solve failed, or when some station is past the section law's peak and
  /// the change exceeds this tolerance. Before the peak the problem is provably well-posed and the
  /// change (a discretisation error, e.g. of a chord discontinuity) is reported but not flagged.
  /// The flag is monotone in |alpha|: past the peak, every angle beyond the first flagged one of its sign
  /// is flagged too, up to an answer with no station past the peak (docs/lifting-line.md, section 5).
  double resolution_tolerance = 2e-3;
  bool regularise = true;     ///< return the regularised answer at flagged or unconverged angles
  int regularised_terms = 9;  ///< Fourier modes of the regularised answer
  double max_continuation_step_rad = 2.0 * math::kPi / 180.0;  ///< finite and > 0
  /// stations in [kMinSolverStations, kMaxSolverStations] (geometry/planform.h), newton valid
  /// (NewtonOptions::validate, its fields named "newton.<field>"), resolution_tolerance in (0, 1),
  /// regularised_terms in [1, kMaxSolverStations] (at most `stations` are used).
  /// @throws InputError naming the first field outside its range and its value.
  void validate() const;
};

/// Fast, honest sweep of one plate. Returns one solution per requested angle, in the requested order.
/// Angles must be finite and within [-pi/2, pi/2] (checked: InternalError otherwise; the CLI validates
/// user input before calling).
/// @throws InputError if the options are out of range (SweepOptions::validate).
std::vector<PlateSolution> sweep_newton(const geometry::Plate& plate, const SectionLaw& law,
                                        const std::vector<double>& alphas_rad, const SweepOptions& options);

/// The same sweep with the multi-surface lifting line (multi_surface.h; options.stations per surface):
/// continuation, resolution check (n against max(8, n/2) per surface; the change is the larger of the
/// relative change of C_N, floor 1e-3, and the RMS change of G with the coarse answer interpolated
/// linearly in s on each surface, zero at its tips) and the regularised answer (regularised_terms sine
/// modes per surface) at flagged or unconverged angles.
/// @throws InputError if the options are out of range (SweepOptions::validate).
std::vector<PlateSolution> sweep_multi_surface(const geometry::Plate& plate, const SectionLaw& law,
                                               const std::vector<double>& alphas_rad, const SweepOptions& options);

/// Algorithm A.1 at each angle, each started as the thesis did (elliptic start), no continuation.
/// @throws InputError if the options are out of range (ThesisOptions::validate).
std::vector<PlateSolution> sweep_thesis(const geometry::Plate& plate, const SectionLaw& law,
                                        const std::vector<double>& alphas_rad, const ThesisOptions& options);

enum class SolverKind { kNewton, kThesis };
/// The solvers' names: "newton" (aerobat's, with the resolution check), "thesis" (algorithm A.1).
const io::NameTable<SolverKind>& solver_names();
const char* to_string(SolverKind kind);

/// What to sweep for every plate of a planform.
struct PlanformSweepRequest {
  SolverKind solver = SolverKind::kNewton;
  geometry::SectionLawKind section_law = geometry::SectionLawKind::kFlatPlate;
  /// The table law's table (set exactly when section_law is kTable).
  std::shared_ptr<const io::SectionTable> section_table;
  /// newton only: merged chord (sweep_newton) or one lifting line per surface (sweep_multi_surface)
  geometry::LiftingLineKind lifting_line = geometry::LiftingLineKind::kMerged;
  int stations = 80;      ///< newton: collocation stations (per surface if multi_surface); thesis: uniform stations
  int fourier_terms = 5;  ///< thesis only
  int regularised_terms = 9;
  std::vector<double> alphas_rad;
  /// Sweep only this plate (the CLI's --plate); every plate of the planform when unset.
  std::optional<geometry::PlateKind> only_plate;
};

struct PlateSweep {
  const geometry::Plate* plate = nullptr;
  std::vector<PlateSolution> solutions;  ///< one per requested angle
};

/// A user's choices for a planform's sweep (the CLI's sweep and fit options, the Python module's
/// arguments); each one left unset takes the planform's own setting (geometry::SolverSettings).
struct SweepChoices {
  SolverKind solver = SolverKind::kNewton;
  std::optional<geometry::SectionLawKind> section_law;
  /// The table law's CSV (io/section_table.h), read by make_sweep_request: given exactly when
  /// section_law is the table law ("" otherwise).
  std::string section_table;
  std::optional<geometry::LiftingLineKind> lifting_line;  ///< newton only; the thesis solver is merged
  int stations = 0;       ///< 0 = the planform's; else in [kMinSweepStations, kMaxSweepStations]
  int fourier_terms = 0;  ///< thesis only; 0 = the planform's; else in [1, kMaxSweepStations]

  /// @throws InputError naming the field ("stations", "fourier_terms", "lifting_line", "section_table",
  ///         "section_law") and its value
  void validate() const;
};

/// The range of stations a sweep may ask for: the planform's own (geometry::kMinSolverStations, below
/// which the resolution check's n/2 says nothing, and kMaxSolverStations, above which the dense solve
/// takes minutes per angle).
constexpr int kMinSweepStations = geometry::kMinSolverStations, kMaxSweepStations = geometry::kMaxSolverStations;

/// The request for `choices` on `planform` at the given angles: the planform's settings where a choice
/// is unset, the thesis solver's stations made odd (its Simpson rule needs an odd count) and its Fourier
/// terms checked against them; the section table read (choices.section_table) or the planform's.
/// @throws InputError as SweepChoices::validate or io::read_section_table, or if the thesis solver is asked for more Fourier
///         terms than stations ("fourier_terms")
PlanformSweepRequest make_sweep_request(const geometry::Planform& planform, const SweepChoices& choices,
                                        std::vector<double> alphas_rad);

/// Sweeps every plate of the planform (horizontal first), each with its own section law
/// (make_section_law with the plate's aspect ratio b^2 / S).
std::vector<PlateSweep> sweep_planform(const geometry::Planform& planform, const PlanformSweepRequest& request);

}  // namespace aerobat::aero
