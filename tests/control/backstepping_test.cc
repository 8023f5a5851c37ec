// The back-stepping controller (control/backstepping.cc) against its own design statement, checked from
// outside: V is computed here from its definition (docs/control.md, section 6; cf. thesis eq. 4.33) with
// the cross terms X and Y obtained by a second method (central differences of the plant's force along the
// geodesic, Simpson's rule), never from the controller's outputs; the closed loop is then flown on the
// exact simple model, V is differentiated numerically along the trajectory, and its rate must equal the
// negative-definite form the design promises (cf. eq. 4.44, docs/control.md section 6, step 5).
#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <cmath>
#include <memory>
#include <vector>

#include "aerobat/control/backstepping.h"
#include "aerobat/dynamics/aero_model.h"
#include "aerobat/dynamics/vehicle.h"
#include "aerobat/simulation/closed_loop.h"
#include "aerobat/simulation/scenario.h"
#include "test_support.h"

namespace aerobat::control {
namespace {

using Eigen::Matrix3d;
using Eigen::Vector3d;

/// Central differences of the force along a rotation or a thrust change: step 1e-5 (rad or N), error
/// h^2 |Phi'''| / 6 + eps |Phi| / h, about 1e-10 N for forces of order 1 N.
constexpr double kForceStep = 1e-5;
/// Simpson's rule on [0, 1] with this many intervals: error (1/64)^4 / 180 |f''''| ~ 3e-10 |f''''|.
constexpr int kSimpsonIntervals = 64;

/// f'(t) from f(t - 2h), f(t - h), f(t + h), f(t + 2h): error h^4 |f^(5)| / 30.
template <typename T>
T five_point_derivative(const T& m2, const T& m1, const T& p1, const T& p2, double h) {
  return (m2 - 8.0 * m1 + 8.0 * p1 - p2) / (12.0 * h);
}

Matrix3d rotation(const Vector3d& w) {
  const double theta = w.norm();
  if (theta == 0.0) return Matrix3d::Identity();
  return Eigen::AngleAxisd(theta, w / theta).toRotationMatrix();
}

Vector3d rotation_vector(const Matrix3d& R) {
  const Eigen::AngleAxisd aa(R);
  return aa.angle() * aa.axis();
}

/// Everything the independent V needs about the aircraft, read from the scenario's planform and
/// constants (not from the controller).
struct Airframe {
  dynamics::SimpleModel aero;
  double mass_kg, rho_kg_m3, disc_area_m2;

  /// Phi(R, T) = R F_b(R^T u, T) (docs/control.md, section 3) with F_b = [T, F_bv, F_bh] from the plant's
  /// implementation of eqs. 2.11, 2.12 and the wake v_p = sqrt(2 T / (rho A)) of eq. 2.13.
  Vector3d phi(const Matrix3d& R, double T, const Vector3d& u_I) const {
    const double v_p = T > 0.0 ? std::sqrt(2.0 * T / (rho_kg_m3 * disc_area_m2)) : 0.0;
    Vector3d F = aero.wrench(R.transpose() * u_I, Vector3d::Zero(), v_p).force_B_N;
    F.x() = T;
    return R * F;
  }
};

struct CrossTerms {
  Vector3d X;
  double Y;
  Vector3d delta_check;  ///< (G_R psi + G_T tau) - (Phi(R, T) - Phi(R_d, T_d)): zero for the exact integrals
};

/// X = G_R^T b / m and Y = G_T . b / m (docs/control.md, section 5), with
///   G_R = int_0^1 D Phi(R_s, T_s) ds,   G_T = int_0^1 dPhi/dT (R_s, T_s) ds,   R_s = R_d exp(s psi), T_s = T_d + s tau,
/// where D Phi is the derivative under a right perturbation R exp(delta): here by central differences
/// of Phi, and the integrals by Simpson's rule, instead of the controller's hand partials and 4-point
/// Gauss-Legendre rule.
CrossTerms cross_terms(const Airframe& a, const Matrix3d& R, double T, const Matrix3d& R_d, double T_d,
                       const Vector3d& u_I, const Vector3d& b_I) {
  const Vector3d psi = rotation_vector(R_d.transpose() * R);
  const double tau = T - T_d;
  Matrix3d G_R = Matrix3d::Zero();
  Vector3d G_T = Vector3d::Zero();
  for (int i = 0; i <= kSimpsonIntervals; ++i) {
    const double s = static_cast<double>(i) / kSimpsonIntervals;
    const double weight = (i == 0 || i == kSimpsonIntervals ? 1.0 : (i % 2 == 1 ? 4.0 : 2.0)) / (3.0 * kSimpsonIntervals);
    const Matrix3d R_s = R_d * rotation(s * psi);
    const double T_s = T_d + s * tau;
    for (int k = 0; k < 3; ++k) {
      const Vector3d d = kForceStep * Vector3d::Unit(k);
      G_R.col(k) += weight * (a.phi(R_s * rotation(d), T_s, u_I) - a.phi(R_s * rotation(-d), T_s, u_I)) / (2 * kForceStep);
    }
    G_T += weight * (a.phi(R_s, T_s + kForceStep, u_I) - a.phi(R_s, T_s - kForceStep, u_I)) / (2 * kForceStep);
  }
  CrossTerms out;
  out.X = G_R.transpose() * b_I / a.mass_kg;
  out.Y = G_T.dot(b_I) / a.mass_kg;
  out.delta_check = G_R * psi + G_T * tau - (a.phi(R, T, u_I) - a.phi(R_d, T_d, u_I));
  return out;
}

/// V and the rate the design promises, from the state, the reference and the look-up's answer
/// (R_d, T_d, omega_d, T_d': the reference attitude, which the look-up tests check on their own).
struct Lyapunov {
  double V = 0.0, promised_rate = 0.0;
  double psi_norm = 0.0, X_norm = 0.0, delta_check = 0.0;
};

struct Design {
  ControllerGains gains;
  double p11 = 0, p12 = 0, p22 = 0;
  double lambda = 0;  ///< V' <= -lambda V

