#include "camera_placement.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace soilfabric::render {

CameraPlacement placeCamera(const Bounds& bounds, const CameraSettings& camera, double aspect) {
  CameraPlacement place;
  Vec3 direction = Vec3::UnitZ();  // from the focal point towards the eye
  switch (camera.preset) {
    case CameraPreset::Iso:
      direction = Vec3(1.0, -1.3, 0.8);
      break;
    case CameraPreset::Front:
      direction = -Vec3::UnitY();
      break;
    case CameraPreset::Side:
      direction = Vec3::UnitX();
      break;
    case CameraPreset::Top:
      direction = Vec3::UnitZ();
      place.view_up = Vec3::UnitY();
      break;
  }
  direction.normalize();
  place.focal_point = camera.focal_point.value_or(bounds.centre());
  // Fit the bounding sphere in the smaller of the two view angles.
  const double half_angle = 0.5 * place.view_angle * std::numbers::pi / 180.0;
  const double fit_angle = std::atan(std::tan(half_angle) * std::min(1.0, aspect));
  const double radius = std::max(0.5 * bounds.diagonal(), 1e-12);
  const double distance = radius / std::sin(fit_angle) / std::max(camera.zoom, 1e-6);
  place.position = camera.position.value_or(place.focal_point + distance * direction);
  if (camera.view_up && camera.view_up->norm() > 0.0) place.view_up = camera.view_up->normalized();
  return place;
}

}  // namespace soilfabric::render
