#include "aerobat/simulation/compare.h"

#include <cmath>
#include <cstdio>
#include <map>
#include <memory>
#include <mutex>
#include <sstream>
#include <limits>
#include <tuple>
#include <utility>

#include "aerobat/error.h"
#include "aerobat/io/checks.h"
#include "aerobat/io/csv.h"
#include "aerobat/io/files.h"
#include "aerobat/math/scalar.h"

namespace aerobat::simulation {

namespace {

std::string format(const char* fmt, double v) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, fmt, v);
  return buffer;
}

}  // namespace

const io::NameTable<CompareOption>& compare_option_names() {
  static const io::NameTable<CompareOption> table = {
      {"nominal", CompareOption::kNominal}, {"saturation", CompareOption::kSaturation}, {"noise", CompareOption::kNoise}};
  return table;
}

const char* to_string(CompareOption option) { return io::name_of(compare_option_names(), option).c_str(); }

CompareOption parse_compare_option(const std::string& name, const std::string& field) {
  if (name == "feedforward") {
    throw InputError("", 0, field, "the feedforward option is now the moment premise 'net' (--moment net)", name);
  }
  return io::parse_name(compare_option_names(), name, field, "option");
}

std::string comparison_label(const std::string& scenario, const std::string& lookup, const std::string& plant,
                             const std::string& moment, const std::string& option, const std::string& tag) {
  return scenario + "." + lookup + "." + plant + "." + moment + "." + option + (tag.empty() ? "" : "." + tag);
}

std::string CompareCase::label() const {
  return comparison_label(scenario.name, scenario.lookup, to_string(scenario.plant), dynamics::to_string(scenario.moment),
                          to_string(option), tag);
}

std::vector<CompareCase> expand_comparison(const std::vector<Scenario>& scenarios, const std::vector<std::string>& lookups,
                                           const std::vector<PlantKind>& plants,
                                           const std::vector<dynamics::MomentPremise>& moments,
                                           const std::vector<CompareOption>& options, const CompareSettings& settings) {
  settings.validate();
  std::vector<CompareCase> cases;
  for (const Scenario& base : scenarios) {
    const std::vector<std::string> rules = lookups.empty() ? std::vector<std::string>{base.lookup} : lookups;
    const std::vector<dynamics::MomentPremise> premises =
        moments.empty() ? std::vector<dynamics::MomentPremise>{base.moment} : moments;
    for (const std::string& lookup : rules) {
      for (PlantKind plant : plants) {
        for (dynamics::MomentPremise moment : premises) {
        for (CompareOption option : options) {
          CompareCase c{base, option, {}, ""};
          c.scenario.lookup = lookup;
          c.scenario.plant = plant;
          c.scenario.moment = moment;
          c.scenario.moment_feedforward = false;  // the controller designed on the simple model
          if (lookup != "coordinated") c.scenario.identity_frame_below_mps = 0.0;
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
          }
          cases.push_back(std::move(c));
        }
        }
      }
    }
  }
  return cases;
}

void CompareSettings::validate() const {
  dynamics::VehicleOptions saturation;  // the vehicle's own rule for the limits the option gives it
  saturation.max_moment_B_Nm = max_moment_B_Nm;
  saturation.validate();
  io::validate_member("noise", noise);
}

void VariantGrid::validate() const {
  auto check = [](const std::vector<double>& values, const char* name, double lo, bool lo_open, double hi) {
    for (double v : values) {
      const bool ok = std::isfinite(v) && (lo_open ? v > lo : v >= lo) && v <= hi;
      if (!ok) {
        char text[48];
        std::snprintf(text, sizeof text, "%.6g", v);
        throw InputError("", 0, name, std::string("values must lie in ") + (lo_open ? "(" : "[") + format("%g", lo) +
                                          ", " + format("%g", hi) + "]", text);
      }
    }
  };
  const double inf = std::numeric_limits<double>::max();
  check(inertia_scale, "inertia_scale", 0.0, true, inf);
  check(cg_shift_x_m, "cg_shift_x_m", -inf, false, inf);
  check(static_margin_mac, "static_margin_mac", -inf, false, inf);
  check(rate_factor_in_wash, "rate_factor_in_wash", 0.0, false, 1.0);
  check(rate_factor_out_of_wash, "rate_factor_out_of_wash", 0.0, false, 1.0);
  check(angular_acceleration_gain, "angular_acceleration_gain", 0.0, true, inf);
  check(k_psi_scale, "k_psi_scale", 0.0, true, inf);
  check(c_psi_scale, "c_psi_scale", 0.0, true, inf);
}

