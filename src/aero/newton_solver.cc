#include "aerobat/aero/newton_solver.h"

#include <Eigen/Cholesky>
#include <Eigen/LU>
#include <cmath>
#include <limits>

#include "aerobat/error.h"
#include "aerobat/io/checks.h"
#include "aerobat/math/scalar.h"
#include "sine_transform.h"
#include "solver_tolerances.h"

namespace aerobat::aero {

namespace {

bool all_finite(const Eigen::VectorXd& v) { return v.allFinite(); }

/// The structured path's GMRES: the Krylov dimension at most (no restart) and the relative residual
/// |J delta + R|_2 / |R|_2 a step must reach. The preconditioned operator is the identity plus a part
/// that is small on all but the first few sine modes (docs/lifting-line.md, section 3, "Large n"): before
/// the section law's peak it takes 10-11 iterations at 500-2000 unknowns; a step that needs more than
/// kKrylovDimension is solved by the dense LU instead, and so is the rest of that solve (counted).
constexpr int kKrylovDimension = 30;
/// A step this accurate leaves a linearisation error far below the Newton tolerance (1e-10 of a chord):
/// the step's own error adds at most 1e-12 |R| to the next residual.
constexpr double kKrylovTolerance = 1e-12;
/// The true residual's bound for accepting the step (the Arnoldi estimate above can drift from it by
/// rounding): 100 times the iteration's target.
constexpr double kKrylovCheckTolerance = 1e-10;

/// sin(k pi / (2 (n+1))) for k = 0..2(n+1): every sine and cosine difference of the stations
/// theta_i = i pi / (n+1) and their half sums and differences is one of these.
Eigen::VectorXd half_angle_sines(int n) {
  const int N = n + 1;
  Eigen::VectorXd t(2 * N + 1);
  for (int k = 0; k <= N; ++k) t[k] = std::sin(k * math::kPi / (2.0 * N));
  for (int k = N + 1; k <= 2 * N; ++k) t[k] = t[2 * N - k];  // sin(pi - x) = sin(x), exactly
  return t;
}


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
  // Stations are placed symmetrically about the span centre (theta_i + theta_{n-1-i} = pi), so a plate
  // whose chord is symmetric has a symmetric solution branch: G_i = G_{n-1-i}.
  bool symmetric = options_.use_symmetry;
  for (int i = 0; symmetric && i < n; ++i) {
    const double c = stations_.chord_m[i], c_mirror = stations_.chord_m[n - 1 - i];
    symmetric = std::abs(c - c_mirror) <= tolerances::kMirror * std::max(1.0, std::abs(c));
  }
  structured_ = options_.path == NewtonPath::kStructured ||
                (options_.path == NewtonPath::kAuto &&
                 n > (symmetric ? kDenseStationLimitSymmetric : kDenseStationLimit));
  sine_.resize(n, n);
  if (!structured_) {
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
  } else {
    // The same S and D in O(n^2), from t_k = sin(k pi / (2 (n+1))): sin(m theta_i) = sin(pi p / (n+1))
    // with p = i m mod 2(n+1), and D in Multhopp's closed form (docs/lifting-line.md, section 3,
    // "Large n"; 1-based i, j, N = n + 1):
    //   D_ii = N / (4 b sin theta_i),
    //   D_ij = -sin theta_j / (b N (cos theta_i - cos theta_j)^2)   for i - j odd,  0 for i - j even,
    // with (cos theta_i - cos theta_j)^2 = 4 t_{i+j}^2 t_{|i-j|}^2, free of cancellation.
    const int N = n + 1;
    const Eigen::VectorXd t = half_angle_sines(n);
    for (int m = 1; m <= n; ++m) {
      for (int i = 1, p = m; i <= n; ++i, p = p + m >= 2 * N ? p + m - 2 * N : p + m) {  // p = i m mod 2N
        sine_(i - 1, m - 1) = p <= N ? t[2 * p] : -t[2 * (p - N)];
      }
    }
    downwash_.setZero(n, n);
    for (int j = 1; j <= n; ++j) {
      const double column = -t[2 * j] / (4.0 * b * N);
      for (int i = j % 2 == 0 ? 1 : 2; i <= n; i += 2) {  // i - j odd
        const double sum = t[i + j], difference = t[std::abs(i - j)];
        downwash_(i - 1, j - 1) = column / (sum * sum * difference * difference);
      }
      downwash_(j - 1, j - 1) = N / (4.0 * b * t[2 * j]);
    }
  }
  mean_chord_m_ = stations_.area_m2 / b;