  explicit Design(const ControllerGains& g) : gains(g) {
    // A^T P + P A = -I per axis, A = [0 1; -kp -kd] (eq. 4.12 with Q = I), solved as a linear system in
    // (p11, p12, p22) rather than by the closed form the controller uses: the (1,1), (1,2) and (2,2)
    // entries read -2 kp p12 = -1, p11 - kd p12 - kp p22 = 0, 2 p12 - 2 kd p22 = -1.
    const double w = g.position_frequency_radps, kp = w * w, kd = 2.0 * g.position_damping * w;
    Eigen::Matrix3d M;
    M << 0, -2 * kp, 0, 1, -kd, -kp, 0, 2, -2 * kd;
    const Eigen::Vector3d p = M.fullPivLu().solve(Eigen::Vector3d(-1, 0, -1));
    p11 = p[0];
    p12 = p[1];
    p22 = p[2];
    Eigen::Matrix2d P;
    P << p11, p12, p12, p22;
    const double lambda_max = Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d>(P).eigenvalues().maxCoeff();
    lambda = std::min({1.0 / lambda_max, 2 * g.c_psi, 2 * g.k_eta, 2 * g.c_T, 2 * g.k_zeta});
  }

  Lyapunov evaluate(const Airframe& a, const simulation::StepRecord& r) const {
    const ControllerGains& G = gains;
    const Matrix3d R = r.state.R_IB();
    const Vector3d u = R * r.state.v_B_mps;
    const Vector3d e = r.state.p_I_m - r.reference.p_I[0], ed = u - r.reference.p_I[1];
    const LookupResult& L = r.control.lookup;
    const Vector3d psi = rotation_vector(L.R_d.transpose() * R);
    const Vector3d e_w = r.state.w_B_radps - R.transpose() * L.R_d * L.w_d_B;
    const Vector3d b = p12 * e + p22 * ed;
    const CrossTerms c = cross_terms(a, R, r.thrust_N, L.R_d, L.T_d, u, b);
    const Vector3d eta = e_w + G.c_psi * psi + c.X / G.k_psi;
    const double tau = r.thrust_N - L.T_d, tau_dot = r.thrust_rate_Nps - L.T_d_dot;
    const double zeta = tau_dot + G.c_T * tau + c.Y / G.k_T;
    Lyapunov out;
    double gamma2 = 0.0;
    for (int i = 0; i < 3; ++i) {
      out.V += 0.5 * (p11 * e[i] * e[i] + 2 * p12 * e[i] * ed[i] + p22 * ed[i] * ed[i]);
      gamma2 += e[i] * e[i] + ed[i] * ed[i];
    }
    out.V += 0.5 * G.k_psi * psi.squaredNorm() + 0.5 * eta.squaredNorm() + 0.5 * G.k_T * tau * tau + 0.5 * zeta * zeta;
    out.promised_rate = -0.5 * gamma2 - G.k_psi * G.c_psi * psi.squaredNorm() - G.k_eta * eta.squaredNorm() -
                        G.k_T * G.c_T * tau * tau - G.k_zeta * zeta * zeta;
    out.psi_norm = psi.norm();
    out.X_norm = c.X.norm();
    out.delta_check = c.delta_check.norm();
    return out;
  }
};

struct Flight {
  simulation::ClosedLoopResult result;
  std::vector<simulation::StepRecord> records;
  std::unique_ptr<Airframe> airframe;
  std::unique_ptr<Design> design;
};

/// The shipped helix on the exact simple model, the controller inside every RK4 stage (the continuous
/// loop up to the integrator's O(dt^4) error), started off the reference in position, velocity and
/// attitude so that every error and the cross term X are far from zero.
Flight fly_helix_off_the_reference(double duration_s) {
  simulation::Scenario sc = simulation::load_scenario(testing::source_path("data/scenarios/helix_coordinated.yaml"));
  const simulation::ScenarioModels models = simulation::load_models(sc);
  const geometry::Planform& pf = models.planform;
  dynamics::VehicleOptions vo;
  vo.moment = dynamics::MomentPremise::kNet;
  const auto aero = std::make_shared<dynamics::SimpleModel>(models.constants.simple);
  const dynamics::Vehicle plant(pf, aero, vo);
  const ForceModel model{models.constants.simple, pf.air_density_kg_m3, pf.propeller->disc_area_m2(), pf.mass->mass_kg};
  BacksteppingController controller(model, pf.mass->inertia_B_kg_m2, plant.propeller(), sc.gains,
                                    make_lookup_rule(sc.lookup, sc.identity_frame_below_mps));
  simulation::Estimator estimator(simulation::EstimatorNoise{});
  simulation::ClosedLoopOptions o = sc.options;
  o.control_at_stages = true;
  o.duration_s = duration_s;
  o.initial_position_offset_m = Vector3d(0.3, -0.2, 0.25);
  o.initial_velocity_offset_I_mps = Vector3d(0.4, 0.3, -0.3);
  o.initial_attitude_offset_B_rad = Vector3d(0.15, -0.25, 0.3);
  Flight f;
  f.result = simulation::run_closed_loop(plant, controller, *sc.trajectory, estimator, o,
                                         [&](const simulation::StepRecord& r) { f.records.push_back(r); });
  f.airframe.reset(new Airframe{dynamics::SimpleModel(models.constants.simple), pf.mass->mass_kg, pf.air_density_kg_m3,
                                pf.propeller->disc_area_m2()});
  f.design.reset(new Design(sc.gains));
  return f;
}

TEST(Backstepping, ThePositionBlocksLyapunovMatrixSolvesTheLyapunovEquationWithTheDocumentedEntries) {
  // docs/control.md, section 2: the defaults give p11 = 1.20185, p12 = 0.22222, p22 = 0.26749 and
  // lambda_max(P) = 1.2520, so lambda = min(0.799, 12, 20, 16, 16) = 0.80 /s.
  const Design d{ControllerGains{}};
  EXPECT_NEAR(d.p11, 1.20185, 5e-6);
  EXPECT_NEAR(d.p12, 0.22222, 5e-6);
  EXPECT_NEAR(d.p22, 0.26749, 5e-6);
  EXPECT_NEAR(d.lambda, 1.0 / 1.2520, 1e-4);
}

TEST(Backstepping, LyapunovFunctionFromItsDefinitionFallsAtExactlyThePromisedRateAlongTheExactModel) {
  // Along the flown trajectory: V' by the five-point difference in time of the V defined above, against
  // -1/2 |gamma|^2 - k_psi c_psi |psi|^2 - k_eta |eta|^2 - k_T c_T tau^2 - k_zeta zeta^2 at the same t.
  // The difference has three sources: the five-point difference, dt^4 |V^(5)| / 30 (the attitude errors
  // oscillate at up to ~ 50 rad/s here: about 1e-12 50^4 / 30 ~ 2e-7 of V'); the controller's 4-point
  // quadrature (below 1e-9 for |psi| < 1, docs/control.md section 7); and X, Y here (about 1e-9). Measured:
  // 5.6e-7 of V' at worst. kRateTolerance is 1e-5 of the larger of |V'| and the promised rate: far below
  // what a wrong cross term or a wrong Jacobian makes (issue 14's mutants: X x2 makes V rise, 2.0 of V';
  // the left Jacobian's inverse in psi' 0.19 of V').
  constexpr double kRateTolerance = 1e-5;
  const Flight f = fly_helix_off_the_reference(1.0);
  ASSERT_TRUE(f.result.completed()) << f.result.reason;
  ASSERT_GT(f.records.size(), 900u);
  std::vector<Lyapunov> L;
  for (const auto& r : f.records) L.push_back(f.design->evaluate(*f.airframe, r));
  const double dt = f.records[1].t_s - f.records[0].t_s;
  // The start is far from the reference: the errors and the cross term matter.
  EXPECT_GT(L[0].psi_norm, 0.3);
  EXPECT_GT(L[0].X_norm, 0.1);
  double worst = 0.0, worst_t = 0.0;
  for (std::size_t n = 2; n + 2 < L.size(); ++n) {
    // The independent cross terms reproduce the acceleration error exactly (the geodesic identity).
    ASSERT_LT(L[n].delta_check, 1e-8) << "t = " << f.records[n].t_s;
    const double numeric = five_point_derivative(L[n - 2].V, L[n - 1].V, L[n + 1].V, L[n + 2].V, dt);
    const double scale = std::max(std::abs(numeric), std::abs(L[n].promised_rate));
    const double mismatch = std::abs(numeric - L[n].promised_rate) / scale;
    if (mismatch > worst) {
      worst = mismatch;
      worst_t = f.records[n].t_s;
    }
    // The exponential bound of the design, V' <= -lambda V, with the same margin.
    EXPECT_LE(numeric, -f.design->lambda * L[n].V + kRateTolerance * scale) << "t = " << f.records[n].t_s;
  }
  EXPECT_LT(worst, kRateTolerance) << "worst relative mismatch of V' at t = " << worst_t << " s";
}

TEST(Backstepping, ControllersReportedLyapunovFunctionAndRateEqualTheIndependentOnes) {
  // The controller reports V and its predicted rate (ControllerOutput::lyapunov, lyapunov_rate). With X
  // and Y from its own quadrature they must equal the ones computed here to the accuracy of the two
  // quadratures and of the differences (1e-7 of V).
  constexpr double kSameV = 1e-7;
  const Flight f = fly_helix_off_the_reference(0.3);
  ASSERT_TRUE(f.result.completed()) << f.result.reason;
  for (std::size_t n = 0; n < f.records.size(); n += 10) {
    const Lyapunov L = f.design->evaluate(*f.airframe, f.records[n]);
    EXPECT_NEAR(f.records[n].control.lyapunov, L.V, kSameV * (1 + L.V)) << "t = " << f.records[n].t_s;
    EXPECT_NEAR(f.records[n].control.lyapunov_rate, L.promised_rate, kSameV * (1 + std::abs(L.promised_rate)))
        << "t = " << f.records[n].t_s;
  }
}

TEST(Backstepping, AttitudeErrorMovesAtTheInverseRightJacobianTimesTheRateError) {
  // psi = log(R_d^T R) differentiated along the flight by five-point differences equals J_r^{-1}(psi) e_w
  // (docs/control.md, section 4), with J_r^{-1} from the closed form and e_w = omega - R^T R_d omega_d:
  // the kinematics the controller's psi' relies on, checked along a flight (the left Jacobian's
  // J_l^{-1}(psi) e_w differs by psi x e_w, of order 1 rad/s here).
  // The five-point difference's error dt^4 |psi^(5)| / 30: psi oscillates at up to ~ 50 rad/s here
  // (|psi'| reaches 9 rad/s at |psi| ~ 0.4 rad), so about 1e-12 (50^5) 0.4 / 30 ~ 4e-6 rad/s.
  constexpr double kPsiRateTolerance = 1e-5;
  const Flight f = fly_helix_off_the_reference(0.3);
  ASSERT_TRUE(f.result.completed()) << f.result.reason;
  const double dt = f.records[1].t_s - f.records[0].t_s;
  auto psi_of = [&](std::size_t n) {
    return rotation_vector(f.records[n].control.lookup.R_d.transpose() * f.records[n].state.R_IB());
  };
  double largest_left_right_difference = 0.0;
  for (std::size_t n = 2; n + 2 < f.records.size(); n += 7) {
    const simulation::StepRecord& r = f.records[n];
    const Vector3d psi = psi_of(n);
    const Vector3d e_w = r.state.w_B_radps - r.state.R_IB().transpose() * r.control.lookup.R_d * r.control.lookup.w_d_B;
    const double t = psi.norm();
    Matrix3d P;
    P << 0, -psi.z(), psi.y(), psi.z(), 0, -psi.x(), -psi.y(), psi.x(), 0;
    const Matrix3d J_r_inverse =
        Matrix3d::Identity() + 0.5 * P + (1 / (t * t) - (1 + std::cos(t)) / (2 * t * std::sin(t))) * P * P;
    const Vector3d numeric = five_point_derivative(psi_of(n - 2), psi_of(n - 1), psi_of(n + 1), psi_of(n + 2), dt);
    EXPECT_LT((numeric - J_r_inverse * e_w).norm(), kPsiRateTolerance * (1 + numeric.norm())) << "t = " << r.t_s;
    largest_left_right_difference = std::max(largest_left_right_difference, psi.cross(e_w).norm());
  }
  EXPECT_GT(largest_left_right_difference, 0.1) << "rad/s: the flight tells J_r^{-1} from J_l^{-1}";
}

}  // namespace
}  // namespace aerobat::control
