// The names of an enum's values as one table: its to_string, its parsers (the file readers through
// yaml::choice and the command line's lists of choices) and its error messages read the same table, so
// a value added to it reaches every place at once (docs/conventions.md).
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "aerobat/error.h"

namespace aerobat::io {

/// (name, value) in the order the messages list them; the type yaml::choice takes.
template <typename E>
using NameTable = std::vector<std::pair<std::string, E>>;

/// The name of `value` in `table`.
/// @throws InternalError if the table lacks the value (a table that misses an enumerator is a bug)
template <typename E>
const std::string& name_of(const NameTable<E>& table, E value) {
  for (const auto& [name, v] : table) {
    if (v == value) return name;
  }
  AEROBAT_ASSERT(false, "a value missing from its name table");
}

/// The names of `table`, in order (for a command line's list of choices).
template <typename E>
std::vector<std::string> names_of(const NameTable<E>& table) {
  std::vector<std::string> out;
  for (const auto& entry : table) out.push_back(entry.first);
  return out;
}

/// "a, b, c": the names for a message.
template <typename E>
std::string joined_names(const NameTable<E>& table) {
  std::string out;
  for (const auto& [name, v] : table) out += (out.empty() ? "" : ", ") + name;
  return out;
}

/// The value named `name`.
/// @throws InputError naming `field` and `name`: "unknown <what> (known: a, b, c)"
template <typename E>
E parse_name(const NameTable<E>& table, const std::string& name, const std::string& field, const std::string& what) {
  for (const auto& [n, v] : table) {
    if (n == name) return v;
  }
  throw InputError("", 0, field, "unknown " + what + " (known: " + joined_names(table) + ")", name);
}

}  // namespace aerobat::io
