#pragma once
/// \file
/// Where the camera goes for a preset or explicit settings, from the frame's bounds.

#include "render_options.hpp"
#include "scene_content.hpp"

namespace soilfabric::render {

struct CameraPlacement {
  Vec3 position = Vec3::Zero();     ///< Eye (m).
  Vec3 focal_point = Vec3::Zero();  ///< Looked-at point (m).
  Vec3 view_up = Vec3::UnitZ();     ///< Unit up vector (-).
  double view_angle = 30.0;         ///< Vertical view angle (degrees).
};

/// Presets look at the centre of `bounds` from far enough for its bounding sphere to fill
/// the view (divided by `zoom`): iso from (+x, -y, +z) above a corner, front from -y,
/// side from +x, top from +z with +y up. Explicit settings override each part.
/// `aspect` is width / height: a narrow picture moves the camera back to keep it all in.
CameraPlacement placeCamera(const Bounds& bounds, const CameraSettings& camera, double aspect);

}  // namespace soilfabric::render
