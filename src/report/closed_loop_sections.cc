// The closed-loop sections of `aerobat report`: the fidelity comparison (`aerobat compare`'s metrics and
// logs) and the Monte Carlo campaigns (`aerobat montecarlo` runs files). Figures follow the thesis:
// 3-D trajectories against the reference (figs. 5-4, 6-2), angular acceleration in hover for both
// look-up rules (fig. 5-6), and error histories, plus the tables the thesis left open (ch. 8).
#include "aerobat/report/closed_loop_sections.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "aerobat/error.h"
#include "aerobat/geometry/planform.h"
#include "aerobat/io/csv.h"
#include "aerobat/io/names.h"
#include "aerobat/math/scalar.h"
#include "aerobat/simulation/monte_carlo.h"
#include "aerobat/simulation/scenario.h"
#include "aerobat/viz/replay.h"

namespace aerobat::report {

namespace {

namespace fs = std::filesystem;

/// Figures show the logs at this interval at most: enough for curves of seconds, small enough to commit.
constexpr double kFigureInterval_s = 0.05;
/// A log row this close before the next figure time [s] is at it: the rounding of the logged times.
constexpr double kFigureTimeSlack_s = 1e-9;
/// The floors of the logarithmic figures' values (zero has no logarithm), as their captions say:
/// position errors at 1e-9 m and angular accelerations at 1e-6 rad/s^2.
constexpr double kPositionErrorFloor_m = 1e-9;
constexpr double kAngularAccelerationFloor_radps2 = 1e-6;
/// Tick labels of logarithmic axes (gnuplot's default prints every decade with seven decimals).
constexpr const char* kLogFormat = "set format y '%.0e'";

std::string outcome_cell(const simulation::CompareRow& m) {
  if (m.summary.outcome == simulation::Outcome::kTracked) return format_number(m.summary.rms_position_error_m);
  if (m.summary.outcome == simulation::Outcome::kDegraded) {
    return "degraded (" + format_number(m.summary.rms_position_error_m) + ")";
  }
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%s at %.3g s", simulation::to_string(m.summary.outcome), m.summary.result.stopped_at_s);
  return buffer;
}

/// The kind of bound a lost or diverged run crossed (the full reason is in metrics.csv).
std::string short_reason(const std::string& reason) {
  if (reason.empty()) return "-";
  for (const char* kind : {"position error", "body rate", "attitude error", "thrust", "commanded moment"}) {
    if (reason.rfind(kind, 0) == 0) return kind;
  }
  if (reason.rfind("a Runge-Kutta stage", 0) == 0) return "Runge-Kutta stage invalid";
  return "non-finite state";
}

template <typename T>
void add_unique(std::vector<T>& v, const T& x) {
  if (std::find(v.begin(), v.end(), x) == v.end()) v.push_back(x);
}

/// The rows of a log, every `interval_s` seconds at most, with the named columns.
struct LogSeries {
  std::vector<std::vector<double>> rows;  ///< one vector per kept log row, in `columns` order
};
LogSeries read_log(const std::string& path, const std::vector<std::string>& columns) {
  const io::CsvFile csv(path);
  std::vector<std::size_t> index;
  for (const std::string& c : columns) index.push_back(csv.column(c));
  const std::size_t t = csv.column("t_s");
  LogSeries out;
  double next_s = -1e300;
  for (std::size_t r = 0; r < csv.size(); ++r) {
    const double t_s = csv.number(r, t);
    if (t_s + kFigureTimeSlack_s < next_s && r + 1 != csv.size()) continue;  // the last row is always kept
    next_s = t_s + kFigureInterval_s;
    std::vector<double> row;
    for (std::size_t i : index) row.push_back(csv.number(r, i));
    out.rows.push_back(std::move(row));
  }
  return out;
}

std::string stem_of(const std::string& text) {
  std::string s;
  for (char c : text) s += (std::isalnum(static_cast<unsigned char>(c)) ? static_cast<char>(std::tolower(c)) : '_');
  return s;
}

/// One run's curve out of a figure's shared CSV: the rows whose `id_column` equals `id`.
Series run_series(const std::string& csv, const std::string& x, const std::string& y, const std::string& id_column,
                  int id, const std::string& label) {
  Series s;
  s.csv_file = csv;
  s.x_column = x;
  s.y_column = y;
  s.where_column = id_column;
  s.where_equals = id;
  s.label = label;
  return s;
}

const std::vector<std::string> kPlantOrder = io::names_of(simulation::plant_names());

void add_fidelity_tables(const std::vector<simulation::CompareRow>& metrics, ReportWriter& writer) {
  // Headline: RMS position error (or the divergence time) per plant, for each option.
  std::vector<std::string> plants, options;
  for (const std::string& p : kPlantOrder) {
    for (const simulation::CompareRow& m : metrics) {
      if (m.plant == p) {
        add_unique(plants, p);
        break;
      }
    }
  }
  for (const simulation::CompareRow& m : metrics) add_unique(options, m.option);
  std::vector<std::string> moments;
  for (const simulation::CompareRow& m : metrics) add_unique(moments, m.moment);
  std::vector<std::string> columns = {"scenario", "lookup", "moment", "option"};
  for (const std::string& p : plants) columns.push_back(p + "_rms_position_error_m");
  CsvTable headline(columns);
  std::vector<std::pair<std::string, std::string>> cases;
  for (const simulation::CompareRow& m : metrics) add_unique(cases, {m.scenario, m.lookup});
  for (const std::string& moment : moments) {
  for (const std::string& option : options) {
    for (const auto& scenario_lookup : cases) {
      // Named references, not a structured binding: C++17 lambdas cannot capture bindings (clang refuses).
      const std::string& scenario = scenario_lookup.first;
      const std::string& lookup = scenario_lookup.second;
      std::vector<Cell> row = {scenario, lookup, moment, option};
      bool any = false;
      for (const std::string& p : plants) {
        std::string cell = "-";
        for (const simulation::CompareRow& m : metrics) {
          if (m.scenario == scenario && m.lookup == lookup && m.plant == p && m.option == option && m.moment == moment &&
              m.tag.empty()) {
            cell = outcome_cell(m);
            any = true;
          }
        }
        row.emplace_back(cell);
      }
      if (any) headline.add_row(row);
    }
  }
  }
  writer.table({"fidelity_headline", "RMS position error by plant (m) of tracked runs; the class otherwise",
                "Every run is flown by the controller designed on the simple model (fitted k, no aerodynamic "
                "moment). Columns are the plants it is flown on: the simple model itself, the finite-section "
                "strip model (angular velocity and propeller wash per strip, aerodynamic moment), and that model "
                "without the w x p term or without the propeller wash. Moment premise: net (the thesis's: the "
                "commanded moment is the net body moment, the control surfaces cancel the airframe's own "
                "aerodynamic moment) or airframe_unmodelled (the airframe's moment acts and the controller does "
                "not know it: a test of moment authority). Options: nominal; saturation (thrust clamped to the "
                "propeller's limit, each moment component limited); noise (Gaussian estimator noise). Classes "
                "(docs/campaigns.md): tracked runs show their RMS error; lost and diverged runs when that happened.",
                headline});

  CsvTable full({"scenario", "lookup", "plant", "moment", "option", "outcome", "rms_position_error_m",
                 "max_position_error_m", "rms_position_error_after_transient_m", "max_attitude_error_after_transient_deg",
                 "peak_angular_rate_radps", "peak_angular_acceleration_radps2",
                 "peak_angular_acceleration_in_hover_radps2", "peak_moment_Nm", "peak_thrust_N", "thrust_saturated_s",
                 "moment_saturated_s", "infeasible_lookup_s", "stopped_at_s", "stop_reason"});
  for (const simulation::CompareRow& m : metrics) {
    const simulation::RunSummary& r = m.summary;
    std::vector<Cell> row = {m.scenario, m.lookup, m.plant, m.moment, m.option, simulation::to_string(r.outcome)};
    if (r.result.completed()) {
      const std::vector<Cell> measured = {r.rms_position_error_m, r.max_position_error_m,
                                          r.rms_position_error_after_transient_m,
                                          r.max_attitude_error_after_transient_rad * math::kDegreesPerRadian, r.peak_angular_rate_radps,
                                          r.peak_angular_acceleration_radps2, r.peak_angular_acceleration_in_hover_radps2,
                                          r.peak_moment_Nm, r.peak_thrust_N, r.thrust_saturated_s, r.moment_saturated_s,
                                          r.infeasible_lookup_s, "-", "-"};
      row.insert(row.end(), measured.begin(), measured.end());
    } else {
      // Lost or diverged: the peaks may have overflowed; the class, the time and the reason say what happened.
      for (int i = 0; i < 12; ++i) row.emplace_back("-");
      row.emplace_back(r.result.stopped_at_s);
      row.emplace_back(short_reason(r.result.reason));
    }
    full.add_row(row);
  }
  writer.table({"fidelity_table", "Every run of the comparison",
                "Metrics up to the end of the run or to the divergence (errors of the true state; the time "
                "columns count the controller's command beyond the actuator limits and the look-up rule's "
                "infeasible requests). Divergence: position error beyond the scenario's bound, a body rate "
                "beyond 200 rad/s, or a non-finite state. The full precision values and the divergence "
                "messages are in the comparison's metrics.csv.",
                full});
}

/// Error histories: |p - p_ref| against time on every plant, one figure per scenario and look-up rule.
void add_error_histories(const std::vector<simulation::CompareRow>& metrics, const std::string& logs, ReportWriter& writer) {
  std::vector<std::pair<std::string, std::string>> cases;
  for (const simulation::CompareRow& m : metrics) {
    if (m.option == "nominal") add_unique(cases, {m.scenario, m.lookup});
  }
  bool any = false;
  for (const auto& scenario_lookup : cases) {
    // Named references, not a structured binding: C++17 lambdas cannot capture bindings (clang refuses).
    const std::string& scenario = scenario_lookup.first;
    const std::string& lookup = scenario_lookup.second;
    CsvTable data({"plant_id", "t_s", "err_m"});
    FigureSpec fig;
    fig.stem = "error_" + stem_of(scenario) + "_" + stem_of(lookup);
    fig.title = "Position error, " + scenario + ", " + lookup + " look-up";
    fig.x_label = "time t (s)";
    fig.y_label = "position error |p - p_ref| (m)";
    fig.log_y = true;
    fig.extra_settings = {kLogFormat};
    fig.key = "bottom right";
    std::string caption = "Nominal option. ";
    int id = 0;
    for (const std::string& plant : kPlantOrder) {
      const auto it = std::find_if(metrics.begin(), metrics.end(), [&](const simulation::CompareRow& m) {
        return m.scenario == scenario && m.lookup == lookup && m.plant == plant && m.option == "nominal";
      });
      if (it == metrics.end()) continue;
      ++id;
      const LogSeries log = read_log(logs + "/" + it->label() + ".csv", {"t_s", "err_m"});
      for (const auto& r : log.rows) data.add_row({id, r[0], std::max(r[1], kPositionErrorFloor_m)});
      fig.series.push_back(
          run_series(fig.stem + ".csv", "t_s", "err_m", "plant_id", id, plant + (!it->summary.result.completed() ? std::string(" (") + simulation::to_string(it->summary.outcome) + ")" : "")));
      caption += plant + ": " + (!it->summary.result.completed() ? std::string(simulation::to_string(it->summary.outcome)) + " at " + format_number(it->summary.result.stopped_at_s) + " s" : "RMS " + format_number(it->summary.rms_position_error_m) + " m") + ". ";
    }
    if (fig.series.empty()) continue;
    any = true;
    writer.write_csv(fig.stem + ".csv", data);
    fig.caption = caption + "Logs shown every " + format_number(kFigureInterval_s) + " s; errors floored at 1e-9 m for the log scale.";
    writer.figure(fig);
  }
  if (!any) writer.paragraph("(The comparison has no nominal run on a known plant: no error histories.)");
}

/// 3-D trajectories against the reference (figs. 5-4, 6-2): the simple plant, with the finite-section
/// plant's track up to its divergence.
void add_trajectories(const std::vector<simulation::CompareRow>& metrics, const std::string& logs, ReportWriter& writer) {
  std::vector<std::pair<std::string, std::string>> cases;
  for (const simulation::CompareRow& m : metrics) {
    if (m.option == "nominal" && m.plant == "simple" && m.summary.result.completed()) add_unique(cases, {m.scenario, m.lookup});
  }
  bool any = false;
  for (const auto& scenario_lookup : cases) {
    // Named references, not a structured binding: C++17 lambdas cannot capture bindings (clang refuses).
    const std::string& scenario = scenario_lookup.first;
    const std::string& lookup = scenario_lookup.second;
    const std::string trajectory =
        std::find_if(metrics.begin(), metrics.end(), [&](const simulation::CompareRow& m) { return m.scenario == scenario; })->trajectory;
    if (trajectory == "hover_to_hover") continue;  // a straight line: its figure is the angular acceleration
    FigureSpec fig;
    fig.stem = "trajectory_" + stem_of(scenario) + "_" + stem_of(lookup);
    fig.title = "Trajectory, " + scenario + ", " + lookup + " look-up";
    fig.three_d = true;
    fig.x_label = "north x (m)";
    fig.y_label = "east y (m)";
    fig.z_label = "altitude -z (m)";
    fig.key = "top right";
    fig.extra_settings = {"set view 60, 30", "set ticslevel 0"};
    CsvTable data({"plant_id", "t_s", "x_m", "y_m", "altitude_m", "ref_x_m", "ref_y_m", "ref_altitude_m"});
    std::string caption;
    int id = 0;
    for (const std::string& plant : {std::string("simple"), std::string("finite_section")}) {
      const auto it = std::find_if(metrics.begin(), metrics.end(), [&](const simulation::CompareRow& m) {
        return m.scenario == scenario && m.lookup == lookup && m.plant == plant && m.option == "nominal";
      });
      if (it == metrics.end()) continue;
      ++id;
      const LogSeries log =
          read_log(logs + "/" + it->label() + ".csv", {"t_s", "x_m", "y_m", "z_m", "ref_x_m", "ref_y_m", "ref_z_m"});
      for (const auto& r : log.rows) data.add_row({id, r[0], r[1], r[2], -r[3], r[4], r[5], -r[6]});
      if (id == 1) {
        Series ref = run_series(fig.stem + ".csv", "ref_x_m", "ref_y_m", "plant_id", 1, "reference");
        ref.z_column = "ref_altitude_m";
        ref.style_extra = "lw 2 dt 2 lc rgb '#555555'";
        fig.series.push_back(ref);
      }
      Series s = run_series(fig.stem + ".csv", "x_m", "y_m", "plant_id", id,
                            plant + " plant" +
                                (!it->summary.result.completed() ? " (until it diverged at " + format_number(it->summary.result.stopped_at_s) + " s)" : ""));
      s.z_column = "altitude_m";
      fig.series.push_back(s);
      caption += plant + " plant: " +
                 (!it->summary.result.completed() ? std::string(simulation::to_string(it->summary.outcome)) + " at " + format_number(it->summary.result.stopped_at_s) + " s"
                               : "RMS error " + format_number(it->summary.rms_position_error_m) + " m, after the transient " +
                                     format_number(it->summary.rms_position_error_after_transient_m) + " m") +
                 ". ";
    }
    writer.write_csv(fig.stem + ".csv", data);
    fig.caption = (trajectory == "helix" ? "Thesis fig. 5-4. " : trajectory == "four_point_hover" ? "Thesis fig. 6-2. " : "") + caption;
    writer.figure(fig);
    any = true;
  }
  if (!any) {
    writer.paragraph("(The comparison has no completed nominal run on the simple plant other than hover to hover, "
                     "whose figure is the angular acceleration: no trajectory figures.)");
  }
}

/// Angular acceleration in hover for both look-up rules (fig. 5-6), on the simple plant.
void add_hover_angular_acceleration(const std::vector<simulation::CompareRow>& metrics, const std::string& logs, ReportWriter& writer) {
  std::vector<const simulation::CompareRow*> runs;
  for (const simulation::CompareRow& m : metrics) {
    if (m.trajectory == "hover_to_hover" && m.plant == "simple" && (m.option == "nominal" || m.option == "saturation")) {
      runs.push_back(&m);
    }
  }
  if (runs.empty()) {
    writer.paragraph("(The comparison has no hover-to-hover run on the simple plant, nominal or saturated: no figure.)");
    return;
  }
  FigureSpec fig;
  fig.stem = "hover_angular_acceleration";
  fig.title = "Angular acceleration, hover to hover, both look-up rules";
  fig.x_label = "time t (s)";
  fig.y_label = "angular acceleration |dw/dt| (rad/s^2)";
  fig.log_y = true;
  fig.extra_settings = {kLogFormat};
  fig.key = "top right";
  CsvTable data({"run_id", "t_s", "wdot_radps2"});
  std::string caption =
      "Thesis fig. 5-6, simple plant. The reference hovers for 0-4 s and from 8 s on. ";
  int id = 0;
  for (const simulation::CompareRow* m : runs) {
    ++id;
    const LogSeries log = read_log(logs + "/" + m->label() + ".csv", {"t_s", "wdot_radps2"});
    for (const auto& r : log.rows) data.add_row({id, r[0], std::max(r[1], kAngularAccelerationFloor_radps2)});
    Series s = run_series(fig.stem + ".csv", "t_s", "wdot_radps2", "run_id", id,
                          m->lookup + ", " + m->option + (!m->summary.result.completed() ? std::string(" (") + simulation::to_string(m->summary.outcome) + ")" : std::string()));
    s.style = PlotStyle::kLinesPoints;
    s.style_extra = "pt 7 ps 0.3";
    fig.series.push_back(s);
    caption += m->lookup + " (" + m->option + "): " +
               (!m->summary.result.completed() ? std::string(simulation::to_string(m->summary.outcome)) + " at " + format_number(m->summary.result.stopped_at_s) + " s"
                            : "peak in hover " + format_number(m->summary.peak_angular_acceleration_in_hover_radps2) + " rad/s^2") +
               ". ";
  }
  writer.write_csv(fig.stem + ".csv", data);
  fig.caption = caption + "Values floored at 1e-6 rad/s^2 for the log scale.";
  writer.figure(fig);
}

void add_monte_carlo_campaign(const CampaignResults& campaign, ReportWriter& writer) {
  const simulation::RunsFile& file = campaign.file;
  const simulation::MonteCarloSpec& spec = campaign.spec;
  const simulation::MonteCarloSummary& s = campaign.summary;
  const std::string& name = campaign.name;
  const std::string stem = "montecarlo_" + stem_of(name);
  writer.heading(3, "Campaign " + name + " (" + campaign.scenario + ")");
  char text[1024];
  std::snprintf(text, sizeof text,
                "%zu runs, seed %llu. Initial errors up to %s m in position, %s m/s in velocity and %s deg in "
                "attitude (uniform direction, uniform magnitude); plant k constants within +-%s %%, mass within "
                "+-%s %%, inertia within +-%s %%; estimator noise %s m, %s m/s, %s deg, %s rad/s (1 sigma). "
                "Success: no divergence and the position error stays below %s m after the transient. "
                "**%zu of %zu succeeded (%.1f %%, 95 %% Wilson interval %.1f-%.1f %%); %zu diverged.**",
                s.runs, static_cast<unsigned long long>(spec.seed), format_number(spec.max_position_error_m).c_str(),
                format_number(spec.max_velocity_error_mps).c_str(),
                format_number(spec.max_attitude_error_rad * math::kDegreesPerRadian).c_str(),
                format_number(100 * spec.k_fraction).c_str(), format_number(100 * spec.mass_fraction).c_str(),
                format_number(100 * spec.inertia_fraction).c_str(), format_number(spec.noise.position_m).c_str(),
                format_number(spec.noise.velocity_mps).c_str(),
                format_number(spec.noise.attitude_rad * math::kDegreesPerRadian).c_str(),
                format_number(spec.noise.rate_radps).c_str(), format_number(spec.success_position_error_m).c_str(),
                s.successes, s.runs, 100 * s.rate, 100 * s.wilson_lower, 100 * s.wilson_upper, s.diverged);
  writer.paragraph(text);

  CsvTable bins({"error_kind", "bin_lower", "bin_upper", "unit", "runs", "successes", "success_rate",
                 "wilson_lower", "wilson_upper"});
  CsvTable plot({"kind_id", "bin_centre_fraction", "success_rate", "wilson_lower", "wilson_upper"});
  const struct {
    const char* kind;
    const std::vector<simulation::SuccessBin>* bins;
    double max, scale;
    const char* unit;
  } kinds[] = {{"position", &s.by_position, spec.max_position_error_m, 1.0, "m"},
               {"velocity", &s.by_velocity, spec.max_velocity_error_mps, 1.0, "m/s"},
               {"attitude", &s.by_attitude, spec.max_attitude_error_rad, math::kDegreesPerRadian, "deg"},
               {"combined", &s.by_combined, 1.0, 1.0, "fraction"}};
  int id = 0;
  for (const auto& k : kinds) {
    ++id;
    if (!(k.max > 0.0)) continue;
    for (const simulation::SuccessBin& b : *k.bins) {
      bins.add_row({k.kind, b.lower * k.scale, b.upper * k.scale, k.unit, static_cast<long>(b.runs),
                    static_cast<long>(b.successes), b.rate, b.wilson_lower, b.wilson_upper});
      plot.add_row({id, 0.5 * (b.lower + b.upper) / k.max, b.rate, b.wilson_lower, b.wilson_upper});
    }
  }
  writer.table({stem + "_bins", "Success against initial-error magnitude (" + name + ")",
                "The domain-of-attraction estimate: each kind of initial error binned on its own (the others "
                "are drawn independently); 'combined' bins the largest of the three as a fraction of its maximum.",
                bins});
  writer.write_csv(stem + "_success.csv", plot);
  FigureSpec fig;
  fig.stem = stem + "_success";
  fig.title = "Success rate against initial error (" + name + ")";
  fig.x_label = "initial error, fraction of the campaign's maximum";
  fig.y_label = "success rate (95 % Wilson interval)";
  fig.key = "bottom left";
  fig.y_range = {true, 0.0, 1.05};
  fig.x_range = {true, 0.0, 1.0};
  std::string body = "plot ";
  const char* names[] = {"position", "velocity", "attitude", "combined (largest)"};
  bool first = true;
  for (int k = 1; k <= 4; ++k) {
    if (!(kinds[k - 1].max > 0.0)) continue;
    char part[256];
    std::snprintf(part, sizeof part,
                  "%s'%s_success.csv' every ::1 using ($1==%d?$2:1/0):3:4:5 with yerrorlines pt 7 title '%s'",
                  first ? "" : ", \\\n     ", stem.c_str(), k, names[k - 1]);
    body += part;
    first = false;
  }
  fig.raw_body = "set datafile separator ','\n" + body + "\n";
  fig.data_files = {stem + "_success.csv"};
  writer.figure(fig);

  // Scatter of the initial errors, succeeded against failed: where the domain of attraction ends.
  CsvTable scatter({"success", "position_error_m", "velocity_error_mps", "attitude_error_deg"});
  for (const simulation::MonteCarloRun& r : file.runs) {
    scatter.add_row({r.success ? 1 : 0, r.position_error_m.norm(), r.velocity_error_mps.norm(),
                     r.attitude_error_rad.norm() * math::kDegreesPerRadian});
  }
  writer.write_csv(stem + "_runs.csv", scatter);
  FigureSpec sc;
  sc.stem = stem + "_scatter";
  sc.title = "Initial errors of every run (" + name + ")";
  sc.x_label = "initial velocity error (m/s)";
  sc.y_label = "initial attitude error (deg)";
  sc.key = "outside right";
  for (int ok = 1; ok >= 0; --ok) {
    Series p = run_series(stem + "_runs.csv", "velocity_error_mps", "attitude_error_deg", "success", ok,
                          ok ? "succeeded" : "failed");
    p.style = PlotStyle::kPoints;
    p.style_extra = ok ? "pt 7 ps 0.5 lc rgb '#2ca02c'" : "pt 2 ps 0.8 lc rgb '#d62728'";
    sc.series.push_back(p);
  }
  sc.caption = "Each run's initial velocity and attitude errors, marked by outcome (the position error, drawn "
               "independently, is in the CSV).";
  writer.figure(sc);
}

/// Browser replays (aerobat view) of the thesis's scenarios from the comparison's logs, written into
/// the report's replays/ folder and linked from the index.
void add_replays(const std::vector<simulation::CompareRow>& metrics, const std::string& logs, const std::string& planform_path,
                 ReportWriter& writer) {
  struct Pick {
    const char *scenario, *plant, *option, *why;
  };
  const Pick picks[] = {
      {"helix_coordinated", "simple", "nominal", "the helix in coordinated flight (thesis fig. 5-4)"},
      {"hover_to_hover_beta", "simple", "nominal", "hover to hover, beta-coordinated (fig. 5-5)"},
      {"hover_to_hover_coordinated", "simple", "saturation",
       "hover to hover, coordinated: held only with the actuators clamped (fig. 5-6's rule)"},
      {"four_point_hover_beta", "simple", "nominal", "the four-point hover (fig. 6-2)"},
      {"four_point_hover_beta", "finite_section", "nominal",
       "the four-point hover on the finite-section plant, up to its divergence"},
      {"four_point_hover_beta_low_kpsi", "finite_section", "nominal",
       "the four-point hover on the finite-section plant with k_psi = 0.05"}};
  const geometry::Planform planform = geometry::load_planform(planform_path);
  fs::create_directories(fs::path(writer.partial_dir()) / "replays");
  std::string list;
  for (const Pick& p : picks) {
    const auto it = std::find_if(metrics.begin(), metrics.end(), [&](const simulation::CompareRow& m) {
      return m.scenario == p.scenario && m.plant == p.plant && m.option == p.option;
    });
    if (it == metrics.end()) continue;
    const std::string name = "replays/" + it->label() + ".html";
    viz::ReplayOptions options;
    options.title = planform.name + ": " + p.why;
    const viz::ReplayFrames frames =
        viz::write_replay(logs + "/" + it->label() + ".csv", planform, writer.partial_dir() + "/" + name, options);
    list += "- [" + std::string(p.why) + "](" + name + ") (" + std::to_string(frames.row.size()) + " frames" +
            (!it->summary.result.completed() ? ", " + std::string(simulation::to_string(it->summary.outcome)) + " at " + format_number(it->summary.result.stopped_at_s) + " s" : "") + ")\n";
  }
  writer.heading(3, "Replays");
  if (list.empty()) {
    std::string names;
    for (const Pick& p : picks) {
      const std::string name = std::string(p.scenario) + " (" + p.plant + ", " + p.option + ")";
      if (names.find(name) == std::string::npos) names += (names.empty() ? "" : ", ") + name;
    }
    writer.paragraph("(None: the report replays the thesis's scenarios by their names, " + names +
                     ", and the comparison has none of them. `aerobat view LOG --planform PLANFORM` replays any "
                     "log of its logs/ folder; docs/viewer.md.)");
    return;
  }
  writer.paragraph("Self-contained pages (three.js inlined; open them from a clone, no network needed) replaying the "
                   "comparison's logs: the airplane drawn from its plates, the reference path and point, and a "
                   "translucent ghost in the desired orientation R_d (docs/viewer.md).\n\n" + list);
}

}  // namespace

ClosedLoopResults read_closed_loop_results(const ClosedLoopInputs& inputs) {
  ClosedLoopResults results;
  results.planform_path = inputs.planform_path;
  if (!inputs.compare_dir.empty()) {
    results.comparison = simulation::read_comparison_csv(inputs.compare_dir + "/metrics.csv");
    if (fs::is_directory(inputs.compare_dir + "/logs")) results.logs_dir = inputs.compare_dir + "/logs";
  }
  if (!inputs.montecarlo_dir.empty()) {
    if (!fs::is_directory(inputs.montecarlo_dir)) {
      throw InputError(inputs.montecarlo_dir, 0, "--montecarlo", "not a directory of Monte Carlo runs files");
    }
    std::vector<std::string> files;
    for (const auto& entry : fs::directory_iterator(inputs.montecarlo_dir)) {
      if (entry.path().extension() == ".csv") files.push_back(entry.path().string());
    }
    std::sort(files.begin(), files.end());
    if (files.empty()) throw InputError(inputs.montecarlo_dir, 0, "--montecarlo", "holds no runs files (*.csv)");
    for (const std::string& path : files) {
      CampaignResults c;
      c.file = simulation::read_runs_file(path);
      if (c.file.shard.count != 1) {
        throw InputError(path, 2, "shard",
                         "is one shard of a campaign: merge the shards with 'aerobat montecarlo-merge' first",
                         std::to_string(c.file.shard.index) + "/" + std::to_string(c.file.shard.count));
      }
      c.name = fs::path(path).stem().string();
      const std::string& line = c.file.campaign_line;
      const std::size_t at = line.find("scenario=") + 9;
      c.scenario = line.substr(at, line.find(';', at) - at);
      c.spec = simulation::spec_from_campaign_line(line, path);
      c.summary = simulation::summarise(c.file.runs, c.spec);
      results.campaigns.push_back(std::move(c));
    }
  }
  return results;
}

void add_closed_loop_summary(const ClosedLoopResults& results, ReportWriter& writer) {
  if (results.empty()) return;
  writer.heading(2, "Headline");
  std::string text;
  if (!results.comparison.empty()) {
    const std::vector<simulation::CompareRow>& metrics = results.comparison;
    // Per moment premise and plant, over the nominal runs: how many of each class, and the tracked ones.
    std::vector<std::string> moments;
    for (const simulation::CompareRow& m : metrics) add_unique(moments, m.moment);
    for (const std::string& moment : moments) {
      for (const std::string& plant : kPlantOrder) {
        std::size_t count[4] = {0, 0, 0, 0}, runs = 0;
        std::string tracked;
        for (const simulation::CompareRow& m : metrics) {
          if (m.plant != plant || m.moment != moment || m.option != "nominal" || !m.tag.empty()) continue;
          ++runs;
          ++count[static_cast<int>(m.summary.outcome)];
          if (m.summary.outcome == simulation::Outcome::kTracked) {
            tracked += std::string(tracked.empty() ? "" : ", ") + m.scenario + " " +
                       format_number(std::round(m.summary.rms_position_error_m * 1e4) / 1e4) + " m";
          }
        }
        if (runs == 0) continue;
        text += "- **" + plant + " plant, moment " + moment + "**, nominal: " + std::to_string(count[0]) + " of " +
                std::to_string(runs) + " tracked" + (tracked.empty() ? "" : " (RMS " + tracked + ")") + ", " +
                std::to_string(count[1]) + " degraded, " + std::to_string(count[2]) + " lost, " +
                std::to_string(count[3]) + " diverged.\n";
      }
    }
  }
  for (const CampaignResults& c : results.campaigns) {
    const simulation::MonteCarloSummary& s = c.summary;
    char line[256];
    std::snprintf(line, sizeof line,
                  "- Monte Carlo %s: %zu of %zu runs tracked (%.1f %%, 95 %% interval %.1f-%.1f %%), %zu lost or diverged.\n",
                  c.name.c_str(), s.successes, s.runs, 100 * s.rate, 100 * s.wilson_lower, 100 * s.wilson_upper,
                  s.diverged);
    text += line;
  }
  writer.paragraph(text + "\nDetails, figures and every number's data are in the sections below.");
}

void add_closed_loop_sections(const ClosedLoopResults& results, ReportWriter& writer) {
  if (!results.comparison.empty()) {
    const std::vector<simulation::CompareRow>& metrics = results.comparison;
    writer.heading(2, "Model fidelity in closed loop");
    writer.paragraph("What the simple model's idealisation costs a controller designed on it: the same controller, "
                     "gains and trajectories, flown on plants of increasing fidelity. Source: `aerobat compare` "
                     "(its metrics.csv and logs/).");
    add_fidelity_tables(metrics, writer);
    const std::string& logs = results.logs_dir;
    if (!logs.empty()) {
      writer.heading(3, "Trajectories");
      add_trajectories(metrics, logs, writer);
      writer.heading(3, "Angular acceleration in hover");
      add_hover_angular_acceleration(metrics, logs, writer);
      writer.heading(3, "Error histories");
      add_error_histories(metrics, logs, writer);
      if (!results.planform_path.empty()) add_replays(metrics, logs, results.planform_path, writer);
    } else {
      writer.paragraph("(The comparison was run with --no-logs: no figures.)");
    }
  }
  if (!results.campaigns.empty()) {
    writer.heading(2, "Monte Carlo robustness");
    writer.paragraph("Random initial errors, plant-parameter errors and sensor noise around a scenario, flown by the "
                     "nominal controller. Source: `aerobat montecarlo` runs files (one campaign each).");
    for (const CampaignResults& c : results.campaigns) add_monte_carlo_campaign(c, writer);
  }
}

}  // namespace aerobat::report
