// `aerobat compare`, `aerobat montecarlo` and `aerobat montecarlo-merge`: the closed-loop campaigns of
// issue 5 (docs/campaigns.md).
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <mutex>
#include <ostream>

#include "aerobat/error.h"
#include "aerobat/io/files.h"
#include "aerobat/math/scalar.h"
#include "aerobat/simulation/campaign_shards.h"
#include "aerobat/simulation/compare.h"
#include "aerobat/simulation/critical_rate.h"
#include "aerobat/simulation/monte_carlo.h"
#include "cli/commands.h"
#include "progress.h"

namespace aerobat::cli {

namespace {

namespace fs = std::filesystem;

/// A flag's value must be finite and >= 0 (CLI11 lets "nan" through its range checks).
double non_negative(double value, const std::string& flag) {
  if (!std::isfinite(value) || value < 0.0) {
    char text[64];
    std::snprintf(text, sizeof text, "%g", value);
    throw InputError("", 0, flag, "must be a finite number >= 0", text);
  }
  return value;
}

/// The plants the critical rate factor is defined on: those with the finite-section model's w x p term.
const io::NameTable<simulation::PlantKind>& finite_section_plant_names() {
  static const io::NameTable<simulation::PlantKind> table = [] {
    io::NameTable<simulation::PlantKind> out;
    for (const auto& entry : simulation::plant_names()) {
      if (entry.second == simulation::PlantKind::kFiniteSection || entry.second == simulation::PlantKind::kFiniteSectionNoWake) {
        out.push_back(entry);
      }
    }
    return out;
  }();
  return table;
}

/// The estimator noise's standard deviations must be finite and >= 0 (named by their options).
void check_noise(const simulation::EstimatorNoise& n) {
  non_negative(n.position_m, "--noise-position-m");
  non_negative(n.velocity_mps, "--noise-velocity-mps");
  non_negative(n.attitude_rad * math::kDegreesPerRadian, "--noise-attitude-deg");
  non_negative(n.rate_radps, "--noise-rate-radps");
}

/// NaN (the default) leaves the scenario's duration; anything else must be a duration > 0 s that gives
/// at least one step (0 used to mean "the scenario's own" silently, while -1 was refused).
void apply_duration(simulation::Scenario& s, double duration_s, const std::string& flag) {
  if (std::isnan(duration_s)) return;
  if (!(std::isfinite(duration_s) && duration_s > 0.0)) {
    throw InputError("", 0, flag, "must be a finite duration > 0 s", std::to_string(duration_s));
  }
  s.options.duration_s = duration_s;
  simulation::check_step_count(s.options, "", flag);
}

/// The scenario files, each with the planform and duration overrides applied.
std::vector<simulation::Scenario> load_scenarios(const std::vector<std::string>& paths, const std::string& planform,
                                                 double duration_s) {
  std::vector<simulation::Scenario> scenarios;
  for (const std::string& path : paths) {
    scenarios.push_back(simulation::load_scenario(path));
    if (!planform.empty()) scenarios.back().planform_path = planform;
    apply_duration(scenarios.back(), duration_s, "--duration-s");
  }
  return scenarios;
}

void ensure_directory(const std::string& dir, const std::string& flag) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec || !fs::is_directory(dir)) throw InputError("", 0, flag, "cannot create the directory: " + ec.message(), dir);
}

}  // namespace

void add_noise_options(CLI::App& cmd, simulation::EstimatorNoise& n) {
  cmd.add_option("--noise-position-m", n.position_m, "estimator noise: position standard deviation [m]")->capture_default_str();
  cmd.add_option("--noise-velocity-mps", n.velocity_mps, "estimator noise: velocity standard deviation [m/s]")->capture_default_str();
  add_degrees(cmd, "--noise-attitude-deg", n.attitude_rad, "estimator noise: attitude standard deviation [deg]");
  cmd.add_option("--noise-rate-radps", n.rate_radps, "estimator noise: body-rate standard deviation [rad/s]")->capture_default_str();
}

