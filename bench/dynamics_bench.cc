// Flight-model timings on the bundled Nexus planform (planforms/nexus.yaml). Results and the exact
// commands: docs/performance.md, "Flight models".
//
//  - SimpleWrench / SimpleDerivative:   SimpleModel::wrench (eqs. 2.7-2.12) and Vehicle::derivative
//                                       (eqs. 3.3-3.6) with it, at one realistic manoeuvring state;
//  - FiniteSectionWrench / ...Derivative: the same with the finite-section strip model (eq. 2.15) at
//                                       about 40 and 100 strips;
//  - SimulatedSecond:                   one simulated second at 1 kHz, i.e. 1000 rk4_step calls (4
//                                       right-hand sides each) with constant inputs, in hover and in
//                                       trimmed level flight at 8 m/s, for the simple vehicle and the
//                                       40-strip finite-section vehicle.
//
// Strip counts. The finite-section model has one strip per lifting-line station and surface covering
// it: on the Nexus, every station of the horizontal plate carries a wing strip and those inside the tail
// span a tail strip too; every station of the vertical plate a fin strip and those inside the fuselage
// a fuselage strip. The total therefore moves in steps of 1 to 4 with solver.stations. Searching
// stations from 8 upward (compute_constants on a copy of the planform) gives 41 strips at 15 stations
// (14 gives 38) and exactly 100 strips at 37 stations. Those station counts are fixed below rather than
// searched at start-up because compute_constants crashes at 8 and 27 stations (see
// docs/performance.md); the benchmark checks the strip count it gets and reports it in its label.
#include <benchmark/benchmark.h>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <map>
#include <memory>
#include <string>

#include "aerobat/aero/coefficients.h"
#include "aerobat/dynamics/aero_model.h"
#include "aerobat/dynamics/integrator.h"
#include "aerobat/dynamics/propeller.h"
#include "aerobat/dynamics/state.h"
#include "aerobat/dynamics/trim.h"
#include "aerobat/dynamics/vehicle.h"
#include "aerobat/geometry/planform.h"

