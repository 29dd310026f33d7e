#include "gsd/equal_mass_intervals.hpp"

#include <cmath>
#include <string>

#include "common/error.hpp"
#include "common/number_format.hpp"

namespace soilfabric {

namespace {

// A level within rounding of a gap's percent passing (100 (1 - 7/10) is 30.000000000000004)
// is taken as that percent, so the gap falls on the boundary it was meant for.
double onGapLevel(double percent, const std::vector<GradingCurve::Gap>& gaps) {
  for (const GradingCurve::Gap& g : gaps) {
    if (std::abs(percent - g.percent) <= 1e-9) return g.percent;
  }
  return percent;
}

}  // namespace

std::vector<SizeInterval> splitEqualMass(const GradingCurve& curve, int count) {
  if (count < 1 || count > 1000) {
    throw InputError::field("gsd.intervals", std::to_string(count),
                            "must be an integer in 1..1000");
  }
  std::vector<SizeInterval> intervals(static_cast<std::size_t>(count));
  const std::vector<GradingCurve::Gap> gaps = curve.gaps();
  for (int i = 0; i < count; ++i) {
    // Percent levels from the fraction index, not by repeated subtraction, so the bounds
    // of neighbouring intervals are bit-identical.
    const double upper_percent = onGapLevel(100.0 * (1.0 - static_cast<double>(i) / count), gaps);
    const double lower_percent =
        onGapLevel(100.0 * (1.0 - static_cast<double>(i + 1) / count), gaps);
    SizeInterval& s = intervals[static_cast<std::size_t>(i)];
    s.index = i;
    // The interval's mass passes between the two levels: above a gap at its lower level
    // it starts at the gap's coarse end, below one at its upper level it ends at the
    // fine end, so the gap belongs to neither and d is a size the soil has.
    s.d_end = curve.diameterAt(upper_percent);
    s.d_begin = curve.coarsestDiameterAt(lower_percent);
    s.d = std::sqrt(s.d_begin * s.d_end);
    s.mass_fraction = 1.0 / count;
  }
  return intervals;
}

std::vector<std::string> gapWarnings(const GradingCurve& curve,
                                     const std::vector<SizeInterval>& intervals) {
  std::vector<std::string> out;
  for (const GradingCurve::Gap& g : curve.gaps()) {
    for (const SizeInterval& s : intervals) {
      if (!(s.d_begin <= g.d_lo && g.d_hi <= s.d_end)) continue;
      out.push_back("interval " + std::to_string(s.index) + " (d " + formatShort(s.d_begin * 1e3) +
                    " - " + formatShort(s.d_end * 1e3) + " mm) spans the gap in the grading from " +
                    formatShort(g.d_lo * 1e3) + " to " + formatShort(g.d_hi * 1e3) + " mm (" +
                    formatShort(g.percent) +
                    " % passing): its grains get d = " + formatShort(s.d * 1e3) +
                    " mm whether or not the soil has that size; choose gsd.intervals so that " +
                    formatShort(g.percent) +
                    " % falls on an interval boundary (a multiple of 100 / intervals %)");
    }
  }
  return out;
}

}  // namespace soilfabric
