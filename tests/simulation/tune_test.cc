// The tuner (simulation/tune.h, docs/tuning.md): its cost, its search, its journal and its file.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>

#include "aerobat/error.h"
#include "aerobat/simulation/tune.h"
#include "test_support.h"

namespace aerobat::simulation {
namespace {

namespace fs = std::filesystem;
using testing::lines_of;
using testing::read_text;
using testing::source_path;

/// A short hover step (1.6 s at 2 ms steps, started 0.2 m off): cheap enough for a search of a few
/// evaluations, long enough for the gains to matter.
std::string short_hover_text(const std::string& plant = "simple") {
  return "scenario: short_hover\n"
         "planform: " + source_path("planforms/nexus.yaml") + "\n"
         "plant: " + plant + "\n"
         "lookup: beta_coordinated\n"
         "trajectory:\n"
         "  type: waypoints\n"
         "  waypoints:\n"
         "    - p_m: [0, 0, -5]\n"
         "      hold_s: 0.3\n"
         "      transition_s: 1.0\n"
         "    - p_m: [0.5, 0, -5]\n"
         "      hold_s: 0.3\n"
         "simulation:\n"
         "  dt_s: 0.002\n"
         "  initial_offset_m: [0.2, 0.1, -0.1]\n"
         "  transient_s: 0.8\n";
}

class Tune : public ::testing::Test {
 protected:
  void SetUp() override { dir_ = testing::unique_temp_dir("aerobat-tune"); }
  void TearDown() override {
    std::error_code ignored;
    fs::remove_all(dir_, ignored);
  }
  std::string path(const std::string& name) const { return (dir_ / name).string(); }
  /// The scenario written to a file of the directory (the fingerprint reads it) and loaded.
  Scenario scenario_file(const std::string& name, const std::string& text) const {
    std::ofstream(path(name)) << text;
    return load_scenario(path(name));
  }
  TuneProblem short_problem() const {
    return TuneProblem({tune_scenario(scenario_file("short_hover.yaml", short_hover_text()))}, control::ControllerLaw::kBackstepping);
  }
  fs::path dir_;
};

/// The worst figures a completed run can report without being lost: far beyond any real run's.
RunSummary absurd_but_completed() {
  RunSummary s;
  s.result.termination = Termination::kCompleted;
  s.outcome = Outcome::kDegraded;
  s.rms_position_error_m = 1e6;
  s.rms_moment_Nm = 1e6;
  s.rms_thrust_ddot_Nps2 = 1e9;
  return s;
}

RunSummary lost_at(double t_s) {
  RunSummary s;
  s.result.termination = Termination::kLost;
  s.result.stopped_at_s = t_s;
  s.outcome = Outcome::kLost;
  return s;
}

TEST_F(Tune, CostOrdersALostRunAboveAnyFlownOneAndALaterLossBelowAnEarlierOne) {
  const CostReferences references{0.2, 1.0, 10.0};
  constexpr double kDuration_s = 10.0;
  for (std::size_t set_size : {1u, 3u}) {
    const RunCost flown = run_cost(absurd_but_completed(), kDuration_s, references, set_size);
    const RunCost late = run_cost(lost_at(0.999 * kDuration_s), kDuration_s, references, set_size);
    const RunCost early = run_cost(lost_at(0.1), kDuration_s, references, set_size);
    EXPECT_TRUE(flown.flown);
    EXPECT_FALSE(late.flown);
    EXPECT_LE(flown.value, kFlownCostCeiling);  // tanh rounds to 1 for so large a raw cost
    EXPECT_GT(late.value, flown.value);
    EXPECT_GT(early.value, late.value);
    // The mean over the set: one failure, the others flown at the ceiling, still above any set flown whole.
    const double mean_with_failure = (late.value + static_cast<double>(set_size - 1) * flown.value) / static_cast<double>(set_size);
    EXPECT_GT(mean_with_failure, kFlownCostCeiling);
  }
}

TEST_F(Tune, CostOfRealFailedRunsLiesAboveTheFlownRunAndOrdersThemByTimeFlown) {
  // The helix on the finite-section plant: flown with a fast rate loop, lost with the default's slower
  // one, diverged earlier with a slow attitude loop.
  const std::string helix = "scenario: short_helix\n"
                            "planform: " + source_path("planforms/nexus.yaml") + "\n"
                            "plant: finite_section\n"
                            "lookup: coordinated\n"
                            "trajectory: {type: helix, centre_m: [0, 0, -10], radius_m: 5.0, rate_radps: 0.8, duration_s: 1.5}\n"
                            "simulation: {dt_s: 0.001, initial_offset_m: [0.3, -0.2, 0.1], transient_s: 1}\n";
  const Scenario flown = scenario_file("flown.yaml", helix + "controller: {k_eta: 30}\n");
  const Scenario lost = scenario_file("lost.yaml", helix + "controller: {k_eta: 3}\n");
  const Scenario early = scenario_file("early.yaml", helix + "controller: {c_psi: 2}\n");
  const std::vector<TuneRun> runs = fly_scenarios({flown, lost, early}, 2);
  ASSERT_TRUE(runs[0].summary.result.completed()) << runs[0].summary.result.reason;
  ASSERT_FALSE(runs[1].summary.result.completed());
  ASSERT_FALSE(runs[2].summary.result.completed());
  ASSERT_GT(runs[1].summary.result.stopped_at_s, runs[2].summary.result.stopped_at_s);
  EXPECT_GT(runs[1].cost.value, runs[0].cost.value);
  EXPECT_GT(runs[2].cost.value, runs[1].cost.value);
  EXPECT_GT(runs[0].cost.raw, 0.0);
  EXPECT_EQ(runs[0].cost.value, kFlownCostCeiling * std::tanh(runs[0].cost.raw / kFlownCostCeiling));
}

TEST_F(Tune, ReferencesComeFromTheAircraft) {
  const TuneProblem problem = short_problem();
  const Scenario& s = problem.scenarios()[0].scenario;
  const ScenarioModels models = load_models(s);
  const CostReferences r = cost_references(models.planform, s.outcome.resolve(models.planform));
  EXPECT_DOUBLE_EQ(r.position_m, 0.25 * models.planform.horizontal.span_m());
  EXPECT_DOUBLE_EQ(r.moment_Nm, moment_authority_Nm(models.planform));
  EXPECT_GT(r.thrust_ddot_Nps2, 0.0);
}

TEST_F(Tune, SearchLowersTheCostOfAShortTrainingSet) {
  const TuneProblem problem = short_problem();
  TuneSpec spec;
  spec.budget = 24;
  spec.threads = 1;
  const TuneResult r = tune(problem, spec);
  EXPECT_LT(r.cost_after, r.cost_before);
  EXPECT_NE(r.tuned, r.start);
  // The result is what the tuned gains fly.
  EXPECT_EQ(problem.cost(r.tuned, 1), r.cost_after);
  EXPECT_LE(r.evaluations, spec.budget + 1);
  for (std::size_t i = 0; i < r.tuned.size(); ++i) {
    EXPECT_LE(r.tuned[i], r.start[i] * kBoundFactor * (1 + 1e-12));
    EXPECT_GE(r.tuned[i], r.start[i] / kBoundFactor * (1 - 1e-12));
  }
}

TEST_F(Tune, SearchOfTheLqrWeightsLowersTheCostOnTheSameSet) {
  const TuneProblem problem({tune_scenario(scenario_file("short_hover.yaml", short_hover_text()))}, control::ControllerLaw::kLqr);
  TuneSpec spec;
  spec.law = control::ControllerLaw::kLqr;
  spec.budget = 20;
  const TuneResult r = tune(problem, spec);
  EXPECT_LT(r.cost_after, r.cost_before);
  // The start is the LQR's own default maxima, in the file's keys (the attitude in degrees).
  EXPECT_DOUBLE_EQ(r.start[2], control::LqrWeights{}.attitude_rad * math::kDegreesPerRadian);
  EXPECT_EQ(problem.cost(r.tuned, 2), r.cost_after);
}

TEST_F(Tune, TwoSearchesOfTheSameInputsAgreeBitForBitWhateverTheThreads) {
  const TuneProblem problem = short_problem();
  TuneSpec spec;
  spec.budget = 10;
  spec.threads = 1;
  const TuneResult a = tune(problem, spec, path("a.journal"));
  spec.threads = 2;
  const TuneResult b = tune(problem, spec, path("b.journal"));
  EXPECT_EQ(std::memcmp(a.tuned.data(), b.tuned.data(), a.tuned.size() * sizeof(double)), 0);
  EXPECT_EQ(std::memcmp(&a.cost_after, &b.cost_after, sizeof(double)), 0);
  EXPECT_EQ(read_text(path("a.journal")), read_text(path("b.journal")));
  EXPECT_EQ(a.replayed, 0);
}

TEST_F(Tune, AJournalCutInHalfResumesToTheSameResult) {
  const TuneProblem problem = short_problem();
  TuneSpec spec;
  spec.budget = 10;
  const TuneResult whole = tune(problem, spec, path("whole.journal"));
  const std::vector<std::string> lines = lines_of(read_text(path("whole.journal")));
  ASSERT_GT(lines.size(), 4u);
  // The header, half the evaluations, and half of the next line (an interrupted write).
  const std::size_t kept = 1 + (lines.size() - 1) / 2;
  {
    std::ofstream cut(path("cut.journal"));
    for (std::size_t i = 0; i < kept; ++i) cut << lines[i] << "\n";
    cut << lines[kept].substr(0, lines[kept].size() / 2);
  }
  const TuneResult resumed = tune(problem, spec, path("cut.journal"));
  EXPECT_EQ(resumed.replayed, static_cast<int>(kept - 1));
  EXPECT_EQ(resumed.evaluations, whole.evaluations);
  EXPECT_EQ(std::memcmp(whole.tuned.data(), resumed.tuned.data(), whole.tuned.size() * sizeof(double)), 0);
  EXPECT_EQ(std::memcmp(&whole.cost_after, &resumed.cost_after, sizeof(double)), 0);
  EXPECT_EQ(read_text(path("cut.journal")), read_text(path("whole.journal")));
}

TEST_F(Tune, AJournalOfOtherInputsIsRefused) {
  const TuneProblem problem = short_problem();
  TuneSpec spec;
  spec.budget = 3;
  tune(problem, spec, path("j.journal"));
  const std::string before = read_text(path("j.journal"));
  spec.budget = 4;
  try {
    tune(problem, spec, path("j.journal"));
    FAIL() << "a journal of another budget was replayed";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), path("j.journal"));
    EXPECT_NE(std::string(e.what()).find("another search"), std::string::npos) << e.what();
    EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos);
  }
  EXPECT_EQ(read_text(path("j.journal")), before);  // left as it was
  // Another scenario (a changed file) is another search too.
  const TuneProblem other({tune_scenario(scenario_file("other.yaml", short_hover_text("finite_section")))},
                          control::ControllerLaw::kBackstepping);
  spec.budget = 3;
  EXPECT_THROW(tune(other, spec, path("j.journal")), InputError);
}

