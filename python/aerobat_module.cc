// The Python module aerobat._core (docs/python.md): planforms, sweeps, the fit, the simple and
// finite-section models and closed-loop simulation, with results as NumPy arrays. Every function runs
// the same library code as the command line, with the same defaults; errors keep the CLI's one-line
// message: InputError -> aerobat.InputError (a ValueError), NumericalError -> aerobat.NumericalError
// (an ArithmeticError).
#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <cmath>
#include <cstdlib>
#include <sstream>
#include <string>
#include <vector>

#include "aerobat/aero/coefficients.h"
#include "aerobat/aero/fit.h"
#include "aerobat/aero/sweep.h"
#include "aerobat/control/controller.h"
#include "aerobat/control/lookup.h"
#include "aerobat/io/range.h"
#include "aerobat/dynamics/aero_model.h"
#include "aerobat/dynamics/balance.h"
#include "aerobat/dynamics/propeller.h"
#include "aerobat/error.h"
#include "aerobat/geometry/planform.h"
#include "aerobat/io/data_dir.h"
#include "aerobat/simulation/compare.h"
#include "aerobat/simulation/scenario.h"

namespace py = pybind11;

namespace aerobat::python {

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDegPerRad = 180.0 / kPi;

template <typename T>
py::array_t<T> to_array(const std::vector<T>& v) {
  py::array_t<T> a(static_cast<py::ssize_t>(v.size()));
  auto m = a.template mutable_unchecked<1>();
  for (std::size_t i = 0; i < v.size(); ++i) m(static_cast<py::ssize_t>(i)) = v[i];
  return a;
}

py::object to_string_array(const std::vector<std::string>& v) {
  return py::module_::import("numpy").attr("array")(py::cast(v));
}

/// The angles in radians as the CLI computes them: "start:stop:step" or one angle through the CLI's own
/// parser; a sequence of degrees each checked and converted the same way (AlphaRange::angles_rad).
std::vector<double> alphas_rad(const py::object& alpha_deg) {
  if (py::isinstance<py::str>(alpha_deg)) return io::parse_alpha_range(alpha_deg.cast<std::string>(), "alpha_deg").angles_rad();
  std::vector<double> out;
  for (const py::handle item : alpha_deg) {
    const double a = item.cast<double>();
    if (!(a >= -90.0 && a <= 90.0)) {
      std::ostringstream value;
      value << a;
      throw InputError("", 0, "alpha_deg", "must be finite and within [-90, 90] deg", value.str());
    }
    out.push_back(a * (kPi / 180.0));
  }
  if (out.empty()) throw InputError("", 0, "alpha_deg", "must name at least one angle");
  return out;
}

/// The request `aerobat sweep` builds from its options: the library's aero::make_sweep_request on the
/// names read through the same tables (an empty name: the planform's setting).
aero::PlanformSweepRequest sweep_request(const geometry::Planform& planform, const py::object& alpha_deg,
                                         const std::string& solver, const std::string& section_law,
                                         const std::string& lifting_line, int stations, int fourier_terms,
                                         const std::string& section_table) {
  aero::SweepChoices choices;
  choices.section_table = section_table;
  choices.solver = io::parse_name(aero::solver_names(), solver, "solver", "solver");
  if (!section_law.empty()) {
    choices.section_law = io::parse_name(geometry::section_law_names(), section_law, "section_law", "section law");
  }
  if (!lifting_line.empty()) {
    choices.lifting_line = io::parse_name(geometry::lifting_line_names(), lifting_line, "lifting_line", "lifting line");
  }
  choices.stations = stations;
  choices.fourier_terms = fourier_terms;
  return aero::make_sweep_request(planform, choices, alphas_rad(alpha_deg));
}

/// The per-angle table of `aerobat sweep` (docs/cli.md), one NumPy array per column.
py::dict sweep(const geometry::Planform& planform, const py::object& alpha_deg, const std::string& solver,
               const std::string& section_law, const std::string& lifting_line, int stations, int fourier_terms,
               const std::string& plate, const std::string& section_table) {
  if (plate != "all" && plate != "horizontal" && plate != "vertical") {
    throw InputError("", 0, "plate", "must be all, horizontal or vertical", plate);
  }
  if (plate == "vertical" && !planform.vertical) {
    throw InputError(planform.source_file, 0, "plate", "the planform has no vertical plate", plate);
  }
  const aero::PlanformSweepRequest request =
      sweep_request(planform, alpha_deg, solver, section_law, lifting_line, stations, fourier_terms, section_table);
  std::vector<aero::PlateSweep> sweeps;
  {
    py::gil_scoped_release release;
    sweeps = aero::sweep_planform(planform, request);
  }
  std::vector<std::string> plates, status;
  std::vector<double> alpha, CL, CN, CDi, residual, change;
  std::vector<int> iterations;
  std::vector<bool> converged, checked, dependent, regularised;
  for (const aero::PlateSweep& s : sweeps) {
    const std::string kind = geometry::to_string(s.plate->kind);
    if (plate != "all" && kind != plate) continue;
    for (const aero::PlateSolution& sol : s.solutions) {
      plates.push_back(kind);
      alpha.push_back(sol.alpha_rad * kDegPerRad);
      CL.push_back(sol.CL);
      CN.push_back(sol.CN);
      CDi.push_back(sol.CDi);
      converged.push_back(sol.converged());
      status.push_back(aero::to_string(sol.status));
      iterations.push_back(sol.iterations);
      residual.push_back(sol.residual);
      checked.push_back(sol.resolution_checked);
      dependent.push_back(sol.resolution_dependent);
      change.push_back(sol.resolution_change);
      regularised.push_back(sol.regularised);
    }
  }
  const auto bools = [](const std::vector<bool>& v) {
    py::array_t<bool> a(static_cast<py::ssize_t>(v.size()));
    auto m = a.mutable_unchecked<1>();
    for (std::size_t i = 0; i < v.size(); ++i) m(static_cast<py::ssize_t>(i)) = v[i];
    return a;
  };
  py::dict d;
  d["plate"] = to_string_array(plates);
  d["alpha_deg"] = to_array(alpha);
  d["CL"] = to_array(CL);
  d["CN"] = to_array(CN);
  d["CDi"] = to_array(CDi);
  d["converged"] = bools(converged);
  d["status"] = to_string_array(status);
  d["iterations"] = to_array(iterations);
  d["residual"] = to_array(residual);
  d["resolution_checked"] = bools(checked);
  d["resolution_dependent"] = bools(dependent);
  d["resolution_change"] = to_array(change);
  d["regularised"] = bools(regularised);
  return d;
}

/// What `aerobat fit` computes (apps/aerobat/cli/lifting_line_commands.cc, run_fit): the sweep of its options,
/// then each plate's fit, as a dict.
py::dict fit(const geometry::Planform& planform, const py::object& alpha_deg, const std::string& solver,
             const std::string& section_law, const std::string& lifting_line, int stations, int fourier_terms,
             const std::string& section_table) {
  const aero::PlanformSweepRequest request =
      sweep_request(planform, alpha_deg, solver, section_law, lifting_line, stations, fourier_terms, section_table);
  std::vector<aero::PlateCoefficients> plates;
  {
    py::gil_scoped_release release;
    for (const aero::PlateSweep& s : aero::sweep_planform(planform, request)) {
      plates.push_back(aero::fit_plate(planform, *s.plate, s.solutions));
    }
  }
  const aero::AerodynamicConstants constants = aero::collect_constants(planform, plates);
  py::list plate_list;
  for (const aero::PlateCoefficients& c : plates) {
    py::dict p;
    p["plate"] = geometry::to_string(c.plate);
    p["area_m2"] = c.area_m2;
    p["span_m"] = c.span_m;
    p["k"] = c.fit.k_closed_form;
    p["k_least_squares"] = c.fit.k_least_squares;
    p["k_standard_error"] = c.fit.k_standard_error;
    p["rms_residual"] = c.fit.rms_residual;
    p["angles"] = c.fit.angles;
    p["angles_flagged"] = c.angles_flagged;
    p["angles_unconverged"] = c.angles_unconverged;
    p["k_F"] = c.k_F;
    p["K_total_kg_m"] = c.K_total_kg_m;
    p["K_out_wake_kg_m"] = c.K_out_wake_kg_m;
    p["K_in_wake_kg_m"] = c.K_in_wake_kg_m;
    plate_list.append(p);
  }
  // k_h.. are k times geometric factors (area, density, wake split: eqs. 2.11, 2.12), so each carries the
  // relative standard error of its plate's k.
  const auto relative_error = [](const aero::PlateCoefficients& c) {
    return c.fit.k_closed_form != 0.0 ? c.fit.k_standard_error / std::abs(c.fit.k_closed_form) : 0.0;
  };
  const aero::PlateCoefficients& h = plates.front();
  const aero::PlateCoefficients* v = plates.size() > 1 ? &plates[1] : nullptr;
  py::dict d;
  d["aircraft"] = constants.aircraft;
  d["k_h_kg_m"] = constants.simple.k_h_kg_m;
  d["k_hp_kg_m"] = constants.simple.k_hp_kg_m;
  d["k_v_kg_m"] = constants.simple.k_v_kg_m;
  d["k_vp_kg_m"] = constants.simple.k_vp_kg_m;
  d["k_h_standard_error_kg_m"] = constants.simple.k_h_kg_m * relative_error(h);
  d["k_hp_standard_error_kg_m"] = constants.simple.k_hp_kg_m * relative_error(h);
  d["k_v_standard_error_kg_m"] = v ? constants.simple.k_v_kg_m * relative_error(*v) : 0.0;
  d["k_vp_standard_error_kg_m"] = v ? constants.simple.k_vp_kg_m * relative_error(*v) : 0.0;
  d["plates"] = plate_list;
  d["constants"] = constants;
  return d;
}

Eigen::Vector3d vector3(const py::object& o, const char* field) {
  std::vector<double> v = o.cast<std::vector<double>>();
  if (v.size() != 3) throw InputError("", 0, field, "must have 3 components", std::to_string(v.size()));
  for (double x : v) {
    if (!std::isfinite(x)) throw InputError("", 0, field, "must be finite");
  }
  return {v[0], v[1], v[2]};
}

py::dict wrench_dict(const dynamics::Wrench& w) {
  py::dict d;
  d["force_B_N"] = Eigen::Vector3d(w.force_B_N);
  d["moment_B_Nm"] = Eigen::Vector3d(w.moment_B_Nm);
  return d;
}

dynamics::Wrench simple_wrench(const aero::AerodynamicConstants& constants, const py::object& v, const py::object& w,
                               double wake_mps) {
  return dynamics::SimpleModel(constants.simple).wrench(vector3(v, "v_B_mps"), vector3(w, "w_B_radps"), wake_mps);
}

dynamics::Wrench finite_section_wrench(const geometry::Planform& planform, const aero::AerodynamicConstants& constants,
                                       const py::object& v, const py::object& w, double wake_mps,
                                       const std::string& slipstream, double rate_factor_in_wash,
                                       double rate_factor_out_of_wash) {
  if (!planform.mass) {
    throw InputError(planform.source_file, 0, "mass_properties", "the finite-section model needs the planform's CG");
  }
  geometry::Planform resolved = planform;
  dynamics::resolve_mass_study(resolved, constants);  // a mass study moves the CG (balance.h)
  dynamics::FiniteSectionOptions options;
  options.slipstream = dynamics::parse_slipstream(slipstream, "slipstream");
  options.rate_factor_in_wash = rate_factor_in_wash;
  options.rate_factor_out_of_wash = rate_factor_out_of_wash;
  options.validate();
  const dynamics::FiniteSectionModel model(constants, resolved.mass->cg_B_m, options,
                                           resolved.propeller ? &*resolved.propeller : nullptr);
  return model.wrench(vector3(v, "v_B_mps"), vector3(w, "w_B_radps"), wake_mps);
}

/// `aerobat simulate`: the run's log as one NumPy array per column and its summary.
py::dict simulate(const std::string& scenario_path, const std::string& plant, const std::string& lookup) {
  simulation::Scenario scenario = simulation::load_scenario(scenario_path);
  if (!lookup.empty()) {
    io::NameTable<std::string> rules;  // the rules' one list (control/lookup.h), as the scenario reader takes it
    for (const std::string& rule : control::lookup_rule_names()) rules.push_back({rule, rule});
    scenario.lookup = io::parse_name(rules, lookup, "lookup", "look-up rule");
  }
  if (!plant.empty()) scenario.plant = simulation::parse_plant(plant, "plant");
  std::ostringstream log;
  simulation::RunSummary s;
  {
    py::gil_scoped_release release;
    s = simulation::run_scenario(scenario, &log);
  }
  // The log as the CLI writes it: a provenance line, the header, then rows of numbers.
  std::istringstream in(log.str());
  std::string provenance, header, line;
  std::getline(in, provenance);
  std::getline(in, header);
  std::vector<std::string> names;
  {
    std::istringstream h(header);
    std::string name;
    while (std::getline(h, name, ',')) names.push_back(name);
  }
  std::vector<std::vector<double>> columns(names.size());
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    std::size_t start = 0;
    for (std::size_t c = 0; c < names.size(); ++c) {
      const std::size_t end = line.find(',', start);
      const std::string field = line.substr(start, end == std::string::npos ? std::string::npos : end - start);
      char* stop = nullptr;
      const double value = std::strtod(field.c_str(), &stop);
      AEROBAT_ASSERT(stop && *stop == '\0' && !field.empty(), "log field is not a number: " << field);
      columns[c].push_back(value);
      start = end == std::string::npos ? line.size() : end + 1;
    }
  }
  py::dict columns_dict;
  for (std::size_t c = 0; c < names.size(); ++c) columns_dict[py::str(names[c])] = to_array(columns[c]);
  py::dict d;
  d["scenario"] = scenario.name;
  d["provenance"] = provenance;
  d["log"] = columns_dict;
  d["outcome"] = simulation::to_string(s.outcome);
  d["outcome_text"] = simulation::outcome_text(s);
  d["completed"] = s.result.completed();
  d["stopped_at_s"] = s.result.stopped_at_s;
  d["reason"] = s.result.reason;
  d["steps"] = s.result.steps;
  d["rms_position_error_m"] = s.rms_position_error_m;
  d["max_position_error_m"] = s.max_position_error_m;
  d["rms_position_error_after_transient_m"] = s.rms_position_error_after_transient_m;
  d["max_attitude_error_rad"] = s.max_attitude_error_rad;
  d["peak_angular_acceleration_radps2"] = s.peak_angular_acceleration_radps2;
  d["peak_moment_Nm"] = s.peak_moment_Nm;
  d["peak_thrust_N"] = s.peak_thrust_N;
  d["rms_moment_Nm"] = s.rms_moment_Nm;
  d["rms_thrust_ddot_Nps2"] = s.rms_thrust_ddot_Nps2;
  d["controller"] = control::to_string(scenario.controller_law);
  return d;
}

}  // namespace

