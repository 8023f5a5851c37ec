#include "aerobat/cli/options.h"

#include <cmath>
#include <cstdlib>

#include "aerobat/error.h"

namespace aerobat::cli {

namespace {

constexpr double kPi = 3.14159265358979323846;

double parse_number(const std::string& part, const std::string& option, const std::string& text) {
  char* end = nullptr;
  const double value = std::strtod(part.c_str(), &end);
  if (part.empty() || end != part.c_str() + part.size()) {
    throw InputError("", 0, option, "expected numbers in degrees as start:stop:step", text);
  }
  if (!std::isfinite(value)) throw InputError("", 0, option, "angles must be finite", text);
  return value;
}

}  // namespace

std::vector<double> AlphaRange::angles_deg() const {
  std::vector<double> out;
  const long count = static_cast<long>(std::floor((stop_deg - start_deg) / step_deg + 1e-9)) + 1;
  for (long i = 0; i < count; ++i) out.push_back(start_deg + static_cast<double>(i) * step_deg);
  return out;
}

std::vector<double> AlphaRange::angles_rad() const {
  std::vector<double> out = angles_deg();
  for (double& a : out) a *= kPi / 180.0;
  return out;
}

AlphaRange parse_alpha_range(const std::string& text, const std::string& option) {
  std::vector<std::string> parts;
  std::size_t begin = 0;
  while (true) {
    const std::size_t colon = text.find(':', begin);
    parts.push_back(text.substr(begin, colon == std::string::npos ? std::string::npos : colon - begin));
    if (colon == std::string::npos) break;
    begin = colon + 1;
  }
  AlphaRange range;
  if (parts.size() == 1) {
    range.start_deg = range.stop_deg = parse_number(parts[0], option, text);
    range.step_deg = 1.0;
  } else if (parts.size() == 3) {
    range.start_deg = parse_number(parts[0], option, text);
    range.stop_deg = parse_number(parts[1], option, text);
    range.step_deg = parse_number(parts[2], option, text);
  } else {
    throw InputError("", 0, option, "expected start:stop:step in degrees, or one angle", text);
  }
  if (!(range.step_deg > 0.0)) throw InputError("", 0, option, "step must be > 0", text);
  if (!(range.start_deg <= range.stop_deg)) throw InputError("", 0, option, "start must be <= stop", text);
  if (!(range.start_deg >= -90.0 && range.stop_deg <= 90.0)) {
    throw InputError("", 0, option, "angles of attack must lie in [-90, 90] deg", text);
  }
  if ((range.stop_deg - range.start_deg) / range.step_deg > 1e5) {
    throw InputError("", 0, option, "more than 100000 angles", text);
  }
  return range;
}

}  // namespace aerobat::cli
