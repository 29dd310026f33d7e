#pragma once
/// \file
/// Where a sphere touches a wall (plane or cylinder inside): the overlap and the contact
/// normal, for the force loop and for anyone who needs the same geometry.

#include <cmath>

#include "dem/simulation.hpp"

namespace soilfabric::dem {

/// A sphere against a wall.
struct WallTouch {
  double overlap = 0.0;  ///< r minus the centre's distance to the surface (m); <= 0: apart.
  Vec3 normal =
      Vec3::UnitZ();  ///< Unit normal from the wall towards the sphere (-), when touching.
};

/// The sphere of centre `x` and radius `r` (m) against `wall`. For a cylinder, a sphere
/// whose centre lies on the axis has no contact direction and counts as apart (it can only
/// touch when r >= radius, a sphere wider than the cell).
[[gnu::always_inline]] inline WallTouch touchWall(const Wall& wall, const Vec3& x, double r) {
  const Vec3 d = x - wall.point;
  if (!wall.cylinder()) return {r - d.dot(wall.normal), wall.normal};
  const Vec3 radial = d - d.dot(wall.normal) * wall.normal;
  const double rho2 = radial.squaredNorm();
  const double clear = wall.radius - r;  // centres nearer the axis than this are apart
  if (clear > 0.0 && rho2 < clear * clear) return {-1.0, wall.normal};  // no square root
  const double rho = std::sqrt(rho2);
  if (!(rho > 0.0)) return {-1.0, wall.normal};
  return {r + rho - wall.radius, -radial / rho};
}

/// The gap between the sphere (x, r) and `wall` (m), < 0 when they overlap.
inline double wallGap(const Wall& wall, const Vec3& x, double r) {
  const Vec3 d = x - wall.point;
  if (!wall.cylinder()) return d.dot(wall.normal) - r;
  return wall.radius - (d - d.dot(wall.normal) * wall.normal).norm() - r;
}

/// How far `wall` has moved towards or away from its particles since it was at `from` (m):
/// along the normal for a plane, across the axis for a cylinder.
inline double wallShift(const Wall& wall, const Vec3& from) {
  const Vec3 d = wall.point - from;
  const double along = d.dot(wall.normal);
  return wall.cylinder() ? (d - along * wall.normal).norm() : std::abs(along);
}

}  // namespace soilfabric::dem
