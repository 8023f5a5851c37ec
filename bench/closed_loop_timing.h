// The closed-loop timings shared by closed_loop_bench.cc and lookup_bench.cc, so that both time the loop
// the same way: run_scenario's own wall time of its loop (ClosedLoopFourPointHover, ClosedLoopClosest)
// and the thread-CPU measurement of simulation::run_closed_loop alone (ClosedLoopOnly, ClosedLoopClosestOnly).
// Not a *_bench.cc: bench/CMakeLists.txt makes no executable of it.
#pragma once

#include <benchmark/benchmark.h>

#include <chrono>
#include <ctime>

#include "aerobat/control/backstepping.h"
#include "aerobat/dynamics/vehicle.h"
#include "aerobat/simulation/closed_loop.h"
#include "aerobat/simulation/scenario.h"

namespace aerobat::bench {

/// Each iteration runs run_scenario without a log and reports its own wall time of the loop (manual
/// timing: the set-up before the loop is not in `Time`). Sets the counters `rtf` (simulated seconds per
/// wall second of the loop) and `sim_s` (the last run's simulated time); returns the last run's summary.
inline simulation::RunSummary time_run_scenario(benchmark::State& state, const simulation::Scenario& sc) {
  double simulated_s = 0.0, wall_s = 0.0;
  simulation::RunSummary last;
  for (auto _ : state) {
    last = simulation::run_scenario(sc, nullptr);
    state.SetIterationTime(last.wall_time_s);
    simulated_s += static_cast<double>(last.result.steps) * sc.options.dt_s;
    wall_s += last.wall_time_s;
  }
  state.counters["rtf"] = simulated_s / wall_s;
  state.counters["sim_s"] = static_cast<double>(last.result.steps) * sc.options.dt_s;
  return last;
}

/// This thread's CPU time [s] (CLOCK_THREAD_CPUTIME_ID): another process on the same core does not change it.
inline double thread_cpu_s() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

/// Each iteration flies run_closed_loop on `plant` from a fresh copy of `controller` (its look-up starts
/// cold) and a fresh estimator of the scenario's noise, outside the timing; the wall and thread-CPU time
/// of the run alone are summed. Sets the counters `rtf` (simulated seconds per wall second), `rtf_cpu`
/// (per CPU second) and `sim_s` (the last run's simulated time), and returns the last run's result.
inline simulation::ClosedLoopResult time_closed_loop(benchmark::State& state, const dynamics::Vehicle& plant,
                                                     const control::BacksteppingController& controller,
                                                     const simulation::Scenario& sc) {
  double simulated_s = 0.0, wall_s = 0.0, cpu_s = 0.0;
  simulation::ClosedLoopResult last;
  for (auto _ : state) {
    state.PauseTiming();
    control::BacksteppingController fresh(controller);
    simulation::Estimator estimator(sc.noise);
    state.ResumeTiming();
    const auto wall0 = std::chrono::steady_clock::now();
    const double cpu0 = thread_cpu_s();
    last = simulation::run_closed_loop(plant, fresh, *sc.trajectory, estimator, sc.options, {});
    cpu_s += thread_cpu_s() - cpu0;
    wall_s += std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
    simulated_s += static_cast<double>(last.steps) * sc.options.dt_s;
  }
  state.counters["rtf"] = simulated_s / wall_s;
  state.counters["rtf_cpu"] = simulated_s / cpu_s;
  state.counters["sim_s"] = static_cast<double>(last.steps) * sc.options.dt_s;
  return last;
}

}  // namespace aerobat::bench
