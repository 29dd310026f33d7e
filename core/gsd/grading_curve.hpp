#pragma once
/// \file
/// A grain size distribution (grading curve): percent passing by mass against diameter,
/// interpolated linearly in log(diameter) between the given points.

#include <string>
#include <vector>

namespace soilfabric {

/// One sieve reading: grains finer than `diameter` (m) make `percent_passing` (0..100 %)
/// of the dry mass.
struct GradingPoint {
  double diameter = 0.0;
  double percent_passing = 0.0;
  bool operator==(const GradingPoint&) const = default;
};

/// Narrow-graded (Cu < 3) or wide-graded (Cu >= 3), the split the method uses.
enum class GradingClass { NarrowGraded, WideGraded };

/// "NG" or "WG".
const char* gradingClassName(GradingClass c);

/// A validated grading curve.
///
/// Diameters must be strictly increasing and > 0; percent passing must lie in 0..100,
/// must never decrease (a flat stretch is a gap in the grading) and must reach 100 at the
/// last point. If the first point is above 0 %, the finer mass below it is represented by
/// grains of the smallest given diameter (see docs/gsd.md).
class GradingCurve {
 public:
  /// Throws InputError naming `field` (e.g. "gsd.points_mm_percent") and the offending
  /// point if the points break a rule above. Diameters in messages are shown in mm.
  explicit GradingCurve(std::vector<GradingPoint> points,
                        std::string field = "gsd.points_mm_percent");

  const std::vector<GradingPoint>& points() const { return points_; }
  /// Smallest and largest diameter on the curve (m).
  double minDiameter() const { return points_.front().diameter; }
  double maxDiameter() const;

  /// Percent passing (0..100) at diameter `d` (m); 0 below the curve, 100 above it.
  double percentPassing(double d) const;
  /// The smallest diameter (m) at which `percent` (0..100) passes. Below the first
  /// point's percentage, returns the smallest diameter.
  double diameterAt(double percent) const;

  /// The coarsest diameter (m) at which `percent` passes: the coarse end of a gap at
  /// that level (its grains start there), else diameterAt(percent).
  double coarsestDiameterAt(double percent) const;

  /// A flat stretch strictly between 0 and 100 % passing: no grains between d_lo and
  /// d_hi (m).
  struct Gap {
    double d_lo = 0.0, d_hi = 0.0;  ///< Ends of the stretch (m).
    double percent = 0.0;           ///< Percent passing along it (%).
  };
  /// The curve's gaps, finest first.
  std::vector<Gap> gaps() const;

  /// D10, D30, D60 (m): diameters at 10, 30 and 60 % passing.
  double d10() const { return diameterAt(10.0); }
  double d30() const { return diameterAt(30.0); }
  double d60() const { return diameterAt(60.0); }
  /// Coefficient of uniformity Cu = D60/D10 (-).
  double uniformity() const { return d60() / d10(); }
  /// Coefficient of curvature Cc = D30^2/(D10 D60) (-).
  double curvature() const { return d30() * d30() / (d10() * d60()); }
  /// NG when Cu < 3, WG otherwise (Cu within 1e-9 relative of 3 counts as 3).
  GradingClass gradingClass() const;

 private:
  std::vector<GradingPoint> points_;
};

}  // namespace soilfabric
