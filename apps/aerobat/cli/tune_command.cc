// `aerobat tune SCENARIO... --controller backstepping|lqr -o gains.yaml`: one tuning for both
// controllers (docs/tuning.md), with a held-out table before and after.
#include <chrono>
#include <cstdio>

#include "aerobat/error.h"
#include "aerobat/io/files.h"
#include "aerobat/simulation/tune.h"
#include "cli/commands.h"
#include "cli/progress.h"

namespace aerobat::cli {

void apply_gains_option(const std::string& path, simulation::Scenario& scenario) {
  if (!path.empty()) simulation::apply_tuned_gains(simulation::read_tuned_gains(path), scenario);
}

CLI::App* add_tune_command(CLI::App& app, TuneArgs& a) {
  CLI::App* cmd = app.add_subcommand(
      "tune", "tune a controller's gains on training scenarios (NLopt BOBYQA on log-gains), evaluate on held-out ones");
  cmd->add_option("scenarios", a.scenarios, "training scenario files (YAML)")->required();
  add_choice(*cmd, "--controller", a.spec.law, control::controller_law_names(), "the controller law to tune")
      ->required();
  cmd->add_option("-o,--output", a.output, "tuned-gains file (YAML, docs/tuning.md)")->required();
  cmd->add_option("--held-out", a.held_out, "held-out scenario files, flown before and after");
  cmd->add_option("--budget", a.spec.budget, "cost evaluations (each flies every training scenario)")
      ->capture_default_str()
      ->check(CLI::Range(simulation::kMinTuneBudget, simulation::kMaxTuneBudget));
  cmd->add_option("--seed", a.spec.seed, "seed of NLopt's generator (recorded; BOBYQA draws nothing)")->capture_default_str();
  cmd->add_option("--journal", a.journal, "evaluation journal, replayed and continued if present (default: <output>.journal)");
  cmd->add_option("--threads", a.spec.threads, "threads (0: one per core)")->capture_default_str()->check(CLI::Range(0u, kMaxThreads));
  return cmd;
}

namespace {

/// The command line that reproduces the run (the gains file's `command`).
std::string command_line(const TuneArgs& a, const std::string& journal) {
  std::string c = "aerobat tune";
  for (const std::string& s : a.scenarios) c += " " + s;
  c += std::string(" --controller ") + control::to_string(a.spec.law) + " -o " + a.output;
  for (const std::string& s : a.held_out) c += " --held-out " + s;
  c += " --budget " + std::to_string(a.spec.budget) + " --seed " + std::to_string(a.spec.seed) + " --journal " + journal;
  return c;
}

std::vector<std::string> names_of(const std::vector<simulation::TuneScenario>& set) {
  std::vector<std::string> names;
  for (const simulation::TuneScenario& t : set) names.push_back(t.scenario.name);
  return names;
}

}  // namespace

int run_tune(const TuneArgs& a, std::ostream& out, std::ostream& err) {
  a.spec.validate();
  const std::string journal = a.journal.empty() ? a.output + ".journal" : a.journal;
  std::vector<std::string> inputs = a.scenarios;
  inputs.insert(inputs.end(), a.held_out.begin(), a.held_out.end());
  std::vector<simulation::TuneScenario> training, held_out;
  for (const std::string& path : a.scenarios) training.push_back(simulation::tune_scenario(simulation::load_scenario(path)));
  for (const std::string& path : a.held_out) held_out.push_back(simulation::tune_scenario(simulation::load_scenario(path)));
  for (const auto* set : {&training, &held_out}) {
    for (const simulation::TuneScenario& t : *set) {
      inputs.push_back(t.scenario.planform_path);
      if (!t.scenario.coefficients_path.empty()) inputs.push_back(t.scenario.coefficients_path);
    }
  }
  io::check_output_file(a.output, "--output", inputs);
  std::vector<std::string> journal_inputs = inputs;
  journal_inputs.push_back(a.output);
  io::check_output_file(journal, "--journal", journal_inputs);

  const auto start = std::chrono::steady_clock::now();
  const simulation::TuneProblem problem(training, a.spec.law);
  {
    // Before the search, not after it: a scenario that sets the other law's parameters would fly
    // without them (apply_tuned_gains's refusal, here with the start's values).
    simulation::TunedGains probe;
    probe.law = a.spec.law;
    probe.values = problem.start();
    probe.source = a.output;
    for (const auto* set : {&training, &held_out}) {
      for (const simulation::TuneScenario& t : *set) {
        simulation::Scenario s = t.scenario;
        simulation::apply_tuned_gains(probe, s);
      }
    }
  }
  const unsigned threads = simulation::resolve_thread_count(a.spec.threads);
  Progress progress(err, "tune", Progress::stderr_is_terminal());
  const simulation::TuneResult result =
      simulation::tune(problem, a.spec, journal, [&](std::size_t done, std::size_t total) { progress.update(done, total); });
  progress.finish();
  const double wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  simulation::TunedGains gains;
  gains.law = a.spec.law;
  gains.values = result.tuned;
  gains.cost_before = result.cost_before;
  gains.cost_after = result.cost_after;
  gains.evaluations = result.evaluations;
  gains.stop_reason = result.stop_reason;
  gains.seed = a.spec.seed;
  gains.inputs_id = simulation::tune_inputs_id(problem, a.spec);
  for (std::size_t i = 0; i < training.size(); ++i) gains.training.push_back({a.scenarios[i], training[i].fingerprint});
  gains.command = command_line(a, journal);
  gains.source = a.output;

  // The tables: the training set and the held-out set, each with the start and the tuned parameters.
  const std::vector<simulation::TuneRun> train_before = problem.fly(result.start, threads);
  const std::vector<simulation::TuneRun> train_after = problem.fly(result.tuned, threads);
  // Costs replayed from a journal of another build would pass the inputs id (it holds the version,
  // not the build): the two figures the file records must be what this build flies.
  simulation::check_costs_reproduce(result, train_before, train_after, journal);
  std::vector<simulation::Scenario> held_before, held_after;
  for (const simulation::TuneScenario& t : held_out) {
    // Before: the law with the start's parameters; after: with the tuned ones (the gains file applied).
    held_before.push_back(t.scenario);
    simulation::set_parameter_values(held_before.back(), a.spec.law, result.start);
    held_after.push_back(t.scenario);
    simulation::apply_tuned_gains(gains, held_after.back());
  }
  const std::vector<simulation::TuneRun> before = simulation::fly_scenarios(held_before, threads);
  const std::vector<simulation::TuneRun> after = simulation::fly_scenarios(held_after, threads);
  io::write_file_atomically(a.output, simulation::tuned_gains_yaml(gains));

  char line[512];
  std::snprintf(line, sizeof line,
                "tune %s: %zu training scenarios, %d evaluations (%d from the journal), %s; %.1f s on %u threads\n"
                "training cost: before %.6g, after %.6g\n",
                control::to_string(a.spec.law), training.size(), result.evaluations, result.replayed,
                result.stop_reason.c_str(), wall_s, threads, result.cost_before, result.cost_after);
  out << line;
  const std::vector<simulation::TunedParameter>& table = simulation::tuned_parameters(a.spec.law);
  for (std::size_t i = 0; i < table.size(); ++i) {
    std::snprintf(line, sizeof line, "  %-26s %10.4g -> %.4g\n", table[i].key, result.start[i], result.tuned[i]);
    out << line;
  }
  out << "\ntraining set:\n" << simulation::tune_table(names_of(training), train_before, train_after);
  if (!held_out.empty()) {
    out << "\nheld-out set:\n" << simulation::tune_table(names_of(held_out), before, after);
  }
  out << "wrote " << a.output << " (journal " << journal << ")\n";
  return 0;
}

}  // namespace aerobat::cli
