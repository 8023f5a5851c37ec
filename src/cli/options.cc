#include "aerobat/cli/options.h"

#include <cmath>
#include <cstdlib>
#include <sstream>

#include "aerobat/error.h"
#include "aerobat/io/csv.h"
#include "aerobat/math/scalar.h"
#include "commands.h"

namespace aerobat::cli {

namespace {

double parse_number(const std::string& part, const std::string& option, const std::string& text,
                    const std::string& unit) {
  double value = 0.0;
  if (!io::parse_decimal(part, value)) {
    throw InputError("", 0, option, "expected decimal numbers in " + unit + " as start:stop:step", text);
  }
  if (!std::isfinite(value)) throw InputError("", 0, option, "values must be finite", text);
  return value;
}

}  // namespace

void check_numbers_strictly(const CLI::App& command) {
  for (const CLI::Option* option : command.get_options()) {
    const std::string type = option->get_type_name();
    const bool is_int = type.rfind("INT", 0) == 0, is_uint = type.rfind("UINT", 0) == 0;
    const bool is_float = type.rfind("FLOAT", 0) == 0;
    if (!is_int && !is_uint && !is_float) continue;
    for (const std::string& text : option->results()) {
      bool ok = false;
      if (is_int || is_uint) {
        const std::size_t digits = text.find_first_not_of(is_uint ? "+" : "+-") == 1 ? 1 : 0;
        ok = text.size() > digits && text.size() <= 18 &&
             text.find_first_not_of("0123456789", digits) == std::string::npos;
      } else {
        double value = 0.0;
        ok = io::parse_decimal(text, value, false);
      }
      if (!ok) {
        throw InputError("", 0, option->get_name(), is_float ? "expected a finite decimal number" :
                         is_uint ? "expected a whole number >= 0 in decimal digits" : "expected a whole number in decimal digits",
                         text.substr(0, 60));
      }
    }
  }
}

std::vector<double> NumberRange::values() const {
  std::vector<double> out;
  const long count = static_cast<long>(std::floor((stop - start) / step + 1e-9)) + 1;
  for (long i = 0; i < count; ++i) out.push_back(start + static_cast<double>(i) * step);
  return out;
}

std::vector<double> AlphaRange::angles_deg() const { return NumberRange{start_deg, stop_deg, step_deg}.values(); }

std::vector<double> AlphaRange::angles_rad() const {
  std::vector<double> out = angles_deg();
  for (double& a : out) a *= math::kPi / 180.0;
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
