#pragma once
/// \file
/// Densifying a grown column to the container height (complete fill, docs/packing.md).
/// Sequential placement of a narrow grading stops at porosities of about 0.40-0.46, above
/// the 0.35 the scene asks for, so the grown column is taller than the container. A short
/// DEM relaxation closes the gap: frictionless, strongly damped spheres between the
/// container's side walls and base are pushed by a top wall down to the container height
/// (or until they jam), then the load is released and the grains come to rest touching,
/// with overlaps far below those of the loaded specimen. Frictionless spheres slide past
/// each other into the densest state the grading allows while moving only locally, so
/// the arrangement (layered or mixed) survives; the measures in the report say how much.

#include <atomic>
#include <cstdint>
#include <functional>

#include "geometry/container.hpp"
#include "model/particle_set.hpp"

namespace soilfabric {

/// How a column was densified.
struct ColumnDensification {
  bool applied = false;        ///< false: the column already fitted.
  double height_before = 0.0;  ///< Specimen height before, grain bottoms to tops (m).
  double height_after = 0.0;   ///< Specimen height after (m).
  bool jammed = false;         ///< The grains jammed above the container height.
  std::int64_t steps = 0;      ///< DEM steps run (-).
  /// Jammed columns: the unbalanced force ratio reached at the jammed height before the
  /// load was released (-), the grains settled towards static equilibrium there
  /// (docs/packing.md); 0 when not jammed.
  double unbalanced_force = 0.0;
  bool cancelled = false;
};

struct DensificationControl {
  /// Called now and then with the fraction of the height difference closed (0..1).
  std::function<void(double fraction)> progress;
  /// Called at the same moments with the particles as they are, for live views.
  std::function<void(const ParticleSet& now)> live;
  const std::atomic<bool>* cancel = nullptr;  ///< Checked every few hundred steps.
  /// The top wall's servo gain (-), in (0, 1] (dem::WallServo): 0.2 creeps slowly into a
  /// well-connected specimen; higher pushes faster and leaves fewer contacts.
  double servo_gain = 0.2;
};

/// Pushes the specimen `ps` (centred on the origin, inside the side walls of `container`,
/// possibly taller) down to the container height and centres it on z = 0.
/// Positions change; velocities are left at zero. Does nothing for a specimen that
/// already fits. Works for box and cylinder containers alike.
ColumnDensification densifyColumn(ParticleSet& ps, const Container& container,
                                  const DensificationControl& control = {});

}  // namespace soilfabric
