#include "aerobat/simulation/log_reader.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <iterator>
#include <sstream>
#include <unordered_map>

#include "aerobat/error.h"
#include "aerobat/io/checks.h"
#include "aerobat/io/csv.h"
#include "aerobat/io/hex.h"
#include "aerobat/io/yaml_reader.h"

namespace aerobat::simulation {

namespace {

static_assert(kFlightLogColumns[0] == LogColumn::t_s && kFlightLogColumns[4] == LogColumn::qw &&
                  kFlightLogColumns[7] == LogColumn::qz,
              "parse_log checks time and quaternion in these slots");

// The provenance comment the simulator writes: "# aerobat simulation log: aircraft=...; planform_fingerprint=...".
void read_provenance(const std::string& line, LogData& log) {
  const auto field = [&](const std::string& key) -> std::string {
    const std::size_t at = line.find(key + "=");
    if (at == std::string::npos) return "";
    const std::size_t begin = at + key.size() + 1, end = line.find(';', begin);
    return line.substr(begin, end == std::string::npos ? std::string::npos : end - begin);
  };
  log.aircraft = field("aircraft");
  if (const std::optional<std::uint64_t> fingerprint = io::parse_hex16(field("planform_fingerprint"))) {
    log.planform_fingerprint = *fingerprint;
  }
}

}  // namespace

const std::vector<double>& LogData::column(LogColumn c) const {
  AEROBAT_ASSERT(has(c), "the log's column " << column_name(c) << " was not read");
  return values_[column_index(c)];
}

dynamics::RigidBodyState LogData::state(std::size_t row) const {
  using C = LogColumn;
  dynamics::RigidBodyState s;
  s.p_I_m = {at(C::x_m, row), at(C::y_m, row), at(C::z_m, row)};
  s.q_IB = Eigen::Quaterniond(at(C::qw, row), at(C::qx, row), at(C::qy, row), at(C::qz, row)).normalized();
  s.v_B_mps = {at(C::u_B_mps, row), at(C::v_B_mps, row), at(C::w_B_mps, row)};
  s.w_B_radps = {at(C::p_radps, row), at(C::q_radps, row), at(C::r_radps, row)};
  return s;
}

void LogReadOptions::validate() const {
  if (!(max_gap_ratio > 1.0)) {
    throw InputError("", 0, "max_gap_ratio", "must be > 1 (infinity: no gap check)", io::number_text(max_gap_ratio));
  }
}

LogData parse_log(const std::string& text, const std::string& source, const LogReadOptions& options) {
  options.validate();
  LogData log;
  log.source = source;
  std::istringstream in(io::yaml::normalise_line_ends(text));
  std::string line;
  int line_number = 0;
  std::vector<std::string> header;
  while (std::getline(in, line)) {
    ++line_number;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty()) continue;
    if (line[0] == '#') {
      read_provenance(line, log);
      continue;
    }
    header = io::split_csv_line(line);
    break;
  }
  if (header.empty()) throw InputError(source, 0, "", "file is empty: expected a CSV header line with t_s, x_m, ...");
  std::unordered_map<std::string, std::size_t> cell_of;
  for (std::size_t i = 0; i < header.size(); ++i) {
    if (cell_of.count(header[i])) throw InputError(source, line_number, header[i], "duplicate column");
    cell_of[header[i]] = i;
  }
  const auto present = [&](LogColumn c) { return cell_of.count(column_name(c)) > 0; };
  for (const LogColumn c : kFlightLogColumns) {
    if (!present(c)) {
      throw InputError(source, line_number, column_name(c), "missing column (docs/scenario-format.md lists the log's columns)");
    }
  }
  for (const LogColumn c : options.extra_columns) {
    if (!present(c)) throw InputError(source, line_number, column_name(c), "missing column: " + options.extra_columns_reason);
  }

  // The columns read from every row: kFlightLogColumns, the optional groups the file has in full, the extras.
  std::vector<LogColumn> used(std::begin(kFlightLogColumns), std::end(kFlightLogColumns));
  const auto add_group = [&](const auto& group) {
    if (std::all_of(std::begin(group), std::end(group), present)) used.insert(used.end(), std::begin(group), std::end(group));
  };
  add_group(kThrustPolynomialColumns);
  add_group(kAccelerometerColumns);
  for (const LogColumn c : options.extra_columns) {
    if (std::find(used.begin(), used.end(), c) == used.end()) used.push_back(c);
  }
  for (const LogColumn c : used) log.read_[column_index(c)] = true;
  std::vector<std::size_t> used_cell;
  for (const LogColumn c : used) used_cell.push_back(cell_of[column_name(c)]);
  std::vector<double> v(used.size());  // this row's values, in `used` order
  std::vector<int> used_line;
  std::vector<double>& t_s = log.values_[column_index(LogColumn::t_s)];
  while (std::getline(in, line)) {
    ++line_number;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty() || line[0] == '#') continue;
    const std::vector<std::string> cells = io::split_csv_line(line);
    if (cells.size() != header.size()) {
      throw InputError(source, line_number, "", "expected " + std::to_string(header.size()) + " columns",
                       std::to_string(cells.size()));
    }
    bool nan_row = false;
    for (std::size_t k = 0; k < used.size(); ++k) {
      const std::string& cell = cells[used_cell[k]];
      double x = 0.0;
      if (!io::parse_decimal(cell, x)) throw InputError(source, line_number, column_name(used[k]), "not a number", cell);
      if (!std::isfinite(x)) {
        if (!options.drop_nan_rows) {
          throw InputError(source, line_number, column_name(used[k]),
                           "non-finite value (pass --drop-nan to drop such rows)", cell);
        }
        nan_row = true;
      }
      v[k] = x;
    }
    if (nan_row) {
      ++log.dropped_rows;
      continue;
    }
    // used[0] is t_s and used[4..7] are qw..qz (kFlightLogColumns' order).
    if (!t_s.empty() && !(v[0] > t_s.back())) {
      throw InputError(source, line_number, "t_s", "time must increase strictly (previous " + std::to_string(t_s.back()) + " s)",
                       cells[used_cell[0]]);
    }
    const Eigen::Quaterniond q(v[4], v[5], v[6], v[7]);
    if (!(std::abs(q.norm() - 1.0) < kLogQuaternionNormTolerance)) {
      throw InputError(source, line_number, "qw..qz", "quaternion is not of unit norm", std::to_string(q.norm()));
    }
    for (std::size_t k = 0; k < used.size(); ++k) log.values_[column_index(used[k])].push_back(v[k]);
    used_line.push_back(line_number);
  }
  if (log.size() < 10) throw InputError(source, line_number, "", "needs at least 10 rows of data", std::to_string(log.size()));
  std::vector<double> dt;
  for (std::size_t i = 1; i < log.size(); ++i) dt.push_back(t_s[i] - t_s[i - 1]);
  std::vector<double> sorted = dt;
  std::nth_element(sorted.begin(), sorted.begin() + static_cast<long>(sorted.size() / 2), sorted.end());
  const double median = sorted[sorted.size() / 2];
  for (std::size_t i = 0; i < dt.size(); ++i) {
    if (dt[i] > options.max_gap_ratio * median) {
      throw InputError(source, used_line[i + 1], "t_s",
                       "gap of " + std::to_string(dt[i]) + " s (median step " + std::to_string(median) + " s)",
                       std::to_string(t_s[i + 1]));
    }
  }
  return log;
}

LogData load_log(const std::string& path, const LogReadOptions& options) {
  return parse_log(io::yaml::read_text_file(path), path, options);
}

}  // namespace aerobat::simulation
