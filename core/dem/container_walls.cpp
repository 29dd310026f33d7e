#include "dem/container_walls.hpp"

#include "common/error.hpp"
#include "common/number_format.hpp"

namespace soilfabric::dem {

std::vector<Wall> containerWalls(const Container& container) {
  const Vec3 half = 0.5 * container.extent();
  if (container.shape() == Container::Shape::Cylinder)
    return cylinderWalls(half.x(), -half.z(), half.z());
  return boxWalls(-half, half);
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
