#include "aerobat/control/trajectory.h"

#include <Eigen/LU>
#include <algorithm>
#include <cmath>

#include "aerobat/error.h"
#include "aerobat/math/scalar.h"

namespace aerobat::control {

namespace {

/// d^k/dt^k of t^n at t: n!/(n-k)! t^(n-k).
double power_derivative(int n, int k, double t) {
  if (k > n) return 0.0;
  double factor = 1.0;
  for (int i = 0; i < k; ++i) factor *= n - i;
  return factor * std::pow(t, n - k);
}

/// Coefficients c_0..c_9 of the degree-9 polynomial in the normalised time s = tau / T in [0, 1] with the
/// given value and four derivatives (with respect to tau) at tau = 0 and tau = T. Solving on [0, 1]
/// keeps the 10 x 10 system's condition number independent of T: on [0, T] its entries range over
/// T^0..T^9, which for T = 100 s loses every digit (issue 13). d^k/dtau^k = T^-k d^k/ds^k.
Eigen::Matrix<double, 10, 1> hermite9(double T, const std::array<double, 5>& start, const std::array<double, 5>& end) {
  Eigen::Matrix<double, 10, 10> A = Eigen::Matrix<double, 10, 10>::Zero();
  Eigen::Matrix<double, 10, 1> b;
  double T_k = 1.0;  // T^k
  for (int k = 0; k < 5; ++k) {
    for (int n = 0; n < 10; ++n) {
      A(k, n) = power_derivative(n, k, 0.0);
      A(5 + k, n) = power_derivative(n, k, 1.0);
    }
    b[k] = start[k] * T_k;
    b[5 + k] = end[k] * T_k;
    T_k *= T;
  }
  return A.fullPivLu().solve(b);
}

/// d^k/dtau^k at tau of the polynomial in s = tau / T whose coefficients hermite9 returned; T_k =
/// std::pow(T, k), which PiecewiseTrajectory keeps for each segment.
/// The k-th derivative's coefficients in powers of s: n (n-1) ... (n-k+1) c_n at n >= k (0 below).
Eigen::Matrix<double, 10, 1> derivative_coefficients(const Eigen::Matrix<double, 10, 1>& c, int k) {
  Eigen::Matrix<double, 10, 1> d = Eigen::Matrix<double, 10, 1>::Zero();
  for (int n = 9; n >= k; --n) {
    double factor = 1.0;
    for (int i = 0; i < k; ++i) factor *= n - i;
    d[n] = factor * c[n];
  }
  return d;
}

/// The k-th time derivative at tau of a segment of duration T (T_k = T^k), by Horner's rule on the
/// k-th derivative's coefficients d (derivative_coefficients).
double evaluate(const Eigen::Matrix<double, 10, 1>& d, int k, double tau, double T, double T_k) {
  const double s = tau / T;
  double value = 0.0;
  for (int n = 9; n >= k; --n) value = value * s + d[n];
  return value / T_k;
}

}  // namespace

HelixTrajectory::HelixTrajectory(const Eigen::Vector3d& centre, double radius, double rate, double climb, double duration)
    : centre_(centre), radius_(radius), rate_(rate), climb_(climb), duration_s_(duration) {
  if (!(radius > 0.0)) throw InputError("", 0, "helix.radius_m", "must be > 0", std::to_string(radius));
  if (!(rate != 0.0) || !std::isfinite(rate)) throw InputError("", 0, "helix.rate_radps", "must be finite and non-zero", std::to_string(rate));
  if (!std::isfinite(climb)) throw InputError("", 0, "helix.climb_mps", "must be finite", std::to_string(climb));
  if (!(duration > 0.0)) throw InputError("", 0, "helix.duration_s", "must be > 0", std::to_string(duration));
}

TrajectorySample HelixTrajectory::sample(double t) const {
  TrajectorySample s;
  double w_k = 1.0;  // rate^k
  for (int k = 0; k < 5; ++k) {
    // d^k/dt^k (cos wt, sin wt) = w^k (cos(wt + k pi/2), sin(wt + k pi/2)).
    const double ck = std::cos(rate_ * t + k * math::kHalfPi), sk = std::sin(rate_ * t + k * math::kHalfPi);
    s.p_I[k] = Eigen::Vector3d(radius_ * w_k * ck, radius_ * w_k * sk, 0.0);
    w_k *= rate_;
  }
  s.p_I[0] += centre_ + Eigen::Vector3d(0.0, 0.0, -climb_ * t);
  s.p_I[1].z() = -climb_;
  // Velocity heading at t = 0 is atan2(r w, 0) = +-90 deg; it then turns at w.
  const double heading0 = std::atan2(rate_ > 0 ? 1.0 : -1.0, 0.0);
  s.beta_rad = {heading0 + math::kHalfPi + rate_ * t, rate_, 0.0};
  return s;
}

Knot Knot::at_rest(const Eigen::Vector3d& p, double beta) {
  Knot k;
  k.p_I = {p, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};
  k.beta_rad = {beta, 0.0, 0.0, 0.0, 0.0};
  return k;
}

HermiteSegment hermite_segment(double t0, double T, const Knot& a, const Knot& b) {
  AEROBAT_ASSERT(T > 0.0, "segment duration " << T);
  HermiteSegment seg;
  seg.t0_s = t0;
  seg.duration_s = T;
  for (int axis = 0; axis < 3; ++axis) {
    std::array<double, 5> start{}, end{};
    for (int k = 0; k < 5; ++k) {
      start[k] = a.p_I[k][axis];
      end[k] = b.p_I[k][axis];
    }
    seg.coefficients[axis] = hermite9(T, start, end);
  }
  seg.coefficients[3] = hermite9(T, a.beta_rad, b.beta_rad);
  return seg;
}

PiecewiseTrajectory::PiecewiseTrajectory(std::string name, std::vector<HermiteSegment> segments)
    : name_(std::move(name)), segments_(std::move(segments)) {
  AEROBAT_ASSERT(!segments_.empty(), "a piecewise trajectory needs a segment");
  for (const HermiteSegment& seg : segments_) {
    SegmentTables tables;
    for (std::size_t k = 0; k < 5; ++k) {
      tables.duration_powers[k] = std::pow(seg.duration_s, static_cast<int>(k));
      for (std::size_t q = 0; q < 4; ++q) {
        tables.derivative_coefficients[q][k] = derivative_coefficients(seg.coefficients[q], static_cast<int>(k));
      }
    }
    tables_.push_back(tables);
  }
}

double PiecewiseTrajectory::duration_s() const { return segments_.back().t0_s + segments_.back().duration_s; }

TrajectorySample PiecewiseTrajectory::sample(double t) const {
  // The last segment starting at or before t (the first one for t < 0).
  auto it = std::upper_bound(segments_.begin(), segments_.end(), t,
                             [](double time, const HermiteSegment& s) { return time < s.t0_s; });
  const std::size_t index = it == segments_.begin() ? 0 : static_cast<std::size_t>(it - segments_.begin()) - 1;
  const HermiteSegment& seg = segments_[index];
  const SegmentTables& tables = tables_[index];
  const std::array<double, 5>& powers = tables.duration_powers;
  const double tau = std::clamp(t - seg.t0_s, 0.0, seg.duration_s);
  TrajectorySample s;
  for (std::size_t k = 0; k < 5; ++k) {
    const double T_k = powers[k];
    for (std::size_t axis = 0; axis < 3; ++axis) {
      s.p_I[k][static_cast<Eigen::Index>(axis)] =
          evaluate(tables.derivative_coefficients[axis][k], static_cast<int>(k), tau, seg.duration_s, T_k);
    }
  }
  for (std::size_t k = 0; k < 3; ++k) {
    s.beta_rad[k] = evaluate(tables.derivative_coefficients[3][k], static_cast<int>(k), tau, seg.duration_s, powers[k]);
  }
  if (t > duration_s() || t < 0.0) {  // clamped: at rest beyond the ends
    for (int k = 1; k < 5; ++k) s.p_I[k].setZero();
    s.beta_rad[1] = s.beta_rad[2] = 0.0;
  }
  return s;
}

std::unique_ptr<PiecewiseTrajectory> waypoint_trajectory(const std::vector<Waypoint>& points, const std::string& name) {
  if (points.empty()) throw InputError("", 0, "waypoints", "needs at least one waypoint");
  std::vector<HermiteSegment> segments;
  double t = 0.0;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const Waypoint& w = points[i];
    const std::string field = "waypoints[" + std::to_string(i) + "]";
    if (!w.p_I_m.allFinite() || !std::isfinite(w.beta_rad)) throw InputError("", 0, field, "must be finite");
    if (!(w.hold_s >= 0.0) || !std::isfinite(w.hold_s)) throw InputError("", 0, field + ".hold_s", "must be >= 0", std::to_string(w.hold_s));
    const Knot here = Knot::at_rest(w.p_I_m, w.beta_rad);
    if (w.hold_s > 0.0) {
      segments.push_back(hermite_segment(t, w.hold_s, here, here));
      t += w.hold_s;
    }
    if (i + 1 == points.size()) break;
    if (!(w.transition_s > 0.0) || !std::isfinite(w.transition_s)) {
      throw InputError("", 0, field + ".transition_s", "must be > 0", std::to_string(w.transition_s));
    }
    segments.push_back(hermite_segment(t, w.transition_s, here, Knot::at_rest(points[i + 1].p_I_m, points[i + 1].beta_rad)));
    t += w.transition_s;
  }
  if (segments.empty()) segments.push_back(hermite_segment(0.0, 1.0, Knot::at_rest(points[0].p_I_m, points[0].beta_rad),
                                                           Knot::at_rest(points[0].p_I_m, points[0].beta_rad)));
  return std::make_unique<PiecewiseTrajectory>(name, std::move(segments));
}

