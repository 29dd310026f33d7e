#pragma once
/// \file
/// Densifying a grown column to the container height (complete fill, docs/packing.md).
/// Sequential placement of a narrow grading stops at porosities of about 0.40-0.46, above
/// the 0.35 the scene asks for, so the grown column is taller than the container. A short
/// DEM relaxation closes the gap: frictionless spheres between the container's side walls
/// and base are pressed by a top wall, a free piston under a small load, and settled with
/// it by FIRE (dem/equilibrium.hpp) until they carry that load in static equilibrium or
/// the piston reaches the container height. Then the load is released, by the same
/// minimisation, until the grains rest touching with a millionth of the elastic energy
/// they held pressed. The relaxation's grains lighter than the mean-diameter grain are
/// given its mass (only the end state counts). Frictionless spheres slide past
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
  /// Jammed columns: the unbalanced force ratio reached under the piston's load before it
  /// was released (-), below 0.01 unless the push hit its step limit (docs/packing.md);
  /// 0 when not jammed.
  double unbalanced_force = 0.0;
  /// The elastic energy left after the release over that at the end of the push (-):
  /// at most 1e-6 unless the release hit its step limit; 0 when nothing pressed.
  double released_energy = 0.0;
  bool cancelled = false;
};

struct DensificationControl {
  /// Called now and then with the fraction of the height difference closed (0..1).
  std::function<void(double fraction)> progress;
  /// Called at the same moments with the particles as they are, for live views.
  std::function<void(const ParticleSet& now)> live;
  const std::atomic<bool>* cancel = nullptr;  ///< Checked every 50 steps.
};

/// Pushes the specimen `ps` (centred on the origin, inside the side walls of `container`,
/// possibly taller) down to the container height and centres it on z = 0.
/// Positions change; velocities are left at zero. Throws Error if the relaxation's
/// engine guard stops it (not seen on the presets). Does nothing for a specimen that
/// already fits. Works for box and cylinder containers alike.
ColumnDensification densifyColumn(ParticleSet& ps, const Container& container,
                                  const DensificationControl& control = {});

}  // namespace soilfabric
