// Lifting-line timings on the bundled rectangular AR 6 plate with the flat-plate section law
// (c_l = pi sin 2a, thesis eq. 2.4). Results and the exact commands: docs/performance.md, "Lifting line".
//
//  - NewtonSolve:              one Newton solve at 10 deg from zero circulation, solver built outside the loop;
//  - NewtonConstructAndSolve:  the same, including the O(n^3) construction of the downwash operator;
//  - SweepNewton:              the 91-angle sweep 0..90 deg, default SweepOptions (resolution check at n/2
//                              and the regularised answer at flagged angles) - the headline figure;
//  - SweepNewtonBare:          the same sweep without the resolution check and the regularisation;
//  - ThesisSolve:              algorithm A.1 (81 stations, N = 5) at 10 deg, for comparison.
//  - SweepMultiSurfaceNexus:   the multi-surface lifting line's 91-angle sweep of the Nexus horizontal
//                              plate (wing and tail, n stations each), default SweepOptions.
//  - SweepPath:                the crossover of the dense and the structured Newton path
//                              (docs/lifting-line.md, section 3, "Large n"): a sweep at n stations with
//                              its check at n/2, both on the path chosen by the second argument (0 dense,
//                              1 structured), on the Nexus vertical plate (asymmetric) or rectangular AR 6
//                              (symmetric; third argument 0 or 1), 0..9 deg (fourth argument 9) or 0..90.
#include <benchmark/benchmark.h>

#include <Eigen/Core>
#include <string>
#include <vector>

#include "aerobat/aero/multi_surface.h"
#include "aerobat/aero/newton_solver.h"
#include "aerobat/aero/section_law.h"
#include "aerobat/aero/sweep.h"
#include "aerobat/aero/thesis_solver.h"
#include "aerobat/geometry/planform.h"

namespace {

constexpr double kDegToRad = 3.14159265358979323846 / 180.0;
constexpr double kSingleSolveAlphaDeg = 10.0;

/// The plate of planforms/rectangular_ar6.yaml, loaded once per process.
const aerobat::geometry::Plate& rectangular_ar6_plate() {
  static const aerobat::geometry::Planform planform =
      aerobat::geometry::load_planform(std::string(AEROBAT_SOURCE_DIR) + "/planforms/rectangular_ar6.yaml");
  return planform.horizontal;
}

/// 0, 1, ..., 90 deg in radians.
std::vector<double> sweep_angles_rad() {
  std::vector<double> alphas;
  for (int deg = 0; deg <= 90; ++deg) alphas.push_back(deg * kDegToRad);
  return alphas;
}

void set_stations_label(benchmark::State& state, int stations) {
  state.SetLabel("stations=" + std::to_string(stations));
}

void BM_NewtonSolve(benchmark::State& state) {
  const int stations = static_cast<int>(state.range(0));
  const aerobat::aero::FlatPlateLaw law;
  const aerobat::aero::NewtonLiftingLine solver(rectangular_ar6_plate(), stations, law);
  const Eigen::VectorXd G_initial = Eigen::VectorXd::Zero(stations);
  const double alpha_rad = kSingleSolveAlphaDeg * kDegToRad;
  for (auto _ : state) {
    aerobat::aero::PlateSolution solution = solver.solve(alpha_rad, G_initial);
    benchmark::DoNotOptimize(solution);
  }
  set_stations_label(state, stations);
}
BENCHMARK(BM_NewtonSolve)->Arg(40)->Arg(80)->Arg(200)->Unit(benchmark::kMicrosecond);

void BM_NewtonConstructAndSolve(benchmark::State& state) {
  const int stations = static_cast<int>(state.range(0));
  const aerobat::aero::FlatPlateLaw law;
  const aerobat::geometry::Plate& plate = rectangular_ar6_plate();
  const Eigen::VectorXd G_initial = Eigen::VectorXd::Zero(stations);
  const double alpha_rad = kSingleSolveAlphaDeg * kDegToRad;
  for (auto _ : state) {
    const aerobat::aero::NewtonLiftingLine solver(plate, stations, law);
    aerobat::aero::PlateSolution solution = solver.solve(alpha_rad, G_initial);
    benchmark::DoNotOptimize(solution);
  }
  set_stations_label(state, stations);
}
BENCHMARK(BM_NewtonConstructAndSolve)->Arg(40)->Arg(80)->Arg(200)->Unit(benchmark::kMicrosecond);

void run_sweep(benchmark::State& state, const aerobat::aero::SweepOptions& options) {
  const aerobat::aero::FlatPlateLaw law;
  const aerobat::geometry::Plate& plate = rectangular_ar6_plate();
  const std::vector<double> alphas_rad = sweep_angles_rad();
  for (auto _ : state) {
    std::vector<aerobat::aero::PlateSolution> solutions =
        aerobat::aero::sweep_newton(plate, law, alphas_rad, options);
    benchmark::DoNotOptimize(solutions);
  }
  set_stations_label(state, options.stations);
}

void BM_SweepNewton(benchmark::State& state) {
  aerobat::aero::SweepOptions options;
  options.stations = static_cast<int>(state.range(0));
  run_sweep(state, options);
}
// The sweep's regularised continuation runs on a thread of its own (src/aero/sweep.cc): the CPU column
// counts the whole process's CPU time, as it did when the sweep was one thread, not the main thread's.
BENCHMARK(BM_SweepNewton)->Arg(40)->Arg(80)->Arg(200)->MeasureProcessCPUTime()->Unit(benchmark::kMillisecond);

void BM_SweepNewtonBare(benchmark::State& state) {
  aerobat::aero::SweepOptions options;
  options.stations = static_cast<int>(state.range(0));
  options.check_resolution = false;
  options.regularise = false;
  run_sweep(state, options);
}
BENCHMARK(BM_SweepNewtonBare)->Arg(40)->Arg(80)->Arg(200)->Unit(benchmark::kMillisecond);

void BM_ThesisSolve(benchmark::State& state) {
  const aerobat::aero::FlatPlateLaw law;
  aerobat::aero::ThesisOptions options;
  options.stations = 81;
  options.fourier_terms = 5;
  const aerobat::aero::ThesisLiftingLine solver(rectangular_ar6_plate(), law, options);
  const double alpha_rad = kSingleSolveAlphaDeg * kDegToRad;
  for (auto _ : state) {
    aerobat::aero::PlateSolution solution = solver.solve(alpha_rad);
    benchmark::DoNotOptimize(solution);
  }
  set_stations_label(state, options.stations);
}
BENCHMARK(BM_ThesisSolve)->Unit(benchmark::kMicrosecond);

}  // namespace

