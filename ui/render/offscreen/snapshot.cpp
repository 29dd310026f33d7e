#include "offscreen/snapshot.hpp"

#include "fabric_scene.hpp"
#include "offscreen/offscreen_renderer.hpp"

namespace soilfabric::render {

Image renderSnapshot(std::shared_ptr<const Frame> frame, const RenderOptions& options, int width,
                     int height) {
  OffscreenRenderer renderer(width, height);
  FabricScene scene;
  scene.addTo(renderer.window());
  scene.show(std::move(frame), options);
  return renderer.render();
}

}  // namespace soilfabric::render
