// Reading a simulation log back (or a measured flight log with the same columns): the one reader with the
// log's checks, shared by identification's flight-log reader and the replay (viz/). The columns are the
// table's (simulation/log_schema.h), found in the header by name; other columns are ignored.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "aerobat/dynamics/state.h"
#include "aerobat/simulation/log_schema.h"

namespace aerobat::simulation {

/// The columns every flight log must have, simulated or measured: time, state, thrust and moment.
inline constexpr LogColumn kFlightLogColumns[] = {
    LogColumn::t_s,     LogColumn::x_m,         LogColumn::y_m,         LogColumn::z_m,
    LogColumn::qw,      LogColumn::qx,          LogColumn::qy,          LogColumn::qz,
    LogColumn::u_B_mps, LogColumn::v_B_mps,     LogColumn::w_B_mps,     LogColumn::p_radps,
    LogColumn::q_radps, LogColumn::r_radps,     LogColumn::thrust_N,    LogColumn::moment_x_Nm,
    LogColumn::moment_y_Nm, LogColumn::moment_z_Nm};
/// Optional groups, read when all of a group's columns are present: the thrust's polynomial within a
/// sample interval, and the accelerometer (specific force in B).
inline constexpr LogColumn kThrustPolynomialColumns[] = {LogColumn::thrust_rate_Nps, LogColumn::thrust_ddot_Nps2};
inline constexpr LogColumn kAccelerometerColumns[] = {LogColumn::ax_B_mps2, LogColumn::ay_B_mps2,
                                                      LogColumn::az_B_mps2};

/// How far from unit norm a logged quaternion may be (docs/identification.md): loose enough for one
/// printed to 4 significant digits (aerobat's own logs carry 15, log_schema.h), tight enough to refuse
/// a row whose components were mangled.
constexpr double kLogQuaternionNormTolerance = 1e-3;

struct LogReadOptions {
  bool drop_nan_rows = false;      ///< otherwise a NaN anywhere in a used column is an error
  /// A time step longer than this times the median is a gap (error). > 1 (infinity: no gap check).
  double max_gap_ratio = 1.5;
  /// Columns a caller needs beyond kFlightLogColumns (e.g. the replay's reference columns), read in the
  /// same pass and checked like them; a missing one is an error saying `extra_columns_reason`.
  std::vector<LogColumn> extra_columns;
  std::string extra_columns_reason = "needed by the caller";
  /// @throws InputError naming max_gap_ratio and its value if it is not > 1.
  void validate() const;
};

/// A log read back, column by column over the kept rows.
class LogData {
 public:
  std::string source;
  std::string aircraft;                          ///< from the provenance comment, if any
  std::optional<std::uint64_t> planform_fingerprint;
  int dropped_rows = 0;                          ///< rows with NaN dropped on request

  std::size_t size() const { return values_[column_index(LogColumn::t_s)].size(); }
  /// Whether the column was read (kFlightLogColumns and the extra columns always are; an optional group
  /// when the file has all of it).
  bool has(LogColumn column) const { return read_[column_index(column)]; }
  /// @throws InternalError if the column was not read.
  const std::vector<double>& column(LogColumn column) const;
  double at(LogColumn column, std::size_t row) const { return this->column(column)[row]; }
  /// Row `row`'s state, its quaternion normalised (the reader checked it is within
  /// kLogQuaternionNormTolerance of unit norm).
  dynamics::RigidBodyState state(std::size_t row) const;

 private:
  friend LogData parse_log(const std::string& text, const std::string& source, const LogReadOptions& options);
  std::array<std::vector<double>, kLogColumnCount> values_;
  std::array<bool, kLogColumnCount> read_{};
};

/// @throws InputError if the options are out of range (LogReadOptions::validate), or naming the file,
///         line, column and value: missing file or columns, unparsable or non-finite numbers (unless
///         dropped), non-increasing time, gaps, fewer than 10 rows, a quaternion far from unit norm.
LogData parse_log(const std::string& text, const std::string& source, const LogReadOptions& options = {});
LogData load_log(const std::string& path, const LogReadOptions& options = {});

}  // namespace aerobat::simulation
