#include "aerobat/aero/thesis_solver.h"

#include <Eigen/QR>
#include <cmath>
#include <limits>

#include "aerobat/error.h"
#include "aerobat/io/checks.h"
#include "aerobat/math/scalar.h"

namespace aerobat::aero {

namespace {

/// The floor of |G'| in the relative residual r, in chords per station: r is defined at zero lift
/// (alpha = 0), and a circulation this small is rounding.
constexpr double kZeroLiftFloorChords = 1e-12;

SpanStations uniform_stations(const geometry::Plate& plate, int n) {
  SpanStations st;
  st.span_m = plate.span_m();
  const double s_min = plate.span_min_m();
  const double centre = s_min + 0.5 * st.span_m;
  const double ds = st.span_m / n;
  st.theta_rad.resize(n);
  st.s_m.resize(n);
  st.chord_m.resize(n);
  st.weight_m = Eigen::VectorXd::Constant(n, ds);
  for (int i = 0; i < n; ++i) {
    st.s_m[i] = s_min + (i + 0.5) * ds;                            // strip centres
    st.theta_rad[i] = std::acos(-(st.s_m[i] - centre) / (0.5 * st.span_m));  // s = s_c - (b/2) cos(theta)
    st.chord_m[i] = plate.chord_at(st.s_m[i]);
  }
  // The thesis's C_L = sum(c_i c_l,i) / sum(c_i): refer coefficients to the discrete area.
  st.area_m2 = ds * st.chord_m.sum();
  return st;
}

}  // namespace

void ThesisOptions::validate() const {
  // The largest even count made odd (the constructor below; make_sweep_request does the same) is allowed.
  io::require_count("stations", stations, geometry::kMinSolverStations, geometry::kMaxSolverStations + 1);
  io::require_count("fourier_terms", fourier_terms, 1, stations);
  io::require_within("relaxation", relaxation, 0.0, true, 1.0, false);
  io::require_within("residual_tolerance", residual_tolerance, 0.0, true, 1.0, true);
  io::require_within("marginal_tolerance", marginal_tolerance, 0.0, false, 1.0, true);
  io::require_count("max_iterations", max_iterations, 1, std::numeric_limits<long long>::max());
}

ThesisLiftingLine::ThesisLiftingLine(const geometry::Plate& plate, const SectionLaw& law, ThesisOptions options)
    : law_(law), options_(options) {
  options_.validate();
  if (options_.stations % 2 == 0) ++options_.stations;
  AEROBAT_ASSERT(options_.stations >= 3, "thesis solver needs >= 3 stations");
  AEROBAT_ASSERT(options_.fourier_terms >= 1 && options_.fourier_terms <= options_.stations,
                 "fourier_terms = " << options_.fourier_terms);
  const int n = options_.stations;
  const int N = options_.fourier_terms;
  stations_ = uniform_stations(plate, n);
  const double b = stations_.span_m;
  F_.resize(n, N);
  dF_.resize(n, N);
  for (int i = 0; i < n; ++i) {
    const double theta = stations_.theta_rad[i];
    for (int j = 0; j < N; ++j) {
      F_(i, j) = std::sin((j + 1) * theta);
      // dG/ds = (dG/dtheta) / (ds/dtheta) = 2b sum j A_j cos(j theta) / ((b/2) sin theta)  (eq. A.37).
      dF_(i, j) = 4.0 * (j + 1) * std::cos((j + 1) * theta) / std::sin(theta);
    }
  }
  fit_ = (F_.transpose() * F_).ldlt().solve(F_.transpose()) / (2.0 * b);

  // Simpson's rule over the n stations (n - 1 intervals, even): weights ds/3 [1 4 2 4 ... 4 1].
  const double ds = stations_.weight_m[0];
  Eigen::VectorXd simpson(n);
  for (int j = 0; j < n; ++j) simpson[j] = ds / 3.0 * ((j == 0 || j == n - 1) ? 1.0 : (j % 2 == 1 ? 4.0 : 2.0));
  influence_ = Eigen::MatrixXd::Zero(n, n);
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j) {
      if (j != i) influence_(i, j) = simpson[j] / (4.0 * math::kPi * (stations_.s_m[i] - stations_.s_m[j]));
    }
  }
  // Eq. A.45: the singular term j = i is replaced by the mean of its left and right neighbours' terms
  // (one side only at the ends). Expressed on the integrand f_j = (dG/ds)_j / (s_i - s_j), the j = i
  // integrand is (f_{i-1} + f_{i+1}) / 2, which carries Simpson's weight of station i.
  for (int i = 0; i < n; ++i) {
    const bool left = i > 0, right = i < n - 1;
    const double share = (left && right) ? 0.5 : 1.0;
    const double w_i = simpson[i] / (4.0 * math::kPi);
    if (left) influence_(i, i - 1) += w_i * share / (stations_.s_m[i] - stations_.s_m[i - 1]);
    if (right) influence_(i, i + 1) += w_i * share / (stations_.s_m[i] - stations_.s_m[i + 1]);
  }
}

