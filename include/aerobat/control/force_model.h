// The controller's view of the simple force model (eqs. 2.7-2.14): the law of dynamics/simple_force.h
// with its constants, the static wake (eq. 2.13) and the floored in-plane speeds (FlooredInPlaneSpeed:
// derivatives stay finite at zero in-plane speed, for a force change below 1e-15 N), templated for
// automatic differentiation, with its analytic partial derivatives.
#pragma once

#include "aerobat/aero/coefficients.h"
#include "aerobat/dynamics/simple_force.h"
#include "aerobat/math/so3.h"

namespace aerobat::control {

// The controller's vocabulary from the math leaf.
using math::Mat3;
using math::Vec3;
using math::value_of;

class BacksteppingController;
class BetaCoordinatedLookup;

struct ForceModel {
  aero::SimpleModelConstants k;
  double air_density_kg_m3 = 1.225;
  double disc_area_m2 = 0.0;
  double mass_kg = 0.0;

  template <typename S>
  S wake(const S& T) const {
    return dynamics::static_wake_mps(T, air_density_kg_m3 * disc_area_m2);
  }

  /// Body force F_b = [T, F_bv, F_bh] at body velocity w [m/s] and thrust T [N] (eqs. 2.11, 2.12, 2.14).
  template <typename S>
  Vec3<S> force(const Vec3<S>& w, const S& T) const {
    return force_at(w, T, speeds(w, T));
  }

  /// dF_b / dw (3 x 3).
  template <typename S>
  Mat3<S> d_dw(const Vec3<S>& w, const S& T) const {
    return d_dw_at(w, speeds(w, T));
  }

  /// dF_b / dT (through the thrust itself and the wake, dv_p/dT = 1 / (rho A v_p)).
  template <typename S>
  Vec3<S> d_dT(const Vec3<S>& w, const S& T) const {
    return d_dT_at(w, speeds(w, T));
  }

  /// (dF_b / dw)^T b [N s/m times the unit of b], from the Jacobian's four non-zero entries (the
  /// controller's quadrature); w is the body velocity [m/s] and T the thrust [N], as for d_dw.
  template <typename S>
  Vec3<S> d_dw_transpose_times(const Vec3<S>& w, const S& T, const Vec3<S>& b) const {
    return d_dw_transpose_times_at(w, speeds(w, T), b);
  }

 private:
  // The force and its two partial derivatives share the wake and the four in-plane speeds. The
  // controller's quadrature and the beta-coordinated look-up's Newton step need all three at the same
  // point, so they compute the speeds once (five square roots instead of thirteen) and call the *_at
  // forms directly. The public functions above are these same expressions, so the results are identical.
  friend class BacksteppingController;
  friend class BetaCoordinatedLookup;

  /// Wake v_p, x + v_p, and the in-plane speeds of eqs. 2.7-2.10 (floored).
  template <typename S>
  using Speeds = dynamics::InPlaneSpeeds<S>;

  template <typename S>
  Speeds<S> speeds(const Vec3<S>& w, const S& T) const {
    return dynamics::in_plane_speeds(w, wake(T), dynamics::FlooredInPlaneSpeed{});
  }

  template <typename S>
  Vec3<S> force_at(const Vec3<S>& w, const S& T, const Speeds<S>& s) const {
    return dynamics::simple_body_force_B_N(k, w, T, s);
  }

  template <typename S>
  Mat3<S> d_dw_at(const Vec3<S>& w, const Speeds<S>& s) const {
    return dynamics::simple_body_force_d_dv(k, w, s);
  }

  /// (dF_b / dw)^T b from d_dw_at's four non-zero entries: the matrix product without its terms in
  /// exact zeros (the controller's quadrature contracts the Jacobian with one vector per node).
  template <typename S>
  Vec3<S> d_dw_transpose_times_at(const Vec3<S>& w, const Speeds<S>& s, const Vec3<S>& b) const {
    const Mat3<S> J = d_dw_at(w, s);
    return Vec3<S>(J(1, 0) * b.y() + J(2, 0) * b.z(), J(1, 1) * b.y(), J(2, 2) * b.z());
  }

  template <typename S>
  Vec3<S> d_dT_at(const Vec3<S>& w, const Speeds<S>& s) const {
    return dynamics::simple_body_force_d_dT(k, air_density_kg_m3 * disc_area_m2, w, s);
  }
};

}  // namespace aerobat::control
