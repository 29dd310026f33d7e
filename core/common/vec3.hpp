#pragma once
/// \file
/// The 3-vector used for positions (m), velocities (m/s) and the like.

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace soilfabric {

/// A point or vector in 3-D space; units given where it is used.
using Vec3 = Eigen::Vector3d;

}  // namespace soilfabric
