#include "aerobat/report/fidelity_sections.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <set>

#include "aerobat/error.h"

namespace aerobat::report {

namespace {

namespace fs = std::filesystem;

/// The floor of the RMS position errors on the logarithmic figure [m] (zero has no logarithm).
constexpr double kRmsErrorFloor_m = 1e-6;

const char* const kMasks[] = {"in_wash", "out_of_wash", "both"};
const char* const kOutcomes[] = {"tracked", "degraded", "lost", "diverged"};
const char* const kOutcomeStyles[] = {"pt 7 ps 1.6 lc rgb '#2ca02c'", "pt 5 ps 1.4 lc rgb '#ff7f0e'",
                                      "pt 2 ps 1.4 lc rgb '#d62728'", "pt 1 ps 1.4 lc rgb '#7f7f7f'"};

std::string g3(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.3g", v);
  return b;
}

std::string critical_cell(const simulation::CriticalRateResult& r) {
  std::string text = std::isnan(r.critical)            ? std::string("> 1")
                     : std::isnan(r.last_tracked)      ? std::string("0 (not tracked at eps = 0)")
                                                       : g3(r.critical);
  if (!r.monotone) text += " (non-monotone)";
  return text;
}

template <typename T>
void add_unique(std::vector<T>& v, const T& x) {
  if (std::find(v.begin(), v.end(), x) == v.end()) v.push_back(x);
}

/// Which aircraft a campaign's first row flew, for captions.
std::string campaign_planform(const CriticalRateCampaign& c) {
  return c.points.empty() ? std::string("?") : c.points.front().planform;
}

}  // namespace

FidelityResults read_fidelity_results(const std::string& dir) {
  FidelityResults out;
  if (dir.empty()) return out;
  if (!fs::is_directory(dir)) throw InputError(dir, 0, "--fidelity", "not a directory of fidelity campaigns");
  std::vector<std::string> names;
  for (const auto& entry : fs::directory_iterator(dir)) {
    if (entry.is_directory()) names.push_back(entry.path().filename().string());
  }
  std::sort(names.begin(), names.end());
  for (const std::string& name : names) {
    const std::string path = dir + "/" + name;
    if (name.rfind("critical_", 0) == 0) {
      CriticalRateCampaign c;
      c.aircraft = name.substr(9);
      c.results = simulation::read_critical_rate_csv(path + "/critical.csv");
      c.points = simulation::read_comparison_csv(path + "/points.csv");
      out.critical.push_back(std::move(c));
    } else if (name == "map") {
      out.map = simulation::read_comparison_csv(path + "/metrics.csv");
    } else if (name.rfind("gains", 0) == 0) {  // one directory per scanned parameter
      const std::vector<simulation::CompareRow> rows = simulation::read_comparison_csv(path + "/metrics.csv");
      out.gains.insert(out.gains.end(), rows.begin(), rows.end());
    }
  }
  if (out.empty()) {
    throw InputError(dir, 0, "--fidelity", "holds no critical_<aircraft>/, map/ or gains*/ campaign directory");
  }
  return out;
}

void add_fidelity_headline(const FidelityResults& results, ReportWriter& writer) {
  if (results.critical.empty()) return;
  writer.heading(2, "The thesis's assumption, measured: the critical rate factor eps*");
  writer.paragraph(
      "Thesis sec. 2.2 ignores \"the small effects of the vehicle's angular velocity on the aerodynamic forces\" and "
      "sec. 2.5 builds the finite-section model to validate that. Here a factor eps in [0, 1] multiplies the w x p "
      "term of the finite-section plant's strip velocities (on the strips in the propeller wash, on those outside "
      "it, or on both; the others keep factor 1), under the thesis's premise that the commanded moment is the net "
      "body moment (`moment: net`: the control surfaces cancel the airframe's own aerodynamic moment). At eps = 0 "
      "the plant's forces are the simple model's. eps* is the smallest factor at which the simple-model controller's "
      "run is no longer *tracked* (docs/campaigns.md, \"Outcome classes\"): a coarse grid 0, 0.1, ..., 1 (every "
      "point flown, so a non-monotone outcome shows), then bisection to 0.01. \"> 1\": tracked at the full rate "
      "term; \"0 (not tracked at eps = 0)\": the plant is not tracked even with the factor at 0 (for the strips "
      "outside the wash this means the in-wash term at full strength already breaks tracking; the no-wake plant "
      "lacks the wash forces the simple model has, so it differs from it at eps = 0). The smaller eps*, the more "
      "the assumption costs. Source: `aerobat critical-rate`.");
  for (const CriticalRateCampaign& c : results.critical) {
    CsvTable table({"scenario", "lookup", "plant", "moment", "eps_star_in_wash", "eps_star_out_of_wash", "eps_star_both"});
    std::vector<std::string> keys;
    for (const auto& r : c.results) add_unique(keys, r.scenario + "|" + r.lookup + "|" + r.plant + "|" + r.moment);
    for (const std::string& key : keys) {
      std::vector<Cell> row;
      const simulation::CriticalRateResult* first = nullptr;
      std::vector<std::string> cells;
      for (const char* mask : kMasks) {
        std::string cell = "-";
        for (const auto& r : c.results) {
          if (r.scenario + "|" + r.lookup + "|" + r.plant + "|" + r.moment == key && r.mask == mask) {
            cell = critical_cell(r);
            if (!first) first = &r;
          }
        }
        cells.push_back(cell);
      }
      if (!first) continue;
      row = {first->scenario, first->lookup, first->plant, first->moment, cells[0], cells[1], cells[2]};
      table.add_row(row);
    }
    writer.table({"critical_rate_" + c.aircraft, "eps* on " + campaign_planform(c),
                  "Per scenario (each with its own look-up rule and gains), finite-section plant and premise: the "
                  "critical factor with the factor applied to the strips in the wash, outside it, and to both.",
                  table});
  }
}

void add_fidelity_sections(const FidelityResults& results, const std::vector<BalanceEntry>& balance,
                           ReportWriter& writer) {
  if (results.empty()) return;
  writer.heading(2, "Fidelity campaigns: where the conclusion holds");
  // (a) Tracking error against eps.
  for (const CriticalRateCampaign& c : results.critical) {
    CsvTable data({"series_id", "eps", "rms_position_error_after_transient_m"});
    std::vector<std::string> series;
    for (const simulation::CompareRow& p : c.points) {
      if (p.plant != "finite_section" || p.rate_factor_in_wash != p.rate_factor_out_of_wash) continue;  // mask "both"
      add_unique(series, p.scenario);
    }
    FigureSpec fig;
    fig.stem = "critical_rate_curves_" + c.aircraft;
    fig.title = "Tracking error against the rate factor eps (" + campaign_planform(c) + ")";
    fig.x_label = "factor eps on the w x p term (all strips)";
    fig.y_label = "RMS position error after the transient (m)";
    fig.log_y = true;
    fig.key = "outside right";
    fig.width_px = 900;
    fig.extra_settings = {"set format y '%.0e'"};
    std::vector<std::pair<double, std::string>> ordered;
    for (std::size_t k = 0; k < series.size(); ++k) {
      std::vector<std::pair<double, double>> pts;
      for (const simulation::CompareRow& p : c.points) {
        if (p.scenario != series[k] || p.plant != "finite_section" || p.rate_factor_in_wash != p.rate_factor_out_of_wash) {
          continue;
        }
        if (!p.summary.result.completed()) continue;  // lost and diverged runs have no error to plot
        pts.push_back({p.rate_factor_in_wash, p.summary.rms_position_error_after_transient_m});
      }
      std::sort(pts.begin(), pts.end());
      for (const auto& [eps, rms] : pts) data.add_row({static_cast<int>(k), eps, std::max(rms, kRmsErrorFloor_m)});
      Series s;
      s.csv_file = fig.stem + ".csv";
      s.x_column = "eps";
      s.y_column = "rms_position_error_after_transient_m";
      s.where_column = "series_id";
      s.where_equals = static_cast<double>(k);
      s.label = series[k];
      s.style = PlotStyle::kLinesPoints;
      fig.series.push_back(s);
    }
    fig.caption = "Finite-section plant, `moment: net`, the factor on every strip. Only completed runs (tracked or "
                  "degraded) have an error; a curve ends where the runs are lost. The tracked threshold is a quarter "
                  "of the span. Data: the campaign's points.csv.";
    if (!series.empty()) {
      writer.write_csv(fig.stem + ".csv", data);
      writer.figure(fig);
    }
  }

  // (b) Outcome maps over inertia and static margin.
  if (!results.map.empty()) {
    writer.heading(3, "Outcome maps: inertia and static margin");
    const BalanceEntry* components = nullptr;
    const BalanceEntry* printed = nullptr;
    for (const BalanceEntry& b : balance) {
      if (!b.balance.components.empty() && !b.balance.study && !components) components = &b;
      if (b.balance.components.empty() && !b.balance.study && !printed) printed = &b;
    }
    std::string marks;
    if (components && printed) {
      const Eigen::Matrix3d& Jc = components->balance.mass.inertia_B_kg_m2;
      const Eigen::Matrix3d& Jp = printed->balance.mass.inertia_B_kg_m2;
      marks = " The component-derived aircraft (`" + components->planform_path + "`) has Ixx, Iyy, Izz " +
              g3(Jc(0, 0) / Jp(0, 0)) + ", " + g3(Jc(1, 1) / Jp(1, 1)) + " and " + g3(Jc(2, 2) / Jp(2, 2)) +
              " times the printed tensor's (`" + printed->planform_path + "`) and a static margin of " +
              g3(100 * components->balance.static_margin_mac) + " % MAC; the printed file's margin is " +
              g3(100 * printed->balance.static_margin_mac) + " % MAC (dashed lines).";
    }
    CsvTable data({"map_id", "inertia_scale", "static_margin_pct", "outcome_id"});
    CsvTable boundaries({"scenario", "lookup", "plant", "moment", "static_margin_pct", "tracked_inertia_scales"});
    std::vector<std::string> maps;
    for (const simulation::CompareRow& m : results.map) add_unique(maps, m.scenario + "|" + m.plant + "|" + m.moment);
    const std::string stem = "outcome_map";
    for (std::size_t k = 0; k < maps.size(); ++k) {
      std::map<double, std::vector<std::pair<double, std::string>>> by_margin;
      const simulation::CompareRow* first = nullptr;
      for (const simulation::CompareRow& m : results.map) {
        if (m.scenario + "|" + m.plant + "|" + m.moment != maps[k]) continue;
        if (!first) first = &m;
        const int id = static_cast<int>(m.summary.outcome);
        data.add_row({static_cast<int>(k), m.inertia_scale, 100 * m.static_margin_mac, id});
        by_margin[100 * m.static_margin_mac].push_back({m.inertia_scale, simulation::to_string(m.summary.outcome)});
      }
      for (auto& [margin, cells] : by_margin) {
        std::sort(cells.begin(), cells.end());
        std::string tracked;
        for (const auto& [scale, outcome] : cells) {
          if (outcome == "tracked") tracked += (tracked.empty() ? "" : " ") + g3(scale);
        }
        boundaries.add_row({first->scenario, first->lookup, first->plant, first->moment, margin,
                            tracked.empty() ? std::string("none") : tracked});
      }
    }
    writer.write_csv(stem + ".csv", data);
    for (std::size_t k = 0; k < maps.size(); ++k) {
      const simulation::CompareRow* first = nullptr;
      for (const simulation::CompareRow& m : results.map) {
        if (m.scenario + "|" + m.plant + "|" + m.moment == maps[k]) {
          first = &m;
          break;
        }
      }
      FigureSpec fig;
      fig.stem = "outcome_map_" + std::to_string(k);
      fig.title = "Outcome map: " + first->scenario + ", " + first->plant + ", moment " + first->moment;
      fig.x_label = "inertia tensor multiplier (of " + first->planform + ")";
      fig.y_label = "static margin (% MAC)";
      fig.log_x = true;
      fig.key = "outside right";
      fig.width_px = 800;
      fig.height_px = 450;
      if (components && printed) {
        const double ratio = components->balance.mass.inertia_B_kg_m2(1, 1) / printed->balance.mass.inertia_B_kg_m2(1, 1);
        fig.extra_settings.push_back("set arrow from " + format_number(ratio) + ", graph 0 to " + format_number(ratio) +
                                     ", graph 1 nohead dt 2 lc rgb '#1f77b4'");
        fig.extra_settings.push_back("set arrow from graph 0, first " +
                                     format_number(100 * components->balance.static_margin_mac) + " to graph 1, first " +
                                     format_number(100 * components->balance.static_margin_mac) +
                                     " nohead dt 2 lc rgb '#1f77b4'");
      }
      for (int o = 0; o < 4; ++o) {
        Series s;
        s.csv_file = stem + ".csv";
        s.x_column = "inertia_scale";
        s.y_column = "static_margin_pct";
        s.where_column = "outcome_id";
        s.where_equals = o;
        s.label = kOutcomes[o];
        s.style = PlotStyle::kPoints;
        s.style_extra = kOutcomeStyles[o];
        fig.series.push_back(s);
      }
      // Only this map's rows: a second filter through gnuplot's ternary on map_id.
      fig.raw_body.clear();
      std::string body = "plot ";
      for (int o = 0; o < 4; ++o) {
        body += std::string(o ? ", " : "") + "'" + stem + ".csv' using (column(1) == " + std::to_string(k) +
                " && column(4) == " + std::to_string(o) + " ? column(2) : 1/0):(column(3)) skip 1 with points " +
                kOutcomeStyles[o] + " title '" + kOutcomes[o] + "'";
      }
      fig.series.clear();
      fig.raw_body = body;
      fig.data_files = {stem + ".csv"};
      fig.caption = "Each point one run of `aerobat compare` over inertia multipliers and CG positions (the CG moved "
                    "to the static margin from the finite-section model's neutral point, the inertia about it kept)." +
                    marks;
      writer.figure(fig);
    }
    writer.table({"outcome_map_boundaries", "Where the map is tracked",
                  "Per map and static margin: the inertia multipliers at which the run is tracked.", boundaries});
  }

  // (c) Gain scans.
  if (!results.gains.empty()) {
    writer.heading(3, "Gain scans");
    CsvTable table({"scenario", "plant", "moment", "parameter", "values_tracked", "values_not_tracked"});
    struct Param {
      const char* name;
      double (*get)(const simulation::CompareRow&);
    };
    const Param params[] = {{"angular_acceleration_gain", [](const simulation::CompareRow& r) { return r.angular_acceleration_gain; }},
                            {"k_psi", [](const simulation::CompareRow& r) { return r.k_psi; }},
                            {"c_psi", [](const simulation::CompareRow& r) { return r.c_psi; }}};
    std::vector<std::string> keys;
    for (const simulation::CompareRow& m : results.gains) add_unique(keys, m.scenario + "|" + m.plant + "|" + m.moment);
    for (const std::string& key : keys) {
      for (const Param& p : params) {
        // The tag names the scanned dimension ("ga", "kpsi", "cpsi"); rows of other scans are skipped.
        const std::string prefix = p.name[0] == 'a' ? "ga" : (p.name[0] == 'k' ? "kpsi" : "cpsi");
        std::string yes, no;
        const simulation::CompareRow* first = nullptr;
        for (const simulation::CompareRow& m : results.gains) {
          if (m.scenario + "|" + m.plant + "|" + m.moment != key || m.tag.rfind(prefix, 0) != 0) continue;
          if (!first) first = &m;
          std::string& list = m.summary.outcome == simulation::Outcome::kTracked ? yes : no;
          list += (list.empty() ? "" : " ") + g3(p.get(m));
        }
        if (!first) continue;
        table.add_row({first->scenario, first->plant, first->moment, p.name, yes.empty() ? std::string("none") : yes,
                       no.empty() ? std::string("none") : no});
      }
    }
    writer.table({"gain_scans", "Gain margins: the values at which each plant is tracked",
                  "One parameter at a time from the scenario's own gains: a multiplier 0.25-4 on the commanded angular "
                  "acceleration (the orientation loop's gain margin), and k_psi and c_psi (absolute values shown) over a "
                  "decade around the design. `moment: net`. Source: `aerobat compare --angular-acceleration-gain`, "
                  "`--k-psi-scale`, `--c-psi-scale`.",
                  table});
  }
}

}  // namespace aerobat::report