std::unique_ptr<PiecewiseTrajectory> hover_to_hover_trajectory(const Eigen::Vector3d& from, const Eigen::Vector3d& to,
                                                               double beta, double end_s) {
  // 4 s hold, then 4 s of transition: 1 s accelerating, 2 s at constant velocity V, 1 s decelerating.
  // Each ramp is a rest-to-cruise Hermite piece; its distance is V T_ramp / 2 by symmetry of the ramp.
  constexpr double kHold = 4.0, kRamp = 1.0, kCruise = 2.0;
  const Eigen::Vector3d distance = to - from;
  const Eigen::Vector3d V = distance / (kCruise + kRamp);  // ramps cover V * kRamp / 2 each
  Knot start = Knot::at_rest(from, beta), end = Knot::at_rest(to, beta);
  Knot cruise_in = Knot::at_rest(from + V * (kRamp / 2), beta);
  cruise_in.p_I[1] = V;
  Knot cruise_out = Knot::at_rest(to - V * (kRamp / 2), beta);
  cruise_out.p_I[1] = V;
  std::vector<HermiteSegment> segments;
  segments.push_back(hermite_segment(0.0, kHold, start, start));
  segments.push_back(hermite_segment(kHold, kRamp, start, cruise_in));
  segments.push_back(hermite_segment(kHold + kRamp, kCruise, cruise_in, cruise_out));
  segments.push_back(hermite_segment(kHold + kRamp + kCruise, kRamp, cruise_out, end));
  const double hover_from = kHold + 2 * kRamp + kCruise;  // 8 s
  if (end_s > hover_from) segments.push_back(hermite_segment(hover_from, end_s - hover_from, end, end));
  return std::make_unique<PiecewiseTrajectory>("hover_to_hover", std::move(segments));
}

