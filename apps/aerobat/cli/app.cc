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

namespace {

template <typename Args>
std::unique_ptr<Command> command(const char* name, CLI::App* (*add)(CLI::App&, Args&),
                                 int (*run)(const Args&, std::ostream&, std::ostream&)) {
  return std::make_unique<CommandOf<Args>>(name, add, run);
}

/// The command-line option that sets a library field: the library names a field of its options struct
/// ("fourier_terms") and the command line spells it as a long option ("--fourier-terms"). Returns the
/// field unchanged when the error came from a file (a scenario's `plant:` is not --plant), or when
/// the command has no option of that spelling that takes a value.
std::string option_of_field(const CLI::App& command, const InputError& e) {
  const std::string& field = e.field();
  if (!e.file().empty() || field.empty() || field[0] == '-') return field;
  std::string option = "--" + field;
  std::replace(option.begin(), option.end(), '_', '-');
  for (const CLI::Option* o : command.get_options()) {
    if (o->get_expected_min() > 0 && o->check_lname(option.substr(2))) return option;
  }
  return field;
}

}  // namespace

std::vector<std::unique_ptr<Command>> all_commands() {
  std::vector<std::unique_ptr<Command>> table;
  table.push_back(command("sweep", add_sweep_command, run_sweep));
  table.push_back(command("fit", add_fit_command, run_fit));
  table.push_back(command("trim", add_trim_command, run_trim));
  table.push_back(command("forces", add_forces_command, run_forces));
  table.push_back(command("balance", add_balance_command, run_balance));
  table.push_back(command("view", add_view_command, run_view));
  table.push_back(command("simulate", add_simulate_command, run_simulate));
  table.push_back(command("identify", add_identify_command, run_identify));
  table.push_back(command("report", add_report_command, run_report));
  table.push_back(command("compare", add_compare_command, run_compare));
  table.push_back(command("critical-rate", add_critical_rate_command, run_critical_rate));
  table.push_back(command("campaign-merge", add_campaign_merge_command, run_campaign_merge));
  table.push_back(command("montecarlo", add_montecarlo_command, run_montecarlo));
  table.push_back(command("montecarlo-merge", add_merge_command, run_merge));
  table.push_back(command("tune", add_tune_command, run_tune));
  return table;
}

int run(const std::vector<std::string>& args, std::ostream& out, std::ostream& err) {
  CLI::App app{"aerobat: aerodynamics and nonlinear control of aerobatic fixed-wing aircraft", "aerobat"};
  app.require_subcommand(1);
  app.set_version_flag("--version", std::string("aerobat ") + AEROBAT_VERSION);
  const std::vector<std::unique_ptr<Command>> commands = all_commands();
  // A command line that names its command builds that command's options alone: building all fifteen
  // commands' options was 2.7 of the 4.5 million instructions of a process's start-up (CLI11 checks each
  // new option's names against those before it). Without a command name first (--help, --version, an
  // option, nothing) every command is built, for the help's list and CLI11's own messages.
  const bool named = !args.empty() && std::any_of(commands.begin(), commands.end(), [&](const auto& c) {
    return args[0] == c->name();
  });
  std::vector<std::pair<CLI::App*, const Command*>> subcommands;
  for (const std::unique_ptr<Command>& c : commands) {
    if (named && args[0] != c->name()) continue;
    CLI::App* sub = c->add_to(app);
    if (sub->get_name() != c->name()) {  // a table out of step with its commands (CommandTable tests it)
      err << "aerobat: internal error (please report): the command table's '" << c->name() << "' adds '"
          << sub->get_name() << "'\n";
      return 3;
    }
    subcommands.emplace_back(sub, c.get());
  }

  // A mistyped subcommand ("aerobat swep") would otherwise be "A subcommand is required".
  if (!named && !args.empty() && !args[0].empty() && args[0][0] != '-') {
    io::yaml::Keys names;
    for (const auto& [sub, c] : subcommands) names.push_back(sub->get_name());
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

  for (const auto& [sub, c] : subcommands) {
    if (!sub->parsed()) continue;
    try {
      check_numbers_strictly(*sub);
      return c->run(out, err);
    } catch (const InputError& e) {
      const std::string option = option_of_field(*sub, e);
      if (option == e.field()) {
        err << "aerobat: error: " << e.what() << "\n";
      } else {
        err << "aerobat: error: " << InputError(e.file(), e.line(), option, e.problem(), e.value()).what() << "\n";
      }
      return 1;
    } catch (const InternalError& e) {
      err << "aerobat: " << e.what() << "\n";
      return 3;
    } catch (const std::exception& e) {
      err << "aerobat: internal error (please report): " << e.what() << "\n";
      return 3;
    }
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