PYBIND11_MODULE(_core, m) {
  m.doc() = "aerobat: lifting line, force-model fit, flight models and closed-loop simulation (docs/python.md)";
  // The exception types first, so that every function below reports through them. The message is the
  // CLI's one line (file:line: field: problem (value)), without its "aerobat: error: " prefix.
  static py::exception<InputError> input_error(m, "InputError", PyExc_ValueError);
  static py::exception<NumericalError> numerical_error(m, "NumericalError", PyExc_ArithmeticError);
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const InputError& e) {
      input_error(e.what());
    } catch (const NumericalError& e) {
      numerical_error(e.what());
    }
  });

  py::class_<geometry::Planform>(m, "Planform", "A planform file, read and validated (docs/planform-format.md)")
      .def_readonly("name", &geometry::Planform::name)
      .def_readonly("source_file", &geometry::Planform::source_file)
      .def_readonly("air_density_kg_m3", &geometry::Planform::air_density_kg_m3)
      .def_property_readonly("fingerprint", [](const geometry::Planform& p) {
        char buffer[20];
        std::snprintf(buffer, sizeof buffer, "%016llx", static_cast<unsigned long long>(p.fingerprint()));
        return std::string(buffer);
      }, "the fingerprint of the coefficients file and the logs, as 16 hex digits")
      .def_property_readonly("has_vertical", [](const geometry::Planform& p) { return p.vertical.has_value(); })
      .def_property_readonly("mass_kg", [](const geometry::Planform& p) -> py::object {
        return p.mass ? py::cast(p.mass->mass_kg) : py::none();
      })
      .def_property_readonly("cg_B_m", [](const geometry::Planform& p) -> py::object {
        return p.mass ? py::cast(Eigen::Vector3d(p.mass->cg_B_m)) : py::none();
      })
      .def("__repr__", [](const geometry::Planform& p) { return "<aerobat.Planform '" + p.name + "' from " + p.source_file + ">"; });

  py::class_<aero::AerodynamicConstants>(m, "Constants", "The fitted constants the flight models use")
      .def_readonly("aircraft", &aero::AerodynamicConstants::aircraft)
      .def_readonly("air_density_kg_m3", &aero::AerodynamicConstants::air_density_kg_m3)
      .def_property_readonly("k_h_kg_m", [](const aero::AerodynamicConstants& c) { return c.simple.k_h_kg_m; })
      .def_property_readonly("k_hp_kg_m", [](const aero::AerodynamicConstants& c) { return c.simple.k_hp_kg_m; })
      .def_property_readonly("k_v_kg_m", [](const aero::AerodynamicConstants& c) { return c.simple.k_v_kg_m; })
      .def_property_readonly("k_vp_kg_m", [](const aero::AerodynamicConstants& c) { return c.simple.k_vp_kg_m; })
      .def_property_readonly("strips", [](const aero::AerodynamicConstants& c) { return c.strips.size(); });

  m.def("load_planform", &geometry::load_planform, py::arg("path"),
        "Reads and validates a planform file. Raises InputError naming the file, line, field and value.");
  m.def("sweep", &sweep, py::arg("planform"), py::arg("alpha_deg") = "0:90:1", py::arg("solver") = "newton",
        py::arg("section_law") = "", py::arg("lifting_line") = "", py::arg("stations") = 0,
        py::arg("fourier_terms") = 0, py::arg("plate") = "all", py::arg("section_table") = "",
        "The lifting-line sweep of `aerobat sweep`: alpha_deg as 'start:stop:step' or a sequence of degrees; "
        "'' or 0 for the planform's own settings; section_table: the CSV of section_law='table'. Returns a dict of NumPy arrays, one per CSV column.");
  m.def("fit", &fit, py::arg("planform"), py::arg("alpha_deg") = "0:90:1", py::arg("solver") = "newton",
        py::arg("section_law") = "", py::arg("lifting_line") = "", py::arg("stations") = 0,
        py::arg("fourier_terms") = 0, py::arg("section_table") = "",
        "The fit of `aerobat fit`, with its options and defaults: k_h, k_hp, k_v, k_vp [kg/m] with standard "
        "errors, per-plate fits, and 'constants' for the models.");
  m.def("simple_wrench", [](const aero::AerodynamicConstants& c, const py::object& v, const py::object& w, double wake) {
          return wrench_dict(simple_wrench(c, v, w, wake));
        },
        py::arg("constants"), py::arg("v_B_mps"), py::arg("w_B_radps") = std::vector<double>{0, 0, 0},
        py::arg("wake_mps") = 0.0,
        "The simple model (eqs. 2.7-2.14): aerodynamic force [N] and moment [N m] about the CG in body axes.");
  m.def("finite_section_wrench",
        [](const geometry::Planform& p, const aero::AerodynamicConstants& c, const py::object& v, const py::object& w,
           double wake, const std::string& slipstream, double in_wash, double out_of_wash) {
          return wrench_dict(finite_section_wrench(p, c, v, w, wake, slipstream, in_wash, out_of_wash));
        },
        py::arg("planform"), py::arg("constants"), py::arg("v_B_mps"),
        py::arg("w_B_radps") = std::vector<double>{0, 0, 0}, py::arg("wake_mps") = 0.0,
        py::arg("slipstream") = "thesis_cylinder", py::arg("rate_factor_in_wash") = 1.0,
        py::arg("rate_factor_out_of_wash") = 1.0,
        "The finite-section strip model (eq. 2.15) about the planform's CG: force [N] and moment [N m] in body axes.");
  m.def("wake_velocity_mps",
        [](const geometry::Planform& p, double thrust_N, double vx_B_mps) {
          return dynamics::PropellerModel::from_planform(p).wake_velocity_mps(thrust_N, vx_B_mps);
        },
        py::arg("planform"), py::arg("thrust_N"), py::arg("vx_B_mps") = 0.0,
        "The propeller's far-wake increment along +x_B [m/s] (eq. 2.13), the models' wake_mps.");
  m.def("simulate", &simulate, py::arg("scenario"), py::arg("plant") = "", py::arg("lookup") = "",
        "`aerobat simulate`: runs a scenario file; returns its summary and 'log', one NumPy array per log column.");
  m.def("data_dir", []() -> py::object {
          const auto d = io::find_data_directory();
          return d ? py::cast(d->root) : py::none();
        },
        "The bundled data directory (planforms/, data/scenarios/, the viewer) if one is found, else None.");
  m.attr("__version__") = AEROBAT_VERSION;
}

}  // namespace aerobat::python
