// The classical fourth-order Runge-Kutta step (docs/references.md, Hairer, Norsett and Wanner): the one
// RK4 of the library. The plant (dynamics/integrator.h), the closed loop (simulation/closed_loop.cc)
// and the identification's output error (identification/shooting.h) each supply their state's algebra
// and call it. Part of the math leaf: includes nothing of the library.
//
// Butcher tableau: c = (0, 1/2, 1/2, 1), a_21 = a_32 = 1/2, a_43 = 1, b = (1, 2, 2, 1) / 6.
#pragma once

#include <array>
#include <cstddef>
#include <utility>

namespace aerobat::math {

/// One step of size h [s] from (t, x).
/// - `f(stage, t_stage, x_stage)` returns the derivative at stage 0..3 (the start, the two midpoints,
///   the end); a caller whose inputs are held or interpolated per stage picks them by the index.
/// - `advance(x, k, c)` returns x + c k in the state's own space (a quaternion is left unnormalised:
///   the caller renormalises the result).
/// - `weighted_sum(k1, k2, k3, k4)` returns k1 + 2 (k2 + k3) + k4 (rk4_weighted_sum below).
/// The result is advance(x, weighted_sum(k1, k2, k3, k4), h / 6).
template <typename State, typename F, typename Advance, typename Sum>
State rk4_step(double t, const State& x, double h, const F& f, const Advance& advance, const Sum& weighted_sum) {
  const auto k1 = f(0, t, x);
  const auto k2 = f(1, t + 0.5 * h, advance(x, k1, 0.5 * h));
  const auto k3 = f(2, t + 0.5 * h, advance(x, k2, 0.5 * h));
  const auto k4 = f(3, t + h, advance(x, k3, h));
  return advance(x, weighted_sum(k1, k2, k3, k4), h / 6.0);
}

/// k1 + 2 (k2 + k3) + k4 for a scalar or a fixed-size Eigen vector (evaluated into V).
template <typename V>
V rk4_weighted_sum(const V& k1, const V& k2, const V& k3, const V& k4) {
  return V(k1 + 2.0 * (k2 + k3) + k4);
}

namespace detail {
// Built element by element in the array's initialiser: a Jet's default constructor zero-fills its
// lanes, which a loop over a default-constructed array would pay for once more per stage.
template <typename S, std::size_t N, std::size_t... I>
std::array<S, N> weighted_sum(const std::array<S, N>& k1, const std::array<S, N>& k2, const std::array<S, N>& k3,
                              const std::array<S, N>& k4, std::index_sequence<I...>) {
  return {{(k1[I] + S(2) * (k2[I] + k3[I]) + k4[I])...}};
}
template <typename S, std::size_t N, std::size_t... I>
std::array<S, N> advance(const std::array<S, N>& x, const std::array<S, N>& k, const S& c, std::index_sequence<I...>) {
  return {{(x[I] + c * k[I])...}};
}
}  // namespace detail

/// The same for an array of scalars S (double or ceres::Jet), with the weight as an S.
template <typename S, std::size_t N>
std::array<S, N> rk4_weighted_sum(const std::array<S, N>& k1, const std::array<S, N>& k2, const std::array<S, N>& k3,
                                  const std::array<S, N>& k4) {
  return detail::weighted_sum(k1, k2, k3, k4, std::make_index_sequence<N>{});
}

/// x + c k for an array of scalars S, with the step as an S.
template <typename S, std::size_t N>
std::array<S, N> rk4_advance(const std::array<S, N>& x, const std::array<S, N>& k, double c) {
  return detail::advance(x, k, S(c), std::make_index_sequence<N>{});
}

}  // namespace aerobat::math
