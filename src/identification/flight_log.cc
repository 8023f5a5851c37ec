#include "aerobat/identification/flight_log.h"

#include "aerobat/io/yaml_reader.h"

namespace aerobat::identification {

FlightLog parse_flight_log(const std::string& text, const std::string& source, const LogReadOptions& options) {
  using C = simulation::LogColumn;
  const simulation::LogData data = simulation::parse_log(text, source, options);
  FlightLog log;
  log.source = data.source;
  log.aircraft = data.aircraft;
  log.planform_fingerprint = data.planform_fingerprint;
  log.dropped_rows = data.dropped_rows;
  log.has_thrust_polynomial = data.has(C::thrust_rate_Nps);
  const bool has_accel = data.has(C::ax_B_mps2);
  const std::size_t n = data.size();
  for (std::size_t i = 0; i < n; ++i) {
    log.t_s.push_back(data.at(C::t_s, i));
    log.state.push_back(data.state(i));
    log.thrust_N.push_back(data.at(C::thrust_N, i));
    log.thrust_rate_Nps.push_back(log.has_thrust_polynomial ? data.at(C::thrust_rate_Nps, i) : 0.0);
    log.thrust_ddot_Nps2.push_back(log.has_thrust_polynomial ? data.at(C::thrust_ddot_Nps2, i) : 0.0);
    log.moment_B_Nm.emplace_back(data.at(C::moment_x_Nm, i), data.at(C::moment_y_Nm, i), data.at(C::moment_z_Nm, i));
    if (has_accel) {
      log.specific_force_B_mps2.emplace_back(data.at(C::ax_B_mps2, i), data.at(C::ay_B_mps2, i), data.at(C::az_B_mps2, i));
    }
  }
  return log;
}

FlightLog load_flight_log(const std::string& path, const LogReadOptions& options) {
  return parse_flight_log(io::yaml::read_text_file(path), path, options);
}

}  // namespace aerobat::identification
