#include "offscreen/offscreen_renderer.hpp"

#include <GL/osmesa.h>
#include <vtkCallbackCommand.h>
#include <vtkCommand.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkNew.h>
#include <vtkOpenGLState.h>

#include <string>
#include <vector>

#include "common/error.hpp"

namespace soilfabric::render {

struct OffscreenRenderer::Impl {
  int width, height;
  OSMesaContext context = nullptr;
  std::vector<std::uint8_t> buffer;  // RGBA, bottom row first
  vtkNew<vtkGenericOpenGLRenderWindow> window;
  vtkNew<vtkCallbackCommand> make_current, is_current, supports_gl;

  Impl(int w, int h) : width(w), height(h), buffer(4 * static_cast<std::size_t>(w) * h) {
    const int attributes[] = {OSMESA_FORMAT,
                              OSMESA_RGBA,
                              OSMESA_DEPTH_BITS,
                              24,
                              OSMESA_STENCIL_BITS,
                              8,
                              OSMESA_PROFILE,
                              OSMESA_CORE_PROFILE,
                              OSMESA_CONTEXT_MAJOR_VERSION,
                              3,
                              OSMESA_CONTEXT_MINOR_VERSION,
                              2,
                              0};
    context = OSMesaCreateContextAttribs(attributes, nullptr);
    if (!context) throw Error("OSMesa could not create an OpenGL 3.2 core context");
    if (!makeCurrent()) {
      OSMesaDestroyContext(context);
      throw Error("OSMesa could not make its context current");
    }
    // VTK asks its window, through these events, to make the context current and whether
    // it is; a generic window has no context of its own.
    make_current->SetClientData(this);
    make_current->SetCallback([](vtkObject*, unsigned long, void* self, void*) {
      static_cast<Impl*>(self)->makeCurrent();
    });
    is_current->SetClientData(this);
    is_current->SetCallback([](vtkObject*, unsigned long, void* self, void* answer) {
      *static_cast<bool*>(answer) = OSMesaGetCurrentContext() == static_cast<Impl*>(self)->context;
    });
    supports_gl->SetCallback(
        [](vtkObject*, unsigned long, void*, void* answer) { *static_cast<int*>(answer) = 1; });
    window->AddObserver(vtkCommand::WindowMakeCurrentEvent, make_current);
    window->AddObserver(vtkCommand::WindowIsCurrentEvent, is_current);
    window->AddObserver(vtkCommand::WindowSupportsOpenGLEvent, supports_gl);
    window->SetSize(width, height);
    window->SetMultiSamples(0);  // MSAA costs several times the frame time in software
    window->SetFrameBlitModeToBlitToCurrent();
    window->SetReadyForRendering(true);
    window->InitializeFromCurrentContext();
  }

  ~Impl() {
    makeCurrent();
    window->Finalize();
    OSMesaMakeCurrent(nullptr, nullptr, GL_UNSIGNED_BYTE, 0, 0);
    OSMesaDestroyContext(context);
  }

  bool makeCurrent() {
    return OSMesaMakeCurrent(context, buffer.data(), GL_UNSIGNED_BYTE, width, height) == GL_TRUE;
  }

  Image render() {
    makeCurrent();
    window->Render();
    glFinish();
    Image image;
    image.width = width;
    image.height = height;
    image.rgb.resize(3 * static_cast<std::size_t>(width) * height);
    for (int y = 0; y < height; ++y) {
      const std::uint8_t* src = &buffer[4 * static_cast<std::size_t>(height - 1 - y) * width];
      std::uint8_t* dst = image.pixel(0, y);
      for (int x = 0; x < width; ++x) {
        dst[3 * x] = src[4 * x];
        dst[3 * x + 1] = src[4 * x + 1];
        dst[3 * x + 2] = src[4 * x + 2];
      }
    }
    return image;
  }
};

OffscreenRenderer::OffscreenRenderer(int width, int height) {
  if (width < 1 || width > 16384)
    throw InputError::field("width", std::to_string(width), "must be 1..16384 pixels");
  if (height < 1 || height > 16384)
    throw InputError::field("height", std::to_string(height), "must be 1..16384 pixels");
  impl_ = std::make_unique<Impl>(width, height);
}

OffscreenRenderer::~OffscreenRenderer() = default;

vtkRenderWindow* OffscreenRenderer::window() { return impl_->window; }

Image OffscreenRenderer::render() { return impl_->render(); }

}  // namespace soilfabric::render
