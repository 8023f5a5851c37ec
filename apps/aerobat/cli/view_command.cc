// `aerobat view LOG --planform P -o flight.html`: the 3-D flight replay page (docs/viewer.md).
#include <filesystem>

#include "aerobat/aero/coefficients.h"
#include "aerobat/dynamics/balance.h"
#include "aerobat/geometry/planform.h"
#include "aerobat/io/files.h"
#include "aerobat/viz/replay.h"
#include "cli/commands.h"

namespace aerobat::cli {

CLI::App* add_view_command(CLI::App& app, ViewArgs& a) {
  CLI::App* cmd = app.add_subcommand("view", "write a self-contained HTML page that replays a simulation log in 3-D");
  cmd->add_option("log", a.log, "simulation log CSV (from aerobat simulate)")->required();
  cmd->add_option("--planform", a.planform, "planform file the log was recorded with (draws the airplane)")->required();
  cmd->add_option("-o,--output", a.output, "HTML page (default: the log's path with .html)");
  cmd->add_option("--max-frame-rate-hz", a.options.max_frame_rate_hz, "display frames per second of log time (denser logs are thinned)")
      ->check(CLI::PositiveNumber);
  cmd->add_option("--title", a.options.title, "page title (default: aircraft and log file name)");
  return cmd;
}

int run_view(const ViewArgs& a, std::ostream& out, std::ostream& err) {
  (void)err;
  const std::string path =
      a.output.empty() ? std::filesystem::path(a.log).replace_extension(".html").string() : a.output;
  io::check_output_file(path, "--output", {a.log, a.planform});
  geometry::Planform planform = geometry::load_planform(a.planform);
  // A balance study moves the CG the airplane is drawn about; resolving a target margin needs a fit.
  if (planform.mass_study) dynamics::resolve_mass_study(planform, aero::compute_constants(planform));
  const viz::ReplayFrames frames = viz::write_replay(a.log, planform, path, a.options);
  out << "wrote " << path << ": " << frames.row.size() << " display frames of " << frames.log_rows << " log rows ("
      << frames.log_rate_hz << " Hz log, every " << frames.stride << (frames.stride == 1 ? "st" : "th") << " row)\n";
  return 0;
}

}  // namespace aerobat::cli
