#include "aerobat/simulation/monte_carlo.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iterator>
#include <map>
#include <sstream>

#include "aerobat/control/controller_parameters.h"
#include "aerobat/error.h"
#include "aerobat/io/checks.h"
#include "aerobat/io/csv.h"
#include "aerobat/io/hex.h"
#include "aerobat/io/yaml_reader.h"
#include "aerobat/math/scalar.h"

namespace aerobat::simulation {

namespace {

/// SplitMix64 (Steele, Lea and Flood 2014): a small generator whose output is fixed by the algorithm,
/// not by the standard library, so the draws are the same with any compiler.
class SplitMix64 {
 public:
  explicit SplitMix64(std::uint64_t state) : state_(state) {}
  std::uint64_t next() {
    std::uint64_t z = (state_ += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  }
  double uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }  ///< in [0, 1)
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
  /// A vector of uniformly random direction and a magnitude uniform in [0, max].
  Eigen::Vector3d ball_vector(double max) {
    const double z = uniform(-1.0, 1.0), phi = uniform(0.0, 2.0 * math::kPi), magnitude = max * uniform();
    const double r = std::sqrt(std::max(0.0, 1.0 - z * z));
    return magnitude * Eigen::Vector3d(r * std::cos(phi), r * std::sin(phi), z);
  }

 private:
  std::uint64_t state_;
};

using io::g17;

// The runs file's columns, in file order: the one list its writer (row) and reader (parse_runs_file) use.
// Every cell is written with %.17g (the run index, seed and flags print as integers).
#define AEROBAT_RUNS_COLUMNS(X)                                                                           \
  X(run) X(position_error_x_m) X(position_error_y_m) X(position_error_z_m) X(velocity_error_x_mps)         \
  X(velocity_error_y_mps) X(velocity_error_z_mps) X(attitude_error_x_rad) X(attitude_error_y_rad)           \
  X(attitude_error_z_rad) X(k_h_scale) X(k_hp_scale) X(k_v_scale) X(k_vp_scale) X(mass_scale)               \
  X(inertia_scale) X(noise_seed) X(diverged) X(diverged_at_s) X(success) X(rms_position_error_m)            \
  X(max_position_error_after_transient_m) X(max_attitude_error_rad) X(peak_moment_Nm) X(thrust_saturated_s)

enum class RunsColumn : std::size_t {
#define AEROBAT_RUNS_COLUMN_ENUMERATOR(name) name,
  AEROBAT_RUNS_COLUMNS(AEROBAT_RUNS_COLUMN_ENUMERATOR)
#undef AEROBAT_RUNS_COLUMN_ENUMERATOR
};
const char* const kRunsColumnNames[] = {
#define AEROBAT_RUNS_COLUMN_NAME(name) #name,
    AEROBAT_RUNS_COLUMNS(AEROBAT_RUNS_COLUMN_NAME)
#undef AEROBAT_RUNS_COLUMN_NAME
};
constexpr std::size_t kRunsColumns = sizeof kRunsColumnNames / sizeof kRunsColumnNames[0];
constexpr int kRunsPrecision = 17;

/// One row of the runs file: the cells by column name.
class RunsRow {
 public:
  double& operator[](RunsColumn c) { return cells_[static_cast<std::size_t>(c)]; }
  double operator[](RunsColumn c) const { return cells_[static_cast<std::size_t>(c)]; }
  std::vector<double>& cells() { return cells_; }
  const std::vector<double>& cells() const { return cells_; }

