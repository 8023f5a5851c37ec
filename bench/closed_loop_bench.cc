// Closed-loop timings: the back-stepping controller with the look-up rules, tracking the four-point
// hover (data/scenarios/four_point_hover_beta.yaml). Results and the exact commands: docs/performance.md,
// "Closed loop".
//
//  - ClosedLoopFourPointHover/plant:0   40 s of the four-point hover at 1 kHz, beta-coordinated look-up,
//                                       sampled control, no log, on the simple plant (the scenario as
//                                       shipped but for its duration);
//  - ClosedLoopFourPointHover/plant:1   the same on the finite-section plant with 41 strips (a copy of
//                                       planforms/nexus.yaml with solver.stations = 15, written to a
//                                       temporary directory). The controller is designed on the simple
//                                       model, which has no aerodynamic moment; this plant has a large
//                                       pitching moment and the loop may diverge. The case then times the
//                                       simulated seconds up to the divergence and says so in its label.
//  - ClosedLoopOnly/plant:0|1           the same two runs, with plant and controller built as run_scenario
//                                       builds them and only simulation::run_closed_loop timed, so that
//                                       both the wall and the CPU time of the loop are measured;
//  - ControllerCompute/rule:0|1         one BacksteppingController::compute at a tracking state, with the
//                                       beta-coordinated (0) or coordinated (1) look-up;
//  - Lookup/rule:0|1                    one LookupRule::lookup on a tracking request.
//
// ClosedLoopFourPointHover calls simulation::run_scenario and reports its own wall time of the loop
// (manual timing): the set-up it does first (loading the planform, computing the aerodynamic constants,
// building plant and controller) is not in the `Time` column, but it is in the `CPU` column. The
// counter `rtf` is the real-time factor, simulated seconds per wall second of the loop, as `aerobat
// simulate` prints it. ClosedLoopOnly adds `rtf_cpu`, simulated seconds per CPU second of the loop, which
// another process on the same core does not change.
#include <benchmark/benchmark.h>

#include <Eigen/Core>
#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <stdexcept>
#include <sstream>
#include <string>

#include "aerobat/aero/coefficients.h"
#include "aerobat/control/backstepping.h"
#include "aerobat/control/lookup.h"
#include "aerobat/control/lqr.h"
#include "aerobat/dynamics/aero_model.h"
#include "aerobat/dynamics/vehicle.h"
#include "aerobat/geometry/planform.h"
#include "aerobat/simulation/closed_loop.h"
#include "aerobat/simulation/scenario.h"
#include "closed_loop_timing.h"

namespace {

namespace sim = aerobat::simulation;
namespace ctl = aerobat::control;
namespace dyn = aerobat::dynamics;

constexpr double kDuration_s = 40.0;  ///< simulated time of the closed-loop cases
constexpr int kStations40 = 15;       ///< solver.stations giving 41 strips on the Nexus (dynamics_bench.cc)
constexpr int kStrips40 = 41;

std::string source_path(const std::string& relative) { return std::string(AEROBAT_SOURCE_DIR) + "/" + relative; }

sim::Scenario shipped_scenario(const std::string& name) {
  return sim::load_scenario(source_path("data/scenarios/" + name + ".yaml"));
}

/// A copy of planforms/nexus.yaml with solver.stations = kStations40, in a temporary directory (written
/// once per process). The planform refers to no other file, so the copy can live anywhere.
const std::string& nexus_40_strips_path() {
  static const std::string path = [] {
    std::ifstream in(source_path("planforms/nexus.yaml"));
    std::stringstream buffer;
    buffer << in.rdbuf();
    std::string text = buffer.str();
    const std::string key = "\n  stations: 80\n";  // the solver section's line (surface stations are lists)
    const std::size_t at = text.find(key, text.find("\nsolver:\n"));
    if (at == std::string::npos) throw std::runtime_error("planforms/nexus.yaml: 'solver: stations: 80' not found");
    text.replace(at, key.size(), "\n  stations: " + std::to_string(kStations40) + "\n");
    const std::filesystem::path dir = std::filesystem::temp_directory_path() / "aerobat_closed_loop_bench";
    std::filesystem::create_directories(dir);
    const std::filesystem::path file = dir / "nexus_stations_15.yaml";
    std::ofstream(file) << text;
    return file.string();
  }();
  return path;
}

/// The scenario of the closed-loop cases: four-point hover, 40 s, on the given plant.
sim::Scenario four_point_hover(bool finite_section) {
  sim::Scenario sc = shipped_scenario("four_point_hover_beta");
  sc.options.duration_s = kDuration_s;
  if (finite_section) {
    sc.plant = sim::PlantKind::kFiniteSection;
    sc.planform_path = nexus_40_strips_path();
  }
  return sc;
}

/// Strip count of the finite-section model that run_scenario builds for this planform.
int strip_count(const std::string& planform_path) {
  const aerobat::geometry::Planform planform = aerobat::geometry::load_planform(planform_path);
  const dyn::FiniteSectionModel model(aerobat::aero::compute_constants(planform), planform.mass->cg_B_m);
  return model.strip_count();
}

/// Plant and controller as run_scenario builds them for a scenario (constants computed in memory).
struct Loop {
  explicit Loop(const sim::Scenario& sc)
      : planform(aerobat::geometry::load_planform(sc.planform_path)),
        constants(aerobat::aero::compute_constants(planform)),
        plant(planform, aero_model(sc, planform, constants), vehicle_options(sc)),
        controller(ctl::ForceModel{constants.simple, planform.air_density_kg_m3, planform.propeller->disc_area_m2(),
                                   planform.mass->mass_kg},
                   planform.mass->inertia_B_kg_m2, plant.propeller(), sc.gains, ctl::make_lookup_rule(sc.lookup)) {}

