#pragma once
/// \file
/// The 3D view: VTK rendering inside a Qt 6 QOpenGLWidget through the project's own bridge
/// to vtkGenericOpenGLRenderWindow (Debian's VTK Qt module links Qt 5; the recipe is in
/// the shared notes on VTK with Qt 6). Mouse: left rotates, middle or shift+left pans,
/// wheel or right zooms. VTK is touched only on the GUI thread.

#include <QOpenGLWidget>

#include <cstdint>
#include <memory>
#include <optional>

#include "model/frame.hpp"
#include "render_options.hpp"

class vtkGenericOpenGLRenderWindow;
class vtkGenericRenderWindowInteractor;

namespace soilfabric::render {
class FabricScene;
}

namespace soilfabric::ui {

class VtkView : public QOpenGLWidget {
  Q_OBJECT
 public:
  explicit VtkView(QWidget* parent = nullptr);
  ~VtkView() override;

  /// The surface format VTK needs (OpenGL 3.2 core, depth 24, stencil 8, no
  /// multisampling); set as the default before the QApplication is created.
  static void setDefaultSurfaceFormat();

  /// Shows `frame` with `options` at the next repaint (cheap for unchanged layers).
  void showFrame(std::shared_ptr<const Frame> frame, const render::RenderOptions& options);
  /// Changes how the shown frame is drawn.
  void setOptions(const render::RenderOptions& options);
  const render::RenderOptions& options() const { return options_; }
  std::shared_ptr<const Frame> frame() const { return frame_; }

  /// Puts the camera at a preset (or back to the preset in use, "reset").
  void setCameraPreset(render::CameraPreset preset);

  /// The scene (for tests: what is shown, rebuild counts).
  render::FabricScene& scene();

  /// Picks the particle under widget position `pos` (logical pixels), as a click does.
  std::optional<std::int32_t> particleAt(const QPoint& pos);

  /// Frames drawn since construction.
  int framesDrawn() const { return frames_drawn_; }
  /// Wall-clock time of the last paintGL: VTK's render and the copy into the widget (ms).
  double lastPaintMs() const { return last_paint_ms_; }

 signals:
  /// A click (press and release without moving) on particle `id`.
  void particlePicked(int id);

 protected:
  void initializeGL() override;
  void resizeGL(int w, int h) override;
  void paintGL() override;
  void mousePressEvent(QMouseEvent* event) override;
  void mouseReleaseEvent(QMouseEvent* event) override;
  void mouseMoveEvent(QMouseEvent* event) override;
  void wheelEvent(QWheelEvent* event) override;

 private:
  void forwardMouse(QMouseEvent* event, bool press, bool release);

  struct Vtk;
  std::unique_ptr<Vtk> vtk_;
  std::shared_ptr<const Frame> frame_;
  render::RenderOptions options_;
  int frames_drawn_ = 0;
  double last_paint_ms_ = 0.0;
  QPoint press_position_;
  QMetaObject::Connection context_destroyed_;
};

}  // namespace soilfabric::ui
