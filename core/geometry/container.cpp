#include "geometry/container.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "common/error.hpp"
#include "common/number_format.hpp"

namespace soilfabric {

namespace {
void requirePositive(double value, const char* field) {
  if (!(value > 0.0) || !std::isfinite(value)) {
    throw InputError::field(field, formatShort(value), "must be a finite length > 0 m");
  }
}
}  // namespace

Container Container::box(const Vec3& size) {
  for (int axis = 0; axis < 3; ++axis) {
    static const char* kFields[] = {"specimen.container.box[0]", "specimen.container.box[1]",
                                    "specimen.container.box[2]"};
    requirePositive(size[axis], kFields[axis]);
  }
  return Container(Shape::Box, size);
}

Container Container::cylinder(double diameter, double height) {
  requirePositive(diameter, "specimen.container.cylinder.diameter");
  requirePositive(height, "specimen.container.cylinder.height");
  return Container(Shape::Cylinder, Vec3(diameter, diameter, height));
}

double Container::volume() const {
  if (shape_ == Shape::Box) return extent_.prod();
  return std::numbers::pi / 4.0 * extent_.x() * extent_.x() * extent_.z();
}

double Container::smallestWidth() const { return extent_.minCoeff(); }

double Container::distanceToWall(const Vec3& p) const {
  const Vec3 half = 0.5 * extent_;
  const double to_caps = half.z() - std::abs(p.z());
  if (shape_ == Shape::Box) {
    return std::min({half.x() - std::abs(p.x()), half.y() - std::abs(p.y()), to_caps});
  }
  return std::min(half.x() - std::hypot(p.x(), p.y()), to_caps);
}

bool Container::containsSphere(const Vec3& p, double r, double tolerance) const {
  return distanceToWall(p) >= r - tolerance;
}

Container Container::withHeight(double h) const {
  return shape_ == Shape::Box ? box(Vec3(extent_.x(), extent_.y(), h)) : cylinder(extent_.x(), h);
}

std::string Container::describe() const {
  if (shape_ == Shape::Box) {
    return "box " + formatShort(extent_.x()) + " x " + formatShort(extent_.y()) + " x " +
           formatShort(extent_.z()) + " m";
  }
  return "cylinder d " + formatShort(extent_.x()) + " m, h " + formatShort(extent_.z()) + " m";
}

}  // namespace soilfabric
