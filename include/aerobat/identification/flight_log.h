// Flight logs for identification: the CSV that `aerobat simulate` writes (docs/scenario-format.md), or
// any CSV with the same unit-suffixed columns. The columns and the checks are the simulation log's
// (simulation/log_schema.h, simulation/log_reader.h): required are simulation::kFlightLogColumns (t_s,
// x_m, y_m, z_m, qw, qx, qy, qz, u_B_mps, v_B_mps, w_B_mps, p_radps, q_radps, r_radps, thrust_N,
// moment_x_Nm, moment_y_Nm, moment_z_Nm); optional are thrust_rate_Nps and thrust_ddot_Nps2 (the
// thrust's polynomial within a sample interval), ax_B_mps2, ay_B_mps2, az_B_mps2 (accelerometer:
// specific force in B). Other columns are ignored.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "aerobat/dynamics/state.h"
#include "aerobat/simulation/log_reader.h"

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
  bool has_thrust_polynomial = false;
  int dropped_rows = 0;                          ///< rows with NaN dropped on request
  std::size_t size() const { return t_s.size(); }
};

/// NaN rows and gaps: the simulation log reader's options (extra_columns are not read into a FlightLog).
using LogReadOptions = simulation::LogReadOptions;

/// @throws InputError naming the file, line, column and value: missing file or columns, unparsable or
///         non-finite numbers (unless dropped), non-increasing time, gaps, fewer than 10 rows, a
///         quaternion far from unit norm.
FlightLog load_flight_log(const std::string& path, const LogReadOptions& options = {});
FlightLog parse_flight_log(const std::string& text, const std::string& source, const LogReadOptions& options = {});

}  // namespace aerobat::identification
