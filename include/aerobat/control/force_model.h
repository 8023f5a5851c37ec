// The controller's copy of the simple force model (eqs. 2.7-2.14), templated for automatic
// differentiation, with its analytic partial derivatives. Same constants and static wake (eq. 2.13) as
// dynamics::SimpleModel; a 1e-30 (m/s)^2 floor under each square root keeps derivatives finite at zero
// in-plane speed (a force change below 1e-15 N).
#pragma once

#include "aerobat/aero/coefficients.h"
#include "aerobat/control/lie.h"

namespace aerobat::control {

struct ForceModel {
  aero::SimpleModelConstants k;
  double air_density_kg_m3 = 1.225;
  double disc_area_m2 = 0.0;
  double mass_kg = 0.0;

  template <typename S>
  S wake(const S& T) const {
    using std::sqrt;
    if (!(value_of(T) > 0.0)) return S(0);
    return sqrt(S(2) * T / S(air_density_kg_m3 * disc_area_m2));
  }

  /// Body force F_b = [T, F_bv, F_bh] at body velocity w [m/s] and thrust T [N] (eqs. 2.11, 2.12, 2.14).
  template <typename S>
  Vec3<S> force(const Vec3<S>& w, const S& T) const {
    using std::sqrt;
    const S vp = wake(T), eps(1e-30);
    const S n_h = sqrt(w.x() * w.x() + w.z() * w.z() + eps);
    const S n_hp = sqrt((w.x() + vp) * (w.x() + vp) + w.z() * w.z() + eps);
    const S n_v = sqrt(w.x() * w.x() + w.y() * w.y() + eps);
    const S n_vp = sqrt((w.x() + vp) * (w.x() + vp) + w.y() * w.y() + eps);
    return Vec3<S>(T, -(S(k.k_v_kg_m) * n_v + S(k.k_vp_kg_m) * n_vp) * w.y(),
                   -(S(k.k_h_kg_m) * n_h + S(k.k_hp_kg_m) * n_hp) * w.z());
  }

  /// dF_b / dw (3 x 3).
  template <typename S>
  Mat3<S> d_dw(const Vec3<S>& w, const S& T) const {
    using std::sqrt;
    const S vp = wake(T), eps(1e-30);
    const S xp = w.x() + vp;
    const S n_h = sqrt(w.x() * w.x() + w.z() * w.z() + eps), n_hp = sqrt(xp * xp + w.z() * w.z() + eps);
    const S n_v = sqrt(w.x() * w.x() + w.y() * w.y() + eps), n_vp = sqrt(xp * xp + w.y() * w.y() + eps);
    const S kh(k.k_h_kg_m), khp(k.k_hp_kg_m), kv(k.k_v_kg_m), kvp(k.k_vp_kg_m);
    Mat3<S> J = Mat3<S>::Zero();
    J(1, 0) = -(kv * w.x() / n_v + kvp * xp / n_vp) * w.y();
    J(1, 1) = -(kv * (n_v + w.y() * w.y() / n_v) + kvp * (n_vp + w.y() * w.y() / n_vp));
    J(2, 0) = -(kh * w.x() / n_h + khp * xp / n_hp) * w.z();
    J(2, 2) = -(kh * (n_h + w.z() * w.z() / n_h) + khp * (n_hp + w.z() * w.z() / n_hp));
    return J;
  }

  /// dF_b / dT (through the thrust itself and the wake, dv_p/dT = 1 / (rho A v_p)).
  template <typename S>
  Vec3<S> d_dT(const Vec3<S>& w, const S& T) const {
    using std::sqrt;
    const S vp = wake(T), eps(1e-30);
    if (!(value_of(vp) > 0.0)) return Vec3<S>(S(1), S(0), S(0));
    const S dvp = S(1) / (S(air_density_kg_m3 * disc_area_m2) * vp);
    const S xp = w.x() + vp;
    const S n_hp = sqrt(xp * xp + w.z() * w.z() + eps), n_vp = sqrt(xp * xp + w.y() * w.y() + eps);
    return Vec3<S>(S(1), -S(k.k_vp_kg_m) * xp / n_vp * w.y() * dvp, -S(k.k_hp_kg_m) * xp / n_hp * w.z() * dvp);
  }
};

}  // namespace aerobat::control
