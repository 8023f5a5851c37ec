#include "cli/app.h"

#include <CLI/CLI.hpp>
#include <glog/logging.h>

#include <algorithm>
#include <cctype>
#include <iostream>
#include <sstream>

#include "aerobat/error.h"
#include "aerobat/io/files.h"
#include "aerobat/io/yaml_reader.h"
#include "cli/commands.h"

namespace aerobat::cli {

int run(const std::vector<std::string>& args, std::ostream& out, std::ostream& err) {
  CLI::App app{"aerobat: aerodynamics and nonlinear control of aerobatic fixed-wing aircraft", "aerobat"};
  app.require_subcommand(1);
  app.set_version_flag("--version", std::string("aerobat ") + AEROBAT_VERSION);
  SweepArgs sweep;
  add_sweep_command(app, sweep);
  FitArgs fit;
  add_fit_command(app, fit);
  TrimArgs trim;
  add_trim_command(app, trim);
  ForcesArgs forces;
  add_forces_command(app, forces);
  BalanceArgs balance;
  add_balance_command(app, balance);
  ViewArgs view;
  add_view_command(app, view);
  SimulateArgs simulate;
  add_simulate_command(app, simulate);
  IdentifyArgs identify;
  add_identify_command(app, identify);
  ReportArgs report;
  add_report_command(app, report);
  CompareArgs compare;
  add_compare_command(app, compare);
  CriticalRateArgs critical_rate;
  add_critical_rate_command(app, critical_rate);
  CampaignMergeArgs campaign_merge;
  add_campaign_merge_command(app, campaign_merge);
  MonteCarloArgs montecarlo;
  add_montecarlo_command(app, montecarlo);
  MergeArgs merge;
  add_merge_command(app, merge);

  // A mistyped subcommand ("aerobat swep") would otherwise be "A subcommand is required".
  if (!args.empty() && !args[0].empty() && args[0][0] != '-') {
    io::yaml::Keys names;
    for (const CLI::App* sub : app.get_subcommands({})) names.push_back(sub->get_name());
    if (std::find(names.begin(), names.end(), args[0]) == names.end()) {
      std::string shown = args[0].substr(0, 60);
      for (char& ch : shown) ch = std::isprint(static_cast<unsigned char>(ch)) ? ch : '?';
      err << "aerobat: unknown command '" << shown << "'; " << io::yaml::suggest(args[0], names) << "\n";
      return 2;
    }
  }
  std::vector<std::string> reversed(args.rbegin(), args.rend());  // CLI11 takes arguments in reverse
  try {
    app.parse(reversed);
  } catch (const CLI::CallForHelp&) {
    out << app.help();
    return 0;
  } catch (const CLI::CallForAllHelp&) {
    out << app.help("", CLI::AppFormatMode::All);
    return 0;
  } catch (const CLI::CallForVersion&) {
    out << "aerobat " << AEROBAT_VERSION << "\n";
    return 0;
  } catch (const CLI::ParseError& e) {
    err << "aerobat: " << e.what() << "\n";
    for (const CLI::App* sub : app.get_subcommands()) err << "run 'aerobat " << sub->get_name() << " --help' for usage\n";
    if (app.get_subcommands().empty()) err << "run 'aerobat --help' for usage\n";
    return 2;
  }

  try {
    for (const CLI::App* sub : app.get_subcommands()) check_numbers_strictly(*sub);
    if (app.got_subcommand("sweep")) return run_sweep(sweep, out, err);
    if (app.got_subcommand("fit")) return run_fit(fit, out, err);
    if (app.got_subcommand("trim")) return run_trim(trim, out, err);
    if (app.got_subcommand("forces")) return run_forces(forces, out, err);
    if (app.got_subcommand("balance")) return run_balance(balance, out, err);
    if (app.got_subcommand("view")) return run_view(view, out, err);
    if (app.got_subcommand("simulate")) return run_simulate(simulate, out, err);
    if (app.got_subcommand("identify")) return run_identify(identify, out, err);
    if (app.got_subcommand("report")) return run_report(report, out, err);
    if (app.got_subcommand("compare")) return run_compare(compare, out, err);
    if (app.got_subcommand("critical-rate")) return run_critical_rate(critical_rate, out, err);
    if (app.got_subcommand("campaign-merge")) return run_campaign_merge(campaign_merge, out, err);
    if (app.got_subcommand("montecarlo")) return run_montecarlo(montecarlo, out, err);
    if (app.got_subcommand("montecarlo-merge")) return run_merge(merge, out, err);
  } catch (const InputError& e) {
    err << "aerobat: error: " << e.what() << "\n";
    return 1;
  } catch (const InternalError& e) {
    err << "aerobat: " << e.what() << "\n";
    return 3;
  } catch (const std::exception& e) {
    err << "aerobat: internal error (please report): " << e.what() << "\n";
    return 3;
  }
  err << "aerobat: no command\n";
  return 2;
}

int run(int argc, char** argv) {
  // Ceres reports through glog; the CLI reports through its own one-line messages and summaries.
  FLAGS_minloglevel = google::GLOG_ERROR;
  FLAGS_logtostderr = true;
  io::install_signal_cleanup();  // SIGINT / SIGTERM: no temporary file or report directory stays behind
  std::vector<std::string> args(argv + 1, argv + argc);
  return run(args, std::cout, std::cerr);
}

}  // namespace aerobat::cli
