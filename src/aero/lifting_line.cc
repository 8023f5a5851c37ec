#include "aerobat/aero/lifting_line.h"

#include <cmath>

#include "aerobat/error.h"
#include "aerobat/math/scalar.h"

namespace aerobat::aero {

const char* to_string(SolveStatus status) {
  switch (status) {
    case SolveStatus::kConverged: return "converged";
    case SolveStatus::kStagnated: return "stagnated";
    case SolveStatus::kMaxIterations: return "max_iterations";
    case SolveStatus::kLineSearchFailed: return "line_search_failed";
    case SolveStatus::kNonFinite: return "non_finite";
    case SolveStatus::kSkipped: return "skipped";
  }
  return "unknown";
}

bool is_converged(SolveStatus status) {
  return status == SolveStatus::kConverged || status == SolveStatus::kStagnated;
}

SpanStations cosine_stations(const geometry::Plate& plate, int n) {
  AEROBAT_ASSERT(n >= 2, "need at least 2 stations, got " << n);
  SpanStations st;
  st.span_m = plate.span_m();
  st.area_m2 = plate.area_m2();
  const double centre_m = 0.5 * (plate.span_min_m() + plate.span_max_m());
  const double dtheta = math::kPi / (n + 1);
  st.theta_rad.resize(n);
  st.s_m.resize(n);
  st.chord_m.resize(n);
  st.weight_m.resize(n);
  for (int i = 0; i < n; ++i) {
    const double theta = (i + 1) * dtheta;
    st.theta_rad[i] = theta;
    st.s_m[i] = centre_m - 0.5 * st.span_m * std::cos(theta);
    st.chord_m[i] = plate.chord_at(st.s_m[i]);
    // ds = (b/2) sin(theta) dtheta; the midpoint rule in theta integrates a sine series of degree <= n
    // times sin(theta) exactly (it reproduces C_L = pi AR A_1). Integrands that do not vanish at the
    // tips, such as c c_n of a rectangular wing, carry a quadrature error of O(1/n^2).
    st.weight_m[i] = 0.5 * st.span_m * std::sin(theta) * dtheta;
  }
  return st;
}

void finish_solution(const SectionLaw& law, PlateSolution& sol) {
  const int n = sol.stations.size();
  const double sin_a = std::sin(sol.alpha_rad);
  const double cos_a = std::cos(sol.alpha_rad);
  sol.a_eff_rad.resize(n);
  sol.cl.resize(n);
  sol.cn.resize(n);
  double lift = 0.0, normal = 0.0, drag = 0.0;
  for (int i = 0; i < n; ++i) {
    const double a_eff = std::atan2(sin_a - sol.w[i], cos_a);  // eq. A.42, atan2 so that 90 deg works
    sol.a_eff_rad[i] = a_eff;
    sol.cl[i] = law.cl(a_eff);
    sol.cn[i] = law.cn(a_eff);
    const double weighted_chord = sol.stations.weight_m[i] * sol.stations.chord_m[i];
    lift += weighted_chord * sol.cl[i];
    normal += weighted_chord * sol.cn[i];
    // Section lift is normal to the local flow, which is turned by the induced angle alpha - a_eff.
    drag += weighted_chord * sol.cl[i] * std::sin(sol.alpha_rad - a_eff);
  }
  sol.CL = lift / sol.stations.area_m2;
  sol.CN = normal / sol.stations.area_m2;
  sol.CDi = drag / sol.stations.area_m2;
}

}  // namespace aerobat::aero
