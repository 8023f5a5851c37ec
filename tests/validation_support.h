// The tests of the options structs' validate() (docs/conventions.md, "Options"): a rule rejects a bad
// value with the InputError that names the field as the struct spells it and the value.
#pragma once

#include <gtest/gtest.h>

#include <string>

#include "aerobat/error.h"

namespace aerobat::testing {

/// Success if `options.validate()` throws an InputError whose field() and value() are the expected ones.
template <typename Options>
::testing::AssertionResult rejects(const Options& options, const std::string& field, const std::string& value) {
  try {
    options.validate();
  } catch (const InputError& e) {
    if (e.field() == field && e.value() == value) return ::testing::AssertionSuccess();
    return ::testing::AssertionFailure() << "the InputError names field '" << e.field() << "' and value '" << e.value()
                                         << "', expected '" << field << "' and '" << value << "': " << e.what();
  }
  return ::testing::AssertionFailure() << "validate() accepted it (expected an InputError naming '" << field << "')";
}

/// Success if `options.validate()` does not throw.
template <typename Options>
::testing::AssertionResult accepts(const Options& options) {
  try {
    options.validate();
  } catch (const InputError& e) {
    return ::testing::AssertionFailure() << "validate() refused it: " << e.what();
  }
  return ::testing::AssertionSuccess();
}

}  // namespace aerobat::testing
