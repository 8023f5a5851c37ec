#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <random>
#include <sstream>

#include <Eigen/Dense>

#include "aerobat/aero/coefficients.h"
#include "aerobat/dynamics/propeller.h"
#include "aerobat/error.h"
#include "aerobat/identification/identify.h"
#include "aerobat/simulation/scenario.h"
#include "identification_support.h"
#include "test_support.h"

namespace aerobat::identification {
namespace {

using testing::nexus;

const aero::SimpleModelConstants& truth() {
  static const aero::SimpleModelConstants k = aero::compute_constants(nexus()).simple;
  return k;
}

/// A log of the closed loop on the exact simple model: a helix entered from an offset (which excites
/// both plates), sampled at the simulator's step.
std::string simulated_log(double duration_s, double dt_s, const std::string& plant = "simple") {
  std::ostringstream scenario;
  scenario << "scenario: identification\nplanform: " << testing::source_path("planforms/nexus.yaml") << "\nplant: " << plant
           << "\nlookup: coordinated\ntrajectory: {type: helix, centre_m: [0, 0, -10], radius_m: 5.0, rate_radps: 0.8, "
              "climb_mps: 0.3, duration_s: "
           << duration_s << "}\nsimulation: {dt_s: " << dt_s << ", initial_offset_m: [0.3, -0.4, 0.2]}\n";
  const simulation::Scenario s = simulation::parse_scenario(scenario.str(), "identification.yaml");
  std::ostringstream log;
  simulation::run_scenario(s, &log);
  return log.str();
}

const FlightLog& clean_log() {
  static const FlightLog log = parse_flight_log(simulated_log(3.0, 0.005), "clean.csv");
  return log;
}

std::array<double, 4> values(const IdentificationResult& r) {
  return {r.parameters[0].value, r.parameters[1].value, r.parameters[2].value, r.parameters[3].value};
}

TEST(Identification, SparseAndDenseSolversAgree) {
  IdentifyOptions dense;
  dense.sparse = false;
  const IdentificationResult a = identify(clean_log(), nexus(), IdentifyOptions{}), b = identify(clean_log(), nexus(), dense);
  for (int i = 0; i < 4; ++i) EXPECT_NEAR(values(a)[i], values(b)[i], 1e-9 * values(a)[i]);
}

// Two-sided coverage: the standard errors must be neither too small nor too large. Each of 40 trials
// adds the stated measurement noise (IdentifyOptions' sigmas, seeded) to the clean log and identifies
// it. If the estimates are unbiased with the reported covariance C (standard errors and correlations),
// the squared Mahalanobis distance d^2 = e^T C^-1 e of the error e = estimate - truth is chi-square
// with 4 degrees of freedom, whose CDF is F(x) = 1 - exp(-x/2) (1 + x/2). The "1 sigma" region holds
// 68.27 % (d^2 <= 4.72, the root of F = 0.6827), the "2 sigma" region 95.45 % (d^2 <= 9.72).
// The trials are independent, so the number inside is binomial(40, p): 27.3 +- 2.9 inside 1 sigma and
// 38.2 +- 1.3 inside 2 sigma. Bounds at 3 standard deviations of the binomial (a 0.3 % chance each of
// failing a right answer; the generator is seeded, so the outcome is fixed): [19, 36] and >= 35.
// Standard errors 1.5 times too large put 39 of 40 inside 1 sigma (fails the upper bound); 1.5 times
// too small put 11 inside (fails the lower). The per-parameter fractions |e_i| <= se_i are printed.
double chi_square_4_quantile(double p) {
  double lo = 0.0, hi = 100.0;
  for (int i = 0; i < 200; ++i) {
    const double x = 0.5 * (lo + hi);
    (1.0 - std::exp(-0.5 * x) * (1.0 + 0.5 * x) < p ? lo : hi) = x;
  }
  return 0.5 * (lo + hi);
}

TEST(Identification, NoisyTrialsFallInsideTheReportedOneAndTwoSigmaRegionsAsOftenAsTheyShould) {
  constexpr int kTrials = 40;
  constexpr int kOneSigmaLow = 19, kOneSigmaHigh = 36, kTwoSigmaLow = 35;
  const double one_sigma = chi_square_4_quantile(0.682689), two_sigma = chi_square_4_quantile(0.954500);
  IdentifyOptions o;
  std::mt19937 rng(2024);
  std::normal_distribution<double> n01(0.0, 1.0);
  const Eigen::Vector4d expected(truth().k_h_kg_m, truth().k_hp_kg_m, truth().k_v_kg_m, truth().k_vp_kg_m);
  int inside_one = 0, inside_two = 0, converged = 0;
  std::array<int, 4> marginal_one{};
  for (int trial = 0; trial < kTrials; ++trial) {
    FlightLog noisy = clean_log();
    testing::add_logged_noise(noisy, o, rng, n01);
    const IdentificationResult r = identify(noisy, nexus(), o);
    converged += r.converged;
    Eigen::Vector4d error, se;
    for (int i = 0; i < 4; ++i) {
      error[i] = r.parameters[static_cast<std::size_t>(i)].value - expected[i];
      se[i] = r.parameters[static_cast<std::size_t>(i)].standard_error;
      marginal_one[static_cast<std::size_t>(i)] += std::abs(error[i]) <= se[i];
    }
    const Eigen::Matrix4d C = se.asDiagonal() * r.correlation.topLeftCorner<4, 4>() * se.asDiagonal();
    const double d2 = error.dot(C.ldlt().solve(error));
    inside_one += d2 <= one_sigma;
    inside_two += d2 <= two_sigma;
  }
  EXPECT_EQ(converged, kTrials);
  EXPECT_GE(inside_one, kOneSigmaLow) << "standard errors too small: " << inside_one << " of " << kTrials << " inside 1 sigma";
  EXPECT_LE(inside_one, kOneSigmaHigh) << "standard errors too large: " << inside_one << " of " << kTrials << " inside 1 sigma";
  EXPECT_GE(inside_two, kTwoSigmaLow) << inside_two << " of " << kTrials << " inside 2 sigma";
  std::cout << "coverage: " << inside_one << " of " << kTrials << " inside 1 sigma (d^2 <= " << one_sigma << "), " << inside_two
            << " inside 2 sigma (d^2 <= " << two_sigma << "); per parameter |e| <= se: " << marginal_one[0] << ", "
            << marginal_one[1] << ", " << marginal_one[2] << ", " << marginal_one[3] << "\n";
}

// --- Bad logs ----------------------------------------------------------------------------------------

std::string edited(const std::function<void(std::vector<std::string>&)>& edit) {
  static const std::string text = simulated_log(0.2, 0.01);
  std::vector<std::string> lines;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) lines.push_back(line);
  edit(lines);
  std::string out;
  for (const std::string& l : lines) out += l + "\n";
  return out;
}

/// The row with its second column (x_m) replaced by "nan".
std::string with_nan_in_second_column(const std::string& row) {
  const std::size_t first = row.find(','), second = row.find(',', first + 1);
  return row.substr(0, first) + ",nan" + row.substr(second);
}

void expect_log_error(const std::string& text, const std::string& needle, const LogReadOptions& o = {}) {
  try {
    const FlightLog log = parse_flight_log(text, "flight.csv", o);
    identify(log, nexus(), IdentifyOptions{});
    ADD_FAILURE() << "accepted: " << needle;
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("flight.csv"), std::string::npos) << e.what();
  }
}

