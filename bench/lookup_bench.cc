// Timings of the optimisation-based look-up rules (docs/control.md, section 14; results and commands in
// docs/performance.md, "Optimal look-up rules").
//
//  - OptimalLookup/rule:0|1   one closest (0) or blended (1) look-up with its derivatives (R_d', R_d'',
//                             T_d', T_d'') on the perfect-tracking requests of the 10 m hover-to-hover
//                             move (beta = 0) at t = 5.5 s (3.3 m/s, in blended's blend: w = 0.92),
//                             alternating between t and t + 1 ms, so that the warm start is one step
//                             old as in the loop (the Newton path);
//  - OptimalLookupCold/rule:0|1  the same look-up from a fresh rule each iteration (the NLopt path);
//  - ClosedLoopClosest/case:0|1  40 s of the four-point hover (0) or the 12 s hover-move-hover (1)
//                             at 1 kHz with closest, sampled control, no log, simple plant; `rtf` is
//                             simulated seconds per wall second of the loop (run_scenario's own timing);
//  - ClosedLoopClosestOnly/case:0|1  the same runs with plant and controller built first (as run_scenario
//                             builds them, closed_loop_bench.cc's Loop) and only simulation::run_closed_loop
//                             timed, adding `rtf_cpu`, simulated seconds per CPU second of the loop,
//                             which another process on the same core does not change.
#include <benchmark/benchmark.h>

#include <Eigen/Core>
#include <array>
#include <memory>
#include <string>

#include "aerobat/aero/coefficients.h"
#include "aerobat/control/backstepping.h"
#include "aerobat/control/lookup.h"
#include "aerobat/control/optimal_lookup.h"
#include "aerobat/dynamics/aero_model.h"
#include "aerobat/dynamics/vehicle.h"
#include "aerobat/geometry/planform.h"
#include "aerobat/simulation/closed_loop.h"
#include "aerobat/simulation/scenario.h"
#include "closed_loop_timing.h"

namespace {

namespace sim = aerobat::simulation;
namespace ctl = aerobat::control;

std::string source_path(const std::string& relative) { return std::string(AEROBAT_SOURCE_DIR) + "/" + relative; }

/// tests/control/optimal_lookup_test.cc's hover, 10 m move at up to 3.3 m/s, hover (sampled control).
sim::Scenario hover_move_hover(const std::string& rule) {
  return sim::parse_scenario("scenario: hfh\nplanform: " + source_path("planforms/nexus.yaml") + "\nplant: simple\nlookup: " +
                                 rule +
                                 "\ntrajectory:\n  type: hover_to_hover\n  from_m: [0, 0, -5]\n  to_m: [10, 0, -5]\n"
                                 "  beta_deg: 0\n  end_s: 12\nsimulation:\n  dt_s: 0.001\n"
                                 "  initial_offset_m: [0.05, 0.0, 0.0]\n  transient_s: 2\n",
                             "hfh.yaml");
}

ctl::ForceModel force_model(const sim::Scenario& sc) {
  const aerobat::geometry::Planform planform = aerobat::geometry::load_planform(sc.planform_path);
  const aerobat::aero::AerodynamicConstants constants = aerobat::aero::compute_constants(planform);
  return ctl::ForceModel{constants.simple, planform.air_density_kg_m3, planform.propeller->disc_area_m2(),
                         planform.mass->mass_kg};
}

/// The look-up request of perfect tracking at the reference's sample (closed_loop_bench.cc's).
ctl::LookupRequest perfect_tracking_request(const ctl::TrajectorySample& ref, double mass_kg) {
  const Eigen::Vector3d g(0, 0, aerobat::dynamics::kStandardGravity_mps2);
  ctl::LookupRequest req;
  req.force_I_N = {mass_kg * (ref.p_I[2] - g), mass_kg * ref.p_I[3], mass_kg * ref.p_I[4]};
  req.velocity_I_mps = {ref.p_I[1], ref.p_I[2], ref.p_I[3]};
  req.beta_rad = ref.beta_rad;
  return req;
}

constexpr double kLookupAt_s = 5.5;
const char* rule_name(int rule) { return rule == 0 ? "closest" : "blended"; }

struct Requests {
  ctl::ForceModel model;
  std::array<ctl::LookupRequest, 2> request;
};
Requests requests(int rule) {
  const sim::Scenario sc = hover_move_hover(rule_name(rule));
  Requests r{force_model(sc), {}};
  for (int k = 0; k < 2; ++k) {
    r.request[static_cast<std::size_t>(k)] =
        perfect_tracking_request(sc.trajectory->sample(kLookupAt_s + k * sc.options.dt_s), r.model.mass_kg);
  }
  return r;
}

void BM_OptimalLookup(benchmark::State& state) {
  const int rule = static_cast<int>(state.range(0));
  const Requests r = requests(rule);
  std::unique_ptr<ctl::LookupRule> lookup = ctl::make_lookup_rule(rule_name(rule));
  for (int k = 0; k < 4; ++k) lookup->lookup(r.request[static_cast<std::size_t>(k % 2)], r.model);
  const ctl::LookupResult first = lookup->lookup(r.request[0], r.model);
  const auto* optimal = dynamic_cast<const ctl::OptimalLookupBase*>(lookup.get());
  if (!first.converged || optimal->last_path() != ctl::OptimalLookupPath::kNewton) {
    state.SkipWithError("the warm look-up does not take the Newton path at the benchmark's request");
    return;
  }
  state.SetLabel(std::string(rule_name(rule)) + " warm (Newton), |u| = " +
                 std::to_string(r.request[0].velocity_I_mps.value.norm()) + " m/s");
  std::size_t k = 1;
  for (auto _ : state) {
    ctl::LookupResult out = lookup->lookup(r.request[k], r.model);
    benchmark::DoNotOptimize(out);
    k ^= 1;
  }
}
BENCHMARK(BM_OptimalLookup)->ArgName("rule")->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);

