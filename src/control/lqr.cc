#include "aerobat/control/lqr.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "aerobat/dynamics/rigid_body.h"
#include "aerobat/dynamics/state.h"
#include "aerobat/error.h"
#include "aerobat/io/checks.h"
#include "aerobat/math/riccati.h"
#include "aerobat/math/so3.h"

namespace aerobat::control {

namespace {

using Eigen::Matrix3d;
using Eigen::Vector3d;
using math::hat;
namespace ix = lqr_index;

constexpr double kGravity = dynamics::kStandardGravity_mps2;

/// The largest |flight-path angle| of a trim or a grid [rad] (60 deg): beyond it "flight along a path"
/// at speed is a near-vertical climb the schedule does not mean to cover.
constexpr double kMaxFlightPath_rad = 1.0471975511965976;

/// d h_r / dT [kg m^2/(s N)]: the rotor speed is proportional to sqrt(T) (T = C_T rho n^2 D^4), so
/// d h_r / dT = h_r / (2 T); 0 without thrust (no rotor speed there either).
Vector3d rotor_momentum_d_dT(const dynamics::PropellerModel& rotor, double thrust_N) {
  if (!(thrust_N > 0.0)) return Vector3d::Zero();
  return rotor.rotor_angular_momentum_B(thrust_N) / (2.0 * thrust_N);
}

Matrix3d heading_frame(double beta_rad) {
  return Eigen::AngleAxisd(beta_rad - math::kHalfPi, Vector3d::UnitZ()).toRotationMatrix();
}

}  // namespace

LqrTrim lqr_trim(const LqrPlant& plant, double speed_mps, double flight_path_rad, double turn_rate_radps) {
  io::require_finite_non_negative("speed_mps", speed_mps);
  io::require_within("flight_path_rad", flight_path_rad, -kMaxFlightPath_rad, false, kMaxFlightPath_rad, false);
  if (!std::isfinite(turn_rate_radps) || (turn_rate_radps != 0.0 && flight_path_rad != 0.0)) {
    throw InputError("", 0, "turn_rate_radps", "must be finite, and 0 unless the flight-path angle is 0",
                     io::number_text(turn_rate_radps));
  }
  const double m = plant.model.mass_kg;
  LqrTrim t;
  t.speed_mps = speed_mps;
  t.flight_path_rad = flight_path_rad;
  t.turn_rate_radps = turn_rate_radps;
  const Vector3d u_H = speed_mps * Vector3d(std::cos(flight_path_rad), 0.0, -std::sin(flight_path_rad));
  const Vector3d Omega_H(0.0, 0.0, turn_rate_radps);
  t.acceleration_H_mps2 = Omega_H.cross(u_H);
  LookupRequest request;
  request.force_I_N.value = m * (t.acceleration_H_mps2 - Vector3d(0.0, 0.0, kGravity));
  request.velocity_I_mps.value = u_H;
  request.beta_rad = {math::kHalfPi, 0.0, 0.0};  // H's own heading: north
  BetaCoordinatedLookup rule;
  const LookupResult L = rule.lookup(request, plant.model);
  if (!L.converged || !L.feasible) {
    throw NumericalError("LQR trim at " + io::number_text(speed_mps) + " m/s, flight path " +
                         io::number_text(flight_path_rad) + " rad, turn rate " + io::number_text(turn_rate_radps) +
                         " rad/s: the look-up " + (L.converged ? "needs negative thrust" : "did not converge"));
  }
  // The schedule means coordinated flight nose first: the bank that tilts the lift into the turn, and
  // the body x axis ahead of the velocity's normal plane. Where no such trim has positive thrust (a
  // descent steeper than the glide angle) the look-up still finds a root: tail first, the propeller
  // braking the descent.
  const double bank_rad = std::atan2(L.R_d(2, 1), L.R_d(1, 1));
  const double coordinated_bank_rad = std::atan2(t.acceleration_H_mps2.y(), kGravity);
  const bool nose_first = speed_mps == 0.0 || L.R_d.col(0).dot(u_H) > 0.0;
  if (!(std::abs(bank_rad - coordinated_bank_rad) <= kLqrTrimBankTolerance_rad) || !nose_first) {
    throw NumericalError("LQR trim at " + io::number_text(speed_mps) + " m/s, flight path " +
                         io::number_text(flight_path_rad) + " rad, turn rate " + io::number_text(turn_rate_radps) +
                         " rad/s: no coordinated nose-first trim with positive thrust (the look-up's banks " +
                         io::number_text(bank_rad) + " rad, coordinated " + io::number_text(coordinated_bank_rad) +
                         " rad, nose " + (nose_first ? "first" : "behind") +
                         "; a descent steeper than the glide angle needs negative thrust)");
  }
  t.R_HD = L.R_d;
  t.thrust_N = L.T_d;
  t.v_B_mps = L.R_d.transpose() * u_H;
  t.w_B_radps = L.R_d.transpose() * Omega_H;
  const Matrix3d& J = plant.inertia_B_kg_m2;
  t.moment_B_Nm = t.w_B_radps.cross(J * t.w_B_radps + plant.rotor.rotor_angular_momentum_B(t.thrust_N));
  return t;
}

LqrState lqr_error_dynamics(const LqrPlant& plant, const LqrTrim& trim, const LqrState& x, const LqrInput& u) {
  const Matrix3d& R_HD = trim.R_HD;
  const Matrix3d& J = plant.inertia_B_kg_m2;
  const double m = plant.model.mass_kg;
  const Vector3d Omega_H(0.0, 0.0, trim.turn_rate_radps);
  const Vector3d eps = x.segment<3>(ix::kPosition), eps_v = x.segment<3>(ix::kVelocity);
  const Vector3d psi = R_HD.transpose() * x.segment<3>(ix::kAttitude);
  const Vector3d e_w = R_HD.transpose() * x.segment<3>(ix::kRate);
  const double T = trim.thrust_N + x[ix::kThrust];
  const Matrix3d E = math::exp_so3<double>(psi);  // R_d^T R
  // Body velocity and rate: v = R^T (u_r + e'), w = e_w + R^T R_d w_d.
  const Vector3d v = E.transpose() * (trim.v_B_mps + R_HD.transpose() * eps_v);
  const Vector3d w_d_in_B = E.transpose() * trim.w_B_radps;
  const Vector3d w = e_w + w_d_in_B;
  const Vector3d F = plant.model.force<double>(v, T);
  const Vector3d M = trim.moment_B_Nm + R_HD.transpose() * u.segment<3>(1);
  const Vector3d h_r = plant.rotor.rotor_angular_momentum_B(T);
  const Vector3d w_dot = dynamics::angular_acceleration_B_radps2<double>(J, J.inverse(), w, &h_r, M);
  LqrState dx;
  dx.segment<3>(ix::kPosition) = -Omega_H.cross(eps) + eps_v;
  dx.segment<3>(ix::kVelocity) = -Omega_H.cross(eps_v) + R_HD * E * F / m + Vector3d(0.0, 0.0, kGravity) -
                                 trim.acceleration_H_mps2;
  dx.segment<3>(ix::kAttitude) = R_HD * (math::inverse_right_jacobian<double>(psi) * e_w);
  // e_w' = w' - d/dt (R^T R_d w_d) = w' + e_w x (R^T R_d w_d) (w_d constant at a trim).
  dx.segment<3>(ix::kRate) = R_HD * (w_dot + e_w.cross(w_d_in_B));
  dx[ix::kThrust] = x[ix::kThrustRate];
  dx[ix::kThrustRate] = u[0];
  return dx;
}

LqrLinearisation lqr_linearise(const LqrPlant& plant, const LqrTrim& trim) {
  const Matrix3d& R = trim.R_HD;
  const Matrix3d& J = plant.inertia_B_kg_m2;
  const Matrix3d J_inv = J.inverse();
  const double m = plant.model.mass_kg;
  const Vector3d& v = trim.v_B_mps;
  const Vector3d& w = trim.w_B_radps;
  const double T = trim.thrust_N;
  const Vector3d F = plant.model.force<double>(v, T);
  const Matrix3d D_v = plant.model.d_dw<double>(v, T);
  const Vector3d D_T = plant.model.d_dT<double>(v, T);
  const Matrix3d Omega_hat = hat<double>(Vector3d(0.0, 0.0, trim.turn_rate_radps));
  const Vector3d h = plant.rotor.rotor_angular_momentum_B(T);
  const Vector3d h_T = rotor_momentum_d_dT(plant.rotor, T);
  // delta(w') = Lambda delta(w) + ...: the linearised Euler equation's rate term.
  const Matrix3d Lambda = J_inv * (hat<double>(Vector3d(J * w + h)) - hat<double>(w) * J);
  LqrLinearisation lin;
  LqrA& A = lin.A;
  A.block<3, 3>(ix::kPosition, ix::kPosition) = -Omega_hat;
  A.block<3, 3>(ix::kPosition, ix::kVelocity) = Matrix3d::Identity();
  // v = v_t + R^T eps_v + hat(v_t) psi and R_HD E F = R_HD (F_t - hat(F_t) psi + D_v dv + D_T tau).
  A.block<3, 3>(ix::kVelocity, ix::kVelocity) = -Omega_hat + R * D_v * R.transpose() / m;
  A.block<3, 3>(ix::kVelocity, ix::kAttitude) = R * (-hat<double>(F) + D_v * hat<double>(v)) * R.transpose() / m;
  A.block<3, 1>(ix::kVelocity, ix::kThrust) = R * D_T / m;
  A.block<3, 3>(ix::kAttitude, ix::kRate) = Matrix3d::Identity();
  // delta w = e_w + hat(w_t) psi; e_w' = delta(w') - hat(w_t) e_w.
  A.block<3, 3>(ix::kRate, ix::kRate) = R * (Lambda - hat<double>(w)) * R.transpose();
  A.block<3, 3>(ix::kRate, ix::kAttitude) = R * Lambda * hat<double>(w) * R.transpose();
  A.block<3, 1>(ix::kRate, ix::kThrust) = -R * J_inv * hat<double>(w) * h_T;
  A(ix::kThrust, ix::kThrustRate) = 1.0;
  lin.B(ix::kThrustRate, 0) = 1.0;
  lin.B.block<3, 3>(ix::kRate, 1) = R * J_inv * R.transpose();
  return lin;
}

void LqrWeights::validate() const {
  const std::pair<const char*, double> all[] = {{"position_m", position_m}, {"velocity_mps", velocity_mps},
                                                {"attitude_rad", attitude_rad}, {"rate_radps", rate_radps},
                                                {"thrust_N", thrust_N}, {"thrust_rate_Nps", thrust_rate_Nps},
                                                {"thrust_ddot_Nps2", thrust_ddot_Nps2}, {"moment_Nm", moment_Nm}};
  for (const auto& [name, value] : all) io::require_finite_positive(name, value);
}

Eigen::Matrix<double, kLqrStates, kLqrStates> LqrWeights::Q() const {
  LqrState d;
  d << Vector3d::Constant(position_m), Vector3d::Constant(velocity_mps), Vector3d::Constant(attitude_rad),
      Vector3d::Constant(rate_radps), thrust_N, thrust_rate_Nps;
  Eigen::Matrix<double, kLqrStates, kLqrStates> out = Eigen::Matrix<double, kLqrStates, kLqrStates>::Zero();
  out.diagonal() = d.cwiseAbs2().cwiseInverse();
  return out;
}

Eigen::Matrix<double, kLqrInputs, kLqrInputs> LqrWeights::R() const {
  LqrInput d;
  d << thrust_ddot_Nps2, Vector3d::Constant(moment_Nm);
  Eigen::Matrix<double, kLqrInputs, kLqrInputs> out = Eigen::Matrix<double, kLqrInputs, kLqrInputs>::Zero();
  out.diagonal() = d.cwiseAbs2().cwiseInverse();
  return out;
}

Eigen::MatrixXd lqr_gain(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, const Eigen::MatrixXd& Q,
                         const Eigen::MatrixXd& R) {
  if (R.rows() != R.cols() || R.rows() != B.cols() || !R.allFinite() || !R.isApprox(R.transpose()) ||
      Eigen::LLT<Eigen::MatrixXd>(R).info() != Eigen::Success) {
    throw InputError("", 0, "R", "must be symmetric positive definite, one row per input");
  }
  if (Q.rows() != A.rows() || Q.cols() != A.rows() || !Q.allFinite() || !Q.isApprox(Q.transpose())) {
    throw InputError("", 0, "Q", "must be symmetric, one row per state");
  }
  if (A.rows() != A.cols() || B.rows() != A.rows()) {
    throw InputError("", 0, "B", "must have one row per state of the square A");
  }
  const math::RiccatiSolution s = math::solve_care(A, B, 0.5 * (Q + Q.transpose()), 0.5 * (R + R.transpose()));
  if (!s.converged()) {
    throw NumericalError(std::string("LQR: the Riccati equation has no accepted solution: ") + math::to_string(s.status) +
                         " (relative residual " + io::number_text(s.residual) + ", max Re eig(A - B K) " +
                         io::number_text(s.spectral_abscissa) + ")");
  }
  return R.llt().solve(B.transpose() * s.P);
}

void LqrScheduleGrid::validate() const {
  if (speeds_mps.empty() || speeds_mps.front() != 0.0) {
    throw InputError("", 0, "speeds_mps", "must start at 0 (hover)",
                     speeds_mps.empty() ? "" : io::number_text(speeds_mps.front()));
  }
  for (std::size_t i = 1; i < speeds_mps.size(); ++i) {
    if (!(speeds_mps[i] > speeds_mps[i - 1]) || !std::isfinite(speeds_mps[i])) {
      throw InputError("", 0, "speeds_mps[" + std::to_string(i) + "]", "must be finite and increase",
                       io::number_text(speeds_mps[i]));
    }
  }
  if (flight_paths_rad.empty()) throw InputError("", 0, "flight_paths_rad", "must not be empty");
  for (std::size_t j = 0; j < flight_paths_rad.size(); ++j) {
    const std::string field = "flight_paths_rad[" + std::to_string(j) + "]";
    io::require_within(field, flight_paths_rad[j], -kMaxFlightPath_rad, false, kMaxFlightPath_rad, false);
    if (j > 0 && !(flight_paths_rad[j] > flight_paths_rad[j - 1])) {
      throw InputError("", 0, field, "must increase", io::number_text(flight_paths_rad[j]));
    }
  }
}

LqrDesignPoint lqr_design(const LqrPlant& plant, const LqrTrim& trim, const LqrWeights& weights) {
  LqrDesignPoint p;
  p.trim = trim;
  p.linearisation = lqr_linearise(plant, trim);
  p.K = lqr_gain(p.linearisation.A, p.linearisation.B, weights.Q(), weights.R());
  const LqrA closed = p.linearisation.A - p.linearisation.B * p.K;
  p.spectral_abscissa = closed.eigenvalues().real().maxCoeff();
  return p;
}

LqrSchedule::LqrSchedule(const LqrPlant& plant, LqrScheduleGrid grid, const LqrWeights& weights)
    : grid_(std::move(grid)), weights_(weights) {
  grid_.validate();
  weights_.validate();
  const LqrDesignPoint hover = lqr_design(plant, lqr_trim(plant, 0.0, 0.0), weights_);
  for (const double V : grid_.speeds_mps) {
    for (const double gamma : grid_.flight_paths_rad) {
      points_.push_back(V == 0.0 ? hover : lqr_design(plant, lqr_trim(plant, V, gamma), weights_));
    }
  }
}

LqrGain LqrSchedule::gain(double speed_mps, double flight_path_rad) const {
  // The cell and the weight along one axis, clamped to the grid's ends.
  auto locate = [](const std::vector<double>& nodes, double value, std::size_t* i, double* t) {
    if (nodes.size() == 1 || !(value > nodes.front())) {
      *i = 0;
      *t = 0.0;
      return;
    }
    if (!(value < nodes.back())) {
      *i = nodes.size() - 2;
      *t = 1.0;
      return;
    }
    *i = static_cast<std::size_t>(std::upper_bound(nodes.begin(), nodes.end(), value) - nodes.begin()) - 1;
    *t = (value - nodes[*i]) / (nodes[*i + 1] - nodes[*i]);
  };
  std::size_t i = 0, j = 0;
  double s = 0.0, g = 0.0;
  locate(grid_.speeds_mps, speed_mps, &i, &s);
  locate(grid_.flight_paths_rad, flight_path_rad, &j, &g);
  const std::size_t n_g = grid_.flight_paths_rad.size();
  const std::size_t i1 = std::min(i + 1, grid_.speeds_mps.size() - 1), j1 = std::min(j + 1, n_g - 1);
  auto K = [&](std::size_t a, std::size_t b) -> const LqrGain& { return points_[a * n_g + b].K; };
  return (1.0 - s) * ((1.0 - g) * K(i, j) + g * K(i, j1)) + s * ((1.0 - g) * K(i1, j) + g * K(i1, j1));
}

bool LqrSchedule::covers(double speed_mps, double flight_path_rad) const {
  const std::vector<double>& V = grid_.speeds_mps;
  const std::vector<double>& gamma = grid_.flight_paths_rad;
  return speed_mps >= V.front() && speed_mps <= V.back() && flight_path_rad >= gamma.front() &&
         flight_path_rad <= gamma.back();
}

LqrController::LqrController(const LqrPlant& plant, LqrScheduleGrid grid, LqrWeights weights,
                             std::unique_ptr<LookupRule> lookup)
    : plant_(plant), schedule_(plant, std::move(grid), weights), lookup_(std::move(lookup)) {
  AEROBAT_ASSERT(lookup_ != nullptr, "the LQR needs a look-up rule for its feedforward");
}

LqrController::LqrController(const LqrController& o)
    : plant_(o.plant_), schedule_(o.schedule_), lookup_(o.lookup_->clone()) {}

namespace {

/// The look-up at the reference's own velocity and acceleration: the feedforward's R_d, T_d.
LookupRequest reference_request(const ForceModel& model, const TrajectorySample& ref, const Matrix3d& R_current) {
  const double m = model.mass_kg;
  LookupRequest r;
  r.force_I_N = {m * (ref.p_I[2] - Vector3d(0.0, 0.0, kGravity)), m * ref.p_I[3], m * ref.p_I[4]};
  r.velocity_I_mps = {ref.p_I[1], ref.p_I[2], ref.p_I[3]};
  r.beta_rad = ref.beta_rad;
  r.R_IB_current = R_current;
  return r;
}

}  // namespace

LookupResult LqrController::lookup_only(const TrajectorySample& reference, const ControllerInput& input) const {
  std::unique_ptr<LookupRule> rule = lookup_->clone();
  return rule->lookup(reference_request(plant_.model, reference, input.state.R_IB()), plant_.model);
}

LqrState LqrController::error_state(const TrajectorySample& ref, const ControllerInput& in, const LookupResult& L) const {
  const Matrix3d H = heading_frame(ref.beta_rad[0]);
  const Matrix3d R_HD = H.transpose() * L.R_d;
  const Matrix3d R = in.state.R_IB();
  LqrState x;
  x.segment<3>(ix::kPosition) = H.transpose() * (in.state.p_I_m - ref.p_I[0]);
  x.segment<3>(ix::kVelocity) = H.transpose() * (R * in.state.v_B_mps - ref.p_I[1]);
  x.segment<3>(ix::kAttitude) = R_HD * math::log_so3<double>(Matrix3d(L.R_d.transpose() * R));
  x.segment<3>(ix::kRate) = R_HD * (in.state.w_B_radps - R.transpose() * L.R_d * L.w_d_B);
  x[ix::kThrust] = in.thrust_N - L.T_d;
  x[ix::kThrustRate] = in.thrust_rate_Nps - L.T_d_dot;
  return x;
}

ControllerOutput LqrController::compute(const TrajectorySample& ref, const ControllerInput& in) {
  const LookupResult L = lookup_->lookup(reference_request(plant_.model, ref, in.state.R_IB()), plant_.model);
  const Vector3d& u_r = ref.p_I[1];
  const double V = u_r.norm();
  const double gamma = V > kLqrFlightPathBelowSpeed_mps ? std::atan2(-u_r.z(), u_r.head<2>().norm()) : 0.0;
  if (!std::isfinite(V) || !std::isfinite(gamma)) {
    throw NumericalError("LQR: the reference's speed " + io::number_text(V) + " m/s or flight-path angle " +
                         io::number_text(gamma) + " rad is not finite");
  }
  outside_schedule_ = !schedule_.covers(V, gamma);
  const LqrState x = error_state(ref, in, L);
  const LqrInput du = -schedule_.gain(V, gamma) * x;
  const Matrix3d R_HD = heading_frame(ref.beta_rad[0]).transpose() * L.R_d;
  const Matrix3d& J = plant_.inertia_B_kg_m2;
  // Feedforward: the moment that turns the body as R_d turns at the nominal thrust.
  const Vector3d M_d = J * L.w_d_dot_B + L.w_d_B.cross(J * L.w_d_B + plant_.rotor.rotor_angular_momentum_B(L.T_d));
  ControllerOutput out;
  out.moment_B_Nm = M_d + R_HD.transpose() * du.segment<3>(1);
  out.thrust_ddot_Nps2 = L.T_d_ddot + du[0];
  out.position_error_I_m = in.state.p_I_m - ref.p_I[0];
  out.attitude_error_rad = R_HD.transpose() * x.segment<3>(ix::kAttitude);
  out.acceleration_desired_I_mps2 = ref.p_I[2];
  const Vector3d& w = in.state.w_B_radps;
  const Vector3d h_r = plant_.rotor.rotor_angular_momentum_B(in.thrust_N);
  out.w_dot_command_B_radps2 =
      dynamics::angular_acceleration_B_radps2<double>(J, J.inverse(), w, &h_r, out.moment_B_Nm);
  out.lookup = L;
  return out;
}

}  // namespace aerobat::control
