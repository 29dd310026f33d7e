#pragma once
/// \file
/// Headless rendering through OSMesa: no display, no X server, software (llvmpipe).
/// Recipe and the reasons behind each step: shared notes on VTK 9.1 with OSMesa, and
/// docs/rendering.md. Executables using this must link the GLX stand-ins
/// (glx_shims.cpp) and OSMesa ahead of VTK; ui/render/CMakeLists.txt does both through
/// soilfabric_use_osmesa().

#include <memory>

#include "image.hpp"

class vtkRenderWindow;

namespace soilfabric::render {

class OffscreenRenderer {
 public:
  /// An off-screen window of `width` x `height` pixels (1..16384 each). Throws Error if
  /// OSMesa cannot make an OpenGL 3.2 core context, InputError for a bad size.
  OffscreenRenderer(int width, int height);
  ~OffscreenRenderer();
  OffscreenRenderer(const OffscreenRenderer&) = delete;
  OffscreenRenderer& operator=(const OffscreenRenderer&) = delete;

  /// The window to add renderers to (FabricScene::addTo).
  vtkRenderWindow* window();

  /// Renders and returns the picture.
  Image render();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace soilfabric::render
