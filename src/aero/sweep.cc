#include "aerobat/aero/sweep.h"

#include <algorithm>
#include <cmath>
#include <functional>
#include <future>
#include <limits>
#include <memory>
#include <numeric>
#include <system_error>

#include "aerobat/aero/multi_surface.h"
#include "aerobat/error.h"
#include "aerobat/io/checks.h"
#include "aerobat/io/section_table.h"
#include "aerobat/math/scalar.h"
#include "solver_tolerances.h"

namespace aerobat::aero {

namespace {

/// f() on a thread of its own, or on the caller's thread at get() when no thread can be started (a
/// process at its thread limit still sweeps, one part after the other, to the same answers).
template <typename F>
auto in_parallel(F f) -> std::future<decltype(f())> {
  try {
    return std::async(std::launch::async, f);
  } catch (const std::system_error&) {
    return std::async(std::launch::deferred, f);
  }
}

/// The slack on a continuation's step count: a gap that is a whole number of steps to rounding takes
/// that many steps, not one more.
constexpr double kStepCountSlack = 1e-9;
/// The resolution check's floor on |C_N| in the relative change of C_N (SweepOptions::resolution_tolerance):
/// near zero lift an absolute change of 1e-3 C_N is what counts.
constexpr double kResolutionNormalForceFloor = 1e-3;
/// The resolution check's floor on the RMS circulation, in chords per station: below it the
/// circulation is at the solver's noise level (NewtonOptions::tolerance 1e-10 of a chord).
constexpr double kCirculationNoiseChords = 1e-6;
/// The slack on the angle's bound pi/2 [rad]: the rounding of an angle given in degrees and converted.
constexpr double kHalfPiSlack_rad = 1e-12;

/// The angles at which a continuation from alpha = 0 must stop to reach every target with steps no
/// longer than max_step: 0, then the targets of one sign in order of magnitude, with intermediate
/// angles inserted in long gaps. `target_index[k]` is the requested index reached at path[k], or -1.
struct Path {
  std::vector<double> alpha_rad;
  std::vector<int> target_index;
};

Path continuation_path(const std::vector<double>& alphas, double max_step, double sign) {
  std::vector<int> order;
  for (int i = 0; i < static_cast<int>(alphas.size()); ++i) {
    if ((sign > 0 && alphas[i] >= 0.0) || (sign < 0 && alphas[i] < 0.0)) order.push_back(i);
  }
  std::stable_sort(order.begin(), order.end(),
                   [&](int a, int b) { return std::abs(alphas[a]) < std::abs(alphas[b]); });
  Path path;
  double last = 0.0;
  path.alpha_rad.push_back(0.0);
  path.target_index.push_back(-1);
  for (int index : order) {
    const double target = alphas[index];
    const int gaps = static_cast<int>(std::ceil(std::abs(target - last) / max_step - kStepCountSlack));
    for (int k = 1; k < gaps; ++k) {
      path.alpha_rad.push_back(last + (target - last) * k / gaps);
      path.target_index.push_back(-1);
    }
    path.alpha_rad.push_back(target);
    path.target_index.push_back(index);
    last = target;
  }
  return path;
}

/// Follows `path` with `solve(alpha, guess)`, predicting each start by secant extrapolation of the last
/// two converged answers (or the last one). `unknowns(solution)` extracts the continued vector.
template <typename Solve, typename Unknowns>
std::vector<PlateSolution> continue_along(const Path& path, int size, std::size_t targets, Solve solve,
                                          Unknowns unknowns) {
  std::vector<PlateSolution> out(targets);
  std::vector<std::pair<double, Eigen::VectorXd>> good;  // last two converged (alpha, unknowns)
  for (std::size_t k = 0; k < path.alpha_rad.size(); ++k) {
    const double alpha = path.alpha_rad[k];
    Eigen::VectorXd guess = Eigen::VectorXd::Zero(size);
    if (good.size() == 2) {
      const auto& [a0, x0] = good[0];
      const auto& [a1, x1] = good[1];
      guess = x1 + (x1 - x0) * ((alpha - a1) / (a1 - a0));
    } else if (good.size() == 1) {
      guess = good[0].second;
    }
    PlateSolution sol = solve(alpha, guess);
    if (sol.converged()) {
      if (good.size() == 2) good.erase(good.begin());
      if (good.empty() || good.back().first != alpha) good.emplace_back(alpha, unknowns(sol));
    }
    if (path.target_index[k] >= 0) out[path.target_index[k]] = std::move(sol);
  }
  return out;
}

/// Runs continue_along over the non-negative and the negative angles separately (each from 0).
template <typename Solve, typename Unknowns>
std::vector<PlateSolution> continuation(const std::vector<double>& alphas, double max_step, int size, Solve solve,
                                        Unknowns unknowns) {
  std::vector<PlateSolution> out(alphas.size());
  for (double sign : {1.0, -1.0}) {
    const Path path = continuation_path(alphas, max_step, sign);
    std::vector<PlateSolution> part = continue_along(path, size, alphas.size(), solve, unknowns);
    for (std::size_t i = 0; i < alphas.size(); ++i) {
      if ((sign > 0) == (alphas[i] >= 0.0)) out[i] = std::move(part[i]);
    }
  }
  return out;
}

std::vector<PlateSolution> newton_path(const NewtonLiftingLine& solver, const std::vector<double>& alphas,
                                       double max_step) {
  return continuation(
      alphas, max_step, solver.stations().size(),
      [&](double a, const Eigen::VectorXd& g) { return solver.solve(a, g); },
      [](const PlateSolution& s) { return s.G_m; });
}

std::vector<PlateSolution> truncated_path(const NewtonLiftingLine& solver, int terms,
                                          const std::vector<double>& alphas, double max_step) {
  const NewtonLiftingLine::TruncatedBasis basis = solver.truncated_basis(terms);
  return continuation(
      alphas, max_step, terms,
      [&](double a, const Eigen::VectorXd& A) { return solver.solve_truncated(a, basis, A, nullptr); },
      [&](const PlateSolution& s) { return Eigen::VectorXd(solver.fourier_coefficients(s.G_m).head(terms)); });
}

/// The neighbours a failed truncated solve is retried from: the converged answers at the nearest angles.
constexpr int kTruncatedRetryNeighbours = 4;
/// How many times a truncated solve that ran out of iterations is continued from its own last iterate
/// (each time with the solver's full iteration budget): past a sharp stall Levenberg-Marquardt creeps
/// (rectangular AR 6 with the example table: stationary after 170-300 iterations at 63-71 deg).
constexpr int kTruncatedContinuations = 3;

/// A truncated solve that failed from the continuation's guess gets more tries: continued from its own
/// last iterate when it ran out of iterations, then from the answer of one of the nearest angles whose
/// truncated solve converged (nearest first). A section that stalls sharply (flat_plate_measured: its
/// c_l falls by 0.5 within about 2 deg) slows Levenberg-Marquardt down or throws the continuation off for
/// one angle. An angle whose truncated solve converged is left as it was.
void retry_failed_truncated(const NewtonLiftingLine& solver, int terms, const std::vector<double>& alphas,
                            std::vector<PlateSolution>& regular) {
  const std::vector<PlateSolution> path = regular;
  std::unique_ptr<NewtonLiftingLine::TruncatedBasis> basis;  // built at the first failed angle
  for (std::size_t i = 0; i < alphas.size(); ++i) {
    if (path[i].converged()) continue;
    if (!basis) basis = std::make_unique<NewtonLiftingLine::TruncatedBasis>(solver.truncated_basis(terms));
    for (int k = 0; k < kTruncatedContinuations && regular[i].status == SolveStatus::kMaxIterations &&
                    regular[i].G_m.size() == solver.stations().size();
         ++k) {
      const Eigen::VectorXd start = solver.fourier_coefficients(regular[i].G_m).head(terms);
      PlateSolution again = solver.solve_truncated(alphas[i], *basis, start, nullptr);
      again.iterations += regular[i].iterations;
      regular[i] = std::move(again);
    }
    if (regular[i].converged()) continue;
    std::vector<std::size_t> near;
    for (std::size_t j = 0; j < alphas.size(); ++j) {
      if (path[j].converged()) near.push_back(j);
    }
    std::stable_sort(near.begin(), near.end(), [&](std::size_t a, std::size_t b) {
      return std::abs(alphas[a] - alphas[i]) < std::abs(alphas[b] - alphas[i]);
    });
    if (near.size() > static_cast<std::size_t>(kTruncatedRetryNeighbours)) near.resize(kTruncatedRetryNeighbours);
    for (const std::size_t j : near) {
      const Eigen::VectorXd start = solver.fourier_coefficients(path[j].G_m).head(terms);
      PlateSolution retry = solver.solve_truncated(alphas[i], *basis, start, nullptr);
      if (retry.converged()) {
        retry.iterations += regular[i].iterations;
        regular[i] = std::move(retry);
        break;
      }
    }
  }
}

/// Compares the answer at n stations with the answer at n/2, the latter interpolated to the fine
/// stations by its own sine series (eq. A.33).
class ResolutionCheck {
 public:
  ResolutionCheck(const NewtonLiftingLine& fine, const NewtonLiftingLine& coarse) : fine_(fine), coarse_(coarse) {
    if (fine.uses_structured_path()) return;  // the coarse series by a sine transform (change() below)
    const Eigen::VectorXd& theta = fine.stations().theta_rad;
    const int modes = coarse.stations().size();
    modes_on_fine_.resize(theta.size(), modes);
    for (int i = 0; i < theta.size(); ++i) {
      for (int m = 0; m < modes; ++m) modes_on_fine_(i, m) = std::sin((m + 1) * theta[i]);
    }
    modes_on_fine_ *= 2.0 * coarse.stations().span_m;
  }

