// Ranges of values written "start:stop:step" (stop included) or as one value: the command line's
// --alpha, --speed, ... and the Python module's alpha_deg strings read them with the same rules
// (docs/cli.md, "Ranges").
#pragma once

#include <string>
#include <vector>

namespace aerobat::io {

/// A range of values "start:stop:step" (stop included) or one value "a", in the option's unit.
struct NumberRange {
  double start = 0.0, stop = 0.0, step = 1.0;
  std::vector<double> values() const;
};

/// The most values a range may hold: more is a typo (a step in the wrong unit), not a sweep.
constexpr double kMaxRangeValues = 1e5;

/// @throws aerobat::InputError naming `field` and the text for malformed numbers, NaN/inf, step <= 0,
///         start > stop, values outside [min, max] (`unit` is used in that message), or more than
///         kMaxRangeValues values.
NumberRange parse_range(const std::string& text, const std::string& field, double min, double max,
                        const std::string& unit);

/// An angle range in degrees, "start:stop:step" (stop included) or one angle "a".
struct AlphaRange {
  double start_deg = 0.0, stop_deg = 90.0, step_deg = 1.0;
  std::vector<double> angles_rad() const;
  std::vector<double> angles_deg() const;
};

/// @throws aerobat::InputError naming `field` and the text for malformed numbers, NaN/inf, step <= 0,
///         start > stop, angles outside [-90, 90] deg, or more than kMaxRangeValues angles.
AlphaRange parse_alpha_range(const std::string& text, const std::string& field = "--alpha");

}  // namespace aerobat::io
