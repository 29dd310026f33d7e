#include "io/result_frame.hpp"

#include "scene/scene_reader.hpp"

namespace soilfabric {

namespace {

// The six faces of a box container centred on the origin, normals inward, in the
// oedometer's wall order (-x, +x, -y, +y, base, top).
std::vector<WallState> containerFaces(const Container& container) {
  std::vector<WallState> faces;
  if (container.shape() != Container::Shape::Box) return faces;
  const Vec3 half = 0.5 * container.extent();
  for (int axis = 0; axis < 3; ++axis) {
    for (double side : {-1.0, 1.0}) {
      WallState face;
      face.point = Vec3::Zero();
      face.point[axis] = side * half[axis];
      face.normal = Vec3::Zero();
      face.normal[axis] = -side;
      faces.push_back(face);
    }
  }
  return faces;
}

}  // namespace

Frame frameFromResult(const ResultFile& result) {
  Frame frame;
  frame.stage = result.stage;
  frame.time = result.time_series.time.empty() ? 0.0 : result.time_series.time.back();
  frame.particles = result.particles;
  frame.contacts = result.contacts;
  frame.walls = result.walls;
  if (frame.walls.empty() && !result.scene_json.empty()) {
    frame.walls = containerFaces(parseScene(result.scene_json, "scene_json").specimen.container);
  }
  frame.interval_diameters = intervalDiameters(result);
  return frame;
}

std::vector<double> intervalDiameters(const ResultFile& result) {
  std::vector<double> d;
  if (result.gsd)
    for (const IntervalCount& c : result.gsd->list.intervals) d.push_back(c.interval.d);
  return d;
}

}  // namespace soilfabric
