#include "aerobat/control/lookup.h"

#include "aerobat/math/taylor.h"

#include <ceres/jet.h>  // second-order derivatives (math/scalar.h only declares Jet)

#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <cstring>

#include "aerobat/control/optimal_lookup.h"
#include "lookup_taylor.h"
#include "aerobat/error.h"

namespace aerobat::control {

namespace {

// The look-up rules' tolerances (docs/control.md). Each is relative to the scale in its comment.
/// The pitch and roll brackets stop this fraction short of +-pi/2, where tan and the force balance's
/// Jacobian diverge.
constexpr double kBracketInset = 1e-9;
/// A bracketed Newton step shorter than this [rad] has converged (a few ulps of an angle of order 1).
constexpr double kAngleStepConverged_rad = 1e-15;
/// A scalar force-balance residual below this times (1 + |F|) [N] has converged ...
constexpr double kResidualConverged = 1e-13;
/// ... and one below this times (1 + |F|) is accepted as a solution at the end.
constexpr double kResidualAccepted = 1e-10;
/// The velocity frame of the coordinated rule needs |u x F| / |u| above this times (1 + |F|) [N].
constexpr double kMinCrossForce = 1e-9;
/// A body y axis shorter than this after projection is degenerate (it lay along x).
constexpr double kDegenerateAxis = 1e-9;
/// The beta-coordinated rule's first guess of alpha stays inside (phi 1e-6, phi (1 - 1e-12)).
constexpr double kAlphaGuessLowFraction = 1e-6, kAlphaGuessHighInset = 1e-12;
/// The Newton solve's thrust may be this far below zero [N] (rounding) and still count as a solution.
constexpr double kThrustSlack_N = 1e-9;

using J1 = ceres::Jet<double, 1>;
using J2 = math::Taylor2;  // second-order Taylor arithmetic in time

J2 taylor(double a, double d1, double d2) { return {a, d1, d2}; }

using detail::taylor;  // the request's vectors in Taylor2 (lookup_taylor.h)
using detail::unpack;  // and the solution back


template <typename S>
Mat3<S> rot_x(const S& a) {
  using std::cos;
  using std::sin;
  Mat3<S> R;
  R << S(1), S(0), S(0), S(0), cos(a), -sin(a), S(0), sin(a), cos(a);
  return R;
}
template <typename S>
Mat3<S> rot_y(const S& a) {
  using std::cos;
  using std::sin;
  Mat3<S> R;
  R << cos(a), S(0), sin(a), S(0), S(1), S(0), -sin(a), S(0), cos(a);
  return R;
}
template <typename S>
Mat3<S> rot_z(const S& a) {
  using std::cos;
  using std::sin;
  Mat3<S> R;
  R << cos(a), -sin(a), S(0), sin(a), cos(a), S(0), S(0), S(0), S(1);
  return R;
}

/// sin(a) and cos(a) together: the same values as the scalar type's own sin and cos (taylor.h for
/// Taylor2), with one std::sin and one std::cos of the value instead of one of each per entry of a
/// rotation matrix.
template <typename S>
struct SinCos {
  S s, c;
};
SinCos<double> sin_cos(double a) { return {std::sin(a), std::cos(a)}; }
template <int N>
SinCos<ceres::Jet<double, N>> sin_cos(const ceres::Jet<double, N>& a) {
  const double s = std::sin(a.a), c = std::cos(a.a);
  return {ceres::Jet<double, N>(s, c * a.v), ceres::Jet<double, N>(c, -s * a.v)};
}
/// The Taylor2 sin and cos of a from those of its value.
SinCos<J2> sin_cos(const J2& a, const SinCos<double>& of_value) {
  const double s = of_value.s, c = of_value.c;
  return {chain(a, s, c, -s), chain(a, c, -s, -c)};
}
SinCos<J2> sin_cos(const J2& a) { return sin_cos(a, sin_cos(a.v)); }

/// The bits of x and y are the same (x == y would also equate -0 and +0, whose sines differ).
bool same_bits(double x, double y) { return std::memcmp(&x, &y, sizeof x) == 0; }

/// rot_y from the sine and cosine.
template <typename S>
Mat3<S> rot_y(const SinCos<S>& a) {
  Mat3<S> R;
  R << a.c, S(0), a.s, S(0), S(1), S(0), -a.s, S(0), a.c;
  return R;
}

// --- Coordinated ---------------------------------------------------------------------------------

/// The velocity frame R_v = [x_v y_v z_v] (x_v = u / |u|, y_v along x_v x f) and the speed V = |u|: the
/// part of the coordinated construction that does not depend on alpha, built once per look-up.
template <typename S>
struct VelocityFrame {
  Mat3<S> R_v;
  S V;
};

template <typename S>
VelocityFrame<S> velocity_frame(const Vec3<S>& f, const Vec3<S>& u) {
  VelocityFrame<S> frame;
  frame.V = u.norm();
  const Vec3<S> x_v = u / frame.V;
  const Vec3<S> c = x_v.cross(f);
  const Vec3<S> y_v = c / c.norm();
  const Vec3<S> z_v = x_v.cross(y_v);
  frame.R_v << x_v, y_v, z_v;
  return frame;
}

/// The coordinated construction at angle of attack alpha: R_d, T and the residual of the body-z
/// equation, F_bh(w, T) - f . z_b (eq. 5.1 and the lift balance).
template <typename S>
S coordinated_at(const VelocityFrame<S>& frame, const Vec3<S>& f, const S& alpha, const ForceModel& m, Mat3<S>* R_out,
                 S* T_out) {
  const SinCos<S> a = sin_cos(alpha);
  const Mat3<S> R = frame.R_v * rot_y(a);
  const Vec3<S> x_b = R.col(0), z_b = R.col(2);
  const Vec3<S> w(frame.V * a.c, S(0), frame.V * a.s);
  const S T = m.thrust_for_x_force(w, f.dot(x_b));  // |f| cos(phi - alpha) without profile drag
  if (R_out) *R_out = R;
  if (T_out) *T_out = T;
  return m.force(w, T).z() - f.dot(z_b);
}

/// The identity-frame construction of thesis sec. 5.3 at angle alpha: R_d = R_y(alpha) (R_v = I), T = f . x_b,
/// and the residual of the body-z equation at the body velocity R_d^T u.
template <typename S>
S identity_frame_at(const Vec3<S>& f, const Vec3<S>& u, const S& alpha, const ForceModel& m, Mat3<S>* R_out, S* T_out) {
  const SinCos<S> a = sin_cos(alpha);
  const Mat3<S> R = rot_y(a);
  const Vec3<S> x_b = R.col(0), z_b = R.col(2);
  const Vec3<S> w(R.transpose() * u);
  const S T = m.thrust_for_x_force(w, f.dot(x_b));
  if (R_out) *R_out = R;
  if (T_out) *T_out = T;
  return m.force(w, T).z() - f.dot(z_b);
}

// --- Beta-coordinated ----------------------------------------------------------------------------

/// beta is the heading of the body y axis (thesis ch. 6), so the 3-1-2 sequence's yaw is beta - 90 deg.
template <typename S>
S yaw_of(const S& beta) {
  return beta - S(math::kHalfPi);
}

/// R_z(yaw) R_x(phi) R_y(theta) (3-1-2) from the sines and cosines, with the two matrix products written
/// out. Every entry of each product has at most two non-zero terms, and the factors are kept in the
/// order of the full product, so this is the same value as rot_z * rot_x * rot_y (the dropped terms are
/// products with exact zeros) at a fraction of the cost.
template <typename S>
Mat3<S> rot_zxy(const SinCos<S>& z, const SinCos<S>& x, const SinCos<S>& y) {
  const S nsz = -z.s, nsx = -x.s, nsy = -y.s;
  // A = R_z R_x, row by row (its last row is [0, sin, cos]).
  const S a01 = nsz * x.c, a02 = nsz * nsx;
  const S a11 = z.c * x.c, a12 = z.c * nsx;
  Mat3<S> R;
  R(0, 0) = z.c * y.c + a02 * nsy;
  R(0, 1) = a01;
  R(0, 2) = z.c * y.s + a02 * y.c;
  R(1, 0) = z.s * y.c + a12 * nsy;
  R(1, 1) = a11;
  R(1, 2) = z.s * y.s + a12 * y.c;
  R(2, 0) = x.c * nsy;
  R(2, 1) = x.s;
  R(2, 2) = x.c * y.c;
  return R;
}

/// A x for a matrix of plain numbers and a Taylor2 vector: each product scales value and derivatives
/// alike (a third of the work of promoting A to Taylor2).
Vec3<J2> constant_times(const Eigen::Matrix3d& A, const Vec3<J2>& x) {
  Vec3<J2> y;
  for (int i = 0; i < 3; ++i) {
    y[i] = J2(A(i, 0) * x[0].v + A(i, 1) * x[1].v + A(i, 2) * x[2].v,
              A(i, 0) * x[0].d1 + A(i, 1) * x[1].d1 + A(i, 2) * x[2].d1,
              A(i, 0) * x[0].d2 + A(i, 1) * x[1].d2 + A(i, 2) * x[2].d2);
  }
  return y;
}

/// The residual of the three force equations, R F_b(R^T u, T) - f, at the attitude R of (yaw, phi, theta).
template <typename S>
Vec3<S> beta_residual(const Mat3<S>& R, const S& T, const Vec3<S>& f, const Vec3<S>& u, const ForceModel& m) {
  return R * m.force(Vec3<S>(R.transpose() * u), T) - f;
}

/// For a roll phi: pitch theta and thrust from the body x and z equations; returns the body-y residual.
struct PitchSolve {
  double theta = 0.0, T = 0.0, residual_y = 0.0;
  bool ok = false;
};

PitchSolve solve_pitch(double phi, double theta_guess, const Eigen::Vector3d& b, const Eigen::Vector3d& v_beta,
                       const ForceModel& m) {
  const Eigen::Vector3d b1 = rot_x(phi).transpose() * b, v1 = rot_x(phi).transpose() * v_beta;
  // h(theta) = F_bh(w, T) - z_b . b1 with T = x_b . b1 (the body x and z equations after the roll).
  auto h = [&](const J1& th, J1* T_out) {
    const Mat3<J1> Ry = rot_y(th);
    const Vec3<J1> w = Ry.transpose() * v1.cast<J1>();
    const J1 T = m.thrust_for_x_force(w, J1(b1.x()) * cos(th) - J1(b1.z()) * sin(th));
    if (T_out) *T_out = T;
    return m.force(w, T).z() - (J1(b1.x()) * sin(th) + J1(b1.z()) * cos(th));
  };
  // Non-negative thrust needs x_b within 90 deg of b1's direction theta0 in the x-z plane; there
  // h(lo) = F + |b| > 0 > F - |b| = h(hi) whenever the plate force is smaller than |b|: a bracket.
  const double theta0 = std::atan2(-b1.z(), b1.x());
  double lo = theta0 - math::kHalfPi * (1 - kBracketInset), hi = theta0 + math::kHalfPi * (1 - kBracketInset);
  double theta = (theta_guess > lo && theta_guess < hi) ? theta_guess : theta0;
  const bool bracketed = h(J1(lo), nullptr).a > 0.0 && h(J1(hi), nullptr).a < 0.0;
  PitchSolve out;
  for (int it = 0; it < 100; ++it) {
    const J1 r = h(J1(theta, 0), nullptr);
    if (bracketed) (r.a > 0.0 ? lo : hi) = theta;
    double next = std::abs(r.v[0]) > 0.0 ? theta - r.a / r.v[0] : 0.5 * (lo + hi);
    if (bracketed && !(next > lo && next < hi)) next = 0.5 * (lo + hi);
    if (!bracketed) next = theta + std::clamp(next - theta, -0.3, 0.3);
    if (std::abs(next - theta) < kAngleStepConverged_rad) {
      theta = next;
      break;
    }
    theta = next;
  }
  J1 T;
  const J1 r = h(J1(theta), &T);
  out.theta = theta;
  out.T = T.a;
  out.ok = std::isfinite(theta) && std::abs(r.a) < kResidualAccepted * (1.0 + b.norm());
  const Eigen::Vector3d w = rot_y(theta).transpose() * v1;
  out.residual_y = m.force<double>(w, out.T).y() - b1.y();
  return out;
}

}  // namespace

// --- Coordinated ---------------------------------------------------------------------------------

CoordinatedLookup::CoordinatedLookup(double identity_frame_below_mps) : identity_below_mps_(identity_frame_below_mps) {
  if (!(identity_below_mps_ >= 0.0) || !std::isfinite(identity_below_mps_)) {
    throw InputError("", 0, "controller.identity_frame_below_mps", "must be finite and >= 0",
                     std::to_string(identity_below_mps_));
  }
}

LookupResult CoordinatedLookup::identity_frame_lookup(const LookupRequest& req, const ForceModel& m) {
  LookupResult out;
  const Eigen::Vector3d f = req.force_I_N.value, u = req.velocity_I_mps.value;
  // Non-negative thrust needs x_b within 90 deg of f's direction alpha0 in the north-down plane; there the
  // residual runs from +|f_xz| to -|f_xz| when the plate force is smaller: a bracket (as in solve_pitch).
  const double alpha0 = std::atan2(-f.z(), f.x());
  const double half = math::kHalfPi * (1 - kBracketInset);
  double lo = alpha0 - half, hi = alpha0 + half;
  const Vec3<J1> f1 = f.cast<J1>(), u1 = u.cast<J1>();
  auto g = [&](double a) { return identity_frame_at<J1>(f1, u1, J1(a, 0), m, nullptr, nullptr); };
  const bool bracketed = g(lo).a > 0.0 && g(hi).a < 0.0;
  double alpha = (alpha_guess_ > lo && alpha_guess_ < hi) ? alpha_guess_ : alpha0;
  out.converged = false;
  double slope = 0.0;
  for (int it = 0; it < 100; ++it) {
    const J1 r = g(alpha);
    slope = r.v[0];
    if (std::abs(r.a) < kResidualConverged * (1.0 + f.norm())) {
      out.converged = true;
      break;
    }
    if (bracketed) (r.a > 0.0 ? lo : hi) = alpha;
    double next = std::abs(slope) > 0.0 ? alpha - r.a / slope : 0.5 * (lo + hi);
    if (bracketed && !(next > lo && next < hi)) next = 0.5 * (lo + hi);
    if (!bracketed) next = alpha + std::clamp(next - alpha, -0.3, 0.3);
    if (std::abs(next - alpha) < kAngleStepConverged_rad) {
      alpha = next;
      out.converged = true;
      break;
    }
    alpha = next;
  }
  alpha_guess_ = alpha;
  // Implicit derivatives: two chord steps in second-order Jets, as in the velocity-frame construction.
  const Vec3<J2> fJ = taylor(req.force_I_N), uJ = taylor(req.velocity_I_mps);
  J2 aJ(alpha);
  if (slope != 0.0) {
    for (int k = 0; k < 2; ++k) aJ = aJ - identity_frame_at<J2>(fJ, uJ, aJ, m, nullptr, nullptr) / J2(slope);
  }
  Mat3<J2> R;
  J2 T;
  identity_frame_at<J2>(fJ, uJ, aJ, m, &R, &T);
  unpack(R, T, out);
  out.angle_rad = alpha;
  out.feasible = out.T_d >= 0.0;
  return out;
}

LookupResult CoordinatedLookup::lookup(const LookupRequest& req, const ForceModel& m) {
  if (identity_below_mps_ > 0.0 && !(req.velocity_I_mps.value.norm() >= identity_below_mps_)) {
    return identity_frame_lookup(req, m);
  }
  LookupResult out;
  const Eigen::Vector3d f = req.force_I_N.value, u = req.velocity_I_mps.value;
  const double V = u.norm();
  const double c = V > 0.0 ? (u / V).cross(f).norm() : 0.0;
  if (!(V > kMinSpeed_mps) || !(c > kMinCrossForce * (1.0 + f.norm()))) {
    // Velocity frame undefined: thrust along f, body y as close to the current one as possible. Flagged;
    // its derivatives are not available (reported as zero).
    out.fallback = true;
    const Eigen::Vector3d x = f.norm() > 0 ? Eigen::Vector3d(f.normalized()) : Eigen::Vector3d(req.R_IB_current.col(0));
    Eigen::Vector3d y = req.R_IB_current.col(1) - x * x.dot(req.R_IB_current.col(1));
    if (y.norm() < kDegenerateAxis) y = x.unitOrthogonal();
    y.normalize();
    out.R_d << x, y, x.cross(y);
    out.T_d = f.norm();
    return out;
  }
  // phi: angle between f and the velocity; the root alpha lies in (0, phi) (docs/control.md).
  const double phi = std::atan2(c, (u / V).dot(f));
  double lo = 0.0, hi = phi, alpha = std::clamp(alpha_guess_, kAlphaGuessLowFraction * phi, phi * (1 - kAlphaGuessHighInset));
  out.converged = false;
  const VelocityFrame<J1> frame = velocity_frame<J1>(f.cast<J1>(), u.cast<J1>());
  const Vec3<J1> f1 = f.cast<J1>();
  double slope = 0.0;
  bool have_slope = false;  // the slope at the final alpha, when the last evaluation was there
  for (int it = 0; it < 100; ++it) {
    const J1 g = coordinated_at<J1>(frame, f1, J1(alpha, 0), m, nullptr, nullptr);
    if (std::abs(g.a) < kResidualConverged * (1.0 + f.norm())) {
      out.converged = true;
      slope = g.v[0];
      have_slope = true;
      break;
    }
    (g.a > 0 ? lo : hi) = alpha;  // g(0) > 0 > g(phi)
    double next = alpha - g.a / g.v[0];
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
    if (std::abs(next - alpha) < kAngleStepConverged_rad) {
      alpha = next;
      out.converged = true;
      break;
    }
    alpha = next;
  }
  alpha_guess_ = alpha;
  // Implicit derivatives: two chord steps in second-order Jets with the double slope at the root.
  if (!have_slope) slope = coordinated_at<J1>(frame, f1, J1(alpha, 0), m, nullptr, nullptr).v[0];
  const Vec3<J2> fJ = taylor(req.force_I_N);
  const VelocityFrame<J2> frameJ = velocity_frame<J2>(fJ, taylor(req.velocity_I_mps));
  J2 aJ(alpha);
  for (int k = 0; k < 2; ++k) aJ = aJ - coordinated_at<J2>(frameJ, fJ, aJ, m, nullptr, nullptr) / J2(slope);
  Mat3<J2> R;
  J2 T;
  coordinated_at<J2>(frameJ, fJ, aJ, m, &R, &T);
  unpack(R, T, out);
  out.angle_rad = alpha;
  out.feasible = out.T_d >= 0.0;  // phi - alpha > 90 deg would need negative thrust (fig. 5-3)
  return out;
}

// --- Beta-coordinated ----------------------------------------------------------------------------

void BetaCoordinatedLookup::SinCosOfLast::at(double angle) {
  if (valid && same_bits(angle, angle_rad)) return;
  const SinCos<double> sc = sin_cos(angle);
  valid = true;
  angle_rad = angle;
  sin = sc.s;
  cos = sc.c;
}

/// The Newton step's residual and its Jacobian in (phi, theta, T), analytic: with
/// R = R_z R_x(phi) R_y(theta), w = R^T u and r = R F_b(w, T) - f,
///   dR/dphi = R hat(a), a = R_y^T e_x = (cos theta, 0, sin theta);   dR/dtheta = R hat(e_y);
///   dr/dq = R (n x F_b - dF_b/dw (n x w)) for the axis n = a or e_y of q = phi or theta;
///   dr/dT = R dF_b/dT.
/// The force and both partials share one set of square roots (ForceModel::speeds).
Eigen::Vector3d BetaCoordinatedLookup::residual_and_jacobian(const Eigen::Vector3d& z, double sin_yaw, double cos_yaw,
                                                             const Eigen::Vector3d& f, const Eigen::Vector3d& u,
                                                             const ForceModel& m, Eigen::Matrix3d* jacobian,
                                                             SinCosOfLast* roll_of_z, SinCosOfLast* pitch_of_z) {
  roll_of_z->at(z[0]);
  pitch_of_z->at(z[1]);
  const SinCos<double> roll{roll_of_z->sin, roll_of_z->cos}, pitch{pitch_of_z->sin, pitch_of_z->cos};
  const Eigen::Matrix3d R = rot_zxy(SinCos<double>{sin_yaw, cos_yaw}, roll, pitch);
  const Eigen::Vector3d w = R.transpose() * u;
  const ForceModel::Speeds<double> speeds = m.speeds<double>(w, z[2]);
  const Eigen::Vector3d F = m.force_at<double>(w, z[2], speeds);
  const Eigen::Matrix3d F_w = m.d_dw_at<double>(w, speeds);
  const Eigen::Vector3d a(pitch.c, 0.0, pitch.s), e_y = Eigen::Vector3d::UnitY();
  jacobian->col(0) = R * (a.cross(F) - F_w * a.cross(w));
  jacobian->col(1) = R * (e_y.cross(F) - F_w * e_y.cross(w));
  jacobian->col(2) = R * m.d_dT_at<double>(w, speeds);
  return R * F - f;
}

/// The thesis's method: for each roll the pitch and thrust, then a bracketed search on the roll.
bool BetaCoordinatedLookup::line_search(const LookupRequest& req, const ForceModel& m, Eigen::Vector3d* z) {
  const double beta = req.beta_rad[0];
  const Eigen::Vector3d b = rot_z(yaw_of(beta)).transpose() * req.force_I_N.value;
  const Eigen::Vector3d v_beta = rot_z(yaw_of(beta)).transpose() * req.velocity_I_mps.value;
  double theta_at = theta_guess_;
  auto residual = [&](double phi) {
    const PitchSolve p = solve_pitch(phi, theta_at, b, v_beta, m);
    if (p.ok) theta_at = p.theta;
    return p;
  };
  // Bracket the root of the body-y residual in phi around the previous roll, then refine.
  double a = phi_guess_, fa = residual(a).residual_y;
  double step = 0.05, bb = a, fb = fa;
  bool bracketed = fa == 0.0;
  for (int k = 0; k < 40 && !bracketed; ++k) {
    for (double sign : {1.0, -1.0}) {
      bb = phi_guess_ + sign * step;
      fb = residual(bb).residual_y;
      if (fa * fb <= 0.0) {
        bracketed = true;
        break;
      }
    }
    step *= 1.6;
  }
  double phi = a;
  if (bracketed && fa != 0.0) {
    // Illinois-modified regula falsi: keeps the bracket, superlinear; stops at kPhiTolerance_rad.
    double lo = a, flo = fa, hi = bb, fhi = fb;
    int side = 0;
    for (int it = 0; it < 200; ++it) {
      phi = (lo * fhi - hi * flo) / (fhi - flo);
      if (!(phi > std::min(lo, hi) && phi < std::max(lo, hi))) phi = 0.5 * (lo + hi);
      const double fp = residual(phi).residual_y;
      if (std::abs(hi - lo) < kPhiTolerance_rad || fp == 0.0) break;
      if (fp * fhi < 0.0) {
        lo = hi;
        flo = fhi;
        hi = phi;
        fhi = fp;
        side = 0;
      } else {
        hi = phi;
        fhi = fp;
        if (side == 1) flo *= 0.5;
        side = 1;
      }
    }
  }
  const PitchSolve final_pitch = solve_pitch(phi, theta_at, b, v_beta, m);
  *z = Eigen::Vector3d(phi, final_pitch.theta, final_pitch.T);
  return bracketed && final_pitch.ok;
}

LookupResult BetaCoordinatedLookup::lookup(const LookupRequest& req, const ForceModel& m) {
  LookupResult out;
  const double scale = 1.0 + req.force_I_N.value.norm();
  const Eigen::Vector3d& f = req.force_I_N.value;
  const Eigen::Vector3d& u = req.velocity_I_mps.value;
  const double yaw = yaw_of(req.beta_rad[0]);
  yaw_.at(yaw);
  const double sin_yaw = yaw_.sin, cos_yaw = yaw_.cos;
  Eigen::Matrix3d jacobian;
  // Fast path while tracking: Newton on the three equations from the previous solution (quadratic, 1-3
  // steps); the bracketed line search otherwise, or when Newton does not settle. Each iterate costs one
  // evaluation of the residual and Jacobian: the one that meets the tolerance is also the acceptance
  // test, and its Jacobian is the one the implicit derivatives below need.
  Eigen::Vector3d z(phi_guess_, theta_guess_, T_guess_);
  bool newton_ok = has_guess_;
  bool have_jacobian_at_z = false;
  for (int it = 0; newton_ok && it < 6; ++it) {
    const Eigen::Vector3d r = residual_and_jacobian(z, sin_yaw, cos_yaw, f, u, m, &jacobian, &roll_, &pitch_);
    if (r.norm() < kResidualConverged * scale) {
      have_jacobian_at_z = true;  // converged: below 1e-13 (1 + |f|) it also passes the 1e-12 acceptance
      break;
    }
    const Eigen::Vector3d step = jacobian.partialPivLu().solve(-r);
    if (!step.allFinite() || step.head<2>().norm() > 0.2) newton_ok = false;
    z += step;
    if (it == 5) newton_ok = false;
  }
  if (newton_ok) newton_ok = z[2] > -kThrustSlack_N;
  out.converged = newton_ok || line_search(req, m, &z);
  if (!newton_ok) have_jacobian_at_z = false;  // the line search moved z
  phi_guess_ = z[0];
  theta_guess_ = z[1];
  T_guess_ = z[2];
  has_guess_ = out.converged;

  // Implicit derivatives of (phi, theta, T): two chord steps with the exact double Jacobian.
  if (!have_jacobian_at_z) residual_and_jacobian(z, sin_yaw, cos_yaw, f, u, m, &jacobian, &roll_, &pitch_);
  const Eigen::Matrix3d inverse = jacobian.inverse();
  const Vec3<J2> fJ = taylor(req.force_I_N), uJ = taylor(req.velocity_I_mps);
  // The value of beta's yaw is `yaw`: its sine and cosine are already known.
  const SinCos<J2> yawJ =
      sin_cos(yaw_of(taylor(req.beta_rad[0], req.beta_rad[1], req.beta_rad[2])), SinCos<double>{sin_yaw, cos_yaw});
  Vec3<J2> zJ;
  zJ << J2(z[0]), J2(z[1]), J2(z[2]);
  // The first chord step evaluates at z itself, whose sines and cosines the residual left in roll_ and
  // pitch_; the second step's correction is often below an ulp, so that the final attitude is at the
  // second step's angles again.
  SinCosOfLast roll = roll_, pitch = pitch_;
  auto attitude = [&](const Vec3<J2>& q) {
    roll.at(q[0].v);
    pitch.at(q[1].v);
    return rot_zxy(yawJ, sin_cos(q[0], SinCos<double>{roll.sin, roll.cos}), sin_cos(q[1], SinCos<double>{pitch.sin, pitch.cos}));
  };
  for (int k = 0; k < 2; ++k) zJ = zJ - constant_times(inverse, beta_residual<J2>(attitude(zJ), zJ[2], fJ, uJ, m));
  unpack(attitude(zJ), zJ[2], out);
  out.angle_rad = z[0];
  out.feasible = out.T_d >= 0.0;
  return out;
}

const std::vector<std::string>& lookup_rule_names() {
  static const std::vector<std::string> names = {"coordinated", "beta_coordinated", "closest", "blended"};
  return names;
}

std::unique_ptr<LookupRule> make_lookup_rule(const std::string& name, double identity_frame_below_mps,
                                             double max_thrust_N) {
  if (name == "coordinated") return std::make_unique<CoordinatedLookup>(identity_frame_below_mps);
  if (identity_frame_below_mps != 0.0) {
    throw InputError("", 0, "controller.identity_frame_below_mps", "is an option of the coordinated look-up rule only",
                     name);
  }
  if (name == "beta_coordinated") return std::make_unique<BetaCoordinatedLookup>();
  if (name == "closest") return std::make_unique<ClosestLookup>(max_thrust_N);
  if (name == "blended") return std::make_unique<BlendedLookup>(max_thrust_N);
  std::string allowed;
  for (const std::string& rule : lookup_rule_names()) allowed += (allowed.empty() ? "" : ", ") + rule;
  throw InputError("", 0, "lookup", "unknown look-up rule; allowed: " + allowed, name);
}

}  // namespace aerobat::control