TEST(FlightLogFile, BadLogsGiveClearErrors) {
  expect_log_error(edited([](auto& l) { l[1].replace(l[1].find("thrust_N"), 8, "thrust_X"); }), "thrust_N: missing column");
  expect_log_error(edited([](auto& l) { std::swap(l[5], l[6]); }), "time must increase");
  expect_log_error(edited([](auto& l) { l[7] = with_nan_in_second_column(l[7]); }), "flight.csv:8");
  expect_log_error(edited([](auto& l) { l.erase(l.begin() + 8, l.begin() + 12); }), "gap of");
  expect_log_error(edited([](auto& l) { l.resize(5); }), "at least 10 rows");
  expect_log_error("", "file is empty");
  expect_log_error(edited([](auto& l) { l[0].replace(l[0].find("planform_fingerprint=") + 21, 4, "ffff"); }), "recorded for another planform");
  EXPECT_THROW(load_flight_log("/nonexistent/log.csv"), InputError);
}

TEST(FlightLogFile, NaNRowsCanBeDroppedOnRequestAndAreCounted) {
  const std::string text = edited([](auto& l) { l[9] = with_nan_in_second_column(l[9]); });
  LogReadOptions o;
  o.drop_nan_rows = true;
  o.max_gap_ratio = 2.5;  // the dropped row leaves a two-step gap
  const FlightLog log = parse_flight_log(text, "flight.csv", o);
  EXPECT_EQ(log.dropped_rows, 1);
  expect_log_error(text, "non-finite value");
}

}  // namespace
}  // namespace aerobat::identification