CLI::App* add_compare_command(CLI::App& app, CompareArgs& a) {
  CLI::App* cmd = app.add_subcommand(
      "compare", "fly scenarios x look-up rules x plants x options with the simple-model controller; tabulate the metrics");
  cmd->add_option("scenarios", a.scenarios, "scenario files (YAML, docs/scenario-format.md)")->required();
  cmd->add_option("--gains", a.gains,
                  "tuned-gains file (aerobat tune) applied over every scenario's controller; it selects its law");
  cmd->add_option("--lookup", a.lookups, "look-up rules, comma-separated (default: each scenario's own)")
      ->delimiter(',')
      ->check(CLI::IsMember(control::lookup_rule_names()));
  add_choices(*cmd, "--plant", a.plants, simulation::plant_names(), "plants, comma-separated");
  add_choices(*cmd, "--option", a.options, simulation::compare_option_names(),
              "options, comma-separated: nominal, saturation, noise");
  add_choices(*cmd, "--moment", a.moments, dynamics::moment_premise_names(),
              "moment premises, comma-separated: net (the thesis's: the surfaces cancel the airframe's moment), "
              "airframe_unmodelled (default: each scenario's own)");
  cmd->add_option("--max-moment-Nm", a.max_moment_Nm, "saturation: limit of each body-moment component [N m]")
      ->capture_default_str();
  simulation::VariantGrid& grid = a.grid;
  cmd->add_option("--inertia-scale", grid.inertia_scale, "aircraft variants: inertia tensor multipliers, comma-separated")
      ->delimiter(',');
  cmd->add_option("--cg-shift-m", grid.cg_shift_x_m,
                  "aircraft variants: CG shifts along x_B (negative: aft), inertia about the CG unchanged [m]")
      ->delimiter(',');
  cmd->add_option("--static-margin", grid.static_margin_mac,
                  "aircraft variants: CG moved to these static margins (fractions of the MAC, from the finite-section "
                  "model's neutral point), inertia about the CG unchanged")
      ->delimiter(',');
  cmd->add_option("--rate-factor-in-wash", grid.rate_factor_in_wash, "finite-section plant: w x p factors in the wash [0, 1]")
      ->delimiter(',');
  cmd->add_option("--rate-factor-out-of-wash", grid.rate_factor_out_of_wash,
                  "finite-section plant: w x p factors outside the wash [0, 1]")
      ->delimiter(',');
  cmd->add_option("--angular-acceleration-gain", grid.angular_acceleration_gain,
                  "gain margins: multipliers of the commanded angular acceleration")
      ->delimiter(',');
  cmd->add_option("--k-psi-scale", grid.k_psi_scale, "gain scan: multipliers of each scenario's k_psi")->delimiter(',');
  cmd->add_option("--c-psi-scale", grid.c_psi_scale, "gain scan: multipliers of each scenario's c_psi")->delimiter(',');
  cmd->add_option("--planform", a.planform, "fly every scenario on this planform instead of its own");
  cmd->add_option("--shard", a.shard, "run only shard i of n (1-based) of the cases; join with campaign-merge")
      ->capture_default_str();
  add_noise_options(*cmd, a.settings.noise);
  cmd->add_option("--duration-s", a.duration_s, "fly every scenario for this long instead of its own duration [s]");
  cmd->add_option("--log-every", a.log_every, "write every n-th step to each run's log")->capture_default_str()->check(CLI::Range(1, 1000000));
  cmd->add_flag("--no-logs", a.no_logs, "write the metrics only");
  cmd->add_option("--threads", a.threads, "threads (0: one per core)")->capture_default_str()->check(CLI::Range(0u, kMaxThreads));
  cmd->add_option("-o,--output", a.output, "output directory: metrics.csv, metrics.md, logs/")->required();
  return cmd;
}

