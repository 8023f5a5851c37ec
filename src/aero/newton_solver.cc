#include "aerobat/aero/newton_solver.h"

#include <Eigen/Cholesky>
#include <Eigen/LU>
#include <cmath>
#include <limits>

#include "aerobat/error.h"
#include "aerobat/io/checks.h"
#include "solver_tolerances.h"

namespace aerobat::aero {

namespace {

bool all_finite(const Eigen::VectorXd& v) { return v.allFinite(); }


}  // namespace

void NewtonOptions::validate() const {
  io::require_within("tolerance", tolerance, 0.0, true, 1.0, true);
  io::require_count("max_iterations", max_iterations, 1, std::numeric_limits<long long>::max());
  io::require_count("max_backtracks", max_backtracks, 0, std::numeric_limits<long long>::max());
  io::require_within("reuse_contraction", reuse_contraction, 0.0, false, 1.0, false);
}

NewtonLiftingLine::NewtonLiftingLine(const geometry::Plate& plate, int stations, const SectionLaw& law,
                                     NewtonOptions options)
    : law_(law), options_(options), stations_(cosine_stations(plate, stations)) {
  options_.validate();
  const int n = stations;
  const double b = stations_.span_m;
  sine_.resize(n, n);
  for (int i = 0; i < n; ++i) {
    for (int m = 0; m < n; ++m) sine_(i, m) = std::sin((m + 1) * stations_.theta_rad[i]);
  }
  // Eq. A.33 at the stations: G = 2 b S A. S is the (symmetric) DST-I matrix with S S = (n+1)/2 I,
  // so A = S G / (b (n+1)) exactly. The downwash of eq. A.38 for a sine series is
  // w(theta) = sum m A_m sin(m theta) / sin(theta) (the classical principal-value result), hence
  // D = diag(1 / sin theta) S diag(m) S / (b (n+1)).
  Eigen::MatrixXd scaled = sine_;
  for (int m = 0; m < n; ++m) scaled.col(m) *= (m + 1);
  downwash_ = scaled * sine_ / (b * (n + 1));
  for (int i = 0; i < n; ++i) downwash_.row(i) /= std::sin(stations_.theta_rad[i]);
  mean_chord_m_ = stations_.area_m2 / b;

  // Stations are placed symmetrically about the span centre (theta_i + theta_{n-1-i} = pi), so a plate
  // whose chord is symmetric has a symmetric solution branch: G_i = G_{n-1-i}.
  bool symmetric = options_.use_symmetry;
  for (int i = 0; symmetric && i < n; ++i) {
    const double c = stations_.chord_m[i], c_mirror = stations_.chord_m[n - 1 - i];
    symmetric = std::abs(c - c_mirror) <= tolerances::kMirror * std::max(1.0, std::abs(c));
  }
  unknowns_ = symmetric ? (n + 1) / 2 : n;
  reduced_downwash_ = downwash_.topLeftCorner(unknowns_, unknowns_);
  if (symmetric) {
    for (int k = 0; k < unknowns_; ++k) {
      if (n - 1 - k != k) reduced_downwash_.col(k) += downwash_.col(n - 1 - k).head(unknowns_);
    }
  }
}

Eigen::VectorXd NewtonLiftingLine::expand(const Eigen::VectorXd& g) const {
  const int n = stations_.size();
  if (unknowns_ == n) return g;
  Eigen::VectorXd G(n);
  for (int k = 0; k < unknowns_; ++k) G[k] = G[n - 1 - k] = g[k];
  return G;
}

Eigen::VectorXd NewtonLiftingLine::fourier_coefficients(const Eigen::VectorXd& G_m) const {
  const int n = stations_.size();
  return sine_ * G_m / (stations_.span_m * (n + 1));
}

Eigen::VectorXd NewtonLiftingLine::circulation_at(const Eigen::VectorXd& A, const Eigen::VectorXd& theta) const {
  Eigen::VectorXd G = Eigen::VectorXd::Zero(theta.size());
  for (int i = 0; i < theta.size(); ++i) {
    for (int m = 0; m < A.size(); ++m) G[i] += A[m] * std::sin((m + 1) * theta[i]);
  }
  return 2.0 * stations_.span_m * G;
}

void NewtonLiftingLine::residual(double alpha_rad, const Eigen::VectorXd& G, const Eigen::VectorXd& w,
                                 Eigen::VectorXd& R, Eigen::VectorXd* e) const {
  const int n = static_cast<int>(w.size());
  const double sin_a = std::sin(alpha_rad);
  const double cos_a = std::cos(alpha_rad);
  R.resize(n);
  if (e) e->resize(n);
  for (int i = 0; i < n; ++i) {
    const double normal = sin_a - w[i];  // eq. A.42: tan(a_eff) = (sin a - w) / cos a
    const double half_chord = 0.5 * stations_.chord_m[i];
    double cl = 0.0, dcl = 0.0;
    law_.cl_and_slope(normal, cos_a, &cl, &dcl);
    R[i] = G[i] - half_chord * cl;  // eq. A.43
    if (e) {
      // dR_i/dw_i = -(c_i/2) c_l'(a_eff) d(a_eff)/dw, with d(a_eff)/dw = -cos a / (normal^2 + cos^2 a).
      (*e)[i] = half_chord * dcl * cos_a / (normal * normal + cos_a * cos_a);
    }
  }
}

Eigen::VectorXd NewtonLiftingLine::consistency_residual(double alpha_rad, const Eigen::VectorXd& G_m) const {
  Eigen::VectorXd R;
  residual(alpha_rad, G_m, downwash_ * G_m, R, nullptr);
  return R;
}

Eigen::MatrixXd NewtonLiftingLine::consistency_jacobian(double alpha_rad, const Eigen::VectorXd& G_m) const {
  Eigen::VectorXd R, e;
  residual(alpha_rad, G_m, downwash_ * G_m, R, &e);
  Eigen::MatrixXd J = e.asDiagonal() * downwash_;
  J.diagonal().array() += 1.0;
  return J;
}

double NewtonLiftingLine::residual_norm(const Eigen::VectorXd& R) const {
  return R.lpNorm<Eigen::Infinity>() / mean_chord_m_;
}

PlateSolution NewtonLiftingLine::solve(double alpha_rad, const Eigen::VectorXd& G_initial) const {
  const int n = stations_.size();
  AEROBAT_ASSERT(G_initial.size() == n, "initial circulation has " << G_initial.size() << " entries, need " << n);
  const int h = unknowns_;
  PlateSolution sol;
  sol.alpha_rad = alpha_rad;
  sol.stations = stations_;

  Eigen::VectorXd g = G_initial.head(h);
  Eigen::VectorXd w = reduced_downwash_ * g;
  Eigen::VectorXd R, e, delta, g_trial, w_trial, R_trial;
  residual(alpha_rad, g, w, R, &e);
  double norm = residual_norm(R);
  Eigen::MatrixXd J(h, h);
  Eigen::PartialPivLU<Eigen::MatrixXd> lu(h);
  bool have_factor = false;  // lu holds a Jacobian (possibly from an earlier iterate)
  bool factor_is_current = false;
  auto factorise = [&]() {
    // Exact Jacobian of the (reduced) consistency equations: J = I + diag(e) D.
    J.noalias() = e.asDiagonal() * reduced_downwash_;
    J.diagonal().array() += 1.0;
    lu.compute(J);
    have_factor = factor_is_current = true;
  };

  sol.status = SolveStatus::kMaxIterations;
  int iteration = 0;
  while (true) {
    if (!all_finite(R)) {
      sol.status = SolveStatus::kNonFinite;
      break;
    }
    if (norm <= options_.tolerance) {
      sol.status = SolveStatus::kConverged;
      break;
    }
    if (iteration == options_.max_iterations) break;
    if (!have_factor) factorise();
    delta = lu.solve(-R);
    const double merit = R.squaredNorm();
    double step = 1.0;
    bool accepted = false;
    if (all_finite(delta)) {
      for (int k = 0; k <= options_.max_backtracks; ++k, step *= 0.5) {
        g_trial = g + step * delta;
        w_trial.noalias() = reduced_downwash_ * g_trial;
        residual(alpha_rad, g_trial, w_trial, R_trial, nullptr);
        if (all_finite(R_trial) && R_trial.squaredNorm() <= (1.0 - 2.0 * tolerances::kArmijo * step) * merit) {
          accepted = true;
          break;
        }
      }
    }
    if (!accepted) {
      if (!factor_is_current) {  // a stale Jacobian's direction: refactorise here and try again
        factorise();
        continue;
      }
      sol.status = SolveStatus::kLineSearchFailed;
      break;
    }
    ++iteration;
    const double previous_norm = norm;
    g.swap(g_trial);
    w.swap(w_trial);
    residual(alpha_rad, g, w, R, &e);
    norm = residual_norm(R);
    factor_is_current = false;
    // Simplified Newton: keep the factorisation while it contracts fast enough.
    if (!(norm <= options_.reuse_contraction * previous_norm)) have_factor = false;
  }
  sol.iterations = iteration;
  sol.residual = norm;
  sol.G_m = expand(g);
  sol.w = downwash_ * sol.G_m;
  finish_solution(law_, sol);
  return sol;
}

PlateSolution NewtonLiftingLine::solve_truncated(double alpha_rad, int terms, const Eigen::VectorXd& A_initial,
                                                 Eigen::VectorXd* A_out) const {
  const int n = stations_.size();
  AEROBAT_ASSERT(terms >= 1 && terms <= n, "terms = " << terms << " must be in [1, " << n << "]");
  AEROBAT_ASSERT(A_initial.size() == terms, "initial coefficients: " << A_initial.size() << " != " << terms);
  const double two_b = 2.0 * stations_.span_m;
  // G = G_of_A A and w = w_of_A A (eqs. A.36, A.37 with the principal-value downwash of a sine mode).
  const Eigen::MatrixXd G_of_A = two_b * sine_.leftCols(terms);
  Eigen::MatrixXd w_of_A = sine_.leftCols(terms);
  for (int m = 0; m < terms; ++m) w_of_A.col(m) *= (m + 1);
  for (int i = 0; i < n; ++i) w_of_A.row(i) /= std::sin(stations_.theta_rad[i]);

  PlateSolution sol;
  sol.alpha_rad = alpha_rad;
  sol.stations = stations_;
  Eigen::VectorXd A = A_initial, R, e, R_trial;
  auto evaluate = [&](const Eigen::VectorXd& coeffs, Eigen::VectorXd& res, Eigen::VectorXd* de) {
    residual(alpha_rad, G_of_A * coeffs, w_of_A * coeffs, res, de);
  };
  evaluate(A, R, &e);
  double damping = tolerances::kInitialDamping;
  sol.status = SolveStatus::kMaxIterations;
  int iteration = 0;
  const int max_iterations = 10 * options_.max_iterations;
  for (;; ++iteration) {
    if (!all_finite(R)) {
      sol.status = SolveStatus::kNonFinite;
      break;
    }
    const Eigen::MatrixXd J = G_of_A + e.asDiagonal() * w_of_A;
    const Eigen::VectorXd gradient = J.transpose() * R;
    // Stationarity, scale-free: the residual is (numerically) orthogonal to the Jacobian's range.
    const double scale = J.norm() * R.norm();
    if (residual_norm(R) <= options_.tolerance ||
        gradient.lpNorm<Eigen::Infinity>() <= tolerances::kStationaryGradient * scale) {
      sol.status = SolveStatus::kConverged;
      break;
    }
    if (iteration == max_iterations) break;
    const Eigen::MatrixXd H = J.transpose() * J;
    bool accepted = false;
    for (int k = 0; k <= options_.max_backtracks; ++k) {
      Eigen::MatrixXd damped = H;
      damped.diagonal() += damping * H.diagonal().cwiseMax(tolerances::kDiagonalFloor * H.diagonal().maxCoeff());
      const Eigen::VectorXd delta = damped.ldlt().solve(-gradient);
      evaluate(A + delta, R_trial, nullptr);
      if (all_finite(R_trial) && R_trial.squaredNorm() < R.squaredNorm()) {
        A += delta;
        damping = std::max(damping / 3.0, tolerances::kMinDamping);
        accepted = true;
        break;
      }
      damping *= 4.0;
    }
    if (!accepted) {
      // No decrease even at the largest damping (a tiny gradient step): stationary to working precision
      // if the gradient is small, a failure otherwise.
      sol.status = gradient.lpNorm<Eigen::Infinity>() <= tolerances::kStalledStationaryGradient * scale
                    ? SolveStatus::kConverged
                                                                      : SolveStatus::kLineSearchFailed;
      break;
    }
    evaluate(A, R, &e);
  }
  sol.iterations = iteration;
  sol.residual = residual_norm(R);
  sol.G_m = G_of_A * A;
  sol.w = w_of_A * A;
  finish_solution(law_, sol);
  if (A_out) *A_out = A;
  return sol;
}

}  // namespace aerobat::aero