std::vector<CompareCase> expand_variants(const std::vector<CompareCase>& cases, const VariantGrid& grid) {
  grid.validate();
  // The gain scans change back-stepping gains: under another law they would tag identical runs.
  for (const CompareCase& c : cases) {
    if (c.scenario.controller_law == control::ControllerLaw::kBackstepping) continue;
    for (const auto& [values, field] : {std::pair{&grid.angular_acceleration_gain, "angular_acceleration_gain"},
                                        std::pair{&grid.k_psi_scale, "k_psi_scale"}, std::pair{&grid.c_psi_scale, "c_psi_scale"}}) {
      if (!values->empty()) {
        throw InputError(c.scenario.source_file, 0, field,
                         std::string("scans a gain of the backstepping controller, but this scenario flies ") +
                             control::to_string(c.scenario.controller_law),
                         c.scenario.name);
      }
    }
  }
  // One dimension at a time: each non-empty list multiplies the cases so far.
  using Apply = void (*)(CompareCase&, double);
  const std::tuple<const std::vector<double>*, const char*, Apply> dimensions[] = {
      {&grid.inertia_scale, "J", [](CompareCase& c, double v) { c.variant.inertia_scale = v; }},
      {&grid.cg_shift_x_m, "cg", [](CompareCase& c, double v) { c.variant.cg_shift_x_m = v; }},
      {&grid.static_margin_mac, "sm", [](CompareCase& c, double v) { c.variant.static_margin_mac = v; }},
      {&grid.rate_factor_in_wash, "ein", [](CompareCase& c, double v) { c.scenario.rate_factor_in_wash = v; }},
      {&grid.rate_factor_out_of_wash, "eout", [](CompareCase& c, double v) { c.scenario.rate_factor_out_of_wash = v; }},
      {&grid.angular_acceleration_gain, "ga",
       [](CompareCase& c, double v) { c.scenario.gains.angular_acceleration_gain = v; }},
      {&grid.k_psi_scale, "kpsi", [](CompareCase& c, double v) { c.scenario.gains.k_psi *= v; }},
      {&grid.c_psi_scale, "cpsi", [](CompareCase& c, double v) { c.scenario.gains.c_psi *= v; }},
  };
  std::vector<CompareCase> out = cases;
  for (const auto& [values, name, apply] : dimensions) {
    if (values->empty()) continue;
    std::vector<CompareCase> next;
    for (const CompareCase& c : out) {
      for (double v : *values) {
        CompareCase d = c;
        apply(d, v);
        d.tag += (d.tag.empty() ? "" : ".") + std::string(name) + format("%g", v);
        next.push_back(std::move(d));
      }
    }
    out = std::move(next);
  }
  return out;
}

ModelKey model_key(const Scenario& s) {
  // Every option load_models fits the constants with is part of the key.
  auto index = [](const auto& choice) { return choice ? static_cast<int>(*choice) : -1; };
  const bool tabulated = s.plant != PlantKind::kSimple && s.strip_normal_force == dynamics::StripNormalForce::kTabulated;
  return ModelKey{s.planform_path,
                  s.coefficients_path,
                  index(s.lifting_line),
                  index(s.section_law),
                  tabulated,
                  s.controller_refit ? index(s.controller_section_law) : -2,
                  s.controller_refit ? s.controller_fit_max_alpha_rad : 0.0};
}

ModelCache load_model_cache(const std::vector<CompareCase>& cases) {
  ModelCache models;
  for (const CompareCase& c : cases) {
    auto& slot = models[model_key(c.scenario)];
    if (!slot) slot = std::make_shared<const ScenarioModels>(load_models(c.scenario));
  }
  return models;
}