  /// max(relative change of C_N, RMS change of G relative to its RMS); infinity if either failed.
  double change(const PlateSolution& f, const PlateSolution& c) const {
    if (!f.converged() || !c.converged()) return std::numeric_limits<double>::infinity();
    const Eigen::VectorXd coarse_on_fine =
        fine_.uses_structured_path()
            ? Eigen::VectorXd(fine_.sine_series_at_stations(coarse_.fourier_coefficients(c.G_m), coarse_.stations().span_m))
            : Eigen::VectorXd(modes_on_fine_ * coarse_.fourier_coefficients(c.G_m));
    const double G_scale =
        std::max(f.G_m.norm(), kCirculationNoiseChords * fine_.stations().chord_m.maxCoeff() * std::sqrt(f.G_m.size()));
    const double dG = (f.G_m - coarse_on_fine).norm() / G_scale;
    const double dCN = std::abs(f.CN - c.CN) / std::max(std::abs(f.CN), kResolutionNormalForceFloor);
    return std::max(dG, dCN);
  }

 private:
  const NewtonLiftingLine& fine_;
  const NewtonLiftingLine& coarse_;
  Eigen::MatrixXd modes_on_fine_;
};

/// True if some station of the answer (the fine one, or the coarse one where the fine has no
/// distribution) has a negative Jacobian weight e_i = (c_i/2) c_l'(a_eff) cos(a) / (...): only then can
/// J = I + diag(e) D lose uniqueness. At exactly 90 deg cos(a) = 0, e = 0 and G = 0 is the one answer.
bool past_section_peak(const SectionLaw& law, const PlateSolution& fine, const PlateSolution& coarse) {
  const PlateSolution& s = fine.a_eff_rad.size() > 0 ? fine : coarse;
  const double cos_alpha = std::abs(std::cos(s.alpha_rad)) < tolerances::kCosineZero ? 0.0 : std::cos(s.alpha_rad);
  for (int i = 0; i < s.a_eff_rad.size(); ++i) {
    if (law.dcl_da(s.a_eff_rad[i]) * cos_alpha < 0.0 && s.stations.chord_m[i] > 0.0) return true;
  }
  return false;
}

/// The indices of the angles of one sign (sign > 0: alpha >= 0; else alpha < 0) in order of |alpha|,
/// ties in request order: the order in which a continuation from 0 meets them.
std::vector<std::size_t> indices_by_magnitude(const std::vector<double>& alphas, double sign) {
  std::vector<std::size_t> order;
  for (std::size_t i = 0; i < alphas.size(); ++i) {
    if ((sign > 0) == (alphas[i] >= 0.0)) order.push_back(i);
  }
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return std::abs(alphas[a]) < std::abs(alphas[b]); });
  return order;
}

