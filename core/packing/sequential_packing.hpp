#pragma once
/// \file
/// Sequential packing by trilateration (method.md, section 2): a particle list becomes a
/// specimen, each new sphere touching three placed ones, grown from a seed tetrahedron at
/// the container centre. Two rule sets: "original" (the published front, faithfully) and
/// "complete" (a front that keeps going until the list is placed); see docs/packing.md.

#include <atomic>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "geometry/container.hpp"
#include "gsd/particle_list.hpp"
#include "model/particle_set.hpp"
#include "packing/column_densification.hpp"
#include "packing/specimen_fit.hpp"
#include "scene/scene.hpp"

namespace soilfabric {

/// How to pack.
struct PackingOptions {
  Arrangement arrangement = Arrangement::LayerWise;
  PackingFill fill = PackingFill::Complete;
  std::uint64_t seed = 1;           ///< Orientation of the seed tetrahedron.
  double overlap_tolerance = 1e-9;  ///< Allowed overlap as a fraction of the smaller radius (-).
  /// Called now and then with the fraction of the list placed (0..1) and the count placed.
  std::function<void(double fraction, std::int64_t placed)> progress;
  /// Called at the same moments with the particles placed so far, for live views (the
  /// complete fill moves them into the container only at the end).
  std::function<void(const ParticleSet& placed)> placed;
  /// Checked every few hundred placements; when it turns true the packing stops.
  const std::atomic<bool>* cancel = nullptr;
  /// Complete fill: densify a column that grew taller than the container down to its
  /// height (column_densification.hpp). Off: keep the column as grown (for checking the
  /// placement rules).
  bool densify = true;
  /// Called during the densification with the fraction of the height difference closed.
  std::function<void(double fraction)> densifying;
};

/// Asked versus placed, per size interval.
struct IntervalPlacement {
  int index = 0;
  double d = 0.0;            ///< Representative diameter (m).
  std::int64_t asked = 0;    ///< Particles in the list (-).
  std::int64_t placed = 0;   ///< Particles placed (-).
  double mass_asked = 0.0;   ///< kg
  double mass_placed = 0.0;  ///< kg
};

/// A packed specimen.
struct PackingResult {
  ParticleSet particles;  ///< In placement order (ids); at rest, grain density set.
  std::vector<IntervalPlacement> intervals;
  bool cancelled = false;
  /// One line per reason particles were left out, e.g. "interval 3 (d 1.2 mm): 40 of 300
  /// not placed: no open face takes a sphere this large without overlap". Empty when all
  /// were placed.
  std::vector<std::string> unplaced_reasons;
  std::int64_t faces_tried = 0;               ///< Face trials made (-), a measure of work.
  std::int64_t placed_by_overlap_rule = 0;    ///< Layer-wise re-placements next to a blocker.
  std::int64_t placed_by_finer_fallback = 0;  ///< Discrete: a finer size on the same face.
  std::int64_t placed_in_constriction = 0;    ///< Discrete: spheres put in a face's gap.
  /// Complete mode: how the grown column was fitted to the container height.
  ColumnFit column;
  /// Complete mode: how a column taller than the container was densified.
  ColumnDensification densification;
};

/// Packs `list` into `container` with grain density `density` (kg/m^3).
/// Throws InputError if the seed tetrahedron of the four largest grains does not fit.
PackingResult packSpecimen(const ParticleList& list, const Container& container, double density,
                           const PackingOptions& options);

}  // namespace soilfabric
