#include "aerobat/io/csv.h"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>

#include "aerobat/error.h"
#include "aerobat/io/yaml_reader.h"

namespace aerobat::io {

std::vector<std::string> split_csv_line(const std::string& line) {
  if (line.empty()) return {};
  std::vector<std::string> cells(1);
  bool quoted = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (c == '"') {
      if (quoted && i + 1 < line.size() && line[i + 1] == '"') {
        cells.back() += '"';
        ++i;
      } else {
        quoted = !quoted;
      }
    } else if (c == ',' && !quoted) {
      cells.emplace_back();
    } else {
      cells.back() += c;
    }
  }
  return cells;
}

bool parse_decimal(const std::string& text, double& value, bool allow_non_finite) {
  std::size_t i = 0;
  const std::size_t n = text.size();
  if (i < n && (text[i] == '+' || text[i] == '-')) ++i;
  std::string body = text.substr(i);
  for (char& ch : body) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
  if (body == "nan" || body == "inf" || body == "infinity") {
    if (!allow_non_finite) return false;
    value = std::strtod(text.c_str(), nullptr);
    return true;
  }
  std::size_t digits = 0;
  while (i < n && std::isdigit(static_cast<unsigned char>(text[i]))) ++i, ++digits;
  if (i < n && text[i] == '.') {
    ++i;
    while (i < n && std::isdigit(static_cast<unsigned char>(text[i]))) ++i, ++digits;
  }
  if (digits == 0) return false;
  if (i < n && (text[i] == 'e' || text[i] == 'E')) {
    ++i;
    if (i < n && (text[i] == '+' || text[i] == '-')) ++i;
    std::size_t exponent_digits = 0;
    while (i < n && std::isdigit(static_cast<unsigned char>(text[i]))) ++i, ++exponent_digits;
    if (exponent_digits == 0) return false;
  }
  if (i != n) return false;
  errno = 0;
  const double v = std::strtod(text.c_str(), nullptr);
  if (errno == ERANGE && std::isinf(v)) return false;
  value = v;
  return true;
}

CsvFile::CsvFile(std::string path) : path_(std::move(path)) { read(yaml::read_text_file(path_)); }

CsvFile CsvFile::parse(const std::string& text, std::string source) {
  CsvFile csv;
  csv.path_ = std::move(source);
  csv.read(text);
  return csv;
}

void CsvFile::read(const std::string& text) {
  std::istringstream in(text);
  std::string line;
  int number = 0;
  while (std::getline(in, line)) {
    ++number;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty() || line[0] == '#') continue;
    if (columns_.empty()) {
      columns_ = split_csv_line(line);
      header_line_ = number;
      continue;
    }
    rows_.push_back(split_csv_line(line));
    lines_.push_back(number);
    const std::size_t cells = rows_.back().size();
    if (cells != columns_.size()) {
      // A short row names the first column it lacks; a long one has no column to name.
      throw InputError(path_, number, cells < columns_.size() ? columns_[cells] : "",
                       "expected " + std::to_string(columns_.size()) + " cells, got " + std::to_string(cells),
                       line.substr(0, 60));
    }
  }
  if (columns_.empty()) throw InputError(path_, 0, "", "empty file: no header line");
}

std::size_t CsvFile::column(const std::string& name, const std::string& problem) const {
  const auto it = std::find(columns_.begin(), columns_.end(), name);
  if (it == columns_.end()) throw InputError(path_, header_line_, name, problem);
  return static_cast<std::size_t>(it - columns_.begin());
}

double CsvFile::number(std::size_t row, std::size_t col) const {
  const std::string& cell = rows_[row][col];
  double v = 0.0;
  if (!parse_decimal(cell, v)) throw InputError(path_, lines_[row], columns_[col], "not a number", cell);
  return v;
}

double CsvFile::finite(std::size_t row, std::size_t col) const {
  const double v = number(row, col);
  if (!std::isfinite(v)) throw InputError(path_, lines_[row], columns_[col], "not a finite number", rows_[row][col]);
  return v;
}

namespace {

void append_number(std::string& line, double value, int precision) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.*g", precision, value);
  line += buffer;
}

}  // namespace

std::string csv_row(const std::vector<double>& values, int precision) {
  std::string line;
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (i) line += ',';
    append_number(line, values[i], precision);
  }
  return line + '\n';
}

std::string csv_row(const std::vector<double>& values, const std::vector<int>& precision) {
  AEROBAT_ASSERT(precision.size() == values.size(), "one precision per cell: " << precision.size() << " for " << values.size());
  std::string line;
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (i) line += ',';
    append_number(line, values[i], precision[i]);
  }
  return line + '\n';
}

std::string csv_header(const std::vector<std::string>& names) {
  std::string line;
  for (std::size_t i = 0; i < names.size(); ++i) line += (i ? "," : "") + names[i];
  return line + '\n';
}

}  // namespace aerobat::io