/// The resolution flag made monotone in |alpha| (docs/lifting-line.md, section 5): within each run of
/// requested angles of one sign, in order of |alpha|, whose answers have a station past the section
/// law's peak, every angle beyond the first flagged one is flagged too. Past the peak the discrete
/// problem has lost uniqueness; an answer between two flagged ones that happens to agree between n and
/// n/2 stations has two resolutions that landed on corresponding branches, not a proof that the branch
/// is unique. A run ends at an answer with no station past the peak (90 deg exactly; a law whose slope
/// turns positive again), where the problem is well-posed once more. Returns the flags as set.
std::vector<char> flag_beyond_first_dependent(const std::vector<double>& alphas, const std::vector<char>& past_peak,
                                              std::vector<PlateSolution>& result) {
  std::vector<char> flagged(alphas.size(), 0);
  for (double sign : {1.0, -1.0}) {
    const std::vector<std::size_t> order = indices_by_magnitude(alphas, sign);
    bool dependent_below = false;
    for (std::size_t i : order) {
      PlateSolution& sol = result[i];
      if (!sol.resolution_checked) continue;
      if (!past_peak[i]) {
        dependent_below = false;
        continue;
      }
      if (dependent_below && !sol.resolution_dependent) {
        sol.resolution_dependent = true;
        flagged[i] = 1;
      }
      dependent_below = dependent_below || sol.resolution_dependent;
    }
  }
  return flagged;
}

