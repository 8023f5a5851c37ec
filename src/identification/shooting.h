// The output error's model and multiple-shooting intervals (docs/identification.md, section 4): the
// templated right-hand side, the simulator's RK4 step and the residuals of one interval, shared by
// identify.cc and the tests of the interval's hand-assembled Jacobian (tests/identification/identification_jacobian_test.cc).
// Internal to the library: not installed, not part of its interface.
#pragma once

#include <ceres/ceres.h>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <vector>

#include "aerobat/dynamics/propeller.h"
#include "aerobat/dynamics/rigid_body.h"
#include "aerobat/dynamics/simple_force.h"
#include "aerobat/error.h"
#include "aerobat/identification/flight_log.h"
#include "aerobat/math/rk4.h"
#include "aerobat/math/scalar.h"

// Inline everything IntervalCost::Evaluate calls, except under AddressSanitizer: there GCC 12 had not
// finished identify.cc flattened after 4 min 46 s at 3 GB (stopped there); unflattened it takes
// 2.5 min (the values are the same either way). GCC says ASan with __SANITIZE_ADDRESS__, clang (the
// fuzz build) with __has_feature(address_sanitizer).
#if defined(__SANITIZE_ADDRESS__)
#define AEROBAT_NO_FLATTEN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define AEROBAT_NO_FLATTEN 1
#endif
#endif
#if defined(AEROBAT_NO_FLATTEN)
#define AEROBAT_FLATTEN
#else
#define AEROBAT_FLATTEN [[gnu::flatten]]
#endif

namespace aerobat::identification::shooting {

constexpr double kGravity = dynamics::kStandardGravity_mps2;

/// Everything the templated right-hand side needs that is not estimated.
struct Model {
  double mass = 0.0;
  Eigen::Matrix3d J, J_inverse;
  double rho_A = 0.0;        ///< rho * disc area, for the wake (eq. 2.13)
  dynamics::PropellerModel rotor;
  bool thrust_gain = false, damping = false;

