#pragma once
/// \file
/// The first stage of the method in one call: grading curve, its characteristic sizes,
/// the equal-mass intervals and the particle list of the specimen.

#include <string>
#include <vector>

#include "gsd/grading_curve.hpp"
#include "gsd/particle_list.hpp"
#include "scene/scene.hpp"

namespace soilfabric {

/// Everything `soilfabric-cli gsd` reports.
struct GsdReport {
  GradingCurve curve;
  double d10 = 0, d30 = 0, d60 = 0;  ///< Characteristic diameters (m).
  double cu = 0;                     ///< Coefficient of uniformity D60/D10 (-).
  double cc = 0;                     ///< Coefficient of curvature D30^2/(D10 D60) (-).
  GradingClass grading_class = GradingClass::NarrowGraded;
  ParticleList list;
  /// Intervals spanning a gap of the curve, one sentence each (gapWarnings).
  std::vector<std::string> warnings;
};

/// Runs stage 1 for `gsd` in `specimen`. Throws InputError on invalid input.
GsdReport makeGsdReport(const GsdSection& gsd, const SpecimenSection& specimen);

/// Rebuilds a report from stored parts (curve and counts), recomputing the derived sizes.
GsdReport makeGsdReport(GradingCurve curve, ParticleList list);

}  // namespace soilfabric
