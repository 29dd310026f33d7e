#pragma once
/// \file
/// One picture of a Frame without a display: the scene of fabric_scene.hpp drawn through
/// OSMesa. What `soilfabric-cli snapshot` and `run` use.

#include <memory>

#include "image.hpp"
#include "model/frame.hpp"
#include "render_options.hpp"

namespace soilfabric::render {

/// Renders `frame` at `width` x `height` pixels. Throws InputError for a bad size and
/// Error if no off-screen OpenGL context can be made.
Image renderSnapshot(std::shared_ptr<const Frame> frame, const RenderOptions& options, int width,
                     int height);

}  // namespace soilfabric::render