  int parameter_count() const { return 4 + (thrust_gain ? 1 : 0) + (damping ? 3 : 0); }
};

/// Body force F_b(v; theta) of the simple model (eqs. 2.11-2.14, dynamics/simple_force.h, with the
/// floored speeds of the differentiated users) with the optional terms.
template <typename T>
void body_force(const Model& m, const T* v, const T* theta, double thrust, T* F) {
  const math::Vec3<T> v_B(v[0], v[1], v[2]);
  const dynamics::InPlaneSpeeds<T> s = dynamics::in_plane_speeds(v_B, T(dynamics::static_wake_mps(thrust, m.rho_A)),
                                                                 dynamics::FlooredInPlaneSpeed{});
  F[0] = T(thrust);
  F[1] = dynamics::vertical_plate_force_N(theta[2], theta[3], s, v[1]);
  F[2] = dynamics::horizontal_plate_force_N(theta[0], theta[1], s, v[2]);
  int k = 4;
  if (m.thrust_gain) F[0] = theta[k++] * T(thrust);
  if (m.damping) {
    for (int i = 0; i < 3; ++i) F[i] -= theta[k + i] * v[i];
  }
}

/// The simple model on the rigid body (eqs. 2.7-2.14, 3.3-3.6) with the state split by what each part
/// depends on: (q, w) of type TQ and (p, v) of type TV. The rate obeys Euler's equations alone and the
/// attitude the rate, so neither depends on node j's velocity or on theta: as Jets, (q, w) need only
/// the lanes of node j's q and w, and widen() places those into TV's lanes where the two meet. With
/// TQ = TV and widen the identity it is the model on the whole state (rk4_step()); with the narrow TQ
/// every value and every kept lane is the same (the lanes left out are exact zeros in the wide
/// computation).
template <typename TQ, typename TV, typename Widen>
void derivative_split(const Model& m, const TQ* qw, const TV* pv, const TV* theta, double thrust, const Eigen::Vector3d& moment,
                      TQ* dqw, TV* dpv, const Widen& widen) {
  using std::sqrt;
  TQ q[4] = {qw[0], qw[1], qw[2], qw[3]};
  const TQ norm = sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
  for (TQ& c : q) c /= norm;
  const Eigen::Quaternion<TQ> q_unit(q[0], q[1], q[2], q[3]);
  const Eigen::Quaternion<TV> q_unit_wide(widen(q[0]), widen(q[1]), widen(q[2]), widen(q[3]));
  const math::Vec3<TQ> w(qw[4], qw[5], qw[6]);
  const math::Vec3<TV> v(pv[3], pv[4], pv[5]);
  // The rigid body's equations (dynamics/rigid_body.h): (q, w) in TQ alone, (p, v) in TV.
  const math::Vec3<TV> p_dot = dynamics::position_rate_I_mps(q_unit_wide, v);
  const Eigen::Matrix<TQ, 4, 1> q_dot = dynamics::quaternion_rate(Eigen::Quaternion<TQ>(qw[0], qw[1], qw[2], qw[3]), w);
  TV F[3];
  body_force(m, pv + 3, theta, thrust, F);
  const math::Vec3<TQ> g_B = dynamics::gravity_B_mps2(q_unit, kGravity);
  const math::Vec3<TV> v_dot = dynamics::velocity_rate_B_mps2(
      math::Vec3<TV>(widen(w[0]), widen(w[1]), widen(w[2])), v, math::Vec3<TV>(F[0], F[1], F[2]), m.mass,
      math::Vec3<TV>(widen(g_B[0]), widen(g_B[1]), widen(g_B[2])));
  const Eigen::Vector3d h_r = m.rotor.rotor_angular_momentum_B(thrust);
  const math::Vec3<TQ> w_dot =
      dynamics::angular_acceleration_B_radps2(m.J, m.J_inverse, w, &h_r, math::Vec3<TQ>(TQ(moment[0]), TQ(moment[1]), TQ(moment[2])));
  for (int i = 0; i < 4; ++i) dqw[i] = q_dot[i];
  for (int i = 0; i < 3; ++i) dqw[4 + i] = w_dot[i], dpv[i] = p_dot[i], dpv[3 + i] = v_dot[i];
}

/// The thrust at RK4's stages 2, 3 and 4 of the step from sample i: from the logged polynomial
/// (T, T', T'') as the simulator's RK4 sees it, or linear between samples without one.
inline void stage_thrusts(const FlightLog& log, std::size_t i, double h, double* thrust) {
  if (log.has_thrust_polynomial) {
    const double T0 = log.thrust_N[i], T1 = log.thrust_rate_Nps[i], T2 = log.thrust_ddot_Nps2[i];
    thrust[0] = T0 + 0.5 * h * T1;                     // stage 2
    thrust[1] = T0 + 0.5 * h * T1 + 0.25 * h * h * T2;  // stage 3
    thrust[2] = T0 + h * T1 + 0.5 * h * h * T2;        // stage 4
  } else {
    thrust[0] = thrust[1] = 0.5 * (log.thrust_N[i] + log.thrust_N[i + 1]);
    thrust[2] = log.thrust_N[i + 1];
  }
}

/// One RK4 step (math/rk4.h) of size h on an N-dimensional state in place, f(stage, state, derivative)
/// with stage 0..3 (start, two midpoints, end), so callers pick each stage's inputs.
template <int N, typename T, typename F>
void rk4(T* x, double h, const F& f) {
  using Array = std::array<T, N>;
  Array start;
  std::copy(x, x + N, start.begin());
  const Array next = math::rk4_step(
      0.0, start, h,
      [&](int stage, double, const Array& state) {
        Array d;
        f(stage, state.data(), d.data());
        return d;
      },
      [](const Array& state, const Array& k, double c) { return math::rk4_advance(state, k, c); },
      [](const Array& k1, const Array& k2, const Array& k3, const Array& k4) { return math::rk4_weighted_sum(k1, k2, k3, k4); });
  std::copy(next.begin(), next.end(), x);
}

/// The split state of derivative_split(): (q, w) of type TQ and (p, v) of type TV, or their derivatives.
template <typename TQ, typename TV>
struct SplitState {
  std::array<TQ, 7> qw;
  std::array<TV, 6> pv;
};

/// One step of the simulator's own scheme on the split state of derivative_split(): RK4 (math/rk4.h),
/// thrust from its (T, T', T'') polynomial at the stages that RK4 sees (or linear between samples),
/// moment held, quaternion renormalised.
template <typename TQ, typename TV, typename Widen>
void rk4_step_split(const Model& m, TQ* qw, TV* pv, const TV* theta, const FlightLog& log, std::size_t i, double h,
                    const Widen& widen) {
  using State = SplitState<TQ, TV>;
  double thrust[3];
  stage_thrusts(log, i, h, thrust);
  const double stage_thrust[4] = {log.thrust_N[i], thrust[0], thrust[1], thrust[2]};
  const Eigen::Vector3d& M = log.moment_B_Nm[i];
  State start;
  std::copy(qw, qw + 7, start.qw.begin());
  std::copy(pv, pv + 6, start.pv.begin());
  const State next = math::rk4_step(
      0.0, start, h,
      [&](int stage, double, const State& x) {
        State d;
        derivative_split(m, x.qw.data(), x.pv.data(), theta, stage_thrust[stage], M, d.qw.data(), d.pv.data(), widen);
        return d;
      },
      [](const State& x, const State& k, double c) {
        return State{math::rk4_advance(x.qw, k.qw, c), math::rk4_advance(x.pv, k.pv, c)};
      },
      [](const State& k1, const State& k2, const State& k3, const State& k4) {
        return State{math::rk4_weighted_sum(k1.qw, k2.qw, k3.qw, k4.qw), math::rk4_weighted_sum(k1.pv, k2.pv, k3.pv, k4.pv)};
      });
  std::copy(next.qw.begin(), next.qw.end(), qw);
  std::copy(next.pv.begin(), next.pv.end(), pv);
  using std::sqrt;
  const TQ n = sqrt(qw[0] * qw[0] + qw[1] * qw[1] + qw[2] * qw[2] + qw[3] * qw[3]);
  for (int j = 0; j < 4; ++j) qw[j] /= n;
}

/// rk4_step_split() on the whole state x = (p, q, v, w).
template <typename T>
void rk4_step(const Model& m, T* x, const T* theta, const FlightLog& log, std::size_t i, double h) {
  T qw[7] = {x[3], x[4], x[5], x[6], x[10], x[11], x[12]};
  T pv[6] = {x[0], x[1], x[2], x[7], x[8], x[9]};
  rk4_step_split(m, qw, pv, theta, log, i, h, [](const T& a) { return a; });
  for (int k = 0; k < 3; ++k) x[k] = pv[k], x[7 + k] = pv[3 + k], x[10 + k] = qw[4 + k];
  for (int k = 0; k < 4; ++k) x[3 + k] = qw[k];
}

/// 12 weighted residuals of a state against a measured one: position, attitude (2 vec(q_m* q)),
/// velocity, rate.
template <typename T>
void state_residual(const T* x, const dynamics::RigidBodyState& meas, const double* inv_sigma, T* r) {
  for (int i = 0; i < 3; ++i) r[i] = (x[i] - T(meas.p_I_m[i])) * T(inv_sigma[0]);
  const double mw = meas.q_IB.w(), mx = meas.q_IB.x(), my = meas.q_IB.y(), mz = meas.q_IB.z();
  // e = q_m^* (x) q; its vector part is half the small rotation from the measured attitude.
  const T ew = T(mw) * x[3] + T(mx) * x[4] + T(my) * x[5] + T(mz) * x[6];
  const T ex = T(mw) * x[4] - T(mx) * x[3] - T(my) * x[6] + T(mz) * x[5];
  const T ey = T(mw) * x[5] - T(my) * x[3] - T(mz) * x[4] + T(mx) * x[6];
  const T ez = T(mw) * x[6] - T(mz) * x[3] - T(mx) * x[5] + T(my) * x[4];
  const T sign = ew < T(0) ? T(-2) : T(2);
  r[3] = sign * ex * T(inv_sigma[1]);
  r[4] = sign * ey * T(inv_sigma[1]);
  r[5] = sign * ez * T(inv_sigma[1]);
  for (int i = 0; i < 3; ++i) r[6 + i] = (x[7 + i] - T(meas.v_B_mps[i])) * T(inv_sigma[2]);
  for (int i = 0; i < 3; ++i) r[9 + i] = (x[10 + i] - T(meas.w_B_radps[i])) * T(inv_sigma[3]);
}

/// A multiple-shooting interval: from node j's state through samples [begin, end), measurement
/// residuals at each sample, and (unless last) the continuity residual against node j + 1. Parameter
/// blocks: node j's p, q, v, w, then theta, then (unless last) node j + 1's p, q, v, w.
struct ShootingInterval {
  static constexpr int kStateSize = 13, kPerSample = 12;
  static constexpr int kStateBlocks = 4;
  static constexpr int kBlockSize[kStateBlocks] = {3, 4, 3, 3};
  /// Entries of the state after the position: the only ones the dynamics read.
  static constexpr int kMovingSize = 10;

