#pragma once
/// \file
/// The rigid walls of a container as DEM walls: the oedometer cell. Box cells have six
/// planes (-x, +x, -y, +y, base, top), cylinder cells a curved side and two planes (side,
/// base, top); in both the base and the top (the piston) come last.

#include <vector>

#include "dem/simulation.hpp"
#include "geometry/container.hpp"

namespace soilfabric::dem {

/// The walls of `container` (centred on the origin, z up), normals inward, in the order
/// above.
std::vector<Wall> containerWalls(const Container& container);

/// The six walls of the box from `lo` to `hi` (m), in the same order.
std::vector<Wall> boxWalls(const Vec3& lo, const Vec3& hi);

/// The walls of an upright cylinder of `radius` (m) about the z axis, base at z = `bottom`
/// and top at z = `top` (m): side, base, top.
std::vector<Wall> cylinderWalls(double radius, double bottom, double top);

/// The rigid cell of a specimen (m): the container's walls, moved out where a grain pokes
/// through (the packing allows a small tolerance), the top (hi.z) on the highest grain.
/// A box cell spans lo to hi; a cylinder cell (radius > 0) is upright about the z axis,
/// from lo.z to hi.z, with lo, hi = -+radius in x and y.
struct CellBounds {
  Vec3 lo = Vec3::Zero();
  Vec3 hi = Vec3::Zero();
  double radius = 0.0;  ///< 0: a box; > 0: the cylinder's inner radius (m).
  /// Cross-section normal to z (m^2): the area of the base and the top.
  double area() const;
};
CellBounds cellBounds(const ParticleSet& specimen, const Container& container);

/// The walls of `cell`, in the order above.
std::vector<Wall> cellWalls(const CellBounds& cell);

/// Index of the base (the fixed -z plane) and of the top (+z plane, the piston) among the
/// `wall_count` walls made by the functions above (6 for a box, 3 for a cylinder).
constexpr std::size_t baseWallIndex(std::size_t wall_count) { return wall_count - 2; }
constexpr std::size_t topWallIndex(std::size_t wall_count) { return wall_count - 1; }

}  // namespace soilfabric::dem
