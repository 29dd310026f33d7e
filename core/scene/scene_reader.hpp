#pragma once
/// \file
/// Reading scene files. Every key has a default; unknown keys, wrong types and values out
/// of range throw InputError naming the key path, the value and what is allowed.

#include <string>
#include <string_view>

#include "scene/scene.hpp"

namespace soilfabric {

/// Parses scene JSON `text`; `source` (a file name) prefixes syntax-error messages.
/// Throws InputError on any malformed or impossible content.
Scene parseScene(std::string_view text, std::string_view source = "scene");

/// Reads and parses the scene file at `path`. Throws InputError if it cannot be read.
Scene loadScene(const std::string& path);

}  // namespace soilfabric
