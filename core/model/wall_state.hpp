#pragma once
/// \file
/// A wall (plane or cylinder) as stored in result files and drawn: where it is and what it
/// carries.

#include "common/vec3.hpp"

namespace soilfabric {

struct WallState {
  Vec3 point = Vec3::Zero();     ///< A point of the plane (m).
  Vec3 normal = Vec3::UnitZ();   ///< Unit normal towards the particles (-).
  Vec3 velocity = Vec3::Zero();  ///< Wall velocity (m/s).
  double load = 0.0;             ///< Normal load of the particles on it (N), > 0 pressing.
  double area = 0.0;             ///< Loaded area (m^2) when known (oedometer), else 0.
  /// 0: the plane through `point` with `normal`; > 0: the inside of a cylinder of this
  /// radius (m) whose axis passes through `point` along `normal`.
  double radius = 0.0;
  bool operator==(const WallState&) const = default;

  /// The point of the wall nearest to `x` (m): where a grain centred at x touches it.
  Vec3 nearestPoint(const Vec3& x) const {
    const Vec3 d = x - point;
    const double along = d.dot(normal);
    if (radius <= 0.0) return x - along * normal;
    const Vec3 radial = d - along * normal;
    const double rho = radial.norm();
    const Vec3 out = rho > 0.0 ? Vec3(radial / rho) : Vec3(normal.unitOrthogonal());
    return point + along * normal + radius * out;
  }
};

}  // namespace soilfabric
