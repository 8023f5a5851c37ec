// The closed-loop sections of `aerobat report` (docs/report.md): 3-D trajectories against the reference
// (thesis figs. 5-4, 6-2), angular acceleration in hover for both look-up rules (fig. 5-6), error
// histories, the fidelity table and the Monte Carlo results. They read the output directories of
// `aerobat compare` and `aerobat montecarlo`; the aerodynamic sections are in aero_sections.h.
#pragma once

#include <string>

#include "aerobat/report/report_writer.h"

namespace aerobat::report {

/// Where the closed-loop results are. An empty string means "not given": that section is left out.
struct ClosedLoopInputs {
  std::string compare_dir;     ///< output directory of `aerobat compare` ("" = none)
  std::string montecarlo_dir;  ///< a directory of `aerobat montecarlo` runs files (*.csv), one campaign each ("" = none)
  std::string planform_path;   ///< the planform, for the browser replays of the comparison's logs ("" = no replays)
};

/// A short headline of the closed-loop results (per plant: runs flown, their RMS errors, when the
/// others diverged; each Monte Carlo campaign's success rate), for the top of the report.
void add_closed_loop_summary(const ClosedLoopInputs& inputs, ReportWriter& writer);

/// Adds the closed-loop sections for the inputs given to `writer` (figures, tables, their CSV data).
/// Does nothing when both directories are empty strings.
/// @throws aerobat::InputError if a given directory or a file expected in it is missing or malformed
void add_closed_loop_sections(const ClosedLoopInputs& inputs, ReportWriter& writer);

}  // namespace aerobat::report
