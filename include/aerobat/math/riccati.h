// The continuous-time algebraic Riccati equation (CARE) of the linear-quadratic regulator,
//
//   A^T P + P A - P B R^-1 B^T P + Q = 0,
//
// for the small dense case (a dozen states, a few inputs; docs/control.md, "Gain-scheduled LQR"). Part of
// the math leaf: includes only Eigen, so it reports with a status and the caller decides (control/lqr.h
// turns every status but kConverged into a NumericalError).
//
// Method (docs/references.md, "Linear-quadratic regulator (issue 17)"):
//  1. The matrix sign function of the Hamiltonian H = [A, -G; -Q, -A^T], G = B R^-1 B^T, by Newton's
//     iteration Z <- (c Z + (c Z)^-1) / 2 with Byers's determinant scaling c = |det Z|^(-1/2n), switched
//     off once the iteration is close (then it converges quadratically). If the CARE has a stabilising
//     solution P, span [I; P] is H's stable invariant subspace, so (sign(H) + I) [I; P] = 0, and P is the
//     least-squares solution of [W12; W22 + I] P = -[W11 + I; W21] (Roberts's / Byers's formulation).
//     The sign function needs no eigenvector reordering (unlike the Schur method, which needs an
//     ordered real Schur form that Eigen does not provide) and fails visibly: an eigenvalue of H on the
//     imaginary axis makes Z singular or stops its convergence.
//  2. Newton's method on the Riccati equation itself (Kleinman's iteration, in its correction form):
//     with A_c = A - G P, solve A_c^T dP + dP A_c = -Res(P) and set P += dP. From the sign function's P it
//     converges quadratically and removes the sign iteration's rounding, which grows with H's condition.
//     The Lyapunov equation is solved by Bartels and Stewart's method on the complex Schur form, O(n^3).
//  3. Acceptance: P finite, the relative residual below kRiccatiResidualTolerance, and A - G P Hurwitz
//     (every eigenvalue's real part below -kRiccatiHurwitzFloor times 1 + ||A - G P||): the stabilising
//     solution, which is the one the LQR needs. A system that is not stabilisable (or an unstable mode
//     that Q does not see) has none, and the status says so instead of returning another root.
#pragma once

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <complex>
#include <limits>