std::unique_ptr<PiecewiseTrajectory> four_point_hover_trajectory(const Eigen::Vector3d& first, double side,
                                                                 double transition_s) {
  if (!(side > 0.0)) throw InputError("", 0, "four_point_hover.side_m", "must be > 0", std::to_string(side));
  // Corners in order north, east, south, west of the first; at each, hold 10 s: 2.5 s still, 5 s turning
  // beta by 90 deg (rest to rest), 2.5 s still.
  constexpr double kStill = 2.5, kTurn = 5.0;
  const Eigen::Vector3d corners[4] = {first, first + Eigen::Vector3d(side, 0, 0), first + Eigen::Vector3d(side, side, 0),
                                      first + Eigen::Vector3d(0, side, 0)};
  std::vector<HermiteSegment> segments;
  double t = 0.0, beta = 0.0;
  for (int i = 0; i < 4; ++i) {
    const Knot before = Knot::at_rest(corners[i], beta);
    const Knot after = Knot::at_rest(corners[i], beta + math::kHalfPi);
    segments.push_back(hermite_segment(t, kStill, before, before));
    segments.push_back(hermite_segment(t + kStill, kTurn, before, after));
    segments.push_back(hermite_segment(t + kStill + kTurn, kStill, after, after));
    t += 2 * kStill + kTurn;
    beta += math::kHalfPi;
    if (i < 3) {
      segments.push_back(hermite_segment(t, transition_s, after, Knot::at_rest(corners[i + 1], beta)));
      t += transition_s;
    }
  }
  return std::make_unique<PiecewiseTrajectory>("four_point_hover", std::move(segments));
}

}  // namespace aerobat::control
