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

/// Index of the base (the fixed -z plane) and of the top (+z plane, the piston) among the
/// `wall_count` walls made by the functions above (6 for a box, 3 for a cylinder).
constexpr std::size_t baseWallIndex(std::size_t wall_count) { return wall_count - 2; }
constexpr std::size_t topWallIndex(std::size_t wall_count) { return wall_count - 1; }

}  // namespace soilfabric::dem
