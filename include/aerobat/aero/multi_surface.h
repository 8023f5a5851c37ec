// A multi-surface nonlinear lifting line: every surface of a plate (a wing and a tail, say) has its own
// bound vortex on its own quarter-chord line, and every surface's horseshoe system induces velocity at
// every control point (Biot-Savart, full mutual induction), instead of the merged chord of
// newton_solver.h. Same section laws, same consistency condition (eq. A.43), same Newton method with the
// exact Jacobian, and the same honest sweep (continuation, resolution check, regularised answer: sweep.h).
// Derivation, the vortex core and the trailing-leg direction: docs/lifting-line.md, section 9.
//
// Conventions as lifting_line.h: G = Gamma / V [m]; velocities normalised by V; the downwash w is the
// induced velocity normal to the plate, positive when it reduces the angle of attack.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "aerobat/aero/lifting_line.h"
#include "aerobat/aero/newton_solver.h"

namespace aerobat::aero {

/// Horseshoe-vortex lifting line of a plate, one horseshoe system per surface.
///
/// Discretisation. Surface k of span b_k about its centre c_k has n nodes-plus-one
/// s_j = c_k - (b_k/2) cos(j pi / n), j = 0..n, on its quarter-chord line (x_qc = x_le - c/4); a
/// horseshoe per segment [s_j, s_j+1]: a straight bound segment between the two nodes and two
/// semi-infinite trailing legs from the nodes along the free stream. The control point of a segment is
/// its midpoint (on the bound segment), where the consistency condition is collocated.
///
/// Vortex core (Scully, i.e. Vatistas n = 1: v_theta = Gamma r / (2 pi (r^2 + r_c^2))). Induction of a
/// surface on itself uses a negligible core (1e-8 of its span, a guard against 0/0 only): the control
/// points lie midway between the legs by construction, as in the classical discrete lifting line.
/// Induction of one surface on another uses r_c = the inducing node's (or segment's) local spacing: a
/// control point of the tail may fall anywhere relative to the wing's discrete legs, and below that
/// spacing the legs stop representing the continuous trailing sheet they discretise.
///
/// Station order: surfaces in the plate's order, each from its low to its high span end.
class MultiSurfaceLiftingLine {
 public:
  /// @param stations_per_surface  n >= 2 segments (control points) on every surface
  /// The plate and law must outlive this object.
  /// @throws InputError if the options are out of range (NewtonOptions::validate).
  MultiSurfaceLiftingLine(const geometry::Plate& plate, int stations_per_surface, const SectionLaw& law,
                          NewtonOptions options = {});

  /// Normal (w) and tangential (t, along the chord toward the trailing edge) induced velocity per unit G
  /// at every control point from every horseshoe, legs along the free stream at `alpha_rad`:
  /// w = normal * G, t = tangential * G.
  struct Influence {
    Eigen::MatrixXd normal;
    Eigen::MatrixXd tangential;
  };
  Influence influence(double alpha_rad) const;

  /// Solves G_i = (c_i / 2) c_l(a_eff,i) with a_eff,i = atan2(sin a - w_i, cos a + t_i) from G_initial
  /// (size stations().size()); at exactly 90 deg from G = 0, which solves the equations exactly. Never
  /// throws on non-convergence: the status says.
  PlateSolution solve(double alpha_rad, const Eigen::VectorXd& G_initial) const;

  /// The regularised problem: each surface's circulation restricted to its first `terms` sine modes
  /// G_k(theta) = 2 b_k sum A_m sin(m theta), s = c_k - (b_k/2) cos theta, fitted by Levenberg-Marquardt
  /// to the consistency equations at every control point (as NewtonLiftingLine::solve_truncated); in the
  /// symmetric subspace when solve() uses it (a self-symmetric surface's even modes are held at zero).
  /// `A_initial` has terms * surfaces entries (surface-major); empty = zero.
  PlateSolution solve_truncated(double alpha_rad, int terms, const Eigen::VectorXd& A_initial,
                                Eigen::VectorXd* A_out) const;
  /// Least-squares sine coefficients (terms per surface, surface-major) of a circulation at the stations.
  Eigen::VectorXd fourier_coefficients(const Eigen::VectorXd& G_m, int terms) const;

  /// Consistency residual and its exact Jacobian (what solve() factorises before the symmetric reduction).
  Eigen::VectorXd consistency_residual(double alpha_rad, const Eigen::VectorXd& G_m) const;
  Eigen::MatrixXd consistency_jacobian(double alpha_rad, const Eigen::VectorXd& G_m) const;

  /// Velocity induced (per unit V) by the circulation G of a solution at alpha_rad at the point with
  /// body x x_B_m, span coordinate s_m, `height_m` off the plate's plane toward the side its lift points
  /// to (0: in the plane) [m], as (w normal, t tangential); the surface with index `skip_surface` (-1:
  /// none) is left out. The cross-surface cores apply to every surface.
  Eigen::Vector2d induced_at(double alpha_rad, const Eigen::VectorXd& G_m, double x_B_m, double s_m,
                             double height_m, int skip_surface = -1) const;

