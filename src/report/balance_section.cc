// The balance section of `aerobat report` (docs/report.md, "Balance").
#include "aerobat/report/balance_section.h"
#include "aerobat/math/scalar.h"

#include <cmath>
#include <limits>

namespace aerobat::report {
namespace {

std::string speed_text(double v) { return format_number(v); }

}  // namespace

std::vector<BalanceQuantity> balance_quantities(const dynamics::BalanceReport& b) {
  std::vector<BalanceQuantity> q;
  const Eigen::Vector3d& cg = b.mass.cg_B_m;
  const Eigen::Matrix3d& J = b.mass.inertia_B_kg_m2;
  q.push_back({"mass_kg", b.mass.mass_kg, "total mass"});
  q.push_back({"cg_x_m", cg.x(), b.study ? "CG x in B (moved by the study)" : "CG x in B from the reference point"});
  q.push_back({"cg_y_m", cg.y(), "CG y in B (starboard)"});
  q.push_back({"cg_z_m", cg.z(), "CG z in B (down)"});
  q.push_back({"Ixx_kg_m2", J(0, 0), "inertia about the CG, B axes"});
  q.push_back({"Iyy_kg_m2", J(1, 1), ""});
  q.push_back({"Izz_kg_m2", J(2, 2), ""});
  q.push_back({"Ixy_kg_m2", J(0, 1), "tensor entry -sum m x y"});
  q.push_back({"Ixz_kg_m2", J(0, 2), "tensor entry -sum m x z"});
  q.push_back({"Iyz_kg_m2", J(1, 2), "tensor entry -sum m y z"});
  q.push_back({"mac_m", b.mac.mac_m, "mean aerodynamic chord of surface " + b.mac.surface});
  q.push_back({"x_le_mac_m", b.mac.x_le_m, "leading edge of the MAC in B"});
  q.push_back({"cg_mac_percent", 100.0 * b.cg_mac_fraction, "CG behind the MAC's leading edge"});
  q.push_back({"x_np_m", b.neutral_point.x_B_m, "neutral point (power off) in B"});
  q.push_back({"np_mac_percent", 100.0 * b.np_mac_fraction, "neutral point behind the MAC's leading edge"});
  q.push_back({"static_margin_mac_percent", 100.0 * b.static_margin_mac, "(x_cg - x_np) / MAC, power off"});
  const double powered_margin = (cg.x() - b.neutral_point_powered.x_B_m) / b.mac.mac_m;
  q.push_back({"x_np_powered_m", b.neutral_point_powered.x_B_m,
               "neutral point with the wake of the trim at " + speed_text(b.speed_mps) + " m/s"});
  q.push_back({"static_margin_powered_mac_percent", 100.0 * powered_margin, "the same, powered"});
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (const dynamics::TrimPoint& t : b.trims) {
    const std::string at = "_at_" + speed_text(t.speed_mps) + "_mps";
    const std::string what = t.speed_mps > 0.0 ? "level flight at " + speed_text(t.speed_mps) + " m/s" : "hover";
    q.push_back({"trim_alpha_deg" + at, t.found ? t.alpha_rad * math::kDegreesPerRadian : nan, what + ": angle of attack"});
    q.push_back({"trim_thrust_N" + at, t.found ? t.thrust_N : nan, what + ": thrust"});
    q.push_back({"trim_My_required_Nm" + at, t.found ? t.moment_required_B_Nm.y() : nan,
                 what + ": pitch moment the actuator must supply (> 0 nose up)"});
  }
  return q;
}

void add_balance_section(const std::vector<BalanceEntry>& entries, ReportWriter& writer) {
  if (entries.empty()) return;
  writer.heading(2, "Balance");
  std::string conditions =
      "Mass properties as each planform gives them (totals, or computed from its components), the mean aerodynamic "
      "chord of the horizontal plate's largest surface, and the neutral point of the plant's own finite-section "
      "model: the CG x at which dM_y/da = 0, from central differences of the model's moment and normal force and the "
      "exact shift of the moment reference (docs/flight-models.md, \"Balance\"). Power off: no propeller wake, where "
      "the point depends on neither speed nor angle; powered: with the wake of the level trim at the stated speed. "
      "The trim moments are the pitch moment the ideal actuator must supply in each trim.";
  for (const BalanceEntry& e : entries) {
    conditions += "\n\n- `" + e.planform_path + "`: " + e.balance.aircraft + "; trims: " + e.balance.trim_conditions +
                  "; neutral point at " + speed_text(e.balance.speed_mps) + " m/s" +
                  (e.balance.study ? "; **" + e.balance.study_label + "**" : "") +
                  (e.balance.components.empty() ? "; mass properties given as totals" : "; mass properties from " +
                   std::to_string(e.balance.components.size()) + " components");
  }
  writer.paragraph(conditions);

  std::vector<std::string> columns{"quantity"};
  for (std::size_t i = 0; i < entries.size(); ++i) columns.push_back("planform_" + std::to_string(i + 1));
  TableSpec table;
  table.stem = "balance";
  table.title = "Balance of each planform";
  table.caption = "Columns in the order of the list above. Lengths in m in B (x forward, z down) from the reference "
                  "point; percentages of the MAC; moments in N m, > 0 nose up.";
  table.data = CsvTable(columns);
  std::vector<std::vector<BalanceQuantity>> all;
  for (const BalanceEntry& e : entries) all.push_back(balance_quantities(e.balance));
  for (std::size_t row = 0; row < all.front().size(); ++row) {
    std::vector<Cell> cells{all.front()[row].name};
    for (const auto& q : all) cells.emplace_back(q[row].value);
    table.data.add_row(cells);
  }
  writer.table(table);

  for (std::size_t i = 0; i < entries.size(); ++i) {
    const dynamics::BalanceReport& b = entries[i].balance;
    if (b.components.empty()) continue;
    TableSpec parts;
    parts.stem = "balance_components_" + std::to_string(i + 1);
    parts.title = "Mass components of `" + entries[i].planform_path + "`";
    parts.caption = "Each part's mass, its own CG in B and its own moments about it; the totals above add them "
                    "with the parallel-axis theorem.";
    parts.data = CsvTable({"component", "type", "mass_kg", "x_m", "y_m", "z_m", "Ixx_own_kg_m2", "Iyy_own_kg_m2",
                           "Izz_own_kg_m2", "how"});
    for (const geometry::MassComponent& c : b.components) {
      parts.data.add_row({c.name, geometry::to_string(c.kind), c.mass_kg, c.cg_B_m.x(), c.cg_B_m.y(), c.cg_B_m.z(),
                          c.inertia_B_kg_m2(0, 0), c.inertia_B_kg_m2(1, 1), c.inertia_B_kg_m2(2, 2), c.description});
    }
    writer.table(parts);
  }
}

}  // namespace aerobat::report
