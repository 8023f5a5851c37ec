#include "aerobat/simulation/scenario.h"

#include "aerobat/dynamics/balance.h"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <ostream>

#include "aerobat/aero/coefficients.h"
#include "aerobat/control/controller_parameters.h"
#include "aerobat/error.h"
#include "aerobat/aero/coefficients_file.h"
#include "aerobat/io/yaml_reader.h"
#include "aerobat/math/scalar.h"

namespace aerobat::simulation {

namespace yaml = io::yaml;

namespace {

constexpr double kSpeedOfSound_mps = 340.0;  ///< at sea level, 15 deg C (rounded)
/// The largest initial position offset read before the aircraft is known [m]: the loss distance of a
/// 20 m span (50 spans); run_scenario checks the offset again against the aircraft's own bound.
constexpr double kMaxInitialOffset_m = 1000.0;

std::string resolve(const std::string& scenario_file, const std::string& path) {
  const std::filesystem::path p(path);
  if (p.is_absolute() || scenario_file.empty()) return path;
  return (std::filesystem::path(scenario_file).parent_path() / p).lexically_normal().string();
}

std::shared_ptr<const control::Trajectory> read_trajectory(const yaml::Field& field) {
  const yaml::Map probe(field, {"type", "centre_m", "radius_m", "rate_radps", "climb_mps", "duration_s", "from_m",
                                "to_m", "beta_deg", "end_s", "first_m", "side_m", "transition_s", "waypoints"});
  const std::string type = yaml::name(probe.required("type"));
  if (type == "helix") {
    probe.restrict_to({"type", "centre_m", "radius_m", "rate_radps", "climb_mps", "duration_s"}, "a helix");
    if (!(yaml::finite(probe.required("rate_radps")) != 0.0)) probe.required("rate_radps").fail("must be non-zero");
    return std::make_shared<control::HelixTrajectory>(
        yaml::vector3(probe.required("centre_m")), yaml::positive(probe.required("radius_m")),
        yaml::finite(probe.required("rate_radps")), yaml::finite_or(probe, "climb_mps", 0.0),
        yaml::positive(probe.required("duration_s")));
  }
  if (type == "hover_to_hover") {
    probe.restrict_to({"type", "from_m", "to_m", "beta_deg", "end_s"}, "a hover-to-hover trajectory");
    const double end = yaml::finite_or(probe, "end_s", 14.0);
    if (!(end >= 8.0)) probe.required("end_s").fail("must be >= 8 (hover from 8 s on)");
    return control::hover_to_hover_trajectory(yaml::vector3(probe.required("from_m")),
                                              yaml::vector3(probe.required("to_m")),
                                              yaml::finite_or(probe, "beta_deg", 0.0) * math::kRadiansPerDegree, end);
  }
  if (type == "four_point_hover") {
    probe.restrict_to({"type", "first_m", "side_m", "transition_s"}, "a four-point hover");
    const double transition = yaml::optional_positive(probe, "transition_s").value_or(5.0);
    return control::four_point_hover_trajectory(yaml::vector3(probe.required("first_m")),
                                                yaml::positive(probe.required("side_m")), transition);
  }
  if (type == "waypoints") {
    probe.restrict_to({"type", "waypoints"}, "a waypoint trajectory");
    std::vector<control::Waypoint> points;
    for (const yaml::Field& w : yaml::sequence(probe.required("waypoints"), 1, "waypoints")) {
      const yaml::Map m(w, {"p_m", "beta_deg", "hold_s", "transition_s"});
      control::Waypoint p;
      p.p_I_m = yaml::vector3(m.required("p_m"));
      p.beta_rad = yaml::finite_or(m, "beta_deg", 0.0) * math::kRadiansPerDegree;
      p.hold_s = yaml::finite_or(m, "hold_s", 0.0);
      if (!(p.hold_s >= 0.0)) m.required("hold_s").fail("must be >= 0");
      p.transition_s = yaml::optional_positive(m, "transition_s").value_or(control::Waypoint{}.transition_s);
      points.push_back(p);
    }
    return control::waypoint_trajectory(points);
  }
  probe.required("type").fail("unknown trajectory type; " +
                              yaml::suggest(type, {"helix", "hover_to_hover", "four_point_hover", "waypoints"}));
}

/// The back-stepping controller's keys in the `controller` section: its gains (ControllerGains,
/// control::kBacksteppingParameters), then moment_feedforward.
const std::vector<std::string> kBacksteppingGainKeys = [] {
  std::vector<std::string> keys;
  for (const control::BacksteppingParameter& p : control::kBacksteppingParameters) keys.emplace_back(p.key);
  keys.emplace_back("moment_feedforward");
  return keys;
}();
/// Every key of the `controller` section, in the order an unknown key's message lists them.
const std::vector<std::string> kControllerKeys = [] {
  std::vector<std::string> keys = {"law", "lqr"};
  keys.insert(keys.end(), kBacksteppingGainKeys.begin(), kBacksteppingGainKeys.end());
  keys.emplace_back("identity_frame_below_mps");
  return keys;
}();

/// A scenario's section law (the plant's or the controller's): any but `table`, whose file a scenario
/// cannot give (the planform's solver.section_table belongs to the planform's own law).
geometry::SectionLawKind scenario_section_law(const yaml::Field& field) {
  const auto law = yaml::choice<geometry::SectionLawKind>(field, geometry::section_law_names(), "section law");
  if (law == geometry::SectionLawKind::kTable) {
    field.fail("a scenario cannot give the table law's file: set solver.section_law: table and solver.section_table in the "
               "planform instead");
  }
  return law;
}

/// The controller_fit block: the section law and the envelope of the controller's refitted constants.
void read_controller_fit(const yaml::Field& field, Scenario& s) {
  const yaml::Map m(field, {"section_law", "max_alpha_deg"});
  s.controller_refit = true;
  if (const auto k = m.optional("section_law")) s.controller_section_law = scenario_section_law(*k);
  if (const auto f = m.optional("max_alpha_deg")) {
    const double deg = yaml::finite(*f);
    // The fit steps 1 deg from 0; eq. A.46 needs two angles with sin 2a != 0 (1 and 2 deg at least);
    // above 90 deg there is nothing to fit.
    if (!(deg >= 2.0 && deg <= 90.0)) f->fail("must lie in [2, 90] deg (the fit needs two angles with sin 2a != 0)");
    s.controller_fit_max_alpha_rad = deg * math::kRadiansPerDegree;
  }
}

/// The LQR's Bryson maxima (control::LqrWeights), `controller.lqr`; the attitude in degrees as the
/// estimator's noise is.
void read_lqr_weights(const yaml::Field& field, control::LqrWeights& w) {
  yaml::Keys keys;
  for (const control::LqrParameter& p : control::kLqrParameters) keys.emplace_back(p.key);
  const yaml::Map m(field, keys);
  // Those in the member's own unit first, then the converted ones (the attitude's degrees): the order
  // the maxima have always been checked in, so that a file with two bad ones is told of the same one.
  for (const bool converted : {false, true}) {
    for (const control::LqrParameter& p : control::kLqrParameters) {
      if ((p.to_member != 1.0) != converted) continue;
      if (const auto f = m.optional(p.key)) p.set(w, yaml::positive(*f));
    }
  }
}

/// The `controller` section: the law, then its own parameters (the other law's are refused, so that a
/// gain never silently does nothing).
void read_controller(const yaml::Field& field, Scenario& s) {
  const yaml::Map m(field, kControllerKeys);
  if (const auto f = m.optional("law")) {
    s.controller_law = yaml::choice<control::ControllerLaw>(*f, control::controller_law_names(), "controller law");
  }
  if (const auto f = m.optional("identity_frame_below_mps")) s.identity_frame_below_mps = yaml::positive(*f);
  if (s.controller_law != control::ControllerLaw::kBackstepping) {
    for (const std::string& key : kBacksteppingGainKeys) {
      if (const auto f = m.optional(key)) {
        f->fail(std::string("is an option of the backstepping controller, not of controller.law ") +
                control::to_string(s.controller_law));
      }
    }
  }
  if (const auto f = m.optional("lqr")) {
    if (s.controller_law != control::ControllerLaw::kLqr) {
      f->fail(std::string("holds the lqr controller's weights, not those of controller.law ") +
              control::to_string(s.controller_law));
    }
    read_lqr_weights(*f, s.lqr_weights);
  }
  control::ControllerGains& g = s.gains;
  if (const auto f = m.optional("moment_feedforward")) {
    const std::string v = yaml::name(*f);
    if (v != "true" && v != "false") f->fail("expected true or false");
    s.moment_feedforward = v == "true";
  }
  for (const control::BacksteppingParameter& p : control::kBacksteppingParameters) {
    if (const auto f = m.optional(p.key)) p.set(g, yaml::positive(*f));
  }
}

void read_noise(const yaml::Field& field, EstimatorNoise& n) {
  const yaml::Map m(field, {"position_m", "velocity_mps", "attitude_deg", "rate_radps", "seed"});
  auto non_negative = [&](const char* key, double fallback) {
    const auto f = m.optional(key);
    if (!f) return fallback;
    const double v = yaml::finite(*f);
    if (!(v >= 0.0)) f->fail("must be >= 0");
    return v;
  };
  n.position_m = non_negative("position_m", 0.0);
  n.velocity_mps = non_negative("velocity_mps", 0.0);
  n.attitude_rad = non_negative("attitude_deg", 0.0) * math::kRadiansPerDegree;
  n.rate_radps = non_negative("rate_radps", 0.0);
  if (const auto s = m.optional("seed")) n.seed = static_cast<unsigned>(yaml::integer(*s, 0, 2147483647));
}

const std::vector<std::string> kSimulationKeys = {
    "dt_s", "duration_s", "initial_offset_m", "initial_velocity_mps", "initial_attitude_deg", "control_at_stages",
    "saturate_thrust", "max_moment_Nm", "transient_s", "divergence_position_m", "divergence_rate_radps", "log_every",
    "log_measured", "stop_when_lost"};

void read_outcome(const yaml::Field& field, OutcomeThresholds& t) {
  const std::pair<const char*, std::optional<double>*> entries[] = {
      {"tracked_rms_position_m", &t.tracked_rms_position_m}, {"tracked_max_attitude_deg", &t.tracked_max_attitude_deg},
      {"lost_attitude_s", &t.lost_attitude_s},               {"lost_limit_s", &t.lost_limit_s},
      {"lost_thrust_multiple", &t.lost_thrust_multiple},
      {"lost_moment_multiple", &t.lost_moment_multiple},     {"lost_position_m", &t.lost_position_m},
      {"lost_rate_radps", &t.lost_rate_radps}};
  std::vector<std::string> keys;
  for (const auto& e : entries) keys.push_back(e.first);
  const yaml::Map m(field, keys);
  for (const auto& [key, target] : entries) {
    if (const auto f = m.optional(key)) *target = yaml::positive(*f);
  }
}

double unit_interval(const yaml::Field& f) {
  const double v = yaml::finite(f);
  if (!(v >= 0.0 && v <= 1.0)) f.fail("must lie in [0, 1]");
  return v;
}

void read_simulation(const yaml::Field& field, Scenario& s) {
  const yaml::Map m(field, kSimulationKeys);
  if (const auto f = m.optional("dt_s")) {
    s.options.dt_s = yaml::positive(*f);
    if (!(s.options.dt_s <= 0.05)) f->fail("must be <= 0.05 s");
  }
  if (const auto f = m.optional("duration_s")) s.options.duration_s = yaml::positive(*f);
  // The older names of the two stopping bounds of the outcome classes (outcome.lost_position_m, lost_rate_radps).
  if (const auto f = m.optional("divergence_position_m")) s.outcome.lost_position_m = yaml::positive(*f);
  if (const auto f = m.optional("divergence_rate_radps")) s.outcome.lost_rate_radps = yaml::positive(*f);
  // Plausibility of the initial offsets (issue 13: -1e308 m gave an "attitude blow-up" with -nan): an
  // offset beyond the loss distance is a run that was lost before it started (checked here when the
  // bound is given, and in run_scenario against the bound that scales with the span otherwise); a speed
  // above that of sound is outside every model here (all incompressible); a rotation of more than
  // 180 deg is the same as a smaller one the other way.
  if (const auto f = m.optional("initial_offset_m")) {
    s.options.initial_position_offset_m = yaml::vector3(*f);
    const double bound_m = s.outcome.lost_position_m.value_or(kMaxInitialOffset_m);
    if (!(s.options.initial_position_offset_m.norm() < bound_m)) {
      char limit[96];
      std::snprintf(limit, sizeof limit, "must be shorter than the loss distance lost_position_m (%g m)", bound_m);
      f->fail(limit);
    }
  }
  if (const auto f = m.optional("initial_velocity_mps")) {
    s.options.initial_velocity_offset_I_mps = yaml::vector3(*f);
    if (!(s.options.initial_velocity_offset_I_mps.norm() <= kSpeedOfSound_mps)) {
      f->fail("must be at most the speed of sound (340 m/s): the models are incompressible");
    }
  }
  if (const auto f = m.optional("initial_attitude_deg")) {
    s.options.initial_attitude_offset_B_rad = yaml::vector3(*f) * math::kRadiansPerDegree;
    if (!(s.options.initial_attitude_offset_B_rad.norm() <= math::kPi)) f->fail("must be a rotation of at most 180 deg");
  }
  auto flag = [&](const char* key, bool fallback) {
    const auto f = m.optional(key);
    if (!f) return fallback;
    const std::string v = yaml::name(*f);
    if (v == "true") return true;
    if (v == "false") return false;
    f->fail("expected true or false");
  };
  s.options.control_at_stages = flag("control_at_stages", false);
  s.saturate_thrust = flag("saturate_thrust", false);
  s.log_measured = flag("log_measured", false);
  if (const auto f = m.optional("max_moment_Nm")) {
    const Eigen::Vector3d limit = yaml::vector3(*f);
    if (!((limit.array() > 0.0).all())) f->fail("every limit must be > 0");
    s.max_moment_B_Nm = limit;
  }
  if (const auto f = m.optional("transient_s")) s.transient_s = yaml::finite(*f);
  s.options.stop_when_lost = flag("stop_when_lost", true);
  if (const auto f = m.optional("log_every")) s.log_every = yaml::integer(*f, 1, 1000000);
}

}  // namespace

void check_step_count(const ClosedLoopOptions& o, const std::string& source, const std::string& field) {
  const double steps = o.duration_s / o.dt_s;
  if (!(steps >= 1.0 && steps <= kMaxSteps)) {
    char value[96];
    std::snprintf(value, sizeof value, "duration_s %g / dt_s %g = %g", o.duration_s, o.dt_s, steps);
    throw InputError(source, 0, field, "the run must have between 1 and 10^8 steps", value);
  }
}

const io::NameTable<PlantKind>& plant_names() {
  static const io::NameTable<PlantKind> table = {{"simple", PlantKind::kSimple},
                                                 {"finite_section", PlantKind::kFiniteSection},
                                                 {"finite_section_no_omega", PlantKind::kFiniteSectionNoOmega},
                                                 {"finite_section_no_wake", PlantKind::kFiniteSectionNoWake}};
  return table;
}

const char* to_string(PlantKind kind) { return io::name_of(plant_names(), kind).c_str(); }

PlantKind parse_plant(const std::string& name, const std::string& field) {
  return io::parse_name(plant_names(), name, field, "plant");
}

dynamics::MomentPremise parse_moment_premise(const std::string& name, const std::string& field) {
  return io::parse_name(dynamics::moment_premise_names(), name, field, "moment premise");
}

Scenario parse_scenario(const std::string& text, const std::string& source) {
  const yaml::Field root(yaml::load_document(text, source, "scenario", "a scenario file"), "", source);
  const yaml::Map m(root, {"scenario", "planform", "coefficients", "plant", "lifting_line", "slipstream",
                           "section_law", "strip_normal_force", "controller_fit", "lookup", "moment",
                           "rate_factor_in_wash", "rate_factor_out_of_wash", "trajectory", "controller", "estimator",
                           "simulation", "outcome"});
  Scenario s;
  s.source_file = source;
  s.name = yaml::name(m.required("scenario"));
  s.planform_path = resolve(source, yaml::name(m.required("planform")));
  if (const auto c = m.optional("coefficients")) s.coefficients_path = resolve(source, yaml::name(*c));
  if (const auto p = m.optional("plant")) {
    s.plant = yaml::choice<PlantKind>(*p, plant_names(), "plant");
  }
  if (const auto k = m.optional("lifting_line")) {
    s.lifting_line = yaml::choice<geometry::LiftingLineKind>(*k, geometry::lifting_line_names(), "lifting line");
  }
  if (const auto k = m.optional("slipstream")) {
    s.slipstream = yaml::choice<dynamics::SlipstreamModel>(*k, dynamics::slipstream_names(), "slipstream");
  }
  if (const auto k = m.optional("section_law")) s.section_law = scenario_section_law(*k);
  if (const auto k = m.optional("strip_normal_force")) {
    s.strip_normal_force =
        yaml::choice<dynamics::StripNormalForce>(*k, dynamics::strip_normal_force_names(), "strip normal force");
  }
  if (const auto f = m.optional("controller_fit")) read_controller_fit(*f, s);
  if (const auto l = m.optional("lookup")) {
    io::NameTable<std::string> rules;
    for (const std::string& rule : control::lookup_rule_names()) rules.push_back({rule, rule});
    s.lookup = yaml::choice<std::string>(*l, rules, "look-up rule");
  }
  if (const auto p = m.optional("moment")) {
    s.moment = yaml::choice<dynamics::MomentPremise>(*p, dynamics::moment_premise_names(), "moment premise");
  }
  if (const auto f = m.optional("rate_factor_in_wash")) s.rate_factor_in_wash = unit_interval(*f);
  if (const auto f = m.optional("rate_factor_out_of_wash")) s.rate_factor_out_of_wash = unit_interval(*f);
  if (const auto o = m.optional("outcome")) read_outcome(*o, s.outcome);
  s.trajectory = read_trajectory(m.required("trajectory"));
  s.options.duration_s = s.trajectory->duration_s();
  if (const auto g = m.optional("controller")) {
    read_controller(*g, s);
    if (s.identity_frame_below_mps > 0.0 && s.lookup != "coordinated") {
      yaml::Map(*g, kControllerKeys).required("identity_frame_below_mps").fail("is an option of the coordinated look-up rule only");
    }
  }
  if (const auto e = m.optional("estimator")) read_noise(*e, s.noise);
  if (const auto sim = m.optional("simulation")) {
    read_simulation(*sim, s);
    if (s.options.control_at_stages && s.noise.any()) {
      yaml::Map(*sim, kSimulationKeys)
          .required("control_at_stages")
          .fail("the controller then sees the true state: it cannot be combined with estimator noise");
    }
  }
  check_step_count(s.options, source, "simulation");
  return s;
}

Scenario load_scenario(const std::string& path) { return parse_scenario(yaml::read_text_file(path), path); }

namespace {

// One row of the log (simulation/log_schema.h holds the columns and their precision).
void write_row(std::ostream& os, const StepRecord& r, bool measured) {
  using C = LogColumn;
  const auto& s = measured ? r.measured : r.state;
  const Eigen::Quaterniond qd(r.control.lookup.R_d);
  const Eigen::Vector3d e = r.state.p_I_m - r.reference.p_I[0];  // true position error
  LogRow row;
  row.set(C::t_s, r.t_s);
  row.set(C::x_m, s.p_I_m.x());
  row.set(C::y_m, s.p_I_m.y());
  row.set(C::z_m, s.p_I_m.z());
  row.set(C::qw, s.q_IB.w());
  row.set(C::qx, s.q_IB.x());
  row.set(C::qy, s.q_IB.y());
  row.set(C::qz, s.q_IB.z());
  row.set(C::u_B_mps, s.v_B_mps.x());
  row.set(C::v_B_mps, s.v_B_mps.y());
  row.set(C::w_B_mps, s.v_B_mps.z());
  row.set(C::p_radps, s.w_B_radps.x());
  row.set(C::q_radps, s.w_B_radps.y());
  row.set(C::r_radps, s.w_B_radps.z());
  row.set(C::thrust_N, r.thrust_N);
  row.set(C::thrust_rate_Nps, r.thrust_rate_Nps);
  row.set(C::ref_x_m, r.reference.p_I[0].x());
  row.set(C::ref_y_m, r.reference.p_I[0].y());
  row.set(C::ref_z_m, r.reference.p_I[0].z());
  row.set(C::ref_vx_mps, r.reference.p_I[1].x());
  row.set(C::ref_vy_mps, r.reference.p_I[1].y());
  row.set(C::ref_vz_mps, r.reference.p_I[1].z());
  row.set(C::ref_beta_deg, r.reference.beta_rad[0] / math::kRadiansPerDegree);
  row.set(C::err_x_m, e.x());
  row.set(C::err_y_m, e.y());
  row.set(C::err_z_m, e.z());
  row.set(C::err_m, e.norm());
  row.set(C::att_err_deg, r.control.attitude_error_rad.norm() / math::kRadiansPerDegree);
  row.set(C::qd_w, qd.w());
  row.set(C::qd_x, qd.x());
  row.set(C::qd_y, qd.y());
  row.set(C::qd_z, qd.z());
  row.set(C::moment_x_Nm, r.control.moment_B_Nm.x());
  row.set(C::moment_y_Nm, r.control.moment_B_Nm.y());
  row.set(C::moment_z_Nm, r.control.moment_B_Nm.z());
  row.set(C::thrust_ddot_Nps2, r.control.thrust_ddot_Nps2);
  row.set(C::lyapunov, r.control.lyapunov);
  row.set(C::lyapunov_rate, r.control.lyapunov_rate);
  row.set(C::lookup_feasible, r.control.lookup.feasible);
  row.set(C::lookup_fallback, r.control.lookup.fallback);
  row.set(C::lookup_converged, r.control.lookup.converged);
  row.set(C::wdot_x_radps2, r.w_dot_B_radps2.x());
  row.set(C::wdot_y_radps2, r.w_dot_B_radps2.y());
  row.set(C::wdot_z_radps2, r.w_dot_B_radps2.z());
  row.set(C::wdot_radps2, r.w_dot_B_radps2.norm());
  os << row.csv();
}

}  // namespace

/// The rounding slack of the controller's fit envelope: max_alpha_deg = 20 keeps 20 deg.
constexpr double kEnvelopeSlack_rad = 1e-12;

geometry::LiftingLineKind plant_lifting_line(const Scenario& sc, const geometry::Planform& planform) {
  return sc.lifting_line.value_or(planform.solver.lifting_line);
}

geometry::SectionLawKind plant_section_law(const Scenario& sc, const geometry::Planform& planform) {
  return sc.section_law.value_or(planform.solver.section_law);
}

geometry::SectionLawKind controller_section_law(const Scenario& sc, const geometry::Planform& planform) {
  return sc.controller_section_law.value_or(planform.solver.section_law);
}

ScenarioModels load_models(const Scenario& sc) {
  ScenarioModels models{geometry::load_planform(sc.planform_path), {}, std::nullopt, std::nullopt};
  const geometry::Planform& planform = models.planform;
  if (!planform.mass || !planform.propeller) {
    throw InputError(sc.planform_path, 0, planform.mass ? "propeller" : "mass_properties",
                     "the closed loop needs the planform's mass_properties and propeller sections");
  }
  const bool tabulated = sc.plant != PlantKind::kSimple && sc.strip_normal_force == dynamics::StripNormalForce::kTabulated;
  if (sc.coefficients_path.empty()) {
    models.constants = aero::compute_constants(planform);
  } else {
    if (tabulated) {
      // A file holds no table, and refitting the planform need not give the file's k (another --stations,
      // section law or an identified file share the fingerprint): refused rather than replaced.
      throw InputError(sc.source_file, 0, "strip_normal_force",
                       "tabulated strips need the lifting line's own station normal force, which the coefficients "
                       "file '" + sc.coefficients_path + "' does not hold: leave out `coefficients` to fit in memory");
    }
    models.constants = aero::load_coefficients(sc.coefficients_path);
    aero::check_coefficients_match(models.constants, planform, sc.coefficients_path);
  }
  // A study moves the CG (balance.h), from the planform's own constants whatever the options below fit.
  dynamics::resolve_mass_study(models.planform, models.constants);
  // The plant's constants: another lifting line or section law (a planform's table belongs to its table law).
  geometry::Planform plant = planform;
  plant.solver.lifting_line = plant_lifting_line(sc, planform);
  plant.solver.section_law = plant_section_law(sc, planform);
  if (plant.solver.section_law != planform.solver.section_law) plant.solver.section_table.reset();
  if (plant.solver.lifting_line != planform.solver.lifting_line || plant.solver.section_law != planform.solver.section_law) {
    models.plant_constants = aero::compute_constants(plant);
  }
  if (sc.controller_refit) {
    geometry::Planform controller = planform;
    controller.solver.section_law = controller_section_law(sc, planform);
    if (controller.solver.section_law != planform.solver.section_law) controller.solver.section_table.reset();
    std::vector<double> envelope;
    for (int d = 0; d * math::kRadiansPerDegree <= sc.controller_fit_max_alpha_rad + kEnvelopeSlack_rad; ++d) {
      envelope.push_back(d * math::kPi / 180.0);
    }
    aero::AerodynamicConstants refitted = aero::compute_constants(controller, envelope);
    models.balance_constants = models.constants;
    if (!models.plant_constants) models.plant_constants = models.constants;
    models.constants = std::move(refitted);
  }
  return models;
}

RunSummary run_scenario(const Scenario& sc, std::ostream* log) { return run_scenario(sc, load_models(sc), {}, log); }

ScenarioModels apply_variant(const ScenarioModels& models, const AircraftVariant& variant) {
  ScenarioModels out = models;
  AEROBAT_ASSERT(out.planform.mass.has_value(), "apply_variant needs mass properties");
  if (!(variant.inertia_scale > 0.0) || !std::isfinite(variant.inertia_scale)) {
    throw InputError("", 0, "inertia_scale", "must be finite and > 0", std::to_string(variant.inertia_scale));
  }
  if (!std::isfinite(variant.cg_shift_x_m)) {
    throw InputError("", 0, "cg_shift_x_m", "must be finite", std::to_string(variant.cg_shift_x_m));
  }
  out.planform.mass->inertia_B_kg_m2 *= variant.inertia_scale;
  out.planform.mass->cg_B_m.x() += variant.cg_shift_x_m;
  if (variant.static_margin_mac) {
    if (!std::isfinite(*variant.static_margin_mac)) {
      throw InputError("", 0, "static_margin_mac", "must be finite", std::to_string(*variant.static_margin_mac));
    }
    geometry::MassStudy study;
    study.static_margin_mac = *variant.static_margin_mac;
    out.planform.mass_study = study;
    dynamics::resolve_mass_study(out.planform, out.balance_constants ? *out.balance_constants : out.constants);
  }
  return out;
}

namespace {

/// The absolute part of a Lyapunov increase (beside kLyapunovIncreaseRelative): V = 0 staying 0 is none.
constexpr double kLyapunovFloor = 1e-300;
/// The floor on a run's wall time in its real-time factor [s]: a run too short for the clock is not
/// infinitely fast.
constexpr double kMinWallTime_s = 1e-12;

/// The run's class from how it ended and its errors after the transient (outcome.h).
Outcome classify(const RunSummary& s) {
  switch (s.result.termination) {
    case Termination::kDiverged: return Outcome::kDiverged;
    case Termination::kLost: return Outcome::kLost;
    case Termination::kCompleted: break;
  }
  // A run flown on a look-up that did not converge tracked no solution of the force balance at those steps.
  const bool tracked = s.unconverged_lookup_steps == 0 && s.rms_position_error_after_transient_m <= OutcomeThresholds::get(s.thresholds.tracked_rms_position_m) &&
                       s.max_attitude_error_after_transient_rad * (180.0 / math::kPi) <=
                           OutcomeThresholds::get(s.thresholds.tracked_max_attitude_deg);
  return tracked ? Outcome::kTracked : Outcome::kDegraded;
}

}  // namespace

RunSummary run_scenario(const Scenario& sc, const ScenarioModels& models, const PlantPerturbation& perturbation,
                        std::ostream* log) {
  const geometry::Planform& planform = models.planform;
  const aero::AerodynamicConstants& constants = models.constants;
  AEROBAT_ASSERT(planform.mass && planform.propeller, "run_scenario needs models from load_models");
  // The plant: the nominal aircraft with its parameters perturbed; the controller keeps the nominal ones.
  geometry::Planform plant_planform = planform;
  plant_planform.mass->mass_kg *= perturbation.mass_scale;
  plant_planform.mass->inertia_B_kg_m2 *= perturbation.inertia_scale;
  aero::AerodynamicConstants plant_constants = models.plant_constants ? *models.plant_constants : constants;
  plant_constants.simple.k_h_kg_m *= perturbation.k_h_scale;
  plant_constants.simple.k_hp_kg_m *= perturbation.k_hp_scale;
  plant_constants.simple.k_v_kg_m *= perturbation.k_v_scale;
  plant_constants.simple.k_vp_kg_m *= perturbation.k_vp_scale;
  for (aero::Strip& strip : plant_constants.strips) {
    const double scale =
        strip.plate == geometry::PlateKind::kHorizontal ? perturbation.k_h_scale : perturbation.k_v_scale;
    strip.k_cl *= scale;
    strip.k_F *= scale;
    if (scale != 1.0) {
      for (double& cn : strip.cn_at_alpha) cn *= scale;  // tabulated strips: the same scale on their table
    }
  }
  dynamics::VehicleOptions vehicle_options;
  vehicle_options.saturate_thrust = sc.saturate_thrust;
  vehicle_options.max_moment_B_Nm = sc.max_moment_B_Nm;
  vehicle_options.moment = sc.moment;
  std::shared_ptr<const dynamics::AeroModel> aero;
  if (sc.plant == PlantKind::kSimple) {
    aero = std::make_shared<dynamics::SimpleModel>(plant_constants.simple);
  } else {
    dynamics::FiniteSectionOptions fs;
    fs.angular_velocity_term = sc.plant != PlantKind::kFiniteSectionNoOmega;
    fs.wake_term = sc.plant != PlantKind::kFiniteSectionNoWake;
    fs.rate_factor_in_wash = sc.rate_factor_in_wash;
    fs.rate_factor_out_of_wash = sc.rate_factor_out_of_wash;
    fs.slipstream = sc.slipstream;
    fs.strip_normal_force = sc.strip_normal_force;
    aero = std::make_shared<dynamics::FiniteSectionModel>(plant_constants, plant_planform.mass->cg_B_m, fs,
                                                          &*plant_planform.propeller);
  }
  const dynamics::Vehicle plant(plant_planform, aero, vehicle_options);
  const control::ForceModel model{constants.simple, planform.air_density_kg_m3, planform.propeller->disc_area_m2(),
                                  planform.mass->mass_kg};
  const double max_thrust_N = planform.propeller->max_thrust_N, dt_s = sc.options.dt_s;
  std::unique_ptr<control::Controller> controller;
  std::unique_ptr<control::LookupRule> rule =
      control::make_lookup_rule(sc.lookup, sc.identity_frame_below_mps, planform.propeller->max_thrust_N);
  switch (sc.controller_law) {
    case control::ControllerLaw::kBackstepping: {
      auto backstepping = std::make_unique<control::BacksteppingController>(
          model, planform.mass->inertia_B_kg_m2, plant.propeller(), sc.gains, std::move(rule));
      if (sc.moment_feedforward) backstepping->set_moment_feedforward(aero);
      controller = std::move(backstepping);
      break;
    }
    case control::ControllerLaw::kLqr:
      controller = std::make_unique<control::LqrController>(
          control::LqrPlant{model, planform.mass->inertia_B_kg_m2, plant.propeller()}, control::LqrScheduleGrid{},
          sc.lqr_weights, std::move(rule));
      break;
  }
  Estimator estimator(sc.noise);

  RunSummary sum;
  sum.thresholds = sc.outcome.resolve(planform);
  if (!(sc.options.initial_position_offset_m.norm() < OutcomeThresholds::get(sum.thresholds.lost_position_m))) {
    throw InputError(sc.source_file, 0, "simulation.initial_offset_m",
                     "must be shorter than the loss distance lost_position_m (" +
                         std::to_string(OutcomeThresholds::get(sum.thresholds.lost_position_m)) + " m)",
                     std::to_string(sc.options.initial_position_offset_m.norm()) + " m");
  }
  ClosedLoopOptions options = sc.options;
  options.lost_position_m = OutcomeThresholds::get(sum.thresholds.lost_position_m);
  options.lost_rate_radps = OutcomeThresholds::get(sum.thresholds.lost_rate_radps);
  options.lost_attitude_s = OutcomeThresholds::get(sum.thresholds.lost_attitude_s);
  options.lost_limit_s = OutcomeThresholds::get(sum.thresholds.lost_limit_s);
  options.lost_thrust_N = OutcomeThresholds::get(sum.thresholds.lost_thrust_multiple) * max_thrust_N;
  options.lost_moment_Nm =
      OutcomeThresholds::get(sum.thresholds.lost_moment_multiple) * moment_authority_Nm(planform);
  double sum2 = 0.0, sum2_after = 0.0, moment2 = 0.0, thrust_ddot2 = 0.0, previous_V = std::numeric_limits<double>::infinity();
  long n = 0, n_after = 0, step = 0;
  if (log) {
    char provenance[512];
    std::snprintf(provenance, sizeof provenance,
                  "# aerobat simulation log: aircraft=%s; planform_fingerprint=%016llx; plant=%s; lookup=%s; dt_s=%.10g; "
                  "moment=%s; rate_factor_in_wash=%.6g; rate_factor_out_of_wash=%.6g; lifting_line=%s; slipstream=%s; "
                  "controller=%s\n",
                  planform.name.c_str(), static_cast<unsigned long long>(planform.fingerprint()), to_string(sc.plant),
                  sc.lookup.c_str(), sc.options.dt_s, dynamics::to_string(sc.moment), sc.rate_factor_in_wash,
                  sc.rate_factor_out_of_wash, geometry::to_string(plant_lifting_line(sc, planform)),
                  dynamics::to_string(sc.slipstream), control::to_string(sc.controller_law));
    *log << provenance << log_header();
  }
  const auto start = std::chrono::steady_clock::now();
  sum.result = run_closed_loop(plant, *controller, *sc.trajectory, estimator, options, [&](const StepRecord& r) {
    const double e = (r.state.p_I_m - r.reference.p_I[0]).norm();  // true error (the controller's sees the noise)
    sum2 += e * e;
    ++n;
    sum.max_position_error_m = std::max(sum.max_position_error_m, e);
    if (r.t_s >= sc.transient_s) {
      sum2_after += e * e;
      ++n_after;
      sum.max_position_error_after_transient_m = std::max(sum.max_position_error_after_transient_m, e);
      sum.max_attitude_error_after_transient_rad =
          std::max(sum.max_attitude_error_after_transient_rad, r.control.attitude_error_rad.norm());
    }
    sum.max_attitude_error_rad = std::max(sum.max_attitude_error_rad, r.control.attitude_error_rad.norm());
    const double wdot = r.w_dot_B_radps2.norm();
    sum.peak_angular_acceleration_radps2 = std::max(sum.peak_angular_acceleration_radps2, wdot);
    if (r.reference.p_I[1].norm() < kHoverSpeed_mps) {
      sum.peak_angular_acceleration_in_hover_radps2 = std::max(sum.peak_angular_acceleration_in_hover_radps2, wdot);
    }
    sum.peak_angular_rate_radps = std::max(sum.peak_angular_rate_radps, r.state.w_B_radps.norm());
    sum.peak_moment_Nm = std::max(sum.peak_moment_Nm, r.control.moment_B_Nm.norm());
    sum.peak_thrust_N = std::max(sum.peak_thrust_N, r.thrust_N);
    moment2 += r.control.moment_B_Nm.squaredNorm();
    thrust_ddot2 += r.control.thrust_ddot_Nps2 * r.control.thrust_ddot_Nps2;
    if (r.thrust_N < 0.0 || r.thrust_N > max_thrust_N) sum.thrust_saturated_s += dt_s;
    if (sc.max_moment_B_Nm && (r.control.moment_B_Nm.array().abs() > sc.max_moment_B_Nm->array()).any()) {
      sum.moment_saturated_s += dt_s;
    }
    if (!r.control.lookup.feasible) sum.infeasible_lookup_s += dt_s;
    if (r.control.lyapunov > previous_V * (1.0 + kLyapunovIncreaseRelative) + kLyapunovFloor) {
      ++sum.lyapunov_increases;
    }
    previous_V = r.control.lyapunov;
    sum.infeasible_steps += !r.control.lookup.feasible;
    sum.fallback_steps += r.control.lookup.fallback;
    sum.unconverged_lookup_steps += !r.control.lookup.converged;
    if (log && (step++ % sc.log_every) == 0) write_row(*log, r, sc.log_measured);
  });
  sum.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  sum.real_time_factor =
      static_cast<double>(sum.result.steps) * sc.options.dt_s / std::max(sum.wall_time_s, kMinWallTime_s);
  sum.rms_position_error_m = n ? std::sqrt(sum2 / static_cast<double>(n)) : 0.0;
  sum.rms_moment_Nm = n ? std::sqrt(moment2 / static_cast<double>(n)) : 0.0;
  sum.rms_thrust_ddot_Nps2 = n ? std::sqrt(thrust_ddot2 / static_cast<double>(n)) : 0.0;
  sum.rms_position_error_after_transient_m = n_after ? std::sqrt(sum2_after / static_cast<double>(n_after)) : 0.0;
  // A run that ends before its transient does has no after-transient error: it cannot count as tracked.
  if (n_after == 0) sum.rms_position_error_after_transient_m = std::numeric_limits<double>::infinity();
  sum.outcome = classify(sum);
  return sum;
}

}  // namespace aerobat::simulation
