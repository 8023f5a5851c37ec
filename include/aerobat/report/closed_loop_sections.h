// The closed-loop sections of `aerobat report` (docs/report.md): 3-D trajectories against the reference
// (thesis figs. 5-4, 6-2), angular acceleration in hover for both look-up rules (fig. 5-6), error
// histories, the fidelity table and the Monte Carlo results. They read the output directory of
// `aerobat compare` and a directory of `aerobat montecarlo` runs files; the aerodynamic sections are in
// aero_sections.h.
#pragma once

#include <string>
#include <vector>

#include "aerobat/report/report_writer.h"
#include "aerobat/simulation/compare.h"
#include "aerobat/simulation/monte_carlo.h"

namespace aerobat::report {

/// Where the closed-loop results are. An empty string means "not given": that section is left out.
struct ClosedLoopInputs {
  std::string compare_dir;     ///< output directory of `aerobat compare` ("" = none)
  std::string montecarlo_dir;  ///< a directory of `aerobat montecarlo` runs files (*.csv), one campaign each ("" = none)
  std::string planform_path;   ///< the planform, for the browser replays of the comparison's logs ("" = no replays)
};

/// One Monte Carlo campaign, read back from its runs file.
struct CampaignResults {
  std::string name;  ///< the runs file's stem, e.g. "robustness"
  std::string scenario;
  simulation::RunsFile file;
  simulation::MonteCarloSpec spec;
  simulation::MonteCarloSummary summary;
};

/// Everything the closed-loop sections show, read once before any section is written.
struct ClosedLoopResults {
  std::vector<simulation::CompareRow> comparison;  ///< empty without a compare directory
  std::string logs_dir;                            ///< the comparison's logs/ ("" = run with --no-logs)
  std::vector<CampaignResults> campaigns;          ///< in file-name order
  std::string planform_path;
  bool empty() const { return comparison.empty() && campaigns.empty(); }
};

/// Reads the comparison's metrics.csv (and finds its logs/) and every runs file of the Monte Carlo
/// directory.
/// @throws aerobat::InputError if a given directory or a file expected in it is missing or malformed, if
///         the Monte Carlo directory holds no runs file, or if a runs file is one shard of a campaign
ClosedLoopResults read_closed_loop_results(const ClosedLoopInputs& inputs);

/// A short headline of the closed-loop results (per plant and look-up rule: the nominal runs flown with
/// their RMS errors, when the others diverged; each Monte Carlo campaign's success rate), for the top
/// of the report. Writes nothing when `results` is empty.
void add_closed_loop_summary(const ClosedLoopResults& results, ReportWriter& writer);

/// Adds the closed-loop sections (figures, tables, their CSV data, the replays). The log-based figures
/// read the comparison's logs. Writes nothing when `results` is empty.
/// @throws aerobat::InputError if a log the figures need is missing or malformed
void add_closed_loop_sections(const ClosedLoopResults& results, ReportWriter& writer);

}  // namespace aerobat::report