void BM_OptimalLookupCold(benchmark::State& state) {
  const int rule = static_cast<int>(state.range(0));
  const Requests r = requests(rule);
  const std::unique_ptr<ctl::LookupRule> prototype = ctl::make_lookup_rule(rule_name(rule));
  state.SetLabel(std::string(rule_name(rule)) + " cold (NLopt SLSQP + Newton polish)");
  for (auto _ : state) {
    std::unique_ptr<ctl::LookupRule> lookup = prototype->clone();
    ctl::LookupResult out = lookup->lookup(r.request[0], r.model);
    benchmark::DoNotOptimize(out);
  }
}
BENCHMARK(BM_OptimalLookupCold)->ArgName("rule")->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);

sim::Scenario closed_loop_case(long which) {
  if (which == 1) return hover_move_hover("closest");
  sim::Scenario sc = sim::load_scenario(source_path("data/scenarios/four_point_hover_closest.yaml"));
  sc.options.duration_s = 40.0;
  return sc;
}

void BM_ClosedLoopClosest(benchmark::State& state) {
  const sim::Scenario sc = closed_loop_case(state.range(0));
  const sim::RunSummary last = aerobat::bench::time_run_scenario(state, sc);
  std::string label = state.range(0) == 0 ? "four_point_hover, closest" : "hover_move_hover, closest";
  if (!last.result.completed()) label += " (not completed: " + last.result.reason + ")";
  state.SetLabel(label);
}
BENCHMARK(BM_ClosedLoopClosest)->ArgName("case")->Arg(0)->Arg(1)->UseManualTime()->Unit(benchmark::kMillisecond)->Iterations(1);

/// Plant and controller as run_scenario builds them on the simple plant (closed_loop_bench.cc's Loop).
struct Loop {
  explicit Loop(const sim::Scenario& sc)
      : planform(aerobat::geometry::load_planform(sc.planform_path)),
        constants(aerobat::aero::compute_constants(planform)),
        plant(planform, std::make_shared<aerobat::dynamics::SimpleModel>(constants.simple), aerobat::dynamics::VehicleOptions{}),
        controller(ctl::ForceModel{constants.simple, planform.air_density_kg_m3, planform.propeller->disc_area_m2(),
                                   planform.mass->mass_kg},
                   planform.mass->inertia_B_kg_m2, plant.propeller(), sc.gains, ctl::make_lookup_rule(sc.lookup)) {}
  aerobat::geometry::Planform planform;
  aerobat::aero::AerodynamicConstants constants;
  aerobat::dynamics::Vehicle plant;
  ctl::BacksteppingController controller;
};

void BM_ClosedLoopClosestOnly(benchmark::State& state) {
  const sim::Scenario sc = closed_loop_case(state.range(0));
  const Loop loop(sc);
  const sim::ClosedLoopResult last = aerobat::bench::time_closed_loop(state, loop.plant, loop.controller, sc);
  state.SetLabel(std::string(state.range(0) == 0 ? "four_point_hover" : "hover_move_hover") + ", closest" +
                 (last.completed() ? "" : " (not completed)"));
}
BENCHMARK(BM_ClosedLoopClosestOnly)->ArgName("case")->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond)->Iterations(1);

}  // namespace
