#include "aerobat/dynamics/integrator.h"

#include <algorithm>
#include <array>
#include <limits>

#include "aerobat/error.h"
#include "aerobat/io/checks.h"

namespace aerobat::dynamics {

namespace {

using Vector13 = Eigen::Matrix<double, 13, 1>;

Vector13 pack(const RigidBodyState& s) {
  Vector13 x;
  x << s.p_I_m, s.q_IB.w(), s.q_IB.x(), s.q_IB.y(), s.q_IB.z(), s.v_B_mps, s.w_B_radps;
  return x;
}

RigidBodyState unpack(const Vector13& x) {
  RigidBodyState s;
  s.p_I_m = x.segment<3>(0);
  s.q_IB = Eigen::Quaterniond(x[3], x[4], x[5], x[6]);
  s.v_B_mps = x.segment<3>(7);
  s.w_B_radps = x.segment<3>(10);
  return s;
}

Vector13 pack(const StateDerivative& d) {
  Vector13 x;
  x << d.p_dot_I_mps, d.q_dot, d.v_dot_B_mps2, d.w_dot_B_radps2;
  return x;
}

// Dormand-Prince 5(4) tableau.
constexpr std::array<double, 7> kC = {0.0, 1.0 / 5, 3.0 / 10, 4.0 / 5, 8.0 / 9, 1.0, 1.0};
constexpr double kA[7][6] = {
    {},
    {1.0 / 5},
    {3.0 / 40, 9.0 / 40},
    {44.0 / 45, -56.0 / 15, 32.0 / 9},
    {19372.0 / 6561, -25360.0 / 2187, 64448.0 / 6561, -212.0 / 729},
    {9017.0 / 3168, -355.0 / 33, 46732.0 / 5247, 49.0 / 176, -5103.0 / 18656},
    {35.0 / 384, 0.0, 500.0 / 1113, 125.0 / 192, -2187.0 / 6784, 11.0 / 84}};
constexpr std::array<double, 7> kB5 = {35.0 / 384, 0.0, 500.0 / 1113, 125.0 / 192, -2187.0 / 6784, 11.0 / 84, 0.0};
constexpr std::array<double, 7> kB4 = {5179.0 / 57600, 0.0, 7571.0 / 16695, 393.0 / 640, -92097.0 / 339200,
                                       187.0 / 2100, 1.0 / 40};

}  // namespace

void AdaptiveOptions::validate() const {
  io::require_within("relative_tolerance", relative_tolerance, 0.0, true, 1.0, true);
  io::require_finite_non_negative("absolute_tolerance", absolute_tolerance);
  io::require_finite_positive("min_step_s", min_step_s);
  if (!(std::isfinite(max_step_s) && max_step_s >= min_step_s)) {
    throw InputError("", 0, "max_step_s", "must be finite and >= min_step_s (" + io::number_text(min_step_s) + " s)",
                     io::number_text(max_step_s));
  }
  io::require_within("initial_step_s", initial_step_s, min_step_s, false, max_step_s, false);
  io::require_count("max_steps", max_steps, 1, std::numeric_limits<long long>::max());
}

AdaptiveResult integrate_adaptive(const DynamicsFunction& f, double t0, const RigidBodyState& x0, double t1,
                                  const AdaptiveOptions& o) {
  o.validate();
  AdaptiveResult result;
  Vector13 x = pack(x0);
  double t = t0;
  double h = std::min(o.initial_step_s, t1 - t0);
  std::array<Vector13, 7> k;
  while (t < t1) {
    if (result.accepted + result.rejected >= o.max_steps || h < o.min_step_s) {
      result.state = unpack(x);
      return result;
    }
    h = std::min(h, t1 - t);
    for (int s = 0; s < 7; ++s) {
      Vector13 stage = x;
      for (int j = 0; j < s; ++j) stage += h * kA[s][j] * k[j];
      k[s] = pack(f(t + kC[s] * h, unpack(stage)));
    }
    Vector13 x5 = x, x4 = x;
    for (int s = 0; s < 7; ++s) {
      x5 += h * kB5[s] * k[s];
      x4 += h * kB4[s] * k[s];
    }
    const Vector13 scale = (o.absolute_tolerance + o.relative_tolerance * x.cwiseAbs().cwiseMax(x5.cwiseAbs()).array()).matrix();
    const double error = ((x5 - x4).cwiseQuotient(scale)).lpNorm<Eigen::Infinity>();
    if (!std::isfinite(error)) {
      result.state = unpack(x);
      return result;
    }
    if (error <= 1.0) {
      t += h;
      x = x5;
      x.segment<4>(3).normalize();
      ++result.accepted;
    } else {
      ++result.rejected;
    }
    const double factor = error > 0.0 ? 0.9 * std::pow(error, -0.2) : 5.0;
    h = std::min(o.max_step_s, h * std::clamp(factor, 0.2, 5.0));
  }
  result.state = unpack(x);
  result.ok = true;
  return result;
}

}  // namespace aerobat::dynamics
