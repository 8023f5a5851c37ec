// The look-up rules' passage to and from second-order Taylor arithmetic in time (math/taylor.h): the
// request's vectors with their two derivatives as Taylor2 numbers, and the solution's Taylor2 attitude and
// thrust back into a LookupResult. Private to src/control (lookup.cc, optimal_lookup.cc): one home for
// both.
#pragma once

#include "aerobat/control/lookup.h"
#include "aerobat/math/so3.h"
#include "aerobat/math/taylor.h"

namespace aerobat::control::detail {

/// A vector and its first two time derivatives as one Taylor2 vector.
inline Vec3<math::Taylor2> taylor(const Taylor3& t) {
  return Vec3<math::Taylor2>(math::Taylor2(t.value.x(), t.d1.x(), t.d2.x()), math::Taylor2(t.value.y(), t.d1.y(), t.d2.y()),
                             math::Taylor2(t.value.z(), t.d1.z(), t.d2.z()));
}

/// Fills the result's R_d, T_d and their derivatives, and w_d, w_d', from the Taylor2 solution:
/// hat(w_d) = R_d^T R_d', and its derivative R_d'^T R_d' + R_d^T R_d'' (both skew).
inline void unpack(const Mat3<math::Taylor2>& R, const math::Taylor2& T, LookupResult& out) {
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      out.R_d(i, j) = R(i, j).v;
      out.R_d_dot(i, j) = R(i, j).d1;
      out.R_d_ddot(i, j) = R(i, j).d2;
    }
  }
  out.T_d = T.v;
  out.T_d_dot = T.d1;
  out.T_d_ddot = T.d2;
  out.w_d_B = math::vee<double>(out.R_d.transpose() * out.R_d_dot);
  out.w_d_dot_B = math::vee<double>(out.R_d_dot.transpose() * out.R_d_dot + out.R_d.transpose() * out.R_d_ddot);
}

}  // namespace aerobat::control::detail
