// The ranges "start:stop:step" (range.h).
#include "aerobat/io/range.h"

#include <cmath>
#include <sstream>

#include "aerobat/error.h"
#include "aerobat/io/csv.h"
#include "aerobat/math/scalar.h"

namespace aerobat::io {

namespace {

/// The fraction of a step by which stop may fall short of start + k step and still be the k-th value:
/// 0:0.3:0.1 has four values although (0.3 - 0) / 0.1 = 2.9999999999999996.
constexpr double kStepCountSlack = 1e-9;


double parse_number(const std::string& part, const std::string& field, const std::string& text,
                    const std::string& unit) {
  double value = 0.0;
  if (!parse_decimal(part, value)) {
    throw InputError("", 0, field, "expected decimal numbers in " + unit + " as start:stop:step", text);
  }
  if (!std::isfinite(value)) throw InputError("", 0, field, "values must be finite", text);
  return value;
}

}  // namespace

std::vector<double> NumberRange::values() const {
  std::vector<double> out;
  const long count = static_cast<long>(std::floor((stop - start) / step + kStepCountSlack)) + 1;
  for (long i = 0; i < count; ++i) out.push_back(start + static_cast<double>(i) * step);
  return out;
}

std::vector<double> AlphaRange::angles_deg() const { return NumberRange{start_deg, stop_deg, step_deg}.values(); }

std::vector<double> AlphaRange::angles_rad() const {
  std::vector<double> out = angles_deg();
  for (double& a : out) a *= math::kPi / 180.0;
  return out;
}

NumberRange parse_range(const std::string& text, const std::string& field, double min, double max,
                        const std::string& unit) {
  std::vector<std::string> parts;
  std::size_t begin = 0;
  while (true) {
    const std::size_t colon = text.find(':', begin);
    parts.push_back(text.substr(begin, colon == std::string::npos ? std::string::npos : colon - begin));
    if (colon == std::string::npos) break;
    begin = colon + 1;
  }
  NumberRange range;
  if (parts.size() == 1) {
    range.start = range.stop = parse_number(parts[0], field, text, unit);
  } else if (parts.size() == 3) {
    range.start = parse_number(parts[0], field, text, unit);
    range.stop = parse_number(parts[1], field, text, unit);
    range.step = parse_number(parts[2], field, text, unit);
  } else {
    throw InputError("", 0, field, "expected start:stop:step in " + unit + ", or one value", text);
  }
  if (!(range.step > 0.0)) throw InputError("", 0, field, "step must be > 0", text);
  if (!(range.start <= range.stop)) throw InputError("", 0, field, "start must be <= stop", text);
  if (!(range.start >= min && range.stop <= max)) {
    std::ostringstream bounds;
    bounds << "values must lie in [" << min << ", " << max << "] " << unit;
    throw InputError("", 0, field, bounds.str(), text);
  }
  if ((range.stop - range.start) / range.step > kMaxRangeValues) {
    throw InputError("", 0, field, "more than 100000 values", text);
  }
  return range;
}

AlphaRange parse_alpha_range(const std::string& text, const std::string& field) {
  const NumberRange r = parse_range(text, field, -90.0, 90.0, "deg");
  return AlphaRange{r.start, r.stop, r.step};
}

}  // namespace aerobat::io