  const Model* model;
  const FlightLog* log;
  std::size_t begin, end;
  bool last;
  double inv_sigma[4];
  double continuity_weight;
  const std::vector<bool>* rejected = nullptr;  ///< rows the outlier test left out (Huber loss): no residual

  int num_residuals() const { return static_cast<int>(kPerSample * (end - begin)) + (last ? 0 : kPerSample); }
  double position_weight() const { return inv_sigma[0]; }

  /// The measurement residuals of samples [begin, end) into `residuals`, and in x the state integrated
  /// to sample `end` (node j + 1's prediction) unless last.
  template <typename T>
  void propagate(T const* const* blocks, T* residuals, T* x) const {
    for (int i = 0; i < 3; ++i) x[i] = blocks[0][i];
    for (int i = 0; i < 4; ++i) x[3 + i] = blocks[1][i];
    for (int i = 0; i < 3; ++i) x[7 + i] = blocks[2][i];
    for (int i = 0; i < 3; ++i) x[10 + i] = blocks[3][i];
    const T* theta = blocks[4];
    T* r = residuals;
    for (std::size_t i = begin; i < end; ++i) {
      state_residual(x, log->state[i], inv_sigma, r);
      if (rejected && (*rejected)[i]) std::fill(r, r + kPerSample, T(0.0));
      r += kPerSample;
      if (i + 1 < log->size() && (i + 1 < end || !last)) rk4_step(*model, x, theta, *log, i, log->t_s[i + 1] - log->t_s[i]);
    }
  }