int run_compare(const CompareArgs& a, std::ostream& out, std::ostream& err) {
  // Everything the user gave is checked before the first run.
  std::vector<std::string> inputs = a.scenarios;
  if (!a.planform.empty()) inputs.push_back(a.planform);
  if (!a.gains.empty()) inputs.push_back(a.gains);
  io::check_output_directory(a.output, "--output", inputs);
  simulation::CompareSettings settings = a.settings;
  if (!(std::isfinite(a.max_moment_Nm) && a.max_moment_Nm > 0.0)) {
    throw InputError("", 0, "--max-moment-Nm", "must be a finite moment > 0 N m", std::to_string(a.max_moment_Nm));
  }
  settings.max_moment_B_Nm = Eigen::Vector3d::Constant(a.max_moment_Nm);
  check_noise(settings.noise);
  std::vector<simulation::Scenario> scenarios = load_scenarios(a.scenarios, a.planform, a.duration_s);
  for (simulation::Scenario& s : scenarios) apply_gains_option(a.gains, s);
  const std::vector<simulation::CompareCase> all_cases = simulation::expand_variants(
      simulation::expand_comparison(scenarios, a.lookups, a.plants, a.moments, a.options, settings), a.grid);
  const simulation::Shard shard = simulation::parse_shard(a.shard, "--shard");
  std::vector<std::string> labels;
  for (const auto& c : all_cases) labels.push_back(c.label() + "|" + c.scenario.planform_path);
  const auto [first, last] = simulation::shard_range(all_cases.size(), shard);
  const std::vector<simulation::CompareCase> cases(all_cases.begin() + static_cast<long>(first),
                                                   all_cases.begin() + static_cast<long>(last));
  const std::string shard_prefix =
      shard.count > 1 ? simulation::shard_line("compare", shard, all_cases.size(), simulation::campaign_fingerprint(labels)) + "\n"
                      : "";
  ensure_directory(a.output, "--output");

  // Logs go to a fresh folder that replaces logs/ only once every run has finished.
  const std::string logs = a.output + "/logs", staging = a.output + "/.logs.tmp-" + std::to_string(getpid());
  // A SIGINT or SIGTERM before the end removes the staging folder: the previous logs/ and metrics stay.
  // Registered before the folder is made, so that no signal falls between the two.
  const io::RemoveOnSignal remove_staging_on_signal(staging);
  if (!a.no_logs) {
    fs::remove_all(staging);
    ensure_directory(staging, "--output");
  }
  const unsigned threads = simulation::resolve_thread_count(a.threads);
  Progress progress(err, "compare", Progress::stderr_is_terminal());
  std::vector<simulation::CompareRow> rows;
  try {
    rows = simulation::run_comparison(cases, threads, a.no_logs ? "" : staging, a.log_every,
                                      [&](std::size_t done, std::size_t total) { progress.update(done, total); });
  } catch (...) {
    fs::remove_all(staging);
    throw;
  }
  progress.finish();
  io::write_file_atomically(a.output + "/metrics.csv", shard_prefix + simulation::comparison_csv(rows));
  if (shard.count == 1) io::write_file_atomically(a.output + "/metrics.md", simulation::comparison_markdown(rows));
  if (!a.no_logs) {
    fs::remove_all(logs);
    fs::rename(staging, logs);
  }
  std::size_t count[4] = {0, 0, 0, 0};
  for (const auto& r : rows) ++count[static_cast<int>(r.summary.outcome)];
  for (const auto& r : rows) {
    char line[512];
    std::snprintf(line, sizeof line, "%-26s %-16s %-23s %-19s %-10s %s\n", r.scenario.c_str(), r.lookup.c_str(),
                  r.plant.c_str(), r.moment.c_str(), r.option.c_str(), simulation::outcome_text(r.summary).c_str());
    out << line;
  }
  out << rows.size() << " runs on " << threads << " threads: " << count[0] << " tracked, " << count[1] << " degraded, "
      << count[2] << " lost, " << count[3] << " diverged; wrote " << a.output << "/metrics.csv"
      << (shard.count == 1 ? ", metrics.md" : " (shard " + a.shard + ")") << (a.no_logs ? "" : " and logs/") << "\n";
  return 0;
}