void check_angles(const std::vector<double>& alphas) {
  for (double a : alphas) {
    AEROBAT_ASSERT(std::isfinite(a) && std::abs(a) <= math::kHalfPi + kHalfPiSlack_rad,
                   "angle of attack " << a << " rad is outside [-pi/2, pi/2]");
  }
}

}  // namespace

void SweepOptions::validate() const {
  io::require_count("stations", stations, geometry::kMinSolverStations, geometry::kMaxSolverStations);
  io::validate_member("newton", newton);
  io::require_within("resolution_tolerance", resolution_tolerance, 0.0, true, 1.0, true);
  io::require_count("regularised_terms", regularised_terms, 1, geometry::kMaxSolverStations);
  io::require_finite_positive("max_continuation_step_rad", max_continuation_step_rad);
}

std::vector<PlateSolution> sweep_newton(const geometry::Plate& plate, const SectionLaw& law,
                                        const std::vector<double>& alphas, const SweepOptions& options) {
  options.validate();
  check_angles(alphas);
  const double step = options.max_continuation_step_rad;
  const NewtonLiftingLine fine(plate, options.stations, law, options.newton);

  // The half-resolution answer first: it is 8x cheaper, and where it fails the angle is flagged anyway.
  std::vector<PlateSolution> check;
  std::unique_ptr<NewtonLiftingLine> coarse;
  std::unique_ptr<ResolutionCheck> checker;
  // The regularised path is the third of the sweep's three independent continuations (the half
  // resolution's, the regularised one, and the full resolution's, which reads only the first): it runs
  // on a thread of its own beside the other two. Each path computes what it computed alone, in the same
  // order, so the answers are the same bit for bit; the solvers are const and keep no state.
  std::future<std::vector<PlateSolution>> regular_path;
  if (options.regularise && !alphas.empty()) {
    regular_path = in_parallel([&fine, &alphas, &options, step] {
      const int terms = std::min(options.regularised_terms, options.stations);
      std::vector<PlateSolution> path = truncated_path(fine, terms, alphas, step);
      retry_failed_truncated(fine, terms, alphas, path);
      return path;
    });
  }
  if (options.check_resolution) {
    coarse = std::make_unique<NewtonLiftingLine>(plate, std::max(8, options.stations / 2), law, options.newton);
    check = newton_path(*coarse, alphas, step);
    checker = std::make_unique<ResolutionCheck>(fine, *coarse);
  }
  auto hopeless = [&](double alpha) {
    if (check.empty() || !regular_path.valid()) return false;
    for (std::size_t i = 0; i < alphas.size(); ++i) {
      if (alphas[i] == alpha) return !check[i].converged();
    }
    return false;  // an intermediate continuation angle
  };
  std::vector<PlateSolution> result = continuation(
      alphas, step, fine.stations().size(),
      [&](double a, const Eigen::VectorXd& g) {
        if (!hopeless(a)) return fine.solve(a, g);
        PlateSolution skipped;
        skipped.alpha_rad = a;
        skipped.status = SolveStatus::kSkipped;
        return skipped;
      },
      [](const PlateSolution& s) { return s.G_m; });
  std::vector<PlateSolution> regular = regular_path.valid() ? regular_path.get() : std::vector<PlateSolution>();

  std::vector<char> past_peak(alphas.size(), 0);
  for (std::size_t i = 0; i < alphas.size(); ++i) {
    PlateSolution& sol = result[i];
    // A full-resolution solve that failed from the continuation start gets one more try from the
    // regularised answer, which is often inside Newton's basin when the continuation's guess is not.
    if (!regular.empty() && sol.status != SolveStatus::kSkipped && !sol.converged() && regular[i].converged()) {
      PlateSolution retry = fine.solve(alphas[i], regular[i].G_m);
      retry.iterations += sol.iterations;
      if (retry.converged()) sol = std::move(retry);
    }
    if (checker) {
      sol.resolution_checked = true;
      sol.resolution_change = checker->change(sol, check[i]);
      // Before any station passes the section law's peak, J = I + diag(e) D has e >= 0 and D similar to
      // a positive operator, so the discrete problem is well-posed at every resolution and a change is
      // discretisation error (reported, not flagged). Past the peak, uniqueness is lost and a change
      // above the tolerance means the answer depends on the resolution.
      past_peak[i] = past_section_peak(law, sol, check[i]);
      sol.resolution_dependent = !std::isfinite(sol.resolution_change) ||
                                 (past_peak[i] && !(sol.resolution_change <= options.resolution_tolerance));
    }
  }
  if (checker) flag_beyond_first_dependent(alphas, past_peak, result);

  for (std::size_t i = 0; i < alphas.size(); ++i) {
    PlateSolution& sol = result[i];
    const bool trustworthy = sol.converged() && !sol.resolution_dependent;
    if (trustworthy || regular.empty() || !regular[i].converged()) continue;
    PlateSolution& reg = regular[i];
    reg.regularised = true;
    reg.resolution_checked = sol.resolution_checked;
    reg.resolution_dependent = sol.resolution_dependent;
    reg.resolution_change = sol.resolution_change;
    sol = std::move(reg);
  }
  return result;
}

