#include "aerobat/simulation/tune.h"

#include <nlopt.h>

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <exception>
#include <fstream>
#include <map>
#include <sstream>

#include "aerobat/error.h"
#include "aerobat/io/checks.h"
#include "aerobat/io/files.h"
#include "aerobat/io/hex.h"
#include "aerobat/io/yaml_reader.h"

namespace aerobat::simulation {

namespace yaml = io::yaml;

namespace {

TunedParameter tuned_entry(const control::BacksteppingParameter& p) { return {p.key, &p, nullptr}; }
TunedParameter tuned_entry(const control::LqrParameter& p) { return {p.key, nullptr, &p}; }

/// The tuned entries of a law's table (control/controller_parameters.h), in table order.
template <typename Parameter, std::size_t N>
std::vector<TunedParameter> tuned_entries(const Parameter (&table)[N]) {
  std::vector<TunedParameter> out;
  for (const Parameter& p : table) {
    if (p.tuned) out.push_back(tuned_entry(p));
  }
  return out;
}
const std::vector<TunedParameter> kTunedBackstepping = tuned_entries(control::kBacksteppingParameters);
const std::vector<TunedParameter> kTunedLqr = tuned_entries(control::kLqrParameters);

using io::g17;

/// The exact text of a double: C's hexadecimal float ("0x1.8p+0").
std::string hex_float(double v) {
  char buffer[40];
  std::snprintf(buffer, sizeof buffer, "%a", v);
  return buffer;
}

/// A hexadecimal float as hex_float writes it (an optional '-', "0x", digits, exponent); nothing otherwise.
/// The grammar is checked here, not left to std::from_chars: libstdc++ 12's reads a sign of its own
/// ("0x-1p+0" as -1, so "-0x-1p+0" as +1) and an exponent of two signs ("0x1p+-1" as 0.5).
std::optional<double> parse_hex_float(const std::string& text) {
  std::size_t at = 0;
  const bool negative = !text.empty() && text[0] == '-';
  if (negative) at = 1;
  if (text.compare(at, 2, "0x") != 0) return std::nullopt;
  at += 2;
  {
    // Hexadecimal digits, optionally '.' and more, then 'p', an optional sign and decimal digits.
    std::size_t i = at;
    auto digits = [&](bool hex) {
      const std::size_t from = i;
      while (i < text.size() && (hex ? std::isxdigit(static_cast<unsigned char>(text[i]))
                                     : std::isdigit(static_cast<unsigned char>(text[i])))) {
        ++i;
      }
      return i > from;
    };
    if (!digits(true)) return std::nullopt;
    if (i < text.size() && text[i] == '.' && (++i, !digits(true))) return std::nullopt;
    if (i == text.size() || text[i] != 'p') return std::nullopt;
    ++i;
    if (i < text.size() && (text[i] == '+' || text[i] == '-')) ++i;
    if (!digits(false) || i != text.size()) return std::nullopt;
  }
  double v = 0.0;
  const char* first = text.data() + at;
  const char* last = text.data() + text.size();
  const auto [end, ec] = std::from_chars(first, last, v, std::chars_format::hex);
  if (ec != std::errc() || end != last || !std::isfinite(v)) return std::nullopt;
  return negative ? -v : v;
}

/// The text of a file for a fingerprint, "" for no file.
std::string file_text(const std::string& path) { return path.empty() ? "" : yaml::read_text_file(path); }

std::string quoted(const std::string& text) {
  std::string out = "\"";
  for (unsigned char c : text) {
    if (c == '"' || c == '\\') {
      out += '\\';
      out += static_cast<char>(c);
    } else if (c < 0x20 || c == 0x7f) {
      char buffer[8];
      std::snprintf(buffer, sizeof buffer, "\\x%02x", c);
      out += buffer;
    } else {
      out += static_cast<char>(c);
    }
  }
  return out + "\"";
}

constexpr const char* kJournalFirstLine = "# aerobat tune journal: inputs=";
constexpr int kGainsFileVersion = 2;  // 2: stop_reason (a file of version 1 has none)

}  // namespace

double TunedParameter::get(const Scenario& scenario) const {
  return gain != nullptr ? gain->value(scenario.gains) : weight->value(scenario.lqr_weights);
}

void TunedParameter::set(Scenario& scenario, double v) const {
  if (gain != nullptr) {
    gain->set(scenario.gains, v);
  } else {
    weight->set(scenario.lqr_weights, v);
  }
}

const std::vector<TunedParameter>& tuned_parameters(control::ControllerLaw law) {
  return law == control::ControllerLaw::kLqr ? kTunedLqr : kTunedBackstepping;
}

std::vector<double> parameter_values(const Scenario& scenario, control::ControllerLaw law) {
  std::vector<double> values;
  for (const TunedParameter& p : tuned_parameters(law)) values.push_back(p.get(scenario));
  return values;
}

void set_parameter_values(Scenario& scenario, control::ControllerLaw law, const std::vector<double>& values) {
  const std::vector<TunedParameter>& table = tuned_parameters(law);
  AEROBAT_ASSERT(values.size() == table.size(), "set_parameter_values: " << values.size() << " values for "
                                                                          << table.size() << " parameters");
  for (std::size_t i = 0; i < table.size(); ++i) table[i].set(scenario, values[i]);
  scenario.controller_law = law;
}

// --- The cost ----------------------------------------------------------------------------------------

CostReferences cost_references(const geometry::Planform& planform, const OutcomeThresholds& thresholds) {
  AEROBAT_ASSERT(planform.mass && planform.propeller, "cost_references needs a planform with mass and propeller");
  CostReferences r;
  r.position_m = OutcomeThresholds::get(thresholds.tracked_rms_position_m);
  r.moment_Nm = moment_authority_Nm(planform);
  r.thrust_ddot_Nps2 = planform.propeller->max_thrust_N;  // per 1 s^2: the full thrust range in about a second
  return r;
}

RunCost run_cost(const RunSummary& s, double duration_s, const CostReferences& ref, std::size_t set_size) {
  AEROBAT_ASSERT(duration_s > 0.0 && set_size > 0, "run_cost: duration " << duration_s << ", set of " << set_size);
  RunCost c;
  c.flown = s.result.completed();
  if (c.flown) {
    c.flown_fraction = 1.0;
    c.raw = s.rms_position_error_m / ref.position_m + kMomentEffortWeight * s.rms_moment_Nm / ref.moment_Nm +
            kThrustEffortWeight * s.rms_thrust_ddot_Nps2 / ref.thrust_ddot_Nps2;
    // A completed run's RMS figures are finite; a non-finite one would be a bug of the summary.
    AEROBAT_ASSERT(std::isfinite(c.raw), "run_cost: a completed run with a non-finite raw cost");
    c.value = kFlownCostCeiling * std::tanh(c.raw / kFlownCostCeiling);
  } else {
    c.flown_fraction = std::clamp(s.result.stopped_at_s / duration_s, 0.0, 1.0);
    c.value = kFlownCostCeiling * (static_cast<double>(set_size) + 2.0 - c.flown_fraction);
  }
  return c;
}

// --- Scenarios and the problem ------------------------------------------------------------------------

TuneScenario tune_scenario(Scenario scenario) {
  const std::string text = file_text(scenario.source_file) + "\n" + file_text(scenario.planform_path) + "\n" +
                           file_text(scenario.coefficients_path);
  TuneScenario t;
  t.fingerprint = io::hex16(io::fnv1a_64(text));
  t.scenario = std::move(scenario);
  return t;
}

void TuneSpec::validate() const {
  if (budget < kMinTuneBudget || budget > kMaxTuneBudget) {
    throw InputError("", 0, "budget",
                     "must lie in [" + std::to_string(kMinTuneBudget) + ", " + std::to_string(kMaxTuneBudget) + "]",
                     std::to_string(budget));
  }
}

namespace {

/// One scenario flown and priced as one run of a set of `set_size`.
TuneRun fly_one(const Scenario& s, const ScenarioModels& models, const CostReferences& references,
                std::size_t set_size) {
  TuneRun run;
  try {
    run.summary = run_scenario(s, models, PlantPerturbation{}, nullptr);
  } catch (const NumericalError& e) {
    // No controller for these parameters (e.g. an LQR design without a stabilising solution): a run
    // that failed at its start.
    run.summary = RunSummary{};
    run.summary.result.termination = Termination::kDiverged;
    run.summary.result.stopped_at_s = 0.0;
    run.summary.result.reason = std::string("no controller: ") + e.what();
    run.summary.outcome = Outcome::kDiverged;
  }
  run.cost = run_cost(run.summary, s.options.duration_s, references, set_size);
  return run;
}

CostReferences references_of(const Scenario& s, const ScenarioModels& models) {
  return cost_references(models.planform, s.outcome.resolve(models.planform));
}

}  // namespace

TuneProblem::TuneProblem(std::vector<TuneScenario> scenarios, control::ControllerLaw law)
    : scenarios_(std::move(scenarios)), law_(law) {
  if (scenarios_.empty()) throw InputError("", 0, "scenarios", "the training set needs at least one scenario");
  start_ = parameter_values(scenarios_.front().scenario, law_);
  const std::vector<TunedParameter>& table = tuned_parameters(law_);
  for (const TuneScenario& t : scenarios_) {
    const std::vector<double> own = parameter_values(t.scenario, law_);
    for (std::size_t i = 0; i < own.size(); ++i) {
      if (own[i] != start_[i]) {
        throw InputError(t.scenario.source_file, 0, std::string("controller.") + table[i].key,
                         "the training scenarios must share the tuned parameters (the search's start); " +
                             scenarios_.front().scenario.source_file + " has " + g17(start_[i]),
                         g17(own[i]));
      }
    }
    models_.push_back(load_models(t.scenario));
    references_.push_back(references_of(t.scenario, models_.back()));
  }
}

std::vector<TuneRun> TuneProblem::fly(const std::vector<double>& values, unsigned threads) const {
  std::vector<TuneRun> runs(scenarios_.size());
  parallel_for(scenarios_.size(), threads, [&](std::size_t i) {
    Scenario s = scenarios_[i].scenario;
    set_parameter_values(s, law_, values);
    const ScenarioModels& models = models_[i];
    runs[i] = fly_one(s, models, references_[i], scenarios_.size());
  });
  return runs;
}

double mean_cost(const std::vector<TuneRun>& runs) {
  AEROBAT_ASSERT(!runs.empty(), "mean_cost of no runs");
  double sum = 0.0;
  for (const TuneRun& r : runs) sum += r.cost.value;  // in scenario order, whatever the thread count
  return sum / static_cast<double>(runs.size());
}

double TuneProblem::cost(const std::vector<double>& values, unsigned threads) const {
  return mean_cost(fly(values, threads));
}

std::string tune_inputs_id(const TuneProblem& problem, const TuneSpec& spec) {
  std::ostringstream os;
  os << "law=" << to_string(problem.law()) << "; budget=" << spec.budget << "; seed=" << spec.seed
     << "; algorithm=LN_BOBYQA; xtol_abs=" << g17(kLogGainTolerance) << "; bound_factor=" << g17(kBoundFactor)
     << "; initial_step=" << g17(kInitialLogStep) << "; moment_weight=" << g17(kMomentEffortWeight)
     << "; thrust_weight=" << g17(kThrustEffortWeight) << "; ceiling=" << g17(kFlownCostCeiling)
     << "; version=" << AEROBAT_VERSION;
  for (const TuneScenario& t : problem.scenarios()) os << "\n" << t.scenario.name << " " << t.fingerprint;
  return io::hex16(io::fnv1a_64(os.str()));
}

// --- The search ----------------------------------------------------------------------------------------

namespace {

using Key = std::vector<std::uint64_t>;

Key key_of(const double* x, std::size_t n) {
  Key k(n);
  for (std::size_t i = 0; i < n; ++i) std::memcpy(&k[i], &x[i], sizeof(double));
  return k;
}

/// The journal: its first line names the inputs, then one line per evaluation, "x_1 ... x_n cost" in
/// hexadecimal floats (x the log-gains relative to the start).
struct Journal {
  std::string path;
  std::map<Key, double> cached;
  std::vector<std::string> lines;  ///< the evaluation lines, in order
  std::ofstream out;
};

}  // namespace

TuneJournal parse_tune_journal(const std::string& text, const std::string& source, const std::string& inputs_id,
                               std::size_t n, int budget) {
  TuneJournal journal;
  std::istringstream in(text);
  std::string line;
  int number = 0;
  if (!std::getline(in, line)) return journal;  // empty: as new
  ++number;
  if (line.rfind(kJournalFirstLine, 0) != 0) {
    throw InputError(source, number, "", "not an aerobat tune journal (its first line must be '" +
                                                   std::string(kJournalFirstLine) + "...')",
                     line.substr(0, 60));
  }
  const std::string id = line.substr(std::strlen(kJournalFirstLine), 16);
  if (id != inputs_id) {
    throw InputError(source, number, "inputs",
                     "the journal is of another search (other scenarios, controller, budget, seed or version); this "
                     "search's inputs are " + inputs_id + ": give another --journal or remove this one",
                     id);
  }
  // A last line without its line end was cut by an interruption: it is dropped and evaluated again.
  const bool complete_last = !text.empty() && text.back() == '\n';
  std::vector<std::string> body;
  while (std::getline(in, line)) body.push_back(line);
  if (!complete_last && !body.empty()) body.pop_back();
  for (const std::string& entry : body) {
    ++number;
    std::istringstream fields(entry);
    std::vector<double> values;
    std::string word;
    while (fields >> word) {
      const std::optional<double> v = parse_hex_float(word);
      if (!v) throw InputError(source, number, "", "expected a hexadecimal float (as %a writes it)", word);
      values.push_back(*v);
    }
    if (values.size() != n + 1) {
      throw InputError(source, number, "", "expected " + std::to_string(n + 1) + " numbers (the log-gains and the cost)",
                       std::to_string(values.size()) + " numbers");
    }
    // The search never evaluates a point twice (SearchState::memory), so a point written twice is an
    // edited or merged journal; with two costs, which one a replay took would depend on the line order.
    const auto [it, inserted] = journal.costs.emplace(key_of(values.data(), n), values[n]);
    if (!inserted && std::memcmp(&it->second, &values[n], sizeof(double)) != 0) {
      throw InputError(source, number, "",
                       "holds this parameter vector twice with different costs (" + hex_float(it->second) +
                           " on an earlier line): delete the journal or give another --journal",
                       hex_float(values[n]));
    }
    journal.lines.push_back(entry);
  }
  if (static_cast<int>(journal.lines.size()) > budget + 1) {
    throw InputError(source, number, "", "holds more evaluations than the budget allows",
                     std::to_string(journal.lines.size()));
  }
  return journal;
}

namespace {

void read_journal(Journal& journal, const std::string& inputs_id, std::size_t n, int budget) {
  std::ifstream probe(journal.path);
  if (!probe) return;  // a new journal
  TuneJournal read = parse_tune_journal(yaml::read_text_file(journal.path), journal.path, inputs_id, n, budget);
  journal.cached = std::move(read.costs);
  journal.lines = std::move(read.lines);
}

struct SearchState {
  const TuneProblem* problem = nullptr;
  const TuneSpec* spec = nullptr;
  Journal* journal = nullptr;  ///< null: no journal
  std::map<Key, double> memory;
  int evaluations = 0, replayed = 0, calls = 0;
  /// The lowest cost evaluated so far and its point (the first of equal costs, in evaluation order).
  double best_cost = HUGE_VAL;
  std::vector<double> best_x;
  const ProgressCallback* progress = nullptr;
  std::exception_ptr error;
  nlopt_opt opt = nullptr;
};

double evaluate(SearchState& st, const double* x) {
  const std::size_t n = st.problem->start().size();
  const Key key = key_of(x, n);
  if (const auto it = st.memory.find(key); it != st.memory.end()) return it->second;
  auto remember = [&](double cost) {
    st.memory[key] = cost;
    ++st.evaluations;
    if (cost < st.best_cost) {
      st.best_cost = cost;
      st.best_x.assign(x, x + n);
    }
  };
  if (st.journal) {
    if (const auto it = st.journal->cached.find(key); it != st.journal->cached.end()) {
      ++st.replayed;
      remember(it->second);
      return it->second;
    }
  }
  std::vector<double> values(n);
  for (std::size_t i = 0; i < n; ++i) values[i] = st.problem->start()[i] * std::exp(x[i]);
  const double cost = st.problem->cost(values, st.spec->threads);
  remember(cost);
  if (st.journal) {
    std::string line;
    for (std::size_t i = 0; i < n; ++i) line += hex_float(x[i]) + " ";
    line += hex_float(cost);
    st.journal->out << line << "\n" << std::flush;
    if (!st.journal->out) throw InputError(st.journal->path, 0, "", "cannot append to the journal");
  }
  return cost;
}

double objective(unsigned n, const double* x, double* gradient, void* data) {
  (void)n;
  (void)gradient;  // derivative-free: NLopt never asks for it
  auto& st = *static_cast<SearchState*>(data);
  try {
    const double cost = evaluate(st, x);
    ++st.calls;
    if (*st.progress) (*st.progress)(static_cast<std::size_t>(std::min(st.calls, st.spec->budget)),
                                     static_cast<std::size_t>(st.spec->budget));
    return cost;
  } catch (...) {
    st.error = std::current_exception();
    nlopt_force_stop(st.opt);
    return HUGE_VAL;
  }
}

/// NLopt's results that end a search with a result (tune.h, tune_stop_reasons), with their texts.
const std::pair<nlopt_result, const char*> kStopReasons[] = {
    {NLOPT_SUCCESS, "success"},
    {NLOPT_STOPVAL_REACHED, "stop value reached"},
    {NLOPT_FTOL_REACHED, "cost tolerance reached"},
    {NLOPT_XTOL_REACHED, "log-gain tolerance reached"},
    {NLOPT_MAXEVAL_REACHED, "evaluation budget used"},
    {NLOPT_MAXTIME_REACHED, "time limit reached"},
    {NLOPT_ROUNDOFF_LIMITED, "limited by rounding"},
};

/// NLopt's name of a result ("NLOPT_FAILURE (-1)").
std::string nlopt_code(nlopt_result r) {
  const char* name = nlopt_result_to_string(r);
  return std::string("NLOPT_") + (name ? name : "UNKNOWN") + " (" + std::to_string(static_cast<int>(r)) + ")";
}

/// @throws NumericalError naming the call and NLopt's result if `r` is a failure.
void check_nlopt(nlopt_opt opt, const char* call, nlopt_result r) {
  if (r >= 0) return;
  const char* message = opt ? nlopt_get_errmsg(opt) : nullptr;
  throw NumericalError(std::string("tune: NLopt's ") + call + " failed with " + nlopt_code(r) +
                       (message ? std::string(": ") + message : std::string()));
}

}  // namespace

TuneResult tune(const TuneProblem& problem, const TuneSpec& spec, const std::string& journal_path,
                const ProgressCallback& progress) {
  spec.validate();
  const std::size_t n = problem.start().size();
  const std::string inputs_id = tune_inputs_id(problem, spec);
  Journal journal;
  journal.path = journal_path;
  if (!journal_path.empty()) {
    read_journal(journal, inputs_id, n, spec.budget);
    // Rewritten whole (without a cut last line), then appended to.
    std::string text = std::string(kJournalFirstLine) + inputs_id + "; law=" + to_string(problem.law()) +
                       "; budget=" + std::to_string(spec.budget) + "; parameters=" + std::to_string(n) + "\n";
    for (const std::string& line : journal.lines) text += line + "\n";
    io::write_file_atomically(journal_path, text);
    journal.out.open(journal_path, std::ios::app | std::ios::binary);
    if (!journal.out) throw InputError(journal_path, 0, "", "cannot open the journal for appending");
  }

  SearchState st;
  st.problem = &problem;
  st.spec = &spec;
  st.journal = journal_path.empty() ? nullptr : &journal;
  st.progress = &progress;

  std::vector<double> x(n, 0.0), lower(n, -std::log(kBoundFactor)), upper(n, std::log(kBoundFactor)),
      step(n, kInitialLogStep);
  TuneResult result;
  result.start = problem.start();
  result.cost_before = evaluate(st, x.data());  // the start, first: the "before" of every report

  nlopt_srand(spec.seed);
  st.opt = nlopt_create(NLOPT_LN_BOBYQA, static_cast<unsigned>(n));
  if (!st.opt) throw NumericalError("tune: NLopt's nlopt_create failed (out of memory)");
  struct Free {
    nlopt_opt o;
    ~Free() { nlopt_destroy(o); }
  } free_opt{st.opt};
  check_nlopt(st.opt, "nlopt_set_lower_bounds", nlopt_set_lower_bounds(st.opt, lower.data()));
  check_nlopt(st.opt, "nlopt_set_upper_bounds", nlopt_set_upper_bounds(st.opt, upper.data()));
  check_nlopt(st.opt, "nlopt_set_initial_step", nlopt_set_initial_step(st.opt, step.data()));
  check_nlopt(st.opt, "nlopt_set_xtol_abs1", nlopt_set_xtol_abs1(st.opt, kLogGainTolerance));
  check_nlopt(st.opt, "nlopt_set_maxeval", nlopt_set_maxeval(st.opt, spec.budget));
  check_nlopt(st.opt, "nlopt_set_min_objective", nlopt_set_min_objective(st.opt, objective, &st));
  double nlopt_best = result.cost_before;
  const nlopt_result r = nlopt_optimize(st.opt, x.data(), &nlopt_best);
  if (st.error) std::rethrow_exception(st.error);  // the objective's own error (NLOPT_FORCED_STOP)
  // A failure (invalid arguments, out of memory, a failure of the method) is an error, not a result:
  // no gains file may claim a search that did not run. NLOPT_ROUNDOFF_LIMITED is a stop (tune.h).
  if (r != NLOPT_ROUNDOFF_LIMITED) check_nlopt(st.opt, "nlopt_optimize", r);
  // The result is the lowest cost evaluated (the start's if nothing was lower), whatever NLopt reports.
  result.tuned.resize(n);
  for (std::size_t i = 0; i < n; ++i) result.tuned[i] = problem.start()[i] * std::exp(st.best_x[i]);
  result.cost_after = st.best_cost;
  result.evaluations = st.evaluations;
  result.replayed = st.replayed;
  for (const auto& [code, text] : kStopReasons) {
    if (code == r) result.stop_reason = text;
  }
  AEROBAT_ASSERT(!result.stop_reason.empty(), "tune: no stop reason for " << nlopt_code(r));
  return result;
}

const std::vector<std::string>& tune_stop_reasons() {
  static const std::vector<std::string> reasons = [] {
    std::vector<std::string> v;
    for (const auto& [code, text] : kStopReasons) v.push_back(text);
    return v;
  }();
  return reasons;
}

void check_costs_reproduce(const TuneResult& result, const std::vector<TuneRun>& start_runs,
                           const std::vector<TuneRun>& tuned_runs, const std::string& journal_path) {
  const std::pair<const char*, std::pair<double, double>> costs[] = {
      {"cost_before", {result.cost_before, mean_cost(start_runs)}},
      {"cost_after", {result.cost_after, mean_cost(tuned_runs)}}};
  for (const auto& [field, pair] : costs) {
    const auto [searched, flown] = pair;
    if (std::memcmp(&searched, &flown, sizeof(double)) != 0) {
      throw InputError(journal_path, 0, field,
                       "the journal's costs are not what this build computes: delete it or give another --journal "
                       "(this build flies " + g17(flown) + ")",
                       g17(searched));
    }
  }
}

// --- The tuned-gains file ----------------------------------------------------------------------------

std::string tuned_gains_yaml(const TunedGains& g) {
  const std::vector<TunedParameter>& table = tuned_parameters(g.law);
  AEROBAT_ASSERT(g.values.size() == table.size(), "tuned_gains_yaml: " << g.values.size() << " values");
  std::ostringstream os;
  os << "# aerobat tuned gains (docs/tuning.md); apply with --gains on simulate, compare or montecarlo\n"
     << "tuned_gains: " << kGainsFileVersion << "\n"
     << "controller: " << to_string(g.law) << "\n"
     << "gains:\n";
  for (std::size_t i = 0; i < table.size(); ++i) os << "  " << table[i].key << ": " << g17(g.values[i]) << "\n";
  os << "cost_before: " << g17(g.cost_before) << "\n"
     << "cost_after: " << g17(g.cost_after) << "\n"
     << "evaluations: " << g.evaluations << "\n"
     << "stop_reason: " << quoted(g.stop_reason) << "\n"
     << "seed: " << g.seed << "\n"
     << "inputs: " << quoted(g.inputs_id) << "\n"
     << "training:\n";
  for (const TunedGains::Training& t : g.training) {
    os << "  - file: " << quoted(t.file) << "\n    fingerprint: " << quoted(t.fingerprint) << "\n";
  }
  os << "command: " << quoted(g.command) << "\n";
  return os.str();
}

TunedGains parse_tuned_gains(const std::string& text, const std::string& source) {
  const YAML::Node root = yaml::load_document(text, source, "tuned_gains", "a tuned-gains file");
  const yaml::Field top(root, "", source);
  const yaml::Map m(top, {"tuned_gains", "controller", "gains", "cost_before", "cost_after", "evaluations",
                          "stop_reason", "seed", "inputs", "training", "command"});
  yaml::integer(m.required("tuned_gains"), kGainsFileVersion, kGainsFileVersion);
  TunedGains g;
  g.law = yaml::choice(m.required("controller"), control::controller_law_names(), "controller law");
  const std::vector<TunedParameter>& table = tuned_parameters(g.law);
  yaml::Keys keys;
  for (const TunedParameter& p : table) keys.push_back(p.key);
  const yaml::Map gains(m.required("gains"), keys);
  for (const TunedParameter& p : table) g.values.push_back(yaml::positive(gains.required(p.key)));
  g.cost_before = yaml::finite(m.required("cost_before"));
  g.cost_after = yaml::finite(m.required("cost_after"));
  g.evaluations = yaml::integer(m.required("evaluations"), 0, kMaxTuneBudget + 1);
  {
    const yaml::Field f = m.required("stop_reason");
    g.stop_reason = yaml::name(f);
    const std::vector<std::string>& reasons = tune_stop_reasons();
    if (std::find(reasons.begin(), reasons.end(), g.stop_reason) == reasons.end()) {
      f.fail("unknown stop reason; " + yaml::suggest(g.stop_reason, reasons));
    }
  }
  {
    const yaml::Field f = m.required("seed");
    const std::string& t = yaml::plain_scalar(f, "an unsigned integer");
    std::uint64_t seed = 0;
    const auto [end, ec] = std::from_chars(t.data(), t.data() + t.size(), seed);
    if (ec != std::errc() || end != t.data() + t.size()) f.fail("expected an unsigned integer");
    g.seed = seed;
  }
  g.inputs_id = yaml::name(m.required("inputs"));
  for (const yaml::Field& e : yaml::sequence(m.required("training"), 1, "training scenarios")) {
    const yaml::Map t(e, {"file", "fingerprint"});
    g.training.push_back({yaml::name(t.required("file")), yaml::name(t.required("fingerprint"))});
  }
  g.command = yaml::name(m.required("command"));
  g.source = source;
  return g;
}

TunedGains read_tuned_gains(const std::string& path) { return parse_tuned_gains(yaml::read_text_file(path), path); }

namespace {

/// A parameter's value as the scenario wrote it: 15 significant digits, which read a decimal of up to
/// 15 digits back as written through the LQR attitude's degrees -> radians -> degrees.
std::string as_written(double v) {
  char buffer[40];
  std::snprintf(buffer, sizeof buffer, "%.15g", v);
  return buffer;
}

/// The parameters of a law's table (control/controller_parameters.h), tuned or not, whose value in `p`
/// differs from the struct's default, each as `prefix` + its key and its value, added to `set`.
template <typename Parameter, std::size_t N, typename Parameters>
void add_set_parameters(const Parameter (&table)[N], const Parameters& p, const std::string& prefix,
                        std::vector<std::pair<std::string, std::string>>& set) {
  const Parameters defaults{};
  for (const Parameter& e : table) {
    if (e.value(p) != e.value(defaults)) set.emplace_back(prefix + e.key, as_written(e.value(p)));
  }
}

/// The scenario's parameters of `other` (the law a gains file switches away from) that differ from
/// the defaults, each as its scenario key and value: what the switch would leave doing nothing.
std::vector<std::pair<std::string, std::string>> set_parameters_of(control::ControllerLaw other,
                                                                    const Scenario& scenario) {
  std::vector<std::pair<std::string, std::string>> set;
  if (other == control::ControllerLaw::kLqr) {
    add_set_parameters(control::kLqrParameters, scenario.lqr_weights, "controller.lqr.", set);
  } else {
    add_set_parameters(control::kBacksteppingParameters, scenario.gains, "controller.", set);
    if (scenario.moment_feedforward) set.emplace_back("controller.moment_feedforward", "true");
  }
  return set;
}

}  // namespace

void apply_tuned_gains(const TunedGains& gains, Scenario& scenario) {
  const control::ControllerLaw other =
      gains.law == control::ControllerLaw::kLqr ? control::ControllerLaw::kBackstepping : control::ControllerLaw::kLqr;
  const auto set = set_parameters_of(other, scenario);
  if (!set.empty()) {
    const std::string file = gains.source.empty() ? std::string("the gains file") : gains.source;
    throw InputError(scenario.source_file, 0, set.front().first,
                     std::string("is a parameter of the ") + control::to_string(other) + " controller, which " + file +
                         " (controller: " + control::to_string(gains.law) +
                         ") would leave doing nothing: remove it from the scenario or give a gains file of that law",
                     set.front().second);
  }
  set_parameter_values(scenario, gains.law, gains.values);
}

}  // namespace aerobat::simulation

