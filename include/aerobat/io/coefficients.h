// The coefficients file that `aerobat fit` writes and the flight models read (docs/coefficients-format.md).
#pragma once

#include <string>
#include <vector>

#include "aerobat/aero/fit.h"
#include "aerobat/geometry/planform.h"

namespace aerobat::io {

/// What produced the coefficients, recorded in the file.
struct FitProvenance {
  std::string solver;          ///< "newton" or "thesis"
  int stations = 0;
  std::string section_law;
  double alpha_start_deg = 0.0, alpha_stop_deg = 0.0, alpha_step_deg = 0.0;
};

/// YAML text of the coefficients file.
std::string coefficients_yaml(const geometry::Planform& planform, const std::vector<aero::PlateCoefficients>& plates,
                              const FitProvenance& provenance);

}  // namespace aerobat::io