TEST_F(Tune, TrainingScenariosMustShareTheStartingGains) {
  Scenario a = scenario_file("a.yaml", short_hover_text());
  Scenario b = scenario_file("b.yaml", short_hover_text() + "controller:\n  k_psi: 3\n");
  try {
    TuneProblem({tune_scenario(a), tune_scenario(b)}, control::ControllerLaw::kBackstepping);
    FAIL() << "scenarios of different gains were accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "controller.k_psi");
    EXPECT_EQ(e.value(), "3");
  }
}

TEST_F(Tune, GainsFileRoundTripsExactly) {
  for (control::ControllerLaw law : {control::ControllerLaw::kBackstepping, control::ControllerLaw::kLqr}) {
    TunedGains g;
    g.law = law;
    for (std::size_t i = 0; i < tuned_parameters(law).size(); ++i) g.values.push_back(std::nextafter(1.0 + 0.1 * static_cast<double>(i), 3.0));
    g.cost_before = 0.123456789012345678;
    g.cost_after = 0.1 / 3.0;
    g.evaluations = 17;
    g.stop_reason = "evaluation budget used";
    g.seed = 18446744073709551615ull;
    g.training = {{"data/scenarios/tuning/a.yaml", "0123456789abcdef"}, {"b \"quoted\".yaml", "fedcba9876543210"}};
    g.inputs_id = "00000000deadbeef";
    g.command = "aerobat tune a.yaml --controller " + std::string(to_string(law)) + " -o g.yaml";
    const TunedGains back = parse_tuned_gains(tuned_gains_yaml(g), "g.yaml");
    EXPECT_EQ(back.law, g.law);
    EXPECT_EQ(back.values, g.values);
    EXPECT_EQ(back.cost_before, g.cost_before);
    EXPECT_EQ(back.cost_after, g.cost_after);
    EXPECT_EQ(back.evaluations, g.evaluations);
    EXPECT_EQ(back.stop_reason, g.stop_reason);
    EXPECT_EQ(back.seed, g.seed);
    ASSERT_EQ(back.training.size(), 2u);
    EXPECT_EQ(back.training[1].file, g.training[1].file);
    EXPECT_EQ(back.training[1].fingerprint, g.training[1].fingerprint);
    EXPECT_EQ(back.inputs_id, g.inputs_id);
    EXPECT_EQ(back.command, g.command);
    // Applied, the file selects its law and sets every parameter.
    Scenario s = parse_scenario(short_hover_text(), path("s.yaml"));
    apply_tuned_gains(back, s);
    EXPECT_EQ(s.controller_law, law);
    const std::vector<double> applied = parameter_values(s, law);
    ASSERT_EQ(applied.size(), g.values.size());
    // Exact but for the LQR's attitude, kept in radians and read back in degrees (a rounding each way).
    for (std::size_t i = 0; i < applied.size(); ++i) EXPECT_DOUBLE_EQ(applied[i], g.values[i]) << tuned_parameters(law)[i].key;
  }
}