CLI::App* add_critical_rate_command(CLI::App& app, CriticalRateArgs& a) {
  CLI::App* cmd = app.add_subcommand(
      "critical-rate",
      "sweep the factor eps on the finite-section plant's w x p term; find where the simple-model controller stops tracking");
  cmd->add_option("scenarios", a.scenarios, "scenario files (YAML, docs/scenario-format.md)")->required();
  add_choices(*cmd, "--plant", a.plants, finite_section_plant_names(), "finite-section plants, comma-separated");
  add_choices(*cmd, "--moment", a.moments, dynamics::moment_premise_names(),
              "moment premises, comma-separated: net, airframe_unmodelled");
  add_choices(*cmd, "--mask", a.masks, simulation::rate_term_mask_names(),
              "strips whose w x p term eps scales: in_wash, out_of_wash, both");
  cmd->add_option("--grid", a.spec.coarse_grid, "coarse grid of factors, increasing in [0, 1]")->delimiter(',')->capture_default_str();
  cmd->add_option("--tolerance", a.spec.tolerance, "bisection tolerance on eps")->capture_default_str();
  cmd->add_option("--planform", a.planform, "fly every scenario on this planform instead of its own");
  cmd->add_option("--duration-s", a.duration_s, "fly every scenario for this long instead of its own duration [s]");
  cmd->add_option("--threads", a.threads, "threads (0: one per core)")->capture_default_str();
  cmd->add_option("--shard", a.shard, "run only shard i of n (1-based) of the series; join with campaign-merge")
      ->capture_default_str();
  cmd->add_option("-o,--output", a.output, "output directory: critical.csv, critical.md, points.csv")->required();
  return cmd;
}

int run_critical_rate(const CriticalRateArgs& a, std::ostream& out, std::ostream& err) {
  std::vector<std::string> inputs = a.scenarios;
  if (!a.planform.empty()) inputs.push_back(a.planform);
  io::check_output_directory(a.output, "--output", inputs);
  const simulation::CriticalRateSpec& spec = a.spec;
  spec.validate();
  const std::vector<simulation::Scenario> scenarios = load_scenarios(a.scenarios, a.planform, a.duration_s);
  const std::vector<simulation::CriticalRateSeries> all_series = simulation::expand_critical_rate(
      simulation::expand_comparison(scenarios, {}, a.plants, a.moments, {simulation::CompareOption::kNominal}, {}),
      a.masks);
  const simulation::Shard shard = simulation::parse_shard(a.shard, "--shard");
  std::vector<std::string> labels;
  for (const auto& s : all_series) {
    labels.push_back(s.base.label() + "|" + simulation::to_string(s.mask) + "|" + s.base.scenario.planform_path);
  }
  for (double eps : spec.coarse_grid) labels.push_back(std::to_string(eps));
  labels.push_back(std::to_string(spec.tolerance));
  const auto [first, last] = simulation::shard_range(all_series.size(), shard);
  const std::vector<simulation::CriticalRateSeries> series(all_series.begin() + static_cast<long>(first),
                                                           all_series.begin() + static_cast<long>(last));
  const std::string shard_prefix =
      shard.count > 1
          ? simulation::shard_line("critical-rate", shard, all_series.size(), simulation::campaign_fingerprint(labels)) + "\n"
          : "";
  ensure_directory(a.output, "--output");
  const unsigned threads = simulation::resolve_thread_count(a.threads);
  Progress progress(err, "critical-rate", Progress::stderr_is_terminal());
  const std::vector<simulation::CriticalRateResult> results = simulation::run_critical_rate(
      series, spec, threads, [&](std::size_t done, std::size_t total) { progress.update(done, total); });
  progress.finish();
  io::write_file_atomically(a.output + "/critical.csv", shard_prefix + simulation::critical_rate_csv(results));
  if (shard.count == 1) io::write_file_atomically(a.output + "/critical.md", simulation::critical_rate_markdown(results));
  io::write_file_atomically(a.output + "/points.csv", shard_prefix + simulation::critical_rate_points_csv(results));
  std::size_t runs = 0;
  for (const auto& r : results) {
    runs += r.points.size();
    char line[512];
    std::snprintf(line, sizeof line, "%-32s %-16s %-22s %-19s %-11s eps* %-6s %s\n", r.scenario.c_str(), r.lookup.c_str(),
                  r.plant.c_str(), r.moment.c_str(), r.mask.c_str(),
                  std::isnan(r.critical) ? "> 1" : std::to_string(r.critical).substr(0, 6).c_str(), r.status.c_str());
    out << line;
  }
  out << results.size() << " series, " << runs << " runs on " << threads << " threads; wrote " << a.output
      << (shard.count == 1 ? "/critical.csv, critical.md, points.csv\n" : "/critical.csv, points.csv (shard " + a.shard + ")\n");
  return 0;
}

