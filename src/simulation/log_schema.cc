#include "aerobat/simulation/log_schema.h"

#include <vector>

#include "aerobat/error.h"
#include "aerobat/io/csv.h"

namespace aerobat::simulation {

std::optional<LogColumn> find_log_column(const std::string& name) {
  for (std::size_t i = 0; i < kLogColumnCount; ++i) {
    if (name == kLogColumns[i].name) return static_cast<LogColumn>(i);
  }
  return std::nullopt;
}

std::string log_header() {
  std::vector<std::string> names;
  for (std::size_t i = 0; i < kWrittenLogColumnCount; ++i) names.emplace_back(kLogColumns[i].name);
  return io::csv_header(names);
}

LogRow::LogRow() = default;

void LogRow::set(LogColumn column, double value) {
  AEROBAT_ASSERT(column_index(column) < kWrittenLogColumnCount, "the simulator does not write " << column_name(column));
  values_[column_index(column)] = value;
  set_[column_index(column)] = true;
}

std::string LogRow::csv() const {
  static const std::vector<int> precision = [] {
    std::vector<int> p;
    for (std::size_t i = 0; i < kWrittenLogColumnCount; ++i) p.push_back(kLogColumns[i].precision);
    return p;
  }();
  for (std::size_t i = 0; i < kWrittenLogColumnCount; ++i) {
    AEROBAT_ASSERT(set_[i], "the log writer did not set the column " << kLogColumns[i].name);
  }
  return io::csv_row(std::vector<double>(values_.begin(), values_.end()), precision);
}

}  // namespace aerobat::simulation