namespace aerobat::identification {
namespace {

TEST(Identification, RotationFromTheLogRecoversTheConstantsToTheInterpolationError) {
  // Attitude and rates are interpolated inside each 5 ms step (slerp / linear): not exact, but close.
  // The vertical plate is barely excited in coordinated flight (no sideslip), so the interpolation
  // error shows most in k_v (measured 3.4e-3; the horizontal plate's constants within 1e-4).
  constexpr double kRelative = 1e-2;
  IdentifyOptions o;
  o.rotation_from_log = true;
  const IdentificationResult r = identify(clean_log(), nexus(), o);
  ASSERT_TRUE(r.converged) << r.solver_report;
  const std::array<double, 4> expected = {truth().k_h_kg_m, truth().k_hp_kg_m, truth().k_v_kg_m, truth().k_vp_kg_m};
  for (int i = 0; i < 4; ++i) EXPECT_NEAR(values(r)[i], expected[i], kRelative * expected[i]) << r.parameters[i].name;
}


// Issue 13: one row of r = 2000 rad/s in a log gave k_h 54.5 +- 2e4 (clean: 0.486) with "CONVERGENCE".
// With the Huber loss (the default) one bad row of 600 has a bounded pull; the outlier test names it.
TEST(Identification, OneBadRowNeitherMovesTheEstimateNorGoesUnreported) {
  constexpr std::size_t kBadRow = 300;
  FlightLog log = clean_log();
  log.state[kBadRow].w_B_radps.z() = 2000.0;
  const std::array<double, 4> expected = {truth().k_h_kg_m, truth().k_hp_kg_m, truth().k_v_kg_m, truth().k_vp_kg_m};
  // 1 %: the clean log recovers the constants to 1e-6; a bounded pull of one row in 600 stays far below.
  constexpr double kRelative = 0.01;
  const IdentificationResult robust = identify(log, nexus(), IdentifyOptions{});
  ASSERT_TRUE(robust.converged) << robust.solver_report;
  for (int i = 0; i < 4; ++i) EXPECT_NEAR(values(robust)[i], expected[i], kRelative * expected[i]) << robust.parameters[i].name;
  EXPECT_NE(std::find(robust.outlier_rows.begin(), robust.outlier_rows.end(), kBadRow), robust.outlier_rows.end());
  IdentifyOptions plain;
  plain.loss = RobustLoss::kNone;
  plain.output_error = false;
  const IdentificationResult least_squares = identify(log, nexus(), plain);
  double worst = 0.0;
  for (int i = 0; i < 4; ++i) worst = std::max(worst, std::abs(values(least_squares)[i] / expected[i] - 1.0));
  EXPECT_GT(worst, kRelative) << "the bad row should matter to plain least squares, else this test proves nothing";
}

}  // namespace
}  // namespace aerobat::identification

