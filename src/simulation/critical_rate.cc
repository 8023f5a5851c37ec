#include "aerobat/simulation/critical_rate.h"

#include <cmath>
#include <cstdio>
#include <algorithm>
#include <limits>
#include <mutex>
#include <sstream>

#include "aerobat/error.h"
#include "aerobat/io/csv.h"

namespace aerobat::simulation {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
/// The relative slack on the bisection's stop: a bracket as wide as the tolerance to rounding is done.
constexpr double kBracketSlack = 1e-9;

std::string g6(double v) {
  if (std::isnan(v)) return "";
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.6g", v);
  return buffer;
}

/// The series' case with its factor set to eps on the masked strips (the others at 1).
CompareCase at_factor(const CriticalRateSeries& s, double eps) {
  CompareCase c = s.base;
  c.scenario.rate_factor_in_wash = s.mask == RateTermMask::kOutOfWash ? 1.0 : eps;
  c.scenario.rate_factor_out_of_wash = s.mask == RateTermMask::kInWash ? 1.0 : eps;
  c.tag += (c.tag.empty() ? "" : ".") + std::string(to_string(s.mask)) + g6(eps);
  return c;
}

}  // namespace

const io::NameTable<RateTermMask>& rate_term_mask_names() {
  static const io::NameTable<RateTermMask> table = {
      {"in_wash", RateTermMask::kInWash}, {"out_of_wash", RateTermMask::kOutOfWash}, {"both", RateTermMask::kBoth}};
  return table;
}

const char* to_string(RateTermMask mask) { return io::name_of(rate_term_mask_names(), mask).c_str(); }

RateTermMask parse_rate_term_mask(const std::string& name, const std::string& field) {
  return io::parse_name(rate_term_mask_names(), name, field, "strip set");
}

void CriticalRateSpec::validate() const {
  if (coarse_grid.size() < 2) {
    throw InputError("", 0, "coarse_grid", "needs at least 2 factors", std::to_string(coarse_grid.size()));
  }
  for (std::size_t i = 0; i < coarse_grid.size(); ++i) {
    const double v = coarse_grid[i];
    if (!(v >= 0.0 && v <= 1.0) || (i > 0 && !(v > coarse_grid[i - 1]))) {
      throw InputError("", 0, "coarse_grid", "factors must increase within [0, 1]", g6(v));
    }
  }
  if (!(tolerance > 0.0 && tolerance < 1.0)) throw InputError("", 0, "tolerance", "must lie in (0, 1)", g6(tolerance));
}

std::vector<CriticalRateSeries> expand_critical_rate(const std::vector<CompareCase>& cases,
                                                     const std::vector<RateTermMask>& masks) {
  std::vector<CriticalRateSeries> out;
  for (const CompareCase& c : cases) {
    for (RateTermMask m : masks) out.push_back({c, m});
  }
  return out;
}

std::vector<CriticalRateResult> run_critical_rate(const std::vector<CriticalRateSeries>& series,
                                                  const CriticalRateSpec& spec, unsigned threads,
                                                  const ProgressCallback& progress) {
  spec.validate();
  const std::size_t grid = spec.coarse_grid.size();
  // The bisection of a bracket of width w to the tolerance takes ceil(log2(w / tol)) runs at most: the
  // progress total counts the widest bracket for every series, and the count catches up at the end.
  double widest = 0.0;
  for (std::size_t i = 1; i < grid; ++i) widest = std::max(widest, spec.coarse_grid[i] - spec.coarse_grid[i - 1]);
  const std::size_t bisection_max =
      widest > spec.tolerance ? static_cast<std::size_t>(std::ceil(std::log2(widest / spec.tolerance))) : 0;
  const std::size_t total = series.size() * (grid + bisection_max);
  std::size_t done_grid = 0;

  // 1. The coarse grid of every series (all runs in parallel), on models loaded once.
  std::vector<CompareCase> cases;
  for (const CriticalRateSeries& s : series) {
    for (double eps : spec.coarse_grid) cases.push_back(at_factor(s, eps));
  }
  const ModelCache models = load_model_cache(cases);
  std::vector<CompareRow> rows(cases.size());
  parallel_for(
      cases.size(), threads, [&](std::size_t i) { rows[i] = run_compare_case(cases[i], models, 10, nullptr); },
      [&](std::size_t d, std::size_t) {
        done_grid = d;
        if (progress) progress(d, total);
      });

  std::vector<CriticalRateResult> results(series.size());
  for (std::size_t k = 0; k < series.size(); ++k) {
    CriticalRateResult& r = results[k];
    const CompareCase& b = series[k].base;
    r.scenario = b.scenario.name;
    r.lookup = b.scenario.lookup;
    r.plant = to_string(b.scenario.plant);
    r.moment = dynamics::to_string(b.scenario.moment);
    r.mask = to_string(series[k].mask);
    r.points.assign(rows.begin() + static_cast<long>(k * grid), rows.begin() + static_cast<long>((k + 1) * grid));
  }

  // 2. Per series, the first tracked-to-untracked bracket of the grid, bisected in order.
  std::size_t bisections_done = 0;
  std::mutex count_mutex;
  parallel_for(series.size(), threads, [&](std::size_t k) {
    CriticalRateResult& r = results[k];
    std::vector<bool> ok(grid);
    for (std::size_t i = 0; i < grid; ++i) ok[i] = tracked(r.points[i]);
    // Monotone: no tracked factor above an untracked one.
    std::size_t first_bad = grid;
    for (std::size_t i = 0; i < grid; ++i) {
      if (!ok[i]) {
        first_bad = i;
        break;
      }
    }
    std::string non_monotone;
    for (std::size_t i = first_bad; i < grid; ++i) {
      if (ok[i]) non_monotone += (non_monotone.empty() ? "" : ", ") + g6(spec.coarse_grid[i]);
    }
    r.monotone = non_monotone.empty();
    if (first_bad == grid) {
      r.critical = kNaN;
      r.last_tracked = spec.coarse_grid.back();
      r.status = "tracked at every factor";
    } else if (first_bad == 0) {
      r.critical = spec.coarse_grid.front();
      r.last_tracked = kNaN;
      r.status = "not tracked at eps = " + g6(spec.coarse_grid.front());
    } else {
      double lo = spec.coarse_grid[first_bad - 1], hi = spec.coarse_grid[first_bad];
      std::size_t runs = 0;
      while (hi - lo > spec.tolerance * (1.0 + kBracketSlack)) {
        const double mid = 0.5 * (lo + hi);
        r.points.push_back(run_compare_case(at_factor(series[k], mid), models, 10, nullptr));
        (tracked(r.points.back()) ? lo : hi) = mid;
        ++runs;
      }
      r.critical = hi;
      r.last_tracked = lo;
      r.status = "bracketed";
      std::lock_guard<std::mutex> lock(count_mutex);
      bisections_done += runs;
    }
    r.runs = r.points.size();
    if (!r.monotone) r.status += " (non-monotone on the coarse grid: tracked again at " + non_monotone + ")";
    if (progress) {
      std::lock_guard<std::mutex> lock(count_mutex);
      progress(std::min(total, done_grid + bisections_done), total);
    }
  });
  if (progress) progress(total, total);
  return results;
}

