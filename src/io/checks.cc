#include "aerobat/io/checks.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>

namespace aerobat::io {

std::string number_text(double value) {
  char text[40];
  for (int digits = 6; digits < 17; ++digits) {
    std::snprintf(text, sizeof text, "%.*g", digits, value);
    if (!std::isfinite(value) || std::strtod(text, nullptr) == value) return text;
  }
  std::snprintf(text, sizeof text, "%.17g", value);
  return text;
}

std::string g17(double value) {
  char text[40];
  std::snprintf(text, sizeof text, "%.17g", value);
  return text;
}

void require_finite_positive(const std::string& field, double value) {
  if (!(std::isfinite(value) && value > 0.0)) {
    throw InputError("", 0, field, "must be finite and > 0", number_text(value));
  }
}

void require_finite_non_negative(const std::string& field, double value) {
  if (!(std::isfinite(value) && value >= 0.0)) {
    throw InputError("", 0, field, "must be finite and >= 0", number_text(value));
  }
}

void require_positive_bound(const std::string& field, double value) {
  if (!(value > 0.0)) throw InputError("", 0, field, "must be > 0 (infinity: no bound)", number_text(value));
}

void require_within(const std::string& field, double value, double low, bool low_open, double high, bool high_open) {
  const bool above = low_open ? value > low : value >= low;
  const bool below = high_open ? value < high : value <= high;
  if (!(above && below)) {
    throw InputError("", 0, field,
                     std::string("must lie in ") + (low_open ? "(" : "[") + number_text(low) + ", " + number_text(high) +
                         (high_open ? ")" : "]"),
                     number_text(value));
  }
}

namespace {

/// "must lie within [low, high]", or "must be >= low" when `high` is the type's largest value (no cap).
template <typename Integer>
std::string range_text(Integer low, Integer high) {
  if (high == std::numeric_limits<Integer>::max()) return "must be >= " + std::to_string(low);
  return "must lie within [" + std::to_string(low) + ", " + std::to_string(high) + "]";
}

}  // namespace

void require_count(const std::string& field, long long value, long long low, long long high) {
  if (!(value >= low && value <= high)) throw InputError("", 0, field, range_text(low, high), std::to_string(value));
}

void require_size(const std::string& field, std::size_t value, std::size_t low, std::size_t high) {
  if (!(value >= low && value <= high)) throw InputError("", 0, field, range_text(low, high), std::to_string(value));
}

}  // namespace aerobat::io
