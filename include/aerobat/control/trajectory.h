// Reference trajectories for the tracking controller: position in the inertial NED frame with analytic
// derivatives to fourth order (the controller differentiates the desired acceleration twice), and the
// heading beta of the body y axis projected on the horizontal plane with two derivatives (thesis ch. 6).
#pragma once

#include <Eigen/Core>
#include <array>
#include <memory>
#include <string>
#include <vector>

namespace aerobat::control {

/// p_r and its first four time derivatives [m, m/s, m/s^2, m/s^3, m/s^4] in I (NED), and beta
/// [rad, rad/s, rad/s^2].
struct TrajectorySample {
  std::array<Eigen::Vector3d, 5> p_I;  ///< p_I[k] = d^k p_r / dt^k
  std::array<double, 3> beta_rad;      ///< beta_rad[k] = d^k beta / dt^k
};

class Trajectory {
 public:
  virtual ~Trajectory() = default;
  /// Reference at time t [s] (t < 0 and t > duration are clamped to the ends for piecewise ones).
  virtual TrajectorySample sample(double t_s) const = 0;
  virtual double duration_s() const = 0;
  virtual std::string name() const = 0;
};

/// Circular helix about a vertical axis: p = c + (r cos wt, r sin wt, -climb t) in NED, with beta the
/// horizontal velocity's heading + 90 deg (the wings-level coordinated heading of the body y axis), so
/// beta = w t + beta_0.
class HelixTrajectory final : public Trajectory {
 public:
  /// @param centre_I_m  centre of the circle at t = 0; @param radius_m > 0; @param rate_radps turn rate
  ///        (positive: clockwise seen from above, i.e. a right turn in NED); @param climb_mps upward speed
  HelixTrajectory(const Eigen::Vector3d& centre_I_m, double radius_m, double rate_radps, double climb_mps,
                  double duration_s);
  TrajectorySample sample(double t_s) const override;
  double duration_s() const override { return duration_s_; }
  std::string name() const override { return "helix"; }

 private:
  Eigen::Vector3d centre_;
  double radius_, rate_, climb_, duration_s_;
};

/// One polynomial piece of degree 9 per axis (and for beta) on [t0, t0 + T], built from the values and
/// first four derivatives at both ends (Hermite interpolation), so consecutive pieces that share their
/// end conditions join with four continuous derivatives.
struct HermiteSegment {
  double t0_s = 0.0, duration_s = 0.0;
  std::array<Eigen::Matrix<double, 10, 1>, 4> coefficients;  ///< x, y, z, beta in powers of (t - t0) / duration_s
};

/// Boundary conditions of a segment: value and four derivatives of x, y, z, beta.
struct Knot {
  std::array<Eigen::Vector3d, 5> p_I;
  std::array<double, 5> beta_rad{};
  static Knot at_rest(const Eigen::Vector3d& p_I_m, double beta_rad);
};

HermiteSegment hermite_segment(double t0_s, double duration_s, const Knot& start, const Knot& end);

/// A sequence of Hermite segments covering [0, duration].
class PiecewiseTrajectory final : public Trajectory {
 public:
  PiecewiseTrajectory(std::string name, std::vector<HermiteSegment> segments);
  TrajectorySample sample(double t_s) const override;
  double duration_s() const override;
  std::string name() const override { return name_; }
  const std::vector<HermiteSegment>& segments() const { return segments_; }

 private:
  std::string name_;
  std::vector<HermiteSegment> segments_;
  /// Per segment, what sample() needs of it, computed once here (the same operations as before, so the
  /// samples are the same bit for bit): std::pow(duration_s, k), k = 0..4 (d^k/dt^k = duration_s^-k
  /// d^k/ds^k; pow was a third of the closed loop's sampling time), and the Horner coefficients of the
  /// k-th derivative in s, n (n-1) ... (n-k+1) c_n, of x, y, z and beta.
  struct SegmentTables {
    std::array<double, 5> duration_powers{};
    std::array<std::array<Eigen::Matrix<double, 10, 1>, 5>, 4> derivative_coefficients;  ///< [x y z beta][k][n]
  };
  std::vector<SegmentTables> tables_;
};

/// A waypoint: where to be, the heading beta there, how long to hold, and how long the transition to
/// the next waypoint takes.
struct Waypoint {
  Eigen::Vector3d p_I_m = Eigen::Vector3d::Zero();
  double beta_rad = 0.0;
  double hold_s = 0.0;        ///< >= 0
  double transition_s = 2.0;  ///< > 0, time to reach the next waypoint (ignored for the last)
};

/// Rest-to-rest transitions between held waypoints (all derivatives zero at each waypoint).
/// @throws InputError if there are no waypoints, or a hold or transition time is invalid.
std::unique_ptr<PiecewiseTrajectory> waypoint_trajectory(const std::vector<Waypoint>& waypoints,
                                                         const std::string& name = "waypoints");

/// Thesis sec. 5.3: hover at `from` for 4 s, accelerate, cruise at constant velocity, decelerate, and
/// hover at `to` from 8 s on (until `end_s`). Heading constant.
std::unique_ptr<PiecewiseTrajectory> hover_to_hover_trajectory(const Eigen::Vector3d& from_I_m,
                                                               const Eigen::Vector3d& to_I_m, double beta_rad,
                                                               double end_s = 14.0);

/// Thesis sec. 6.3: four points (corners of a square of side `side_m` at altitude), each held 10 s while
/// beta turns 90 deg smoothly, with rest-to-rest transitions of `transition_s` between them.
std::unique_ptr<PiecewiseTrajectory> four_point_hover_trajectory(const Eigen::Vector3d& first_I_m, double side_m,
                                                                 double transition_s = 5.0);

}  // namespace aerobat::control