namespace {

/// The resolution check's change for the multi-surface lifting line: max(relative change of C_N, RMS
/// change of G relative to its RMS) with the coarse G interpolated linearly in s on each surface (zero
/// at its tips); infinity if either failed.
double multi_surface_change(const MultiSurfaceLiftingLine& fine, const MultiSurfaceLiftingLine& coarse,
                            const PlateSolution& f, const PlateSolution& c) {
  if (!f.converged() || !c.converged()) return std::numeric_limits<double>::infinity();
  Eigen::VectorXd coarse_on_fine(f.G_m.size());
  for (int k = 0; k < fine.surface_count(); ++k) {
    // Coarse samples of surface k with the tips appended: (s, G) increasing in s.
    std::vector<double> s, G;
    const int cb = coarse.surface_begin(k), cn = coarse.surface_size(k);
    const SpanStations& cs = coarse.stations();
    s.push_back(cs.s_m[cb] - 0.5 * cs.weight_m[cb]);
    G.push_back(0.0);
    for (int i = cb; i < cb + cn; ++i) {
      s.push_back(cs.s_m[i]);
      G.push_back(c.G_m[i]);
    }
    s.push_back(cs.s_m[cb + cn - 1] + 0.5 * cs.weight_m[cb + cn - 1]);
    G.push_back(0.0);
    for (int i = fine.surface_begin(k); i < fine.surface_begin(k) + fine.surface_size(k); ++i) {
      const double x = fine.stations().s_m[i];
      const auto upper = std::upper_bound(s.begin(), s.end(), x);
      const std::size_t hi = std::min<std::size_t>(std::max<std::ptrdiff_t>(upper - s.begin(), 1), s.size() - 1);
      const std::size_t lo = hi - 1;
      const double u = (x - s[lo]) / (s[hi] - s[lo]);
      coarse_on_fine[i] = (1.0 - u) * G[lo] + u * G[hi];
    }
  }
  const double G_scale =
      std::max(f.G_m.norm(), kCirculationNoiseChords * fine.stations().chord_m.maxCoeff() * std::sqrt(f.G_m.size()));
  const double dG = (f.G_m - coarse_on_fine).norm() / G_scale;
  const double dCN = std::abs(f.CN - c.CN) / std::max(std::abs(f.CN), kResolutionNormalForceFloor);
  return std::max(dG, dCN);
}

}  // namespace

