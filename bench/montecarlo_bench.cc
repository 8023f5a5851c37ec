// Monte Carlo throughput (issue 5's target): 1000 runs of a 20 s segment of the four-point hover
// (data/scenarios/four_point_hover_beta.yaml, simple plant, 1 kHz sampled control, the default
// perturbations and noise of `aerobat montecarlo`) on 1 and on 2 threads. Results and the command:
// docs/performance.md, "Monte Carlo".
//
//  - MonteCarlo/runs:1000/threads:1|2   wall time of simulation::run_monte_carlo, set-up included
//                                        (loading the planform and fitting its constants once, ~50 ms);
//                                        counter runs_per_s. Parallel efficiency = time(1) / time(2),
//                                        from the same invocation.
//
// Each case runs once per repetition (a run of 1000 takes tens of seconds): use
// --benchmark_repetitions=3 and read the medians.
#include <benchmark/benchmark.h>

#include <string>

#include "aerobat/simulation/monte_carlo.h"

namespace {

using namespace aerobat;

void MonteCarlo(benchmark::State& state) {
  simulation::Scenario scenario =
      simulation::load_scenario(std::string(AEROBAT_SOURCE_DIR) + "/data/scenarios/four_point_hover_beta.yaml");
  scenario.options.duration_s = 20.0;
  simulation::MonteCarloSpec spec;
  spec.runs = static_cast<std::size_t>(state.range(0));
  const unsigned threads = static_cast<unsigned>(state.range(1));
  std::size_t successes = 0;
  for (auto _ : state) {
    const auto runs = simulation::run_monte_carlo(scenario, spec, {}, threads);
    successes = 0;
    for (const auto& r : runs) successes += r.success;
    benchmark::DoNotOptimize(successes);
  }
  state.counters["runs_per_s"] =
      benchmark::Counter(static_cast<double>(spec.runs), benchmark::Counter::kIsIterationInvariantRate);
  state.counters["success_rate"] = static_cast<double>(successes) / static_cast<double>(spec.runs);
}
BENCHMARK(MonteCarlo)
    ->ArgNames({"runs", "threads"})
    ->Args({1000, 1})
    ->Args({1000, 2})
    ->Iterations(1)
    ->UseRealTime()
    ->Unit(benchmark::kSecond);

}  // namespace
