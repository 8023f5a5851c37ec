// Nonlinear Prandtl lifting line on one flat plate, at any geometric angle of attack from 0 to 90 deg
// (thesis app. A.2, with no small-angle assumption). Results and the span discretisation shared by the
// solvers; the solvers themselves are in newton_solver.h and thesis_solver.h, the honest sweep
// (continuation, resolution check, regularisation) in sweep.h. Derivation: docs/lifting-line.md.
//
// Conventions: the span coordinate s is y (horizontal plate) or z (vertical plate), in metres in body
// frame B. The circulation is normalised by the free-stream speed, G = Gamma / V [m]; the downwash by
// the same speed, w = w / V [-], positive when it reduces the angle of attack (eq. A.42).
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "aerobat/aero/section_law.h"
#include "aerobat/geometry/planform.h"

namespace aerobat::aero {

/// How a solve ended.
enum class SolveStatus {
  kConverged,      ///< residual below the solver's tolerance
  kStagnated,      ///< thesis solver only: stopped by its marginal-gain rule (eq. A.40 stopping rule)
  kMaxIterations,  ///< iteration limit reached without meeting the tolerance
  kLineSearchFailed,  ///< Newton: no step reduced the residual (typical past the section-law peak)
  kNonFinite,      ///< a NaN or infinity appeared
  kSkipped,        ///< sweep only: not attempted at full resolution because the half-resolution solve
                   ///< had already failed there (the angle is flagged and regularised regardless)
};
const char* to_string(SolveStatus status);
/// True for kConverged, and for kStagnated (the thesis's own rule counts that as converged).
bool is_converged(SolveStatus status);

/// Span-wise stations of one plate and their quadrature weights.
struct SpanStations {
  Eigen::VectorXd theta_rad;  ///< s = s_c - (b/2) cos(theta)  (thesis fig. A-11)
  Eigen::VectorXd s_m;        ///< span coordinate of each station [m]
  Eigen::VectorXd chord_m;    ///< merged chord of the plate at each station [m]
  Eigen::VectorXd weight_m;   ///< quadrature weight: integral f ds ~ sum weight_i f_i [m]
  double span_m = 0.0;        ///< b
  double area_m2 = 0.0;       ///< exact plate area S (coefficients are referred to it)
  /// Multi-surface lifting line (multi_surface.h): index in the plate of each station's surface, whose
  /// own chord chord_m is. Empty for the merged chord.
  std::vector<int> surface_index;
  int size() const { return static_cast<int>(s_m.size()); }
};

/// Cosine-spaced collocation stations theta_i = i pi / (n + 1), i = 1..n (Glauert/Multhopp points).
/// Weights integrate sin(theta) times a sine series of degree <= n exactly (so C_L = pi AR A_1).
SpanStations cosine_stations(const geometry::Plate& plate, int n);

/// The answer at one angle of attack.
struct PlateSolution {
  double alpha_rad = 0.0;
  double CL = 0.0;   ///< whole-plate lift coefficient, (1/S) integral c c_l ds  (thesis's C_L, eq. A.46 input)
  double CN = 0.0;   ///< whole-plate normal-force coefficient, (1/S) integral c c_n ds
  double CDi = 0.0;  ///< induced drag coefficient, (1/S) integral c c_l sin(alpha - a_eff) ds
  SolveStatus status = SolveStatus::kMaxIterations;
  int iterations = 0;
  /// Newton's structured path (newton_solver.h, NewtonPath::kStructured): 1 when GMRES did not solve a
  /// step of this solve to its tolerance, so that step and the rest were the dense LU's; 0 otherwise,
  /// and always 0 on the dense path. A solve that turns dense past the section law's peak (some e_i < 0)
  /// is not counted here: krylov_steps tells how many of its iterations GMRES took.
  int dense_fallbacks = 0;
  /// Newton's structured path: the accepted iterations whose step GMRES solved (<= iterations).
  int krylov_steps = 0;
  double residual = 0.0;  ///< solver's residual measure (newton: max |R_i| / mean chord; thesis: r of eq. A.40)
  /// Resolution check (sweep.h): true when the answer changes by more than the tolerance between n and
  /// n/2 stations; false when it does not; only set by the fast sweep.
  bool resolution_checked = false;
  bool resolution_dependent = false;
  double resolution_change = 0.0;  ///< the measured change (see SweepOptions)
  bool regularised = false;        ///< answer is the truncated-Fourier regularised one (sweep.h)

  // Per station (same order as SpanStations).
  SpanStations stations;
  Eigen::VectorXd G_m;         ///< circulation / V [m]
  Eigen::VectorXd w;           ///< downwash / V [-]
  Eigen::VectorXd a_eff_rad;   ///< effective angle (eq. A.42)
  Eigen::VectorXd cl;          ///< sectional lift coefficient
  Eigen::VectorXd cn;          ///< sectional normal-force coefficient

  bool converged() const { return is_converged(status); }
};

/// Fills a_eff, cl, cn, CL, CN, CDi of `solution` from its G and w (eq. A.42, A.43 and the integrals
/// above). Shared by every solver so that all report the same quantities the same way.
void finish_solution(const SectionLaw& law, PlateSolution& solution);

}  // namespace aerobat::aero