namespace {

namespace dyn = aerobat::dynamics;

constexpr double kDegToRad = 3.14159265358979323846 / 180.0;

/// Stations giving the strip counts closest to 40 and 100 on the Nexus (see the header comment).
constexpr int kStations40 = 15;
constexpr int kStrips40 = 41;
constexpr int kStations100 = 37;
constexpr int kStrips100 = 100;

constexpr double kStep_s = 1e-3;       ///< 1 kHz
constexpr int kStepsPerSecond = 1000;  ///< one simulated second
constexpr double kLevelFlightSpeed_mps = 8.0;

/// planforms/nexus.yaml, loaded once per process.
const aerobat::geometry::Planform& nexus() {
  static const aerobat::geometry::Planform planform =
      aerobat::geometry::load_planform(std::string(AEROBAT_SOURCE_DIR) + "/planforms/nexus.yaml");
  return planform;
}

/// compute_constants on a copy of the Nexus with solver.stations = `stations` (0: the planform's own
/// setting), computed once per station count.
const aerobat::aero::AerodynamicConstants& constants(int stations) {
  static std::map<int, aerobat::aero::AerodynamicConstants> cache;
  auto it = cache.find(stations);
  if (it == cache.end()) {
    aerobat::geometry::Planform planform = nexus();
    if (stations > 0) planform.solver.stations = stations;
    it = cache.emplace(stations, aerobat::aero::compute_constants(planform)).first;
  }
  return it->second;
}

int expected_strips(int stations) {
  if (stations == kStations40) return kStrips40;
  if (stations == kStations100) return kStrips100;
  return -1;
}

std::shared_ptr<const dyn::SimpleModel> simple_model() {
  return std::make_shared<const dyn::SimpleModel>(constants(0).simple);
}

std::shared_ptr<const dyn::FiniteSectionModel> finite_section_model(int stations) {
  return std::make_shared<const dyn::FiniteSectionModel>(constants(stations), nexus().mass->cg_B_m);
}

/// A manoeuvring state: 30 deg nose up, sideslipping and rolling.
dyn::RigidBodyState realistic_state() {
  dyn::RigidBodyState s;
  s.q_IB = Eigen::Quaterniond(Eigen::AngleAxisd(30.0 * kDegToRad, Eigen::Vector3d::UnitY()));
  s.v_B_mps = Eigen::Vector3d(5.0, 0.3, 0.8);
  s.w_B_radps = Eigen::Vector3d(0.5, -0.3, 0.2);
  return s;
}

dyn::Inputs realistic_inputs() {
  dyn::Inputs in;
  in.thrust_N = 1.0;
  in.moment_B_Nm = Eigen::Vector3d(0.01, 0.02, 0.01);
  return in;
}

/// Sets the label; returns false (and skips the benchmark) if the strip count is not the expected one.
bool check_and_label(benchmark::State& state, const dyn::FiniteSectionModel& model, int stations) {
  const int strips = model.strip_count();
  state.SetLabel("strips=" + std::to_string(strips) + " stations=" + std::to_string(stations));
  if (strips != expected_strips(stations)) {
    state.SkipWithError(("expected " + std::to_string(expected_strips(stations)) + " strips, got " +
                         std::to_string(strips) + ": update kStations40/kStations100")
                            .c_str());
    return false;
  }
  return true;
}

void time_wrench(benchmark::State& state, const dyn::AeroModel& model) {
  const dyn::RigidBodyState s = realistic_state();
  const dyn::Inputs in = realistic_inputs();
  Eigen::Vector3d v = s.v_B_mps, w = s.w_B_radps;
  // The wake the vehicle passes to the model at this state (static momentum theory, eq. 2.13).
  double wake = dyn::PropellerModel::from_planform(nexus()).wake_velocity_mps(in.thrust_N, v.x());
  for (auto _ : state) {
    benchmark::DoNotOptimize(v);
    benchmark::DoNotOptimize(w);
    benchmark::DoNotOptimize(wake);
    dyn::Wrench out = model.wrench(v, w, wake);
    benchmark::DoNotOptimize(out);
    benchmark::ClobberMemory();
  }
}

void time_derivative(benchmark::State& state, const dyn::Vehicle& vehicle) {
  dyn::RigidBodyState s = realistic_state();
  dyn::Inputs in = realistic_inputs();
  for (auto _ : state) {
    benchmark::DoNotOptimize(s);
    benchmark::DoNotOptimize(in);
    dyn::StateDerivative d = vehicle.derivative(s, in);
    benchmark::DoNotOptimize(d);
    benchmark::ClobberMemory();
  }
}

void BM_SimpleWrench(benchmark::State& state) {
  const auto model = simple_model();
  time_wrench(state, *model);
}
BENCHMARK(BM_SimpleWrench)->Unit(benchmark::kNanosecond);

void BM_SimpleDerivative(benchmark::State& state) {
  const dyn::Vehicle vehicle(nexus(), simple_model());
  time_derivative(state, vehicle);
}
BENCHMARK(BM_SimpleDerivative)->Unit(benchmark::kNanosecond);

void BM_FiniteSectionWrench(benchmark::State& state) {
  const int stations = static_cast<int>(state.range(0));
  const auto model = finite_section_model(stations);
  if (!check_and_label(state, *model, stations)) return;
  time_wrench(state, *model);
}
BENCHMARK(BM_FiniteSectionWrench)->ArgName("stations")->Arg(kStations40)->Arg(kStations100)->Unit(benchmark::kNanosecond);

void BM_FiniteSectionDerivative(benchmark::State& state) {
  const int stations = static_cast<int>(state.range(0));
  const auto model = finite_section_model(stations);
  if (!check_and_label(state, *model, stations)) return;
  const dyn::Vehicle vehicle(nexus(), model);
  time_derivative(state, vehicle);
}
BENCHMARK(BM_FiniteSectionDerivative)
    ->ArgName("stations")
    ->Arg(kStations40)
    ->Arg(kStations100)
    ->Unit(benchmark::kNanosecond);

/// 1000 RK4 steps of 1 ms from `x0` under constant `in`.
void time_simulated_second(benchmark::State& state, const dyn::Vehicle& vehicle, const dyn::RigidBodyState& x0,
                           const dyn::Inputs& in) {
  const auto f = [&vehicle, &in](double, const dyn::RigidBodyState& x) { return vehicle.derivative(x, in); };
  for (auto _ : state) {
    dyn::RigidBodyState x = x0;
    benchmark::DoNotOptimize(x);
    for (int k = 0; k < kStepsPerSecond; ++k) x = dyn::rk4_step(f, k * kStep_s, x, kStep_s);
    benchmark::DoNotOptimize(x);
    benchmark::ClobberMemory();
  }
}

/// Hover: nose up 90 deg about y, at rest, thrust = weight, zero moment.
void run_hover(benchmark::State& state, const dyn::Vehicle& vehicle) {
  dyn::RigidBodyState x0;
  x0.q_IB = Eigen::Quaterniond(Eigen::AngleAxisd(90.0 * kDegToRad, Eigen::Vector3d::UnitY()));
  dyn::Inputs in;
  in.thrust_N = vehicle.weight_N();
  time_simulated_second(state, vehicle, x0, in);
}

/// Level flight: the vehicle's own trim at 8 m/s (thrust and the actuator moment that holds w = 0).
void run_level(benchmark::State& state, const dyn::Vehicle& vehicle) {
  const dyn::TrimPoint trim = dyn::trim_level_flight(vehicle, kLevelFlightSpeed_mps);
  if (!trim.feasible) {
    state.SkipWithError(("no feasible level-flight trim: " + trim.note).c_str());
    return;
  }
  dyn::Inputs in;
  in.thrust_N = trim.thrust_N;
  in.moment_B_Nm = trim.moment_required_B_Nm;
  time_simulated_second(state, vehicle, trim.state, in);
}

void BM_SimulatedSecondSimpleHover(benchmark::State& state) {
  const dyn::Vehicle vehicle(nexus(), simple_model());
  run_hover(state, vehicle);
}
BENCHMARK(BM_SimulatedSecondSimpleHover)->Unit(benchmark::kMillisecond);

void BM_SimulatedSecondSimpleLevel(benchmark::State& state) {
  const dyn::Vehicle vehicle(nexus(), simple_model());
  run_level(state, vehicle);
}
BENCHMARK(BM_SimulatedSecondSimpleLevel)->Unit(benchmark::kMillisecond);

void BM_SimulatedSecondFiniteSectionHover(benchmark::State& state) {
  const auto model = finite_section_model(kStations40);
  if (!check_and_label(state, *model, kStations40)) return;
  const dyn::Vehicle vehicle(nexus(), model);
  run_hover(state, vehicle);
}
BENCHMARK(BM_SimulatedSecondFiniteSectionHover)->Unit(benchmark::kMillisecond);

void BM_SimulatedSecondFiniteSectionLevel(benchmark::State& state) {
  const auto model = finite_section_model(kStations40);
  if (!check_and_label(state, *model, kStations40)) return;
  const dyn::Vehicle vehicle(nexus(), model);
  run_level(state, vehicle);
}
BENCHMARK(BM_SimulatedSecondFiniteSectionLevel)->Unit(benchmark::kMillisecond);

}  // namespace
