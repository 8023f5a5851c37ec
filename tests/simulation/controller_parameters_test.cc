// The controller laws' parameter tables (control/controller_parameters.h) against their users: the
// scenario's reader, the Monte Carlo campaign id and the tuner (with its gains file). For every entry of
// each table: a scenario that sets its key reaches the member, the campaign id changes with it, the
// tuner searches it (or this file names it as deliberately not tuned), and a gains file of the other
// law refuses it. A parameter added to a table but not honoured by one of them fails here.
#include <gtest/gtest.h>

#include <iterator>
#include <set>
#include <string>
#include <vector>

#include "aerobat/control/controller_parameters.h"
#include "aerobat/error.h"
#include "aerobat/simulation/monte_carlo.h"
#include "aerobat/simulation/scenario.h"
#include "aerobat/simulation/tune.h"
#include "test_support.h"

namespace aerobat::simulation {
namespace {

using testing::source_path;

/// A hover of the Nexus with `controller` (a YAML line, or "") as its controller section.
std::string scenario_text(const std::string& controller) {
  return "scenario: parameters\nplanform: " + source_path("planforms/nexus.yaml") +
         "\ntrajectory: {type: four_point_hover, first_m: [0, 0, -5], side_m: 4.0}\n" + controller;
}

/// The i-th entry's value in its key's unit for these tests: positive, and no default of either struct.
double distinctive(std::size_t i) { return 0.3125 + 0.0625 * static_cast<double>(i); }

/// The keys a law's table leaves to the tuner's discretion: those it deliberately does not tune.
template <typename Parameter, std::size_t N>
std::set<std::string> untuned_keys(const Parameter (&table)[N]) {
  std::set<std::string> keys;
  for (const Parameter& p : table) {
    if (!p.tuned) keys.insert(p.key);
  }
  return keys;
}

/// The tuner's entry of `key` for `law`, or null.
const TunedParameter* tuned(control::ControllerLaw law, const std::string& key) {
  for (const TunedParameter& p : tuned_parameters(law)) {
    if (p.key == key) return &p;
  }
  return nullptr;
}

/// For a law's table: a scenario that sets an entry's key (`prefix` key: value `suffix`) holds the value,
/// converted to the member's unit, in that member of the law's struct (`of` a scenario), and the
/// struct's defaults in every other member.
template <typename Parameter, std::size_t N, typename Of>
void check_reader(const Parameter (&table)[N], const std::string& prefix, const std::string& suffix, Of of) {
  const auto defaults = of(Scenario{});
  for (std::size_t i = 0; i < N; ++i) {
    const Parameter& e = table[i];
    const double v = distinctive(i);
    ASSERT_NE(e.value(defaults), v) << e.key;
    const auto read = of(parse_scenario(scenario_text(prefix + e.key + ": " + std::to_string(v) + suffix), "a.yaml"));
    EXPECT_EQ(read.*e.member, v * e.to_member) << e.key;
    for (const Parameter& other : table) {
      if (other.member != e.member) {
        EXPECT_EQ(read.*other.member, defaults.*other.member) << e.key << " set " << other.key;
      }
    }
  }
}

/// For a law's table: the tuner searches exactly its tuned entries, reads each from a scenario that sets
/// its key (`prefix` key: value `suffix`) in the key's unit, writes it to its member (`of` a scenario:
/// the law's struct), and the gains file names it.
template <typename Parameter, std::size_t N, typename Of>
void check_tuner(control::ControllerLaw law, const Parameter (&table)[N], const std::string& prefix,
                 const std::string& suffix, Of of) {
  const std::vector<TunedParameter>& tuner = tuned_parameters(law);
  EXPECT_EQ(tuner.size() + untuned_keys(table).size(), N) << to_string(law);
  TunedGains g;
  g.law = law;
  for (std::size_t i = 0; i < tuner.size(); ++i) g.values.push_back(distinctive(i));
  const std::string gains_file = tuned_gains_yaml(g);
  for (std::size_t i = 0; i < N; ++i) {
    const Parameter& e = table[i];
    const TunedParameter* p = tuned(law, e.key);
    if (!e.tuned) {
      EXPECT_EQ(p, nullptr) << e.key << " is marked untuned but the tuner searches it";
      continue;
    }
    ASSERT_NE(p, nullptr) << e.key << " is marked tuned but the tuner does not search it";
    const double v = distinctive(i);
    const Scenario sc = parse_scenario(scenario_text(prefix + e.key + ": " + std::to_string(v) + suffix), "a.yaml");
    EXPECT_DOUBLE_EQ(p->get(sc), v) << e.key;  // exact but for the attitude's degrees -> radians -> degrees
    Scenario set = sc;
    p->set(set, 2.0 * v);
    EXPECT_EQ(of(set).*e.member, 2.0 * v * e.to_member) << e.key;
    EXPECT_NE(gains_file.find("\n  " + std::string(e.key) + ": "), std::string::npos) << e.key << "\n" << gains_file;
  }
}

/// The field of the InputError that applying `gains` to `scenario` throws, or "" if it applies.
std::string refused_field(const TunedGains& gains, Scenario scenario) {
  try {
    apply_tuned_gains(gains, scenario);
  } catch (const InputError& e) {
    return e.field();
  }
  return "";
}

TEST(ControllerParameters, EachTableHasOneEntryPerDoubleOfItsStructWithDistinctKeysAndMembers) {
  // Both structs hold only their doubles: a member added without its table entry changes the size.
  EXPECT_EQ(std::size(control::kBacksteppingParameters) * sizeof(double), sizeof(control::ControllerGains))
      << "a ControllerGains member without its entry in control::kBacksteppingParameters";
  EXPECT_EQ(std::size(control::kLqrParameters) * sizeof(double), sizeof(control::LqrWeights))
      << "an LqrWeights member without its entry in control::kLqrParameters";
  const auto check_distinct = [](const auto& table) {
    std::set<std::string> keys, campaign_names;
    for (std::size_t i = 0; i < std::size(table); ++i) {
      EXPECT_TRUE(keys.insert(table[i].key).second) << table[i].key;
      EXPECT_TRUE(campaign_names.insert(table[i].campaign_name()).second) << table[i].campaign_name();
      for (std::size_t j = 0; j < i; ++j) EXPECT_NE(table[i].member, table[j].member) << table[i].key;
    }
  };
  check_distinct(control::kBacksteppingParameters);
  check_distinct(control::kLqrParameters);
}

TEST(ControllerParameters, EveryParameterAScenarioSetsReachesItsMemberInItsUnitAndNoOther) {
  check_reader(control::kBacksteppingParameters, "controller: {", "}\n", [](const Scenario& s) { return s.gains; });
  check_reader(control::kLqrParameters, "controller: {law: lqr, lqr: {", "}}\n",
               [](const Scenario& s) { return s.lqr_weights; });
}

TEST(ControllerParameters, TheCampaignIdChangesWithEveryParameterOfTheFlownLaw) {
  MonteCarloSpec spec;
  spec.runs = 3;
  Scenario backstepping = parse_scenario(scenario_text(""), "a.yaml");
  backstepping.source_file.clear();  // the id then hashes no file: only the controller's text can differ
  Scenario lqr = backstepping;
  lqr.controller_law = control::ControllerLaw::kLqr;
  std::set<std::string> ids = {campaign_id(backstepping, spec), campaign_id(lqr, spec)};
  ASSERT_EQ(ids.size(), 2u);
  for (std::size_t i = 0; i < std::size(control::kBacksteppingParameters); ++i) {
    const control::BacksteppingParameter& e = control::kBacksteppingParameters[i];
    Scenario changed = backstepping;
    e.set(changed.gains, distinctive(i));
    EXPECT_TRUE(ids.insert(campaign_id(changed, spec)).second) << e.key << " leaves the campaign id as it was";
  }
  for (std::size_t i = 0; i < std::size(control::kLqrParameters); ++i) {
    const control::LqrParameter& e = control::kLqrParameters[i];
    Scenario changed = lqr;
    e.set(changed.lqr_weights, distinctive(i));
    EXPECT_TRUE(ids.insert(campaign_id(changed, spec)).second) << e.key << " leaves the campaign id as it was";
  }
}

TEST(ControllerParameters, TheTunerSearchesEveryEntryButTheOnesNamedHereAndWritesEachToTheGainsFile) {
  // Deliberately not tuned: the back-stepping controller's angular_acceleration_gain, a gain-margin
  // test of the orientation loop (1 by design). Every LQR maximum is tuned.
  EXPECT_EQ(untuned_keys(control::kBacksteppingParameters), std::set<std::string>{"angular_acceleration_gain"});
  EXPECT_EQ(untuned_keys(control::kLqrParameters), std::set<std::string>{});

  check_tuner(control::ControllerLaw::kBackstepping, control::kBacksteppingParameters, "controller: {", "}\n",
              [](const Scenario& s) { return s.gains; });
  check_tuner(control::ControllerLaw::kLqr, control::kLqrParameters, "controller: {law: lqr, lqr: {", "}}\n",
              [](const Scenario& s) { return s.lqr_weights; });
}

TEST(ControllerParameters, AGainsFileOfOneLawRefusesEveryParameterTheScenarioSetsForTheOther) {
  const Scenario plain = parse_scenario(scenario_text(""), "a.yaml");
  TunedGains backstepping_file, lqr_file;
  backstepping_file.law = control::ControllerLaw::kBackstepping;
  backstepping_file.values = parameter_values(plain, control::ControllerLaw::kBackstepping);
  lqr_file.law = control::ControllerLaw::kLqr;
  lqr_file.values = parameter_values(plain, control::ControllerLaw::kLqr);
  ASSERT_EQ(refused_field(lqr_file, plain), "");
  ASSERT_EQ(refused_field(backstepping_file, plain), "");
  for (std::size_t i = 0; i < std::size(control::kBacksteppingParameters); ++i) {
    const control::BacksteppingParameter& e = control::kBacksteppingParameters[i];
    Scenario sc = plain;
    e.set(sc.gains, distinctive(i));
    EXPECT_EQ(refused_field(lqr_file, sc), std::string("controller.") + e.key);
  }
  for (std::size_t i = 0; i < std::size(control::kLqrParameters); ++i) {
    const control::LqrParameter& e = control::kLqrParameters[i];
    Scenario sc = plain;
    e.set(sc.lqr_weights, distinctive(i));
    EXPECT_EQ(refused_field(backstepping_file, sc), std::string("controller.lqr.") + e.key);
  }
}

}  // namespace
}  // namespace aerobat::simulation
