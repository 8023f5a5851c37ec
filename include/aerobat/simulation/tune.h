// One tuning for both controllers (issue 17, item 3; docs/tuning.md): a derivative-free NLopt search
// (BOBYQA on the logarithms of the gains, bounded a factor kBoundFactor around the start) minimises one
// cost, the mean over a training set of scenarios of tracking error plus moment and thrust effort, with
// failed runs priced above every flown one. The search is deterministic for given inputs and resumable
// through an evaluation journal; its result is a tuned-gains file that simulate, compare and montecarlo
// apply over a scenario's controller section (--gains).
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "aerobat/control/controller_parameters.h"
#include "aerobat/simulation/parallel.h"
#include "aerobat/simulation/scenario.h"

namespace aerobat::simulation {

// --- The parameters ---------------------------------------------------------------------------------

/// One tuned parameter: its key (the scenario's `controller` key, or `controller.lqr` key, and the gains
/// file's) and where the scenario keeps it, in the key's unit: an entry of its law's table
/// (control/controller_parameters.h).
struct TunedParameter {
  const char* key;
  const control::BacksteppingParameter* gain;  ///< the back-stepping gain, or null
  const control::LqrParameter* weight;         ///< the LQR's maximum, or null
  /// The scenario's value in the key's unit.
  double get(const Scenario& scenario) const;
  /// Sets the scenario's value from `v` in the key's unit.
  void set(Scenario& scenario, double v) const;
};

/// The tuned parameters of a controller law, in the order of the search's vector: the entries of its
/// table (control/controller_parameters.h) that are tuned. For the back-stepping controller the eight
/// gains of ControllerGains but angular_acceleration_gain (a gain-margin test, 1 by design); for the
/// LQR the eight Bryson maxima of LqrWeights (the attitude's as attitude_deg).
const std::vector<TunedParameter>& tuned_parameters(control::ControllerLaw law);

/// The values of the law's parameters in `scenario`, in table order.
std::vector<double> parameter_values(const Scenario& scenario, control::ControllerLaw law);
/// Writes `values` (table order) into the scenario and selects the law.
void set_parameter_values(Scenario& scenario, control::ControllerLaw law, const std::vector<double>& values);

// --- The cost ----------------------------------------------------------------------------------------

/// Weights of the effort terms against the tracking term (docs/tuning.md, "The cost"): at the thesis's
/// gains on the training hover each effort term is about a third to a half of the tracking term.
constexpr double kMomentEffortWeight = 5.0;
constexpr double kThrustEffortWeight = 0.2;
/// A flown run's cost is C tanh(R / C) <= C for its raw cost R: the ceiling C that every failed run's
/// cost lies above. 100 is two orders of magnitude above a tracked run's raw cost (about 1 or less).
constexpr double kFlownCostCeiling = 100.0;

/// The scales that make the cost's terms dimensionless, from the aircraft.
struct CostReferences {
  double position_m = 0.0;        ///< the tracked class's RMS bound (outcome.h; default a quarter span)
  double moment_Nm = 0.0;         ///< moment_authority_Nm: max thrust times half the span
  double thrust_ddot_Nps2 = 0.0;  ///< the propeller's max_thrust_N per second squared
};
/// @param thresholds resolved (OutcomeThresholds::resolve)
CostReferences cost_references(const geometry::Planform& planform, const OutcomeThresholds& thresholds);

/// One run's cost and its parts.
struct RunCost {
  bool flown = false;            ///< completed (tracked or degraded); lost and diverged runs are not
  double raw = 0.0;              ///< flown: R = e/e_ref + w_M M/M_ref + w_T T''/T''_ref
  double value = 0.0;            ///< the run's J_i
  double flown_fraction = 0.0;   ///< the time flown over the duration, in [0, 1]
};

/// The cost of one run of a set of `set_size` runs (docs/tuning.md): flown J_i = C tanh(R / C) <= C;
/// failed (lost or diverged at t_stop of a run of duration T) J_i = C (set_size + 2 - t_stop / T) >=
/// C (set_size + 1), so the set's mean cost with any failed run lies above that of every set flown
/// whole, and a later failure costs less.
RunCost run_cost(const RunSummary& summary, double duration_s, const CostReferences& references, std::size_t set_size);

// --- The search --------------------------------------------------------------------------------------

/// The evaluation budget's range.
constexpr int kMinTuneBudget = 1;
constexpr int kMaxTuneBudget = 100000;
/// The search stops when a step changes every log-gain by less than this (0.1 % of a gain).
constexpr double kLogGainTolerance = 1e-3;
/// The bounds: each gain within a factor kBoundFactor of its start.
constexpr double kBoundFactor = 10.0;
/// BOBYQA's first trust radius in log-gain: a factor 2 on a gain.
constexpr double kInitialLogStep = 0.6931471805599453;

struct TuneSpec {
  control::ControllerLaw law = control::ControllerLaw::kBackstepping;
  int budget = 60;  ///< cost evaluations (each flies every training scenario), in [kMinTuneBudget, kMaxTuneBudget]
  std::uint64_t seed = 1;  ///< NLopt's generator (BOBYQA draws nothing; recorded so a change of algorithm stays seeded)
  unsigned threads = 0;    ///< scenarios flown in parallel (0: the hardware's count); the result does not depend on it
  /// @throws InputError naming "budget" outside its range.
  void validate() const;
};

/// A training or held-out scenario with what identifies it: the fingerprint of its file and its
/// planform's (and coefficients') files.
struct TuneScenario {
  Scenario scenario;
  std::string fingerprint;  ///< 16 hex digits (io/hex.h)
};
/// @throws InputError if the scenario's or its planform's file cannot be read.
TuneScenario tune_scenario(Scenario scenario);

/// One scenario flown with given parameters.
struct TuneRun {
  RunSummary summary;
  RunCost cost;
};

/// The training set with its models loaded once; evaluates the mean cost of parameter values.
class TuneProblem {
 public:
  /// @throws InputError if `scenarios` is empty, if they do not share the law's parameters (the common
  ///         start, naming the first scenario that differs and the key), or a model file is bad.
  TuneProblem(std::vector<TuneScenario> scenarios, control::ControllerLaw law);

