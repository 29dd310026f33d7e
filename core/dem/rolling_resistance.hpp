#pragma once
/// \file
/// Rolling resistance of the method (section 3): a rolling spring driven by the relative
/// rotation of the two bodies, stiffness Kr = beta Kt, moment capped at eta mu |Fn| R_eff.

#include <cmath>

#include "common/vec3.hpp"

namespace soilfabric::dem {

/// Moment on the first body (N m) of a contact with unit normal `n` (from the second body
/// to the first), relative angular velocity `omega_rel` = w_first - w_second (rad/s),
/// effective radius `r_eff` = r1 r2 / (r1 + r2) (m; the particle radius for a wall), normal
/// force `fn` (N). `rolling` is the rolling spring (m), updated in place: it grows by
/// r_eff (omega_rel x n) dt, stays in the tangent plane, and is cut back when its force
/// kr |rolling| would exceed eta mu |fn|. The second body gets the opposite moment.
[[gnu::always_inline]] inline Vec3 rollingMoment(const Vec3& n, const Vec3& omega_rel, double r_eff,
                                                 double fn, double kr, double eta_mu, double dt,
                                                 Vec3& rolling) {
  // Squared lengths: a contact that rolls within its cap, the common case, needs no
  // square root beyond the rotation back into the tangent plane.
  const double length2 = rolling.squaredNorm();
  rolling -= rolling.dot(n) * n;
  const double projected2 = rolling.squaredNorm();
  if (projected2 > 0.0) rolling *= std::sqrt(length2 / projected2);
  rolling += r_eff * omega_rel.cross(n) * dt;
  const double cap = eta_mu * std::abs(fn);
  const double force2 = kr * kr * rolling.squaredNorm();
  if (force2 > cap * cap) rolling *= cap / std::sqrt(force2);
  // n x rolling is along the tangential part of omega_rel: the moment opposes it.
  return -kr * r_eff * n.cross(rolling);
}

}  // namespace soilfabric::dem
