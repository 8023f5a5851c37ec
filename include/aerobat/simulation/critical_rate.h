// The thesis's assumption, swept (sec. 2.2: "we will ignore the small effects of the vehicle's angular
// velocity on the aerodynamic forces"; sec. 2.5 builds the finite-section model "to validate this
// assumption"). A factor eps in [0, 1] multiplies the w x p term of the finite-section plant's strip
// velocities (in the propeller wash, out of it, or both); eps = 0 is the simple model's force law, eps = 1
// eq. 2.15 as written. The critical factor eps* of a scenario, look-up rule, plant and moment premise is
// where the simple-model controller's run stops being tracked (outcome.h): the assumption's cost, measured.
// docs/campaigns.md, "The critical rate factor".
#pragma once

#include <string>
#include <vector>

#include "aerobat/io/names.h"
#include "aerobat/simulation/compare.h"

namespace aerobat::simulation {

/// Which strips' w x p term the factor scales (the others keep factor 1).
enum class RateTermMask { kInWash, kOutOfWash, kBoth };
/// "in_wash", "out_of_wash", "both".
/// The masks' names: "in_wash", "out_of_wash", "both".
const io::NameTable<RateTermMask>& rate_term_mask_names();
const char* to_string(RateTermMask mask);
/// @throws InputError naming `field` and the value for an unknown name.
RateTermMask parse_rate_term_mask(const std::string& name, const std::string& field);

struct CriticalRateSpec {
  /// The coarse grid, increasing from 0 to 1: every point is flown, so a non-monotone outcome is seen.
  std::vector<double> coarse_grid{0.0, 0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 0.8, 0.9, 1.0};
  /// Bisection of the first tracked-to-untracked bracket stops when it is at most this wide.
  double tolerance = 0.01;
  /// @throws InputError if the grid is not increasing within [0, 1] with >= 2 points, or the tolerance
  ///         is not in (0, 1).
  void validate() const;
};

/// One series: a comparison case (its own rate factors are replaced) and the strips its factor scales.
struct CriticalRateSeries {
  CompareCase base;
  RateTermMask mask = RateTermMask::kBoth;
};

/// What the search found for one series.
struct CriticalRateResult {
  std::string scenario, lookup, plant, moment, mask;
  /// Every run: the coarse grid in order, then the bisection's points in the order they were flown.
  std::vector<CompareRow> points;
  std::size_t runs = 0;  ///< points.size() when flown; read back from critical.csv otherwise
  /// The smallest factor found untracked: the upper end of the final bracket; 0 when eps = 0 is not
  /// tracked; NaN when every factor up to 1 is tracked.
  double critical = 0.0;
  double last_tracked = 0.0;  ///< lower end of the final bracket (NaN when eps = 0 is not tracked)
  /// On the coarse grid, the tracked factors are exactly those below one value (no untracked factor
  /// below a tracked one).
  bool monotone = true;
  /// "bracketed", "tracked at every factor", "not tracked at eps = 0"; with " (non-monotone on the coarse
  /// grid: ...)" appended when monotone is false.
  std::string status;
};

/// Every (case, mask) series of the cases, in case order then mask order.
std::vector<CriticalRateSeries> expand_critical_rate(const std::vector<CompareCase>& cases,
                                                     const std::vector<RateTermMask>& masks);

/// Flies the coarse grid of every series (all runs in parallel), then bisects each series' first
/// tracked-to-untracked bracket to the tolerance (series in parallel, each bisection in order). Results
/// are in series order and do not depend on the thread count.
/// @throws InputError as run_comparison does.
std::vector<CriticalRateResult> run_critical_rate(const std::vector<CriticalRateSeries>& series,
                                                  const CriticalRateSpec& spec, unsigned threads,
                                                  const ProgressCallback& progress = {});

/// One row per series: scenario, lookup, plant, moment, mask, critical_factor, last_tracked_factor,
/// monotone, runs, status. Empty cells for NaN.
std::string critical_rate_csv(const std::vector<CriticalRateResult>& results);
/// Every run of every series, in comparison_csv's format.
std::string critical_rate_points_csv(const std::vector<CriticalRateResult>& results);
/// The summary as a Markdown table.
std::string critical_rate_markdown(const std::vector<CriticalRateResult>& results);

/// The rows of a critical.csv (the report reads them back); `points` stays empty.
/// @throws InputError naming the file, line and column for a missing column or a bad cell.
std::vector<CriticalRateResult> read_critical_rate_csv(const std::string& path);

}  // namespace aerobat::simulation