  /// Concatenated stations: s_m, chord_m (the surface's own chord), weight_m (segment width),
  /// surface_index; theta_rad is each control point's own surface angle.
  const SpanStations& stations() const { return stations_; }
  /// x in B of each control point's quarter-chord point [m].
  const Eigen::VectorXd& x_quarter_chord_m() const { return x_qc_; }
  int surface_count() const { return static_cast<int>(surfaces_.size()); }
  /// First station and station count of surface k.
  int surface_begin(int k) const { return surfaces_[k].begin; }
  int surface_size(int k) const { return surfaces_[k].n; }
  double surface_area_m2(int k) const { return surfaces_[k].area_m2; }
  bool uses_symmetry() const { return unknowns_ != stations_.size(); }

 private:
  struct SurfaceGrid {
    int begin = 0, n = 0;       ///< first control point, count
    int node_begin = 0;         ///< first node
    double centre_m = 0.0, span_m = 0.0, area_m2 = 0.0;
  };
  void residual(double alpha_rad, const Eigen::VectorXd& G, const Eigen::VectorXd& w, const Eigen::VectorXd& t,
                Eigen::VectorXd& R, Eigen::VectorXd* e_n, Eigen::VectorXd* e_t) const;
  /// Influence rows `rows` (control point indices) on all horseshoes, legs along direction (ux, uz).
  void influence_rows(double alpha_rad, const std::vector<int>& rows, Eigen::MatrixXd& normal,
                      Eigen::MatrixXd& tangential) const;
  Eigen::VectorXd expand(const Eigen::VectorXd& g) const;
  /// Influence at the representative stations with the columns folded over mirror pairs (unknowns^2).
  void reduced_influence(double alpha_rad, Eigen::MatrixXd& Wn, Eigen::MatrixXd& Wt) const;
  void finish(double alpha_rad, PlateSolution& sol, const Eigen::VectorXd& t) const;

  const SectionLaw& law_;
  NewtonOptions options_;
  std::vector<SurfaceGrid> surfaces_;
  SpanStations stations_;
  Eigen::VectorXd x_qc_;
  // Nodes in the plate frame (xi = -x_B downstream, eta = s); per node its surface and core radius.
  Eigen::VectorXd node_xi_, node_eta_, node_core_;
  std::vector<int> node_surface_;
  Eigen::VectorXd node_core2_;  ///< squared core of node j seen from surface k, at k * nodes + j
  Eigen::VectorXd cp_xi_, cp_eta_;
  std::vector<int> cp_surface_;
  Eigen::VectorXd self_core_;      ///< per surface
  Eigen::MatrixXd bound_normal_, bound_tangential_;  ///< bound segments' induction (alpha-independent)
  int unknowns_ = 0;
  std::vector<int> rep_rows_;      ///< representative control points (first half of each symmetric surface)
  std::vector<int> unknown_of_;    ///< unknown index of each station
  std::vector<int> mirror_surface_;  ///< per surface, its mirror image (itself if symmetric), -1 without symmetry
  double mean_chord_m_ = 0.0;
};

/// What a neutral-point formula needs from a wing-plus-tail plate at one angle, all from the
/// multi-surface solution (stations_per_surface each), lift coefficients referred to each surface's
/// own area, angles in rad and slopes per rad:
struct WingTailInterference {
  double alpha_rad = 0.0;
  double wing_CL = 0.0, tail_CL = 0.0;
  double wing_lift_slope = 0.0;      ///< dC_L,wing/da in the combination
  double tail_lift_slope = 0.0;      ///< dC_L,tail/da in the combination (includes the downwash)
  double tail_local_lift_slope = 0.0;  ///< a_t = dC_L,tail/da / (1 - de/da): per unit angle the tail sees
  double isolated_wing_lift_slope = 0.0, isolated_tail_lift_slope = 0.0;  ///< each surface alone
  /// Downwash angle at the tail's quarter chord from every surface except the tail:
  /// e = a - atan2(sin a - w, cos a + t), averaged over the tail's control points weighted by chord x width.
  double downwash_rad = 0.0;
  double downwash_derivative = 0.0;  ///< de/da
  bool converged = false;
};
/// Slopes and derivatives by central differences of converged solutions at alpha +- 1e-4 rad (the
/// solver's tolerance 1e-10 makes their error ~1e-6).
/// @throws InputError if `wing` or `tail` names no surface of the plate (field "surface")
WingTailInterference wing_tail_interference(const geometry::Plate& plate, const std::string& wing,
                                            const std::string& tail, const SectionLaw& law, double alpha_rad,
                                            int stations_per_surface = 80);

}  // namespace aerobat::aero
