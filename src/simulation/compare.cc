#include "aerobat/simulation/compare.h"

#include <cmath>
#include <cstdio>
#include <map>
#include <memory>
#include <mutex>
#include <sstream>

#include "aerobat/error.h"
#include "aerobat/io/csv.h"
#include "aerobat/io/files.h"

namespace aerobat::simulation {

namespace {

constexpr double kRadToDeg = 180.0 / 3.14159265358979323846;

std::string format(const char* fmt, double v) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, fmt, v);
  return buffer;
}

}  // namespace

const char* to_string(CompareOption option) {
  switch (option) {
    case CompareOption::kNominal: return "nominal";
    case CompareOption::kSaturation: return "saturation";
    case CompareOption::kNoise: return "noise";
    case CompareOption::kFeedforward: return "feedforward";
  }
  return "unknown";
}

CompareOption parse_compare_option(const std::string& name, const std::string& field) {
  for (CompareOption o : {CompareOption::kNominal, CompareOption::kSaturation, CompareOption::kNoise,
                          CompareOption::kFeedforward}) {
    if (name == to_string(o)) return o;
  }
  throw InputError("", 0, field, "unknown option (known: nominal, saturation, noise, feedforward)", name);
}

std::string comparison_label(const std::string& scenario, const std::string& lookup, const std::string& plant,
                             const std::string& option) {
  return scenario + "." + lookup + "." + plant + "." + option;
}

std::string CompareCase::label() const {
  return comparison_label(scenario.name, scenario.lookup, to_string(scenario.plant), to_string(option));
}

std::vector<CompareCase> expand_comparison(const std::vector<Scenario>& scenarios, const std::vector<std::string>& lookups,
                                           const std::vector<PlantKind>& plants,
                                           const std::vector<CompareOption>& options, const CompareSettings& settings) {
  std::vector<CompareCase> cases;
  for (const Scenario& base : scenarios) {
    const std::vector<std::string> rules = lookups.empty() ? std::vector<std::string>{base.lookup} : lookups;
    for (const std::string& lookup : rules) {
      for (PlantKind plant : plants) {
        for (CompareOption option : options) {
          CompareCase c{base, option};
          c.scenario.lookup = lookup;
          c.scenario.plant = plant;
          c.scenario.moment_feedforward = false;  // the controller designed on the simple model
          switch (option) {
            case CompareOption::kNominal: break;
            case CompareOption::kSaturation:
              c.scenario.saturate_thrust = true;
              c.scenario.max_moment_B_Nm = settings.max_moment_B_Nm;
              break;
            case CompareOption::kNoise:
              c.scenario.noise = settings.noise;
              c.scenario.options.control_at_stages = false;  // noise needs the sampled controller
              break;
            case CompareOption::kFeedforward: c.scenario.moment_feedforward = true; break;
          }
          cases.push_back(std::move(c));
        }
      }
    }
  }
  return cases;
}

std::vector<CompareRow> run_comparison(const std::vector<CompareCase>& cases, unsigned threads,
                                       const std::string& log_dir, int log_every, const ProgressCallback& progress) {
  // Models are loaded once per (planform, coefficients) pair, before the threads start.
  std::map<std::pair<std::string, std::string>, std::shared_ptr<const ScenarioModels>> models;
  for (const CompareCase& c : cases) {
    auto& slot = models[{c.scenario.planform_path, c.scenario.coefficients_path}];
    if (!slot) slot = std::make_shared<const ScenarioModels>(load_models(c.scenario));
  }
  std::vector<CompareRow> rows(cases.size());
  parallel_for(
      cases.size(), threads,
      [&](std::size_t i) {
        Scenario sc = cases[i].scenario;
        sc.log_every = log_every;
        const ScenarioModels& m = *models.at({sc.planform_path, sc.coefficients_path});
        std::ostringstream log;
        CompareRow& row = rows[i];
        row.summary = run_scenario(sc, m, {}, log_dir.empty() ? nullptr : &log);
        row.scenario = sc.name;
        row.trajectory = sc.trajectory->name();
        row.lookup = sc.lookup;
        row.plant = to_string(sc.plant);
        row.option = to_string(cases[i].option);
        row.duration_s = sc.options.duration_s;
        row.dt_s = sc.options.dt_s;
        row.transient_s = sc.transient_s;
        if (!log_dir.empty()) io::write_file_atomically(log_dir + "/" + cases[i].label() + ".csv", log.str());
      },
      progress);
  return rows;
}

std::string outcome(const RunSummary& s) {
  if (!s.result.diverged) return "ok";
  char buffer[256];
  std::snprintf(buffer, sizeof buffer, "diverged at %.4g s (%s)", s.result.diverged_at_s, s.result.reason.c_str());
  return buffer;
}