CompareRow run_compare_case(const CompareCase& c, const ModelCache& models, int log_every, std::ostream* log) {
  Scenario sc = c.scenario;
  sc.log_every = log_every;
  const auto found = models.find(model_key(sc));
  AEROBAT_ASSERT(found != models.end(), "run_compare_case: no models loaded for " << sc.planform_path);
  const ScenarioModels& nominal = *found->second;
  const AircraftVariant& variant = c.variant;
  std::optional<ScenarioModels> varied;
  if (!variant.is_nominal()) varied = apply_variant(nominal, variant);
  const ScenarioModels& m = varied ? *varied : nominal;
  CompareRow row;
  row.summary = run_scenario(sc, m, {}, log);
  row.scenario = sc.name;
  row.trajectory = sc.trajectory->name();
  row.controller = control::to_string(sc.controller_law);
  row.lookup = sc.lookup;
  row.plant = to_string(sc.plant);
  row.moment = dynamics::to_string(sc.moment);
  row.option = to_string(c.option);
  row.tag = c.tag;
  row.lifting_line = geometry::to_string(plant_lifting_line(sc, m.planform));
  row.slipstream = dynamics::to_string(sc.slipstream);
  row.duration_s = sc.options.duration_s;
  row.dt_s = sc.options.dt_s;
  row.transient_s = sc.transient_s;
  row.rate_factor_in_wash = sc.rate_factor_in_wash;
  row.rate_factor_out_of_wash = sc.rate_factor_out_of_wash;
  row.planform = sc.planform_path;
  row.inertia_scale = variant.inertia_scale;
  row.cg_shift_x_m = variant.cg_shift_x_m;
  row.static_margin_mac = variant.static_margin_mac.value_or(std::numeric_limits<double>::quiet_NaN());
  row.angular_acceleration_gain = sc.gains.angular_acceleration_gain;
  row.k_psi = sc.gains.k_psi;
  row.c_psi = sc.gains.c_psi;
  return row;
}

std::vector<CompareRow> run_comparison(const std::vector<CompareCase>& cases, unsigned threads,
                                       const std::string& log_dir, int log_every, const ProgressCallback& progress) {
  // Models are loaded once per (planform, coefficients) pair, before the threads start.
  const ModelCache models = load_model_cache(cases);
  std::vector<CompareRow> rows(cases.size());
  parallel_for(
      cases.size(), threads,
      [&](std::size_t i) {
        std::ostringstream log;
        rows[i] = run_compare_case(cases[i], models, log_every, log_dir.empty() ? nullptr : &log);
        if (!log_dir.empty()) io::write_file_atomically(log_dir + "/" + cases[i].label() + ".csv", log.str());
      },
      progress);
  return rows;
}

std::string outcome_text(const RunSummary& s) {
  if (s.outcome == Outcome::kTracked || s.outcome == Outcome::kDegraded) return to_string(s.outcome);
  char buffer[320];
  std::snprintf(buffer, sizeof buffer, "%s at %.4g s (%s)", to_string(s.outcome), s.result.stopped_at_s,
                s.result.reason.c_str());
  return buffer;
}

