#include "aerobat/control/optimal_lookup.h"

#include <ceres/jet.h>
#include <nlopt.h>

#include <Eigen/LU>
#include <algorithm>
#include <cmath>

#include "aerobat/error.h"
#include "aerobat/math/taylor.h"
#include "lookup_taylor.h"

namespace aerobat::control {

namespace {

// docs/control.md, section 14. The unknown is z = (xi, T), R = R_ref exp(hat(xi)).
using J4 = ceres::Jet<double, 4>;
using J2 = math::Taylor2;
template <typename S>
using Vec4 = Eigen::Matrix<S, 4, 1>;

/// The thrust counts as on a bound within this distance of it [N] after NLopt (which stops on it).
constexpr double kOnBound_N = 1e-9;

/// The parameters of one look-up, in the scalar type of the evaluation.
template <typename S>
struct Problem {
  Mat3<S> R_ref;
  Vec3<S> f, u;
  bool blend = false;
  S w = S(0);
  Mat3<S> R_c;
  bool bound_active = false;  ///< the fourth equation is T = T_bound instead of optimality
  double T_bound = 0.0;
};

template <typename S, typename D>
Problem<S> cast(const Problem<D>& p) {
  Problem<S> q;
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      q.R_ref(i, j) = S(math::value_of(p.R_ref(i, j)));
      q.R_c(i, j) = S(math::value_of(p.R_c(i, j)));
    }
    q.f[i] = S(math::value_of(p.f[i]));
    q.u[i] = S(math::value_of(p.u[i]));
  }
  q.blend = p.blend;
  q.w = S(math::value_of(p.w));
  q.bound_active = p.bound_active;
  q.T_bound = p.T_bound;
  return q;
}

/// The gradient of the cost under a right perturbation R exp(hat(delta)): xi for 1/2 |log(R_ref^T R)|^2
/// (psi^T J_r^{-1}(psi) = psi^T), and likewise log(R_c^T R) for the coordinated term.
template <typename S>
Vec3<S> cost_gradient(const Problem<S>& p, const Vec3<S>& xi, const Mat3<S>& R) {
  if (!p.blend) return xi;
  return (S(1) - p.w) * xi + p.w * math::log_so3<S>(Mat3<S>(p.R_c.transpose() * R));
}

/// r(z) = [R F_b(R^T u, T) - f; g . n]: the force balance and the optimality condition, with n = adj(B) q
/// the attitude part of the feasible curve's tangent (B = -hat(F_b) + dF_b/dw hat(w), q = dF_b/dT: the
/// constraint's derivatives under a right perturbation and in T, rotated into the body; the tangent is
/// (-adj(B) q, det B)) and g the cost's gradient. With the thrust on a bound the fourth row is T - T_b.
/// `tangent_norm` (optional) receives |(adj(B) q, det B)|, the scale of the fourth row.
template <typename S>
Vec4<S> residual(const Problem<S>& p, const Vec4<S>& z, const ForceModel& m, Mat3<S>* R_out, double* tangent_norm) {
  const Vec3<S> xi(z[0], z[1], z[2]);
  const Mat3<S> R = p.R_ref * math::exp_so3<S>(xi);
  const Vec3<S> w = R.transpose() * p.u;
  const S T = z[3];
  // ForceModel's force, d_dw and d_dT, sharing one set of in-plane speeds (ForceModel::speeds is
  // private to the rules it befriends; these are the same expressions).
  const dynamics::InPlaneSpeeds<S> speeds = dynamics::in_plane_speeds(w, m.wake(T), dynamics::FlooredInPlaneSpeed{});
  const Vec3<S> F = dynamics::simple_body_force_B_N(m.k, w, T, speeds);
  Vec4<S> r;
  r.template head<3>() = R * F - p.f;
  if (p.bound_active) {
    r[3] = T - S(p.T_bound);
    if (tangent_norm) *tangent_norm = 1.0;
  } else {
    const Mat3<S> B = dynamics::simple_body_force_d_dv(m.k, w, speeds) * math::hat<S>(w) - math::hat<S>(F);
    const Vec3<S> q = dynamics::simple_body_force_d_dT(m.k, m.air_density_kg_m3 * m.disc_area_m2, w, speeds);
    const Vec3<S> b0 = B.row(0).transpose(), b1 = B.row(1).transpose(), b2 = B.row(2).transpose();
    const Vec3<S> c0 = b1.cross(b2), c1 = b2.cross(b0), c2 = b0.cross(b1);  // adj(B)'s columns
    const Vec3<S> n = q[0] * c0 + q[1] * c1 + q[2] * c2;
    r[3] = cost_gradient(p, xi, R).dot(n);
    if (tangent_norm) {
      const S det = b0.dot(c0);
      double s2 = math::value_of(det) * math::value_of(det);
      for (int i = 0; i < 3; ++i) s2 += math::value_of(n[i]) * math::value_of(n[i]);
      *tangent_norm = std::sqrt(s2);
    }
  }
  if (R_out) *R_out = R;
  return r;
}

