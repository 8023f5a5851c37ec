#include "aerobat/error.h"

namespace aerobat {
namespace {

std::string format_input_error(const std::string& file, int line, const std::string& field,
                               const std::string& problem, const std::string& value) {
  std::string out;
  if (!file.empty()) {
    out += file;
    if (line > 0) out += ":" + std::to_string(line);
    out += ": ";
  }
  if (!field.empty()) out += field + ": ";
  out += problem;
  if (!value.empty()) out += " (got " + value + ")";
  // One line, always: a value read from a file must not break the message.
  for (char& ch : out) {
    if (ch == '\n' || ch == '\r') ch = ' ';
  }
  return out;
}

}  // namespace

InputError::InputError(std::string file, int line, std::string field, std::string problem, std::string value)
    : std::runtime_error(format_input_error(file, line, field, problem, value)),
      file_(std::move(file)),
      line_(line),
      field_(std::move(field)),
      problem_(std::move(problem)),
      value_(std::move(value)) {}

namespace detail {
void assertion_failed(const char* condition, const char* file, int line, const std::string& message) {
  std::ostringstream os;
  os << "internal error (please report): " << file << ":" << line << ": assertion '" << condition
     << "' failed: " << message;
  throw InternalError(os.str());
}
}  // namespace detail

}  // namespace aerobat