TEST_F(Tune, EveryStopReasonRoundTripsAndAnotherIsRefused) {
  TunedGains g;
  g.values = parameter_values(parse_scenario(short_hover_text(), path("s.yaml")), control::ControllerLaw::kBackstepping);
  g.training = {{"a.yaml", "0123456789abcdef"}};
  g.inputs_id = "00000000deadbeef";
  g.command = "aerobat tune a.yaml --controller backstepping -o g.yaml";
  for (const std::string& reason : tune_stop_reasons()) {
    g.stop_reason = reason;
    EXPECT_EQ(parse_tuned_gains(tuned_gains_yaml(g), "g.yaml").stop_reason, reason);
  }
  g.stop_reason = "converged";
  try {
    parse_tuned_gains(tuned_gains_yaml(g), "g.yaml");
    FAIL() << "an unknown stop reason was accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "stop_reason");
    EXPECT_EQ(e.value(), "\"converged\"");  // as written, quoted
  }
  // A file of version 1, written before stop_reason, is refused by its version, not by a missing key.
  g.stop_reason = "success";
  std::string old = tuned_gains_yaml(g);
  old.replace(old.find("tuned_gains: 2"), 14, "tuned_gains: 1");
  try {
    parse_tuned_gains(old, "g.yaml");
    FAIL() << "a file of version 1 was accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "tuned_gains");
  }
}

