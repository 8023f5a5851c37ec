// Flight logs for identification: the CSV that `aerobat simulate` writes (docs/scenario-format.md), or
// any CSV with the same unit-suffixed columns. Required: t_s, x_m, y_m, z_m, qw, qx, qy, qz, u_B_mps,
// v_B_mps, w_B_mps, p_radps, q_radps, r_radps, thrust_N, moment_x_Nm, moment_y_Nm, moment_z_Nm.
// Optional: thrust_rate_Nps and thrust_ddot_Nps2 (the thrust's polynomial within a sample interval),
// ax_B_mps2, ay_B_mps2, az_B_mps2 (accelerometer: specific force in B). Other columns are ignored.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "aerobat/dynamics/state.h"

namespace aerobat::identification {

struct FlightLog {
  std::string source;
  std::string aircraft;                          ///< from the provenance comment, if any
  std::optional<std::uint64_t> planform_fingerprint;
  std::vector<double> t_s;
  std::vector<dynamics::RigidBodyState> state;   ///< measured states (the quaternion normalised)
  std::vector<double> thrust_N, thrust_rate_Nps, thrust_ddot_Nps2;  ///< rates zero if absent
  std::vector<Eigen::Vector3d> moment_B_Nm;
  std::vector<Eigen::Vector3d> specific_force_B_mps2;  ///< empty without accelerometer columns
  /// The columns of LogReadOptions::extra_columns, in that order, one value per kept row.
  std::vector<std::vector<double>> extra;
  bool has_thrust_polynomial = false;
  int dropped_rows = 0;                          ///< rows with NaN dropped on request
  std::size_t size() const { return t_s.size(); }
};

struct LogReadOptions {
  bool drop_nan_rows = false;      ///< otherwise a NaN anywhere in a used column is an error
  double max_gap_ratio = 1.5;      ///< a time step longer than this times the median is a gap (error)
  /// Further columns a caller needs (e.g. the replay's reference columns), read in the same pass and
  /// checked like the required ones; a missing one is an error saying `extra_columns_reason`.
  std::vector<std::string> extra_columns;
  std::string extra_columns_reason = "needed by the caller";
};

/// @throws InputError naming the file, line, column and value: missing file or columns, unparsable or
///         non-finite numbers (unless dropped), non-increasing time, gaps, fewer than 10 rows, a
///         quaternion far from unit norm.
FlightLog load_flight_log(const std::string& path, const LogReadOptions& options = {});
FlightLog parse_flight_log(const std::string& text, const std::string& source, const LogReadOptions& options = {});

}  // namespace aerobat::identification
