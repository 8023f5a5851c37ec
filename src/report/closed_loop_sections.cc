// Initial stub of the closed-loop sections: replaced by the real sections (trajectories, hover angular
// acceleration, error histories, fidelity table, Monte Carlo) that read `aerobat compare` and
// `aerobat montecarlo` output.
#include "aerobat/report/closed_loop_sections.h"

namespace aerobat::report {

void add_closed_loop_sections(const ClosedLoopInputs& inputs, ReportWriter& writer) {
  if (inputs.compare_dir.empty() && inputs.montecarlo_dir.empty()) return;
  writer.heading(2, "Closed loop");
  writer.paragraph("The closed-loop sections (trajectories, hover angular acceleration, error histories, fidelity "
                   "table, Monte Carlo) are not written yet.");
}

}  // namespace aerobat::report
