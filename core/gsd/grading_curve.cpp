#include "gsd/grading_curve.hpp"

#include <cmath>

#include "common/error.hpp"
#include "common/number_format.hpp"

namespace soilfabric {

const char* gradingClassName(GradingClass c) {
  return c == GradingClass::NarrowGraded ? "NG" : "WG";
}

namespace {
std::string describePoint(const GradingPoint& p) {
  return "[" + formatShort(p.diameter * 1e3) + " mm, " + formatShort(p.percent_passing) + " %]";
}
}  // namespace

GradingCurve::GradingCurve(std::vector<GradingPoint> points, std::string field)
    : points_(std::move(points)) {
  if (points_.size() < 2) {
    throw InputError::field(field, std::to_string(points_.size()) + " points",
                            "a grading curve needs at least 2 points (diameter, percent)");
  }
  for (std::size_t i = 0; i < points_.size(); ++i) {
    const GradingPoint& p = points_[i];
    const std::string where = field + "[" + std::to_string(i) + "]";
    if (!std::isfinite(p.diameter) || p.diameter <= 0.0) {
      throw InputError::field(where, describePoint(p), "diameter must be > 0 mm");
    }
    if (!std::isfinite(p.percent_passing) || p.percent_passing < 0.0 || p.percent_passing > 100.0) {
      throw InputError::field(where, describePoint(p), "percent passing must be in 0..100");
    }
    if (i == 0) continue;
    const GradingPoint& prev = points_[i - 1];
    if (p.diameter <= prev.diameter) {
      throw InputError::field(
          where, describePoint(p),
          "diameters must increase strictly (previous point " + describePoint(prev) + ")");
    }
    if (p.percent_passing < prev.percent_passing) {
      throw InputError::field(where, describePoint(p),
                              "percent passing must not decrease with diameter (previous "
                              "point " +
                                  describePoint(prev) + "): the curve is not monotonic");
    }
  }
  if (points_.back().percent_passing != 100.0) {
    throw InputError::field(field + "[" + std::to_string(points_.size() - 1) + "]",
                            describePoint(points_.back()),
                            "the last point must reach 100 % passing");
  }
  if (points_.front().percent_passing == 100.0) {
    throw InputError::field(field + "[0]", describePoint(points_.front()),
                            "the first point must be below 100 % passing");
  }
}

double GradingCurve::maxDiameter() const {
  // The curve may stay at 100 % for its last points; grains stop at the first 100 %.
  return diameterAt(100.0);
}

double GradingCurve::percentPassing(double d) const {
  if (d <= points_.front().diameter) {
    return d < points_.front().diameter ? 0.0 : points_.front().percent_passing;
  }
  for (std::size_t i = 1; i < points_.size(); ++i) {
    const GradingPoint& a = points_[i - 1];
    const GradingPoint& b = points_[i];
    if (d <= b.diameter) {
      const double t = std::log(d / a.diameter) / std::log(b.diameter / a.diameter);
      return a.percent_passing + t * (b.percent_passing - a.percent_passing);
    }
  }
  return 100.0;
}

double GradingCurve::diameterAt(double percent) const {
  if (percent <= points_.front().percent_passing) return points_.front().diameter;
  for (std::size_t i = 1; i < points_.size(); ++i) {
    const GradingPoint& a = points_[i - 1];
    const GradingPoint& b = points_[i];
    if (percent <= b.percent_passing) {
      // a < percent <= b, so b.percent_passing > a.percent_passing: no division by zero.
      const double t = (percent - a.percent_passing) / (b.percent_passing - a.percent_passing);
      return a.diameter * std::pow(b.diameter / a.diameter, t);
    }
  }
  return points_.back().diameter;
}

double GradingCurve::coarsestDiameterAt(double percent) const {
  for (const Gap& g : gaps()) {
    if (g.percent == percent) return g.d_hi;
  }
  return diameterAt(percent);
}

std::vector<GradingCurve::Gap> GradingCurve::gaps() const {
  std::vector<Gap> out;
  for (std::size_t i = 1; i < points_.size(); ++i) {
    const GradingPoint& a = points_[i - 1];
    const GradingPoint& b = points_[i];
    if (a.percent_passing != b.percent_passing || !(a.percent_passing > 0.0) ||
        !(a.percent_passing < 100.0))
      continue;
    // Consecutive flat segments make one gap.
    if (!out.empty() && out.back().d_hi == a.diameter && out.back().percent == a.percent_passing) {
      out.back().d_hi = b.diameter;
    } else {
      out.push_back({a.diameter, b.diameter, a.percent_passing});
    }
  }
  return out;
}

GradingClass GradingCurve::gradingClass() const {
  // A curve built for Cu = 3 exactly must not fall to NG through rounding in D60/D10.
  constexpr double kBoundary = 3.0 * (1.0 - 1e-9);
  return uniformity() < kBoundary ? GradingClass::NarrowGraded : GradingClass::WideGraded;
}

}  // namespace soilfabric