  /// propagate() on Jets seeded as IntervalCost seeds them (node j's q on lanes 0-3, v on 4-6, w on
  /// 7-9, theta from 10; the position constant): the attitude and rate on Jets of their own 7 lanes
  /// (derivative_split()), about half the arithmetic, with the same values and derivatives.
  template <int kLanes>
  void propagate_seeded(ceres::Jet<double, kLanes> const* const* blocks, ceres::Jet<double, kLanes>* residuals,
                        ceres::Jet<double, kLanes>* x) const {
    using TV = ceres::Jet<double, kLanes>;
    using TQ = ceres::Jet<double, 7>;
    const auto widen = [](const TQ& a) {
      TV b(a.a);
      for (int i = 0; i < 4; ++i) b.v[i] = a.v[i];
      for (int i = 0; i < 3; ++i) b.v[7 + i] = a.v[4 + i];
      return b;
    };
    TQ qw[7];
    for (int i = 0; i < 4; ++i) qw[i] = TQ(blocks[1][i].a, i);
    for (int i = 0; i < 3; ++i) qw[4 + i] = TQ(blocks[3][i].a, 4 + i);
    TV pv[6];
    for (int i = 0; i < 3; ++i) pv[i] = blocks[0][i];
    for (int i = 0; i < 3; ++i) pv[3 + i] = blocks[2][i];
    const TV* theta = blocks[4];
    const auto whole = [&] {
      for (int i = 0; i < 3; ++i) x[i] = pv[i];
      for (int i = 0; i < 4; ++i) x[3 + i] = widen(qw[i]);
      for (int i = 0; i < 3; ++i) x[7 + i] = pv[3 + i];
      for (int i = 0; i < 3; ++i) x[10 + i] = widen(qw[4 + i]);
    };
    TV* r = residuals;
    for (std::size_t i = begin; i < end; ++i) {
      whole();
      state_residual(x, log->state[i], inv_sigma, r);
      if (rejected && (*rejected)[i]) std::fill(r, r + kPerSample, TV(0.0));
      r += kPerSample;
      if (i + 1 < log->size() && (i + 1 < end || !last)) {
        rk4_step_split(*model, qw, pv, theta, *log, i, log->t_s[i + 1] - log->t_s[i], widen);
      }
    }
    whole();
  }