 private:
  std::vector<double> cells_ = std::vector<double>(kRunsColumns);
};

/// The header line, without its line end.
const std::string& runs_header() {
  static const std::string header = [] {
    const std::string line = io::csv_header(std::vector<std::string>(std::begin(kRunsColumnNames), std::end(kRunsColumnNames)));
    return line.substr(0, line.size() - 1);
  }();
  return header;
}

std::string spec_text(const Scenario& sc, const MonteCarloSpec& s) {
  std::ostringstream os;
  os << "scenario=" << sc.name << "; runs=" << s.runs << "; seed=" << s.seed
     << "; max_position_error_m=" << g17(s.max_position_error_m)
     << "; max_velocity_error_mps=" << g17(s.max_velocity_error_mps)
     << "; max_attitude_error_rad=" << g17(s.max_attitude_error_rad) << "; k_fraction=" << g17(s.k_fraction)
     << "; mass_fraction=" << g17(s.mass_fraction) << "; inertia_fraction=" << g17(s.inertia_fraction)
     << "; noise_position_m=" << g17(s.noise.position_m) << "; noise_velocity_mps=" << g17(s.noise.velocity_mps)
     << "; noise_attitude_rad=" << g17(s.noise.attitude_rad) << "; noise_rate_radps=" << g17(s.noise.rate_radps)
     << "; success_position_error_m=" << g17(s.success_position_error_m);
  return os.str();
}

/// The row's line, without its line end.
std::string row(const MonteCarloRun& r) {
  using C = RunsColumn;
  RunsRow v;
  v[C::run] = static_cast<double>(r.index);
  v[C::position_error_x_m] = r.position_error_m.x();
  v[C::position_error_y_m] = r.position_error_m.y();
  v[C::position_error_z_m] = r.position_error_m.z();
  v[C::velocity_error_x_mps] = r.velocity_error_mps.x();
  v[C::velocity_error_y_mps] = r.velocity_error_mps.y();
  v[C::velocity_error_z_mps] = r.velocity_error_mps.z();
  v[C::attitude_error_x_rad] = r.attitude_error_rad.x();
  v[C::attitude_error_y_rad] = r.attitude_error_rad.y();
  v[C::attitude_error_z_rad] = r.attitude_error_rad.z();
  const PlantPerturbation& p = r.plant;
  v[C::k_h_scale] = p.k_h_scale;
  v[C::k_hp_scale] = p.k_hp_scale;
  v[C::k_v_scale] = p.k_v_scale;
  v[C::k_vp_scale] = p.k_vp_scale;
  v[C::mass_scale] = p.mass_scale;
  v[C::inertia_scale] = p.inertia_scale;
  v[C::noise_seed] = static_cast<double>(r.noise_seed);
  v[C::diverged] = r.diverged ? 1.0 : 0.0;
  v[C::diverged_at_s] = r.diverged_at_s;
  v[C::success] = r.success ? 1.0 : 0.0;
  v[C::rms_position_error_m] = r.rms_position_error_m;
  v[C::max_position_error_after_transient_m] = r.max_position_error_after_transient_m;
  v[C::max_attitude_error_rad] = r.max_attitude_error_rad;
  v[C::peak_moment_Nm] = r.peak_moment_Nm;
  v[C::thrust_saturated_s] = r.thrust_saturated_s;
  const std::string line = io::csv_row(v.cells(), kRunsPrecision);
  return line.substr(0, line.size() - 1);
}

std::string header_text(const std::string& campaign_line, Shard shard) {
  return campaign_line + "\n# shard=" + std::to_string(shard.index) + "/" + std::to_string(shard.count) + "\n" +
         runs_header() + "\n";
}

}  // namespace

std::pair<std::size_t, std::size_t> shard_range(std::size_t runs, Shard shard) {
  return {runs * (shard.index - 1) / shard.count, runs * shard.index / shard.count};
}

Shard parse_shard(const std::string& text, const std::string& field) {
  // Decimal digits only, read without wrap-around: sscanf("%lu") took "99999999999999999999" as
  // 18446744073709551615 and "-1" as its two's complement (issue 13).
  auto whole = [&](const std::string& part, std::size_t& value) {
    if (part.empty() || part.size() > 8 || part.find_first_not_of("0123456789") != std::string::npos) return false;
    value = std::stoul(part);
    return true;
  };
  const std::size_t slash = text.find('/');
  std::size_t i = 0, n = 0;
  if (slash == std::string::npos || !whole(text.substr(0, slash), i) || !whole(text.substr(slash + 1), n) || i < 1 ||
      n < 1 || i > n || n > kMaxShards) {
    throw InputError("", 0, field, "expected i/n with 1 <= i <= n <= " + std::to_string(kMaxShards) + ", e.g. 2/8", text);
  }
  return {i, n};
}

void MonteCarloSpec::validate() const {
  io::require_size("runs", runs, 1, kMaxMonteCarloRuns);
  io::require_finite_non_negative("max_position_error_m", max_position_error_m);
  io::require_finite_non_negative("max_velocity_error_mps", max_velocity_error_mps);
  io::require_finite_non_negative("max_attitude_error_rad", max_attitude_error_rad);
  io::require_within("k_fraction", k_fraction, 0.0, false, 1.0, true);
  io::require_within("mass_fraction", mass_fraction, 0.0, false, 1.0, true);
  io::require_within("inertia_fraction", inertia_fraction, 0.0, false, 1.0, true);
  io::validate_member("noise", noise);
  io::require_finite_positive("success_position_error_m", success_position_error_m);
}

MonteCarloRun draw_run(const MonteCarloSpec& s, std::size_t index) {
  SplitMix64 g(SplitMix64(s.seed).next() + 0xD1B54A32D192ED03ull * (static_cast<std::uint64_t>(index) + 1));
  MonteCarloRun r;
  r.index = index;
  r.position_error_m = g.ball_vector(s.max_position_error_m);
  r.velocity_error_mps = g.ball_vector(s.max_velocity_error_mps);
  r.attitude_error_rad = g.ball_vector(s.max_attitude_error_rad);
  r.plant.k_h_scale = g.uniform(1.0 - s.k_fraction, 1.0 + s.k_fraction);
  r.plant.k_hp_scale = g.uniform(1.0 - s.k_fraction, 1.0 + s.k_fraction);
  r.plant.k_v_scale = g.uniform(1.0 - s.k_fraction, 1.0 + s.k_fraction);
  r.plant.k_vp_scale = g.uniform(1.0 - s.k_fraction, 1.0 + s.k_fraction);
  r.plant.mass_scale = g.uniform(1.0 - s.mass_fraction, 1.0 + s.mass_fraction);
  r.plant.inertia_scale = g.uniform(1.0 - s.inertia_fraction, 1.0 + s.inertia_fraction);
  r.noise_seed = static_cast<unsigned>(g.next() >> 33);  // 31 bits: what a scenario file's seed allows
  return r;
}

std::vector<MonteCarloRun> run_monte_carlo(const Scenario& scenario, const MonteCarloSpec& spec, Shard shard,
                                           unsigned threads, const ProgressCallback& progress) {
  spec.validate();
  if (!(scenario.options.duration_s > scenario.transient_s)) {
    throw InputError(scenario.source_file, 0, "simulation.transient_s",
                     "Monte Carlo judges success after the transient: it must end before the run does (duration " +
                         g17(scenario.options.duration_s) + " s)",
                     g17(scenario.transient_s));
  }
  if (scenario.options.control_at_stages && spec.noise.any()) {
    throw InputError(scenario.source_file, 0, "simulation.control_at_stages",
                     "Monte Carlo's estimator noise needs the sampled controller; use --no-noise or a sampled scenario",
                     "true");
  }
  const ScenarioModels models = load_models(scenario);
  // Not a structured binding: clang 14 (the fuzz build) cannot capture one in the lambda below.
  const std::pair<std::size_t, std::size_t> range = shard_range(spec.runs, shard);
  const std::size_t first = range.first, last = range.second;
  std::vector<MonteCarloRun> runs(last - first);
  parallel_for(
      runs.size(), threads,
      [&](std::size_t k) {
        MonteCarloRun r = draw_run(spec, first + k);
        Scenario sc = scenario;
        sc.options.initial_position_offset_m = scenario.options.initial_position_offset_m + r.position_error_m;
        sc.options.initial_velocity_offset_I_mps = scenario.options.initial_velocity_offset_I_mps + r.velocity_error_mps;
        sc.options.initial_attitude_offset_B_rad = r.attitude_error_rad;
        sc.noise = spec.noise;
        sc.noise.seed = r.noise_seed;
        // Success is the outcome class "tracked" (outcome.h) with the campaign's RMS threshold.
        sc.outcome.tracked_rms_position_m = spec.success_position_error_m;
        const RunSummary s = run_scenario(sc, models, r.plant, nullptr);
        // "diverged" in the runs file: the run did not complete (lost or numerically diverged).
        r.diverged = !s.result.completed();
        r.diverged_at_s = r.diverged ? s.result.stopped_at_s : 0.0;
        r.rms_position_error_m = s.rms_position_error_m;
        r.max_position_error_after_transient_m = s.max_position_error_after_transient_m;
        r.max_attitude_error_rad = s.max_attitude_error_rad;
        r.peak_moment_Nm = s.peak_moment_Nm;
        r.thrust_saturated_s = s.thrust_saturated_s;
        r.success = s.outcome == Outcome::kTracked;
        runs[k] = r;
      },
      progress);
  return runs;
}

namespace {

/// The controller that flies, as the scenario holds it after any gains applied over its file (a tuned-gains
/// file, `--gains`): the law and every parameter of it, to the last bit.
std::string controller_text(const Scenario& s) {
  std::string text = std::string("controller=") + control::to_string(s.controller_law);
  const auto add = [&](const char* key, double v) { text += std::string(";") + key + "=" + g17(v); };
  // Each parameter of the law's table (control/controller_parameters.h) as the member holds it.
  if (s.controller_law == control::ControllerLaw::kLqr) {
    for (const control::LqrParameter& p : control::kLqrParameters) add(p.campaign_name(), s.lqr_weights.*p.member);
  } else {
    for (const control::BacksteppingParameter& p : control::kBacksteppingParameters) {
      add(p.campaign_name(), s.gains.*p.member);
    }
    text += std::string(";moment_feedforward=") + (s.moment_feedforward ? "true" : "false");
  }
  return text;
}

}  // namespace

std::string campaign_id(const Scenario& scenario, const MonteCarloSpec& spec) {
  std::string scenario_text;
  if (!scenario.source_file.empty()) {
    std::ifstream in(scenario.source_file, std::ios::binary);
    std::ostringstream os;
    os << in.rdbuf();
    scenario_text = os.str();
  }
  // The controller as flown, not only the file: gains applied over the file (a tuned-gains file) make
  // another campaign, which merge and resume then refuse to mix with this one.
  return io::hex16(io::fnv1a_64(spec_text(scenario, spec) + "\n" + scenario_text + "\n" + controller_text(scenario) +
                                "\n" + AEROBAT_VERSION));
}

std::string runs_csv(const Scenario& scenario, const MonteCarloSpec& spec, Shard shard,
                     const std::vector<MonteCarloRun>& runs) {
  const std::string campaign =
      "# aerobat monte carlo: " + spec_text(scenario, spec) + "; campaign=" + campaign_id(scenario, spec);
  std::string text = header_text(campaign, shard);
  for (const MonteCarloRun& r : runs) text += row(r) + "\n";
  return text;
}

RunsFile read_runs_file(const std::string& path) { return parse_runs_file(io::yaml::read_text_file(path), path); }

RunsFile parse_runs_file(const std::string& raw_text, const std::string& path) {
  const std::string text = io::yaml::normalise_line_ends(raw_text);
  RunsFile f;
  f.path = path;
  std::istringstream in(text);
  std::string line;
  int line_number = 0;
  auto fail = [&](const std::string& field, const std::string& problem, const std::string& value) {
    throw InputError(path, line_number, field, problem, value);
  };
  std::getline(in, line);
  ++line_number;
  if (line.rfind("# aerobat monte carlo: ", 0) != 0) {
    fail("", "not an aerobat Monte Carlo runs file (its first line must be '# aerobat monte carlo: ...')",
         line.substr(0, 60));
  }
  f.campaign_line = line;
  const std::size_t runs_at = line.find("; runs=");
  {
    const std::size_t digits_at = runs_at == std::string::npos ? runs_at : runs_at + 7;
    const std::size_t digits_end = digits_at == std::string::npos ? digits_at : line.find_first_not_of("0123456789", digits_at);
    const std::string digits = digits_at == std::string::npos ? "" : line.substr(digits_at, digits_end - digits_at);
    if (digits.empty() || digits.size() > 8) fail("runs", "the campaign line has no run count of at most 8 digits", line.substr(0, 60));
    f.total_runs = std::stoul(digits);
  }
  std::getline(in, line);
  ++line_number;
  if (line.rfind("# shard=", 0) != 0) fail("shard", "expected '# shard=i/n' on the second line", line);
  f.shard = parse_shard(line.substr(8), "shard");
  std::getline(in, line);
  ++line_number;
  if (line != runs_header()) fail("header", "unexpected columns (this file is from another version?)", line.substr(0, 60));
  while (std::getline(in, line)) {
    ++line_number;
    if (line.empty()) continue;
    const std::vector<std::string> cells = io::split_csv_line(line);
    if (cells.size() != kRunsColumns) {
      fail("", "expected " + std::to_string(kRunsColumns) + " columns, got " + std::to_string(cells.size()),
           line.substr(0, 60));
    }
    RunsRow v;
    for (std::size_t c = 0; c < kRunsColumns; ++c) {
      if (!io::parse_decimal(cells[c], v.cells()[c], false)) fail(kRunsColumnNames[c], "not a finite decimal number", cells[c]);
    }
    using C = RunsColumn;
    const auto cell = [&](C c) { return cells[static_cast<std::size_t>(c)]; };
    MonteCarloRun r;
    if (!(v[C::run] >= 0 && v[C::run] < static_cast<double>(f.total_runs) && std::floor(v[C::run]) == v[C::run])) {
      fail("run", "run index must be an integer in [0, " + std::to_string(f.total_runs) + ")", cell(C::run));
    }
    if (!(v[C::noise_seed] >= 0 && v[C::noise_seed] < 2147483648.0 && std::floor(v[C::noise_seed]) == v[C::noise_seed])) {
      fail("noise_seed", "must be an integer in [0, 2^31)", cell(C::noise_seed));
    }
    r.index = static_cast<std::size_t>(v[C::run]);
    r.position_error_m = Eigen::Vector3d(v[C::position_error_x_m], v[C::position_error_y_m], v[C::position_error_z_m]);
    r.velocity_error_mps =
        Eigen::Vector3d(v[C::velocity_error_x_mps], v[C::velocity_error_y_mps], v[C::velocity_error_z_mps]);
    r.attitude_error_rad =
        Eigen::Vector3d(v[C::attitude_error_x_rad], v[C::attitude_error_y_rad], v[C::attitude_error_z_rad]);
    r.plant = {v[C::k_h_scale], v[C::k_hp_scale], v[C::k_v_scale], v[C::k_vp_scale], v[C::mass_scale], v[C::inertia_scale]};
    r.noise_seed = static_cast<unsigned>(v[C::noise_seed]);
    r.diverged = v[C::diverged] != 0.0;
    r.diverged_at_s = v[C::diverged_at_s];
    r.success = v[C::success] != 0.0;
    r.rms_position_error_m = v[C::rms_position_error_m];
    r.max_position_error_after_transient_m = v[C::max_position_error_after_transient_m];
    r.max_attitude_error_rad = v[C::max_attitude_error_rad];
    r.peak_moment_Nm = v[C::peak_moment_Nm];
    r.thrust_saturated_s = v[C::thrust_saturated_s];
    f.runs.push_back(r);
  }
  return f;
}

std::string merge_runs_files(const std::vector<RunsFile>& shards) {
  if (shards.empty()) throw InputError("", 0, "shards", "no runs files given");
  const RunsFile& first = shards.front();
  std::map<std::size_t, const MonteCarloRun*> by_index;
  std::map<std::size_t, std::string> owner;
  for (const RunsFile& f : shards) {
    if (f.campaign_line != first.campaign_line) {
      throw InputError(f.path, 1, "campaign", "belongs to another campaign than " + first.path, f.campaign_line.substr(0, 80));
    }
    for (const MonteCarloRun& r : f.runs) {
      const auto [it, inserted] = by_index.emplace(r.index, &r);
      if (!inserted) {
        throw InputError(f.path, 0, "run", "run also in " + owner[r.index] + " (a shard given twice?)",
                         std::to_string(r.index));
      }
      owner[r.index] = f.path;
    }
  }
  for (std::size_t i = 0; i < first.total_runs; ++i) {
    if (!by_index.count(i)) {
      throw InputError("", 0, "run", "missing from every file given (a shard not yet run or not given?)",
                       std::to_string(i) + " of " + std::to_string(first.total_runs));
    }
  }
  std::string text = header_text(first.campaign_line, {1, 1});
  for (const auto& [index, r] : by_index) text += row(*r) + "\n";
  return text;
}

void wilson_interval(std::size_t k, std::size_t n, double& lower, double& upper) {
  if (n == 0) {
    lower = 0.0;
    upper = 1.0;
    return;
  }
  const double z = 1.959963984540054, nn = static_cast<double>(n), p = static_cast<double>(k) / nn;
  const double centre = (p + z * z / (2 * nn)) / (1 + z * z / nn);
  const double half = z * std::sqrt(p * (1 - p) / nn + z * z / (4 * nn * nn)) / (1 + z * z / nn);
  lower = std::max(0.0, centre - half);
  upper = std::min(1.0, centre + half);
}

MonteCarloSummary summarise(const std::vector<MonteCarloRun>& runs, const MonteCarloSpec& spec, int bins) {
  MonteCarloSummary s;
  s.max_position_error_m = spec.max_position_error_m;
  s.max_velocity_error_mps = spec.max_velocity_error_mps;
  s.max_attitude_error_rad = spec.max_attitude_error_rad;
  auto make_bins = [&](double max) {
    std::vector<SuccessBin> b(static_cast<std::size_t>(bins));
    for (int i = 0; i < bins; ++i) {
      b[i].lower = max * i / bins;
      b[i].upper = max * (i + 1) / bins;
    }
    return b;
  };
  s.by_position = make_bins(spec.max_position_error_m);
  s.by_velocity = make_bins(spec.max_velocity_error_mps);
  s.by_attitude = make_bins(spec.max_attitude_error_rad);
  s.by_combined = make_bins(1.0);
  auto add = [&](std::vector<SuccessBin>& b, double value, double max, bool success) {
    if (!(max > 0.0)) return;
    const int i = std::clamp(static_cast<int>(std::floor(value / max * bins)), 0, bins - 1);
    ++b[i].runs;
    b[i].successes += success;
  };
  for (const MonteCarloRun& r : runs) {
    ++s.runs;
    s.successes += r.success;
    s.diverged += r.diverged;
    const double np = spec.max_position_error_m > 0 ? r.position_error_m.norm() / spec.max_position_error_m : 0.0;
    const double nv = spec.max_velocity_error_mps > 0 ? r.velocity_error_mps.norm() / spec.max_velocity_error_mps : 0.0;
    const double na = spec.max_attitude_error_rad > 0 ? r.attitude_error_rad.norm() / spec.max_attitude_error_rad : 0.0;
    add(s.by_position, r.position_error_m.norm(), spec.max_position_error_m, r.success);
    add(s.by_velocity, r.velocity_error_mps.norm(), spec.max_velocity_error_mps, r.success);
    add(s.by_attitude, r.attitude_error_rad.norm(), spec.max_attitude_error_rad, r.success);
    add(s.by_combined, std::max({np, nv, na}), 1.0, r.success);
  }
  s.rate = s.runs ? static_cast<double>(s.successes) / static_cast<double>(s.runs) : 0.0;
  wilson_interval(s.successes, s.runs, s.wilson_lower, s.wilson_upper);
  for (auto* b : {&s.by_position, &s.by_velocity, &s.by_attitude, &s.by_combined}) {
    for (SuccessBin& bin : *b) {
      bin.rate = bin.runs ? static_cast<double>(bin.successes) / static_cast<double>(bin.runs) : 0.0;
      wilson_interval(bin.successes, bin.runs, bin.wilson_lower, bin.wilson_upper);
    }
  }
  return s;
}

std::string summary_markdown(const MonteCarloSummary& s) {
  std::ostringstream os;
  char line[256];
  std::snprintf(line, sizeof line,
                "%zu of %zu runs succeeded (%.1f %%, 95 %% Wilson interval %.1f-%.1f %%); %zu diverged.\n\n",
                s.successes, s.runs, 100 * s.rate, 100 * s.wilson_lower, 100 * s.wilson_upper, s.diverged);
  os << line;
  auto table = [&](const char* title, const std::vector<SuccessBin>& bins, double scale, const char* unit) {
    os << "| " << title << " (" << unit << ") | runs | successes | success rate | 95 % interval |\n|---|---|---|---|---|\n";
    for (const SuccessBin& b : bins) {
      std::snprintf(line, sizeof line, "| %.3g-%.3g | %zu | %zu | %.1f %% | %.1f-%.1f %% |\n", b.lower * scale,
                    b.upper * scale, b.runs, b.successes, 100 * b.rate, 100 * b.wilson_lower, 100 * b.wilson_upper);
      os << line;
    }
    os << "\n";
  };
  if (s.max_position_error_m > 0) table("initial position error", s.by_position, 1.0, "m");
  if (s.max_velocity_error_mps > 0) table("initial velocity error", s.by_velocity, 1.0, "m/s");
  if (s.max_attitude_error_rad > 0) table("initial attitude error", s.by_attitude, math::kDegreesPerRadian, "deg");
  table("largest normalised initial error", s.by_combined, 1.0, "fraction of the maximum");
  return os.str();
}

MonteCarloSpec spec_from_campaign_line(const std::string& line, const std::string& path) {
  MonteCarloSpec s;
  auto get = [&](const char* key) {
    const std::string k = std::string("; ") + key + "=";
    std::size_t at = line.find(k);
    if (at == std::string::npos) at = line.find(std::string(" ") + key + "=");
    if (at == std::string::npos) throw InputError(path, 1, key, "missing from the campaign line");
    const std::size_t start = line.find('=', at) + 1, end = line.find(';', start);
    return line.substr(start, end == std::string::npos ? std::string::npos : end - start);
  };
  auto number = [&](const char* key) {
    const std::string text = get(key);
    double v = 0.0;
    if (!io::parse_decimal(text, v, false)) throw InputError(path, 1, key, "not a finite decimal number", text);
    return v;
  };
  {
    const double runs = number("runs");
    if (!(runs >= 0.0 && runs <= 1e8 && std::floor(runs) == runs)) {
      throw InputError(path, 1, "runs", "must be a whole number of at most 10^8", get("runs"));
    }
    s.runs = static_cast<std::size_t>(runs);
  }
  {
    const std::string text = get("seed");
    if (text.empty() || text.size() > 20 || text.find_first_not_of("0123456789") != std::string::npos ||
        (text.size() == 20 && text > "18446744073709551615")) {
      throw InputError(path, 1, "seed", "not an unsigned 64-bit integer in decimal digits", text);
    }
    s.seed = std::strtoull(text.c_str(), nullptr, 10);
  }
  s.max_position_error_m = number("max_position_error_m");
  s.max_velocity_error_mps = number("max_velocity_error_mps");
  s.max_attitude_error_rad = number("max_attitude_error_rad");
  s.k_fraction = number("k_fraction");
  s.mass_fraction = number("mass_fraction");
  s.inertia_fraction = number("inertia_fraction");
  s.noise.position_m = number("noise_position_m");
  s.noise.velocity_mps = number("noise_velocity_mps");
  s.noise.attitude_rad = number("noise_attitude_rad");
  s.noise.rate_radps = number("noise_rate_radps");
  s.success_position_error_m = number("success_position_error_m");
  return s;
}

}  // namespace aerobat::simulation