namespace {

/// metrics.csv's columns between the five names and the quoted reason: one table for the writer and
/// the reader, so a column cannot be written and not read (or the other way round).
struct NumberColumn {
  const char* name;
  bool integer;  ///< printed without a fraction
  bool measured; ///< a result of the run (empty for lost or diverged runs), not one of its settings
  double (*get)(const CompareRow&);
  void (*set)(CompareRow&, double);  ///< called in table order, so fallback_lookup_s can use dt_s
};

const NumberColumn kNumberColumns[] = {
    {"duration_s", false, false, [](const CompareRow& r) { return r.duration_s; }, [](CompareRow& r, double v) { r.duration_s = v; }},
    {"dt_s", false, false, [](const CompareRow& r) { return r.dt_s; }, [](CompareRow& r, double v) { r.dt_s = v; }},
    {"transient_s", false, false, [](const CompareRow& r) { return r.transient_s; },
     [](CompareRow& r, double v) { r.transient_s = v; }},
    {"rate_factor_in_wash", false, false, [](const CompareRow& r) { return r.rate_factor_in_wash; },
     [](CompareRow& r, double v) { r.rate_factor_in_wash = v; }},
    {"rate_factor_out_of_wash", false, false, [](const CompareRow& r) { return r.rate_factor_out_of_wash; },
     [](CompareRow& r, double v) { r.rate_factor_out_of_wash = v; }},
    {"inertia_scale", false, false, [](const CompareRow& r) { return r.inertia_scale; },
     [](CompareRow& r, double v) { r.inertia_scale = v; }},
    {"cg_shift_x_m", false, false, [](const CompareRow& r) { return r.cg_shift_x_m; },
     [](CompareRow& r, double v) { r.cg_shift_x_m = v; }},
    {"static_margin_mac", false, false, [](const CompareRow& r) { return r.static_margin_mac; },
     [](CompareRow& r, double v) { r.static_margin_mac = v; }},
    {"angular_acceleration_gain", false, false, [](const CompareRow& r) { return r.angular_acceleration_gain; },
     [](CompareRow& r, double v) { r.angular_acceleration_gain = v; }},
    {"k_psi", false, false, [](const CompareRow& r) { return r.k_psi; }, [](CompareRow& r, double v) { r.k_psi = v; }},
    {"c_psi", false, false, [](const CompareRow& r) { return r.c_psi; }, [](CompareRow& r, double v) { r.c_psi = v; }},
    {"stopped_at_s", false, false,
     [](const CompareRow& r) { return r.summary.result.completed() ? 0.0 : r.summary.result.stopped_at_s; },
     [](CompareRow& r, double v) { r.summary.result.stopped_at_s = v; }},
    {"rms_position_error_m", false, true, [](const CompareRow& r) { return r.summary.rms_position_error_m; },
     [](CompareRow& r, double v) { r.summary.rms_position_error_m = v; }},
    {"max_position_error_m", false, true, [](const CompareRow& r) { return r.summary.max_position_error_m; },
     [](CompareRow& r, double v) { r.summary.max_position_error_m = v; }},
    {"rms_position_error_after_transient_m", false, true,
     [](const CompareRow& r) { return r.summary.rms_position_error_after_transient_m; },
     [](CompareRow& r, double v) { r.summary.rms_position_error_after_transient_m = v; }},
    {"max_position_error_after_transient_m", false, true,
     [](const CompareRow& r) { return r.summary.max_position_error_after_transient_m; },
     [](CompareRow& r, double v) { r.summary.max_position_error_after_transient_m = v; }},
    {"max_attitude_error_deg", false, true, [](const CompareRow& r) { return r.summary.max_attitude_error_rad * math::kDegreesPerRadian; },
     [](CompareRow& r, double v) { r.summary.max_attitude_error_rad = v / math::kDegreesPerRadian; }},
    {"max_attitude_error_after_transient_deg", false, true,
     [](const CompareRow& r) { return r.summary.max_attitude_error_after_transient_rad * math::kDegreesPerRadian; },
     [](CompareRow& r, double v) { r.summary.max_attitude_error_after_transient_rad = v / math::kDegreesPerRadian; }},
    {"peak_angular_rate_radps", false, true, [](const CompareRow& r) { return r.summary.peak_angular_rate_radps; },
     [](CompareRow& r, double v) { r.summary.peak_angular_rate_radps = v; }},
    {"peak_angular_acceleration_radps2", false, true,
     [](const CompareRow& r) { return r.summary.peak_angular_acceleration_radps2; },
     [](CompareRow& r, double v) { r.summary.peak_angular_acceleration_radps2 = v; }},
    {"peak_angular_acceleration_in_hover_radps2", false, true,
     [](const CompareRow& r) { return r.summary.peak_angular_acceleration_in_hover_radps2; },
     [](CompareRow& r, double v) { r.summary.peak_angular_acceleration_in_hover_radps2 = v; }},
    {"peak_moment_Nm", false, true, [](const CompareRow& r) { return r.summary.peak_moment_Nm; },
     [](CompareRow& r, double v) { r.summary.peak_moment_Nm = v; }},
    {"peak_thrust_N", false, true, [](const CompareRow& r) { return r.summary.peak_thrust_N; },
     [](CompareRow& r, double v) { r.summary.peak_thrust_N = v; }},
    {"rms_moment_Nm", false, true, [](const CompareRow& r) { return r.summary.rms_moment_Nm; },
     [](CompareRow& r, double v) { r.summary.rms_moment_Nm = v; }},
    {"rms_thrust_ddot_Nps2", false, true, [](const CompareRow& r) { return r.summary.rms_thrust_ddot_Nps2; },
     [](CompareRow& r, double v) { r.summary.rms_thrust_ddot_Nps2 = v; }},
    {"thrust_saturated_s", false, true, [](const CompareRow& r) { return r.summary.thrust_saturated_s; },
     [](CompareRow& r, double v) { r.summary.thrust_saturated_s = v; }},
    {"moment_saturated_s", false, true, [](const CompareRow& r) { return r.summary.moment_saturated_s; },
     [](CompareRow& r, double v) { r.summary.moment_saturated_s = v; }},
    {"infeasible_lookup_s", false, true, [](const CompareRow& r) { return r.summary.infeasible_lookup_s; },
     [](CompareRow& r, double v) { r.summary.infeasible_lookup_s = v; }},
    {"fallback_lookup_s", false, true, [](const CompareRow& r) { return static_cast<double>(r.summary.fallback_steps) * r.dt_s; },
     [](CompareRow& r, double v) { r.summary.fallback_steps = r.dt_s > 0 ? std::lround(v / r.dt_s) : 0; }},
    {"unconverged_lookup_s", false, true,
     [](const CompareRow& r) { return static_cast<double>(r.summary.unconverged_lookup_steps) * r.dt_s; },
     [](CompareRow& r, double v) { r.summary.unconverged_lookup_steps = r.dt_s > 0 ? std::lround(v / r.dt_s) : 0; }},
    {"lyapunov_increases", true, true, [](const CompareRow& r) { return static_cast<double>(r.summary.lyapunov_increases); },
     [](CompareRow& r, double v) { r.summary.lyapunov_increases = std::lround(v); }},
};

/// The text columns before the numbers; the outcome and the reason (quoted) come after them.
const char* const kNameColumns[] = {"scenario", "trajectory", "planform", "controller", "lookup", "plant",
                                    "lifting_line", "slipstream", "moment", "option", "tag"};
constexpr int kNameColumnCount = sizeof kNameColumns / sizeof kNameColumns[0];
const std::string& name_field(const CompareRow& r, int i) {
  const std::string* fields[] = {&r.scenario, &r.trajectory, &r.planform,   &r.controller, &r.lookup, &r.plant,
                                 &r.lifting_line, &r.slipstream, &r.moment, &r.option, &r.tag};
  return *fields[i];
}
std::string& name_field(CompareRow& r, int i) { return const_cast<std::string&>(name_field(std::as_const(r), i)); }

}  // namespace