  /// The 12 continuity residuals of the prediction x against node j + 1 (its blocks p, q, v, w),
  /// weighted far above the noise.
  template <typename T>
  void continuity(const T* x, T const* const* next, T* r) const {
    T node[13];
    for (int i = 0; i < 3; ++i) node[i] = next[0][i];
    for (int i = 0; i < 4; ++i) node[3 + i] = next[1][i];
    for (int i = 0; i < 3; ++i) node[7 + i] = next[2][i];
    for (int i = 0; i < 3; ++i) node[10 + i] = next[3][i];
    T c[12];
    // Continuity: difference of the two states, in the same 12 coordinates.
    for (int i = 0; i < 3; ++i) c[i] = x[i] - node[i];
    const T ew = node[3] * x[3] + node[4] * x[4] + node[5] * x[5] + node[6] * x[6];
    const T sign = ew < T(0) ? T(-2) : T(2);
    c[3] = sign * (node[3] * x[4] - node[4] * x[3] - node[5] * x[6] + node[6] * x[5]);
    c[4] = sign * (node[3] * x[5] - node[5] * x[3] - node[6] * x[4] + node[4] * x[6]);
    c[5] = sign * (node[3] * x[6] - node[6] * x[3] - node[4] * x[5] + node[5] * x[4]);
    for (int i = 0; i < 6; ++i) c[6 + i] = x[7 + i] - node[7 + i];
    for (int i = 0; i < kPerSample; ++i) r[i] = c[i] * T(inv_sigma[i / 3] * continuity_weight);
  }

