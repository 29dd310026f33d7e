#pragma once
/// \file
/// The rigid container a specimen is packed into and compacted in. Its centre is the
/// origin of every output; the z axis is the loading direction.

#include <string>

#include "common/vec3.hpp"

namespace soilfabric {

/// A box (edge lengths in m) or an upright cylinder (diameter and height in m), centred
/// on the origin with the axis along z.
class Container {
 public:
  enum class Shape { Box, Cylinder };

  /// A box with edge lengths `size` (m). Throws InputError if an edge is not > 0.
  static Container box(const Vec3& size);
  /// A cylinder of `diameter` and `height` (m). Throws InputError if either is not > 0.
  static Container cylinder(double diameter, double height);

  Shape shape() const { return shape_; }
  /// Edge lengths of the box, or (diameter, diameter, height) of the cylinder (m).
  const Vec3& extent() const { return extent_; }
  /// Inner volume (m^3).
  double volume() const;
  /// The smallest width across the container (m): no sphere wider than this fits.
  double smallestWidth() const;
  /// True when a sphere of radius `r` (m) centred at `p` (m) lies wholly inside,
  /// allowing it to poke out by `tolerance` (m).
  bool containsSphere(const Vec3& p, double r, double tolerance = 0.0) const;
  /// Distance (m) from `p` to the nearest wall, negative outside.
  double distanceToWall(const Vec3& p) const;
  /// The same container with height `h` (m) along z.
  Container withHeight(double h) const;
  /// "box 0.02 x 0.02 x 0.02 m" or "cylinder d 0.02 m, h 0.03 m", for reports.
  std::string describe() const;

  bool operator==(const Container&) const = default;

 private:
  Container(Shape shape, const Vec3& extent) : shape_(shape), extent_(extent) {}
  Shape shape_;
  Vec3 extent_;
};

}  // namespace soilfabric
