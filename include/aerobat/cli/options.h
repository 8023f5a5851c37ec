// Command-line values parsed into plain structs, testable from strings.
#pragma once

#include <string>
#include <vector>

namespace aerobat::cli {

/// A range of values "start:stop:step" (stop included) or one value "a", in the option's unit.
struct NumberRange {
  double start = 0.0, stop = 0.0, step = 1.0;
  std::vector<double> values() const;
};

/// @throws aerobat::InputError naming `option` and the text for malformed numbers, NaN/inf, step <= 0,
///         start > stop, values outside [min, max] (`unit` is used in that message), or > 100000 values.
NumberRange parse_range(const std::string& text, const std::string& option, double min, double max,
                        const std::string& unit);

/// An angle range in degrees, "start:stop:step" (stop included) or one angle "a".
struct AlphaRange {
  double start_deg = 0.0, stop_deg = 90.0, step_deg = 1.0;
  std::vector<double> angles_rad() const;
  std::vector<double> angles_deg() const;
};

/// @throws aerobat::InputError naming `option` and the text for malformed numbers, NaN/inf, step <= 0,
///         start > stop, angles outside [-90, 90] deg, or more than 100000 angles.
AlphaRange parse_alpha_range(const std::string& text, const std::string& option = "--alpha");

}  // namespace aerobat::cli