/// With the thrust on a bound: whether the cost decreases along the feasible curve into the allowed
/// range (the bound's multiplier has the wrong sign), so that the bound is to be released. The curve's
/// tangent is t = (-adj(B) q, det B) in (delta, T); the cost's derivative along t is -g . adj(B) q.
bool bound_to_be_released(const Problem<double>& p, const Eigen::Vector4d& z, const ForceModel& m) {
  const Eigen::Vector3d xi = z.head<3>();
  const Eigen::Matrix3d R = p.R_ref * math::exp_so3<double>(xi);
  const Eigen::Vector3d w = R.transpose() * p.u;
  const Eigen::Vector3d F = m.force<double>(w, z[3]);
  const Eigen::Matrix3d B = m.d_dw<double>(w, z[3]) * math::hat<double>(w) - math::hat<double>(F);
  const Eigen::Vector3d q = m.d_dT<double>(w, z[3]);
  const Eigen::Vector3d n = B.row(1).cross(B.row(2)).transpose() * q[0] + B.row(2).cross(B.row(0)).transpose() * q[1] +
                            B.row(0).cross(B.row(1)).transpose() * q[2];
  const double det = B.determinant();
  const double slope_along_t = -cost_gradient<double>(p, xi, R).dot(n);
  // Inward: T increasing at the lower bound, decreasing at the upper; t moves T by det B.
  const double inward = (p.T_bound <= 0.0 ? 1.0 : -1.0) * (det >= 0.0 ? 1.0 : -1.0);
  return inward * slope_along_t < 0.0;
}

/// r and dr/dz at z (forward mode).
Eigen::Vector4d residual_and_jacobian(const Problem<J4>& p, const Eigen::Vector4d& z, const ForceModel& m,
                                      Eigen::Matrix4d* jacobian, double* tangent_norm) {
  Vec4<J4> zj;
  for (int i = 0; i < 4; ++i) zj[i] = J4(z[i], i);
  const Vec4<J4> r = residual<J4>(p, zj, m, nullptr, tangent_norm);
  Eigen::Vector4d value;
  for (int i = 0; i < 4; ++i) {
    value[i] = r[i].a;
    jacobian->row(i) = r[i].v.transpose();
  }
  return value;
}

bool meets_tolerance(const Eigen::Vector4d& r, double tangent_norm, double force_scale, bool bound_active) {
  const bool force_ok = r.head<3>().norm() < OptimalLookupBase::kResidualTolerance * force_scale;
  const bool optimal = bound_active ? std::abs(r[3]) < OptimalLookupBase::kResidualTolerance * force_scale
                                    : std::abs(r[3]) < OptimalLookupBase::kOptimalityTolerance_rad * tangent_norm;
  return force_ok && optimal;
}