std::string comparison_csv(const std::vector<CompareRow>& rows) {
  std::ostringstream os;
  os << "scenario,trajectory,lookup,plant,option,duration_s,dt_s,transient_s,diverged,diverged_at_s,rms_position_error_m,"
        "max_position_error_m,rms_position_error_after_transient_m,max_position_error_after_transient_m,"
        "max_attitude_error_deg,peak_angular_rate_radps,peak_angular_acceleration_radps2,"
        "peak_angular_acceleration_in_hover_radps2,peak_moment_Nm,peak_thrust_N,thrust_saturated_s,"
        "moment_saturated_s,infeasible_lookup_s,fallback_lookup_s,lyapunov_increases,divergence_reason\n";
  for (const CompareRow& r : rows) {
    const RunSummary& s = r.summary;
    char buffer[1024];
    std::snprintf(buffer, sizeof buffer,
                  "%s,%s,%s,%s,%s,%.6g,%.6g,%.6g,%d,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%.6g,%ld,",
                  r.scenario.c_str(), r.trajectory.c_str(), r.lookup.c_str(), r.plant.c_str(), r.option.c_str(),
                  r.duration_s, r.dt_s, r.transient_s, s.result.diverged ? 1 : 0, s.result.diverged ? s.result.diverged_at_s : 0.0,
                  s.rms_position_error_m, s.max_position_error_m, s.rms_position_error_after_transient_m,
                  s.max_position_error_after_transient_m, s.max_attitude_error_rad * kRadToDeg,
                  s.peak_angular_rate_radps, s.peak_angular_acceleration_radps2,
                  s.peak_angular_acceleration_in_hover_radps2, s.peak_moment_Nm, s.peak_thrust_N, s.thrust_saturated_s,
                  s.moment_saturated_s, s.infeasible_lookup_s, static_cast<double>(s.fallback_steps) * r.dt_s,
                  s.lyapunov_increases);
    // The reason is free text: quoted, with any quote doubled (RFC 4180).
    std::string reason = s.result.reason;
    for (std::size_t p = reason.find('"'); p != std::string::npos; p = reason.find('"', p + 2)) reason.insert(p, "\"");
    os << buffer << '"' << reason << "\"\n";
  }
  return os.str();
}

std::vector<CompareRow> read_comparison_csv(const std::string& path) {
  const io::CsvFile csv(path);
  const auto c = [&](const char* name) { return csv.column(name); };
  std::vector<CompareRow> rows;
  for (std::size_t r = 0; r < csv.size(); ++r) {
    CompareRow row;
    row.scenario = csv.text(r, c("scenario"));
    row.trajectory = csv.text(r, c("trajectory"));
    row.lookup = csv.text(r, c("lookup"));
    row.plant = csv.text(r, c("plant"));
    row.option = csv.text(r, c("option"));
    row.duration_s = csv.number(r, c("duration_s"));
    row.dt_s = csv.number(r, c("dt_s"));
    row.transient_s = csv.number(r, c("transient_s"));
    RunSummary& s = row.summary;
    s.result.diverged = csv.number(r, c("diverged")) != 0.0;
    s.result.diverged_at_s = csv.number(r, c("diverged_at_s"));
    s.result.reason = csv.text(r, c("divergence_reason"));
    s.rms_position_error_m = csv.number(r, c("rms_position_error_m"));
    s.max_position_error_m = csv.number(r, c("max_position_error_m"));
    s.rms_position_error_after_transient_m = csv.number(r, c("rms_position_error_after_transient_m"));
    s.max_position_error_after_transient_m = csv.number(r, c("max_position_error_after_transient_m"));
    s.max_attitude_error_rad = csv.number(r, c("max_attitude_error_deg")) / kRadToDeg;
    s.peak_angular_rate_radps = csv.number(r, c("peak_angular_rate_radps"));
    s.peak_angular_acceleration_radps2 = csv.number(r, c("peak_angular_acceleration_radps2"));
    s.peak_angular_acceleration_in_hover_radps2 = csv.number(r, c("peak_angular_acceleration_in_hover_radps2"));
    s.peak_moment_Nm = csv.number(r, c("peak_moment_Nm"));
    s.peak_thrust_N = csv.number(r, c("peak_thrust_N"));
    s.thrust_saturated_s = csv.number(r, c("thrust_saturated_s"));
    s.moment_saturated_s = csv.number(r, c("moment_saturated_s"));
    s.infeasible_lookup_s = csv.number(r, c("infeasible_lookup_s"));
    s.fallback_steps = row.dt_s > 0 ? std::lround(csv.number(r, c("fallback_lookup_s")) / row.dt_s) : 0;
    s.lyapunov_increases = std::lround(csv.number(r, c("lyapunov_increases")));
    rows.push_back(std::move(row));
  }
  if (rows.empty()) throw InputError(path, 0, "", "no runs in the metrics file");
  return rows;
}

std::string comparison_markdown(const std::vector<CompareRow>& rows) {
  std::ostringstream os;
  os << "| scenario | look-up | plant | option | RMS position error (m) | max position error (m) | RMS after "
        "transient (m) | max attitude error (deg) | peak rate (rad/s) | peak angular acceleration (rad/s^2) | "
        "peak moment (N m) | peak thrust (N) | thrust / moment saturated (s) | infeasible look-up (s) | outcome |\n"
        "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const CompareRow& r : rows) {
    const RunSummary& s = r.summary;
    os << "| " << r.scenario << " | " << r.lookup << " | " << r.plant << " | " << r.option << " | "
       << format("%.3g", s.rms_position_error_m) << " | " << format("%.3g", s.max_position_error_m) << " | "
       << (s.result.diverged ? std::string("-") : format("%.3g", s.rms_position_error_after_transient_m)) << " | "
       << format("%.3g", s.max_attitude_error_rad * kRadToDeg) << " | " << format("%.3g", s.peak_angular_rate_radps)
       << " | " << format("%.3g", s.peak_angular_acceleration_radps2) << " | " << format("%.3g", s.peak_moment_Nm)
       << " | " << format("%.3g", s.peak_thrust_N) << " | " << format("%.3g", s.thrust_saturated_s) << " / "
       << format("%.3g", s.moment_saturated_s) << " | " << format("%.3g", s.infeasible_lookup_s) << " | " << outcome(s)
       << " |\n";
  }
  return os.str();
}

}  // namespace aerobat::simulation