// --- Independent answers: logs built in the test from the model written out by hand ---------------
//
// The equation error (docs/identification.md, section 3) fits m a_i = F_b(v_i, T_i; theta). A log
// whose accelerometer columns hold F_b / m computed here, from eqs. 2.7-2.14 with known constants,
// has no truncation or noise error at all: the least-squares answer is the truth up to rounding, so
// every parameter is compared with the constant that made the log at 1e-9 relative. The force law
// below is written from the thesis's equations, not taken from the library.

namespace aerobat::identification {
namespace {

/// The constants that make a constructed log: the simple model's four plate constants (eqs. 2.11,
/// 2.12) and the optional thrust gain and linear damping of docs/identification.md, section 1.
struct HandModel {
  double k_h = 0.0, k_hp = 0.0, k_v = 0.0, k_vp = 0.0;
  double thrust_gain = 1.0;
  Eigen::Vector3d damping_kg_s = Eigen::Vector3d::Zero();
};

HandModel nexus_truth() {
  HandModel h;
  h.k_h = truth().k_h_kg_m;
  h.k_hp = truth().k_hp_kg_m;
  h.k_v = truth().k_v_kg_m;
  h.k_vp = truth().k_vp_kg_m;
  return h;
}

/// F_b of docs/identification.md, section 1, from the thesis's equations: the static wake
/// v_p = sqrt(2 T / (rho pi R^2)) (eq. 2.13), the in-plane speeds (eqs. 2.7-2.10) and the plate
/// forces (eqs. 2.11, 2.12), with F_x = c_T T (eq. 2.14) and -d v on every axis.
Eigen::Vector3d hand_force_B_N(const HandModel& h, const Eigen::Vector3d& v, double thrust_N) {
  const double radius = 0.5 * nexus().propeller->diameter_m;
  const double disc_area = testing::kPi * radius * radius;
  const double v_p = thrust_N > 0.0 ? std::sqrt(2.0 * thrust_N / (nexus().air_density_kg_m3 * disc_area)) : 0.0;
  const double v_h = std::sqrt(v.x() * v.x() + v.z() * v.z());
  const double v_hp = std::sqrt((v.x() + v_p) * (v.x() + v_p) + v.z() * v.z());
  const double v_v = std::sqrt(v.x() * v.x() + v.y() * v.y());
  const double v_vp = std::sqrt((v.x() + v_p) * (v.x() + v_p) + v.y() * v.y());
  return {h.thrust_gain * thrust_N - h.damping_kg_s.x() * v.x(),
          -(h.k_v * v_v + h.k_vp * v_vp) * v.y() - h.damping_kg_s.y() * v.y(),
          -(h.k_h * v_h + h.k_hp * v_hp) * v.z() - h.damping_kg_s.z() * v.z()};
}

/// A 200-row log at 100 Hz of made-up but smooth motion that excites every regressor: forward speed
/// 4-6 m/s, sideslip and plunge velocities of either sign, thrust varying independently of the speed.
/// Its accelerometer columns hold the hand force over the mass. Only the equation error reads it
/// (the states need not obey the dynamics, since the accelerometer replaces the differentiated
/// velocity).
FlightLog accelerometer_log(const HandModel& h, bool sideslip = true) {
  constexpr int kRows = 200;
  constexpr double kStep_s = 0.01;
  FlightLog log;
  log.source = "constructed.csv";
  const double mass = nexus().mass->mass_kg;
  for (int i = 0; i < kRows; ++i) {
    const double t = i * kStep_s;
    dynamics::RigidBodyState s;
    s.q_IB = Eigen::Quaterniond(Eigen::AngleAxisd(0.3 * std::sin(t), Eigen::Vector3d(1.0, 2.0, 0.5).normalized()));
    s.v_B_mps = Eigen::Vector3d(5.0 + std::sin(1.1 * t), sideslip ? 1.5 * std::cos(1.7 * t) : 0.0, 0.4 + 2.0 * std::sin(0.9 * t));
    s.w_B_radps = Eigen::Vector3d(0.2 * std::cos(t), 0.1, -0.3 * std::sin(t));
    const double thrust = 0.4 + 0.3 * std::sin(2.3 * t + 1.0);
    log.t_s.push_back(t);
    log.state.push_back(s);
    log.thrust_N.push_back(thrust);
    log.thrust_rate_Nps.push_back(0.0);
    log.thrust_ddot_Nps2.push_back(0.0);
    log.moment_B_Nm.push_back(Eigen::Vector3d::Zero());
    log.specific_force_B_mps2.push_back(hand_force_B_N(h, s.v_B_mps, thrust) / mass);
  }
  return log;
}

IdentifyOptions equation_error_only() {
  IdentifyOptions o;
  o.output_error = false;
  return o;
}

// Rounding only: a QR solve of a well-conditioned 400 x 4..8 system with exact right-hand sides
// gives about 1e-14 relative; 1e-9 leaves room and still sees any wrong column (a sign flip moves a
// constant by 200 %, a factor 2 by 50 % or more).
constexpr double kExactRelative = 1e-9;

void expect_parameter(const IdentificationResult& r, std::size_t index, const std::string& name, double expected) {
  ASSERT_LT(index, r.parameters.size());
  EXPECT_EQ(r.parameters[index].name, name);
  EXPECT_NEAR(r.parameters[index].value, expected, kExactRelative * std::abs(expected)) << name;
}

TEST(EquationError, AnExactAccelerometerLogGivesTheFourPlateConstantsToRounding) {
  const HandModel h = nexus_truth();
  const IdentificationResult r = identify(accelerometer_log(h), nexus(), equation_error_only());
  ASSERT_EQ(r.parameters.size(), 4u);
  expect_parameter(r, 0, "k_h", h.k_h);
  expect_parameter(r, 1, "k_hp", h.k_hp);
  expect_parameter(r, 2, "k_v", h.k_v);
  expect_parameter(r, 3, "k_vp", h.k_vp);
  for (const Parameter& p : r.parameters) EXPECT_LT(p.standard_error, kExactRelative * p.value) << "no residual, no error: " << p.name;
}

TEST(EquationError, TheThrustGainIsTheFactorTheLogsForwardForceWasMadeWith) {
  HandModel h = nexus_truth();
  h.thrust_gain = 0.85;  // a propeller giving 15 % less than the commanded thrust
  IdentifyOptions o = equation_error_only();
  o.thrust_gain = true;
  const IdentificationResult r = identify(accelerometer_log(h), nexus(), o);
  ASSERT_EQ(r.parameters.size(), 5u);
  expect_parameter(r, 0, "k_h", h.k_h);
  expect_parameter(r, 2, "k_v", h.k_v);
  expect_parameter(r, 4, "thrust_gain", 0.85);
}

TEST(EquationError, LinearDampingIsRecoveredWithItsSignOnEveryAxis) {
  HandModel h = nexus_truth();
  h.damping_kg_s = Eigen::Vector3d(0.03, 0.05, 0.02);  // positive: a force against the velocity
  IdentifyOptions o = equation_error_only();
  o.linear_damping = true;
  const IdentificationResult r = identify(accelerometer_log(h), nexus(), o);
  ASSERT_EQ(r.parameters.size(), 7u);
  expect_parameter(r, 0, "k_h", h.k_h);
  expect_parameter(r, 1, "k_hp", h.k_hp);
  expect_parameter(r, 2, "k_v", h.k_v);
  expect_parameter(r, 3, "k_vp", h.k_vp);
  expect_parameter(r, 4, "d_x", 0.03);
  expect_parameter(r, 5, "d_y", 0.05);
  expect_parameter(r, 6, "d_z", 0.02);
}

TEST(EquationError, ThrustGainAndDampingTogetherAreSeparatedWhenThrustAndSpeedVaryIndependently) {
  HandModel h = nexus_truth();
  h.thrust_gain = 1.1;
  h.damping_kg_s = Eigen::Vector3d(0.04, 0.01, 0.06);
  IdentifyOptions o = equation_error_only();
  o.thrust_gain = o.linear_damping = true;
  const IdentificationResult r = identify(accelerometer_log(h), nexus(), o);
  ASSERT_EQ(r.parameters.size(), 8u);
  expect_parameter(r, 4, "thrust_gain", 1.1);
  expect_parameter(r, 5, "d_x", 0.04);
  expect_parameter(r, 6, "d_y", 0.01);
  expect_parameter(r, 7, "d_z", 0.06);
}

// One accelerometer sample 50 m/s^2 off on the z axis (6.8 N on the 0.136 kg airframe, 35 times the
// residual floor m sigma_v / (sqrt 2 dt) = 0.19 N that identify() uses on a noise-free log). Huber's
// estimate rejects the row (above 5 robust sigma) and solves the other, exact rows: the truth to
// rounding. Plain least squares spreads the 6.8 N over k_h and k_hp.
TEST(EquationError, HuberIgnoresOneBadAccelerometerRowThatMovesPlainLeastSquares) {
  constexpr std::size_t kBadRow = 100;
  const HandModel h = nexus_truth();
  FlightLog log = accelerometer_log(h);
  log.specific_force_B_mps2[kBadRow].z() += 50.0;
  const IdentificationResult robust = identify(log, nexus(), equation_error_only());
  expect_parameter(robust, 0, "k_h", h.k_h);
  expect_parameter(robust, 1, "k_hp", h.k_hp);
  expect_parameter(robust, 2, "k_v", h.k_v);
  expect_parameter(robust, 3, "k_vp", h.k_vp);
  EXPECT_EQ(robust.outlier_rows, std::vector<std::size_t>{kBadRow});
  IdentifyOptions plain = equation_error_only();
  plain.loss = RobustLoss::kNone;
  const IdentificationResult least_squares = identify(log, nexus(), plain);
  EXPECT_EQ(least_squares.outlier_rows, std::vector<std::size_t>{kBadRow}) << "reported under either loss";
  // 1e-3: a thousand times kExactRelative, so the difference is the bad row's pull, not rounding.
  const double pulled = std::abs(least_squares.parameters[0].value / h.k_h - 1.0) + std::abs(least_squares.parameters[1].value / h.k_hp - 1.0);
  EXPECT_GT(pulled, 1e-3) << "plain least squares should feel the bad row, else this test proves nothing";
}

// With no sideslip in the whole log (v_y = 0) the y rows' regressors -v_v v_y and -v_vp v_y are all
// zero: k_v and k_vp are not excited, the rank is 2 of 4, and identify() refuses instead of returning
// whatever the solver makes of a null space.
TEST(EquationError, ALogWithoutSideslipIsRefusedAsNotExcitingTheVerticalPlate) {
  const FlightLog log = accelerometer_log(nexus_truth(), /*sideslip=*/false);
  try {
    identify(log, nexus(), equation_error_only());
    ADD_FAILURE() << "a log with v_y = 0 gave estimates of k_v and k_vp";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("does not excite every parameter (equation-error rank 2 of 4)"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("constructed.csv"), std::string::npos) << e.what();
  }
}

// A log flown at constant thrust and constant forward speed: the thrust-gain column (T) and the x
// damping column (-v_x) of the x rows are proportional (the only rows either appears in), so c_T and
// d_x cannot be told apart: rank 7 of the 8 parameters (four plate constants, c_T, d_x, d_y, d_z).
TEST(EquationError, ConstantThrustAndForwardSpeedCannotSeparateThrustGainFromForwardDamping) {
  FlightLog log = accelerometer_log(nexus_truth());
  HandModel h = nexus_truth();
  for (std::size_t i = 0; i < log.size(); ++i) {
    log.thrust_N[i] = 0.5;
    log.state[i].v_B_mps.x() = 5.0;
    log.specific_force_B_mps2[i] = hand_force_B_N(h, log.state[i].v_B_mps, 0.5) / nexus().mass->mass_kg;
  }
  IdentifyOptions o = equation_error_only();
  o.thrust_gain = true;
  o.linear_damping = true;
  try {
    identify(log, nexus(), o);
    ADD_FAILURE() << "proportional columns gave separate estimates of thrust_gain and d_x";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("rank 7 of 8"), std::string::npos) << e.what();
  }
}

// The output error (docs/identification.md, section 4) integrates the simulator's own discrete map, so
// on the simulator's noise-free log the least-squares minimum is the true theta; the docs measured
// 1e-11 relative. 1e-9 is the brief's bound for an exact method: a wrong term of the model (a sign, a
// factor) moves the minimum by far more.
TEST(OutputError, TheSimulatorsNoiseFreeLogGivesTheTrueConstantsToOnePartInAThousandMillion) {
  const IdentificationResult r = identify(clean_log(), nexus(), IdentifyOptions{});
  ASSERT_TRUE(r.converged) << r.solver_report;
  expect_parameter(r, 0, "k_h", truth().k_h_kg_m);
  expect_parameter(r, 1, "k_hp", truth().k_hp_kg_m);
  expect_parameter(r, 2, "k_v", truth().k_v_kg_m);
  expect_parameter(r, 3, "k_vp", truth().k_vp_kg_m);
}

// The simulator's simple plant has F_x = T exactly and no damping: with both options on, the output
// error must find c_T = 1 and d = 0 and still the four constants. Absolute bound on d: 1e-9 kg/s of
// a damping whose force at 5 m/s would be 5e-9 N, far below anything the log could show.
TEST(OutputError, OnTheSimplePlantsLogTheThrustGainIsOneAndTheDampingZero) {
  IdentifyOptions o;
  o.thrust_gain = o.linear_damping = true;
  const IdentificationResult r = identify(clean_log(), nexus(), o);
  ASSERT_TRUE(r.converged) << r.solver_report;
  ASSERT_EQ(r.parameters.size(), 8u);
  expect_parameter(r, 0, "k_h", truth().k_h_kg_m);
  expect_parameter(r, 3, "k_vp", truth().k_vp_kg_m);
  expect_parameter(r, 4, "thrust_gain", 1.0);
  for (std::size_t i = 5; i < 8; ++i) EXPECT_NEAR(r.parameters[i].value, 0.0, 1e-9) << r.parameters[i].name;
}

// A log flown by an integrator written here: eqs. 3.4-3.6 on the rigid body with the hand force law
// above (so with a thrust gain of 0.9 and damping that the simulator's plant cannot have), classical
// RK4 at 5 ms with the thrust and moment held over each step and the quaternion renormalised after
// it, the discrete map docs/identification.md section 4 says the output error integrates. No thrust
// polynomial (T' = T'' = 0 with has_thrust_polynomial set), so every stage sees the step's thrust.
// The rotor's angular momentum is the library's (it is not estimated). Open loop: small moments and a
// varying thrust over 2 s, started with sideslip and plunge so every parameter is excited.
FlightLog hand_simulated_log(const HandModel& h) {
  constexpr int kRows = 400;
  constexpr double kStep_s = 0.005;
  const double mass = nexus().mass->mass_kg;
  const Eigen::Matrix3d J = nexus().mass->inertia_B_kg_m2, J_inverse = J.inverse();
  const dynamics::PropellerModel rotor = dynamics::PropellerModel::from_planform(nexus());
  using State = Eigen::Matrix<double, 13, 1>;  // p_I, q_IB (w, x, y, z), v_B, w_B
  auto derivative = [&](const State& x, double thrust, const Eigen::Vector3d& moment) {
    const Eigen::Quaterniond q(x[3], x[4], x[5], x[6]);
    const Eigen::Quaterniond qn = q.normalized();
    const Eigen::Vector3d v = x.segment<3>(7), w = x.segment<3>(10);
    State d;
    d.segment<3>(0) = qn * v;                                                  // p' = R v
    const Eigen::Quaterniond q_dot = q * Eigen::Quaterniond(0.0, w.x(), w.y(), w.z());  // q' = q (0, w) / 2
    d.segment<4>(3) = 0.5 * Eigen::Vector4d(q_dot.w(), q_dot.x(), q_dot.y(), q_dot.z());
    d.segment<3>(7) = -w.cross(v) + hand_force_B_N(h, v, thrust) / mass + qn.conjugate() * Eigen::Vector3d(0.0, 0.0, 9.80665);  // eq. 3.4
    d.segment<3>(10) = J_inverse * (-w.cross(J * w + rotor.rotor_angular_momentum_B(thrust)) + moment);  // eqs. 3.5, 3.6
    return d;
  };
  State x;
  x << 0.0, 0.0, -10.0, 1.0, 0.0, 0.0, 0.0, 5.0, 0.8, 1.2, 0.3, 0.2, -0.1;
  FlightLog log;
  log.source = "hand_simulated.csv";
  log.has_thrust_polynomial = true;
  for (int i = 0; i < kRows; ++i) {
    const double t = i * kStep_s;
    const double thrust = 0.6 + 0.3 * std::sin(3.0 * t);
    const Eigen::Vector3d moment(1e-4 * std::sin(2.0 * t), 2e-3 * std::cos(1.5 * t), 1e-3 * std::sin(t));
    dynamics::RigidBodyState s;
    s.p_I_m = x.segment<3>(0);
    s.q_IB = Eigen::Quaterniond(x[3], x[4], x[5], x[6]);
    s.v_B_mps = x.segment<3>(7);
    s.w_B_radps = x.segment<3>(10);
    log.t_s.push_back(t);
    log.state.push_back(s);
    log.thrust_N.push_back(thrust);
    log.thrust_rate_Nps.push_back(0.0);
    log.thrust_ddot_Nps2.push_back(0.0);
    log.moment_B_Nm.push_back(moment);
    const State k1 = derivative(x, thrust, moment), k2 = derivative(x + 0.5 * kStep_s * k1, thrust, moment),
                k3 = derivative(x + 0.5 * kStep_s * k2, thrust, moment), k4 = derivative(x + kStep_s * k3, thrust, moment);
    x += kStep_s / 6.0 * (k1 + 2.0 * (k2 + k3) + k4);
    x.segment<4>(3).normalize();
  }
  return log;
}

// The output error on that log recovers all eight parameters. The starting point is the equation
// error's (central differences: biased by the truncation error), so reaching the truth to 1e-8 shows
// the output error's own model terms (thrust gain, damping with its sign) are the ones the log was
// made with. Measured: every parameter within 8.3e-12 absolute (at most 4e-10 relative: the smallest is 0.02). The
// integrator here orders its arithmetic differently from the library's, so the two discrete maps agree
// only to rounding per step; 1e-8 leaves a factor 25 for other compilers, and a wrong term moves a
// parameter by its whole size.
TEST(OutputError, AHandIntegratedLogWithThrustGainAndDampingGivesAllEightParameters) {
  constexpr double kRelative = 1e-8;
  HandModel h = nexus_truth();
  h.thrust_gain = 0.9;
  h.damping_kg_s = Eigen::Vector3d(0.02, 0.03, 0.05);
  IdentifyOptions o;
  o.thrust_gain = o.linear_damping = true;
  const IdentificationResult r = identify(hand_simulated_log(h), nexus(), o);
  ASSERT_TRUE(r.converged) << r.solver_report;
  ASSERT_EQ(r.parameters.size(), 8u);
  const double expected[8] = {h.k_h, h.k_hp, h.k_v, h.k_vp, 0.9, 0.02, 0.03, 0.05};
  for (std::size_t i = 0; i < 8; ++i) {
    EXPECT_NEAR(r.parameters[i].value, expected[i], kRelative * expected[i]) << r.parameters[i].name;
  }
}

}  // namespace
}  // namespace aerobat::identification
