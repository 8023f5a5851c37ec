#include "aerobat/cli/options.h"

#include <cmath>
#include <cstdlib>
#include <sstream>

#include "aerobat/error.h"

namespace aerobat::cli {

namespace {

constexpr double kPi = 3.14159265358979323846;

double parse_number(const std::string& part, const std::string& option, const std::string& text,
                    const std::string& unit) {
  char* end = nullptr;
  const double value = std::strtod(part.c_str(), &end);
  if (part.empty() || end != part.c_str() + part.size()) {
    throw InputError("", 0, option, "expected numbers in " + unit + " as start:stop:step", text);
  }
  if (!std::isfinite(value)) throw InputError("", 0, option, "values must be finite", text);
  return value;
}

}  // namespace

std::vector<double> NumberRange::values() const {
  std::vector<double> out;
  const long count = static_cast<long>(std::floor((stop - start) / step + 1e-9)) + 1;
  for (long i = 0; i < count; ++i) out.push_back(start + static_cast<double>(i) * step);
  return out;
}

std::vector<double> AlphaRange::angles_deg() const { return NumberRange{start_deg, stop_deg, step_deg}.values(); }

std::vector<double> AlphaRange::angles_rad() const {
  std::vector<double> out = angles_deg();
  for (double& a : out) a *= kPi / 180.0;
  return out;
}

NumberRange parse_range(const std::string& text, const std::string& option, double min, double max,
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
    range.start = range.stop = parse_number(parts[0], option, text, unit);
  } else if (parts.size() == 3) {
    range.start = parse_number(parts[0], option, text, unit);
    range.stop = parse_number(parts[1], option, text, unit);
    range.step = parse_number(parts[2], option, text, unit);
  } else {
    throw InputError("", 0, option, "expected start:stop:step in " + unit + ", or one value", text);
  }
  if (!(range.step > 0.0)) throw InputError("", 0, option, "step must be > 0", text);
  if (!(range.start <= range.stop)) throw InputError("", 0, option, "start must be <= stop", text);
  if (!(range.start >= min && range.stop <= max)) {
    std::ostringstream bounds;
    bounds << "values must lie in [" << min << ", " << max << "] " << unit;
    throw InputError("", 0, option, bounds.str(), text);
  }
  if ((range.stop - range.start) / range.step > 1e5) throw InputError("", 0, option, "more than 100000 values", text);
  return range;
}

AlphaRange parse_alpha_range(const std::string& text, const std::string& option) {
  const NumberRange r = parse_range(text, option, -90.0, 90.0, "deg");
  return AlphaRange{r.start, r.stop, r.step};
}

}  // namespace aerobat::cli
