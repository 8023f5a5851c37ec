// The answers to the thesis's open questions (report/answers_section.h).
#include "aerobat/report/answers_section.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <tuple>

#include "aerobat/error.h"
#include "aerobat/simulation/scenario.h"

namespace aerobat::report {

namespace fs = std::filesystem;

namespace {

/// The runs one row compares against each other: the same scenario, plant, premise, option and case.
using Group = std::tuple<std::string, std::string, std::string, std::string, std::string>;
Group group_of(const simulation::CompareRow& r) { return {r.scenario, r.plant, r.moment, r.option, r.tag}; }

using simulation::tracked;

/// The rows of `rows` by group, in the order their groups first appear.
std::vector<std::pair<Group, std::vector<const simulation::CompareRow*>>> grouped(
    const std::vector<simulation::CompareRow>& rows) {
  std::vector<std::pair<Group, std::vector<const simulation::CompareRow*>>> out;
  for (const simulation::CompareRow& r : rows) {
    const Group g = group_of(r);
    auto at = std::find_if(out.begin(), out.end(), [&](const auto& entry) { return entry.first == g; });
    if (at == out.end()) {
      out.push_back({g, {}});
      at = out.end() - 1;
    }
    at->second.push_back(&r);
  }
  return out;
}

double rms_error(const simulation::RunSummary& s) { return s.rms_position_error_m; }
double rms_error_after(const simulation::RunSummary& s) { return s.rms_position_error_after_transient_m; }
double peak_moment(const simulation::RunSummary& s) { return s.peak_moment_Nm; }
double rms_moment(const simulation::RunSummary& s) { return s.rms_moment_Nm; }
double rms_thrust_ddot(const simulation::RunSummary& s) { return s.rms_thrust_ddot_Nps2; }
double hover_acceleration(const simulation::RunSummary& s) { return s.peak_angular_acceleration_in_hover_radps2; }
double infeasible(const simulation::RunSummary& s) { return s.infeasible_lookup_s; }

std::vector<std::string> names_in_order(const std::vector<simulation::CompareRow>& rows,
                                        const std::string simulation::CompareRow::*field) {
  std::vector<std::string> names;
  for (const simulation::CompareRow& r : rows) {
    if (std::find(names.begin(), names.end(), r.*field) == names.end()) names.push_back(r.*field);
  }
  return names;
}

/// Two figures of one group within this fraction of the larger are a tie: rules that coincide by
/// construction (blended is coordinated in cruise and closest in hover; closest is the beta-coordinated
/// attitude in hover) agree to their solvers' tolerances, and a difference below a millionth is none a
/// reader would act on.
constexpr double kTieRelative = 1e-6;

/// Per figure, over the groups in which every run was tracked: how often each name was alone the least,
/// how many groups tied for the least, and how many groups had the figure at all (a group in which
/// every run's figure is 0 has none: e.g. no hover in the trajectory, so no hover acceleration).
struct BestCounts {
  std::map<std::string, int> best;
  int groups = 0, ties = 0;
};

BestCounts best_counts(const std::vector<simulation::CompareRow>& rows, const std::string simulation::CompareRow::*field,
                       double (*metric)(const simulation::RunSummary&)) {
  BestCounts out;
  for (const auto& [group, members] : grouped(rows)) {
    if (members.size() < 2 || !std::all_of(members.begin(), members.end(), [](auto* r) { return tracked(*r); })) continue;
    if (std::all_of(members.begin(), members.end(), [&](auto* r) { return metric(r->summary) == 0.0; })) continue;
    ++out.groups;
    const double least = metric((*std::min_element(members.begin(), members.end(), [&](auto* x, auto* y) {
                                  return metric(x->summary) < metric(y->summary);
                                }))->summary);
    std::vector<const simulation::CompareRow*> at_least;
    for (const simulation::CompareRow* r : members) {
      if (metric(r->summary) - least <= kTieRelative * std::abs(metric(r->summary))) at_least.push_back(r);
    }
    if (at_least.size() > 1) {
      ++out.ties;
    } else {
      ++out.best[at_least.front()->*field];
    }
  }
  return out;
}

/// "of 5 groups: a 3, b 1, tied 1" ("of 1 group: ...").
std::string tally(const std::vector<std::string>& names, const BestCounts& counts) {
  std::string text = "of " + std::to_string(counts.groups) + (counts.groups == 1 ? " group: " : " groups: ");
  for (std::size_t i = 0; i < names.size(); ++i) {
    const auto found = counts.best.find(names[i]);
    text += (i ? ", " : "") + names[i] + " " + std::to_string(found == counts.best.end() ? 0 : found->second);
  }
  return text + ", tied " + std::to_string(counts.ties);
}

/// A figure of a run and the table column that holds it.
struct Figure {
  const char* column;
  double (*get)(const simulation::RunSummary&);
};

/// One row per run: its group (scenario, plant, premise, option), the compared name (`field`, headed
/// `name_column`), its class, then `figures`: numbers when it was flown to the end, "-" otherwise (a lost
/// or diverged run's peaks are not numbers to compare).
CsvTable runs_table(const std::vector<simulation::CompareRow>& rows, const std::string simulation::CompareRow::*field,
                    const std::string& name_column, const std::vector<Figure>& figures) {
  std::vector<std::string> columns = {"scenario", "plant", "moment", "option", name_column, "outcome"};
  for (const Figure& f : figures) columns.emplace_back(f.column);
  CsvTable table(columns);
  for (const simulation::CompareRow& r : rows) {
    std::vector<Cell> row = {r.scenario, r.plant, r.moment, r.option, r.*field, simulation::to_string(r.summary.outcome)};
    for (const Figure& f : figures) {
      if (r.summary.result.completed()) {
        row.emplace_back(f.get(r.summary));
      } else {
        row.emplace_back("-");
      }
    }
    table.add_row(row);
  }
  return table;
}

/// "a 2 of 8 (1 degraded, 1 lost), b 0 of 8": per name of `field`, in order, the runs not tracked and
/// their classes (the table names each one with its class).
std::string untracked_text(const std::vector<simulation::CompareRow>& rows, const std::string simulation::CompareRow::*field) {
  std::string text;
  for (const std::string& name : names_in_order(rows, field)) {
    std::map<simulation::Outcome, int> classes;
    int runs = 0, untracked = 0;
    for (const simulation::CompareRow& r : rows) {
      if (r.*field != name) continue;
      ++runs;
      if (tracked(r)) continue;
      ++untracked;
      ++classes[r.summary.outcome];
    }
    text += (text.empty() ? "" : ", ") + name + " " + std::to_string(untracked) + " of " + std::to_string(runs);
    std::string detail;
    for (const auto& [outcome, count] : classes) {
      detail += (detail.empty() ? "" : ", ") + std::to_string(count) + " " + simulation::to_string(outcome);
    }
    if (!detail.empty()) text += " (" + detail + ")";
  }
  return text;
}

void add_lookup_answers(const std::vector<simulation::CompareRow>& rows, ReportWriter& writer) {
  writer.heading(3, "Other look-up rules (thesis sec. 8.2, first question)");
  const CsvTable table = runs_table(rows, &simulation::CompareRow::lookup, "lookup",
                                    {{"rms_position_error_m", rms_error},
                                     {"peak_moment_Nm", peak_moment},
                                     {"peak_angular_acceleration_in_hover_radps2", hover_acceleration},
                                     {"infeasible_lookup_s", infeasible}});
  const std::vector<std::string> rules = names_in_order(rows, &simulation::CompareRow::lookup);
  const BestCounts hover = best_counts(rows, &simulation::CompareRow::lookup, hover_acceleration);
  const BestCounts moment = best_counts(rows, &simulation::CompareRow::lookup, peak_moment);
  const BestCounts error = best_counts(rows, &simulation::CompareRow::lookup, rms_error);
  writer.paragraph(
      "Every look-up rule flown on the same trajectories, plants and options (docs/control.md: `coordinated` "
      "and `beta_coordinated` are the thesis's, `closest` and `blended` the orientation nearest a reference "
      "subject to the force balance, solved with NLopt). Over the groups (scenario, plant, premise, option) in "
      "which every rule tracked, the rule alone with the least figure, or a tie (within a millionth), "
      "counted: peak angular acceleration in hover (groups whose trajectory hovers), " + tally(rules, hover) +
      "; peak moment, " + tally(rules, moment) + "; RMS position error, " + tally(rules, error) +
      ". Runs not tracked: " + untracked_text(rows, &simulation::CompareRow::lookup) +
      " (the table gives each one's class). These hold for the scenarios, plants and options of the table "
      "only.");
  writer.table({"answers_lookups", "The look-up rules on the same trajectories",
                "Errors of the true state over the whole run; '-' for a run that was lost or diverged (its class "
                "says when). Hover: where the reference speed is below 1e-6 m/s.",
                table});
}

void add_controller_answers(const std::vector<simulation::CompareRow>& rows, ReportWriter& writer) {
  writer.heading(3, "Back-stepping against gain-scheduled LQR, tuned alike (thesis sec. 8.2, second question)");
  const CsvTable table = runs_table(rows, &simulation::CompareRow::controller, "controller",
                                    {{"rms_position_error_m", rms_error},
                                     {"rms_position_error_after_transient_m", rms_error_after},
                                     {"peak_moment_Nm", peak_moment},
                                     {"rms_moment_Nm", rms_moment},
                                     {"rms_thrust_ddot_Nps2", rms_thrust_ddot}});
  const std::vector<std::string> laws = names_in_order(rows, &simulation::CompareRow::controller);
  const BestCounts error = best_counts(rows, &simulation::CompareRow::controller, rms_error);
  const BestCounts moment = best_counts(rows, &simulation::CompareRow::controller, peak_moment);
  const BestCounts effort = best_counts(rows, &simulation::CompareRow::controller, rms_moment);
  std::map<std::string, int> tracked_runs, runs;
  for (const simulation::CompareRow& r : rows) {
    ++runs[r.controller];
    if (tracked(r)) ++tracked_runs[r.controller];
  }
  std::string flown;
  for (const std::string& law : laws) {
    flown += (flown.empty() ? "" : ", ") + law + " " + std::to_string(tracked_runs[law]) + " of " + std::to_string(runs[law]);
  }
  writer.paragraph(
      "Each controller flown with the gains its own tuning found (`aerobat tune`, the same cost and the same "
      "training scenarios for both; docs/tuning.md) on scenarios other than the training ones: the held-out "
      "segments and the thesis's scenarios, of which two training segments are excerpts, so these are not "
      "unseen in the strict sense. Tracked: " + flown + ". Over the groups in which both tracked, the law "
      "alone with the lower figure, or a tie (within a millionth), counted: RMS position error, " +
      tally(laws, error) + "; peak moment, " + tally(laws, moment) + "; RMS moment, " + tally(laws, effort) +
      ". Runs not tracked: " + untracked_text(rows, &simulation::CompareRow::controller) +
      ". These hold for these scenarios, plants and options, and for these tunings only (one training set, "
      "one cost, one budget). The LQR states no Lyapunov function for the nonlinear loop; the back-stepping "
      "controller's holds on the simple model only (docs/control.md), so its finite-section rows are as "
      "empirical as the LQR's.");
  writer.table({"answers_controllers", "Back-stepping and LQR on the held-out scenarios",
                "Errors of the true state; RMS moment and RMS T'' are the control effort the tuning cost weighs. "
                "'-' for a run that was lost or diverged.",
                table});
}

/// A fraction as a percentage with one decimal, for a sentence ("85.1 %"); the tables keep full precision.
std::string percent(double fraction) {
  char text[32];
  std::snprintf(text, sizeof text, "%.1f %%", 100.0 * fraction);
  return text;
}

void add_campaign_answers(const std::vector<CampaignResults>& campaigns, ReportWriter& writer) {
  writer.heading(3, "Monte Carlo success and the domain of attraction, per controller");
  CsvTable overall({"controller", "scenario", "runs", "successes", "diverged", "success_rate", "wilson_lower", "wilson_upper"});
  CsvTable bins({"controller", "combined_error_lower", "combined_error_upper", "runs", "successes", "success_rate",
                 "wilson_lower", "wilson_upper"});
  std::string text;
  for (const CampaignResults& c : campaigns) {
    const simulation::MonteCarloSummary& s = c.summary;
    overall.add_row({c.name, c.scenario, static_cast<long>(s.runs), static_cast<long>(s.successes),
                     static_cast<long>(s.diverged), s.rate, s.wilson_lower, s.wilson_upper});
    for (const simulation::SuccessBin& b : s.by_combined) {
      bins.add_row({c.name, b.lower, b.upper, static_cast<long>(b.runs), static_cast<long>(b.successes), b.rate,
                    b.wilson_lower, b.wilson_upper});
    }
    const simulation::SuccessBin* edge = s.by_combined.empty() ? nullptr : &s.by_combined.back();
    text += (text.empty() ? "" : "; ") + c.name + ": " + percent(s.rate) + " of " + std::to_string(s.runs) +
            " runs (95 % interval " + percent(s.wilson_lower) + " to " + percent(s.wilson_upper) + ")";
    if (edge) text += ", " + percent(edge->rate) + " in the outermost bin of initial error";
  }
  writer.paragraph("The same campaign (scenario, random initial errors, plant-parameter errors and estimator noise, "
                   "seeded alike) flown by each controller with its tuned gains. Success: " + text +
                   ". 'combined' bins the largest of the position, velocity and attitude errors as a fraction of "
                   "its maximum: the success rate against it is the estimate of each controller's domain of "
                   "attraction within the campaign's range, and says nothing beyond it.");
  writer.table({"answers_montecarlo", "Monte Carlo success per controller", "", overall});
  writer.table({"answers_attraction", "Success against the combined initial error, per controller", "", bins});
}

}  // namespace

AnswersResults read_answers(const std::string& dir) {
  AnswersResults results;
  if (dir.empty()) return results;
  if (!fs::is_directory(dir)) throw InputError(dir, 0, "--answers", "not a directory");
  const fs::path root(dir);
  if (fs::exists(root / "lookups" / "metrics.csv")) {
    results.lookups = simulation::read_comparison_csv((root / "lookups" / "metrics.csv").string());
  }
  if (fs::is_directory(root / "controllers")) {
    std::vector<fs::path> laws;
    for (const auto& entry : fs::directory_iterator(root / "controllers")) {
      if (entry.is_directory()) laws.push_back(entry.path());
    }
    std::sort(laws.begin(), laws.end());
    for (const fs::path& law : laws) {
      const std::string metrics = (law / "metrics.csv").string();
      std::vector<simulation::CompareRow> rows = simulation::read_comparison_csv(metrics);
      for (const simulation::CompareRow& r : rows) {
        if (r.controller != law.filename().string()) {
          throw InputError(metrics, 0, "controller", "a row flown by another law than its folder " + law.filename().string(),
                           r.controller);
        }
      }
      results.controllers.insert(results.controllers.end(), rows.begin(), rows.end());
    }
  }
  if (fs::is_directory(root / "montecarlo")) {
    ClosedLoopInputs inputs;
    inputs.montecarlo_dir = (root / "montecarlo").string();
    results.campaigns = read_closed_loop_results(inputs).campaigns;
  }
  if (results.empty()) {
    throw InputError(dir, 0, "--answers", "holds none of lookups/metrics.csv, controllers/<law>/metrics.csv, montecarlo/");
  }
  return results;
}

void add_answers_section(const AnswersResults& results, ReportWriter& writer) {
  if (results.empty()) return;
  writer.heading(2, "The thesis's open questions, answered");
  writer.paragraph("Thesis sec. 8.2 asks whether other cost functions give better look-up rules, and whether the "
                   "back-stepping design gains anything over a gain-scheduled LQR. The tables below answer with "
                   "runs of this toolkit (docs/report.md gives the commands); every sentence's counts are computed "
                   "from the tables' rows.");
  if (!results.lookups.empty()) add_lookup_answers(results.lookups, writer);
  if (!results.controllers.empty()) add_controller_answers(results.controllers, writer);
  if (!results.campaigns.empty()) add_campaign_answers(results.campaigns, writer);
}

}  // namespace aerobat::report
