#include "aerobat/control/backstepping.h"

#include <ceres/jet.h>  // the first-order time derivatives (math/scalar.h only declares Jet)

#include <cmath>

#include "aerobat/error.h"

namespace aerobat::control {

namespace {

using J1 = ceres::Jet<double, 1>;  // first-order time derivative

constexpr double kGravity = dynamics::kStandardGravity_mps2;

/// A matrix or vector with its time derivative as a first-order Jet.
J1 with_rate(double x, double x_dot) {
  J1 out(x, 0);
  out.v[0] = x_dot;
  return out;
}

template <int R, int C>
Eigen::Matrix<J1, R, C> with_rate(const Eigen::Matrix<double, R, C>& x, const Eigen::Matrix<double, R, C>& x_dot) {
  Eigen::Matrix<J1, R, C> out;
  for (int i = 0; i < R; ++i) {
    for (int j = 0; j < C; ++j) out(i, j) = with_rate(x(i, j), x_dot(i, j));
  }
  return out;
}

/// Gauss-Legendre nodes and weights on [0, 1] (4 points: exact for polynomials of degree 7).
constexpr double kNodes[4] = {0.069431844202973712, 0.33000947820757187, 0.66999052179242813, 0.93056815579702629};
constexpr double kWeights[4] = {0.17392742256872693, 0.32607257743127307, 0.32607257743127307, 0.17392742256872693};

}  // namespace

void ControllerGains::validate() const {
  const std::pair<const char*, double> all[] = {{"position_frequency_radps", position_frequency_radps},
                                                {"position_damping", position_damping},
                                                {"k_psi", k_psi}, {"c_psi", c_psi}, {"k_eta", k_eta},
                                                {"k_T", k_T}, {"c_T", c_T}, {"k_zeta", k_zeta},
                                                {"angular_acceleration_gain", angular_acceleration_gain}};
  for (const auto& [name, value] : all) {
    if (!(value > 0.0) || !std::isfinite(value)) {
      throw InputError("", 0, std::string("controller.") + name, "must be finite and > 0", std::to_string(value));
    }
  }
}

BacksteppingController::BacksteppingController(ForceModel model, const Eigen::Matrix3d& inertia,
                                               dynamics::PropellerModel rotor, ControllerGains gains,
                                               std::unique_ptr<LookupRule> lookup)
    : model_(model), J_(inertia), rotor_(std::move(rotor)), gains_(gains), lookup_(std::move(lookup)) {
  gains_.validate();
  AEROBAT_ASSERT(lookup_ != nullptr, "controller needs a look-up rule");
  // Per axis A = [0 1; -kp -kd]; A^T P + P A = -I solved in closed form.
  const double w = gains_.position_frequency_radps;
  const double kp = w * w, kd = 2.0 * gains_.position_damping * w;
  p12_ = 1.0 / (2.0 * kp);
  p22_ = (1.0 + 2.0 * p12_) / (2.0 * kd);
  p11_ = kd * p12_ + kp * p22_;
}

BacksteppingController::BacksteppingController(const BacksteppingController& o)
    : model_(o.model_), J_(o.J_), rotor_(o.rotor_), gains_(o.gains_), lookup_(o.lookup_->clone()),
      moment_model_(o.moment_model_), p11_(o.p11_), p12_(o.p12_), p22_(o.p22_) {}

namespace {

struct Kinematics {
  Eigen::Matrix3d R;
  Eigen::Vector3d u, a, j, w;
};

/// Actual acceleration and jerk of the CG on the simple model (state functions: no input enters).
Kinematics kinematics(const ForceModel& m, const ControllerInput& in) {
  Kinematics k;
  k.R = in.state.R_IB();
  k.w = in.state.w_B_radps;
  k.u = k.R * in.state.v_B_mps;
  const Eigen::Vector3d g(0, 0, kGravity);
  k.a = k.R * m.force<double>(in.state.v_B_mps, in.thrust_N) / m.mass_kg + g;
  const Eigen::Matrix<J1, 3, 3> RJ = with_rate<3, 3>(k.R, k.R * math::hat<double>(k.w));
  const Eigen::Matrix<J1, 3, 1> uJ = with_rate<3, 1>(k.u, k.a);
  const J1 TJ = with_rate(in.thrust_N, in.thrust_rate_Nps);
  const Vec3<J1> Phi = RJ * m.force<J1>(Vec3<J1>(RJ.transpose() * uJ), TJ);
  for (int i = 0; i < 3; ++i) k.j[i] = Phi[i].v[0] / m.mass_kg;
  return k;
}

LookupRequest make_request(const ForceModel& m, const TrajectorySample& ref, const Kinematics& k,
                           const Eigen::Vector3d& e, const Eigen::Vector3d& ed, const Eigen::Vector3d& edd,
                           const Eigen::Vector3d& eddd, double kp, double kd, Eigen::Vector3d* a_d) {
  const Eigen::Vector3d g(0, 0, kGravity);
  *a_d = ref.p_I[2] - kp * e - kd * ed;                 // eq. 4.9
  const Eigen::Vector3d a_d1 = ref.p_I[3] - kp * ed - kd * edd;
  const Eigen::Vector3d a_d2 = ref.p_I[4] - kp * edd - kd * eddd;
  LookupRequest req;
  req.force_I_N = {m.mass_kg * (*a_d - g), m.mass_kg * a_d1, m.mass_kg * a_d2};
  req.velocity_I_mps = {k.u, k.a, k.j};
  req.beta_rad = ref.beta_rad;
  req.R_IB_current = k.R;
  return req;
}

}  // namespace

LookupResult BacksteppingController::lookup_only(const TrajectorySample& ref, const ControllerInput& in) const {
  const Kinematics k = kinematics(model_, in);
  const double w = gains_.position_frequency_radps, kp = w * w, kd = 2.0 * gains_.position_damping * w;
  Eigen::Vector3d a_d;
  const Eigen::Vector3d e = in.state.p_I_m - ref.p_I[0], ed = k.u - ref.p_I[1], edd = k.a - ref.p_I[2],
                        eddd = k.j - ref.p_I[3];
  std::unique_ptr<LookupRule> rule = lookup_->clone();
  return rule->lookup(make_request(model_, ref, k, e, ed, edd, eddd, kp, kd, &a_d), model_);
}

ControllerOutput BacksteppingController::compute(const TrajectorySample& ref, const ControllerInput& in) {
  const ControllerGains& G = gains_;
  const double w = G.position_frequency_radps, kp = w * w, kd = 2.0 * G.position_damping * w;
  const double mass = model_.mass_kg;
  const Kinematics k = kinematics(model_, in);

  // Translational errors and their derivatives (e''' from the actual jerk).
  const Eigen::Vector3d e = in.state.p_I_m - ref.p_I[0], ed = k.u - ref.p_I[1], edd = k.a - ref.p_I[2],
                        eddd = k.j - ref.p_I[3];
  ControllerOutput out;
  out.position_error_I_m = e;
  const LookupRequest request = make_request(model_, ref, k, e, ed, edd, eddd, kp, kd, &out.acceleration_desired_I_mps2);
  const LookupResult L = lookup_->lookup(request, model_);
  out.lookup = L;

  // X, Y and their time derivatives (first-order Jets along the closed-loop flow).
  const Eigen::Matrix<J1, 3, 3> RdJ = with_rate<3, 3>(L.R_d, L.R_d_dot);
  const Eigen::Matrix<J1, 3, 3> RJ = with_rate<3, 3>(k.R, k.R * math::hat<double>(k.w));
  const Eigen::Matrix<J1, 3, 1> uJ = with_rate<3, 1>(k.u, k.a);
  const J1 TdJ = with_rate(L.T_d, L.T_d_dot), TJ = with_rate(in.thrust_N, in.thrust_rate_Nps);
  const Eigen::Matrix<J1, 3, 1> BPg = with_rate<3, 1>(Eigen::Vector3d(p12_ * e + p22_ * ed),
                                                      Eigen::Vector3d(p12_ * ed + p22_ * edd));
  const Vec3<J1> psiJ = math::log_so3<J1>(Mat3<J1>(RdJ.transpose() * RJ));
  const J1 tauJ = TJ - TdJ;
  // X = G_R^T B^T P gamma / m and Y = G_T . B^T P gamma / m with the geodesic R_s = R_d exp(s psi),
  // T_s = T_d + s tau, and
  //   G_R = int_0^1 R_s (-hat(F_b) + dF_b/dw hat(w_s)) ds,   G_T = int_0^1 R_s dF_b/dT ds,   w_s = R_s^T u
  // (d Phi / ds = D_delta Phi(R_s) psi + dPhi/dT tau for Phi = R F_b(R^T u, T)). Only these two
  // contractions of G_R and G_T are used, so the quadrature works on vectors: with
  // b_s = R_s^T B^T P gamma = exp(-s psi) (R_d^T B^T P gamma),
  //   G_R^T B^T P gamma = int F_b x b_s - w_s x (dF_b/dw^T b_s) ds,   G_T . B^T P gamma = int dF_b/dT . b_s ds,
  // and exp(-s psi) v = v - a_s s psi x v + b_s s^2 psi x (psi x v) (Rodrigues) needs the two cross
  // products of each vector once for all nodes. No 3 x 3 product is formed per node; these are the
  // matrix form's sums in another order.
  const Vec3<J1> c = RdJ.transpose() * BPg;
  const Vec3<J1> u_d = RdJ.transpose() * uJ;
  const Vec3<J1> psi_c = psiJ.cross(c), psi_psi_c = psiJ.cross(psi_c);
  const Vec3<J1> psi_u = psiJ.cross(u_d), psi_psi_u = psiJ.cross(psi_u);
  const J1 psi2 = psiJ.squaredNorm();
  Vec3<J1> GRt_BPg = Vec3<J1>::Zero();
  J1 GT_BPg(0.0);
  for (int q = 0; q < 4; ++q) {
    const J1 s(kNodes[q]);
    // exp_so3's coefficients, to rotate vectors without forming the matrix.
    const math::RodriguesCoefficients<J1> r = math::rodrigues_coefficients(J1(s * s * psi2));
    const J1 a_s = r.a * s, b_ss = r.b * s * s;
    const Vec3<J1> b = c - a_s * psi_c + b_ss * psi_psi_c;
    const Vec3<J1> ws = u_d - a_s * psi_u + b_ss * psi_psi_u;
    const J1 Ts = TdJ + s * tauJ;
    const ForceModel::Speeds<J1> speeds = model_.speeds<J1>(ws, Ts);  // shared by F_b and its partials
    const Vec3<J1> F = model_.force_at<J1>(ws, Ts, speeds);
    GRt_BPg += J1(kWeights[q]) * (F.cross(b) - ws.cross(model_.d_dw_transpose_times_at<J1>(ws, speeds, b)));
    GT_BPg += J1(kWeights[q]) * model_.d_dT_at<J1>(ws, speeds).dot(b);
  }
  const Vec3<J1> XJ = GRt_BPg / J1(mass);
  const J1 YJ = GT_BPg / J1(mass);
  Eigen::Vector3d psi, X, X_dot;
  for (int i = 0; i < 3; ++i) {
    psi[i] = psiJ[i].a;
    X[i] = XJ[i].a;
    X_dot[i] = XJ[i].v[0];
  }
  const double Y = YJ.a, Y_dot = YJ.v[0];
  out.attitude_error_rad = psi;

  // Orientation block.
  const Eigen::Matrix3d E = L.R_d.transpose() * k.R;
  const Eigen::Vector3d w_d_in_B = E.transpose() * L.w_d_B;
  const Eigen::Vector3d e_w = k.w - w_d_in_B;
  const Eigen::Vector3d eta = e_w + G.c_psi * psi + X / G.k_psi;
  const Eigen::Vector3d w_d_in_B_dot = -e_w.cross(w_d_in_B) + E.transpose() * L.w_d_dot_B;
  const Eigen::Vector3d psi_dot = math::inverse_right_jacobian<double>(psi) * e_w;
  const Eigen::Vector3d w_dot = -G.k_eta * eta - G.k_psi * psi + w_d_in_B_dot - G.c_psi * psi_dot - X_dot / G.k_psi;
  out.w_dot_command_B_radps2 = w_dot;
  const Eigen::Vector3d H = J_ * k.w + rotor_.rotor_angular_momentum_B(in.thrust_N);
  // Eq. 3.6 solved for M (cf. 4.46); the gain-margin factor scales the commanded angular acceleration.
  out.moment_B_Nm = J_ * (G.angular_acceleration_gain * w_dot) + k.w.cross(H);
  if (moment_model_) {
    out.moment_B_Nm -= moment_model_->wrench(in.state.v_B_mps, k.w, model_.wake(in.thrust_N)).moment_B_Nm;
  }

  // Thrust block.
  const double tau = in.thrust_N - L.T_d, tau_dot = in.thrust_rate_Nps - L.T_d_dot;
  const double zeta = tau_dot + G.c_T * tau + Y / G.k_T;
  out.thrust_ddot_Nps2 = L.T_d_ddot - G.c_T * tau_dot - Y_dot / G.k_T - G.k_zeta * zeta - G.k_T * tau;  // cf. 4.45

  double Vt = 0.0, gamma2 = 0.0;
  for (int i = 0; i < 3; ++i) {
    Vt += 0.5 * (p11_ * e[i] * e[i] + 2.0 * p12_ * e[i] * ed[i] + p22_ * ed[i] * ed[i]);
    gamma2 += e[i] * e[i] + ed[i] * ed[i];
  }
  out.lyapunov = Vt + 0.5 * G.k_psi * psi.squaredNorm() + 0.5 * eta.squaredNorm() + 0.5 * G.k_T * tau * tau +
                 0.5 * zeta * zeta;
  out.lyapunov_rate = -0.5 * gamma2 - G.k_psi * G.c_psi * psi.squaredNorm() - G.k_eta * eta.squaredNorm() -
                      G.k_T * G.c_T * tau * tau - G.k_zeta * zeta * zeta;
  return out;
}

}  // namespace aerobat::control