Eigen::VectorXd ThesisLiftingLine::downwash(const Eigen::VectorXd& dG_ds) const { return influence_ * dG_ds; }

PlateSolution ThesisLiftingLine::solve(double alpha_rad, const Eigen::VectorXd* A_initial, Eigen::VectorXd* A_out) const {
  const int n = stations_.size();
  const int N = options_.fourier_terms;
  const double two_b = 2.0 * stations_.span_m;
  const double sin_a = std::sin(alpha_rad), cos_a = std::cos(alpha_rad);
  const double floor = kZeroLiftFloorChords * std::sqrt(static_cast<double>(n)) * stations_.chord_m.maxCoeff();

  Eigen::VectorXd A = Eigen::VectorXd::Zero(N);
  if (A_initial) {
    AEROBAT_ASSERT(A_initial->size() == N, "initial coefficients: " << A_initial->size() << " != " << N);
    A = *A_initial;
  } else if (options_.elliptic_start) {
    A[0] = 1.0;
  }
  Eigen::VectorXd G(n), w(n), G_consistent(n);
  // One pass of the algorithm's loop body: G, dG/ds, w, a_eff, c_l, G' from A; returns r (eq. A.40).
  auto evaluate = [&]() {
    G = two_b * (F_ * A);                        // eq. A.36
    w = downwash(dF_ * A);                      // eqs. A.37, A.44, A.45
    for (int i = 0; i < n; ++i) {
      const double a_eff = std::atan2(sin_a - w[i], cos_a);  // eq. A.42
      G_consistent[i] = 0.5 * stations_.chord_m[i] * law_.cl(a_eff);  // eq. A.43
    }
    return (G - G_consistent).norm() / std::max(G_consistent.norm(), floor);  // eqs. A.39, A.40
  };

  PlateSolution sol;
  sol.alpha_rad = alpha_rad;
  sol.stations = stations_;
  sol.status = SolveStatus::kMaxIterations;
  double r = 1.0, dr = 1.0;
  int iteration = 0;
  for (; iteration < options_.max_iterations; ++iteration) {
    const double r_previous = r;
    r = evaluate();
    dr = r - r_previous;
    if (!std::isfinite(r)) {
      sol.status = SolveStatus::kNonFinite;
      break;
    }
    if (r <= options_.residual_tolerance) {
      sol.status = SolveStatus::kConverged;
      break;
    }
    if (std::abs(dr) <= options_.marginal_tolerance) {
      sol.status = SolveStatus::kStagnated;
      break;
    }
    const Eigen::VectorXd G_desired = G + options_.relaxation * (G_consistent - G);  // relaxation
    A = fit_ * G_desired;                                                           // eq. A.41
  }
  sol.iterations = iteration;
  sol.residual = r;
  sol.G_m = G;
  sol.w = w;
  finish_solution(law_, sol);
  if (A_out) *A_out = A;
  return sol;
}

}  // namespace aerobat::aero
