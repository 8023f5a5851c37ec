// Monte Carlo robustness of a scenario (issue 5): N runs with random initial errors, plant-parameter
// errors and estimator noise. Run i draws everything from its own generator, seeded from (seed, i), so a
// campaign is reproducible and identical whatever the thread count or the sharding.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "aerobat/math/scalar.h"
#include "aerobat/simulation/parallel.h"
#include "aerobat/simulation/scenario.h"

namespace aerobat::simulation {

/// The campaign. Initial errors: a uniformly random direction, a magnitude uniform in [0, max] (so every
/// magnitude bin of the domain-of-attraction estimate gets the same share of runs). Parameter errors:
/// each scale uniform in [1 - p, 1 + p] for a fraction p. Noise: the standard deviations below, with a
/// per-run seed.
struct MonteCarloSpec {
  std::size_t runs = 100;  ///< in [1, kMaxMonteCarloRuns]
  std::uint64_t seed = 1;
  // The largest initial errors, each finite and >= 0.
  double max_position_error_m = 0.5;
  double max_velocity_error_mps = 0.5;
  double max_attitude_error_rad = 20.0 * math::kPi / 180.0;
  // The parameter errors' fractions p, each in [0, 1) (a scale 1 - p stays > 0).
  double k_fraction = 0.10;        ///< each of k_h, k_hp, k_v, k_vp
  double mass_fraction = 0.05;
  double inertia_fraction = 0.10;  ///< one scale for the whole tensor (keeps it physical)
  EstimatorNoise noise{0.01, 0.05, 0.5 * math::kPi / 180.0, 0.02, 1};
  /// A run succeeds when it does not diverge and its position error stays below this after the
  /// scenario's transient_s. Finite and > 0.
  double success_position_error_m = 0.5;
  /// @throws InputError naming the first field outside its range (the noise's as "noise.<field>") and its value.
  void validate() const;
};

/// The largest campaign: the command line's -n range (10^7 runs).
constexpr std::size_t kMaxMonteCarloRuns = 10000000;

/// Shard i of n (1-based): runs [floor(N (i-1) / n), floor(N i / n)).
struct Shard {
  std::size_t index = 1, count = 1;
};
/// The largest shard count: the largest campaign, one run per shard.
constexpr std::size_t kMaxShards = kMaxMonteCarloRuns;
/// Parses "i/n" with 1 <= i <= n <= kMaxShards, both written in decimal digits only (no sign, no
/// wrap-around). @throws InputError naming `field` and the value.
Shard parse_shard(const std::string& text, const std::string& field);
/// The shard's items [first, last) of `count` (every campaign shards its list this way).
std::pair<std::size_t, std::size_t> shard_range(std::size_t count, Shard shard);

/// What run `index` draws, and how it went.
struct MonteCarloRun {
  std::size_t index = 0;
  Eigen::Vector3d position_error_m = Eigen::Vector3d::Zero();
  Eigen::Vector3d velocity_error_mps = Eigen::Vector3d::Zero();
  Eigen::Vector3d attitude_error_rad = Eigen::Vector3d::Zero();  ///< rotation vector in B
  PlantPerturbation plant;
  unsigned noise_seed = 0;
  // Outcome.
  bool diverged = false, success = false;
  double diverged_at_s = 0.0;
  double rms_position_error_m = 0.0, max_position_error_after_transient_m = 0.0;
  double max_attitude_error_rad = 0.0, peak_moment_Nm = 0.0, thrust_saturated_s = 0.0;
};

/// The draws of run `index` (outcome fields left empty): a pure function of (spec, index).
MonteCarloRun draw_run(const MonteCarloSpec& spec, std::size_t index);

/// Runs the shard's part of the campaign on `threads` threads; results ordered by run index. A
/// diverging run is a failed run, not an error.
/// @throws InputError if the spec is out of range (MonteCarloSpec::validate);
///         naming the scenario file and field if the run ends before its transient_s (success
///         could not be judged), if noise is asked of a controller run at every RK stage, or if the
///         scenario's planform or coefficients file is bad.
std::vector<MonteCarloRun> run_monte_carlo(const Scenario& scenario, const MonteCarloSpec& spec, Shard shard,
                                           unsigned threads, const ProgressCallback& progress = {});

/// A fingerprint of everything that decides the campaign's results (spec, scenario file text, the
/// controller's law and parameters as flown, e.g. with a tuned-gains file applied, version):
/// shards of one campaign carry the same one, and merge refuses to mix campaigns.
std::string campaign_id(const Scenario& scenario, const MonteCarloSpec& spec);

/// The runs file: two comment lines (campaign and shard), a header, one row per run, full precision.
/// The unsharded run and the merge of its shards give the same bytes.
std::string runs_csv(const Scenario& scenario, const MonteCarloSpec& spec, Shard shard,
                     const std::vector<MonteCarloRun>& runs);

/// A runs file read back, with the campaign it belongs to.
struct RunsFile {
  std::string path;
  std::string campaign_line;  ///< the first comment line, as written
  std::size_t total_runs = 0;
  Shard shard;
  std::vector<MonteCarloRun> runs;
};
/// @throws InputError naming the file, line and column for anything malformed.
RunsFile read_runs_file(const std::string& path);
/// As read_runs_file, from the file's text (`path` names it in messages).
RunsFile parse_runs_file(const std::string& text, const std::string& path);
/// Checks that the files are shards of one campaign that together hold every run exactly once, and
/// returns the whole campaign's runs file text.
/// @throws InputError naming the file and the problem (another campaign, a duplicate or missing run).
std::string merge_runs_files(const std::vector<RunsFile>& shards);

/// Success against initial-error magnitude, in `bins` equal bins of [0, max] of one kind of error.
struct SuccessBin {
  double lower = 0.0, upper = 0.0;
  std::size_t runs = 0, successes = 0;
  double rate = 0.0, wilson_lower = 0.0, wilson_upper = 0.0;  ///< 95 % Wilson score interval
};
struct MonteCarloSummary {
  std::size_t runs = 0, successes = 0, diverged = 0;
  double rate = 0.0, wilson_lower = 0.0, wilson_upper = 0.0;
  std::vector<SuccessBin> by_position, by_velocity, by_attitude, by_combined;  ///< combined: max of the three normalised
  double max_position_error_m = 0.0, max_velocity_error_mps = 0.0, max_attitude_error_rad = 0.0;
};
/// Each error kind's [0, max] is split into `bins` equal bins; a kind whose max is 0 is not binned.
MonteCarloSummary summarise(const std::vector<MonteCarloRun>& runs, const MonteCarloSpec& spec, int bins = 5);
/// Wilson score interval at 95 % for k successes in n trials.
void wilson_interval(std::size_t k, std::size_t n, double& lower, double& upper);
/// The summary as Markdown (overall rate and the per-bin tables).
std::string summary_markdown(const MonteCarloSummary& summary);

/// The spec as recorded in a runs file's campaign line (so a merge or a report can rebuild the bins).
/// @throws InputError naming `path`, line 1 and the key for a missing key or a value that is not a number.
MonteCarloSpec spec_from_campaign_line(const std::string& line, const std::string& path);

}  // namespace aerobat::simulation