TEST_F(Tune, SearchRecordsWhyItStopped) {
  const TuneProblem problem = short_problem();
  TuneSpec spec;
  spec.budget = 3;  // fewer than BOBYQA's 2n + 1 = 17 interpolation points
  EXPECT_EQ(tune(problem, spec).stop_reason, "evaluation budget used");
}

/// The journal's lines with the cost of evaluation `index` (0: the start) moved one bit up.
std::string with_cost_one_bit_up(const std::string& journal, std::size_t index) {
  std::vector<std::string> lines = lines_of(journal);
  std::string& line = lines.at(index + 1);
  const std::size_t at = line.rfind(' ') + 1;
  const double cost = std::strtod(line.c_str() + at, nullptr);
  char text[40];
  std::snprintf(text, sizeof text, "%a", std::nextafter(cost, 2.0 * cost));
  line = line.substr(0, at) + text;
  std::string out;
  for (const std::string& l : lines) out += l + "\n";
  return out;
}

TEST_F(Tune, AJournalWhoseCostsThisBuildDoesNotComputeFailsTheReproductionCheck) {
  const TuneProblem problem = short_problem();
  TuneSpec spec;
  spec.budget = 3;
  spec.threads = 1;
  const TuneResult honest = tune(problem, spec, path("j.journal"));
  // An honest journal passes: its costs are what this build flies.
  EXPECT_NO_THROW(check_costs_reproduce(honest, problem.fly(honest.start, 1), problem.fly(honest.tuned, 1), path("j.journal")));
  // The start's cost one bit off, as a build of other physics would have written it.
  const std::string edited = with_cost_one_bit_up(read_text(path("j.journal")), 0);
  std::ofstream(path("j.journal")) << edited;
  const TuneResult replayed = tune(problem, spec, path("j.journal"));
  ASSERT_EQ(replayed.replayed, replayed.evaluations);  // the inputs id cannot tell: every cost replayed
  try {
    check_costs_reproduce(replayed, problem.fly(replayed.start, 1), problem.fly(replayed.tuned, 1), path("j.journal"));
    FAIL() << "a journal's edited cost passed";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), path("j.journal"));
    EXPECT_EQ(e.field(), "cost_before");
    EXPECT_NE(std::string(e.what()).find("not what this build computes"), std::string::npos) << e.what();
    EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos);
  }
}

