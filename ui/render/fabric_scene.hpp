#pragma once
/// \file
/// The VTK scene of a Frame, drawn by both the GUI view and the headless snapshot:
/// particles as sphere impostors, force chains as cylinder impostors (thickness and
/// colour by normal force), walls as outlines or translucent planes, colour legends with
/// units and an axes triad. VTK only, no Qt; to be used from one thread.
///
/// Skip what the picture does not need: show() compares the new Frame and options with the
/// shown ones and rebuilds only the layers whose inputs changed (walls and radii rarely
/// do); chain geometry is built only when chains are shown; hidden layers cost nothing.

#include <cstdint>
#include <memory>
#include <optional>

#include "model/frame.hpp"
#include "render_options.hpp"

class vtkRenderer;
class vtkRenderWindow;

namespace soilfabric::render {

class FabricScene {
 public:
  FabricScene();
  ~FabricScene();
  FabricScene(const FabricScene&) = delete;
  FabricScene& operator=(const FabricScene&) = delete;

  /// Draws `frame` with `options` from the next render on. The camera is placed from
  /// options.camera on the first frame and whenever those settings change; in between it
  /// stays where the user moved it.
  void show(std::shared_ptr<const Frame> frame, const RenderOptions& options);

  /// Places the camera from `camera` for the shown frame's bounding box.
  void applyCamera(const CameraSettings& camera);

  /// Adds the scene's renderers (main and the corner axes) to `window`.
  void addTo(vtkRenderWindow* window);
  vtkRenderer* renderer();

  /// The drawn particle under display pixel (x, y), origin at the bottom left, in the
  /// renderer's pixels; nullopt for none.
  std::optional<std::int32_t> pick(double x, double y);

  /// How often each layer was rebuilt since construction (for tests and benchmarks).
  struct RebuildCounts {
    int particle_geometry = 0;  ///< Positions, radii, visibility.
    int particle_colours = 0;
    int chains = 0;
    int walls = 0;
  };
  const RebuildCounts& rebuildCounts() const;

  /// What the shown picture holds.
  struct Shown {
    std::size_t particles = 0;                            ///< Spheres drawn.
    std::size_t chains = 0;                               ///< Chain segments drawn.
    double chain_threshold = 0.0, chain_max_force = 0.0;  ///< N
  };
  Shown shown() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace soilfabric::render
