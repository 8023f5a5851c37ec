// The multiple-shooting intervals' hand-assembled Jacobian (src/identification/shooting.h,
// IntervalCost: one fixed-size Jet pass over node j's moving state and theta, the position and the
// next node's blocks by hand) against the Jet derivatives of the whole interval that identify() used
// before (ceres::DynamicAutoDiffCostFunction<Interval, 8>), on random node states and parameters.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <random>
#include <sstream>
#include <vector>

#include "../../src/identification/shooting.h"
#include "aerobat/aero/coefficients.h"
#include "aerobat/dynamics/aero_model.h"
#include "aerobat/dynamics/vehicle.h"
#include "aerobat/simulation/scenario.h"
#include "test_support.h"

namespace aerobat::identification::shooting {
namespace {

/// Largest difference of a Jacobian entry from the reference's, relative to the block's largest
/// entry. Every entry is the same chain rule (the continuity's derivative through the integrated
/// state in another order, the position's weight written out), so they agree to rounding: measured
/// bit-identical (GCC 12, x86-64, Release); a wrong term (a missing lane, a sign, a row off by one) is
/// off by the entry's whole size.
constexpr double kJacobianTolerance = 1e-12;
/// The residuals are the functor's arithmetic in doubles either way: equal up to how a compiler may
/// contract a product and a sum (none on x86-64 without FMA flags).
constexpr double kResidualTolerance = 1e-13;

const geometry::Planform& nexus() {
  static const geometry::Planform planform = testing::shipped_planform("nexus");
  return planform;
}

/// 1 s of the closed-loop helix at 5 ms: 200 rows, enough for intervals of 0.5 s.
const FlightLog& helix_log() {
  static const FlightLog log = [] {
    std::ostringstream scenario;
    scenario << "scenario: jacobian\nplanform: " << testing::source_path("planforms/nexus.yaml")
             << "\nplant: simple\nlookup: coordinated\ntrajectory: {type: helix, centre_m: [0, 0, -10], radius_m: 5.0, "
                "rate_radps: 0.8, climb_mps: 0.3, duration_s: 1}\nsimulation: {dt_s: 0.005, initial_offset_m: [0.3, -0.4, 0.2]}\n";
    std::ostringstream csv;
    simulation::run_scenario(simulation::parse_scenario(scenario.str(), "jacobian.yaml"), &csv);
    return parse_flight_log(csv.str(), "jacobian.csv");
  }();
  return log;
}

Model nexus_model(bool thrust_gain, bool damping) {
  const geometry::Planform& p = nexus();
  return Model{p.mass->mass_kg, p.mass->inertia_B_kg_m2, p.mass->inertia_B_kg_m2.inverse(),
               p.air_density_kg_m3 * p.propeller->disc_area_m2(), dynamics::PropellerModel::from_planform(p), thrust_gain, damping};
}

/// Node states near the log's rows (position, attitude, velocity and rate each moved at random) and
/// parameters near the truth: the parameter blocks of one interval, laid out as identify() lays them.
struct RandomPoint {
  std::array<double, 13> node{}, next{};
  std::vector<double> theta;
};

std::array<double, 13> perturbed_state(const dynamics::RigidBodyState& s, std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const Eigen::Vector3d tilt(0.2 * u(rng), 0.2 * u(rng), 0.2 * u(rng));
  const Eigen::Quaterniond q = (s.q_IB * Eigen::Quaterniond(Eigen::AngleAxisd(tilt.norm(), tilt.normalized()))).normalized();
  return {s.p_I_m.x() + u(rng), s.p_I_m.y() + u(rng), s.p_I_m.z() + u(rng), q.w(), q.x(), q.y(), q.z(),
          s.v_B_mps.x() + 0.5 * u(rng), s.v_B_mps.y() + 0.5 * u(rng), s.v_B_mps.z() + 0.5 * u(rng),
          s.w_B_radps.x() + 0.3 * u(rng), s.w_B_radps.y() + 0.3 * u(rng), s.w_B_radps.z() + 0.3 * u(rng)};
}

RandomPoint random_point(const Model& m, std::size_t begin, std::size_t end, std::mt19937& rng) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const aero::SimpleModelConstants k = aero::compute_constants(nexus()).simple;
  RandomPoint p;
  p.node = perturbed_state(helix_log().state[begin], rng);
  p.next = perturbed_state(helix_log().state[std::min(end, helix_log().size() - 1)], rng);
  p.theta = {k.k_h_kg_m * (1.0 + 0.3 * u(rng)), k.k_hp_kg_m * (1.0 + 0.3 * u(rng)), k.k_v_kg_m * (1.0 + 0.3 * u(rng)),
             k.k_vp_kg_m * (1.0 + 0.3 * u(rng))};
  if (m.thrust_gain) p.theta.push_back(1.0 + 0.1 * u(rng));
  for (int i = 0; m.damping && i < 3; ++i) p.theta.push_back(0.02 + 0.02 * u(rng));
  return p;
}

std::vector<const double*> full_blocks(const RandomPoint& p, bool last) {
  std::vector<const double*> b = {&p.node[0], &p.node[3], &p.node[7], &p.node[10], p.theta.data()};
  if (!last) {
    for (int offset : {0, 3, 7, 10}) b.push_back(&p.next[static_cast<std::size_t>(offset)]);
  }
  return b;
}

std::vector<const double*> translational_blocks(const RandomPoint& p, bool last) {
  // The translational state is (p, v): node[0..2] and node[7..9].
  std::vector<const double*> b = {&p.node[0], &p.node[7], p.theta.data()};
  if (!last) {
    b.push_back(&p.next[0]);
    b.push_back(&p.next[7]);
  }
  return b;
}

/// Evaluates both cost functions at the blocks and compares residuals and every block's Jacobian.
template <typename Interval>
void expect_same_jacobian(const Interval& interval, int n, const std::vector<const double*>& blocks, const std::string& what) {
  auto* functor = new Interval(interval);
  ceres::DynamicAutoDiffCostFunction<Interval, 8> reference(functor);
  for (int size : Interval::kBlockSize) reference.AddParameterBlock(size);
  reference.AddParameterBlock(n);
  for (int b = 0; !interval.last && b < Interval::kStateBlocks; ++b) reference.AddParameterBlock(Interval::kBlockSize[b]);
  reference.SetNumResiduals(interval.num_residuals());
  const std::unique_ptr<ceres::CostFunction> fast(interval_cost(interval, n));
  ASSERT_NE(fast, nullptr);
  ASSERT_EQ(fast->num_residuals(), reference.num_residuals());
  ASSERT_EQ(fast->parameter_block_sizes(), reference.parameter_block_sizes());
  ASSERT_EQ(blocks.size(), reference.parameter_block_sizes().size());
  const std::size_t rows = static_cast<std::size_t>(reference.num_residuals());
  std::vector<std::vector<double>> expected_jacobian, jacobian;
  std::vector<double*> expected_pointers, pointers;
  for (int size : reference.parameter_block_sizes()) {
    expected_jacobian.emplace_back(rows * static_cast<std::size_t>(size), 0.0);
    jacobian.emplace_back(rows * static_cast<std::size_t>(size), -1.0);  // every entry must be written
    expected_pointers.push_back(expected_jacobian.back().data());
    pointers.push_back(jacobian.back().data());
  }
  std::vector<double> expected_residuals(rows), residuals(rows), residuals_only(rows);
  ASSERT_TRUE(reference.Evaluate(blocks.data(), expected_residuals.data(), expected_pointers.data()));
  ASSERT_TRUE(fast->Evaluate(blocks.data(), residuals.data(), pointers.data()));
  ASSERT_TRUE(fast->Evaluate(blocks.data(), residuals_only.data(), nullptr));
  double largest_residual = 0.0;
  for (double r : expected_residuals) largest_residual = std::max(largest_residual, std::abs(r));
  for (std::size_t k = 0; k < rows; ++k) {
    ASSERT_NEAR(residuals[k], expected_residuals[k], kResidualTolerance * largest_residual) << what << ", residual " << k;
    ASSERT_NEAR(residuals_only[k], expected_residuals[k], kResidualTolerance * largest_residual) << what << ", residual " << k;
  }
  for (std::size_t b = 0; b < jacobian.size(); ++b) {
    double largest = 0.0, worst = 0.0;
    for (double d : expected_jacobian[b]) largest = std::max(largest, std::abs(d));
    ASSERT_GT(largest, 0.0) << what << ": block " << b << " has no derivative, so this compares nothing";
    for (std::size_t e = 0; e < jacobian[b].size(); ++e) worst = std::max(worst, std::abs(jacobian[b][e] - expected_jacobian[b][e]));
    EXPECT_LE(worst, kJacobianTolerance * largest) << what << ": block " << b << ", largest entry " << largest << ", worst difference " << worst;
  }
}

TEST(OutputErrorModel, IsThePlantsSimpleModelOnTheRigidBodyToRoundingAtRandomStates) {
  // The one rigid body (dynamics/rigid_body.h) and the one force law (dynamics/simple_force.h) as their
  // two users assemble them: the plant's Vehicle::derivative (exact in-plane speeds, Eigen's double
  // quaternion product) and the output error's derivative_split (floored speeds), at the same thrust,
  // moment and constants, with the static wake and the rotor's angular momentum in both.
  const Model m = nexus_model(false, false);
  const aero::SimpleModelConstants k = aero::compute_constants(nexus()).simple;
  const dynamics::Vehicle plant(nexus(), std::make_shared<dynamics::SimpleModel>(k));
  const double theta[8] = {k.k_h_kg_m, k.k_hp_kg_m, k.k_v_kg_m, k.k_vp_kg_m, 1.0, 0.0, 0.0, 0.0};
  /// Sums of a few products of order 10 (m/s^2, rad/s^2) computed in two orders: a few ulps.
  constexpr double kSameEquations = 1e-12;
  std::mt19937 rng(15);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (std::size_t row = 0; row < helix_log().size(); row += 10) {
    const std::array<double, 13> x = perturbed_state(helix_log().state[row], rng);
    const double thrust = 1.5 * (1.0 + u(rng));
    const Eigen::Vector3d moment(0.02 * u(rng), 0.02 * u(rng), 0.02 * u(rng));
    const double qw[7] = {x[3], x[4], x[5], x[6], x[10], x[11], x[12]};
    const double pv[6] = {x[0], x[1], x[2], x[7], x[8], x[9]};
    double dqw[7], dpv[6];
    derivative_split(m, qw, pv, theta, thrust, moment, dqw, dpv, [](double a) { return a; });
    dynamics::RigidBodyState s;
    s.p_I_m = Eigen::Vector3d(x[0], x[1], x[2]);
    s.q_IB = Eigen::Quaterniond(x[3], x[4], x[5], x[6]);
    s.v_B_mps = Eigen::Vector3d(x[7], x[8], x[9]);
    s.w_B_radps = Eigen::Vector3d(x[10], x[11], x[12]);
    const dynamics::StateDerivative d = plant.derivative(s, dynamics::Inputs{thrust, moment});
    for (int i = 0; i < 3; ++i) {
      EXPECT_NEAR(dpv[i], d.p_dot_I_mps[i], kSameEquations * (1 + std::abs(d.p_dot_I_mps[i]))) << "p' " << i;
      EXPECT_NEAR(dpv[3 + i], d.v_dot_B_mps2[i], kSameEquations * (1 + std::abs(d.v_dot_B_mps2[i]))) << "v' " << i;
      EXPECT_NEAR(dqw[4 + i], d.w_dot_B_radps2[i], kSameEquations * (1 + std::abs(d.w_dot_B_radps2[i]))) << "w' " << i;
    }
    for (int i = 0; i < 4; ++i) EXPECT_NEAR(dqw[i], d.q_dot[i], kSameEquations) << "q' " << i;
  }
}

TEST(ShootingJacobian, EqualsTheJetDerivativeOfTheWholeIntervalOnRandomStatesForEveryParameterCount) {
  std::mt19937 rng(19);
  const std::size_t N = helix_log().size();
  std::vector<bool> rejected(N, false);
  rejected[20] = rejected[21] = rejected[150] = true;
  for (const auto& [thrust_gain, damping] : {std::pair{false, false}, {true, false}, {false, true}, {true, true}}) {
    const Model m = nexus_model(thrust_gain, damping);
    for (int trial = 0; trial < 3; ++trial) {
      for (const bool last : {false, true}) {
        const std::size_t begin = last ? 100 : 10, end = last ? N : 110;
        const RandomPoint p = random_point(m, begin, end, rng);
        ShootingInterval interval{&m, &helix_log(), begin, end, last, {100.0, 200.0, 50.0, 100.0}, 1e3};
        interval.rejected = trial == 1 ? &rejected : nullptr;
        const std::string what = "full state, " + std::to_string(m.parameter_count()) + " parameters, trial " +
                                 std::to_string(trial) + (last ? ", last interval" : "");
        expect_same_jacobian(interval, m.parameter_count(), full_blocks(p, last), what);
      }
    }
  }
}

TEST(ShootingJacobian, OfTheTranslationalIntervalEqualsTheJetDerivativeOnRandomStates) {
  std::mt19937 rng(20);
  const std::size_t N = helix_log().size();
  std::vector<bool> rejected(N, false);
  rejected[30] = rejected[160] = true;
  for (const auto& [thrust_gain, damping] : {std::pair{false, false}, {true, false}, {false, true}, {true, true}}) {
    const Model m = nexus_model(thrust_gain, damping);
    for (int trial = 0; trial < 3; ++trial) {
      for (const bool last : {false, true}) {
        const std::size_t begin = last ? 100 : 10, end = last ? N : 110;
        const RandomPoint p = random_point(m, begin, end, rng);
        TranslationalInterval interval{&m, &helix_log(), begin, end, last, 100.0, 50.0, 1e3};
        interval.rejected = trial == 1 ? &rejected : nullptr;
        const std::string what = "translational, " + std::to_string(m.parameter_count()) + " parameters, trial " +
                                 std::to_string(trial) + (last ? ", last interval" : "");
        expect_same_jacobian(interval, m.parameter_count(), translational_blocks(p, last), what);
      }
    }
  }
}

}  // namespace
}  // namespace aerobat::identification::shooting
