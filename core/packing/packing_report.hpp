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
  PackingMeasures measures;
  std::vector<std::string> unplaced_reasons;
  std::int64_t placed = 0;  ///< Particles placed (-).
  std::int64_t asked = 0;   ///< Particles in the list (-).
  /// Placed over asked, by count and by mass (0..1).
  double placedFractionNumber() const;
  double placedFractionMass() const;
};

/// Gathers the report of `result` packed in `container` with `options`.
PackingReport makePackingReport(const PackingResult& result, const Container& container,
                                const PackingOptions& options);

}  // namespace soilfabric
