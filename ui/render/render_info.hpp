#pragma once
/// \file
/// Facts about the rendering library, for --version and the About box. The VTK scene
/// itself (particles, walls, chains, off-screen export) is built on this target.

#include <string>

namespace soilfabric::render {

/// VTK version string, e.g. "9.1.0".
std::string vtkVersion();

/// Class name of the renderer VTK's object factory gives; "vtkOpenGLRenderer" when the
/// OpenGL back end is registered (without it nothing would ever be drawn).
std::string rendererClassName();

}  // namespace soilfabric::render