  template <typename T>
  bool operator()(T const* const* blocks, T* residuals) const {
    T x[13];
    propagate(blocks, residuals, x);
    if (!last) continuity(x, blocks + kStateBlocks + 1, residuals + kPerSample * (end - begin));
    return true;
  }
};

/// Attitude and rate from the log at sample i plus a fraction s of the step (slerp / linear).
struct Rotation {
  Eigen::Quaterniond q;
  Eigen::Vector3d w;
};
inline Rotation logged_rotation(const FlightLog& log, std::size_t i, double s) {
  if (s == 0.0 || i + 1 >= log.size()) return {log.state[i].q_IB, log.state[i].w_B_radps};
  return {log.state[i].q_IB.slerp(s, log.state[i + 1].q_IB),
          (1.0 - s) * log.state[i].w_B_radps + s * log.state[i + 1].w_B_radps};
}

/// Translational state (p_I, v_B) with the attitude and rate taken from the log: an aerodynamic moment
/// the model lacks (the finite-section plant's) then cannot spoil the force fit.
template <typename T>
void translational_derivative(const Model& m, const T* x, const T* theta, double thrust, const Rotation& r, T* dx) {
  const Eigen::Quaternion<T> q(T(r.q.w()), T(r.q.x()), T(r.q.y()), T(r.q.z()));
  const math::Vec3<T> v(x[3], x[4], x[5]);
  T F[3];
  body_force(m, x + 3, theta, thrust, F);
  const Eigen::Vector3d g_B = dynamics::gravity_B_mps2(r.q, kGravity);
  // The rigid body's translational equations (dynamics/rigid_body.h, eqs. 3.3-3.4).
  const math::Vec3<T> p_dot = dynamics::position_rate_I_mps(q, v);
  const math::Vec3<T> v_dot = dynamics::velocity_rate_B_mps2(math::Vec3<T>(T(r.w.x()), T(r.w.y()), T(r.w.z())), v,
                                                             math::Vec3<T>(F[0], F[1], F[2]), m.mass,
                                                             math::Vec3<T>(T(g_B[0]), T(g_B[1]), T(g_B[2])));
  for (int i = 0; i < 3; ++i) dx[i] = p_dot[i], dx[3 + i] = v_dot[i];
}

template <typename T>
void translational_rk4(const Model& m, T* x, const T* theta, const FlightLog& log, std::size_t i, double h) {
  double thrust[3];
  stage_thrusts(log, i, h, thrust);
  const double stage_thrust[4] = {log.thrust_N[i], thrust[0], thrust[1], thrust[2]};
  const Rotation rotation[4] = {logged_rotation(log, i, 0.0), logged_rotation(log, i, 0.5), logged_rotation(log, i, 0.5),
                                logged_rotation(log, i + 1, 0.0)};
  rk4<6>(x, h, [&](int stage, const T* state, T* d) {
    translational_derivative(m, state, theta, stage_thrust[stage], rotation[stage], d);
  });
}

/// The translational shooting interval: 6 residuals per sample (position, body velocity) and 6 of
/// continuity. Parameter blocks: node j's p, v, then theta, then (unless last) node j + 1's p, v.
struct TranslationalInterval {
  static constexpr int kStateSize = 6, kPerSample = 6;
  static constexpr int kStateBlocks = 2;
  static constexpr int kBlockSize[kStateBlocks] = {3, 3};
  static constexpr int kMovingSize = 3;  ///< v_B: the dynamics do not read the position

  const Model* model;
  const FlightLog* log;
  std::size_t begin, end;
  bool last;
  double inv_sigma_p, inv_sigma_v, continuity_weight;
  const std::vector<bool>* rejected = nullptr;  ///< as ShootingInterval's

  int num_residuals() const { return static_cast<int>(kPerSample * (end - begin)) + (last ? 0 : kPerSample); }
  double position_weight() const { return inv_sigma_p; }

  /// As ShootingInterval::propagate.
  template <typename T>
  void propagate(T const* const* blocks, T* residuals, T* x) const {
    for (int i = 0; i < 3; ++i) x[i] = blocks[0][i];
    for (int i = 0; i < 3; ++i) x[3 + i] = blocks[1][i];
    const T* theta = blocks[2];
    T* r = residuals;
    for (std::size_t i = begin; i < end; ++i) {
      for (int k = 0; k < 3; ++k) r[k] = (x[k] - T(log->state[i].p_I_m[k])) * T(inv_sigma_p);
      for (int k = 0; k < 3; ++k) r[3 + k] = (x[3 + k] - T(log->state[i].v_B_mps[k])) * T(inv_sigma_v);
      if (rejected && (*rejected)[i]) std::fill(r, r + kPerSample, T(0.0));
      r += kPerSample;
      if (i + 1 < log->size() && (i + 1 < end || !last)) translational_rk4(*model, x, theta, *log, i, log->t_s[i + 1] - log->t_s[i]);
    }
  }

  /// The translational state has no part that theta leaves alone: propagate() as it is.
  template <typename T>
  void propagate_seeded(T const* const* blocks, T* residuals, T* x) const {
    propagate(blocks, residuals, x);
  }

  template <typename T>
  void continuity(const T* x, T const* const* next, T* r) const {
    for (int k = 0; k < 3; ++k) r[k] = (x[k] - next[0][k]) * T(inv_sigma_p * continuity_weight);
    for (int k = 0; k < 3; ++k) r[3 + k] = (x[3 + k] - next[1][k]) * T(inv_sigma_v * continuity_weight);
  }

