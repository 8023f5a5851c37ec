// Identification time for logs at 100 Hz, four parameters, sparse (SuiteSparse) against dense solver,
// one thread. The 60 s log is the target case; the dense solver's Jacobian there would be a
// 720k x 1.6k dense matrix (9 GB), so the dense comparison uses a 10 s log (20 s took 84 s dense).
// Run: taskset -c 0 build/bench/identification_bench --benchmark_repetitions=3
#include <benchmark/benchmark.h>

#include <sstream>

#include "aerobat/identification/identify.h"
#include "aerobat/simulation/scenario.h"

namespace {

using namespace aerobat;

identification::FlightLog log_at_100Hz(int seconds) {
  {
    // The closed loop at 100 Hz, logged every step (the thrust polynomial of each step is exact).
    const std::string text = std::string("scenario: bench\nplanform: ") + AEROBAT_SOURCE_DIR +
                             "/planforms/nexus.yaml\nplant: simple\nlookup: coordinated\n"
                             "trajectory: {type: helix, centre_m: [0, 0, -10], radius_m: 5.0, rate_radps: 0.8, "
                             "climb_mps: 0.3, duration_s: " + std::to_string(seconds) + "}\nsimulation: {dt_s: 0.01, initial_offset_m: [0.3, -0.2, 0.1]}\n";
    std::ostringstream csv;
    simulation::run_scenario(simulation::parse_scenario(text, "bench.yaml"), &csv);
    return identification::parse_flight_log(csv.str(), "bench.csv");
  }
}

/// Arguments: log length [s], 1 = sparse / 0 = dense.
void BM_IdentifyAt100Hz(benchmark::State& state) {
  const geometry::Planform planform = geometry::load_planform(std::string(AEROBAT_SOURCE_DIR) + "/planforms/nexus.yaml");
  identification::IdentifyOptions options;
  options.sparse = state.range(1) == 1;
  const identification::FlightLog log = log_at_100Hz(static_cast<int>(state.range(0)));
  for (auto _ : state) {
    const identification::IdentificationResult r = identification::identify(log, planform, options);
    benchmark::DoNotOptimize(r.parameters.data());
    state.counters["iterations"] = r.iterations;
    state.counters["converged"] = r.converged;
  }
  state.SetLabel(std::to_string(state.range(0)) + " s log, " + (options.sparse ? "sparse normal Cholesky (SuiteSparse)" : "dense QR"));
}
BENCHMARK(BM_IdentifyAt100Hz)->Args({60, 1})->Args({20, 1})->Args({10, 1})->Args({10, 0})
    ->Unit(benchmark::kSecond)->Iterations(1);

}  // namespace
