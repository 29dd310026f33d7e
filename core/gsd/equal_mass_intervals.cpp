#include "gsd/equal_mass_intervals.hpp"

#include <cmath>
#include <string>

#include "common/error.hpp"

namespace soilfabric {

std::vector<SizeInterval> splitEqualMass(const GradingCurve& curve, int count) {
  if (count < 1 || count > 1000) {
    throw InputError::field("gsd.intervals", std::to_string(count),
                            "must be an integer in 1..1000");
  }
  std::vector<SizeInterval> intervals(static_cast<std::size_t>(count));
  for (int i = 0; i < count; ++i) {
    // Percent levels from the fraction index, not by repeated subtraction, so the bounds
    // of neighbouring intervals are bit-identical.
    const double upper_percent = 100.0 * (1.0 - static_cast<double>(i) / count);
    const double lower_percent = 100.0 * (1.0 - static_cast<double>(i + 1) / count);
    SizeInterval& s = intervals[static_cast<std::size_t>(i)];
    s.index = i;
    s.d_end = curve.diameterAt(upper_percent);
    s.d_begin = curve.diameterAt(lower_percent);
    s.d = std::sqrt(s.d_begin * s.d_end);
    s.mass_fraction = 1.0 / count;
  }
  return intervals;
}

}  // namespace soilfabric
