// aerobat's fast lifting-line solver: Newton's method with the exact Jacobian on the collocated
// consistency equations, in the circulation at cosine-spaced stations. Derivation: docs/lifting-line.md.
#pragma once

#include <Eigen/Core>

#include "aerobat/aero/lifting_line.h"

namespace aerobat::aero {

/// How the downwash operator is built and the Newton step is solved (docs/lifting-line.md, section 3,
/// "Large n").
enum class NewtonPath {
  /// The dense path up to kDenseStationLimit stations (kDenseStationLimitSymmetric for a symmetric plate),
  /// the structured one above: the default.
  kAuto,
  /// The product form D = diag(1/sin theta) S diag(m) S / (b (n+1)) (O(n^3)) and a dense LU of the
  /// Newton step's Jacobian (O(n^3)): what kAuto takes at every station count the report, the tools and
  /// the tests use (the tests that force kStructured excepted).
  kDense,
  /// Multhopp's closed-form D (O(n^2)) and the Newton step by GMRES preconditioned in the sine basis
  /// (O(n log n) per iteration); a step GMRES does not solve falls back to the dense LU and is counted
  /// (PlateSolution::dense_fallbacks, krylov_steps). The merged lifting line only: the multi-surface
  /// solver ignores the path and stays dense.
  kStructured,
};

/// The largest station count NewtonPath::kAuto solves on the dense path, for a plate solved in full and
/// for one solved in the symmetric subspace (half the unknowns, an LU one eighth the cost): the measured
/// crossovers, above every station count the tests, the report and the tools use (docs/lifting-line.md,
/// section 3, "Large n").
constexpr int kDenseStationLimit = 200;
constexpr int kDenseStationLimitSymmetric = 800;

struct NewtonOptions {
  double tolerance = 1e-10;   ///< on max_i |R_i| / mean chord (R_i of eq. A.43, in metres)
  int max_iterations = 15;   ///< with continuation, well-posed angles take <= 6
  int max_backtracks = 12;    ///< halvings of the step in the line search
  /// Keep the factorised Jacobian while each step cuts the residual by at least this factor
  /// (simplified Newton); refactorise at the current point otherwise.
  double reuse_contraction = 0.25;
  /// Solve plates whose chord is symmetric about the span centre in the symmetric subspace
  /// (half the unknowns). Past the section-law peak this excludes asymmetric solutions by design.
  bool use_symmetry = true;
  /// Dense or structured operator and step (kAuto: by kDenseStationLimit, kDenseStationLimitSymmetric).
  NewtonPath path = NewtonPath::kAuto;
  /// tolerance in (0, 1), max_iterations >= 1, max_backtracks >= 0, reuse_contraction in [0, 1].
  /// @throws InputError naming the first field outside its range and its value.
  void validate() const;
};

/// Discretised lifting line of one plate at a fixed number of stations. Construction precomputes the
/// downwash operator (dense path: O(n^3) once; structured path: O(n^2)); each solve is a few dense LU
/// factorisations (dense) or a few preconditioned GMRES solves (structured).
class NewtonLiftingLine {
 public:
  /// @param stations  n >= 2 cosine-spaced collocation stations
  /// The plate and law must outlive this object.
  /// @throws InputError if the options are out of range (NewtonOptions::validate).
  NewtonLiftingLine(const geometry::Plate& plate, int stations, const SectionLaw& law,
                    NewtonOptions options = {});

  /// Solves the consistency equations G_i = (c_i / 2) c_l(a_eff,i) (eq. A.43) at angle alpha from the
  /// circulation guess G_initial [m] (size n). Never throws on non-convergence: the status says.
  PlateSolution solve(double alpha_rad, const Eigen::VectorXd& G_initial) const;