std::vector<PlateSolution> sweep_multi_surface(const geometry::Plate& plate, const SectionLaw& law,
                                               const std::vector<double>& alphas, const SweepOptions& options) {
  options.validate();
  check_angles(alphas);
  const double step = options.max_continuation_step_rad;
  const MultiSurfaceLiftingLine fine(plate, options.stations, law, options.newton);
  const int size = fine.stations().size();
  auto G_of = [](const PlateSolution& s) { return s.G_m; };
  std::vector<PlateSolution> check;
  std::unique_ptr<MultiSurfaceLiftingLine> coarse;
  if (options.check_resolution) {
    coarse = std::make_unique<MultiSurfaceLiftingLine>(plate, std::max(8, options.stations / 2), law, options.newton);
    check = continuation(
        alphas, step, coarse->stations().size(),
        [&](double a, const Eigen::VectorXd& g) { return coarse->solve(a, g); }, G_of);
  }
  auto hopeless = [&](double alpha) {
    if (check.empty() || !options.regularise) return false;
    for (std::size_t i = 0; i < alphas.size(); ++i) {
      if (alphas[i] == alpha) return !check[i].converged();
    }
    return false;
  };
  std::vector<PlateSolution> result = continuation(
      alphas, step, size,
      [&](double a, const Eigen::VectorXd& g) {
        if (!hopeless(a)) return fine.solve(a, g);
        PlateSolution skipped;
        skipped.alpha_rad = a;
        skipped.status = SolveStatus::kSkipped;
        return skipped;
      },
      G_of);
  std::vector<char> past_peak(alphas.size(), 0), flagged_by_run(alphas.size(), 0);
  auto flag = [&](PlateSolution& sol, std::size_t i) {
    if (!coarse) return;
    sol.resolution_checked = true;
    sol.resolution_change = multi_surface_change(fine, *coarse, sol, check[i]);
    past_peak[i] = past_section_peak(law, sol, check[i]);  // as sweep_newton: flagged only past the peak
    sol.resolution_dependent = flagged_by_run[i] || !std::isfinite(sol.resolution_change) ||
                               (past_peak[i] && !(sol.resolution_change <= options.resolution_tolerance));
  };
  for (std::size_t i = 0; i < alphas.size(); ++i) flag(result[i], i);
  if (coarse) flagged_by_run = flag_beyond_first_dependent(alphas, past_peak, result);
  bool any_untrustworthy = false;
  for (std::size_t i = 0; i < alphas.size(); ++i) {
    any_untrustworthy = any_untrustworthy || !result[i].converged() || result[i].resolution_dependent;
  }
  if (!options.regularise || !any_untrustworthy) return result;

  // The regularised answer, only at the angles that need it (each costs a full influence matrix and a
  // Levenberg-Marquardt fit): for each sign, in order of |alpha|, each started from the previous
  // regularised answer of the chain, or, for the first, from the sine modes of the last trustworthy answer
  // below it (zero if none).
  const int terms = std::min(options.regularised_terms, options.stations);
  std::vector<PlateSolution> regular(alphas.size());
  for (double sign : {1.0, -1.0}) {
    const std::vector<std::size_t> order = indices_by_magnitude(alphas, sign);
    Eigen::VectorXd A = Eigen::VectorXd::Zero(terms * fine.surface_count());
    Eigen::VectorXd A_trusted = A;  // the modes of the last trustworthy answer
    bool chained = false;
    for (std::size_t i : order) {
      const PlateSolution& sol = result[i];
      if (sol.converged() && !sol.resolution_dependent) {
        A_trusted = fine.fourier_coefficients(sol.G_m, terms);
        if (!chained) A = A_trusted;
        continue;
      }
      Eigen::VectorXd A_out;
      regular[i] = fine.solve_truncated(alphas[i], terms, A, &A_out);
      if (!regular[i].converged() && chained) {  // a second start, from the last trustworthy answer
        regular[i] = fine.solve_truncated(alphas[i], terms, A_trusted, &A_out);
      }
      if (regular[i].converged()) {
        A = A_out;
        chained = true;
      }
    }
  }
  for (std::size_t i = 0; i < alphas.size(); ++i) {
    PlateSolution& sol = result[i];
    if (sol.status != SolveStatus::kSkipped && !sol.converged() && regular[i].converged()) {
      PlateSolution retry = fine.solve(alphas[i], regular[i].G_m);
      retry.iterations += sol.iterations;
      if (retry.converged()) {
        sol = std::move(retry);
        flag(sol, i);
      }
    }
    const bool trustworthy = sol.converged() && !sol.resolution_dependent;
    if (trustworthy || !regular[i].converged()) continue;
    PlateSolution& reg = regular[i];
    reg.regularised = true;
    reg.resolution_checked = sol.resolution_checked;
    reg.resolution_dependent = sol.resolution_dependent;
    reg.resolution_change = sol.resolution_change;
    sol = std::move(reg);
  }
  return result;
}