std::string comparison_csv(const std::vector<CompareRow>& rows) {
  std::ostringstream os;
  for (const char* name : kNameColumns) os << name << ',';
  for (const NumberColumn& c : kNumberColumns) os << c.name << ',';
  os << "outcome,stop_reason\n";
  for (const CompareRow& r : rows) {
    for (int i = 0; i < kNameColumnCount; ++i) os << name_field(r, i) << ',';
    // A run that was lost or diverged has no meaningful peaks or errors (they may have overflowed): its
    // class and time say what happened, and its number columns other than the settings are empty.
    const bool stopped = !r.summary.result.completed();
    for (const NumberColumn& c : kNumberColumns) {
      if (stopped && c.measured) {
        os << ',';
        continue;
      }
      char cell[40];
      std::snprintf(cell, sizeof cell, c.integer ? "%.0f" : "%.6g", c.get(r));
      os << cell << ',';
    }
    os << to_string(r.summary.outcome) << ',';
    // The reason is free text: quoted, with any quote doubled (RFC 4180).
    std::string reason = r.summary.result.reason;
    for (std::size_t p = reason.find('"'); p != std::string::npos; p = reason.find('"', p + 2)) reason.insert(p, "\"");
    os << '"' << reason << "\"\n";
  }
  return os.str();
}