/// Newton on r from z; on success z is the root and `jacobian` dr/dz there. `damped` (the polish after
/// NLopt): a step longer than kMaxNewtonStep_rad is shortened to it instead of refused, and up to
/// kMaxPolishSteps are taken.
bool newton(const Problem<J4>& p, const ForceModel& m, double force_scale, Eigen::Vector4d* z, Eigen::Matrix4d* jacobian,
            bool damped = false) {
  const int steps = damped ? OptimalLookupBase::kMaxPolishSteps : OptimalLookupBase::kMaxNewtonSteps;
  for (int it = 0; it <= steps; ++it) {
    double tangent_norm = 0.0;
    const Eigen::Vector4d r = residual_and_jacobian(p, *z, m, jacobian, &tangent_norm);
    if (!r.allFinite()) return false;
    if (meets_tolerance(r, tangent_norm, force_scale, p.bound_active)) return true;
    if (it == steps) return false;
    Eigen::Vector4d step = jacobian->partialPivLu().solve(-r);
    if (!step.allFinite()) return false;
    const double angle = step.head<3>().norm();
    if (angle > OptimalLookupBase::kMaxNewtonStep_rad) {
      if (!damped) return false;
      step *= OptimalLookupBase::kMaxNewtonStep_rad / angle;
    }
    *z += step;
  }
  return false;
}

// --- NLopt (cold start) ---------------------------------------------------------------------------

struct NloptData {
  const Problem<J4>* problem;
  const ForceModel* model;
};

double nlopt_objective(unsigned n, const double* x, double* grad, void* data) {
  const NloptData& d = *static_cast<const NloptData*>(data);
  Vec3<J4> xi;
  for (int i = 0; i < 3; ++i) xi[i] = J4(x[i], i);
  J4 cost = J4(0.5) * xi.squaredNorm();
  if (d.problem->blend) {
    const Mat3<J4> R = d.problem->R_ref * math::exp_so3<J4>(xi);
    const Vec3<J4> psi_c = math::log_so3<J4>(Mat3<J4>(d.problem->R_c.transpose() * R));
    cost = (J4(1) - d.problem->w) * cost + d.problem->w * J4(0.5) * psi_c.squaredNorm();
  }
  if (grad) {
    for (unsigned i = 0; i < n; ++i) grad[i] = i < 3 ? cost.v[i] : 0.0;
  }
  return cost.a;
}

void nlopt_constraint(unsigned m, double* result, unsigned n, const double* x, double* grad, void* data) {
  const NloptData& d = *static_cast<const NloptData*>(data);
  Vec4<J4> zj;
  for (int i = 0; i < 4; ++i) zj[i] = J4(x[i], i);
  Problem<J4> p = *d.problem;
  p.bound_active = true;  // only the force rows are used; the cheap fourth row
  const Vec4<J4> r = residual<J4>(p, zj, *d.model, nullptr, nullptr);
  for (unsigned i = 0; i < m; ++i) {
    result[i] = r[static_cast<int>(i)].a;
    if (grad) {
      for (unsigned j = 0; j < n; ++j) grad[i * n + j] = r[static_cast<int>(i)].v[static_cast<int>(j)];
    }
  }
}

/// SLSQP from z with the thrust bounds; returns whether NLopt reports success.
bool slsqp(const Problem<J4>& p, const ForceModel& m, double max_thrust_N, Eigen::Vector4d* z) {
  nlopt_opt opt = nlopt_create(NLOPT_LD_SLSQP, 4);
  const double lower[4] = {-math::kPi, -math::kPi, -math::kPi, 0.0};
  const double upper[4] = {math::kPi, math::kPi, math::kPi, max_thrust_N};
  nlopt_set_lower_bounds(opt, lower);
  nlopt_set_upper_bounds(opt, upper);
  NloptData data{&p, &m};
  nlopt_set_min_objective(opt, nlopt_objective, &data);
  const double tol[3] = {OptimalLookupBase::kNloptConstraintTol_N, OptimalLookupBase::kNloptConstraintTol_N,
                         OptimalLookupBase::kNloptConstraintTol_N};
  nlopt_add_equality_mconstraint(opt, 3, nlopt_constraint, &data, tol);
  nlopt_set_xtol_rel(opt, OptimalLookupBase::kNloptXtolRel);
  nlopt_set_maxeval(opt, OptimalLookupBase::kNloptMaxEvaluations);
  double x[4] = {(*z)[0], (*z)[1], (*z)[2], std::clamp((*z)[3], 0.0, max_thrust_N)};
  double cost = 0.0;
  const nlopt_result result = nlopt_optimize(opt, x, &cost);
  nlopt_destroy(opt);
  *z = Eigen::Vector4d(x[0], x[1], x[2], x[3]);
  return result > 0 && z->allFinite();
}

