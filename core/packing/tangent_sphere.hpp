#pragma once
/// \file
/// Centres of a sphere tangent to three obstacles, each a sphere (touched from outside)
/// or a plane wall (touched from its inner side). Three spheres is trilateration; with
/// walls the packing can lay spheres against the container instead of leaving a loose
/// layer there.

#include <array>

#include "common/vec3.hpp"

namespace soilfabric {

/// A sphere (centre, radius) or a plane wall (a point on it, unit inward normal).
struct Obstacle {
  enum class Kind { Sphere, Plane };
  Kind kind = Kind::Sphere;
  Vec3 point = Vec3::Zero();    ///< Sphere centre or a point of the plane (m).
  double radius = 0.0;          ///< Sphere radius (m); unused for planes.
  Vec3 normal = Vec3::UnitZ();  ///< Plane normal pointing into the container (-).

  static Obstacle sphere(const Vec3& centre, double r) {
    return {Kind::Sphere, centre, r, Vec3::UnitZ()};
  }
  static Obstacle plane(const Vec3& point, const Vec3& inward) {
    return {Kind::Plane, point, 0.0, inward};
  }
};

/// Centres of a sphere of radius `r` (m) touching all three obstacles. Returns how many
/// were found (0 or 2; a double root counts twice) and writes them to `out`. At least
/// one obstacle must be a sphere; three parallel or otherwise degenerate constraints give 0.
int tangentCentres(const std::array<Obstacle, 3>& obstacles, double r, std::array<Vec3, 2>& out);

}  // namespace soilfabric