CLI::App* add_campaign_merge_command(CLI::App& app, CampaignMergeArgs& a) {
  CLI::App* cmd = app.add_subcommand(
      "campaign-merge", "join the shard directories of 'compare --shard' or 'critical-rate --shard' into the whole campaign's");
  cmd->add_option("shards", a.shards, "the shards' output directories")->required();
  cmd->add_option("-o,--output", a.output, "output directory (the same files the unsharded run writes)")->required();
  return cmd;
}

int run_campaign_merge(const CampaignMergeArgs& a, std::ostream& out, std::ostream&) {
  for (const std::string& dir : a.shards) {
    std::error_code ec;
    if (fs::equivalent(dir, a.output, ec)) {
      throw InputError("", 0, "--output", "must not be one of the shard directories", a.output);
    }
  }
  io::check_output_directory(a.output, "--output", {});
  simulation::merge_campaign_shards(a.shards, a.output);
  // The Markdown summaries, from the merged tables.
  if (fs::exists(a.output + "/metrics.csv")) {
    io::write_file_atomically(a.output + "/metrics.md",
                              simulation::comparison_markdown(simulation::read_comparison_csv(a.output + "/metrics.csv")));
  }
  if (fs::exists(a.output + "/critical.csv")) {
    io::write_file_atomically(a.output + "/critical.md", simulation::critical_rate_markdown(
                                                             simulation::read_critical_rate_csv(a.output + "/critical.csv")));
  }
  out << "merged " << a.shards.size() << " shards into " << a.output << "\n";
  return 0;
}

CLI::App* add_montecarlo_command(CLI::App& app, MonteCarloArgs& a) {
  CLI::App* cmd = app.add_subcommand(
      "montecarlo", "seeded Monte Carlo of a scenario: random initial, parameter and sensor errors; success rates");
  cmd->add_option("scenario", a.scenario, "scenario file (YAML)")->required();
  cmd->add_option("--gains", a.gains, "tuned-gains file (aerobat tune) applied over the scenario's controller; it selects its law");
  simulation::MonteCarloSpec& spec = a.spec;
  cmd->add_option("-n,--runs", spec.runs, "number of runs in the whole campaign")->capture_default_str()->check(CLI::Range(1, 10000000));
  cmd->add_option("--seed", spec.seed, "campaign seed")->capture_default_str();
  cmd->add_option("--shard", a.shard, "run only shard i of n (1-based), e.g. for a job array; merge with montecarlo-merge")
      ->capture_default_str();
  cmd->add_option("--position-error-m", spec.max_position_error_m, "largest initial position error [m]")->capture_default_str();
  cmd->add_option("--velocity-error-mps", spec.max_velocity_error_mps, "largest initial velocity error [m/s]")->capture_default_str();
  add_degrees(*cmd, "--attitude-error-deg", spec.max_attitude_error_rad, "largest initial attitude error [deg]");
  add_percent(*cmd, "--k-error-percent", spec.k_fraction, "plant's k_h, k_hp, k_v, k_vp within +-this [%]");
  add_percent(*cmd, "--mass-error-percent", spec.mass_fraction, "plant's mass within +-this [%]");
  add_percent(*cmd, "--inertia-error-percent", spec.inertia_fraction, "plant's inertia within +-this [%]");
  add_noise_options(*cmd, spec.noise);
  cmd->add_flag("--no-noise", a.no_noise, "no estimator noise");
  cmd->add_flag("--resume", a.resume,
                "do nothing if the output already holds this shard of this campaign, complete (resuming a killed job array)");
  cmd->add_option("--success-error-m", spec.success_position_error_m,
                  "success: position error below this after the transient [m]")
      ->capture_default_str();
  cmd->add_option("--duration-s", a.duration_s, "fly for this long instead of the scenario's duration [s]");
  add_choice(*cmd, "--plant", a.plant, simulation::plant_names(), "override the plant");
  cmd->add_option("--lookup", a.lookup, "override the look-up rule")->check(CLI::IsMember(control::lookup_rule_names()));
  cmd->add_option("--threads", a.threads, "threads (0: one per core)")->capture_default_str()->check(CLI::Range(0u, kMaxThreads));
  cmd->add_option("-o,--output", a.output, "runs file (CSV, one row per run)")->required();
  cmd->add_option("--summary", a.summary, "also write the summary (Markdown) here");
  return cmd;
}