  template <typename T>
  bool operator()(T const* const* blocks, T* residuals) const {
    T x[6];
    propagate(blocks, residuals, x);
    if (!last) continuity(x, blocks + kStateBlocks + 1, residuals + kPerSample * (end - begin));
    return true;
  }
};

/// An interval's cost with its Jacobian from one pass of fixed-size Jets over only what the
/// integration depends on: node j's state after the position (Interval::kMovingSize lanes) and theta
/// (kThetaSize lanes). DynamicAutoDiffCostFunction<Interval, 8> instead re-integrates the whole
/// interval once per 8 of all its parameters (node j, theta and node j + 1: 30 of them, 4 passes).
/// The rest is assembled by hand:
///  - the position never enters the dynamics (p' = R v), so x(t) = p_j + (terms free of p_j): the
///    residuals' derivative with respect to p_j is the position weight (zero on rejected rows) on the
///    position rows and the continuity's position weight on its position rows;
///  - node j + 1 appears in the continuity residuals only: their derivative with respect to it is a
///    Jet pass of the continuity alone, at the integrated state.
/// The values are the same arithmetic as the functor's in doubles, so the residuals are bit-identical
/// to DynamicAutoDiffCostFunction's and the Jacobians agree to rounding
/// (tests/identification/identification_jacobian_test.cc).
template <typename Interval, int kThetaSize>
class IntervalCost final : public ceres::CostFunction {
  static_assert(kThetaSize >= 4 && kThetaSize <= 8, "the model has 4 to 8 parameters");

 public:
  static constexpr int kLanes = Interval::kMovingSize + kThetaSize;
  static constexpr int kStateBlocks = Interval::kStateBlocks, kStateSize = Interval::kStateSize;

  explicit IntervalCost(const Interval& interval) : interval_(interval) {
    set_num_residuals(interval.num_residuals());
    for (int size : Interval::kBlockSize) mutable_parameter_block_sizes()->push_back(size);
    mutable_parameter_block_sizes()->push_back(kThetaSize);
    for (int b = 0; !interval.last && b < kStateBlocks; ++b) mutable_parameter_block_sizes()->push_back(Interval::kBlockSize[b]);
  }