std::vector<CompareRow> read_comparison_csv(const std::string& path) {
  const io::CsvFile csv(path);
  std::vector<std::size_t> name_index, number_index;
  for (const char* name : kNameColumns) name_index.push_back(csv.column(name));
  for (const NumberColumn& c : kNumberColumns) number_index.push_back(csv.column(c.name));
  const std::size_t reason_index = csv.column("stop_reason"), outcome_index = csv.column("outcome");
  std::vector<CompareRow> rows;
  for (std::size_t r = 0; r < csv.size(); ++r) {
    CompareRow row;
    for (int i = 0; i < kNameColumnCount; ++i) name_field(row, i) = csv.text(r, name_index[i]);
    row.summary.outcome = parse_outcome(csv.text(r, outcome_index), path + ": outcome");
    const bool stopped = row.summary.outcome == Outcome::kLost || row.summary.outcome == Outcome::kDiverged;
    row.summary.result.termination = row.summary.outcome == Outcome::kDiverged ? Termination::kDiverged
                                     : stopped                                 ? Termination::kLost
                                                                               : Termination::kCompleted;
    for (std::size_t k = 0; k < number_index.size(); ++k) {
      if (stopped && kNumberColumns[k].measured) continue;
      kNumberColumns[k].set(row, csv.number(r, number_index[k]));
    }
    row.summary.result.reason = csv.text(r, reason_index);
    rows.push_back(std::move(row));
  }
  if (rows.empty()) throw InputError(path, 0, "", "no runs in the metrics file");
  return rows;
}

std::string comparison_markdown(const std::vector<CompareRow>& rows) {
  std::ostringstream os;
  os << "| scenario | planform | controller | look-up | plant | lifting line / slipstream | moment | option | case | RMS position "
        "error (m) | max position error (m) | "
        "RMS after transient (m) | max attitude error after transient (deg) | peak rate (rad/s) | peak angular "
        "acceleration (rad/s^2) | peak moment (N m) | peak thrust (N) | thrust / moment saturated (s) | infeasible "
        "look-up (s) | outcome |\n"
        "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const CompareRow& r : rows) {
    const RunSummary& s = r.summary;
    os << "| " << r.scenario << " | " << r.planform << " | " << r.controller << " | " << r.lookup << " | " << r.plant << " | " << r.lifting_line
       << " / " << r.slipstream << " | " << r.moment << " | " << r.option << " | " << (r.tag.empty() ? "-" : r.tag) << " | ";
    if (!s.result.completed()) {
      // Lost or diverged: the class and the time say what happened; the peaks are not numbers to compare.
      os << "- | - | - | - | - | - | - | - | - | - | " << outcome_text(s) << " |\n";
      continue;
    }
    os << format("%.3g", s.rms_position_error_m) << " | " << format("%.3g", s.max_position_error_m) << " | "
       << format("%.3g", s.rms_position_error_after_transient_m) << " | "
       << format("%.3g", s.max_attitude_error_after_transient_rad * math::kDegreesPerRadian) << " | "
       << format("%.3g", s.peak_angular_rate_radps) << " | " << format("%.3g", s.peak_angular_acceleration_radps2)
       << " | " << format("%.3g", s.peak_moment_Nm) << " | " << format("%.3g", s.peak_thrust_N) << " | "
       << format("%.3g", s.thrust_saturated_s) << " / " << format("%.3g", s.moment_saturated_s) << " | "
       << format("%.3g", s.infeasible_lookup_s) << " | " << outcome_text(s) << " |\n";
  }
  return os.str();
}

}  // namespace aerobat::simulation
