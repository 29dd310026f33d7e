#pragma once
/// \file
/// Where a command's scene comes from: a file, or the built-in default when none is given.

#include <string>
#include <vector>

#include "scene/scene.hpp"

namespace soilfabric::cli {

struct LoadedScene {
  Scene scene;
  std::string name;  ///< The path, or "built-in default scene".
};

/// Loads the scene named by the first positional, or the built-in default when there is
/// none. Throws InputError if the file is unreadable or invalid.
LoadedScene loadSceneArgument(const std::vector<std::string>& positionals);

}  // namespace soilfabric::cli