std::vector<PlateSolution> sweep_thesis(const geometry::Plate& plate, const SectionLaw& law,
                                        const std::vector<double>& alphas, const ThesisOptions& options) {
  check_angles(alphas);
  const ThesisLiftingLine solver(plate, law, options);
  std::vector<PlateSolution> out;
  out.reserve(alphas.size());
  for (double a : alphas) out.push_back(solver.solve(a));
  return out;
}

const io::NameTable<SolverKind>& solver_names() {
  static const io::NameTable<SolverKind> table = {{"newton", SolverKind::kNewton}, {"thesis", SolverKind::kThesis}};
  return table;
}

const char* to_string(SolverKind kind) { return io::name_of(solver_names(), kind).c_str(); }

void SweepChoices::validate() const {
  // 0 is "the planform's"; any other value within the range.
  if (stations != 0) io::require_count("stations", stations, kMinSweepStations, kMaxSweepStations);
  if (fourier_terms != 0) io::require_count("fourier_terms", fourier_terms, 1, kMaxSweepStations);
  if (solver == SolverKind::kThesis && lifting_line && *lifting_line != geometry::LiftingLineKind::kMerged) {
    throw InputError("", 0, "lifting_line", "the thesis solver (algorithm A.1) has only the merged lifting line",
                     geometry::to_string(*lifting_line));
  }
  const bool table_law = section_law && *section_law == geometry::SectionLawKind::kTable;
  if (!section_table.empty() && !table_law) {
    throw InputError("", 0, "section_table", "a section table is used only with the table section law",
                     section_table);
  }
  if (table_law && section_table.empty()) {
    throw InputError("", 0, "section_law", "the table law needs a section table (section_table)", "table");
  }
}

