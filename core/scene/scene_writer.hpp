#pragma once
/// \file
/// Writing scenes back to JSON: every key written out, so the text documents the run.

#include <string>

#include <nlohmann/json.hpp>

#include "scene/scene.hpp"

namespace soilfabric {

/// The complete JSON of `scene`, defaults included; parseScene() reads it back equal.
nlohmann::json sceneToJson(const Scene& scene);

/// sceneToJson() as indented text.
std::string dumpScene(const Scene& scene);

}  // namespace soilfabric