  static std::shared_ptr<const dyn::AeroModel> aero_model(const sim::Scenario& sc,
                                                          const aerobat::geometry::Planform& planform,
                                                          const aerobat::aero::AerodynamicConstants& constants) {
    if (sc.plant == sim::PlantKind::kSimple) return std::make_shared<dyn::SimpleModel>(constants.simple);
    dyn::FiniteSectionOptions fs;
    fs.angular_velocity_term = sc.plant != sim::PlantKind::kFiniteSectionNoOmega;
    fs.wake_term = sc.plant != sim::PlantKind::kFiniteSectionNoWake;
    return std::make_shared<dyn::FiniteSectionModel>(constants, planform.mass->cg_B_m, fs);
  }
  static dyn::VehicleOptions vehicle_options(const sim::Scenario& sc) {
    dyn::VehicleOptions o;
    o.saturate_thrust = sc.saturate_thrust;
    o.max_moment_B_Nm = sc.max_moment_B_Nm;
    return o;
  }

  aerobat::geometry::Planform planform;
  aerobat::aero::AerodynamicConstants constants;
  dyn::Vehicle plant;
  ctl::BacksteppingController controller;
};

void BM_ClosedLoopFourPointHover(benchmark::State& state) {
  const bool finite_section = state.range(0) == 1;
  const sim::Scenario sc = four_point_hover(finite_section);
  std::string label = finite_section ? "finite_section" : "simple";
  if (finite_section) {
    const int strips = strip_count(sc.planform_path);
    label += " strips=" + std::to_string(strips);
    if (strips != kStrips40) {
      state.SkipWithError(("expected " + std::to_string(kStrips40) + " strips, got " + std::to_string(strips)).c_str());
      return;
    }
  }
  const sim::RunSummary last = aerobat::bench::time_run_scenario(state, sc);
  if (!last.result.completed()) {
    char note[96];
    std::snprintf(note, sizeof note, " %s at t=%.3f s (rtf over the simulated time until then)",
                  aerobat::simulation::to_string(last.result.termination), last.result.stopped_at_s);
    label += note;
  }
  state.SetLabel(label);
}
// One 40 s run per repetition on the simple plant (about 70 ms), so the median over repetitions is the
// median run; ten runs per repetition on the finite-section plant, whose run stops at the divergence
// after a few milliseconds.
BENCHMARK(BM_ClosedLoopFourPointHover)->ArgName("plant")->Arg(0)->UseManualTime()->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK(BM_ClosedLoopFourPointHover)->ArgName("plant")->Arg(1)->UseManualTime()->Unit(benchmark::kMillisecond)->Iterations(10);

/// run_closed_loop alone, from a fresh copy of the controller (its look-up starts cold) each iteration.
void BM_ClosedLoopOnly(benchmark::State& state) {
  const bool finite_section = state.range(0) == 1;
  const sim::Scenario sc = four_point_hover(finite_section);
  const Loop loop(sc);
  std::string label = finite_section ? "finite_section" : "simple";
  if (finite_section) {
    const int strips = dynamic_cast<const dyn::FiniteSectionModel&>(loop.plant.aero()).strip_count();
    label += " strips=" + std::to_string(strips);
    if (strips != kStrips40) {
      state.SkipWithError(("expected " + std::to_string(kStrips40) + " strips, got " + std::to_string(strips)).c_str());
      return;
    }
  }
  const sim::ClosedLoopResult last = aerobat::bench::time_closed_loop(state, loop.plant, loop.controller, sc);
  if (!last.completed()) {
    char note[96];
    std::snprintf(note, sizeof note, " %s at t=%.3f s (rtf over the simulated time until then)",
                  aerobat::simulation::to_string(last.termination), last.stopped_at_s);
    label += note;
  }
  state.SetLabel(label);
}
BENCHMARK(BM_ClosedLoopOnly)->ArgName("plant")->Arg(0)->Unit(benchmark::kMillisecond)->Iterations(1);
BENCHMARK(BM_ClosedLoopOnly)->ArgName("plant")->Arg(1)->Unit(benchmark::kMillisecond)->Iterations(10);

// --- Micro-benchmarks -----------------------------------------------------------------------------

/// The scenario of each rule's micro-benchmarks and the time of its tracking state: the four-point hover
/// in the middle of its first transition (moving, beta held), and the helix after its transient.
struct RuleCase {
  const char* scenario;
  double t_s;
};
RuleCase rule_case(int rule) {
  return rule == 0 ? RuleCase{"four_point_hover_beta", 12.5} : RuleCase{"helix_coordinated", 15.0};
}

/// Runs the scenario on the simple plant up to the tracking time and keeps the last two steps: the
/// controller's inputs at t and t + dt, and the controller with its look-up warm-started there.
struct TrackingState {
  std::unique_ptr<Loop> loop;
  std::array<ctl::TrajectorySample, 2> reference;
  std::array<ctl::ControllerInput, 2> input;
};

TrackingState tracking_state(int rule) {
  const RuleCase rc = rule_case(rule);
  sim::Scenario sc = shipped_scenario(rc.scenario);
  sc.options.duration_s = rc.t_s + 2 * sc.options.dt_s;
  TrackingState ts;
  ts.loop = std::make_unique<Loop>(sc);
  sim::Estimator estimator(sc.noise);
  long n = 0;
  sim::run_closed_loop(ts.loop->plant, ts.loop->controller, *sc.trajectory, estimator, sc.options,
                       [&](const sim::StepRecord& r) {
                         const std::size_t slot = static_cast<std::size_t>(n++ % 2);
                         ts.reference[slot] = r.reference;
                         ts.input[slot] = ctl::ControllerInput{r.state, r.thrust_N, r.thrust_rate_Nps};
                       });
  return ts;
}

const char* rule_label(int rule) { return rule == 0 ? "beta_coordinated" : "coordinated"; }

/// One compute per iteration, alternating between the two consecutive steps, so that the look-up's warm
/// start is always one step (1 ms) old, as in the loop.
void BM_ControllerCompute(benchmark::State& state) {
  const int rule = static_cast<int>(state.range(0));
  TrackingState ts = tracking_state(rule);
  state.SetLabel(std::string(rule_label(rule)) + " at t=" + std::to_string(rule_case(rule).t_s) + " s");
  std::size_t k = 0;
  for (auto _ : state) {
    ctl::ControllerOutput out = ts.loop->controller.compute(ts.reference[k], ts.input[k]);
    benchmark::DoNotOptimize(out);
    k ^= 1;
  }
}
BENCHMARK(BM_ControllerCompute)->ArgName("rule")->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);

