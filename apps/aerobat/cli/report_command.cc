// `aerobat report`: planform (+ forces map, closed-loop results) -> reports/<name>/ with a Markdown
// index, SVG figures drawn by gnuplot and every figure's data as CSV (docs/report.md).
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <optional>
#include <sstream>

#include "aerobat/error.h"
#include "aerobat/geometry/planform.h"
#include "aerobat/aero/coefficients.h"
#include "aerobat/dynamics/balance.h"
#include "aerobat/io/data_dir.h"
#include "aerobat/io/files.h"
#include "aerobat/io/hex.h"
#include "aerobat/report/aero_sections.h"
#include "aerobat/report/answers_section.h"
#include "aerobat/report/balance_section.h"
#include "aerobat/report/closed_loop_sections.h"
#include "aerobat/report/fidelity_sections.h"
#include "aerobat/report/report_writer.h"
#include "aerobat/report/section_law_sections.h"
#include "cli/commands.h"

namespace aerobat::cli {

namespace {

namespace fs = std::filesystem;

/// A path as the report shows it: as given if relative; an absolute path below the current directory
/// relative to it (the committed reports must not depend on where the repository is); else absolute.
std::string display_path(const std::string& path) {
  const fs::path p = fs::path(path).lexically_normal();
  if (p.is_relative()) return p.generic_string();
  std::error_code ec;
  const fs::path relative = p.lexically_relative(fs::current_path(ec));
  if (!ec && !relative.empty() && *relative.begin() != "..") return relative.generic_string();
  return p.generic_string();
}

/// Quotes a word for a POSIX shell command line when it needs it.
std::string shell_word(const std::string& word) {
  if (!word.empty() && word.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789_-./:=+,") ==
                           std::string::npos) {
    return word;
  }
  std::string out = "'";
  for (char ch : word) out += ch == '\'' ? std::string("'\\''") : std::string(1, ch);
  return out + "'";
}

/// The commands that regenerate the report's inputs and the report itself.
std::string regeneration_commands(const ReportArgs& a, const std::string& output, const std::string& name) {
  std::ostringstream os;
  const std::string planform = shell_word(display_path(a.planform));
  if (!a.coefficients.empty()) {
    os << "aerobat fit " << planform << " -o " << shell_word(display_path(a.coefficients)) << "\n";
  }
  if (!a.forces.empty()) {
    os << "aerobat forces " << planform;
    if (!a.coefficients.empty()) os << " --coefficients " << shell_word(display_path(a.coefficients));
    os << " -o " << shell_word(display_path(a.forces)) << "\n";
  }
  os << "aerobat report --planform " << planform;
  if (!a.coefficients.empty()) os << " --coefficients " << shell_word(display_path(a.coefficients));
  if (!a.forces.empty()) os << " --forces " << shell_word(display_path(a.forces));
  if (!a.compare.empty()) os << " --compare " << shell_word(display_path(a.compare));
  if (!a.montecarlo.empty()) os << " --montecarlo " << shell_word(display_path(a.montecarlo));
  if (!a.fidelity.empty()) os << " --fidelity " << shell_word(display_path(a.fidelity));
  if (!a.section_laws.empty()) os << " --section-laws " << shell_word(display_path(a.section_laws));
  if (!a.answers.empty()) os << " --answers " << shell_word(display_path(a.answers));
  if (!a.planforms_dir.empty()) os << " --planforms-dir " << shell_word(display_path(a.planforms_dir));
  for (const std::string& b : a.balance) os << " --balance " << shell_word(display_path(b));
  if (a.alpha_step_deg != 1.0) os << " --alpha-step-deg " << report::format_number(a.alpha_step_deg);
  if (a.stations > 0) os << " -n " << a.stations;
  if (!a.name.empty()) os << " --name " << shell_word(name);
  os << " -o " << shell_word(display_path(output)) << "\n";
  return os.str();
}

/// True if `dir` holds every known-answer planform; else false with the first missing one in `missing`.
bool has_known_answer_planforms(const std::string& dir, std::string& missing) {
  for (const std::string& file : report::known_answer_planform_files()) {
    std::error_code ec;
    if (!fs::is_regular_file(fs::path(dir) / file, ec)) {
      missing = (fs::path(dir) / file).string();
      return false;
    }
  }
  return true;
}

/// Where the known-answer section reads its planforms: --planforms-dir if given; else the planform's own
/// directory if it holds them all (planforms/ of the source tree does); else the bundled planforms of an
/// installed aerobat or $AEROBAT_DATA_DIR (io/data_dir.h). Checked before any work.
/// @throws InputError naming the missing file and the ways to give it
std::string known_answer_planforms_dir(const ReportArgs& a) {
  std::string missing;
  if (!a.planforms_dir.empty()) {
    if (has_known_answer_planforms(a.planforms_dir, missing)) return a.planforms_dir;
    throw InputError(missing, 0, "--planforms-dir",
                     "file not found: the known-answer section needs rectangular_ar{4,6,8,10}.yaml and "
                     "elliptic_ar8.yaml in this directory (aerobat's planforms/, installed in share/aerobat/planforms)");
  }
  const std::string own = fs::path(a.planform).parent_path().string();
  if (has_known_answer_planforms(own.empty() ? "." : own, missing)) return own.empty() ? "." : own;
  const std::string first_missing = missing;
  if (const std::optional<io::DataDirectory> data = io::find_data_directory()) {
    if (has_known_answer_planforms(data->planforms, missing)) return data->planforms;
    throw InputError(missing, 0, "--planforms-dir",
                     "file not found: the known-answer planform is neither beside --planform nor in the bundled "
                     "planforms found " + data->found_by + "; give --planforms-dir DIR");
  }
  throw InputError(first_missing, 0, "--planforms-dir",
                   "file not found: the known-answer planform is not beside --planform and no bundled planforms were "
                   "found (" + io::data_directory_search_description() + "); or give --planforms-dir DIR");
}

}  // namespace

CLI::App* add_report_command(CLI::App& app, ReportArgs& a) {
  CLI::App* cmd = app.add_subcommand("report", "write reports/<name>/: Markdown index, SVG figures (gnuplot), CSV data");
  cmd->add_option("--planform", a.planform, "planform file (YAML, docs/planform-format.md)")->required();
  cmd->add_option("--coefficients", a.coefficients, "coefficients file to compare with the report's own fit");
  cmd->add_option("--forces", a.forces, "CSV of `aerobat forces`: the open-loop fidelity map section");
  cmd->add_option("--compare", a.compare, "output directory of `aerobat compare`: closed-loop sections");
  cmd->add_option("--montecarlo", a.montecarlo, "directory of `aerobat montecarlo` runs files (*.csv, one campaign each): Monte Carlo section");
  cmd->add_option("--fidelity", a.fidelity,
                  "directory of the fidelity campaigns (critical_<aircraft>/, map/, gains/; tools/pipeline.sh): eps*, "
                  "outcome maps, gain scans");
  cmd->add_option("--answers", a.answers,
                  "directory of the open questions' runs (lookups/, controllers/<law>/, montecarlo/; docs/report.md): "
                  "their section");
  cmd->add_option("--section-laws", a.section_laws,
                  "output directory of tools/section_law_study.sh (metrics.csv): the section laws in closed loop");
  cmd->add_option("--planforms-dir", a.planforms_dir,
                  "where rectangular_ar{4,6,8,10}.yaml and elliptic_ar8.yaml are (default: the planform's directory)");
  cmd->add_option("--balance", a.balance,
                  "planform for the balance section (repeat for several; fitted in memory): mass, CG, neutral point, "
                  "static margin, trim moments");
  cmd->add_option("--alpha-step-deg", a.alpha_step_deg, "sweep step of the aerodynamic sections in deg (divides 90)")
      ->check(CLI::Range(0.01, 45.0))
      ->capture_default_str();
  cmd->add_option("-n,--n-stations", a.stations, "span-wise stations per plate (default: the planform's)")
      ->check(CLI::Range(8, 2000));
  cmd->add_option("--name", a.name, "report name (default: the planform file's stem)");
  cmd->add_option("-o,--output", a.output, "report directory (default: reports/<name>)");
  return cmd;
}

int run_report(const ReportArgs& a, std::ostream& out, std::ostream& err) {
  (void)err;
  // Before any work: without gnuplot there is no report, and nothing is written.
  const std::string gnuplot = report::find_gnuplot();
  report::AeroReportOptions options;
  options.alpha_step_deg = a.alpha_step_deg;
  options.stations = a.stations;
  options.validate();
  const geometry::Planform planform = geometry::load_planform(a.planform);
  const std::string name = a.name.empty() ? fs::path(a.planform).stem().string() : a.name;
  const std::string output = a.output.empty() ? "reports/" + name : a.output;
  const std::string planforms_dir = known_answer_planforms_dir(a);
  io::check_output_directory(output, "--output",
                             {a.planform, a.coefficients, a.forces, a.compare, a.montecarlo, a.section_laws, a.answers,
                              planforms_dir});

  // The closed-loop inputs are read before anything is written: a bad one leaves no trace.
  report::ClosedLoopInputs closed_loop;
  closed_loop.compare_dir = a.compare;
  closed_loop.montecarlo_dir = a.montecarlo;
  closed_loop.planform_path = a.planform;
  const report::ClosedLoopResults closed_loop_results = report::read_closed_loop_results(closed_loop);
  const report::FidelityResults fidelity = report::read_fidelity_results(a.fidelity);
  const std::vector<simulation::CompareRow> section_law_runs = report::read_section_law_study(a.section_laws);
  const report::AnswersResults answers = report::read_answers(a.answers);
  // The balance planforms too: loaded, fitted and balanced before anything is written.
  std::vector<report::BalanceEntry> balance;
  for (const std::string& path : a.balance) {
    const geometry::Planform p = geometry::load_planform(path);
    balance.push_back({display_path(path), dynamics::compute_balance(p, aero::compute_constants(p))});
  }

  report::ReportWriter writer(output, gnuplot);
  writer.heading(1, "aerobat report: " + name);
  writer.paragraph("- aerobat " + std::string(AEROBAT_VERSION) + "\n- planform: " + planform.name + " (`" +
                   display_path(a.planform) + "`, fingerprint " + io::hex16(planform.fingerprint()) + ")\n" +
                   "- contents and methods: docs/report.md\n\nRegenerate (from the repository root, after building):");
  writer.code_block(regeneration_commands(a, output, name));
  if (!a.compare.empty() || !a.montecarlo.empty()) {
    writer.paragraph("The comparison and Monte Carlo inputs come from `aerobat compare` and `aerobat montecarlo` "
                     "(docs/campaigns.md); for the bundled Nexus, `bash tools/main.sh` runs every step, listed in "
                     "`tools/pipeline.sh`.");
  }
  report::add_fidelity_headline(fidelity, writer);
  report::add_closed_loop_summary(closed_loop_results, writer);
  report::add_balance_section(balance, writer);

  const report::PlanformAero aero = report::compute_planform_aero(planform, options);
  report::add_lift_curve_section(planform, aero, writer);
  report::add_circulation_section(aero, options, writer);
  report::add_known_answers_section(planforms_dir, options, writer);
  report::add_flat_plate_section(aero, writer);
  report::add_section_law_data_section(planform, options, writer);
  report::add_section_law_closed_loop_section(section_law_runs, writer);
  if (!a.coefficients.empty()) {
    report::add_coefficients_section(planform, aero, a.coefficients, display_path(a.coefficients), writer);
  }
  if (!a.forces.empty()) report::add_fidelity_map_section(a.forces, display_path(a.forces), writer);
  report::add_closed_loop_sections(closed_loop_results, writer);
  report::add_fidelity_sections(fidelity, balance, writer);
  report::add_answers_section(answers, writer);
  writer.commit();

  int figures = 0;
  for (const std::string& f : writer.files()) figures += f.size() > 4 && f.compare(f.size() - 4, 4, ".svg") == 0;
  out << planform.name << ": report with " << figures << " figures, " << writer.files().size() << " files\n";
  out << "wrote " << display_path(output) << "/index.md\n";
  return 0;
}

}  // namespace aerobat::cli