namespace {

void report_summary(const simulation::MonteCarloSummary& s, const std::string& summary_path, std::ostream& out) {
  char line[256];
  std::snprintf(line, sizeof line, "success %zu/%zu = %.1f %% (95 %% interval %.1f-%.1f %%), %zu diverged\n",
                s.successes, s.runs, 100 * s.rate, 100 * s.wilson_lower, 100 * s.wilson_upper, s.diverged);
  out << line;
  if (!summary_path.empty()) {
    io::write_file_atomically(summary_path, simulation::summary_markdown(s));
    out << "wrote " << summary_path << "\n";
  }
}

}  // namespace

int run_montecarlo(const MonteCarloArgs& a, std::ostream& out, std::ostream& err) {
  io::check_output_file(a.output, "--output", {a.scenario, a.gains});
  io::check_output_file(a.summary, "--summary", {a.scenario, a.output, a.gains});
  simulation::Scenario scenario = simulation::load_scenario(a.scenario);
  io::check_output_file(a.output, "--output", {scenario.planform_path, scenario.coefficients_path});
  if (!a.gains.empty() && (a.resume || a.shard != "1/1")) {
    // The runs file's campaign line fingerprints the scenario file, not a gains file applied over it:
    // shards or a resumed file of other gains would pass as this campaign's.
    throw InputError("", 0, "--gains", "cannot be combined with --shard or --resume (the campaign line does not "
                     "fingerprint the gains file)", a.gains);
  }
  apply_gains_option(a.gains, scenario);
  if (a.plant) scenario.plant = *a.plant;
  if (!a.lookup.empty()) scenario.lookup = a.lookup;
  apply_duration(scenario, a.duration_s, "--duration-s");
  simulation::MonteCarloSpec spec = a.spec;
  non_negative(spec.max_position_error_m, "--position-error-m");
  non_negative(spec.max_velocity_error_mps, "--velocity-error-mps");
  non_negative(spec.max_attitude_error_rad * math::kDegreesPerRadian, "--attitude-error-deg");
  const auto below_one = [](double fraction, const std::string& flag) {
    if (!(non_negative(fraction * 100.0, flag) < 100.0)) {
      throw InputError("", 0, flag, "must be < 100 %", std::to_string(fraction * 100.0));
    }
  };
  below_one(spec.k_fraction, "--k-error-percent");
  below_one(spec.mass_fraction, "--mass-error-percent");
  below_one(spec.inertia_fraction, "--inertia-error-percent");
  check_noise(spec.noise);
  if (a.no_noise) spec.noise = simulation::EstimatorNoise{0, 0, 0, 0, 1};
  if (!(std::isfinite(spec.success_position_error_m) && spec.success_position_error_m > 0.0)) {
    throw InputError("", 0, "--success-error-m", "must be a finite distance > 0 m",
                     std::to_string(spec.success_position_error_m));
  }
  const simulation::Shard shard = simulation::parse_shard(a.shard, "--shard");
  if (shard.count > spec.runs) {
    throw InputError("", 0, "--shard", "more shards than runs (" + std::to_string(spec.runs) + "): a shard would be empty",
                     a.shard);
  }

  if (a.resume && fs::exists(a.output)) {
    // The campaign line fingerprints the spec, the scenario file and the version: a file that matches
    // it, this shard and the shard's run count is this very result (runs are seeded by index).
    const std::string fresh = simulation::runs_csv(scenario, spec, shard, {});
    const std::string campaign_line = fresh.substr(0, fresh.find('\n'));
    const std::size_t expected = spec.runs * shard.index / shard.count - spec.runs * (shard.index - 1) / shard.count;
    try {
      const simulation::RunsFile done = simulation::read_runs_file(a.output);
      if (done.campaign_line == campaign_line && done.shard.index == shard.index && done.shard.count == shard.count &&
          done.runs.size() == expected) {
        out << scenario.name << ": " << a.output << " already holds shard " << shard.index << "/" << shard.count
            << " of this campaign (" << expected << " runs); skipped (--resume)\n";
        report_summary(simulation::summarise(done.runs, spec), a.summary, out);
        return 0;
      }
    } catch (const InputError&) {
      // A damaged or partial file, or another campaign's: run the shard and replace it.
    }
    out << scenario.name << ": " << a.output << " is not this shard, complete: running it\n";
  }
  const unsigned threads = simulation::resolve_thread_count(a.threads);
  Progress progress(err, "montecarlo", Progress::stderr_is_terminal());
  const auto runs = simulation::run_monte_carlo(scenario, spec, shard, threads,
                                                [&](std::size_t done, std::size_t total) { progress.update(done, total); });
  progress.finish();
  io::write_file_atomically(a.output, simulation::runs_csv(scenario, spec, shard, runs));
  out << scenario.name << ": " << runs.size() << " runs";
  if (shard.count > 1) out << " (shard " << shard.index << "/" << shard.count << " of " << spec.runs << ")";
  out << " on " << threads << " threads; wrote " << a.output << "\n";
  report_summary(simulation::summarise(runs, spec), a.summary, out);
  return 0;
}

