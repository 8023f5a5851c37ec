// The command line's strict reading of numbers (docs/cli.md), and its numbers in the user's units.
#include <cstdio>
#include <string>

#include "aerobat/error.h"
#include "aerobat/io/csv.h"
#include "aerobat/math/scalar.h"
#include "cli/commands.h"

namespace aerobat::cli {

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

namespace {

std::string shown(double value) {
  char text[32];
  std::snprintf(text, sizeof text, "%g", value);
  return text;
}

}  // namespace

CLI::Option* add_degrees(CLI::App& cmd, const std::string& name, double& field_rad, const std::string& help) {
  return cmd
      .add_option_function<double>(name, [&field_rad](double deg) { field_rad = deg * math::kRadiansPerDegree; }, help)
      ->default_str(shown(field_rad * math::kDegreesPerRadian));
}

CLI::Option* add_percent(CLI::App& cmd, const std::string& name, double& field_fraction, const std::string& help) {
  return cmd.add_option_function<double>(name, [&field_fraction](double percent) { field_fraction = percent / 100.0; }, help)
      ->default_str(shown(field_fraction * 100.0));
}

}  // namespace aerobat::cli
