#include "io/result_frame.hpp"

#include "dem/container_walls.hpp"
#include "scene/scene_reader.hpp"

namespace soilfabric {

namespace {

// The walls of a container centred on the origin, normals inward, in the oedometer's
// wall order (dem::containerWalls).
std::vector<WallState> containerFaces(const Container& container) {
  std::vector<WallState> faces;
  for (const dem::Wall& w : dem::containerWalls(container)) {
    WallState face;
    face.point = w.point;
    face.normal = w.normal;
    face.radius = w.radius;
    faces.push_back(face);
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
