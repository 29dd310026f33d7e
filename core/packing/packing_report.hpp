#pragma once
/// \file
/// The figures of a packing that `pack` prints and stores in the specimen file.

#include <cstdint>
#include <string>
#include <vector>

#include "packing/packing_measures.hpp"
#include "packing/sequential_packing.hpp"

namespace soilfabric {

struct PackingReport {
  Arrangement arrangement = Arrangement::LayerWise;
  PackingFill fill = PackingFill::Complete;
  std::uint64_t seed = 1;
  std::vector<IntervalPlacement> intervals;  ///< Asked versus placed, coarsest first.
  PackingMeasures measures;           ///< Over the specimen: the container, or the taller column.
  double container_height = 0.0;      ///< Height of the container (m).
  double specimen_height = 0.0;       ///< Height of the packed specimen (m); above the container
                                      ///< height when the arrangement cannot reach the porosity.
  double target_porosity = 0.0;       ///< Porosity the particle list was made for (-).
  std::vector<std::string> warnings;  ///< Why a target was missed, in words.
  std::vector<std::string> unplaced_reasons;
  std::int64_t placed = 0;                    ///< Particles placed (-).
  std::int64_t asked = 0;                     ///< Particles in the list (-).
  std::int64_t placed_by_overlap_rule = 0;    ///< See PackingResult.
  std::int64_t placed_by_finer_fallback = 0;  ///< See PackingResult.
  std::int64_t placed_in_constriction = 0;    ///< See PackingResult.
  ColumnDensification densification;          ///< See PackingResult.
  /// Placed over asked, by count and by mass (0..1).
  double placedFractionNumber() const;
  double placedFractionMass() const;
};

/// The container the packed specimen occupies: `container`, made taller when the packing
/// did not fit its height.
Container specimenContainer(const PackingResult& result, const Container& container);

/// Gathers the report of `result` packed for `container` at `target_porosity`.
PackingReport makePackingReport(const PackingResult& result, const Container& container,
                                double target_porosity, const PackingOptions& options);

}  // namespace soilfabric
