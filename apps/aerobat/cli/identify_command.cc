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
#include "cli/commands.h"

namespace aerobat::cli {

CLI::App* add_identify_command(CLI::App& app, IdentifyArgs& a) {
  CLI::App* cmd = app.add_subcommand("identify", "identify k_h, k_hp, k_v, k_vp (and options) from a flight log");
  cmd->add_option("log", a.log, "flight log CSV (the format 'aerobat simulate' writes)")->required();
  cmd->add_option("--planform", a.planform, "planform file the log was flown with")->required();
  cmd->add_option("-o,--output", a.output, "coefficients file to write (default: <log stem>_identified.yaml)");
  cmd->add_option("--summary", a.summary, "also write the summary (estimates, standard errors, correlations) here");
  identification::IdentifyOptions& o = a.options;
  cmd->add_flag("--thrust-gain", o.thrust_gain, "also estimate a thrust gain c_T (F_x = c_T T)");
  cmd->add_flag("--damping", o.linear_damping, "also estimate linear damping d_x, d_y, d_z [kg/s]");
  cmd->add_flag_callback("--equation-error-only", [&o] { o.output_error = false; }, "skip the output-error refinement");
  cmd->add_flag("--rotation-from-log", o.rotation_from_log,
                "output error on position and velocity only, attitude and rates from the log (for aircraft with aerodynamic moments the simple model lacks)");
  cmd->add_flag_callback("--dense", [&o] { o.sparse = false; },
                         "dense QR instead of sparse Cholesky (SuiteSparse) for output error");
  cmd->add_flag("--drop-nan", a.read.drop_nan_rows, "drop rows with NaN instead of failing (the count is reported)");
  cmd->add_option("--node-interval", o.node_interval_s, "multiple-shooting node spacing [s]")->check(CLI::PositiveNumber)->capture_default_str();
  add_choice(*cmd, "--loss", o.loss, identification::robust_loss_names(),
             "huber (robust: bounds the pull of a bad row) or none (plain least squares)");
  cmd->add_option("--sigma-position", o.sigma_position_m, "position noise [m]")->check(CLI::PositiveNumber)->capture_default_str();
  cmd->add_option("--sigma-attitude", o.sigma_attitude_rad, "attitude noise [rad]")->check(CLI::PositiveNumber)->capture_default_str();
  cmd->add_option("--sigma-velocity", o.sigma_velocity_mps, "body velocity noise [m/s]")->check(CLI::PositiveNumber)->capture_default_str();
  cmd->add_option("--sigma-rate", o.sigma_rate_radps, "body rate noise [rad/s]")->check(CLI::PositiveNumber)->capture_default_str();
  cmd->add_option("--max-iterations", o.max_iterations, "output error: most Levenberg-Marquardt iterations")
      ->check(CLI::Range(1, 100000))
      ->capture_default_str();
  cmd->add_option("--threads", o.threads, "Ceres threads")->check(CLI::Range(1, 64))->capture_default_str();
  return cmd;
}

int run_identify(const IdentifyArgs& a, std::ostream& out, std::ostream& err) {
  (void)err;
  const std::string path = a.output.empty() ? std::filesystem::path(a.log).stem().string() + "_identified.yaml" : a.output;
  io::check_output_file(path, "--output", {a.log, a.planform});
  io::check_output_file(a.summary, "--summary", {a.log, a.planform, path});
  const geometry::Planform planform = geometry::load_planform(a.planform);
  const identification::FlightLog log = identification::load_flight_log(a.log, a.read);
  const identification::IdentifyOptions& o = a.options;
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

  // The coefficients file holds what was identified: the simple model alone, with no lifting line run
  // and no strips (the finite-section model refuses such a file; docs/coefficients-format.md).
  const aero::SimpleModelConstants k{r.parameters[0].value, r.parameters[1].value, r.parameters[2].value,
                                     r.parameters[3].value};
  const aero::CoefficientsFile file = aero::simple_model_coefficients(
      planform, k,
      std::string("identified from ") + std::filesystem::path(a.log).filename().string() +
          (o.output_error ? " (output error" : " (equation error") + ", " +
          io::name_of(identification::robust_loss_names(), o.loss) + " loss)",
      "converged: " + r.solver_report);  // an unconverged estimate is not written (below)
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
  io::write_file_atomically(path, aero::write_coefficients(file));
  if (!a.summary.empty()) io::write_file_atomically(a.summary, s.str());
  out << s.str() << "wrote " << path << "\n";
  return 0;
}

}  // namespace aerobat::cli
