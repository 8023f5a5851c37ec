// The report's answers to the thesis's two open questions (sec. 8.2; project issue 17, docs/report.md,
// "The thesis's open questions"):
//  1. other look-up rules: the hover angular acceleration, peak moment and tracking error of every
//     look-up rule flown on the same trajectories;
//  2. back-stepping against a gain-scheduled LQR, both tuned alike: RMS error, peak moment, Monte Carlo
//     success and its domain-of-attraction bins, on the plants the runs were flown on.
// Read from one directory the pipeline fills (layout in docs/report.md): lookups/metrics.csv (an
// `aerobat compare` over the rules), controllers/<law>/metrics.csv (one compare per controller, flown
// with its tuned gains) and montecarlo/<law>.csv (one runs file per controller).
#pragma once

#include <string>
#include <vector>

#include "aerobat/report/closed_loop_sections.h"
#include "aerobat/report/report_writer.h"
#include "aerobat/simulation/compare.h"

namespace aerobat::report {

struct AnswersResults {
  std::vector<simulation::CompareRow> lookups;      ///< lookups/metrics.csv
  std::vector<simulation::CompareRow> controllers;  ///< every controllers/<law>/metrics.csv, laws in name order
  std::vector<CampaignResults> campaigns;           ///< montecarlo/<law>.csv, in name order
  bool empty() const { return lookups.empty() && controllers.empty() && campaigns.empty(); }
};

/// Reads the answers directory ("" = none: empty results). Each of its three parts may be missing,
/// and that part of the section is left out; a part that is there must be whole.
/// @throws InputError if `dir` is given but is not a directory or holds none of the parts, or if a
///         file in it is malformed (read_comparison_csv, read_runs_file), or if a controllers/<law>
///         folder's rows were flown by another law than the folder names.
AnswersResults read_answers(const std::string& dir);

/// The section (tables, their CSV data, and sentences whose every number is computed from the rows).
/// Writes nothing when `results` is empty.
void add_answers_section(const AnswersResults& results, ReportWriter& writer);

}  // namespace aerobat::report
