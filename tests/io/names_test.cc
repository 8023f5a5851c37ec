// The enums' name tables (io/names.h): each value has one name, the parser reads every name back to its
// value, to_string agrees with the table, and an unknown name is refused with the known ones listed.
#include <gtest/gtest.h>

#include <set>
#include <string>

#include "aerobat/aero/sweep.h"
#include "aerobat/control/lookup.h"
#include "aerobat/dynamics/propeller.h"
#include "aerobat/dynamics/vehicle.h"
#include "aerobat/error.h"
#include "aerobat/geometry/planform.h"
#include "aerobat/io/names.h"
#include "aerobat/simulation/compare.h"
#include "aerobat/simulation/critical_rate.h"
#include "aerobat/simulation/scenario.h"

namespace aerobat::io {
namespace {

template <typename E>
void expect_a_bijection(const NameTable<E>& table, const std::string& what) {
  std::set<std::string> names;
  std::set<E> values;
  for (const auto& [name, value] : table) {
    EXPECT_TRUE(names.insert(name).second) << what << ": the name " << name << " twice";
    EXPECT_TRUE(values.insert(value).second) << what << ": a value named twice (" << name << ")";
    EXPECT_EQ(parse_name(table, name, "field", what), value) << name;
    EXPECT_EQ(name_of(table, value), name);
  }
}

TEST(NameTable, EachEnumsTableNamesEveryValueOnceAndParsesItsNamesBack) {
  expect_a_bijection(simulation::plant_names(), "plant");
  expect_a_bijection(dynamics::wake_model_names(), "wake model");
  expect_a_bijection(dynamics::slipstream_names(), "slipstream");
  expect_a_bijection(dynamics::moment_premise_names(), "moment premise");
  expect_a_bijection(geometry::lifting_line_names(), "lifting line");
  expect_a_bijection(geometry::section_law_names(), "section law");
  expect_a_bijection(aero::solver_names(), "solver");
  expect_a_bijection(simulation::compare_option_names(), "option");
  expect_a_bijection(simulation::rate_term_mask_names(), "strip set");
  EXPECT_EQ(simulation::plant_names().size(), 4u);
}

TEST(NameTable, ToStringIsTheTablesName) {
  for (const auto& [name, value] : simulation::plant_names()) EXPECT_EQ(simulation::to_string(value), name);
  for (const auto& [name, value] : dynamics::wake_model_names()) EXPECT_EQ(dynamics::to_string(value), name);
  for (const auto& [name, value] : dynamics::slipstream_names()) EXPECT_EQ(dynamics::to_string(value), name);
  for (const auto& [name, value] : dynamics::moment_premise_names()) EXPECT_EQ(dynamics::to_string(value), name);
  for (const auto& [name, value] : geometry::lifting_line_names()) EXPECT_EQ(geometry::to_string(value), name);
  for (const auto& [name, value] : geometry::section_law_names()) EXPECT_EQ(geometry::to_string(value), name);
  for (const auto& [name, value] : aero::solver_names()) EXPECT_EQ(aero::to_string(value), name);
  for (const auto& [name, value] : simulation::compare_option_names()) EXPECT_EQ(simulation::to_string(value), name);
  for (const auto& [name, value] : simulation::rate_term_mask_names()) EXPECT_EQ(simulation::to_string(value), name);
}

TEST(NameTable, AnUnknownNameIsRefusedWithTheFieldTheNameAndTheKnownOnes) {
  try {
    simulation::parse_plant("finite_sections", "--plant");
    FAIL() << "an unknown plant was accepted";
  } catch (const InputError& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("--plant"), std::string::npos) << message;
    EXPECT_NE(message.find("finite_sections"), std::string::npos) << message;
    EXPECT_NE(message.find("known: simple, finite_section, finite_section_no_omega, finite_section_no_wake"),
              std::string::npos)
        << message;
  }
}

TEST(NameTable, EveryLookUpRuleNameMakesTheRuleOfThatName) {
  for (const std::string& name : control::lookup_rule_names()) EXPECT_EQ(control::make_lookup_rule(name)->name(), name);
  EXPECT_THROW(control::make_lookup_rule("nearest"), InputError);  // "closest" is a rule since issue 17
}

}  // namespace
}  // namespace aerobat::io