  control::ControllerLaw law() const { return law_; }
  const std::vector<TuneScenario>& scenarios() const { return scenarios_; }
  /// The common start: the scenarios' own parameter values.
  const std::vector<double>& start() const { return start_; }
  /// Every scenario flown with `values`, in scenario order (in parallel on `threads` threads).
  std::vector<TuneRun> fly(const std::vector<double>& values, unsigned threads) const;
  /// The mean of the runs' costs, summed in scenario order (mean_cost of fly).
  double cost(const std::vector<double>& values, unsigned threads) const;

 private:
  std::vector<TuneScenario> scenarios_;
  std::vector<ScenarioModels> models_;
  std::vector<CostReferences> references_;
  control::ControllerLaw law_;
  std::vector<double> start_;
};

/// The mean of a set's run costs, summed in run order: TuneProblem::cost of the runs it flew.
double mean_cost(const std::vector<TuneRun>& runs);

struct TuneResult {
  std::vector<double> start, tuned;  ///< parameter values, table order
  double cost_before = 0.0, cost_after = 0.0;
  int evaluations = 0;  ///< distinct cost evaluations (the journal's entries)
  int replayed = 0;     ///< of which taken from the journal
  /// Why NLopt stopped, one of tune_stop_reasons() ("evaluation budget used": not converged).
  std::string stop_reason;
};

/// The texts of NLopt's non-failure results, as TuneResult::stop_reason and the gains file hold them.
/// "limited by rounding" (NLOPT_ROUNDOFF_LIMITED) is among them: NLopt documents that the point it
/// stopped at is typically still useful, and the result is the lowest cost evaluated in any case.
const std::vector<std::string>& tune_stop_reasons();

/// The fingerprint of everything that decides the search's path: law, budget, seed, the constants of
/// the search and the cost, each training scenario's name and fingerprint, aerobat's version.
std::string tune_inputs_id(const TuneProblem& problem, const TuneSpec& spec);

/// A journal's evaluations as read back (docs/tuning.md, "The journal, and resuming").
struct TuneJournal {
  std::vector<std::string> lines;  ///< the evaluation lines, in order (a last line cut before its line end dropped)
  /// Each parameter vector's cost: the log-gains' bit patterns (n of them) to the cost.
  std::map<std::vector<std::uint64_t>, double> costs;
};
/// The text of a journal (tune's reader of --journal, from memory; source_name names it in messages).
/// Empty text is a new journal (no lines). `n` is the number of parameters, `budget` the search's.
/// @throws InputError naming source_name and the line: not a journal (first line), of other inputs than
///         `inputs_id`, a line that is not n + 1 hexadecimal floats, a vector twice with different costs,
///         more than budget + 1 evaluations.
TuneJournal parse_tune_journal(const std::string& text, const std::string& source_name, const std::string& inputs_id,
                               std::size_t n, int budget);

/// Runs the search. With a journal path, every evaluation is appended to it as it is made (the
/// parameters and cost as hexadecimal floats, exact); a journal already there is replayed first, so
/// rerunning an interrupted search continues it on the same path to the same result.
/// @throws InputError if the spec is out of range, or the journal is not one of this search's (other
///         inputs: naming the journal, its inputs id and this search's) or is malformed (a line that is
///         not the log-gains and a cost, a parameter vector twice with different costs).
/// @throws NumericalError naming NLopt's result if NLopt refuses a setting or fails (a negative result
///         but NLOPT_ROUNDOFF_LIMITED, see tune_stop_reasons; no result is returned then).
TuneResult tune(const TuneProblem& problem, const TuneSpec& spec, const std::string& journal_path = "",
                const ProgressCallback& progress = {});

/// The check that the journal's costs are this build's: `start_runs` and `tuned_runs` are the training
/// set flown again with result.start and result.tuned (TuneProblem::fly). The inputs id holds aerobat's
/// version but not the build, so a rebuilt binary whose physics changed would replay old costs; their
/// means must equal result.cost_before and result.cost_after bit for bit.
/// @throws InputError naming the journal, the cost and both values otherwise.
void check_costs_reproduce(const TuneResult& result, const std::vector<TuneRun>& start_runs,
                           const std::vector<TuneRun>& tuned_runs, const std::string& journal_path);

/// The before/after table of a set of runs (Markdown): per scenario the outcome, the RMS position
/// error, the peak and RMS moment, the RMS T'' and the cost; a lost or diverged run's figures are "-".
std::string tune_table(const std::vector<std::string>& names, const std::vector<TuneRun>& before,
                       const std::vector<TuneRun>& after);
/// Each scenario flown as it stands (held-out evaluation), in parallel; each run's cost as a set of one.
/// A lost or diverged run is a result (a controller that cannot be designed: diverged at 0 s).
std::vector<TuneRun> fly_scenarios(const std::vector<Scenario>& scenarios, unsigned threads);

// --- The tuned-gains file ----------------------------------------------------------------------------

struct TunedGains {
  control::ControllerLaw law = control::ControllerLaw::kBackstepping;
  std::vector<double> values;  ///< tuned_parameters(law) order
  double cost_before = 0.0, cost_after = 0.0;
  int evaluations = 0;
  std::string stop_reason;  ///< TuneResult::stop_reason, one of tune_stop_reasons()
  std::uint64_t seed = 1;
  struct Training {
    std::string file, fingerprint;
  };
  std::vector<Training> training;
  std::string inputs_id;  ///< tune_inputs_id of the search
  std::string command;    ///< the command line that made it
  std::string source;     ///< the file it was read from (parse_tuned_gains's source_name), for messages
};

/// The file's YAML text (docs/tuning.md, "The tuned-gains file"); numbers written to round-trip exactly.
std::string tuned_gains_yaml(const TunedGains& gains);
/// @throws InputError naming file, line and field (unknown or missing keys, bad numbers, unknown law).
TunedGains parse_tuned_gains(const std::string& text, const std::string& source_name);
TunedGains read_tuned_gains(const std::string& path);
/// The file's law and values over the scenario's controller section: the file selects its law.
/// @throws InputError naming the scenario's file, the key and the gains file if the scenario sets a
///         parameter of the other law, which the switch would leave doing nothing (the scenario reader's
///         rule): for an lqr file a back-stepping gain other than ControllerGains{}'s or
///         moment_feedforward: true; for a backstepping file an LQR maximum other than LqrWeights{}'s.
void apply_tuned_gains(const TunedGains& gains, Scenario& scenario);

}  // namespace aerobat::simulation