  unknowns_ = symmetric ? (n + 1) / 2 : n;
  reduced_downwash_ = downwash_.topLeftCorner(unknowns_, unknowns_);
  if (symmetric) {
    for (int k = 0; k < unknowns_; ++k) {
      if (n - 1 - k != k) reduced_downwash_.col(k) += downwash_.col(n - 1 - k).head(unknowns_);
    }
  }
  if (structured_) {
    // The preconditioner's diagonal floor: diag(K^-1) at the unknowns, K^-1 = (4b/N) S diag(1/m) S
    // (docs/lifting-line.md, section 4: K = U D = Q diag(m / 2b) Q, Q = sqrt(2/N) S).
    const int N = n + 1;
    inverse_stiffness_diagonal_.setZero(unknowns_);
    for (int m = 0; m < n; ++m) {
      inverse_stiffness_diagonal_ += (4.0 * b / (N * (m + 1.0))) * sine_.col(m).head(unknowns_).cwiseAbs2();
    }
    sin_theta_ = stations_.theta_rad.head(unknowns_).array().sin();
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
  if (!structured_) return sine_ * G_m / (stations_.span_m * (n + 1));
  Eigen::VectorXd A;
  sine_transform(G_m, A);
  return A / (stations_.span_m * (n + 1));
}

Eigen::VectorXd NewtonLiftingLine::sine_series_at_stations(const Eigen::VectorXd& A, double span_m) const {
  // Eq. A.33 at the stations, 2 b sum_m A_m sin(m theta_i) with A padded by zeros to n modes: y = S A.
  const int n = stations_.size();
  AEROBAT_ASSERT(A.size() <= n, A.size() << " modes at " << n << " stations");
  Eigen::VectorXd padded = Eigen::VectorXd::Zero(n), y;
  padded.head(A.size()) = A;
  sine_transform(padded, y);
  return 2.0 * span_m * y;
}

void NewtonLiftingLine::apply_inverse_stiffness(const Eigen::VectorXd& y, Eigen::VectorXd& out) const {
  // K^-1 = (4b/N) S diag(1/m) S on the full circulation; on the unknowns of a symmetric plate, y stands
  // for its mirror image too and the even modes vanish.
  const int n = stations_.size();
  Eigen::VectorXd modes;
  sine_transform(expand(y), modes);
  for (int m = 0; m < n; ++m) modes[m] *= 4.0 * stations_.span_m / ((n + 1) * (m + 1.0));
  Eigen::VectorXd full;
  sine_transform(modes, full);
  out = full.head(unknowns_);
}

bool NewtonLiftingLine::krylov_step(const Eigen::VectorXd& e, const Eigen::VectorXd& R,
                                    Eigen::VectorXd& delta) const {
  // Right-preconditioned GMRES (Saad and Schultz 1986, docs/references.md) on J delta = -R. With
  // J = I + M K, M = diag(e / sin theta) (docs/lifting-line.md, section 4), J K^-1 = K^-1 + M, so the
  // preconditioner P^-1 = K^-1 diag(1/p), p = M + sign(M) diag(K^-1), makes J P^-1 = (K^-1 + M) diag(1/p):
  // unit diagonal (near unit on a symmetric plate, whose reduced K^-1 has the mirror term too:
  // docs/lifting-line.md), and the identity plus a part that is small wherever |M| dominates K^-1's 2b/m.
  const int h = unknowns_;
  const Eigen::VectorXd rhs = -R;
  const double rhs_norm = rhs.norm();
  delta.setZero(h);
  if (rhs_norm == 0.0) return true;
  Eigen::VectorXd M(h), p(h);
  for (int k = 0; k < h; ++k) {
    M[k] = e[k] / sin_theta_[k];
    p[k] = M[k] + (M[k] < 0.0 ? -1.0 : 1.0) * inverse_stiffness_diagonal_[k];
  }
  const int dimension = std::min(kKrylovDimension, h);
  Eigen::MatrixXd V(h, dimension + 1);
  Eigen::MatrixXd H = Eigen::MatrixXd::Zero(dimension + 1, dimension);
  Eigen::VectorXd cs(dimension), sn(dimension), g = Eigen::VectorXd::Zero(dimension + 1);
  V.col(0) = rhs / rhs_norm;
  g[0] = rhs_norm;
  Eigen::VectorXd u, w;
  int used = 0;
  for (int j = 0; j < dimension; ++j) {
    u = V.col(j).cwiseQuotient(p);  // J P^-1 V_j = K^-1 u + M u: two sine transforms
    apply_inverse_stiffness(u, w);
    w += M.cwiseProduct(u);
    for (int i = 0; i <= j; ++i) {  // modified Gram-Schmidt
      H(i, j) = w.dot(V.col(i));
      w -= H(i, j) * V.col(i);
    }
    H(j + 1, j) = w.norm();
    const bool exhausted = !(H(j + 1, j) > 0.0);  // the Krylov space is invariant: the solve is exact
    if (!exhausted) V.col(j + 1) = w / H(j + 1, j);
    for (int i = 0; i < j; ++i) {  // the earlier Givens rotations
      const double a = H(i, j), c = H(i + 1, j);
      H(i, j) = cs[i] * a + sn[i] * c;
      H(i + 1, j) = -sn[i] * a + cs[i] * c;
    }
    const double r = std::hypot(H(j, j), H(j + 1, j));
    if (!(r > 0.0) || !std::isfinite(r)) break;
    cs[j] = H(j, j) / r;
    sn[j] = H(j + 1, j) / r;
    H(j, j) = r;
    H(j + 1, j) = 0.0;
    g[j + 1] = -sn[j] * g[j];
    g[j] = cs[j] * g[j];
    used = j + 1;
    if (std::abs(g[j + 1]) <= kKrylovTolerance * rhs_norm || exhausted) break;
  }
  if (used == 0) return false;
  const Eigen::VectorXd y = H.topLeftCorner(used, used).triangularView<Eigen::Upper>().solve(g.head(used));
  u = (V.leftCols(used) * y).cwiseQuotient(p);
  apply_inverse_stiffness(u, delta);
  // The true residual with the Jacobian the dense path factorises, I + diag(e) D_r (Multhopp's D), not
  // the Arnoldi estimate: a step that does not meet the tolerance is not taken.
  w.noalias() = reduced_downwash_ * delta;
  w = delta + e.cwiseProduct(w) - rhs;
  return all_finite(delta) && w.norm() <= kKrylovCheckTolerance * rhs_norm;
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
  const int dense = structured_ ? 0 : h;  // the structured path factorises only in a fallback
  Eigen::MatrixXd J(dense, dense);
  Eigen::PartialPivLU<Eigen::MatrixXd> lu(dense);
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
  bool krylov = structured_;  // the structured path's GMRES steps, until one fails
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
    // Past the section law's peak (some e_i < 0) J is indefinite and the sine-basis preconditioner no
    // longer clusters its spectrum: from the first such iterate on, the solve is the dense path's.
    if (krylov && e.minCoeff() < 0.0) krylov = false;
    if (krylov && !krylov_step(e, R, delta)) {
      // GMRES did not solve this step (typical past the section law's peak, where J is indefinite): the
      // rest of this solve is the dense path's, from this step on.
      ++sol.dense_fallbacks;
      krylov = false;
    }
    if (krylov) {
      factor_is_current = true;  // full Newton: the step of the current Jacobian
    } else {
      if (!have_factor) factorise();
      delta = lu.solve(-R);
    }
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
    if (krylov) ++sol.krylov_steps;
    const double previous_norm = norm;
    g.swap(g_trial);
    w.swap(w_trial);
    residual(alpha_rad, g, w, R, &e);
    norm = residual_norm(R);
    factor_is_current = false;
    if (krylov) continue;  // no factorisation to keep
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

NewtonLiftingLine::TruncatedBasis NewtonLiftingLine::truncated_basis(int terms) const {
  const int n = stations_.size();
  AEROBAT_ASSERT(terms >= 1 && terms <= n, "terms = " << terms << " must be in [1, " << n << "]");
  const double two_b = 2.0 * stations_.span_m;
  // G = G_of_A A and w = w_of_A A (eqs. A.36, A.37 with the principal-value downwash of a sine mode).
  TruncatedBasis basis;
  basis.G_of_A = two_b * sine_.leftCols(terms);
  basis.w_of_A = sine_.leftCols(terms);
  for (int m = 0; m < terms; ++m) basis.w_of_A.col(m) *= (m + 1);
  for (int i = 0; i < n; ++i) basis.w_of_A.row(i) /= std::sin(stations_.theta_rad[i]);
  return basis;
}

PlateSolution NewtonLiftingLine::solve_truncated(double alpha_rad, int terms, const Eigen::VectorXd& A_initial,
                                                 Eigen::VectorXd* A_out) const {
  return solve_truncated(alpha_rad, truncated_basis(terms), A_initial, A_out);
}

PlateSolution NewtonLiftingLine::solve_truncated(double alpha_rad, const TruncatedBasis& basis,
                                                 const Eigen::VectorXd& A_initial, Eigen::VectorXd* A_out) const {
  const int n = stations_.size();
  const int terms = static_cast<int>(basis.G_of_A.cols());
  AEROBAT_ASSERT(basis.G_of_A.rows() == n, "a basis for " << basis.G_of_A.rows() << " stations, not " << n);
  AEROBAT_ASSERT(A_initial.size() == terms, "initial coefficients: " << A_initial.size() << " != " << terms);
  const Eigen::MatrixXd& G_of_A = basis.G_of_A;
  const Eigen::MatrixXd& w_of_A = basis.w_of_A;

  PlateSolution sol;
  sol.alpha_rad = alpha_rad;
  sol.stations = stations_;
  // The iteration's arrays, sized once (each product below is the one a fresh temporary would hold).
  Eigen::VectorXd A = A_initial, R, e, R_trial, G(n), w(n), gradient(terms), delta(terms), trial(terms);
  Eigen::MatrixXd J(n, terms), H(terms, terms), damped(terms, terms);
  Eigen::LDLT<Eigen::MatrixXd> ldlt(terms);
  auto evaluate = [&](const Eigen::VectorXd& coeffs, Eigen::VectorXd& res, Eigen::VectorXd* de) {
    G.noalias() = G_of_A * coeffs;
    w.noalias() = w_of_A * coeffs;
    residual(alpha_rad, G, w, res, de);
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
    J.noalias() = G_of_A + e.asDiagonal() * w_of_A;
    gradient.noalias() = J.transpose() * R;
    // Stationarity, scale-free: the residual is (numerically) orthogonal to the Jacobian's range.
    const double scale = J.norm() * R.norm();
    if (residual_norm(R) <= options_.tolerance ||
        gradient.lpNorm<Eigen::Infinity>() <= tolerances::kStationaryGradient * scale) {
      sol.status = SolveStatus::kConverged;
      break;
    }
    if (iteration == max_iterations) break;
    H.noalias() = J.transpose() * J;
    bool accepted = false;
    for (int k = 0; k <= options_.max_backtracks; ++k) {
      damped = H;
      damped.diagonal() += damping * H.diagonal().cwiseMax(tolerances::kDiagonalFloor * H.diagonal().maxCoeff());
      ldlt.compute(damped);
      delta = ldlt.solve(-gradient);
      trial = A + delta;
      evaluate(trial, R_trial, nullptr);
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
