#pragma once
/// \file
/// Splitting a grading curve into intervals of equal mass fraction.

#include <string>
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
/// A gap of the curve (a flat stretch) that lies at an interval's boundary belongs to
/// neither neighbour: the coarser interval starts at the gap's coarse end.
std::vector<SizeInterval> splitEqualMass(const GradingCurve& curve, int count);

/// One sentence for each interval that spans a whole gap of `curve` (its grains get a
/// representative diameter that may lie in the gap), naming the interval, the gap and
/// the remedy; empty when every gap falls on an interval boundary.
std::vector<std::string> gapWarnings(const GradingCurve& curve,
                                     const std::vector<SizeInterval>& intervals);

}  // namespace soilfabric
