// The checks an options struct's validate() is made of (docs/conventions.md, "Options"): each throws the
// one InputError for user input, naming the field as the struct spells it, what must hold, and the
// offending value, so a library caller gets the same message the command line prints.
#pragma once

#include <cstddef>
#include <string>

#include "aerobat/error.h"

namespace aerobat::io {

/// A number as an InputError's value: the shortest of "%.6g" .. "%.17g" that reads back as `value`
/// ("0", "-0.5", "1e-300", "nan", "inf").
std::string number_text(double value);
/// A number with "%.17g": always 17 significant digits ("0.10000000000000001"), which read back as
/// `value`, for text whose bytes are compared or hashed (a campaign id, a gains file, a journal) and so
/// must not depend on how short a value could be written.
std::string g17(double value);

/// @throws InputError(field, "must be finite and > 0", value) unless `value` is finite and > 0.
void require_finite_positive(const std::string& field, double value);
/// @throws InputError(field, "must be finite and >= 0", value) unless `value` is finite and >= 0.
void require_finite_non_negative(const std::string& field, double value);
/// @throws InputError(field, "must be > 0 (infinity: no bound)", value) unless `value` > 0: a bound
///         that may be +infinity but is not NaN, zero or negative.
void require_positive_bound(const std::string& field, double value);
/// `value` within the interval from `low` to `high`, each end closed or open (NaN never is).
/// @throws InputError(field, "must lie in [low, high)" (the brackets as given), value) otherwise
void require_within(const std::string& field, double value, double low, bool low_open, double high, bool high_open);
/// An integer setting (a count, an iteration limit, a thread count) within [low, high]; a `high` of the
/// type's largest value is no cap.
/// @throws InputError(field, "must lie within [low, high]" or "must be >= low", value) otherwise
void require_count(const std::string& field, long long value, long long low, long long high);
/// The same for a std::size_t setting (a size_t above LLONG_MAX would read as negative as a long long).
void require_size(const std::string& field, std::size_t value, std::size_t low, std::size_t high);

/// `member.validate()` with every field it names prefixed by `prefix` and a dot ("newton.tolerance"):
/// for an options struct that holds another one.
/// @throws InputError as `member.validate()`, the field prefixed
template <typename Options>
void validate_member(const std::string& prefix, const Options& member) {
  try {
    member.validate();
  } catch (const InputError& e) {
    throw InputError(e.file(), e.line(), prefix + "." + e.field(), e.problem(), e.value());
  }
}

}  // namespace aerobat::io
