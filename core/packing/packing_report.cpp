#include "packing/packing_report.hpp"

#include "common/number_format.hpp"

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

Container specimenContainer(const PackingResult& result, const Container& container) {
  if (!result.column.taller_than_container) return container;
  return container.withHeight(result.column.height);
}

PackingReport makePackingReport(const PackingResult& result, const Container& container,
                                double target_porosity, const PackingOptions& options) {
  PackingReport r;
  const Container occupied = specimenContainer(result, container);
  r.container_height = container.extent().z();
  r.specimen_height = occupied.extent().z();
  r.target_porosity = target_porosity;
  r.arrangement = options.arrangement;
  r.fill = options.fill;
  r.seed = options.seed;
  r.intervals = result.intervals;
  r.measures = measurePacking(result.particles, occupied);
  r.unplaced_reasons = result.unplaced_reasons;
  r.placed_by_overlap_rule = result.placed_by_overlap_rule;
  r.placed_by_finer_fallback = result.placed_by_finer_fallback;
  r.placed_in_constriction = result.placed_in_constriction;
  r.densification = result.densification;
  for (const IntervalPlacement& p : result.intervals) {
    r.placed += p.placed;
    r.asked += p.asked;
  }
  if (result.column.taller_than_container) {
    const std::string packed_at =
        "the specimen is packed at porosity " + formatShort(r.measures.porosity) + ", " +
        formatShort(r.specimen_height * 1e3) + " mm tall in a " +
        formatShort(r.container_height * 1e3) + " mm container (the piston starts at its top)";
    // Only a densified column that jammed shows what the arrangement cannot reach; one
    // left as grown says nothing of it (densified, the same list may reach the target).
    std::string why;
    if (result.densification.jammed) {
      why = "the " + std::string(arrangementName(options.arrangement)) +
            " arrangement of this grading cannot reach porosity " + formatShort(target_porosity) +
            " without overlaps (densified, its frictionless grains jammed first)";
    } else if (result.cancelled) {
      why = "the packing was cancelled before its column was pressed to the container height";
    } else {
      why =
          "the column grew taller than the container and was not densified (specimen.densify "
          "is false), so it is looser than porosity " +
          formatShort(target_porosity);
    }
    r.warnings.push_back(why + ": " + packed_at);
  }
  if (r.placed < r.asked && !result.cancelled) {
    r.warnings.push_back("only " + std::to_string(r.placed) + " of " + std::to_string(r.asked) +
                         " particles were placed; the specimen lacks part of its grading");
  }
  return r;
}

}  // namespace soilfabric
