// `aerobat sweep` and `aerobat fit`: planform -> lifting-line sweep -> CSV / coefficients file.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <sstream>

#include "aerobat/aero/fit.h"
#include "aerobat/aero/multi_surface.h"
#include "aerobat/aero/sweep.h"
#include "aerobat/io/range.h"
#include "aerobat/error.h"
#include "aerobat/aero/coefficients_file.h"
#include "aerobat/io/files.h"
#include "aerobat/math/scalar.h"
#include "cli/commands.h"

namespace aerobat::cli {

namespace {

void add_lifting_line_options(CLI::App& cmd, LiftingLineArgs& a) {
  cmd.add_option("planform", a.planform, "planform file (YAML, docs/planform-format.md)")->required();
  cmd.add_option("--alpha", a.alpha, "angles of attack in degrees, start:stop:step (stop included) or one angle")
      ->capture_default_str();
  add_choice(cmd, "--solver", a.choices.solver, aero::solver_names(),
             "newton (aerobat's, with resolution check) or thesis (algorithm A.1)");
  add_choice(cmd, "--section-law", a.choices.section_law, geometry::section_law_names(),
             "flat_plate, linear, flat_plate_measured (fitted to measured flat plates, with stall) or table "
             "(--section-table; docs/section-laws.md; default: the planform's)");
  cmd.add_option("--section-table", a.choices.section_table,
                 "with --section-law table: the section table, CSV alpha_deg,cl,cd,cm (docs/section-laws.md)");
  add_choice(cmd, "--lifting-line", a.choices.lifting_line, geometry::lifting_line_names(),
             "newton solver: merged (one chord per plate, the thesis's) or multi_surface (one lifting line "
             "per surface, mutual induction; default: the planform's)");
  cmd.add_option("-n,--n-stations", a.choices.stations, "span-wise stations per plate (default: the planform's)")
      ->check(CLI::Range(aero::kMinSweepStations, aero::kMaxSweepStations));
  cmd.add_option("--fourier-terms", a.choices.fourier_terms, "thesis solver: Fourier terms N (default: the planform's)")
      ->check(CLI::Range(1, aero::kMaxSweepStations));
  cmd.add_flag("--strict", a.strict, "exit with status 1 if any angle did not converge");
}

struct Prepared {
  geometry::Planform planform;
  io::AlphaRange range;
  aero::PlanformSweepRequest request;
};

Prepared prepare(const LiftingLineArgs& a) {
  Prepared p;
  p.planform = geometry::load_planform(a.planform);
  p.range = io::parse_alpha_range(a.alpha);
  p.request = aero::make_sweep_request(p.planform, a.choices, p.range.angles_rad());
  return p;
}

std::string number(double v) {
  char buffer[40];
  std::snprintf(buffer, sizeof buffer, "%.10g", v);
  return buffer;
}

/// Lists angles as compact ranges of consecutive sweep angles: "57-89, 90" for step 1.
std::string angle_list(const std::vector<double>& degrees, double step_deg) {
  std::ostringstream os;
  for (std::size_t i = 0; i < degrees.size();) {
    std::size_t j = i;
    while (j + 1 < degrees.size() && std::abs(degrees[j + 1] - degrees[j] - step_deg) < 1e-9) ++j;
    if (i) os << ", ";
    os << number(degrees[i]);
    if (j > i) os << "-" << number(degrees[j]);
    i = j + 1;
  }
  return os.str();
}

/// One-paragraph honesty summary per plate: convergence and resolution flags.
void summarise(const std::vector<aero::PlateSweep>& sweeps, aero::SolverKind solver, double step_deg, std::ostream& os) {
  for (const aero::PlateSweep& s : sweeps) {
    std::vector<double> unconverged, flagged, regularised;
    int iterations = 0;
    for (const aero::PlateSolution& sol : s.solutions) {
      if (!sol.converged()) unconverged.push_back(sol.alpha_rad * math::kDegreesPerRadian);
      if (sol.resolution_dependent) flagged.push_back(sol.alpha_rad * math::kDegreesPerRadian);
      // Only where the row says regularised=1: a resolution-dependent angle may also have been skipped
      // (90 deg with the linear law), and then no answer was returned (issue 13).
      if (sol.regularised) regularised.push_back(sol.alpha_rad * math::kDegreesPerRadian);
      iterations += sol.iterations;
    }
    os << geometry::to_string(s.plate->kind) << " plate: " << s.solutions.size() << " angles, "
       << s.solutions.size() - unconverged.size() << " converged, " << iterations << " iterations in all";
    if (solver == aero::SolverKind::kNewton) {
      os << ", " << flagged.size() << " resolution-dependent";
      if (!regularised.empty()) {
        os << " (regularised answer returned at alpha = " << angle_list(regularised, step_deg) << " deg)";
      }
    }
    os << "\n";
    if (!unconverged.empty()) {
      os << "warning: " << geometry::to_string(s.plate->kind) << " plate: did not converge at alpha = "
         << angle_list(unconverged, step_deg) << " deg (marked converged=0 in the output)\n";
    }
  }
}

bool any_unconverged(const std::vector<aero::PlateSweep>& sweeps) {
  for (const auto& s : sweeps) {
    for (const auto& sol : s.solutions) {
      if (!sol.converged()) return true;
    }
  }
  return false;
}

std::string angles_csv(const std::vector<aero::PlateSweep>& sweeps) {
  std::ostringstream os;
  os << "plate,alpha_deg,CL,CN,CDi,converged,status,iterations,residual,resolution_checked,resolution_dependent,"
        "resolution_change,regularised\n";
  for (const aero::PlateSweep& s : sweeps) {
    for (const aero::PlateSolution& sol : s.solutions) {
      os << geometry::to_string(s.plate->kind) << ',' << number(sol.alpha_rad * math::kDegreesPerRadian) << ',' << number(sol.CL)
         << ',' << number(sol.CN) << ',' << number(sol.CDi) << ',' << sol.converged() << ','
         << aero::to_string(sol.status) << ',' << sol.iterations << ',' << number(sol.residual) << ','
         << sol.resolution_checked << ',' << sol.resolution_dependent << ',' << number(sol.resolution_change) << ','
         << sol.regularised << '\n';
    }
  }
  return os.str();
}

std::string stations_csv(const std::vector<aero::PlateSweep>& sweeps) {
  std::ostringstream os;
  os << "plate,alpha_deg,station,span_m,chord_m,G_over_V_m,w_over_V,a_eff_deg,cl,cn,converged,resolution_dependent,"
        "regularised\n";
  for (const aero::PlateSweep& s : sweeps) {
    for (const aero::PlateSolution& sol : s.solutions) {
      if (sol.G_m.size() != sol.stations.size()) continue;  // a skipped solve has no distribution
      for (int i = 0; i < sol.stations.size(); ++i) {
        os << geometry::to_string(s.plate->kind) << ',' << number(sol.alpha_rad * math::kDegreesPerRadian) << ',' << i << ','
           << number(sol.stations.s_m[i]) << ',' << number(sol.stations.chord_m[i]) << ',' << number(sol.G_m[i])
           << ',' << number(sol.w[i]) << ',' << number(sol.a_eff_rad[i] * math::kDegreesPerRadian) << ',' << number(sol.cl[i])
           << ',' << number(sol.cn[i]) << ',' << sol.converged() << ',' << sol.resolution_dependent << ','
           << sol.regularised << '\n';
      }
    }
  }
  return os.str();
}

}  // namespace

CLI::App* add_sweep_command(CLI::App& app, SweepArgs& a) {
  CLI::App* cmd = app.add_subcommand("sweep", "lifting-line sweep over angle of attack, as CSV");
  add_lifting_line_options(*cmd, a);
  cmd->add_option("--plate", a.plate, "horizontal, vertical or all")
      ->check(CLI::IsMember({"horizontal", "vertical", "all"}))
      ->capture_default_str();
  cmd->add_flag("--stations", a.per_station, "write the per-station table instead of the per-angle one");
  cmd->add_option("--tail-downwash", a.tail_downwash,
                  "WING,TAIL: also print, at each angle, the multi-surface lifting line's lift slopes of these two "
                  "surfaces of the horizontal plate and the downwash angle and de/da at the tail's quarter chord");
  cmd->add_option("-o,--output", a.output, "output CSV file (default: standard output)");
  return cmd;
}

CLI::App* add_fit_command(CLI::App& app, FitArgs& a) {
  CLI::App* cmd = app.add_subcommand("fit", "fit the force-model constants k (eq. A.46) and write a coefficients file");
  add_lifting_line_options(*cmd, a);
  cmd->add_option("-o,--output", a.output, "coefficients file (default: <planform file stem>_coefficients.yaml in the current directory)");
  return cmd;
}

int run_sweep(const SweepArgs& a, std::ostream& out, std::ostream& err) {
  io::check_output_file(a.output, "--output", {a.planform});
  Prepared p = prepare(a);
  if (a.plate == "vertical" && !p.planform.vertical) {
    throw InputError(a.planform, 0, "--plate", "the planform has no vertical plate", a.plate);
  }
  // Only the requested plate is swept (each plate's sweep is independent of the other's).
  if (a.plate != "all") {
    p.request.only_plate = a.plate == "vertical" ? geometry::PlateKind::kVertical : geometry::PlateKind::kHorizontal;
  }
  const std::vector<aero::PlateSweep> sweeps = aero::sweep_planform(p.planform, p.request);
  const std::string csv = a.per_station ? stations_csv(sweeps) : angles_csv(sweeps);
  std::ostream& summary = a.output.empty() ? err : out;
  if (a.output.empty()) {
    out << csv;
  } else {
    io::write_file_atomically(a.output, csv);
  }
  if (!a.tail_downwash.empty()) {
    const std::size_t comma = a.tail_downwash.find(',');
    if (comma == std::string::npos) {
      throw InputError("", 0, "--tail-downwash", "expected WING,TAIL (two surface names)", a.tail_downwash);
    }
    const std::unique_ptr<aero::SectionLaw> law = aero::make_section_law(
        p.request.section_law, p.planform.horizontal.aspect_ratio(), p.request.section_table.get());
    for (double alpha : p.request.alphas_rad) {
      const aero::WingTailInterference i = aero::wing_tail_interference(
          p.planform.horizontal, a.tail_downwash.substr(0, comma), a.tail_downwash.substr(comma + 1), *law, alpha,
          p.request.stations);
      out << "tail downwash at alpha = " << number(alpha * math::kDegreesPerRadian) << " deg (multi_surface, " << p.request.stations
          << " stations each): epsilon = " << number(i.downwash_rad * math::kDegreesPerRadian) << " deg, de/da = "
          << number(i.downwash_derivative) << "; wing C_L = " << number(i.wing_CL) << ", dC_L/da = "
          << number(i.wing_lift_slope) << " /rad (alone " << number(i.isolated_wing_lift_slope) << "); tail C_L = "
          << number(i.tail_CL) << ", dC_L/da = " << number(i.tail_lift_slope) << " /rad, a_t = "
          << number(i.tail_local_lift_slope) << " /rad (alone " << number(i.isolated_tail_lift_slope) << ")"
          << (i.converged ? "" : "; NOT CONVERGED") << "\n";
    }
  }
  summary << p.planform.name << ": " << aero::to_string(p.request.solver) << " solver ("
          << geometry::to_string(p.request.lifting_line) << " lifting line), " << p.request.stations
          << " stations, " << geometry::to_string(p.request.section_law) << " law\n";
  summarise(sweeps, p.request.solver, p.range.step_deg, summary);
  if (!a.output.empty()) summary << "wrote " << a.output << "\n";
  return a.strict && any_unconverged(sweeps) ? 1 : 0;
}

int run_fit(const FitArgs& a, std::ostream& out, std::ostream& err) {
  (void)err;
  std::string path = a.output;
  if (path.empty()) path = std::filesystem::path(a.planform).stem().string() + "_coefficients.yaml";
  io::check_output_file(path, "--output", {a.planform});
  Prepared p = prepare(a);
  const std::vector<aero::PlateSweep> sweeps = aero::sweep_planform(p.planform, p.request);
  std::vector<aero::PlateCoefficients> plates;
  for (const aero::PlateSweep& s : sweeps) plates.push_back(aero::fit_plate(p.planform, *s.plate, s.solutions));

  aero::FitProvenance provenance;
  provenance.solver = aero::to_string(p.request.solver);
  provenance.stations = p.request.stations;
  if (p.request.solver == aero::SolverKind::kThesis) provenance.fourier_terms = p.request.fourier_terms;
  provenance.section_law = geometry::to_string(p.request.section_law);
  if (p.request.section_table) provenance.section_table = p.request.section_table->path;
  provenance.lifting_line = geometry::to_string(p.request.lifting_line);
  int unconverged = 0;
  for (const aero::PlateCoefficients& c : plates) unconverged += c.angles_unconverged;
  provenance.status = unconverged == 0 ? "converged"
                                       : std::to_string(unconverged) + " angles did not converge and were left out of the "
                                                                       "fit (plates.*.angles_unconverged)";
  provenance.alpha_start_deg = p.range.start_deg;
  provenance.alpha_stop_deg = p.range.stop_deg;
  provenance.alpha_step_deg = p.range.step_deg;
  io::write_file_atomically(path, aero::write_coefficients(aero::fitted_coefficients(p.planform, plates, provenance)));

  out << p.planform.name << ": " << provenance.solver << " solver, " << provenance.stations << " stations, "
      << provenance.section_law << " law, alpha " << a.alpha << " deg, rho = " << p.planform.air_density_kg_m3
      << " kg/m^3\n";
  summarise(sweeps, p.request.solver, p.range.step_deg, out);
  for (const aero::PlateCoefficients& c : plates) {
    out << geometry::to_string(c.plate) << " plate: S = " << number(c.area_m2) << " m^2, AR = "
        << number(c.span_m * c.span_m / c.area_m2) << ", k = " << number(c.fit.k_closed_form)
        << " (Ceres " << number(c.fit.k_least_squares) << " +- " << number(c.fit.k_standard_error)
        << ", RMS residual " << number(c.fit.rms_residual) << "), k_F = " << number(c.k_F) << "\n";
    out << "  K = " << number(c.K_total_kg_m) << " kg/m: out of wake " << number(c.K_out_wake_kg_m)
        << ", in wake " << number(c.K_in_wake_kg_m) << "\n";
  }
  const auto* h = &plates.front();
  const aero::PlateCoefficients* v = plates.size() > 1 ? &plates[1] : nullptr;
  out << "simple model (eqs. 2.11, 2.12): k_h = " << number(h->K_out_wake_kg_m) << ", k_hp = "
      << number(h->K_in_wake_kg_m) << ", k_v = " << number(v ? v->K_out_wake_kg_m : 0.0)
      << ", k_vp = " << number(v ? v->K_in_wake_kg_m : 0.0) << " kg/m (" << provenance.lifting_line
      << " lifting line)\n";
  out << "wrote " << path << "\n";
  return a.strict && any_unconverged(sweeps) ? 1 : 0;
}

}  // namespace aerobat::cli
