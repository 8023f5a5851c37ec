// The simulation log's columns: the one table that the writer (`aerobat simulate`, simulation/scenario.cc),
// the readers (simulation/log_reader.h; identification's flight-log reader) and the replay (viz/) share
// (docs/scenario-format.md lists them for the reader of the file).
//
// The log is the closed loop's output, so its format belongs to simulation/. The stages that read it
// (identification, viz) come later in the pipeline and may include this header; nothing here depends on
// them.
#pragma once

#include <array>
#include <cstddef>
#include <optional>
#include <string>

namespace aerobat::simulation {

// X(name, unit, precision, meaning): the columns in file order. `name` is the CSV header's text (with
// its unit suffix, docs/conventions.md), `unit` the unit spelt out ("1": dimensionless or a flag),
// `precision` the significant digits the writer prints (%.<precision>g). The state and the inputs are
// written at full precision: identification replays them.
#define AEROBAT_SIMULATION_LOG_COLUMNS(X)                                                          \
  X(t_s, "s", 10, "time")                                                                          \
  X(x_m, "m", 15, "position of the CG in I, north")                                                \
  X(y_m, "m", 15, "position of the CG in I, east")                                                 \
  X(z_m, "m", 15, "position of the CG in I, down")                                                 \
  X(qw, "1", 15, "attitude q_IB, scalar part")                                                     \
  X(qx, "1", 15, "attitude q_IB, x")                                                               \
  X(qy, "1", 15, "attitude q_IB, y")                                                               \
  X(qz, "1", 15, "attitude q_IB, z")                                                               \
  X(u_B_mps, "m/s", 15, "velocity in B, x")                                                        \
  X(v_B_mps, "m/s", 15, "velocity in B, y")                                                        \
  X(w_B_mps, "m/s", 15, "velocity in B, z")                                                        \
  X(p_radps, "rad/s", 15, "angular velocity in B, x")                                              \
  X(q_radps, "rad/s", 15, "angular velocity in B, y")                                              \
  X(r_radps, "rad/s", 15, "angular velocity in B, z")                                              \
  X(thrust_N, "N", 15, "thrust")                                                                   \
  X(thrust_rate_Nps, "N/s", 15, "thrust rate")                                                     \
  X(ref_x_m, "m", 9, "reference position in I, north")                                            \
  X(ref_y_m, "m", 9, "reference position in I, east")                                             \
  X(ref_z_m, "m", 9, "reference position in I, down")                                             \
  X(ref_vx_mps, "m/s", 9, "reference velocity in I, north")                                       \
  X(ref_vy_mps, "m/s", 9, "reference velocity in I, east")                                        \
  X(ref_vz_mps, "m/s", 9, "reference velocity in I, down")                                        \
  X(ref_beta_deg, "deg", 9, "reference sideslip")                                                 \
  X(err_x_m, "m", 6, "true position error in I, north")                                           \
  X(err_y_m, "m", 6, "true position error in I, east")                                            \
  X(err_z_m, "m", 6, "true position error in I, down")                                            \
  X(err_m, "m", 6, "true position error, magnitude")                                              \
  X(att_err_deg, "deg", 6, "attitude error, magnitude")                                           \
  X(qd_w, "1", 9, "desired attitude R_d as a quaternion, scalar part")                            \
  X(qd_x, "1", 9, "desired attitude, x")                                                          \
  X(qd_y, "1", 9, "desired attitude, y")                                                          \
  X(qd_z, "1", 9, "desired attitude, z")                                                          \
  X(moment_x_Nm, "N m", 15, "commanded moment in B, x")                                          \
  X(moment_y_Nm, "N m", 15, "commanded moment in B, y")                                          \
  X(moment_z_Nm, "N m", 15, "commanded moment in B, z")                                          \
  X(thrust_ddot_Nps2, "N/s^2", 15, "commanded second derivative of the thrust")                  \
  X(lyapunov, "1", 6, "the controller's Lyapunov function V")                                    \
  X(lyapunov_rate, "1/s", 6, "V's predicted rate")                                               \
  X(lookup_feasible, "1", 10, "1: the look-up rule was feasible")                                \
  X(lookup_fallback, "1", 10, "1: the look-up rule used its fallback")                           \
  X(lookup_converged, "1", 10, "1: the look-up's root finder converged")                         \
  X(wdot_x_radps2, "rad/s^2", 6, "the plant's angular acceleration in B, x")                     \
  X(wdot_y_radps2, "rad/s^2", 6, "the plant's angular acceleration in B, y")                     \
  X(wdot_z_radps2, "rad/s^2", 6, "the plant's angular acceleration in B, z")                     \
  X(wdot_radps2, "rad/s^2", 6, "the plant's angular acceleration, magnitude")

// Columns the simulator does not write but a measured flight log may have (identification reads them):
// the accelerometer's specific force in B. They follow the written columns in LogColumn and kLogColumns.
#define AEROBAT_MEASURED_LOG_COLUMNS(X)                                                            \
  X(ax_B_mps2, "m/s^2", 15, "accelerometer: specific force in B, x")                              \
  X(ay_B_mps2, "m/s^2", 15, "accelerometer: specific force in B, y")                              \
  X(az_B_mps2, "m/s^2", 15, "accelerometer: specific force in B, z")

/// A column of the simulation log, by name; the enumerator's value is its position in the file.
enum class LogColumn : std::size_t {
#define AEROBAT_LOG_COLUMN_ENUMERATOR(name, unit, precision, meaning) name,
  AEROBAT_SIMULATION_LOG_COLUMNS(AEROBAT_LOG_COLUMN_ENUMERATOR)
  AEROBAT_MEASURED_LOG_COLUMNS(AEROBAT_LOG_COLUMN_ENUMERATOR)
#undef AEROBAT_LOG_COLUMN_ENUMERATOR
};

struct LogColumnInfo {
  const char* name;     ///< the header's text, e.g. "thrust_N"
  const char* unit;     ///< e.g. "N"; "1" for a dimensionless quantity or a flag
  int precision;        ///< significant digits written (%.<precision>g)
  const char* meaning;  ///< one line for a person
};

/// The table: one entry per column (kLogColumns[i] describes LogColumn(i)), the written ones first, in
/// file order, then the measured-only ones.
inline constexpr LogColumnInfo kLogColumns[] = {
#define AEROBAT_LOG_COLUMN_INFO(name, unit, precision, meaning) {#name, unit, precision, meaning},
    AEROBAT_SIMULATION_LOG_COLUMNS(AEROBAT_LOG_COLUMN_INFO)
    AEROBAT_MEASURED_LOG_COLUMNS(AEROBAT_LOG_COLUMN_INFO)
#undef AEROBAT_LOG_COLUMN_INFO
};
inline constexpr std::size_t kLogColumnCount = sizeof kLogColumns / sizeof kLogColumns[0];
/// The columns the simulator writes: kLogColumns[0, kWrittenLogColumnCount).
inline constexpr std::size_t kWrittenLogColumnCount = static_cast<std::size_t>(LogColumn::ax_B_mps2);

constexpr std::size_t column_index(LogColumn column) { return static_cast<std::size_t>(column); }
constexpr const LogColumnInfo& column_info(LogColumn column) { return kLogColumns[column_index(column)]; }
/// The header's text of a column, e.g. "thrust_N".
constexpr const char* column_name(LogColumn column) { return column_info(column).name; }
/// The column of that header text, if it is one of the log's.
std::optional<LogColumn> find_log_column(const std::string& name);

/// The CSV header line of the log (with its line end): every written column's name in file order.
std::string log_header();

/// One row of the log being written: every written column must be set before it is written, so a column added to
/// the table that the writer does not fill is caught (AEROBAT_ASSERT) the first time a log is written.
class LogRow {
 public:
  LogRow();
  /// @throws InternalError for a column the simulator does not write.
  void set(LogColumn column, double value);
  /// The CSV line (with its line end), each value at its column's precision.
  /// @throws InternalError if a column was not set.
  std::string csv() const;

 private:
  std::array<double, kWrittenLogColumnCount> values_{};
  std::array<bool, kWrittenLogColumnCount> set_{};
};

}  // namespace aerobat::simulation
