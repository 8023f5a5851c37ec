// aerobat's fast lifting-line solver: Newton's method with the exact Jacobian on the collocated
// consistency equations, in the circulation at cosine-spaced stations. Derivation: docs/lifting-line.md.
#pragma once

#include <Eigen/Core>

#include "aerobat/aero/lifting_line.h"

namespace aerobat::aero {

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
  /// tolerance in (0, 1), max_iterations >= 1, max_backtracks >= 0, reuse_contraction in [0, 1].
  /// @throws InputError naming the first field outside its range and its value.
  void validate() const;
};

/// Discretised lifting line of one plate at a fixed number of stations. Construction precomputes the
/// downwash operator (O(n^3) once); each solve is a few dense LU factorisations.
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

  /// The consistency residual R_i = G_i - (c_i/2) c_l(a_eff,i) at all n stations, and its exact
  /// Jacobian dR/dG = I + diag(e) D (what solve() factorises, before the symmetric reduction).
  Eigen::VectorXd consistency_residual(double alpha_rad, const Eigen::VectorXd& G_m) const;
  Eigen::MatrixXd consistency_jacobian(double alpha_rad, const Eigen::VectorXd& G_m) const;
  /// True when the plate's chord is symmetric and solve() works in the symmetric subspace.
  bool uses_symmetry() const { return unknowns_ != stations_.size(); }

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

  const SectionLaw& law_;
  NewtonOptions options_;
  SpanStations stations_;
  Eigen::MatrixXd sine_;      ///< S_im = sin(m theta_i)
  Eigen::MatrixXd downwash_;  ///< D
  int unknowns_ = 0;                  ///< n, or (n + 1) / 2 for a symmetric plate
  Eigen::MatrixXd reduced_downwash_;  ///< w at the first unknowns_ stations from the unknowns
  double mean_chord_m_ = 0.0;
};

}  // namespace aerobat::aero
