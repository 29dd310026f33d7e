#include "packing/packing_report.hpp"

namespace soilfabric {

double PackingReport::placedFractionNumber() const {
  return asked > 0 ? static_cast<double>(placed) / static_cast<double>(asked) : 1.0;
}

double PackingReport::placedFractionMass() const {
  double asked_mass = 0.0, placed_mass = 0.0;
  for (const IntervalPlacement& p : intervals) {
    asked_mass += p.mass_asked;
    placed_mass += p.mass_placed;
  }
  return asked_mass > 0.0 ? placed_mass / asked_mass : 1.0;
}

PackingReport makePackingReport(const PackingResult& result, const Container& container,
                                const PackingOptions& options) {
  PackingReport r;
  r.arrangement = options.arrangement;
  r.fill = options.fill;
  r.seed = options.seed;
  r.intervals = result.intervals;
  r.measures = measurePacking(result.particles, container);
  r.unplaced_reasons = result.unplaced_reasons;
  for (const IntervalPlacement& p : result.intervals) {
    r.placed += p.placed;
    r.asked += p.asked;
  }
  return r;
}

}  // namespace soilfabric