// --- The before/after table ----------------------------------------------------------------------------

namespace aerobat::simulation {

namespace {

/// One column pair of the table: a run's figure before and after (the compare table's NumberColumn style).
struct TableColumn {
  const char* name;
  const char* format;
  double (*get)(const TuneRun&);
};

const TableColumn kTableColumns[] = {
    {"RMS error (m)", "%.3g", [](const TuneRun& r) { return r.summary.rms_position_error_m; }},
    {"peak moment (N m)", "%.3g", [](const TuneRun& r) { return r.summary.peak_moment_Nm; }},
    {"RMS moment (N m)", "%.3g", [](const TuneRun& r) { return r.summary.rms_moment_Nm; }},
    {"RMS T'' (N/s^2)", "%.3g", [](const TuneRun& r) { return r.summary.rms_thrust_ddot_Nps2; }},
    {"cost", "%.4g", [](const TuneRun& r) { return r.cost.value; }},
};

std::string outcome_cell(const TuneRun& r) {
  if (r.summary.result.completed()) return to_string(r.summary.outcome);
  char cell[64];
  std::snprintf(cell, sizeof cell, "%s at %.3g s", to_string(r.summary.outcome), r.summary.result.stopped_at_s);
  return cell;
}

}  // namespace

std::string tune_table(const std::vector<std::string>& names, const std::vector<TuneRun>& before,
                       const std::vector<TuneRun>& after) {
  AEROBAT_ASSERT(names.size() == before.size() && names.size() == after.size(), "tune_table: rows differ in number");
  std::ostringstream os;
  os << "| scenario | outcome before | outcome after |";
  for (const TableColumn& c : kTableColumns) os << ' ' << c.name << " before | after |";
  os << "\n|---|---|---|";
  for (std::size_t i = 0; i < std::size(kTableColumns); ++i) os << "---|---|";
  os << '\n';
  for (std::size_t i = 0; i < names.size(); ++i) {
    os << "| " << names[i] << " | " << outcome_cell(before[i]) << " | " << outcome_cell(after[i]) << " |";
    for (const TableColumn& c : kTableColumns) {
      // A lost or diverged run's figures are not numbers to compare (compare.cc's rule).
      for (const TuneRun* r : {&before[i], &after[i]}) {
        char cell[40] = "-";
        if (r->summary.result.completed()) std::snprintf(cell, sizeof cell, c.format, c.get(*r));
        os << ' ' << cell << " |";
      }
    }
    os << '\n';
  }
  return os.str();
}

std::vector<TuneRun> fly_scenarios(const std::vector<Scenario>& scenarios, unsigned threads) {
  std::vector<ScenarioModels> models;
  for (const Scenario& s : scenarios) models.push_back(load_models(s));
  std::vector<TuneRun> runs(scenarios.size());
  parallel_for(scenarios.size(), threads, [&](std::size_t i) {
    runs[i] = fly_one(scenarios[i], models[i], references_of(scenarios[i], models[i]), 1);
  });
  return runs;
}

}  // namespace aerobat::simulation
