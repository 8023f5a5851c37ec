// `aerobat identify LOG --planform P`: the simple model's constants from a flight log.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <sstream>

#include "aerobat/aero/coefficients.h"
#include "aerobat/error.h"
#include "aerobat/identification/identify.h"
#include "aerobat/aero/coefficients_file.h"
#include "aerobat/io/files.h"
#include "commands.h"

namespace aerobat::cli {

void add_identify_command(CLI::App& app, IdentifyArgs& a) {
  CLI::App* cmd = app.add_subcommand("identify", "identify k_h, k_hp, k_v, k_vp (and options) from a flight log");
  cmd->add_option("log", a.log, "flight log CSV (the format 'aerobat simulate' writes)")->required();
  cmd->add_option("--planform", a.planform, "planform file the log was flown with")->required();
  cmd->add_option("-o,--output", a.output, "coefficients file to write (default: <log stem>_identified.yaml)");
  cmd->add_option("--summary", a.summary, "also write the summary (estimates, standard errors, correlations) here");
  cmd->add_flag("--thrust-gain", a.thrust_gain, "also estimate a thrust gain c_T (F_x = c_T T)");
  cmd->add_flag("--damping", a.damping, "also estimate linear damping d_x, d_y, d_z [kg/s]");
  cmd->add_flag("--equation-error-only", a.equation_error_only, "skip the output-error refinement");
  cmd->add_flag("--rotation-from-log", a.rotation_from_log,
                "output error on position and velocity only, attitude and rates from the log (for aircraft with aerodynamic moments the simple model lacks)");
  cmd->add_flag("--dense", a.dense, "dense QR instead of sparse Cholesky (SuiteSparse) for output error");
  cmd->add_flag("--drop-nan", a.drop_nan, "drop rows with NaN instead of failing (the count is reported)");
  cmd->add_option("--node-interval", a.node_interval_s, "multiple-shooting node spacing [s]")->check(CLI::PositiveNumber)->capture_default_str();
  cmd->add_option("--loss", a.loss, "huber (robust: bounds the pull of a bad row) or none (plain least squares)")->check(CLI::IsMember({"none", "huber"}))->capture_default_str();
  cmd->add_option("--sigma-position", a.sigma_position_m, "position noise [m]")->check(CLI::PositiveNumber)->capture_default_str();
  cmd->add_option("--sigma-attitude", a.sigma_attitude_rad, "attitude noise [rad]")->check(CLI::PositiveNumber)->capture_default_str();
  cmd->add_option("--sigma-velocity", a.sigma_velocity_mps, "body velocity noise [m/s]")->check(CLI::PositiveNumber)->capture_default_str();
  cmd->add_option("--sigma-rate", a.sigma_rate_radps, "body rate noise [rad/s]")->check(CLI::PositiveNumber)->capture_default_str();
  cmd->add_option("--max-iterations", a.max_iterations, "output error: most Levenberg-Marquardt iterations")
      ->check(CLI::Range(1, 100000))
      ->capture_default_str();
  cmd->add_option("--threads", a.threads, "Ceres threads")->check(CLI::Range(1, 64))->capture_default_str();
}

int run_identify(const IdentifyArgs& a, std::ostream& out, std::ostream& err) {
  (void)err;
  const std::string path = a.output.empty() ? std::filesystem::path(a.log).stem().string() + "_identified.yaml" : a.output;
  io::check_output_file(path, "--output", {a.log, a.planform});
  io::check_output_file(a.summary, "--summary", {a.log, a.planform, path});
  const geometry::Planform planform = geometry::load_planform(a.planform);
  identification::LogReadOptions read;
  read.drop_nan_rows = a.drop_nan;
  const identification::FlightLog log = identification::load_flight_log(a.log, read);
  identification::IdentifyOptions o;
  o.thrust_gain = a.thrust_gain;
  o.linear_damping = a.damping;
  o.output_error = !a.equation_error_only;
  o.rotation_from_log = a.rotation_from_log;
  o.sparse = !a.dense;
  o.node_interval_s = a.node_interval_s;
  o.loss = io::parse_name(identification::robust_loss_names(), a.loss, "--loss", "loss");
  o.sigma_position_m = a.sigma_position_m;
  o.sigma_attitude_rad = a.sigma_attitude_rad;
  o.sigma_velocity_mps = a.sigma_velocity_mps;
  o.sigma_rate_radps = a.sigma_rate_radps;
  o.threads = a.threads;
  o.max_iterations = a.max_iterations;
  const identification::IdentificationResult r = identification::identify(log, planform, o);

  std::ostringstream s;
  char line[256];
  s << "# aerobat identify: " << a.log << " (" << log.size() << " rows";
  if (log.dropped_rows) s << ", dropped rows with NaN: " << log.dropped_rows;
  s << ") with planform " << a.planform << "\n";
  s << "solver: " << r.solver_report << "\n";
  if (o.output_error) {
    s << "multiple shooting: " << r.nodes << " nodes, " << r.parameter_count << " parameters, " << r.residual_count
      << " residuals, RMS normalised residual " << r.rms_normalised_residual << "\n";
  }
  if (!r.outlier_rows.empty()) {
    s << "outlier test: " << r.outlier_rows.size() << " rows with an equation-error residual above "
      << identification::kOutlierSigmas << " robust sigma ("
      << (o.loss == identification::RobustLoss::kHuber ? "left out of the fit" : "kept: --loss none")
      << "): data rows";
    for (std::size_t i = 0; i < std::min<std::size_t>(r.outlier_rows.size(), 10); ++i) {
      std::snprintf(line, sizeof line, " %zu (t = %.6g s)", r.outlier_rows[i] + 1, log.t_s[r.outlier_rows[i]]);
      s << line;
    }
    s << (r.outlier_rows.size() > 10 ? " ..." : "") << "\n";
  }
  s << "parameter            equation error             final (+- 1 sigma)         3-sigma interval\n";
  for (std::size_t i = 0; i < r.parameters.size(); ++i) {
    const auto& p = r.parameters[i];
    std::snprintf(line, sizeof line, "%-6s [%-5s]  %12.8g +- %-10.3g  %12.8g +- %-10.3g  [%.8g, %.8g]\n", p.name.c_str(),
                  p.unit.c_str(), r.equation_error[i].value, r.equation_error[i].standard_error, p.value,
                  p.standard_error, p.lower_3sigma(), p.upper_3sigma());
    s << line;
  }
  s << "correlations:\n";
  for (Eigen::Index i = 0; i < r.correlation.rows(); ++i) {
    s << "  " << r.parameters[static_cast<std::size_t>(i)].name << ":";
    for (Eigen::Index j = 0; j < r.correlation.cols(); ++j) {
      std::snprintf(line, sizeof line, " %7.3f", r.correlation(i, j));
      s << line;
    }
    s << "\n";
  }
  std::snprintf(line, sizeof line, "time %.3f s\n", r.solve_time_s);
  s << line;
  if (!r.converged) s << "WARNING: the solver did not report convergence; the estimates are not trustworthy\n";

  // The coefficients file: the planform's lifting-line strips, with the identified simple model.
  const std::vector<aero::PlateCoefficients> plates = aero::fit_planform(planform);
  aero::SimpleModelConstants k{r.parameters[0].value, r.parameters[1].value, r.parameters[2].value, r.parameters[3].value};
  aero::FitProvenance provenance;
  provenance.solver = std::string("identified from ") + std::filesystem::path(a.log).filename().string() +
                      (o.output_error ? " (output error" : " (equation error") + ", " +
                      io::name_of(identification::robust_loss_names(), o.loss) + " loss); strips from newton";
  provenance.status = "converged: " + r.solver_report;  // an unconverged estimate is not written (below)
  provenance.stations = planform.solver.stations;
  provenance.section_law = geometry::to_string(planform.solver.section_law);
  provenance.lifting_line = geometry::to_string(planform.solver.lifting_line);
  provenance.alpha_start_deg = 0;
  provenance.alpha_stop_deg = 90;
  provenance.alpha_step_deg = 1;
  // A negative constant is physically meaningless for the model (a plate that pushes along the flow):
  // report it with the whole summary, and write no coefficients file that a model would then use.
  std::string negative;
  for (std::size_t i = 0; i < 4; ++i) {
    if (!(r.parameters[i].value >= 0.0)) negative += (negative.empty() ? "" : ", ") + r.parameters[i].name;
  }
  if (!negative.empty()) {
    out << s.str();
    if (!a.summary.empty()) io::write_file_atomically(a.summary, s.str());
    throw InputError(a.log, 0, negative, "identified negative constants: the log does not determine the simple model "
                                         "(too little excitation, or the aircraft is not the simple model); no file written");
  }
  if (!r.converged) {
    // A failed estimate is never written where a model would read it as a good one (issue 13: the file
    // said "output error" and held the equation-error values, with nothing marking the failure).
    out << s.str();
    if (!a.summary.empty()) io::write_file_atomically(a.summary, s.str());
    throw InputError(a.log, 0, "", "the solver did not converge (" + r.solver_report +
                                       "): no coefficients file written; the summary above says why");
  }
  aero::CoefficientsFile file = aero::fitted_coefficients(planform, plates, provenance);
  file.simple = k;  // the identified constants replace the fit's; the strips stay the lifting line's
  io::write_file_atomically(path, aero::write_coefficients(file));
  if (!a.summary.empty()) io::write_file_atomically(a.summary, s.str());
  out << s.str() << "wrote " << path << "\n";
  return 0;
}

}  // namespace aerobat::cli
