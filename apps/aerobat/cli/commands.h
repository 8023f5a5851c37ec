// Subcommands of the aerobat CLI (private to apps/aerobat/cli).
#pragma once

#include <CLI/CLI.hpp>

#include <cmath>
#include <iosfwd>
#include <memory>
#include <optional>
#include <cstdint>
#include <string>
#include <vector>

#include "aerobat/aero/sweep.h"
#include "aerobat/dynamics/aero_model.h"
#include "aerobat/dynamics/vehicle.h"
#include "aerobat/identification/identify.h"
#include "aerobat/io/names.h"
#include "aerobat/simulation/compare.h"
#include "aerobat/simulation/critical_rate.h"
#include "aerobat/simulation/log_reader.h"
#include "aerobat/simulation/monte_carlo.h"
#include "aerobat/simulation/scenario.h"
#include "aerobat/simulation/tune.h"
#include "aerobat/viz/replay.h"

namespace aerobat::cli {

/// The most threads a campaign may ask for: far beyond any machine aerobat runs on, so a larger value
/// is a typo (100000 threads would exhaust the process's memory for stacks).
constexpr unsigned kMaxThreads = 1024;

/// Checks every number given on the command line strictly (docs/cli.md): integers in decimal digits
/// with an optional sign (no sign for unsigned options: "--seed -1" would wrap), real numbers as
/// io::parse_decimal reads them (no hexadecimal "0x10", no nan or inf).
/// @throws InputError naming the option and the text
void check_numbers_strictly(const CLI::App& command);

// The binding helpers' callbacks run while the command line is parsed, before --help and the usage
// checks: they only store a value that their ->check() has already accepted, and never throw. A rule
// on a value belongs in the option's check or in the command's run.

/// An option whose value is one name of an enum's table (io/names.h), bound to the library's own field
/// (an E, or a std::optional<E> that stays unset unless given and the library then takes its own
/// default): the choices and the check come from the table.
template <typename E, typename Field>
CLI::Option* add_name_option(CLI::App& cmd, const std::string& name, Field& field, const io::NameTable<E>& table,
                             const std::string& help) {
  const std::string option = name.substr(name.rfind(',') + 1);
  return cmd
      .add_option_function<std::string>(
          name, [&field, &table, option](const std::string& text) { field = io::parse_name(table, text, option, "name"); },
          help)
      ->check(CLI::IsMember(io::names_of(table)));
}

/// add_name_option on a field that always has a value: --help shows it as the default.
template <typename E>
CLI::Option* add_choice(CLI::App& cmd, const std::string& name, E& value, const io::NameTable<E>& table,
                        const std::string& help) {
  return add_name_option(cmd, name, value, table, help)->default_str(io::name_of(table, value));
}

/// add_name_option on a field that is unset unless given.
template <typename E>
CLI::Option* add_choice(CLI::App& cmd, const std::string& name, std::optional<E>& value, const io::NameTable<E>& table,
                        const std::string& help) {
  return add_name_option(cmd, name, value, table, help);
}

/// A comma-separated list of an enum's names, bound to the library's list of values (the default shown
/// is the list as it stands).
template <typename E>
CLI::Option* add_choices(CLI::App& cmd, const std::string& name, std::vector<E>& values, const io::NameTable<E>& table,
                         const std::string& help) {
  const std::string option = name.substr(name.rfind(',') + 1);
  std::string shown;
  for (E v : values) shown += (shown.empty() ? "" : ",") + io::name_of(table, v);
  return cmd
      .add_option_function<std::vector<std::string>>(
          name,
          [&values, &table, option](const std::vector<std::string>& texts) {
            values.clear();
            for (const std::string& text : texts) values.push_back(io::parse_name(table, text, option, "name"));
          },
          help)
      ->delimiter(',')
      ->check(CLI::IsMember(io::names_of(table)))
      ->default_str(shown);
}

/// An angle given in degrees bound to a library field in radians (value * kRadiansPerDegree); --help
/// shows the field's default in degrees.
CLI::Option* add_degrees(CLI::App& cmd, const std::string& name, double& field_rad, const std::string& help);
/// A fraction given in per cent bound to a library field that holds the fraction (value / 100); --help
/// shows the field's default in per cent.
CLI::Option* add_percent(CLI::App& cmd, const std::string& name, double& field_fraction, const std::string& help);

/// Every value of an enum's table, in the table's order (a list option's default "all").
template <typename E>
std::vector<E> all_values(const io::NameTable<E>& table) {
  std::vector<E> out;
  for (const auto& entry : table) out.push_back(entry.second);
  return out;
}

/// Options shared by the commands that run the lifting line: the library's sweep choices, bound as they are.
struct LiftingLineArgs {
  std::string planform;
  std::string alpha = "0:90:1";
  aero::SweepChoices choices;
  std::string output;       ///< "" = default for the command
  bool strict = false;
};

struct SweepArgs : LiftingLineArgs {
  std::string plate = "all";
  bool per_station = false;
  std::string tail_downwash;  ///< "WING,TAIL": print the wing-tail interference at each angle ("" = no)
};

struct FitArgs : LiftingLineArgs {};

/// Options of the commands that build the flight models: the library's vehicle and strip-model options.
struct ModelArgs {
  std::string planform;
  std::string coefficients;  ///< "" = fit in memory with the planform's settings
  dynamics::VehicleOptions vehicle;               ///< --wake
  dynamics::FiniteSectionOptions finite_section;  ///< --slipstream
  std::string output;
};

struct TrimArgs : ModelArgs {
  std::string speed = "0:12:0.5";
};

struct ForcesArgs : ModelArgs {
  double speed_mps = 5.0;
  std::string alpha = "-90:90:15";
  std::string beta = "-45:45:15";
  std::string rate = "-2:2:2";
  std::string thrust = "0:2:1";
};

/// Options of `aerobat balance` (docs/cli.md).
struct BalanceArgs {
  std::string planform;
  std::string coefficients;  ///< "" = fit in memory with the planform's settings
  double speed_mps = 8.0;    ///< level-flight speed of the neutral point
  std::string output;        ///< "" = print only; .csv or .yaml
};

struct SimulateArgs {
  std::string scenario;
  std::string gains;   ///< tuned-gains file applied over the scenario's controller ("" = none)
  std::string output;  ///< "" = <scenario name>.csv in the current directory
  std::optional<simulation::PlantKind> plant;  ///< override of the scenario's
  std::string lookup;                          ///< override of the scenario's ("" = its own)
  bool no_log = false;
};

struct ViewArgs {
  std::string log, planform, output;
  viz::ReplayOptions options;
};

/// Options of `aerobat report` (docs/report.md).
struct ReportArgs {
  std::string planform, coefficients, forces;
  std::string compare, montecarlo;  ///< closed-loop inputs ("" = section left out)
  std::string fidelity;             ///< fidelity campaigns' directory ("" = sections left out)
  std::string section_laws;         ///< the section-law study's compare directory ("" = section left out)
  std::string answers;              ///< the open questions' runs (report/answers_section.h; "" = section left out)
  std::string planforms_dir;        ///< known-answer planforms ("" = the planform's directory)
  std::vector<std::string> balance;  ///< planforms of the balance section (none = section left out)
  double alpha_step_deg = 1.0;
  int stations = 0;                 ///< 0 = the planform's
  std::string name, output;         ///< "" = the planform file's stem, reports/<name>
};

struct IdentifyArgs {
  std::string log, planform, output, summary;
  identification::IdentifyOptions options;
  simulation::LogReadOptions read;  ///< --drop-nan
};

/// Binds the estimator noise's standard deviations to --noise-* options (attitude in degrees).
void add_noise_options(CLI::App& cmd, simulation::EstimatorNoise& noise);

struct CompareArgs {
  std::vector<std::string> scenarios, lookups;
  std::string gains;  ///< tuned-gains file applied over every scenario's controller ("" = none)
  std::vector<simulation::PlantKind> plants = all_values(simulation::plant_names());
  std::vector<simulation::CompareOption> options = all_values(simulation::compare_option_names());
  std::vector<dynamics::MomentPremise> moments;  ///< empty: each scenario's own premise
  simulation::VariantGrid grid;                  ///< empty lists: each scenario's own value
  simulation::CompareSettings settings;          ///< --noise-*; its moment limits from max_moment_Nm
  /// --max-moment-Nm: one limit for the three axes, checked when the command runs (a check while the
  /// options are parsed would run before --help and the usage checks).
  double max_moment_Nm = simulation::CompareSettings{}.max_moment_B_Nm.x();
  std::string planform;  ///< replaces every scenario's planform when not empty
  std::string shard = "1/1";
  double duration_s = std::nan("");  ///< NaN (not given): each scenario's own
  int log_every = 10;
  bool no_logs = false;
  unsigned threads = 0;
  std::string output;
};

struct CriticalRateArgs {
  std::vector<std::string> scenarios;
  std::vector<simulation::PlantKind> plants{simulation::PlantKind::kFiniteSection,
                                            simulation::PlantKind::kFiniteSectionNoWake};
  std::vector<dynamics::MomentPremise> moments{dynamics::MomentPremise::kNet};
  std::vector<simulation::RateTermMask> masks = all_values(simulation::rate_term_mask_names());
  simulation::CriticalRateSpec spec;  ///< --grid, --tolerance
  double duration_s = std::nan("");  ///< NaN (not given): each scenario's own
  std::string planform, output, shard = "1/1";
  unsigned threads = 0;
};

struct CampaignMergeArgs {
  std::vector<std::string> shards;
  std::string output;
};

struct MonteCarloArgs {
  std::string scenario, output, summary, shard = "1/1";
  std::string gains;  ///< tuned-gains file applied over the scenario's controller ("" = none)
  std::optional<simulation::PlantKind> plant;  ///< override of the scenario's
  std::string lookup;                          ///< override of the scenario's ("" = its own)
  simulation::MonteCarloSpec spec;
  bool no_noise = false;
  bool resume = false;  ///< skip the run if the output already holds this shard of this campaign, complete
  double duration_s = std::nan("");  ///< NaN (not given): the scenario's
  unsigned threads = 0;
};

/// Options of `aerobat tune` (docs/tuning.md).
struct TuneArgs {
  std::vector<std::string> scenarios, held_out;
  simulation::TuneSpec spec;  ///< --controller, --budget, --seed, --threads
  std::string output;
  std::string journal;  ///< "" = <output>.journal
};

/// The tuned-gains file `path` (given by --gains) applied over `scenario`'s controller section; nothing
/// for an empty path. @throws InputError as read_tuned_gains.
void apply_gains_option(const std::string& path, simulation::Scenario& scenario);

struct MergeArgs {
  std::vector<std::string> shards;
  std::string output, summary;
};

CLI::App* add_compare_command(CLI::App& app, CompareArgs& args);
int run_compare(const CompareArgs& args, std::ostream& out, std::ostream& err);
CLI::App* add_critical_rate_command(CLI::App& app, CriticalRateArgs& args);
int run_critical_rate(const CriticalRateArgs& args, std::ostream& out, std::ostream& err);
CLI::App* add_campaign_merge_command(CLI::App& app, CampaignMergeArgs& args);
int run_campaign_merge(const CampaignMergeArgs& args, std::ostream& out, std::ostream& err);
CLI::App* add_montecarlo_command(CLI::App& app, MonteCarloArgs& args);
int run_montecarlo(const MonteCarloArgs& args, std::ostream& out, std::ostream& err);
CLI::App* add_tune_command(CLI::App& app, TuneArgs& args);
int run_tune(const TuneArgs& args, std::ostream& out, std::ostream& err);
CLI::App* add_merge_command(CLI::App& app, MergeArgs& args);
int run_merge(const MergeArgs& args, std::ostream& out, std::ostream& err);
CLI::App* add_report_command(CLI::App& app, ReportArgs& args);
int run_report(const ReportArgs& args, std::ostream& out, std::ostream& err);
CLI::App* add_identify_command(CLI::App& app, IdentifyArgs& args);
int run_identify(const IdentifyArgs& args, std::ostream& out, std::ostream& err);
CLI::App* add_simulate_command(CLI::App& app, SimulateArgs& args);
int run_simulate(const SimulateArgs& args, std::ostream& out, std::ostream& err);
CLI::App* add_sweep_command(CLI::App& app, SweepArgs& args);
CLI::App* add_fit_command(CLI::App& app, FitArgs& args);
CLI::App* add_trim_command(CLI::App& app, TrimArgs& args);
CLI::App* add_forces_command(CLI::App& app, ForcesArgs& args);
int run_sweep(const SweepArgs& args, std::ostream& out, std::ostream& err);
int run_trim(const TrimArgs& args, std::ostream& out, std::ostream& err);
int run_forces(const ForcesArgs& args, std::ostream& out, std::ostream& err);
int run_fit(const FitArgs& args, std::ostream& out, std::ostream& err);
CLI::App* add_balance_command(CLI::App& app, BalanceArgs& args);
int run_balance(const BalanceArgs& args, std::ostream& out, std::ostream& err);
CLI::App* add_view_command(CLI::App& app, ViewArgs& args);
int run_view(const ViewArgs& args, std::ostream& out, std::ostream& err);

/// One subcommand: its arguments, the function that binds them to its options and the one that runs it.
class Command {
 public:
  virtual ~Command() = default;
  /// The subcommand's name, as add_to names it (tests/cli/cli_test.cc checks that the two agree).
  virtual const char* name() const = 0;
  /// Adds the subcommand and its options, bound to this command's arguments, to `app`.
  virtual CLI::App* add_to(CLI::App& app) = 0;
  /// Runs the command on the parsed arguments; returns the exit code (app.h).
  virtual int run(std::ostream& out, std::ostream& err) const = 0;
};

/// A Command of the arguments `Args`, from its add_ and run_ functions above.
template <typename Args>
class CommandOf final : public Command {
 public:
  using Add = CLI::App* (*)(CLI::App&, Args&);
  using Run = int (*)(const Args&, std::ostream&, std::ostream&);
  CommandOf(const char* name, Add add_function, Run run_function) : name_(name), add_(add_function), run_(run_function) {}
  const char* name() const override { return name_; }
  CLI::App* add_to(CLI::App& app) override { return add_(app, args_); }
  int run(std::ostream& out, std::ostream& err) const override { return run_(args_, out, err); }

 private:
  const char* name_;
  Add add_;
  Run run_;
  Args args_;
};

/// Every command of the program, in the order `aerobat --help` lists them: the one table of commands.
std::vector<std::unique_ptr<Command>> all_commands();

}  // namespace aerobat::cli
