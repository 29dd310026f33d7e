#include "dem/container_walls.hpp"

#include "common/error.hpp"

namespace soilfabric::dem {

std::vector<Wall> containerWalls(const Container& container) {
  if (container.shape() != Container::Shape::Box) {
    throw InputError::field(
        "specimen.container", container.describe(),
        "the DEM walls need a box container (cylinder walls are not supported yet)");
  }
  std::vector<Wall> walls;
  const Vec3 half = 0.5 * container.extent();
  for (int axis = 0; axis < 3; ++axis) {
    for (double side : {-1.0, 1.0}) {
      Vec3 point = Vec3::Zero(), normal = Vec3::Zero();
      point[axis] = side * half[axis];
      normal[axis] = -side;
      walls.push_back({point, normal, Vec3::Zero()});
    }
  }
  return walls;
}

}  // namespace soilfabric::dem
