#pragma once
/// \file
/// The pictures the CLI draws: default options for a frame, and the snapshots `run`
/// writes beside its results.

#include <string>
#include <vector>

#include "model/frame.hpp"
#include "render_options.hpp"

namespace soilfabric::cli {

/// Fabric colouring once the frame is classified, size intervals before; chains on when
/// there are contacts; loose particles faded when classified.
render::RenderOptions defaultRenderOptions(const Frame& frame);

/// A quarter of the particles' extent along `axis` (m).
double defaultSlabWidth(const Frame& frame, int axis);

/// Writes the pictures of `run` into `dir` and returns their file names:
/// packing.png (the packed specimen by size interval), fabric.png (PF/LP with the force
/// chains, loose particles faded), chains.png (a slab through the middle, y normal,
/// showing the chains inside). Throws Error if a picture cannot be rendered or written.
std::vector<std::string> writeRunSnapshots(const Frame& packed, const Frame& analysed,
                                           const std::string& dir, int width, int height);

}  // namespace soilfabric::cli
