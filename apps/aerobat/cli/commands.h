// Subcommands of the aerobat CLI (private to src/cli).
#pragma once

#include <CLI/CLI.hpp>

#include <cmath>
#include <iosfwd>
#include <cstdint>
#include <string>
#include <vector>

#include "aerobat/io/names.h"
#include "aerobat/simulation/scenario.h"

namespace aerobat::cli {

/// The most threads a campaign may ask for: far beyond any machine aerobat runs on, so a larger value
/// is a typo (100000 threads would exhaust the process's memory for stacks).
constexpr unsigned kMaxThreads = 1024;

/// Checks every number given on the command line strictly (docs/cli.md): integers in decimal digits
/// with an optional sign (no sign for unsigned options: "--seed -1" would wrap), real numbers as
/// io::parse_decimal reads them (no hexadecimal "0x10", no nan or inf).
/// @throws InputError naming the option and the text
void check_numbers_strictly(const CLI::App& command);

/// Options shared by the commands that run the lifting line.
struct LiftingLineArgs {
  std::string planform;
  std::string alpha = "0:90:1";
  std::string solver = "newton";
  std::string section_law;  ///< "" = the planform's
  std::string lifting_line;  ///< "" = the planform's (merged or multi_surface)
  int stations = 0;         ///< 0 = the planform's
  int fourier_terms = 0;    ///< 0 = the planform's
  std::string output;       ///< "" = default for the command
  bool strict = false;
};

struct SweepArgs : LiftingLineArgs {
  std::string plate = "all";
  bool per_station = false;
  std::string tail_downwash;  ///< "WING,TAIL": print the wing-tail interference at each angle ("" = no)
};

struct FitArgs : LiftingLineArgs {};

/// Options of the commands that build the flight models.
struct ModelArgs {
  std::string planform;
  std::string coefficients;  ///< "" = fit in memory with the planform's settings
  std::string wake = "static";
  std::string slipstream = "thesis_cylinder";  ///< finite-section plant: thesis_cylinder or momentum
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
  std::string output;  ///< "" = <scenario name>.csv in the current directory
  std::string plant, lookup;  ///< overrides of the scenario's
  bool no_log = false;
};

struct ViewArgs {
  std::string log, planform, output;
  double max_frame_rate_hz = 100.0;
  std::string title;
};

/// Options of `aerobat report` (docs/report.md).
struct ReportArgs {
  std::string planform, coefficients, forces;
  std::string compare, montecarlo;  ///< closed-loop inputs ("" = section left out)
  std::string fidelity;             ///< fidelity campaigns' directory ("" = sections left out)
  std::string planforms_dir;        ///< known-answer planforms ("" = the planform's directory)
  std::vector<std::string> balance;  ///< planforms of the balance section (none = section left out)
  double alpha_step_deg = 1.0;
  int stations = 0;                 ///< 0 = the planform's
  std::string name, output;         ///< "" = the planform file's stem, reports/<name>
};

struct IdentifyArgs {
  std::string log, planform, output, summary;
  bool thrust_gain = false, damping = false, equation_error_only = false, dense = false, drop_nan = false;
  bool rotation_from_log = false;
  double node_interval_s = 0.5;
  std::string loss = "huber";
  double sigma_position_m = 0.01, sigma_attitude_rad = 0.005, sigma_velocity_mps = 0.02, sigma_rate_radps = 0.01;
  int threads = 1;
  int max_iterations = 100;
};

/// Estimator noise for the "noise" option of compare and for Monte Carlo (standard deviations).
struct NoiseArgs {
  double position_m = 0.01, velocity_mps = 0.05, attitude_deg = 0.5, rate_radps = 0.02;
};

struct CompareArgs {
  std::vector<std::string> scenarios, lookups, plants = io::names_of(simulation::plant_names());
  std::vector<std::string> options{"nominal", "saturation", "noise"};
  std::vector<std::string> moments;  ///< empty: each scenario's own premise
  /// The fidelity campaigns' dimensions (simulation::VariantGrid); empty: each scenario's own value.
  std::vector<double> inertia_scale, cg_shift_x_m, static_margin_mac, rate_factor_in_wash, rate_factor_out_of_wash,
      angular_acceleration_gain, k_psi_scale, c_psi_scale;
  std::string planform;  ///< replaces every scenario's planform when not empty
  std::string shard = "1/1";
  double max_moment_Nm = 0.1;
  NoiseArgs noise;
  double duration_s = std::nan("");  ///< NaN (not given): each scenario's own
  int log_every = 10;
  bool no_logs = false;
  unsigned threads = 0;
  std::string output;
};

struct CriticalRateArgs {
  std::vector<std::string> scenarios, plants{"finite_section", "finite_section_no_wake"}, moments{"net"},
      masks{"in_wash", "out_of_wash", "both"};
  std::vector<double> grid{0.0, 0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9, 1.0};
  double tolerance = 0.01, duration_s = std::nan("");  ///< NaN (not given): each scenario's own
  std::string planform, output, shard = "1/1";
  unsigned threads = 0;
};

struct CampaignMergeArgs {
  std::vector<std::string> shards;
  std::string output;
};

struct MonteCarloArgs {
  std::string scenario, output, summary, shard = "1/1", plant, lookup;
  std::size_t runs = 100;
  std::uint64_t seed = 1;
  double position_error_m = 0.5, velocity_error_mps = 0.5, attitude_error_deg = 20.0;
  double k_error_percent = 10.0, mass_error_percent = 5.0, inertia_error_percent = 10.0;
  NoiseArgs noise;
  bool no_noise = false;
  bool resume = false;  ///< skip the run if the output already holds this shard of this campaign, complete
  double success_error_m = 0.5, duration_s = std::nan("");  ///< NaN (not given): the scenario's
  unsigned threads = 0;
};

struct MergeArgs {
  std::vector<std::string> shards;
  std::string output, summary;
};

void add_compare_command(CLI::App& app, CompareArgs& args);
int run_compare(const CompareArgs& args, std::ostream& out, std::ostream& err);
void add_critical_rate_command(CLI::App& app, CriticalRateArgs& args);
int run_critical_rate(const CriticalRateArgs& args, std::ostream& out, std::ostream& err);
void add_campaign_merge_command(CLI::App& app, CampaignMergeArgs& args);
int run_campaign_merge(const CampaignMergeArgs& args, std::ostream& out, std::ostream& err);
void add_montecarlo_command(CLI::App& app, MonteCarloArgs& args);
int run_montecarlo(const MonteCarloArgs& args, std::ostream& out, std::ostream& err);
void add_merge_command(CLI::App& app, MergeArgs& args);
int run_merge(const MergeArgs& args, std::ostream& out, std::ostream& err);
void add_report_command(CLI::App& app, ReportArgs& args);
int run_report(const ReportArgs& args, std::ostream& out, std::ostream& err);
void add_identify_command(CLI::App& app, IdentifyArgs& args);
int run_identify(const IdentifyArgs& args, std::ostream& out, std::ostream& err);
void add_simulate_command(CLI::App& app, SimulateArgs& args);
int run_simulate(const SimulateArgs& args, std::ostream& out, std::ostream& err);
void add_sweep_command(CLI::App& app, SweepArgs& args);
void add_fit_command(CLI::App& app, FitArgs& args);
void add_trim_command(CLI::App& app, TrimArgs& args);
void add_forces_command(CLI::App& app, ForcesArgs& args);
int run_sweep(const SweepArgs& args, std::ostream& out, std::ostream& err);
int run_trim(const TrimArgs& args, std::ostream& out, std::ostream& err);
int run_forces(const ForcesArgs& args, std::ostream& out, std::ostream& err);
int run_fit(const FitArgs& args, std::ostream& out, std::ostream& err);
void add_balance_command(CLI::App& app, BalanceArgs& args);
int run_balance(const BalanceArgs& args, std::ostream& out, std::ostream& err);
void add_view_command(CLI::App& app, ViewArgs& args);
int run_view(const ViewArgs& args, std::ostream& out, std::ostream& err);

}  // namespace aerobat::cli