std::string critical_rate_csv(const std::vector<CriticalRateResult>& results) {
  std::ostringstream os;
  os << "scenario,lookup,plant,moment,mask,critical_factor,last_tracked_factor,monotone,runs,status\n";
  for (const CriticalRateResult& r : results) {
    std::string status = r.status;
    for (std::size_t p = status.find('"'); p != std::string::npos; p = status.find('"', p + 2)) status.insert(p, "\"");
    os << r.scenario << ',' << r.lookup << ',' << r.plant << ',' << r.moment << ',' << r.mask << ',' << g6(r.critical)
       << ',' << g6(r.last_tracked) << ',' << (r.monotone ? 1 : 0) << ',' << r.runs << ",\"" << status
       << "\"\n";
  }
  return os.str();
}

std::string critical_rate_points_csv(const std::vector<CriticalRateResult>& results) {
  std::vector<CompareRow> all;
  for (const CriticalRateResult& r : results) all.insert(all.end(), r.points.begin(), r.points.end());
  return comparison_csv(all);
}

std::string critical_rate_markdown(const std::vector<CriticalRateResult>& results) {
  std::ostringstream os;
  os << "| scenario | look-up | plant | moment | strips scaled | eps* | last tracked | runs | status |\n"
        "|---|---|---|---|---|---|---|---|---|\n";
  for (const CriticalRateResult& r : results) {
    os << "| " << r.scenario << " | " << r.lookup << " | " << r.plant << " | " << r.moment << " | " << r.mask << " | "
       << (std::isnan(r.critical) ? std::string("> 1") : g6(r.critical)) << " | "
       << (std::isnan(r.last_tracked) ? std::string("-") : g6(r.last_tracked)) << " | " << r.runs << " | "
       << r.status << " |\n";
  }
  return os.str();
}

std::vector<CriticalRateResult> read_critical_rate_csv(const std::string& path) {
  const io::CsvFile csv(path);
  const std::size_t scenario = csv.column("scenario"), lookup = csv.column("lookup"), plant = csv.column("plant"),
                    moment = csv.column("moment"), mask = csv.column("mask"), critical = csv.column("critical_factor"),
                    last = csv.column("last_tracked_factor"), monotone = csv.column("monotone"),
                    status = csv.column("status"), runs = csv.column("runs");
  std::vector<CriticalRateResult> out;
  auto number_or_nan = [&](std::size_t row, std::size_t col) {
    return csv.text(row, col).empty() ? kNaN : csv.number(row, col);
  };
  for (std::size_t i = 0; i < csv.size(); ++i) {
    CriticalRateResult r;
    r.scenario = csv.text(i, scenario);
    r.lookup = csv.text(i, lookup);
    r.plant = csv.text(i, plant);
    r.moment = csv.text(i, moment);
    r.mask = csv.text(i, mask);
    r.critical = number_or_nan(i, critical);
    r.last_tracked = number_or_nan(i, last);
    r.monotone = csv.number(i, monotone) != 0.0;
    r.status = csv.text(i, status);
    r.runs = static_cast<std::size_t>(csv.number(i, runs));
    out.push_back(std::move(r));
  }
  if (out.empty()) throw InputError(path, 0, "", "no series in the critical-factor file");
  return out;
}

}  // namespace aerobat::simulation
