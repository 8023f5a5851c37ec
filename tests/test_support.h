// Helpers shared by the tests: where the shipped files are, and small planforms built in code.
#pragma once

#include <string>

#include "aerobat/geometry/planform.h"

namespace aerobat::testing {

inline std::string source_path(const std::string& relative) { return std::string(AEROBAT_SOURCE_DIR) + "/" + relative; }

inline geometry::Planform shipped_planform(const std::string& name) {
  return geometry::load_planform(source_path("planforms/" + name + ".yaml"));
}

constexpr double kPi = 3.14159265358979323846;
inline double deg(double degrees) { return degrees * kPi / 180.0; }

}  // namespace aerobat::testing