namespace {

void BM_SweepMultiSurfaceNexus(benchmark::State& state) {
  static const aerobat::geometry::Planform nexus =
      aerobat::geometry::load_planform(std::string(AEROBAT_SOURCE_DIR) + "/planforms/nexus.yaml");
  const int stations = static_cast<int>(state.range(0));
  const aerobat::aero::FlatPlateLaw law;
  const std::vector<double> alphas = sweep_angles_rad();
  aerobat::aero::SweepOptions options;
  options.stations = stations;
  for (auto _ : state) {
    std::vector<aerobat::aero::PlateSolution> sweep =
        aerobat::aero::sweep_multi_surface(nexus.horizontal, law, alphas, options);
    benchmark::DoNotOptimize(sweep);
  }
  state.SetLabel("surfaces=2 stations_each=" + std::to_string(stations));
}
BENCHMARK(BM_SweepMultiSurfaceNexus)->Arg(40)->Arg(80)->Unit(benchmark::kMillisecond);

void BM_SweepPath(benchmark::State& state) {
  static const aerobat::geometry::Planform nexus =
      aerobat::geometry::load_planform(std::string(AEROBAT_SOURCE_DIR) + "/planforms/nexus.yaml");
  const int stations = static_cast<int>(state.range(0));
  const bool structured = state.range(1) != 0;
  const aerobat::geometry::Plate& plate = state.range(2) == 0 ? *nexus.vertical : rectangular_ar6_plate();
  const int last_deg = static_cast<int>(state.range(3));
  const aerobat::aero::FlatPlateLaw law;
  std::vector<double> alphas;
  for (int deg = 0; deg <= last_deg; ++deg) alphas.push_back(deg * kDegToRad);
  aerobat::aero::SweepOptions options;
  options.stations = stations;
  options.newton.path = structured ? aerobat::aero::NewtonPath::kStructured : aerobat::aero::NewtonPath::kDense;
  int fallbacks = 0;
  for (auto _ : state) {
    std::vector<aerobat::aero::PlateSolution> sweep = aerobat::aero::sweep_newton(plate, law, alphas, options);
    fallbacks = 0;
    for (const auto& s : sweep) fallbacks += s.dense_fallbacks;
    benchmark::DoNotOptimize(sweep);
  }
  state.SetLabel(std::string(structured ? "structured" : "dense") + " dense_fallbacks=" + std::to_string(fallbacks));
}
BENCHMARK(BM_SweepPath)
    ->ArgsProduct({{160, 240, 320, 400, 480, 640, 800}, {0, 1}, {0, 1}, {9, 90}})
    ->MeasureProcessCPUTime()  // the regularised continuation's thread too, as for BM_SweepNewton
    ->Unit(benchmark::kMillisecond);

}  // namespace