// --- Taylor2 -----------------------------------------------------------------------------------------

using detail::taylor;  // lookup_taylor.h, shared with the thesis's rules
using detail::unpack;

/// R_ref = R_z(beta - 90 deg) R_y(90 deg): nose up (x_b = -e_z), body y at heading beta.
template <typename S>
Mat3<S> hover_attitude(const S& beta) {
  using std::cos;
  using std::sin;
  const S c = cos(beta - S(math::kHalfPi)), s = sin(beta - S(math::kHalfPi));
  Mat3<S> R;  // R_z(yaw) [[0 0 1], [0 1 0], [-1 0 0]]
  R << S(0), -s, c, S(0), c, s, S(-1), S(0), S(0);
  return R;
}

Vec4<J2> constant_times(const Eigen::Matrix4d& A, const Vec4<J2>& x) {
  Vec4<J2> y;
  for (int i = 0; i < 4; ++i) {
    J2 s(0.0);
    for (int j = 0; j < 4; ++j) s = s + J2(A(i, j) * x[j].v, A(i, j) * x[j].d1, A(i, j) * x[j].d2);
    y[i] = s;
  }
  return y;
}


/// The first start of SLSQP: the beta-coordinated point of the feasible curve (the attitude of the curve
/// whose body y axis keeps the reference's heading), as (xi, T) about R_ref; (0, |f|) if it fails.
Eigen::Vector4d feasible_start(const LookupRequest& req, const ForceModel& m, const Eigen::Matrix3d& R_ref) {
  BetaCoordinatedLookup beta_rule;
  LookupRequest at_value = req;
  at_value.force_I_N.d1.setZero();
  at_value.force_I_N.d2.setZero();
  const LookupResult L = beta_rule.lookup(at_value, m);
  if (!L.converged || !L.R_d.allFinite()) return Eigen::Vector4d(0.0, 0.0, 0.0, req.force_I_N.value.norm());
  Eigen::Vector4d z;
  z << math::log_so3<double>(Eigen::Matrix3d(R_ref.transpose() * L.R_d)), std::max(L.T_d, 0.0);
  return z;
}

}  // namespace

OptimalLookupBase::OptimalLookupBase(double max_thrust_N) : max_thrust_N_(max_thrust_N) {
  if (!(max_thrust_N_ > 0.0)) {
    throw InputError("", 0, "max_thrust_N", "must be > 0 (infinite: no upper bound)", std::to_string(max_thrust_N_));
  }
}