TEST_F(Tune, AJournalWithOnePointAtTwoCostsIsRefused) {
  const TuneProblem problem = short_problem();
  TuneSpec spec;
  spec.budget = 3;
  tune(problem, spec, path("j.journal"));
  const std::vector<std::string> lines = lines_of(read_text(path("j.journal")));
  ASSERT_GE(lines.size(), 3u);
  // The start's line again (the same point, the same cost) is harmless; with another cost it is not.
  std::ofstream(path("same.journal")) << read_text(path("j.journal")) << lines[1] << "\n";
  EXPECT_NO_THROW(tune(problem, spec, path("same.journal")));
  const std::string other_cost = with_cost_one_bit_up(read_text(path("j.journal")) + lines[1] + "\n", lines.size() - 1);
  std::ofstream(path("two.journal")) << other_cost;
  try {
    tune(problem, spec, path("two.journal"));
    FAIL() << "a point with two costs was replayed";
  } catch (const InputError& e) {
    EXPECT_EQ(e.file(), path("two.journal"));
    EXPECT_EQ(e.line(), static_cast<int>(lines.size()) + 1);  // the header is line 1
    EXPECT_NE(std::string(e.what()).find("twice with different costs"), std::string::npos) << e.what();
  }
}

/// A journal of one evaluation line: eight log-gains (the first `first`, the others zero) and a cost.
std::string journal_with_first_number(const std::string& first) {
  std::string text = "# aerobat tune journal: inputs=0123456789abcdef; law=backstepping; budget=60; parameters=8\n";
  text += first;
  for (int i = 1; i < 8; ++i) text += " 0x0p+0";
  return text + " 0x1.8p+3\n";
}

// Found by tune_journal_fuzz (tests/fuzz/corpus/tune_journal/defect_exponent_two_signs.journal): libstdc++'s
// std::from_chars reads a sign after "0x" and an exponent of two signs, so "-0x-1p+0" read as +1 and
// "0x1p+-1" as 0.5. A number is what %a writes or the line is refused.
TEST_F(Tune, AJournalNumberWithASecondSignIsRefused) {
  const std::string id = "0123456789abcdef";
  for (const char* word : {"-0x-1p+0", "0x-1p+0", "0x1p+-1", "0x1p-+1", "0x0p+-0", "0x1", "0x1.p+0", "0xp+0",
                          "0x1p+", "0x1p+0x", "0x+1p+0", "0x1P+0"}) {
    try {
      parse_tune_journal(journal_with_first_number(word), "j.journal", id, 8, 60);
      ADD_FAILURE() << word << " was read as a number";
    } catch (const InputError& e) {
      EXPECT_EQ(e.line(), 2) << word;
      EXPECT_EQ(e.value(), word);
      EXPECT_NE(std::string(e.what()).find("expected a hexadecimal float"), std::string::npos) << e.what();
    }
  }
  // What %a writes is read exactly, the sign as written.
  for (const double x : {-1.0, 0.5, -0.0, 0x1.62e42fefa39efp-1, -0x1.fffffffffffffp+1023, 0x0.0000000000001p-1022}) {
    char word[40];
    std::snprintf(word, sizeof word, "%a", x);
    const TuneJournal j = parse_tune_journal(journal_with_first_number(word), "j.journal", id, 8, 60);
    ASSERT_EQ(j.lines.size(), 1u) << word;
    ASSERT_EQ(j.costs.size(), 1u) << word;
    std::uint64_t bits = 0;
    std::memcpy(&bits, &x, sizeof x);
    EXPECT_EQ(j.costs.begin()->first[0], bits) << word;
    EXPECT_EQ(j.costs.begin()->second, 12.0) << word;
  }
}