  // AEROBAT_FLATTEN: without it GCC 12 leaves the Jets' small Eigen operations as out-of-line calls in
  // this large function, and the Jacobian of the 60 s benchmark log took 2.3 s of its 40 evaluations
  // instead of 0.9 s (docs/performance.md).
  AEROBAT_FLATTEN bool Evaluate(double const* const* parameters, double* residuals, double** jacobians) const override {
    if (jacobians == nullptr) return interval_(parameters, residuals);
    using Jet = ceres::Jet<double, kLanes>;
    const int rows = num_residuals();
    const int continuity_row = Interval::kPerSample * static_cast<int>(interval_.end - interval_.begin);
    // Node j: the position as constants, the rest and theta each on its own lane; node j + 1 constant.
    // theta has room for the most parameters a model has (8), so no path of the model's code that
    // this parameter count does not take reads past it.
    Jet node[kStateSize], theta[8], next[kStateSize];
    const Jet* blocks[2 * kStateBlocks + 1];
    int offset = 0, lane = 0;
    for (int b = 0; b < kStateBlocks; ++b) {
      for (int i = 0; i < Interval::kBlockSize[b]; ++i) node[offset + i] = b == 0 ? Jet(parameters[b][i]) : Jet(parameters[b][i], lane++);
      blocks[b] = node + offset;
      offset += Interval::kBlockSize[b];
    }
    for (int i = 0; i < kThetaSize; ++i) theta[i] = Jet(parameters[kStateBlocks][i], lane++);
    blocks[kStateBlocks] = theta;
    offset = 0;
    for (int b = 0; !interval_.last && b < kStateBlocks; ++b) {
      for (int i = 0; i < Interval::kBlockSize[b]; ++i) next[offset + i] = Jet(parameters[kStateBlocks + 1 + b][i]);
      blocks[kStateBlocks + 1 + b] = next + offset;
      offset += Interval::kBlockSize[b];
    }
    std::vector<Jet> residual_jets(static_cast<std::size_t>(rows));
    Jet* r = residual_jets.data();
    Jet x[kStateSize];
    interval_.propagate_seeded(blocks, r, x);
    if (!interval_.last) interval_.continuity(x, blocks + kStateBlocks + 1, r + continuity_row);
    for (int k = 0; k < rows; ++k) residuals[k] = r[k].a;

    // Node j's blocks after the position, and theta: straight from the lanes.
    lane = 0;
    for (int b = 1; b <= kStateBlocks; ++b) {
      const int size = b < kStateBlocks ? Interval::kBlockSize[b] : kThetaSize;
      if (jacobians[b] != nullptr) {
        for (int k = 0; k < rows; ++k) {
          for (int i = 0; i < size; ++i) jacobians[b][k * size + i] = r[k].v[lane + i];
        }
      }
      lane += size;
    }
    // Node j's position: the weight on each unrejected position row.
    if (jacobians[0] != nullptr) {
      double* J = jacobians[0];
      std::fill(J, J + 3 * rows, 0.0);
      for (std::size_t s = interval_.begin; s < interval_.end; ++s) {
        if (interval_.rejected && (*interval_.rejected)[s]) continue;
        const int row = Interval::kPerSample * static_cast<int>(s - interval_.begin);
        for (int i = 0; i < 3; ++i) J[(row + i) * 3 + i] = interval_.position_weight();
      }
      for (int i = 0; !interval_.last && i < 3; ++i) {
        J[(continuity_row + i) * 3 + i] = interval_.position_weight() * interval_.continuity_weight;
      }
    }
    // Node j + 1: the continuity alone, differentiated with respect to it at the integrated state.
    if (!interval_.last) {
      using NodeJet = ceres::Jet<double, kStateSize>;
      NodeJet prediction[kStateSize], seeded[kStateSize], c[Interval::kPerSample];
      const NodeJet* next_blocks[kStateBlocks];
      for (int i = 0; i < kStateSize; ++i) prediction[i] = NodeJet(x[i].a);
      offset = 0;
      for (int b = 0; b < kStateBlocks; ++b) {
        for (int i = 0; i < Interval::kBlockSize[b]; ++i) seeded[offset + i] = NodeJet(parameters[kStateBlocks + 1 + b][i], offset + i);
        next_blocks[b] = seeded + offset;
        offset += Interval::kBlockSize[b];
      }
      interval_.continuity(prediction, next_blocks, c);
      offset = 0;
      for (int b = 0; b < kStateBlocks; ++b) {
        const int size = Interval::kBlockSize[b];
        if (double* J = jacobians[kStateBlocks + 1 + b]; J != nullptr) {
          std::fill(J, J + size * rows, 0.0);
          for (int k = 0; k < Interval::kPerSample; ++k) {
            for (int i = 0; i < size; ++i) J[(continuity_row + k) * size + i] = c[k].v[offset + i];
          }
        }
        offset += size;
      }
    }
    return true;
  }

 private:
  Interval interval_;
};

/// IntervalCost for the model's parameter count (Model::parameter_count(): 4, 5, 7 or 8), owned by the
/// caller; any other count is a programming error (AEROBAT_ASSERT).
template <typename Interval>
ceres::CostFunction* interval_cost(const Interval& interval, int parameter_count) {
  switch (parameter_count) {
    case 4: return new IntervalCost<Interval, 4>(interval);
    case 5: return new IntervalCost<Interval, 5>(interval);
    case 7: return new IntervalCost<Interval, 7>(interval);
    case 8: return new IntervalCost<Interval, 8>(interval);
    default: AEROBAT_ASSERT(false, "no interval cost for " << parameter_count << " parameters"); return nullptr;
  }
}

}  // namespace aerobat::identification::shooting