CLI::App* add_merge_command(CLI::App& app, MergeArgs& a) {
  CLI::App* cmd = app.add_subcommand("montecarlo-merge",
                                     "merge the runs files of a sharded Monte Carlo campaign into the whole campaign's");
  cmd->add_option("shards", a.shards, "runs files written by 'aerobat montecarlo --shard i/n'")->required();
  cmd->add_option("-o,--output", a.output, "merged runs file")->required();
  cmd->add_option("--summary", a.summary, "also write the summary (Markdown) here");
  return cmd;
}

int run_merge(const MergeArgs& a, std::ostream& out, std::ostream& err) {
  (void)err;
  io::check_output_file(a.output, "--output", a.shards);
  std::vector<std::string> inputs = a.shards;
  inputs.push_back(a.output);
  io::check_output_file(a.summary, "--summary", inputs);
  std::vector<simulation::RunsFile> files;
  for (const std::string& path : a.shards) files.push_back(simulation::read_runs_file(path));
  const std::string merged = simulation::merge_runs_files(files);
  io::write_file_atomically(a.output, merged);
  const simulation::RunsFile whole = simulation::read_runs_file(a.output);
  out << "merged " << files.size() << " files, " << whole.runs.size() << " runs; wrote " << a.output << "\n";
  report_summary(simulation::summarise(whole.runs, simulation::spec_from_campaign_line(whole.campaign_line, a.output)),
                 a.summary, out);
  return 0;
}

}  // namespace aerobat::cli
