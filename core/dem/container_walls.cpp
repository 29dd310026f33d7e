#include "dem/container_walls.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "common/error.hpp"
#include "common/number_format.hpp"

namespace soilfabric::dem {

std::vector<Wall> containerWalls(const Container& container) {
  const Vec3 half = 0.5 * container.extent();
  if (container.shape() == Container::Shape::Cylinder)
    return cylinderWalls(half.x(), -half.z(), half.z());
  return boxWalls(-half, half);
}

double CellBounds::area() const {
  if (radius > 0.0) return std::numbers::pi * radius * radius;
  return (hi.x() - lo.x()) * (hi.y() - lo.y());
}

CellBounds cellBounds(const ParticleSet& specimen, const Container& container) {
  const bool cylinder = container.shape() == Container::Shape::Cylinder;
  CellBounds b{-0.5 * container.extent(), 0.5 * container.extent(),
               cylinder ? 0.5 * container.extent().x() : 0.0};
  double top = -std::numeric_limits<double>::max();
  for (std::size_t i = 0; i < specimen.size(); ++i) {
    const Vec3& x = specimen.position[i];
    const double r = specimen.radius[i];
    b.lo = b.lo.cwiseMin(x - Vec3::Constant(r));
    b.hi = b.hi.cwiseMax(x + Vec3::Constant(r));
    if (cylinder) b.radius = std::max(b.radius, std::hypot(x.x(), x.y()) + r);
    top = std::max(top, x.z() + r);
  }
  b.hi.z() = top;
  if (cylinder) {
    b.lo.x() = b.lo.y() = -b.radius;
    b.hi.x() = b.hi.y() = b.radius;
  }
  return b;
}

std::vector<Wall> cellWalls(const CellBounds& cell) {
  return cell.radius > 0.0 ? cylinderWalls(cell.radius, cell.lo.z(), cell.hi.z())
                           : boxWalls(cell.lo, cell.hi);
}

std::vector<Wall> boxWalls(const Vec3& lo, const Vec3& hi) {
  std::vector<Wall> walls;
  for (int axis = 0; axis < 3; ++axis) {
    for (double side : {-1.0, 1.0}) {
      Vec3 point = Vec3::Zero(), normal = Vec3::Zero();
      point[axis] = side < 0.0 ? lo[axis] : hi[axis];
      normal[axis] = -side;
      walls.push_back({point, normal, Vec3::Zero(), std::nullopt});
    }
  }
  return walls;
}

std::vector<Wall> cylinderWalls(double radius, double bottom, double top) {
  if (!(radius > 0.0)) {
    throw InputError::field("cylinder radius", formatShort(radius), "must be > 0 m");
  }
  return {Wall{Vec3::Zero(), Vec3::UnitZ(), Vec3::Zero(), std::nullopt, radius},
          Wall{Vec3(0.0, 0.0, bottom), Vec3::UnitZ(), Vec3::Zero(), std::nullopt},
          Wall{Vec3(0.0, 0.0, top), -Vec3::UnitZ(), Vec3::Zero(), std::nullopt}};
}

}  // namespace soilfabric::dem