LookupResult OptimalLookupBase::solve(const LookupRequest& req, const ForceModel& m, const BlendTarget* blend) {
  LookupResult out;
  const double beta = req.beta_rad[0];
  Problem<double> pd;
  pd.R_ref = hover_attitude(beta);
  pd.f = req.force_I_N.value;
  pd.u = req.velocity_I_mps.value;
  pd.R_c = Eigen::Matrix3d::Identity();
  if (blend) {
    pd.blend = true;
    pd.w = blend->weight[0];
    pd.R_c = blend->R;
  }
  const double force_scale = 1.0 + pd.f.norm();
  Problem<J4> pj = cast<J4>(pd);
  Eigen::Matrix4d jacobian;

  // Solves with the free optimality row; if the thrust then lies beyond a bound, again with that bound
  // active (on the feasible curve the constrained optimum is then the bound's end of the allowed arc).
  auto newton_with_bounds = [&](Eigen::Vector4d* z, bool* on_bound, bool damped) {
    pj.bound_active = false;
    *on_bound = false;
    if (!newton(pj, m, force_scale, z, &jacobian, damped)) return false;
    const double T = (*z)[3];
    if (T >= 0.0 && T <= max_thrust_N_) return true;
    pj.bound_active = true;
    pj.T_bound = T < 0.0 ? 0.0 : max_thrust_N_;
    (*z)[3] = pj.T_bound;
    *on_bound = true;
    return newton(pj, m, force_scale, z, &jacobian, damped);
  };

  Eigen::Vector4d z = has_guess_ ? guess_ : Eigen::Vector4d(0.0, 0.0, 0.0, pd.f.norm());
  bool on_bound = false;
  bool ok = false;
  last_path_ = OptimalLookupPath::kNewton;
  if (has_guess_ && has_inverse_) {
    // Tracking: chord iterations with the previous look-up's inverse Jacobian on the double residual
    // (linear convergence at a rate of the Jacobian's change over one step), then one forward-mode
    // evaluation at the point for the exact Jacobian the derivatives need.
    pd.bound_active = last_bound_active_;
    pd.T_bound = last_T_bound_;
    for (int it = 0; it <= kMaxChordSteps; ++it) {
      double tangent_norm = 0.0;
      const Eigen::Vector4d r = residual<double>(pd, z, m, nullptr, &tangent_norm);
      if (!r.allFinite()) break;
      if (meets_tolerance(r, tangent_norm, force_scale, pd.bound_active)) {
        ok = pd.bound_active ? !bound_to_be_released(pd, z, m) : (z[3] >= 0.0 && z[3] <= max_thrust_N_);
        break;
      }
      const Eigen::Vector4d step = -(last_inverse_ * r);
      if (!step.allFinite() || step.head<3>().norm() > kMaxNewtonStep_rad) break;
      z += step;
    }
    if (ok) {
      pj.bound_active = pd.bound_active;
      pj.T_bound = pd.T_bound;
      on_bound = pd.bound_active;
      double unused = 0.0;
      residual_and_jacobian(pj, z, m, &jacobian, &unused);
    } else {
      z = guess_;
    }
  }
  if (!ok && has_guess_) ok = newton_with_bounds(&z, &on_bound, false);
  if (!ok) {
    // Cold start (or the tracking step failed): SLSQP from the last solution or the reference, then
    // the Newton polish to the look-up's tolerance on the active set NLopt found.
    last_path_ = OptimalLookupPath::kNlopt;
    z = has_guess_ ? guess_ : feasible_start(req, m, pd.R_ref);
    pj.bound_active = false;
    const bool nlopt_ok = slsqp(pj, m, max_thrust_N_, &z);
    const Eigen::Vector4d from_nlopt = z;
    if (z[3] <= kOnBound_N || z[3] >= max_thrust_N_ - kOnBound_N) {
      pj.bound_active = true;
      pj.T_bound = z[3] <= kOnBound_N ? 0.0 : max_thrust_N_;
      z[3] = pj.T_bound;
      on_bound = true;
      ok = newton(pj, m, force_scale, &z, &jacobian, true);
    } else {
      ok = newton_with_bounds(&z, &on_bound, true);
    }
    if (!ok) z = from_nlopt;
    ok = ok && nlopt_ok;
  }
  out.converged = ok;
  out.feasible = !on_bound;
  if (ok) {
    guess_ = z;
    has_guess_ = true;
  }

  // Implicit derivatives: two chord steps in Taylor2 with the double Jacobian at the root.
  if (!ok) {
    double unused = 0.0;
    residual_and_jacobian(pj, z, m, &jacobian, &unused);
  }
  const Eigen::Matrix4d inverse = jacobian.inverse();
  Problem<J2> pt = cast<J2>(pd);
  pt.bound_active = pj.bound_active;
  pt.T_bound = pj.T_bound;
  pt.R_ref = hover_attitude(J2(req.beta_rad[0], req.beta_rad[1], req.beta_rad[2]));
  pt.f = taylor(req.force_I_N);
  pt.u = taylor(req.velocity_I_mps);
  if (blend) {
    const double V = pd.u.norm();
    const double V1 = pd.u.dot(req.velocity_I_mps.d1) / V;
    const double V2 = (req.velocity_I_mps.d1.squaredNorm() + pd.u.dot(req.velocity_I_mps.d2) - V1 * V1) / V;
    pt.w = math::chain(J2(V, V1, V2), blend->weight[0], blend->weight[1], blend->weight[2]);
    for (int i = 0; i < 3; ++i) {
      for (int j = 0; j < 3; ++j) pt.R_c(i, j) = J2(blend->R(i, j), blend->R_dot(i, j), blend->R_ddot(i, j));
    }
  }
  Vec4<J2> zt;
  for (int i = 0; i < 4; ++i) zt[i] = J2(z[i]);
  for (int k = 0; k < 2; ++k) zt = zt - constant_times(inverse, residual<J2>(pt, zt, m, nullptr, nullptr));
  const Mat3<J2> R = pt.R_ref * math::exp_so3<J2>(Vec3<J2>(zt[0], zt[1], zt[2]));
  unpack(R, zt[3], out);
  last_inverse_ = inverse;
  has_inverse_ = ok;
  last_bound_active_ = pj.bound_active;
  last_T_bound_ = pj.T_bound;
  out.angle_rad = std::sqrt(z[0] * z[0] + z[1] * z[1] + z[2] * z[2]);  // distance to the hover attitude
  return out;
}

