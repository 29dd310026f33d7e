#include "gsd/gsd_report.hpp"

#include "gsd/equal_mass_intervals.hpp"

namespace soilfabric {

GsdReport makeGsdReport(GradingCurve curve, ParticleList list) {
  GsdReport r{std::move(curve), 0, 0, 0, 0, 0, GradingClass::NarrowGraded, std::move(list), {}};
  r.d10 = r.curve.d10();
  r.d30 = r.curve.d30();
  r.d60 = r.curve.d60();
  r.cu = r.curve.uniformity();
  r.cc = r.curve.curvature();
  r.grading_class = r.curve.gradingClass();
  std::vector<SizeInterval> intervals;
  for (const IntervalCount& c : r.list.intervals) intervals.push_back(c.interval);
  r.warnings = gapWarnings(r.curve, intervals);
  return r;
}

GsdReport makeGsdReport(const GsdSection& gsd, const SpecimenSection& specimen) {
  GradingCurve curve(gsd.points);
  const std::vector<SizeInterval> intervals = splitEqualMass(curve, gsd.intervals);
  ParticleList list =
      buildParticleList(intervals, specimen.container, {specimen.porosity, specimen.density});
  return makeGsdReport(std::move(curve), std::move(list));
}

}  // namespace soilfabric