namespace aerobat::math {

enum class RiccatiStatus {
  kConverged,              ///< the stabilising solution, to kRiccatiResidualTolerance
  kInvalidInput,           ///< dimensions disagree, or R is not symmetric positive definite
  kSignNotConverged,       ///< the sign iteration met neither its tolerance nor stagnated (H near-singular)
  kNonFinite,              ///< a non-finite number appeared (a singular iterate, an overflow)
  kResidualTooLarge,       ///< the refined P still leaves a residual above the tolerance
  kNoStabilisingSolution,  ///< a P was found but A - B K is not Hurwitz: no stabilising solution
};

inline const char* to_string(RiccatiStatus status) {
  switch (status) {
    case RiccatiStatus::kConverged: return "converged";
    case RiccatiStatus::kInvalidInput: return "invalid input";
    case RiccatiStatus::kSignNotConverged: return "sign iteration did not converge";
    case RiccatiStatus::kNonFinite: return "non-finite iterate";
    case RiccatiStatus::kResidualTooLarge: return "residual above tolerance";
    case RiccatiStatus::kNoStabilisingSolution: return "no stabilising solution (A - B K not Hurwitz)";
  }
  return "unknown";
}

/// The sign iteration's convergence: ||Z_k+1 - Z_k||_1 <= this times ||Z_k+1||_1. Rounding in the
/// inverse is ~cond(Z) eps, so the iteration stagnates near 1e-12 for a well-conditioned H; the
/// Newton refinement does the rest, so the sign function need not go further.
constexpr double kRiccatiSignTolerance = 1e-10;
/// ... and the relative change below which determinant scaling is switched off (Byers's advice: near
/// convergence the scaling only perturbs the quadratic convergence).
constexpr double kRiccatiSignUnscaledBelow = 1e-2;
constexpr int kRiccatiSignMaxIterations = 100;
/// Newton (Kleinman) refinements at most; from the sign function's answer two or three suffice.
constexpr int kRiccatiNewtonMaxIterations = 20;
/// The accepted relative residual ||Res||_F / (||Q||_F + 2 ||A^T P||_F + ||P G P||_F): the size of the
/// equation's terms, so the tolerance does not depend on the units of the state. A few hundred eps
/// times the Lyapunov operator's condition at the Nexus's 14 states; 1e-9 leaves a margin.
constexpr double kRiccatiResidualTolerance = 1e-9;
/// A - G P is Hurwitz when max Re(lambda) < -kRiccatiHurwitzFloor (1 + ||A - G P||_F): an eigenvalue
/// closer to the imaginary axis than rounding can resolve is not counted as stable.
constexpr double kRiccatiHurwitzFloor = 1e-10;

struct RiccatiSolution {
  RiccatiStatus status = RiccatiStatus::kInvalidInput;
  Eigen::MatrixXd P;          ///< the stabilising solution (symmetric) when converged
  double residual = std::numeric_limits<double>::infinity();  ///< relative, as kRiccatiResidualTolerance
  double spectral_abscissa = std::numeric_limits<double>::infinity();  ///< max Re eig(A - G P) [1/s]
  int sign_iterations = 0;
  int newton_iterations = 0;
  bool converged() const { return status == RiccatiStatus::kConverged; }
};

namespace detail {

/// The relative residual of P (as kRiccatiResidualTolerance) and the residual matrix itself.
inline double riccati_residual(const Eigen::MatrixXd& A, const Eigen::MatrixXd& G, const Eigen::MatrixXd& Q,
                               const Eigen::MatrixXd& P, Eigen::MatrixXd* residual) {
  const Eigen::MatrixXd AtP = A.transpose() * P;
  const Eigen::MatrixXd PGP = P * G * P;
  *residual = AtP + AtP.transpose() - PGP + Q;
  const double scale = Q.norm() + 2.0 * AtP.norm() + PGP.norm();
  return scale > 0.0 ? residual->norm() / scale : residual->norm();
}

/// X solving Ac^T X + X Ac = -C (C symmetric), by Bartels and Stewart's method on the complex Schur form
/// Ac = U T U^* (T upper triangular): with Y = U^* X U and C' = U^* C U the equation is
/// T^* Y + Y T = -C', whose entries follow in row-major order,
///   (conj(T_ii) + T_jj) Y_ij = -C'_ij - sum_{k<i} conj(T_ki) Y_kj - sum_{k<j} Y_ik T_kj,
/// O(n^3) (the n^2 x n^2 Kronecker system it replaces cost O(n^6)). conj(l_i) + l_j vanishes only for
/// eigenvalues mirrored across the imaginary axis, never for a Hurwitz Ac; the division then gives a
/// non-finite X, which the caller's finiteness check rejects.
inline Eigen::MatrixXd solve_lyapunov(const Eigen::MatrixXd& Ac, const Eigen::MatrixXd& C) {
  const Eigen::Index n = Ac.rows();
  const Eigen::ComplexSchur<Eigen::MatrixXd> schur(Ac);
  const Eigen::MatrixXcd& T = schur.matrixT();
  const Eigen::MatrixXcd& U = schur.matrixU();
  const Eigen::MatrixXcd Cp = U.adjoint() * C * U;
  Eigen::MatrixXcd Y(n, n);
  for (Eigen::Index i = 0; i < n; ++i) {
    for (Eigen::Index j = 0; j < n; ++j) {
      std::complex<double> rhs = -Cp(i, j);
      for (Eigen::Index k = 0; k < i; ++k) rhs -= std::conj(T(k, i)) * Y(k, j);
      for (Eigen::Index k = 0; k < j; ++k) rhs -= Y(i, k) * T(k, j);
      Y(i, j) = rhs / (std::conj(T(i, i)) + T(j, j));
    }
  }
  const Eigen::MatrixXd X = (U * Y * U.adjoint()).real();
  return 0.5 * (X + X.transpose());
}

}  // namespace detail

/// The stabilising solution of A^T P + P A - P B R^-1 B^T P + Q = 0 (A n x n, B n x m, Q n x n symmetric
/// positive semi-definite, R m x m symmetric positive definite), by the method of the header comment.
/// Never throws; the status says what happened, and P is meaningful only when converged().
inline RiccatiSolution solve_care(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, const Eigen::MatrixXd& Q,
                                  const Eigen::MatrixXd& R) {
  RiccatiSolution out;
  const Eigen::Index n = A.rows(), m = B.cols();
  if (A.cols() != n || B.rows() != n || Q.rows() != n || Q.cols() != n || R.rows() != m || R.cols() != m || n == 0) {
    return out;
  }
  if (!A.allFinite() || !B.allFinite() || !Q.allFinite() || !R.allFinite()) return out;
  if ((R - R.transpose()).norm() > 1e-14 * R.norm() || (Q - Q.transpose()).norm() > 1e-14 * Q.norm()) return out;
  const Eigen::LLT<Eigen::MatrixXd> R_chol(R);
  if (R_chol.info() != Eigen::Success) return out;
  Eigen::MatrixXd G = B * R_chol.solve(B.transpose());
  G = 0.5 * (G + G.transpose());

  // 1. Sign function of the Hamiltonian.
  const Eigen::Index N = 2 * n;
  Eigen::MatrixXd Z(N, N);
  Z << A, -G, -Q, -A.transpose();
  bool scaled = true, sign_converged = false;
  double previous_change = std::numeric_limits<double>::infinity();
  for (int k = 0; k < kRiccatiSignMaxIterations; ++k) {
    out.sign_iterations = k + 1;
    const Eigen::PartialPivLU<Eigen::MatrixXd> lu(Z);
    const Eigen::MatrixXd Zi = lu.inverse();
    if (!Zi.allFinite()) {
      out.status = RiccatiStatus::kNonFinite;
      return out;
    }
    double c = 1.0;
    if (scaled) {
      double log_det = 0.0;
      for (Eigen::Index i = 0; i < N; ++i) log_det += std::log(std::abs(lu.matrixLU()(i, i)));
      c = std::exp(-log_det / static_cast<double>(N));
      if (!std::isfinite(c) || !(c > 0.0)) {
        out.status = RiccatiStatus::kNonFinite;
        return out;
      }
    }
    const Eigen::MatrixXd next = 0.5 * (c * Z + Zi / c);
    const double change = (next - Z).lpNorm<1>() / std::max(next.lpNorm<1>(), std::numeric_limits<double>::min());
    Z = next;
    if (!Z.allFinite()) {
      out.status = RiccatiStatus::kNonFinite;
      return out;
    }
    if (change < kRiccatiSignUnscaledBelow) scaled = false;
    // Converged, or stagnated at rounding level after the quadratic phase (the change stopped falling).
    if (change <= kRiccatiSignTolerance || (!scaled && change < 1e-6 && change >= previous_change)) {
      sign_converged = true;
      break;
    }
    if (!scaled) previous_change = change;
  }
  if (!sign_converged) {
    out.status = RiccatiStatus::kSignNotConverged;
    return out;
  }
  const Eigen::MatrixXd I = Eigen::MatrixXd::Identity(n, n);
  Eigen::MatrixXd lhs(N, n), rhs(N, n);
  lhs << Z.topRightCorner(n, n), Z.bottomRightCorner(n, n) + I;
  rhs << -(Z.topLeftCorner(n, n) + I), -Z.bottomLeftCorner(n, n);
  Eigen::MatrixXd P = lhs.colPivHouseholderQr().solve(rhs);
  P = 0.5 * (P + P.transpose());
  if (!P.allFinite()) {
    out.status = RiccatiStatus::kNonFinite;
    return out;
  }

  // 2. Newton (Kleinman) refinement.
  Eigen::MatrixXd residual;
  double res = detail::riccati_residual(A, G, Q, P, &residual);
  for (int k = 0; k < kRiccatiNewtonMaxIterations && res > 0.0; ++k) {
    const Eigen::MatrixXd Ac = A - G * P;
    const Eigen::MatrixXd candidate = P + detail::solve_lyapunov(Ac, residual);
    Eigen::MatrixXd candidate_residual;
    const double candidate_res = candidate.allFinite() ? detail::riccati_residual(A, G, Q, candidate, &candidate_residual)
                                                       : std::numeric_limits<double>::infinity();
    if (!(candidate_res < res)) break;  // at rounding level: no further improvement
    out.newton_iterations = k + 1;
    P = candidate;
    residual = candidate_residual;
    res = candidate_res;
  }
  out.P = P;
  out.residual = res;

  // 3. Acceptance.
  const Eigen::MatrixXd Ac = A - G * P;
  out.spectral_abscissa = Ac.eigenvalues().real().maxCoeff();
  if (!std::isfinite(out.spectral_abscissa) || !std::isfinite(res)) {
    out.status = RiccatiStatus::kNonFinite;
  } else if (!(out.spectral_abscissa < -kRiccatiHurwitzFloor * (1.0 + Ac.norm()))) {
    out.status = RiccatiStatus::kNoStabilisingSolution;
  } else if (!(res <= kRiccatiResidualTolerance)) {
    out.status = RiccatiStatus::kResidualTooLarge;
  } else {
    out.status = RiccatiStatus::kConverged;
  }
  return out;
}

}  // namespace aerobat::math