  /// The regularised problem: circulation restricted to the first `terms` Fourier sine modes (eq. A.33
  /// truncated, as the thesis's N = 5), fitted in the least-squares sense to the consistency equations at
  /// all n stations by Levenberg-Marquardt from A_initial (size terms). Converged means stationary.
  PlateSolution solve_truncated(double alpha_rad, int terms, const Eigen::VectorXd& A_initial,
                                Eigen::VectorXd* A_out) const;
  /// The truncated series' G = G_of_A A and w = w_of_A A at the stations (eqs. A.36, A.37), for `terms`
  /// modes: built once for a sweep's many truncated solves.
  struct TruncatedBasis {
    Eigen::MatrixXd G_of_A, w_of_A;
  };
  TruncatedBasis truncated_basis(int terms) const;
  /// solve_truncated with the basis of truncated_basis(terms) (the same answer).
  PlateSolution solve_truncated(double alpha_rad, const TruncatedBasis& basis, const Eigen::VectorXd& A_initial,
                                Eigen::VectorXd* A_out) const;

  /// The consistency residual R_i = G_i - (c_i/2) c_l(a_eff,i) at all n stations, and its exact
  /// Jacobian dR/dG = I + diag(e) D (what solve() factorises, before the symmetric reduction).
  Eigen::VectorXd consistency_residual(double alpha_rad, const Eigen::VectorXd& G_m) const;
  Eigen::MatrixXd consistency_jacobian(double alpha_rad, const Eigen::VectorXd& G_m) const;
  /// True when the plate's chord is symmetric and solve() works in the symmetric subspace.
  bool uses_symmetry() const { return unknowns_ != stations_.size(); }
  /// True when the operator is Multhopp's closed form and the Newton step is solved by GMRES.
  bool uses_structured_path() const { return structured_; }
  /// 2 b sum_m A_m sin(m theta_i) at these stations (eq. A.33) for up to n coefficients A of a series of
  /// span b, by one sine transform (O(n log n)): a coarser solution's series on these stations.
  Eigen::VectorXd sine_series_at_stations(const Eigen::VectorXd& A, double span_m) const;

  const SpanStations& stations() const { return stations_; }
  /// w = D G: downwash at the stations from the circulation at the stations (eqs. A.36-A.38).
  const Eigen::MatrixXd& downwash_operator() const { return downwash_; }
  /// Fourier coefficients A (eq. A.33) of a circulation sampled at the stations (exact inverse).
  Eigen::VectorXd fourier_coefficients(const Eigen::VectorXd& G_m) const;
  /// Evaluates G(theta) = 2 b sum A_m sin(m theta) (eq. A.33) at arbitrary angles.
  Eigen::VectorXd circulation_at(const Eigen::VectorXd& A, const Eigen::VectorXd& theta_rad) const;

 private:
  /// R_i = G_i - (c_i/2) c_l(a_eff(w_i)) for the first R.size() stations given G and w there; also
  /// e_i = dR_i/dw_i for the Jacobian.
  void residual(double alpha_rad, const Eigen::VectorXd& G, const Eigen::VectorXd& w, Eigen::VectorXd& R,
                Eigen::VectorXd* e) const;
  /// Full circulation from the unknowns (mirrored for a symmetric plate).
  Eigen::VectorXd expand(const Eigen::VectorXd& g) const;
  double residual_norm(const Eigen::VectorXd& R) const;
  /// The structured path's Newton step: solves (I + diag(e) D_r) delta = -R by right-preconditioned
  /// GMRES. False when the true relative residual does not reach the step tolerance.
  bool krylov_step(const Eigen::VectorXd& e, const Eigen::VectorXd& R, Eigen::VectorXd& delta) const;
  /// y -> K^-1 y on the unknowns (K = U D, symmetric positive definite, diagonal in the sine modes).
  void apply_inverse_stiffness(const Eigen::VectorXd& y, Eigen::VectorXd& out) const;

  const SectionLaw& law_;
  NewtonOptions options_;
  SpanStations stations_;
  Eigen::MatrixXd sine_;      ///< S_im = sin(m theta_i)
  Eigen::MatrixXd downwash_;  ///< D
  int unknowns_ = 0;                  ///< n, or (n + 1) / 2 for a symmetric plate
  Eigen::MatrixXd reduced_downwash_;  ///< w at the first unknowns_ stations from the unknowns
  double mean_chord_m_ = 0.0;
  bool structured_ = false;                      ///< uses_structured_path()
  Eigen::VectorXd inverse_stiffness_diagonal_;  ///< diag(K^-1) at the unknowns (structured path)
  Eigen::VectorXd sin_theta_;                   ///< sin(theta) at the unknowns (structured path)
};

}  // namespace aerobat::aero
