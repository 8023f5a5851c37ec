// The tolerances the lifting-line solvers share (newton_solver.cc, multi_surface.cc, sweep.cc): the
// mirror test of the symmetric reduction, 90 deg to rounding, Newton's line search, and the
// Levenberg-Marquardt iteration of the truncated (regularised) solve. Private to src/aero/.
#pragma once

namespace aerobat::aero::tolerances {

/// Two chords (or node positions) are mirror images when they differ by at most this times max(1, value)
/// [m]: rounding of the stations' placement, far below any chord a planform gives.
constexpr double kMirror = 1e-12;
/// |cos(alpha)| below this is 90 deg: cos(pi/2) rounds to 6e-17, and the next angle a sweep asks for is
/// a degree away.
constexpr double kCosineZero = 1e-12;

/// Armijo's sufficient-decrease constant of the backtracking line search on (1/2)|R|^2 (Newton's method):
/// the usual small value, so nearly any decrease is accepted.
constexpr double kArmijo = 1e-4;

// Levenberg-Marquardt on the truncated Fourier series (NewtonLiftingLine::solve_truncated and the
// multi-surface one).
/// The first damping, as a fraction of diag(J^T J).
constexpr double kInitialDamping = 1e-3;
/// The floor the damping falls to after accepted steps (each divides it by 3).
constexpr double kMinDamping = 1e-12;
/// The floor on diag(J^T J) in the damping, as a fraction of its largest entry: a zero column is damped too.
constexpr double kDiagonalFloor = 1e-12;
/// Stationary: |J^T R|_inf at most this times |J| |R|, the residual orthogonal to the Jacobian's range to
/// rounding (scale-free).
constexpr double kStationaryGradient = 1e-10;
/// Stationary to working precision after a failed line search: |J^T R|_inf at most this times |J| |R|.
constexpr double kStalledStationaryGradient = 1e-6;

}  // namespace aerobat::aero::tolerances
