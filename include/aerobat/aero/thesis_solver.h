// Algorithm A.1 of the thesis, as written: Fourier sine series with N terms fitted by least squares to
// uniformly spaced stations, Simpson's-rule downwash with the singular neighbours averaged, relaxation
// toward the consistent circulation, and the thesis's stopping rule. Kept to reproduce and compare the
// thesis's behaviour ("196 iterations to 0.3 % at 10 deg"); aerobat's own solver is newton_solver.h.
// Our reading of the ambiguous parts is documented in docs/lifting-line.md, section "Algorithm A.1".
#pragma once

#include <Eigen/Core>

#include "aerobat/aero/lifting_line.h"

namespace aerobat::aero {

struct ThesisOptions {
  int stations = 81;         ///< n uniform stations at strip centres; Simpson's rule needs n odd (even n -> n + 1)
  int fourier_terms = 5;     ///< N (eq. A.33)
  double relaxation = 0.05;  ///< k_d of G_d = G + k_d (G' - G); the thesis gives no value
  double residual_tolerance = 1e-4;  ///< stop when r < 0.01 %   (r of eq. A.40, relative: |F A - G'| / |G'|)
  double marginal_tolerance = 1e-4;  ///< or when |dr| < 0.01 % (the text; the listing says 0.1 %)
  int max_iterations = 20000;
  bool elliptic_start = true;  ///< A_1 = 1, others 0 (the thesis's start); false: start from all zeros
  /// stations in [kMinSolverStations, kMaxSolverStations + 1] (geometry/planform.h; the largest even count
  /// made odd), fourier_terms in
  /// [1, stations], relaxation in (0, 1], residual_tolerance in (0, 1), marginal_tolerance in [0, 1) (0: the
  /// marginal-gain rule off), max_iterations >= 1.
  /// @throws InputError naming the first field outside its range and its value.
  void validate() const;
};

class ThesisLiftingLine {
 public:
  /// The plate and law must outlive this object.
  /// @throws InputError if the options are out of range (ThesisOptions::validate).
  ThesisLiftingLine(const geometry::Plate& plate, const SectionLaw& law, ThesisOptions options = {});

  /// Runs algorithm A.1 at one angle. The status distinguishes the residual rule (kConverged) from the
  /// marginal-gain rule (kStagnated); `residual` is the final r. A_initial (size N) overrides the start.
  PlateSolution solve(double alpha_rad, const Eigen::VectorXd* A_initial = nullptr,
                      Eigen::VectorXd* A_out = nullptr) const;

  const SpanStations& stations() const { return stations_; }
  const ThesisOptions& options() const { return options_; }

 private:
  /// Downwash (eq. A.44/A.45) at every station from dG/ds at every station.
  Eigen::VectorXd downwash(const Eigen::VectorXd& dG_ds) const;

  const SectionLaw& law_;
  ThesisOptions options_;
  SpanStations stations_;
  Eigen::MatrixXd F_;          ///< F_ij = sin(j theta_i) (eq. A.39)
  Eigen::MatrixXd dF_;         ///< dG/ds = dF_ A: 4 j cos(j theta_i) / sin(theta_i) (eq. A.37)
  Eigen::MatrixXd fit_;        ///< (F^T F)^-1 F^T / (2b) (eq. A.41)
  Eigen::MatrixXd influence_;  ///< Simpson weights / (4 pi (s_i - s_j)), singular terms averaged (eq. A.45)
};

}  // namespace aerobat::aero
