#pragma once
/// \file
/// Splitting a grading curve into intervals of equal mass fraction.

#include <vector>

#include "gsd/grading_curve.hpp"

namespace soilfabric {

/// One size interval of the grading, coarsest first.
struct SizeInterval {
  int index = 0;               ///< 0 is the coarsest interval.
  double d_begin = 0.0;        ///< Lower (finer) bound diameter (m).
  double d_end = 0.0;          ///< Upper (coarser) bound diameter (m).
  double d = 0.0;              ///< Representative diameter sqrt(d_begin * d_end) (m).
  double mass_fraction = 0.0;  ///< Share of the solid mass, 0..1 (-).
};

/// Splits `curve` into `count` intervals of equal mass fraction (1/count each), coarsest
/// first. Interval i spans percent passing [100 (1 - (i+1)/count), 100 (1 - i/count)].
/// Throws InputError naming "gsd.intervals" if `count` is not in 1..1000.
std::vector<SizeInterval> splitEqualMass(const GradingCurve& curve, int count);

}  // namespace soilfabric
