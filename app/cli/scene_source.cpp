#include "cli/scene_source.hpp"

#include "scene/default_scene.hpp"
#include "scene/scene_reader.hpp"

namespace soilfabric::cli {

LoadedScene loadSceneArgument(const std::vector<std::string>& positionals) {
  if (positionals.empty()) {
    return {parseScene(kDefaultSceneJson, "built-in default scene"), "built-in default scene"};
  }
  return {loadScene(positionals.front()), positionals.front()};
}

}  // namespace soilfabric::cli
