// `aerobat balance`: mass, CG, inertia, MAC, neutral point, static margin and trim moments of a planform
// on its own finite-section model (docs/cli.md, docs/flight-models.md "Balance").
#include <cmath>
#include <cstdio>
#include <sstream>

#include "aerobat/aero/coefficients.h"
#include "aerobat/dynamics/balance.h"
#include "aerobat/error.h"
#include "aerobat/aero/coefficients_file.h"
#include "aerobat/io/files.h"
#include "aerobat/math/scalar.h"
#include "aerobat/report/balance_section.h"
#include "cli/commands.h"

namespace aerobat::cli {

namespace {

std::string number(double v) {
  char buffer[40];
  std::snprintf(buffer, sizeof buffer, "%.6g", v + 0.0);  // + 0.0: no "-0"
  return buffer;
}

bool ends_with(const std::string& s, const std::string& tail) {
  return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

std::string text_summary(const dynamics::BalanceReport& b, const std::string& source) {
  std::ostringstream os;
  const Eigen::Vector3d& cg = b.mass.cg_B_m;
  const Eigen::Matrix3d& J = b.mass.inertia_B_kg_m2;
  os << b.aircraft << ": balance (coefficients " << source << ")\n";
  if (b.study) os << "  ** " << b.study_label << " **\n";
  os << "  mass " << number(b.mass.mass_kg) << " kg"
     << (b.components.empty() ? " (totals from the file)" : " from " + std::to_string(b.components.size()) + " components")
     << "\n";
  os << "  CG in B [m]: x " << number(cg.x()) << ", y " << number(cg.y()) << ", z " << number(cg.z())
     << (b.study ? " (x moved by the study)" : "") << "\n";
  os << "  inertia about the CG, B axes [kg m^2]: xx " << number(J(0, 0)) << ", yy " << number(J(1, 1)) << ", zz "
     << number(J(2, 2)) << ", xy " << number(J(0, 1)) << ", xz " << number(J(0, 2)) << ", yz " << number(J(1, 2)) << "\n";
  for (const geometry::MassComponent& c : b.components) {
    os << "    " << c.name << " (" << geometry::to_string(c.kind) << "): " << number(c.mass_kg) << " kg at ["
       << number(c.cg_B_m.x()) << ", " << number(c.cg_B_m.y()) << ", " << number(c.cg_B_m.z()) << "] m; "
       << c.description << "\n";
  }
  os << "  MAC of surface '" << b.mac.surface << "' (largest horizontal surface): " << number(b.mac.mac_m)
     << " m, leading edge at x " << number(b.mac.x_le_m) << " m\n";
  os << "  CG at " << number(100.0 * b.cg_mac_fraction) << " % MAC\n";
  os << "  neutral point (finite-section model, power off): x " << number(b.neutral_point.x_B_m) << " m = "
     << number(100.0 * b.np_mac_fraction) << " % MAC\n";
  os << "  static margin: " << number(100.0 * b.static_margin_mac) << " % MAC";
  if (b.static_margin_mac < 0.0 || b.static_margin_mac > 0.25) os << " (outside 0-25 % MAC)";
  os << "\n";
  os << "  with the wake of the level trim at " << number(b.speed_mps) << " m/s: neutral point x "
     << number(b.neutral_point_powered.x_B_m) << " m, static margin "
     << number(100.0 * (cg.x() - b.neutral_point_powered.x_B_m) / b.mac.mac_m) << " % MAC\n";
  os << "  trims (" << b.trim_conditions << "):\n";
  for (const dynamics::TrimPoint& t : b.trims) {
    os << "    " << number(t.speed_mps) << " m/s: ";
    if (!t.found) {
      os << t.note << "\n";
      continue;
    }
    os << "alpha " << number(t.alpha_rad * 180.0 / math::kPi) << " deg, thrust " << number(t.thrust_N)
       << " N, pitch moment required " << number(t.moment_required_B_Nm.y()) << " N m"
       << (t.feasible ? "" : " (" + t.note + ")") << "\n";
  }
  return os.str();
}

std::string csv_text(const std::vector<report::BalanceQuantity>& quantities) {
  std::ostringstream os;
  os << "quantity,value\n";
  for (const auto& q : quantities) os << q.name << ',' << report::format_number(q.value) << '\n';
  return os.str();
}

std::string yaml_text(const dynamics::BalanceReport& b, const std::vector<report::BalanceQuantity>& quantities) {
  std::ostringstream os;
  os << "# aerobat balance (docs/cli.md)\naircraft: \"" << b.aircraft << "\"\n";
  os << "study: " << (b.study ? "\"" + b.study_label + "\"" : std::string("none")) << "\n";
  for (const auto& q : quantities) {
    os << q.name << ": " << (std::isfinite(q.value) ? report::format_number(q.value) : std::string(".nan"));
    if (!q.meaning.empty()) os << "  # " << q.meaning;
    os << "\n";
  }
  if (!b.components.empty()) {
    os << "components:\n";
    for (const geometry::MassComponent& c : b.components) {
      os << "  - {name: \"" << c.name << "\", type: " << geometry::to_string(c.kind)
         << ", mass_kg: " << report::format_number(c.mass_kg) << ", cg_m: [" << report::format_number(c.cg_B_m.x())
         << ", " << report::format_number(c.cg_B_m.y()) << ", " << report::format_number(c.cg_B_m.z()) << "]}\n";
    }
  }
  return os.str();
}

}  // namespace

CLI::App* add_balance_command(CLI::App& app, BalanceArgs& a) {
  CLI::App* cmd = app.add_subcommand(
      "balance", "mass, CG, inertia, MAC, neutral point, static margin and trim moments on the finite-section model");
  cmd->add_option("planform", a.planform, "planform file (YAML, docs/planform-format.md)")->required();
  cmd->add_option("--coefficients", a.coefficients,
                  "coefficients file from 'aerobat fit' (default: fit the planform in memory)");
  cmd->add_option("--speed-mps", a.speed_mps, "level-flight speed of the powered neutral point [m/s]")
      ->check(CLI::Range(0.1, 200.0))
      ->capture_default_str();
  cmd->add_option("-o,--output", a.output, "also write the quantities to this file: .csv (quantity,value) or .yaml");
  return cmd;
}

int run_balance(const BalanceArgs& a, std::ostream& out, std::ostream& err) {
  (void)err;
  if (!a.output.empty() && !ends_with(a.output, ".csv") && !ends_with(a.output, ".yaml")) {
    throw InputError("", 0, "--output", "must end in .csv or .yaml", a.output);
  }
  const geometry::Planform planform = geometry::load_planform(a.planform);
  aero::AerodynamicConstants constants;
  std::string source;
  if (a.coefficients.empty()) {
    constants = aero::compute_constants(planform);
    source = "fitted in memory";
  } else {
    constants = aero::load_coefficients(a.coefficients);
    aero::check_coefficients_match(constants, planform, a.coefficients);
    source = a.coefficients;
  }
  const dynamics::BalanceReport balance = dynamics::compute_balance(planform, constants, a.speed_mps);
  const std::vector<report::BalanceQuantity> quantities = report::balance_quantities(balance);
  out << text_summary(balance, source);
  if (!a.output.empty()) {
    io::write_file_atomically(a.output, ends_with(a.output, ".csv") ? csv_text(quantities) : yaml_text(balance, quantities));
    out << "wrote " << a.output << "\n";
  }
  return 0;
}

}  // namespace aerobat::cli
