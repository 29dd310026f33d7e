#pragma once
/// \file
/// Fitting a packing grown in a tall column to the container: complete packing grows the
/// specimen between the container's real side walls with no top or bottom, then stretches
/// it along z to the container height (or, when the arrangement cannot reach the target
/// porosity, keeps it taller than the container and says so).

#include "geometry/container.hpp"
#include "model/particle_set.hpp"

namespace soilfabric {

struct ColumnFit {
  double grown_height = 0.0;  ///< Height of the grown specimen, grain tops to bottoms (m).
  double height = 0.0;        ///< Height of the specimen after fitting (m).
  double stretch = 1.0;       ///< Factor applied to z spacings (>= 1; 1 when taller) (-).
  bool taller_than_container = false;
};

/// Centres the grown specimen on z = 0 and, if it is shorter than `container`, stretches
/// the z coordinates about the centre so the grains span the full height. A stretch never
/// shortens a distance, so no overlap is created.
ColumnFit fitColumnToContainer(ParticleSet& particles, const Container& container);

}  // namespace soilfabric