LookupResult ClosestLookup::lookup(const LookupRequest& req, const ForceModel& m) { return solve(req, m, nullptr); }

std::array<double, 3> BlendedLookup::weight(double V) {
  const double span = kBlendOneAbove_mps - kBlendZeroBelow_mps;
  const double s = std::clamp((V - kBlendZeroBelow_mps) / span, 0.0, 1.0);
  if (!(s > 0.0)) return {0.0, 0.0, 0.0};
  if (!(s < 1.0)) return {1.0, 0.0, 0.0};
  return {s * s * s * (10.0 + s * (-15.0 + 6.0 * s)), 30.0 * s * s * (s - 1.0) * (s - 1.0) / span,
          60.0 * s * (s - 1.0) * (2.0 * s - 1.0) / (span * span)};
}

LookupResult BlendedLookup::lookup(const LookupRequest& req, const ForceModel& m) {
  const std::array<double, 3> w = weight(req.velocity_I_mps.value.norm());
  if (w[0] == 0.0) return solve(req, m, nullptr);  // hover: closest
  const LookupResult coordinated = coordinated_.lookup(req, m);
  if (coordinated.fallback) {
    // u parallel to f at speed: no coordinated orientation; closest, flagged.
    LookupResult out = solve(req, m, nullptr);
    out.fallback = true;
    return out;
  }
  if (w[0] == 1.0) {
    // Cruise: the coordinated answer itself. The optimiser's start follows it (its xi about R_ref).
    last_path_ = OptimalLookupPath::kCoordinated;
    const Eigen::Vector3d xi = math::log_so3<double>(Eigen::Matrix3d(hover_attitude(req.beta_rad[0]).transpose() * coordinated.R_d));
    guess_ << xi, coordinated.T_d;
    has_guess_ = coordinated.converged;
    has_inverse_ = false;  // the last Jacobian (and active set) is not this point's: full Newton next
    return coordinated;
  }
  BlendTarget target;
  target.weight = w;
  target.R = coordinated.R_d;
  target.R_dot = coordinated.R_d_dot;
  target.R_ddot = coordinated.R_d_ddot;
  LookupResult out = solve(req, m, &target);
  out.converged = out.converged && coordinated.converged;
  return out;
}

}  // namespace aerobat::control
