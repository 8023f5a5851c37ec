// `aerobat simulate SCENARIO`: one closed-loop run, logged to CSV, summarised on stdout.
#include <cmath>
#include <cstdio>
#include <sstream>

#include "aerobat/error.h"
#include "aerobat/io/files.h"
#include "aerobat/simulation/scenario.h"
#include "aerobat/simulation/compare.h"
#include "cli/commands.h"

namespace aerobat::cli {

CLI::App* add_simulate_command(CLI::App& app, SimulateArgs& a) {
  CLI::App* cmd = app.add_subcommand("simulate", "run a closed-loop scenario (plant, look-up rule, trajectory) and log it");
  cmd->add_option("scenario", a.scenario, "scenario file (YAML, docs/scenario-format.md)")->required();
  cmd->add_option("--gains", a.gains, "tuned-gains file (aerobat tune) applied over the scenario's controller; it selects its law");
  cmd->add_option("-o,--output", a.output, "log CSV (default: <scenario name>.csv in the current directory)");
  add_choice(*cmd, "--plant", a.plant, simulation::plant_names(), "override the plant");
  cmd->add_option("--lookup", a.lookup, "override the look-up rule")->check(CLI::IsMember(control::lookup_rule_names()));
  cmd->add_flag("--no-log", a.no_log, "summarise only, write no log");
  return cmd;
}

int run_simulate(const SimulateArgs& a, std::ostream& out, std::ostream& err) {
  (void)err;
  simulation::Scenario scenario = simulation::load_scenario(a.scenario);
  apply_gains_option(a.gains, scenario);
  if (!a.lookup.empty()) scenario.lookup = a.lookup;
  if (a.plant) scenario.plant = *a.plant;
  const std::string path = a.output.empty() ? scenario.name + ".csv" : a.output;
  if (!a.no_log) {
    io::check_output_file(path, "--output",
                          {a.scenario, scenario.planform_path, scenario.coefficients_path, a.gains});
  }
  std::ostringstream log;
  const simulation::RunSummary s = simulation::run_scenario(scenario, a.no_log ? nullptr : &log);
  if (!a.no_log) io::write_file_atomically(path, log.str());

  char line[512];
  out << scenario.name << ": " << to_string(scenario.plant) << " plant, " << scenario.lookup << " look-up, "
      << scenario.trajectory->name() << " trajectory, " << s.result.steps << " steps of " << scenario.options.dt_s * 1e3
      << " ms" << (scenario.options.control_at_stages ? " (controller at every RK stage)" : "") << "\n";
  out << "outcome: " << simulation::outcome_text(s) << " (moment premise " << dynamics::to_string(scenario.moment)
      << ")\n";
  char after[160];
  if (std::isfinite(s.rms_position_error_after_transient_m)) {
    std::snprintf(after, sizeof after, "after %.3g s: RMS %.3g m, max %.3g m", scenario.transient_s,
                  s.rms_position_error_after_transient_m, s.max_position_error_after_transient_m);
  } else {
    std::snprintf(after, sizeof after, "no samples after %.3g s", scenario.transient_s);
  }
  std::snprintf(line, sizeof line,
                "position error (true state): RMS %.3g m, max %.3g m; %s\n"
                "max attitude error %.3g deg; peak angular acceleration %.3g rad/s^2 (in hover %.3g rad/s^2)\n"
                "peak moment %.3g N m, peak thrust %.3g N; Lyapunov increases %ld; infeasible look-ups %ld, "
                "fallbacks %ld\nreal-time factor %.0fx (%.3g s wall)\n",
                s.rms_position_error_m, s.max_position_error_m, after,
                s.max_attitude_error_rad * 57.29577951308232, s.peak_angular_acceleration_radps2,
                s.peak_angular_acceleration_in_hover_radps2, s.peak_moment_Nm, s.peak_thrust_N, s.lyapunov_increases,
                s.infeasible_steps, s.fallback_steps, s.real_time_factor, s.wall_time_s);
  out << line;
  if (!a.no_log) out << "wrote " << path << "\n";
  return s.result.completed() ? 0 : 1;
}

}  // namespace aerobat::cli
