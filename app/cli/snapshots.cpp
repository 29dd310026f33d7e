#include "cli/snapshots.hpp"

#include <algorithm>
#include <memory>

#include "offscreen/snapshot.hpp"
#include "scene_content.hpp"

namespace soilfabric::cli {

render::RenderOptions defaultRenderOptions(const Frame& frame) {
  render::RenderOptions o;
  const bool classified = std::any_of(frame.particles.fabric.begin(), frame.particles.fabric.end(),
                                      [](FabricClass c) { return c != FabricClass::Unknown; });
  o.colouring =
      classified ? render::ParticleColouring::Fabric : render::ParticleColouring::Interval;
  o.loose = classified ? render::LooseDisplay::Fade : render::LooseDisplay::Show;
  o.chains = !frame.contacts.empty();
  return o;
}

double defaultSlabWidth(const Frame& frame, int axis) {
  const render::Bounds b = render::frameBounds(frame);
  return 0.25 * (b.hi[axis] - b.lo[axis]);
}

std::vector<std::string> writeRunSnapshots(const Frame& packed, const Frame& analysed,
                                           const std::string& dir, int width, int height) {
  std::vector<std::string> names;
  auto write = [&](const Frame& frame, const render::RenderOptions& o, const std::string& name) {
    render::writePng(dir + "/" + name, render::renderSnapshot(std::make_shared<const Frame>(frame),
                                                              o, width, height));
    names.push_back(name);
  };
  write(packed, defaultRenderOptions(packed), "packing.png");
  render::RenderOptions fabric = defaultRenderOptions(analysed);
  write(analysed, fabric, "fabric.png");
  render::RenderOptions slab = fabric;
  slab.camera.preset = render::CameraPreset::Front;
  slab.clip.mode = render::ClipSettings::Mode::Slab;
  slab.clip.axis = 1;
  slab.clip.position = render::frameBounds(analysed).centre()[1];
  slab.clip.width = defaultSlabWidth(analysed, 1);
  write(analysed, slab, "chains.png");
  return names;
}

}  // namespace soilfabric::cli