TEST_F(Tune, GainsOfOneLawOverAScenarioSettingTheOthersParametersAreRefused) {
  TunedGains lqr;
  lqr.law = control::ControllerLaw::kLqr;
  lqr.values = parameter_values(parse_scenario(short_hover_text(), path("s.yaml")), lqr.law);
  lqr.source = "lqr_gains.yaml";
  TunedGains backstepping;
  backstepping.values = parameter_values(parse_scenario(short_hover_text(), path("s.yaml")), backstepping.law);
  backstepping.source = "bs_gains.yaml";
  struct Case {
    const char* controller;
    const TunedGains* gains;
    const char* key;
    const char* value;
  };
  const Case cases[] = {
      {"controller:\n  k_eta: 30\n", &lqr, "controller.k_eta", "30"},
      {"controller:\n  angular_acceleration_gain: 0.5\n", &lqr, "controller.angular_acceleration_gain", "0.5"},
      {"controller:\n  moment_feedforward: true\n", &lqr, "controller.moment_feedforward", "true"},
      {"controller:\n  law: lqr\n  lqr: {attitude_deg: 30}\n", &backstepping, "controller.lqr.attitude_deg", "30"},
  };
  for (const Case& c : cases) {
    Scenario s = parse_scenario(short_hover_text() + c.controller, path("scenario.yaml"));
    try {
      apply_tuned_gains(*c.gains, s);
      ADD_FAILURE() << c.key << " was left doing nothing";
    } catch (const InputError& e) {
      const std::string what = e.what();
      EXPECT_EQ(e.file(), path("scenario.yaml"));
      EXPECT_EQ(e.field(), c.key);
      EXPECT_EQ(e.value(), c.value);
      EXPECT_NE(what.find(c.gains->source), std::string::npos) << what;
      EXPECT_EQ(what.find('\n'), std::string::npos);
    }
  }
  // The file's own law's parameters it replaces, and the defaults of the other law, pass.
  Scenario own = parse_scenario(short_hover_text() + "controller:\n  k_eta: 30\n  moment_feedforward: true\n", path("own.yaml"));
  EXPECT_NO_THROW(apply_tuned_gains(backstepping, own));
  EXPECT_EQ(own.gains.k_eta, backstepping.values[4]);
  Scenario plain = parse_scenario(short_hover_text(), path("plain.yaml"));
  EXPECT_NO_THROW(apply_tuned_gains(lqr, plain));
  EXPECT_EQ(plain.controller_law, control::ControllerLaw::kLqr);
}

TEST_F(Tune, GainsFileWithAnUnknownKeyIsRefusedInOneLine) {
  TunedGains g;
  g.values = parameter_values(parse_scenario(short_hover_text(), path("s.yaml")), control::ControllerLaw::kBackstepping);
  g.training = {{"a.yaml", "0123456789abcdef"}};
  std::string text = tuned_gains_yaml(g);
  const std::string key = "  k_psi:";
  text.replace(text.find(key), key.size(), "  k_pssi:");
  try {
    parse_tuned_gains(text, "g.yaml");
    FAIL() << "an unknown key was accepted";
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_EQ(e.field(), "gains.k_pssi");
    EXPECT_NE(what.find("did you mean 'k_psi'"), std::string::npos) << what;
    EXPECT_EQ(what.find('\n'), std::string::npos);
  }
  // The other law's key in this law's file.
  std::string lqr_key = tuned_gains_yaml(g);
  lqr_key.replace(lqr_key.find(key), key.size(), "  moment_Nm:");
  EXPECT_THROW(parse_tuned_gains(lqr_key, "g.yaml"), InputError);
}

TEST_F(Tune, BudgetOutsideItsRangeIsRefused) {
  TuneSpec spec;
  spec.budget = 0;
  try {
    spec.validate();
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.field(), "budget");
    EXPECT_EQ(e.value(), "0");
  }
}

}  // namespace
}  // namespace aerobat::simulation