PlanformSweepRequest make_sweep_request(const geometry::Planform& planform, const SweepChoices& choices,
                                        std::vector<double> alphas_rad) {
  choices.validate();
  const geometry::SolverSettings& settings = planform.solver;
  PlanformSweepRequest request;
  request.solver = choices.solver;
  request.section_law = choices.section_law.value_or(settings.section_law);
  if (request.section_law == geometry::SectionLawKind::kTable) {
    request.section_table = choices.section_law ? std::make_shared<const io::SectionTable>(
                                                      io::read_section_table(choices.section_table))
                                                : settings.section_table;
  }
  request.lifting_line = choices.lifting_line.value_or(settings.lifting_line);
  if (request.solver == SolverKind::kThesis && request.lifting_line != geometry::LiftingLineKind::kMerged) {
    throw InputError(planform.source_file, 0, "solver.lifting_line",
                     "the thesis solver (algorithm A.1) has only the merged lifting line (the planform's setting)",
                     geometry::to_string(request.lifting_line));
  }
  request.stations = choices.stations > 0 ? choices.stations : settings.stations;
  // Algorithm A.1's Simpson rule needs an odd count: the request says the count that is actually used.
  if (request.solver == SolverKind::kThesis && request.stations % 2 == 0) ++request.stations;
  request.fourier_terms = choices.fourier_terms > 0 ? choices.fourier_terms : settings.fourier_terms;
  request.regularised_terms = settings.regularised_terms;
  if (request.solver == SolverKind::kThesis && request.fourier_terms > request.stations) {
    throw InputError("", 0, "fourier_terms",
                     "must not exceed the number of stations (" + std::to_string(request.stations) + ")",
                     std::to_string(request.fourier_terms));
  }
  request.alphas_rad = std::move(alphas_rad);
  return request;
}

std::vector<PlateSweep> sweep_planform(const geometry::Planform& planform, const PlanformSweepRequest& request) {
  AEROBAT_ASSERT(request.solver == SolverKind::kNewton || request.lifting_line == geometry::LiftingLineKind::kMerged,
                 "the thesis solver has only the merged lifting line");
  auto sweep_plate = [&request](const geometry::Plate* plate) {
    // Per plate: flat_plate_measured's post-stall normal force depends on the plate's aspect ratio.
    const std::unique_ptr<SectionLaw> law =
        make_section_law(request.section_law, plate->aspect_ratio(), request.section_table.get());
    PlateSweep sweep;
    sweep.plate = plate;
    if (request.solver == SolverKind::kNewton) {
      SweepOptions options;
      options.stations = request.stations;
      options.regularised_terms = request.regularised_terms;
      sweep.solutions = request.lifting_line == geometry::LiftingLineKind::kMultiSurface
                            ? sweep_multi_surface(*plate, *law, request.alphas_rad, options)
                            : sweep_newton(*plate, *law, request.alphas_rad, options);
    } else {
      ThesisOptions options;
      options.stations = request.stations;
      options.fourier_terms = request.fourier_terms;
      sweep.solutions = sweep_thesis(*plate, *law, request.alphas_rad, options);
    }
    return sweep;
  };
  // The plates are independent problems: each on a thread of its own (the same answers, bit for bit, as
  // one after the other), collected in the planform's order; the first plate's error is the one thrown.
  std::vector<std::future<PlateSweep>> plates;
  for (const geometry::Plate* plate : planform.plates()) {
    if (request.only_plate && plate->kind != *request.only_plate) continue;
    plates.push_back(in_parallel([&sweep_plate, plate] { return sweep_plate(plate); }));
  }
  std::vector<PlateSweep> out;
  for (std::future<PlateSweep>& plate : plates) out.push_back(plate.get());
  return out;
}

}  // namespace aerobat::aero