/// The look-up request of perfect tracking at the reference's time t: zero position error, so
/// a_d = p_r'' and the velocity, acceleration and jerk are the reference's.
ctl::LookupRequest perfect_tracking_request(const ctl::TrajectorySample& ref, double mass_kg) {
  const Eigen::Vector3d g(0, 0, dyn::kStandardGravity_mps2);
  ctl::LookupRequest req;
  req.force_I_N = {mass_kg * (ref.p_I[2] - g), mass_kg * ref.p_I[3], mass_kg * ref.p_I[4]};
  req.velocity_I_mps = {ref.p_I[1], ref.p_I[2], ref.p_I[3]};
  req.beta_rad = ref.beta_rad;
  return req;
}

/// One lookup per iteration on the perfect-tracking requests at t and t + dt, alternating (warm start
/// one step old), with the rule warm-started on that path first.
void BM_Lookup(benchmark::State& state) {
  const int rule = static_cast<int>(state.range(0));
  const RuleCase rc = rule_case(rule);
  const sim::Scenario sc = shipped_scenario(rc.scenario);
  const Loop loop(sc);
  const ctl::ForceModel& model = loop.controller.model();
  const std::array<ctl::LookupRequest, 2> request = {
      perfect_tracking_request(sc.trajectory->sample(rc.t_s), model.mass_kg),
      perfect_tracking_request(sc.trajectory->sample(rc.t_s + sc.options.dt_s), model.mass_kg)};
  std::unique_ptr<ctl::LookupRule> lookup = ctl::make_lookup_rule(rule_label(rule));
  const ctl::LookupResult first = lookup->lookup(request[0], model);
  if (!first.converged || first.fallback) {
    state.SkipWithError("the look-up does not converge at the benchmark's request");
    return;
  }
  state.SetLabel(std::string(rule_label(rule)) + " at t=" + std::to_string(rc.t_s) + " s");
  std::size_t k = 1;
  for (auto _ : state) {
    ctl::LookupResult out = lookup->lookup(request[k], model);
    benchmark::DoNotOptimize(out);
    k ^= 1;
  }
}
BENCHMARK(BM_Lookup)->ArgName("rule")->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);

/// The gain-scheduled LQR's design for the Nexus (control/lqr.h): the default grid's 13 trims,
/// linearisations and Riccati solves, as run_scenario builds it for every run of `controller.law: lqr`.
void BM_LqrSchedule(benchmark::State& state) {
  const Loop loop(four_point_hover(false));
  const ctl::LqrPlant design{loop.controller.model(), loop.planform.mass->inertia_B_kg_m2, loop.plant.propeller()};
  for (auto _ : state) {
    const ctl::LqrSchedule schedule(design, ctl::LqrScheduleGrid{}, ctl::LqrWeights{});
    benchmark::DoNotOptimize(schedule.points().data());
  }
}
BENCHMARK(BM_LqrSchedule)->Unit(benchmark::kMillisecond);

}  // namespace
